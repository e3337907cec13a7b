// Reachability analysis for TOPP (spec/70 §O4.6, [PP18]): the controllable sets K_k backward
// from K_N = {b_N}, each the x-extent of stage k's polygon Ω_k in (u, x) = (a_k, b_k)
// intersected with x + 2Δ_k u ∈ K_{k+1}; then the greedy forward pass, u_k as large as Ω_k
// and K_{k+1} allow at x_k.
//
// Speed (the benchmark against TOPP-RA): the rows of a stage are generated when the
// backward pass reaches it (StageRowGenerator, no rows stored for the grid) and turned into
// lines u ≥ L_i(x), u ≤ U_j(x) plus an x-interval (rows without u, e.g. at a rest point
// q′ = 0); the lines are kept for the forward pass (LineStore). The polygon's
// x-extent is {x : g(x) ≤ 0} with g = max L_i − min U_j convex, found by Newton steps on g from
// the end of the x-interval (extremeX) — in practice 1–3 sweeps over ~26 lines instead of the
// general 2-variable LP. Where that finds no point (an empty or degenerate stage) the stage is
// solved again by Seidel's LP with its tolerances (lp2d.hpp), which also names the binding limit.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>

#include "trajkit/core/error.hpp"
#include "trajkit/core/format.hpp"
#include "trajkit/optimize/lp2d.hpp"
#include "trajkit/optimize/path_coefficients.hpp"
#include "trajkit/optimize/topp.hpp"

namespace trajkit::optimize {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kXCap = 1e12;      // LP-boundedness guard on x (§O4.6)

/// §O4.6's LP options, the stage's four bounding rows inserted first.
const Lp2Options kLp = [] {
  Lp2Options o;
  o.ordered_prefix = 4;
  return o;
}();

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

/// A row on x alone (a rest point, q′ = 0): its u coefficient vanishes against the x one.
bool xOnly(const UxRow& w) { return std::abs(w.au) <= 1e-13 * std::max(std::abs(w.au), std::abs(w.ax)); }

/// u = p + q·x.
struct Line {
  double p, q;
};

/// Stage k as lines in the (u, x) plane: u ≥ lower[i] (i < nl), u ≤ upper[j] (j < nu),
/// xlo ≤ x ≤ xhi. The lines live in a LineStore.
struct StageLines {
  Line* lower = nullptr;
  Line* upper = nullptr;
  int nl = 0, nu = 0;
  double xlo = 0, xhi = 0;

  /// From the stage's rows, 0 ≤ x ≤ min(b̄_k, cap) and K_lo ≤ x + 2Δu ≤ K_hi.
  void build(std::span<const UxRow> rows, double d, double xMax, std::array<double, 2> next) {
    const double inv = 1 / (2 * d);
    lower[0] = {next[0] * inv, -inv};
    upper[0] = {next[1] * inv, -inv};
    nl = nu = 1;
    xlo = 0;
    xhi = std::min(xMax, kXCap);
    for (const UxRow& w : rows) {
      if (xOnly(w)) {  // lo ≤ ax·x ≤ hi
        const double a = w.hi / w.ax, b = w.lo / w.ax;
        const double top = w.ax > 0 ? a : b, bottom = w.ax > 0 ? b : a;
        if (top < xhi) xhi = top;  // false for NaN (an infinite side)
        if (bottom > xlo) xlo = bottom;
        continue;
      }
      const double r = 1 / w.au, q = -w.ax * r;
      const double a = w.hi * r, b = w.lo * r;  // u ≤ a + q x and u ≥ b + q x for au > 0
      const double top = w.au > 0 ? a : b, bottom = w.au > 0 ? b : a;
      if (std::isfinite(top)) upper[nu++] = {top, q};
      if (std::isfinite(bottom)) lower[nl++] = {bottom, q};
    }
  }

  /// max_i L_i(x), its index into i.
  double lowerAt(double x, int& i) const {
    double v = lower[0].p + lower[0].q * x;
    i = 0;
    for (int k = 1; k < nl; ++k) {
      const double w = lower[k].p + lower[k].q * x;
      if (w > v) {
        v = w;
        i = k;
      }
    }
    return v;
  }
  /// min_j U_j(x), its index into j.
  double upperAt(double x, int& j) const {
    double v = upper[0].p + upper[0].q * x;
    j = 0;
    for (int k = 1; k < nu; ++k) {
      const double w = upper[k].p + upper[k].q * x;
      if (w < v) {
        v = w;
        j = k;
      }
    }
    return v;
  }
};

/// The lines of every stage, built by the backward pass and read again by the forward pass
/// (rows + 1 lines per side and stage: 0.4 kB a stage for the 6-DOF spline).
class LineStore {
 public:
  LineStore(int stages, int rows) : cap_(rows + 1), lower_(std::size_t(stages) * cap_), upper_(lower_.size()), count_(stages) {}
  StageLines stage(int k) {
    StageLines s;
    s.lower = lower_.data() + std::size_t(k) * cap_;
    s.upper = upper_.data() + std::size_t(k) * cap_;
    s.nl = count_[k][0];
    s.nu = count_[k][1];
    return s;
  }
  void keep(int k, const StageLines& s) { count_[k] = {s.nl, s.nu}; }

 private:
  int cap_;
  std::vector<Line> lower_, upper_;
  std::vector<std::array<int, 2>> count_;
};

/// The largest (dir = 1) or smallest (dir = −1) x of the stage's polygon. g(x) = max L − min U
/// is convex and the polygon's x-extent is {g ≤ 0} ∩ [xlo, xhi]: from the end of [xlo, xhi] in
/// direction dir, each step goes to the root of the active pair L_i − U_j, a minorant of g, so
/// no feasible x is skipped, and lands on the pair's vertex. false: no feasible x
/// found (empty, or degenerate: the caller falls back to the general LP).
bool extremeX(const StageLines& s, int dir, double& x) {
  if (!(s.xlo <= s.xhi)) return false;
  x = dir > 0 ? s.xhi : s.xlo;
  const double stop = dir > 0 ? s.xlo : s.xhi;
  for (int it = 0, cap = s.nl + s.nu + 4; it < cap; ++it) {
    int i = 0, j = 0;
    const double L = s.lowerAt(x, i), U = s.upperAt(x, j), g = L - U;
    if (g <= 1e-12 * std::max({1.0, std::abs(L), std::abs(U)})) return true;
    const double slope = s.lower[i].q - s.upper[j].q;  // g′ on the active pair
    if (!(slope * dir > 0) || x == stop) return false;  // g ≥ g(x) > 0 beyond x: empty
    const double xn = (s.upper[j].p - s.lower[i].p) / slope;  // the pair's vertex (not x − g/slope: x may be 10¹²)
    x = dir > 0 ? std::max(xn, stop) : std::min(xn, stop);
  }
  return false;
}

/// Stage k's half-planes for Seidel's LP (rows normalised by their largest coefficient,
/// §O4.6): the rows, 0 ≤ x ≤ b̄_k, and K_lo ≤ x + 2Δu ≤ K_hi. `skip` leaves out one family
/// (for the diagnosis of an empty set): the rows whose tag has (skipKind, skipJoint), and with
/// skipVelocity the bound b̄_k.
void stageHalfPlanes(std::span<const UxRow> rows, std::span<const RowTag> tags, double d, double xMax, std::array<double, 2> next,
                     std::vector<HalfPlane>& hp, int skipJoint = -1, int skipKind = -1, bool skipVelocity = false) {
  hp.clear();
  // the bounding rows first (Lp2Options::ordered_prefix = 4): a parallelogram
  hp.push_back({0, 1, skipVelocity ? kXCap : std::min(xMax, kXCap)});
  const double sc = 1.0 / std::max(1.0, 2 * d);
  hp.push_back({2 * d * sc, sc, next[1] * sc});
  hp.push_back({0, -1, 0});
  hp.push_back({-2 * d * sc, -sc, -next[0] * sc});
  for (std::size_t j = 0; j < rows.size(); ++j) {
    if (!tags.empty() && tags[j].joint == skipJoint && static_cast<int>(tags[j].kind) == skipKind) continue;
    const UxRow& w = rows[j];
    const double s = 1.0 / std::max(std::abs(w.au), std::abs(w.ax));
    if (std::isfinite(w.hi)) hp.push_back({w.au * s, w.ax * s, w.hi * s});
    if (std::isfinite(w.lo)) hp.push_back({-w.au * s, -w.ax * s, -w.lo * s});
  }
}

/// Whether some u satisfies every half-plane at x = 0 (a·u ≤ c), to the LP's tolerance.
bool zeroFeasible(const std::vector<HalfPlane>& hp) {
  const double tol = kLp.feasibility_tol;
  double lo = -kLp.box, hi = kLp.box;
  for (const HalfPlane& h : hp) {
    if (h.a > 0) hi = std::min(hi, h.c / h.a);
    else if (h.a < 0) lo = std::max(lo, h.c / h.a);
    else if (h.c < -tol) return false;
  }
  return lo <= hi;
}

/// Stage k's x-extent by Seidel's LP (the general method, for the stages extremeX gives up
/// on): false when empty.
bool seidelExtent(std::span<const UxRow> rows, double d, double xMax, std::array<double, 2> next, std::vector<HalfPlane>& hp,
                  double& xLo, double& xHi) {
  stageHalfPlanes(rows, {}, d, xMax, next, hp);
  const Lp2Result hi = maximize(0, 1, hp, kLp);
  if (!hi.feasible) return false;
  // min x over the set is 0 whenever x = 0 is feasible (x ≥ 0 is one of its rows)
  const Lp2Result lo = zeroFeasible(hp) ? Lp2Result{true, true, 0.0, 0.0} : maximize(0, -1, hp, kLp);
  if (!lo.feasible) return false;
  xHi = hi.x;
  xLo = lo.x;
  return true;
}

/// Names the limit family whose removal makes stage k's set non-empty.
std::string bindingLimit(std::span<const UxRow> rows, std::span<const RowTag> tags, double d, double xMax, std::array<double, 2> next,
                         std::vector<HalfPlane>& hp) {
  std::vector<std::pair<int, int>> families;  // (kind, joint)
  for (const RowTag& t : tags) {
    const std::pair<int, int> f{static_cast<int>(t.kind), t.joint};
    if (std::find(families.begin(), families.end(), f) == families.end()) families.push_back(f);
  }
  std::string found;
  auto add = [&](const std::string& what) { found += (found.empty() ? "" : ", ") + what; };
  for (const auto& [kind, joint] : families) {
    stageHalfPlanes(rows, tags, d, xMax, next, hp, joint, kind);
    if (maximize(0, 1, hp, kLp).feasible)
      add(std::string(kind == static_cast<int>(RowKind::Torque) ? "torque" : "acceleration") + " joint " + std::to_string(joint + 1));
  }
  stageHalfPlanes(rows, tags, d, xMax, next, hp, -1, -1, true);
  if (maximize(0, 1, hp, kLp).feasible) add("velocity");
  return found.empty() ? "several limits together" : found;
}

}  // namespace

std::vector<double> toppTimes(const std::vector<double>& s, const std::vector<double>& b) {
  std::vector<double> t(s.size(), 0.0);
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    const double den = std::sqrt(std::max(b[k], 0.0)) + std::sqrt(std::max(b[k + 1], 0.0));
    if (!(den > 0))
      throwNumerical("the parameterisation stops on the interval s = [" + formatNumber(s[k]) + ", " + formatNumber(s[k + 1]) + "] (gridpoints " +
                     std::to_string(k) + ", " + std::to_string(k + 1) + "): b = 0 at both ends");
    t[k + 1] = t[k] + 2 * (s[k + 1] - s[k]) / den;  // Δt_k = 2Δ_k/(√b_k + √b_{k+1})   (§O4.4)
  }
  return t;
}

ToppResult solveToppReachability(const ToppProblem& p) {
  const Clock::time_point t0 = Clock::now();
  validate(p);
  if (p.w_energy > 0) throwBadInput("objective.energy: the reachability passes are time-optimal only; expected method: convex");
  const PathCoefficients pc = computePathCoefficients(p);
  ToppResult r = solveToppReachability(p, pc);
  r.runtime_setup = seconds(t0, Clock::now()) - r.runtime_solve;
  return r;
}

ToppResult solveToppReachability(const ToppProblem& p, const PathCoefficients& pc) {
  const Clock::time_point t0 = Clock::now(), t1 = t0;
  checkStaticTorques(pc, p);
  const StageRowGenerator gen(pc, p);
  ToppResult r;
  r.s = p.grid;
  r.b_max = pc.b_max;
  const int N = gen.intervals();
  const double b0 = p.sd_start * p.sd_start, bN = p.sd_end * p.sd_end;
  r.controllable.assign(N + 1, {0.0, 0.0});
  auto fail = [&](Status status, int k, const std::string& binding, const std::string& message) {
    r.status = status;
    r.failed_at = ToppFailure{k, p.grid[k], binding};
    r.message = message;
    r.runtime_setup = seconds(t0, t1);
    r.runtime_solve = seconds(t1, Clock::now());
    return r;
  };
  if (bN > pc.b_max[N] * (1 + 1e-12))
    return fail(Status::Infeasible, N, "velocity",
                "the end speed sd_end = " + formatNumber(p.sd_end) + " exceeds the velocity limit at s = " + formatNumber(p.grid[N]) +
                    " (ṡ ≤ " + formatNumber(std::sqrt(pc.b_max[N])) + ")");
  r.controllable[N] = {bN, bN};

  // Backward pass: K_k = [min x, max x] over Ω_k ∩ {x + 2Δ_k u ∈ K_{k+1}}.
  std::vector<UxRow> rows(gen.maxRows());
  LineStore store(N, gen.maxRows());
  std::vector<HalfPlane> hp;
  for (int k = N - 1; k >= 0; --k) {
    const double d = p.grid[k + 1] - p.grid[k];
    const std::span<const UxRow> stage(rows.data(), gen.rows(k, rows.data()));
    StageLines lines = store.stage(k);
    lines.build(stage, d, pc.b_max[k], r.controllable[k + 1]);
    store.keep(k, lines);
    double xLo = 0, xHi = 0;
    if (!(extremeX(lines, 1, xHi) && extremeX(lines, -1, xLo)) &&
        !seidelExtent(stage, d, pc.b_max[k], r.controllable[k + 1], hp, xLo, xHi)) {
      std::vector<RowTag> tags(stage.size());
      gen.rows(k, rows.data(), tags.data());
      const std::string binding = bindingLimit(stage, tags, d, pc.b_max[k], r.controllable[k + 1], hp);
      return fail(Status::Infeasible, k, binding,
                  "no admissible speed at s = " + formatNumber(p.grid[k]) + " (gridpoint " + std::to_string(k) + "); binding: " + binding);
    }
    xHi = std::min(xHi, pc.b_max[k]);
    r.controllable[k] = {std::clamp(xLo, 0.0, xHi), xHi};
  }
  const std::array<double, 2> K0 = r.controllable[0];
  const double tol0 = 1e-9 * std::max(1.0, K0[1]);
  if (b0 > K0[1] + tol0 || b0 < K0[0] - tol0)
    return fail(Status::StartNotControllable, 0, b0 > K0[1] ? "start speed too high" : "start speed too low",
                "start velocity not controllable: sd_start² = " + formatNumber(b0) + " is outside the controllable set [" + formatNumber(K0[0]) + ", " +
                    formatNumber(K0[1]) + "] of ṡ² at s = " + formatNumber(p.grid[0]));

  // Forward pass: the greedy step, u_k the largest value the stage's lines (kept from the
  // backward pass) allow at x_k; rows on x alone have no line: K_k already respects them.
  r.b.assign(N + 1, 0.0);
  r.a.assign(N, 0.0);
  double x = std::clamp(b0, K0[0], K0[1]);
  r.b[0] = x;
  for (int k = 0; k < N; ++k) {
    const double d = p.grid[k + 1] - p.grid[k];
    const std::array<double, 2>& Kn = r.controllable[k + 1];
    const StageLines lines = store.stage(k);
    int i = 0, j = 0;
    const double ulo = lines.lowerAt(x, i), uhi = lines.upperAt(x, j);
    if (ulo > uhi + 1e-7 * std::max({1.0, std::abs(uhi), std::abs(ulo)}))
      return fail(Status::NumericalError, k, "forward pass",
                  "the forward pass found no admissible acceleration at s = " + formatNumber(p.grid[k]) + " (gridpoint " +
                      std::to_string(k) + ") although the controllable set is not empty");
    const double xn = std::clamp(x + 2 * d * uhi, Kn[0], Kn[1]);
    r.a[k] = (xn - x) / (2 * d);
    r.b[k + 1] = xn;
    x = xn;
  }
  r.t = toppTimes(r.s, r.b);
  r.duration = r.t.back();
  r.status = Status::Optimal;
  r.message = "optimal: T = " + formatNumber(r.duration) + " s (reachability, " + toString(p.scheme) + ", " + std::to_string(N) + " intervals)";
  r.runtime_setup = seconds(t0, t1);
  r.runtime_solve = seconds(t1, Clock::now());
  return r;
}

}  // namespace trajkit::optimize

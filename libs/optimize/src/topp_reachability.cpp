// Reachability analysis for TOPP (spec/70 §O4.6, [PP18]): the controllable sets K_k backward
// from K_N = {b_N}, each by two 2-variable LPs over stage k's set Ω_k in (u, x) = (a_k, b_k)
// intersected with x + 2Δ_k u ∈ K_{k+1}; then the greedy forward pass, u_k as large as Ω_k
// and K_{k+1} allow at x_k.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "format.hpp"
#include "trajkit/core/error.hpp"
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

/// A stage row on (u, x): α b_k + β b_{k+1} with b_{k+1} = x + 2Δu is 2Δβ·u + (α + β)·x.
struct UxRow {
  double au, ax, lo, hi;
};

UxRow toUx(const StageRows& r, int j, double d) { return {2 * d * r.beta[j], r.alpha[j] + r.beta[j], r.lo[j], r.hi[j]}; }

/// Stage k's half-planes (rows normalised by their largest coefficient, §O4.6): the rows of
/// the interval, 0 ≤ x ≤ b̄_k, and K_lo ≤ x + 2Δu ≤ K_hi. `skip` leaves out one family
/// (for the diagnosis of an empty set): -1 none, -2 the velocity bound, else the tag index.
void stageHalfPlanes(const StageRows& r, int k, double d, double xMax, std::array<double, 2> next, std::vector<HalfPlane>& hp,
                     int skipJoint = -1, int skipKind = -1, bool skipVelocity = false) {
  hp.clear();
  // the bounding rows first (Lp2Options::ordered_prefix = 4): a parallelogram
  hp.push_back({0, 1, skipVelocity ? kXCap : std::min(xMax, kXCap)});
  const double sc = 1.0 / std::max(1.0, 2 * d);
  hp.push_back({2 * d * sc, sc, next[1] * sc});
  hp.push_back({0, -1, 0});
  hp.push_back({-2 * d * sc, -sc, -next[0] * sc});
  for (int j = r.offset[k]; j < r.offset[k + 1]; ++j) {
    if (r.tag[j].joint == skipJoint && static_cast<int>(r.tag[j].kind) == skipKind) continue;
    const UxRow w = toUx(r, j, d);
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

/// Names the limit family whose removal makes stage k's set non-empty.
std::string bindingLimit(const StageRows& r, int k, double d, double xMax, std::array<double, 2> next, std::vector<HalfPlane>& hp) {
  std::vector<std::pair<int, int>> families;  // (kind, joint)
  for (int j = r.offset[k]; j < r.offset[k + 1]; ++j) {
    const std::pair<int, int> f{static_cast<int>(r.tag[j].kind), r.tag[j].joint};
    if (std::find(families.begin(), families.end(), f) == families.end()) families.push_back(f);
  }
  std::string found;
  auto add = [&](const std::string& what) { found += (found.empty() ? "" : ", ") + what; };
  for (const auto& [kind, joint] : families) {
    stageHalfPlanes(r, k, d, xMax, next, hp, joint, kind);
    if (maximize(0, 1, hp, kLp).feasible)
      add(std::string(kind == static_cast<int>(RowKind::Torque) ? "torque" : "acceleration") + " joint " + std::to_string(joint + 1));
  }
  stageHalfPlanes(r, k, d, xMax, next, hp, -1, -1, true);
  if (maximize(0, 1, hp, kLp).feasible) add("velocity");
  return found.empty() ? "several limits together" : found;
}

}  // namespace

std::vector<double> toppTimes(const std::vector<double>& s, const std::vector<double>& b) {
  std::vector<double> t(s.size(), 0.0);
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    const double den = std::sqrt(std::max(b[k], 0.0)) + std::sqrt(std::max(b[k + 1], 0.0));
    if (!(den > 0))
      throwNumerical("the parameterisation stops on the interval s = [" + num(s[k]) + ", " + num(s[k + 1]) + "] (gridpoints " +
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
  const StageRows rows = buildStageRows(pc, p);
  ToppResult r = solveToppReachability(p, pc, rows);
  r.runtime_setup = seconds(t0, Clock::now()) - r.runtime_solve;
  return r;
}

ToppResult solveToppReachability(const ToppProblem& p, const PathCoefficients& pc, const StageRows& rows) {
  const Clock::time_point t0 = Clock::now(), t1 = t0;
  ToppResult r;
  r.s = p.grid;
  r.b_max = pc.b_max;
  const int N = rows.intervals();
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
                "the end speed sd_end = " + num(p.sd_end) + " exceeds the velocity limit at s = " + num(p.grid[N]) +
                    " (ṡ ≤ " + num(std::sqrt(pc.b_max[N])) + ")");
  r.controllable[N] = {bN, bN};

  // Backward pass: K_k = [min x, max x] over Ω_k ∩ {x + 2Δ_k u ∈ K_{k+1}}.
  std::vector<HalfPlane> hp;
  hp.reserve(static_cast<std::size_t>(2 * (N > 0 ? rows.offset[1] - rows.offset[0] : 0) + 8));
  for (int k = N - 1; k >= 0; --k) {
    const double d = p.grid[k + 1] - p.grid[k];
    stageHalfPlanes(rows, k, d, pc.b_max[k], r.controllable[k + 1], hp);
    const Lp2Result hi = maximize(0, 1, hp, kLp);
    // min x over the set is 0 whenever x = 0 is feasible (x ≥ 0 is one of its rows): a 1-D
    // check of the half-planes at x = 0 replaces the second LP on most stages of a path that
    // may stop (measured: 0.6–0.7 of the backward pass's LP time).
    const Lp2Result lo = !hi.feasible ? hi : zeroFeasible(hp) ? Lp2Result{true, true, 0.0, 0.0} : maximize(0, -1, hp, kLp);
    if (!hi.feasible || !lo.feasible) {
      const std::string binding = bindingLimit(rows, k, d, pc.b_max[k], r.controllable[k + 1], hp);
      return fail(Status::Infeasible, k, binding,
                  "no admissible speed at s = " + num(p.grid[k]) + " (gridpoint " + std::to_string(k) + "); binding: " + binding);
    }
    const double xHi = std::min(hi.x, pc.b_max[k]);
    const double xLo = std::clamp(lo.x, 0.0, xHi);
    r.controllable[k] = {xLo, xHi};
  }
  const std::array<double, 2> K0 = r.controllable[0];
  const double tol0 = 1e-9 * std::max(1.0, K0[1]);
  if (b0 > K0[1] + tol0 || b0 < K0[0] - tol0)
    return fail(Status::StartNotControllable, 0, b0 > K0[1] ? "start speed too high" : "start speed too low",
                "start velocity not controllable: sd_start² = " + num(b0) + " is outside the controllable set [" + num(K0[0]) + ", " +
                    num(K0[1]) + "] of ṡ² at s = " + num(p.grid[0]));

  // Forward pass: the greedy step.
  r.b.assign(N + 1, 0.0);
  r.a.assign(N, 0.0);
  double x = std::clamp(b0, K0[0], K0[1]);
  r.b[0] = x;
  for (int k = 0; k < N; ++k) {
    const double d = p.grid[k + 1] - p.grid[k];
    const std::array<double, 2>& Kn = r.controllable[k + 1];
    double ulo = (Kn[0] - x) / (2 * d), uhi = (Kn[1] - x) / (2 * d);
    for (int j = rows.offset[k]; j < rows.offset[k + 1]; ++j) {
      const UxRow w = toUx(rows, j, d);
      const double sc = std::max(std::abs(w.au), std::abs(w.ax));
      if (std::abs(w.au) <= 1e-13 * sc) continue;  // a row on x alone: K_k already respects it
      const double a = (w.hi - w.ax * x) / w.au, b = (w.lo - w.ax * x) / w.au;
      if (w.au > 0) {
        uhi = std::min(uhi, a);
        ulo = std::max(ulo, b);
      } else {
        uhi = std::min(uhi, b);
        ulo = std::max(ulo, a);
      }
    }
    if (ulo > uhi + 1e-7 * std::max({1.0, std::abs(uhi), std::abs(ulo)}))
      return fail(Status::NumericalError, k, "forward pass",
                  "the forward pass found no admissible acceleration at s = " + num(p.grid[k]) + " (gridpoint " +
                      std::to_string(k) + ") although the controllable set is not empty");
    const double xn = std::clamp(x + 2 * d * uhi, Kn[0], Kn[1]);
    r.a[k] = (xn - x) / (2 * d);
    r.b[k + 1] = xn;
    x = xn;
  }
  r.t = toppTimes(r.s, r.b);
  r.duration = r.t.back();
  r.status = Status::Optimal;
  r.message = "optimal: T = " + num(r.duration) + " s (reachability, " + toString(p.scheme) + ", " + std::to_string(N) + " intervals)";
  r.runtime_setup = seconds(t0, t1);
  r.runtime_solve = seconds(t1, Clock::now());
  return r;
}

}  // namespace trajkit::optimize

#include "trajkit/optimize/path_coefficients.hpp"

#include <algorithm>
#include <cmath>

#include "trajkit/core/error.hpp"
#include "trajkit/core/format.hpp"
#include "trajkit/dynamics/rnea.hpp"

namespace trajkit::optimize {
namespace {

constexpr double kBMaxCap = 1e12;  // the LP-boundedness guard of §O4.6

/// Fills PointCoefficients: the path at all points at once (GeometricPath::evalMany), then,
/// with torque limits, three inverse-dynamics calls per point.
struct Evaluator {
  const ToppProblem& p;
  bool torque;
  DynamicsWorkspace ws;
  DynamicsOptions id;  // the problem's gravity/armature, friction off (Coulomb added by hand)
  VecX q, dq, ddq, zero, tau0, tau1;

  explicit Evaluator(const ToppProblem& problem) : p(problem), torque(problem.limits.hasTorque()) {
    const int n = p.path->dof();
    id = p.dynamics;
    id.friction = false;
    zero = VecX::Zero(n);
    if (torque) ws.resize(n);
  }

  /// pc at the parameters pc.s (set by the caller), from the pieces that start there (before =
  /// false) or end there (true).
  void fill(PointCoefficients& pc, bool before) {
    const int n = p.path->dof(), count = pc.size();
    if (before) {
      pc.q.resize(n, count);
      pc.dq.resize(n, count);
      pc.ddq.resize(n, count);
      for (int j = 0; j < count; ++j) {
        p.path->evalBefore(pc.s[j], q, dq, ddq);
        pc.q.col(j) = q;
        pc.dq.col(j) = dq;
        pc.ddq.col(j) = ddq;
      }
    } else {
      p.path->evalMany(pc.s, pc.q, pc.dq, pc.ddq);
    }
    if (!torque) return;
    pc.m.resize(n, count);
    pc.c.resize(n, count);
    pc.g.resize(n, count);
    for (int j = 0; j < count; ++j) torqueCoefficients(pc, j);
  }

  void torqueCoefficients(PointCoefficients& pc, int j) {
    q = pc.q.col(j);
    dq = pc.dq.col(j);
    ddq = pc.ddq.col(j);
    // (§O4.1) g = ID(q, 0, 0), m = ID(q, 0, q′) − g, c = ID(q, q′, q″) − g
    const Robot& robot = *p.robot;
    rnea<double>(robot, q, zero, zero, ws, tau0, id);
    rnea<double>(robot, q, zero, dq, ws, tau1, id);
    pc.m.col(j) = tau1 - tau0;
    rnea<double>(robot, q, dq, ddq, ws, tau1, id);
    pc.c.col(j) = tau1 - tau0;
    if (p.dynamics.friction)  // exact Coulomb term |G|·Tc(sign q′), valid because ṡ > 0
      for (int i = 0; i < robot.dof(); ++i) {
        const Actuator& a = robot.actuators[i];
        const double G = std::abs(a.G);
        if (dq[i] > 0) tau0[i] += G * a.Tc_pos;
        else if (dq[i] < 0) tau0[i] += G * a.Tc_neg;
      }
    pc.g.col(j) = tau0;
  }
};

/// b̄ = min_i (q̇max_i/|q′_i|)² (§O4.2) for the n values at dq.
double velocityBound(const double* dq, const VecX& qd_max) {
  double b = kBMaxCap;
  for (int i = 0; i < qd_max.size(); ++i)
    if (std::isfinite(qd_max[i]) && dq[i] != 0) b = std::min(b, (qd_max[i] / dq[i]) * (qd_max[i] / dq[i]));
  return b;
}

}  // namespace

PathCoefficients computePathCoefficients(const ToppProblem& p) {
  PathCoefficients pc;
  Evaluator ev(p);
  const int K = static_cast<int>(p.grid.size());
  pc.grid.s = p.grid;
  ev.fill(pc.grid, false);  // at s_N eval() gives the last piece, as evalBefore()
  // corners: the gridpoints at the path's corners (validate() checked they are gridpoints)
  const double tolS = 1e-12 * std::max(1.0, std::abs(p.path->sEnd() - p.path->sStart()));
  for (double c : p.path->corners()) {
    const auto it = std::lower_bound(p.grid.begin(), p.grid.end(), c - tolS);
    if (it != p.grid.end() && std::abs(*it - c) <= tolS) pc.corner_k.push_back(static_cast<int>(it - p.grid.begin()));
  }
  for (int k : pc.corner_k) pc.before_corner.s.push_back(p.grid[k]);
  ev.fill(pc.before_corner, true);
  if (p.scheme == ToppScheme::Midpoint) {
    pc.mid.s.resize(K - 1);
    for (int k = 0; k + 1 < K; ++k) pc.mid.s[k] = 0.5 * (p.grid[k] + p.grid[k + 1]);
    ev.fill(pc.mid, false);
  }
  pc.b_max.resize(K);
  for (int k = 0; k < K; ++k) pc.b_max[k] = velocityBound(pc.grid.dq.col(k).data(), p.limits.qd_max);
  for (int k : pc.corner_k) pc.b_max[k] = 0;
  return pc;
}

namespace {

struct Bounds {
  VecX lo, hi;
};

/// Per-joint bounds of a family; empty when the family has no finite bound.
Bounds accelerationBounds(const PathLimits& l, int n) {
  if (l.qdd_max.size() == 0 && l.qdd_min.size() == 0) return {};
  Bounds b{VecX::Constant(n, -INFINITY), VecX::Constant(n, INFINITY)};
  if (l.qdd_max.size()) b.hi = l.qdd_max;
  if (l.qdd_min.size()) b.lo = l.qdd_min;
  else if (l.qdd_max.size()) b.lo = -l.qdd_max;
  return b;
}
Bounds torqueBounds(const PathLimits& l, int n) {
  if (!l.hasTorque()) return {};
  Bounds b{VecX::Constant(n, -INFINITY), VecX::Constant(n, INFINITY)};
  if (l.tau_max.size()) b.hi = l.tau_max;
  if (l.tau_min.size()) b.lo = l.tau_min;
  else if (l.tau_max.size()) b.lo = -l.tau_max;
  return b;
}

/// max(1, |lo|, |hi|) over the finite bounds: the size a row's coefficients are compared with.
double boundScale(double lo, double hi) {
  double scale = 1.0;
  if (std::isfinite(lo)) scale = std::max(scale, std::abs(lo));
  if (std::isfinite(hi)) scale = std::max(scale, std::abs(hi));
  return scale;
}

/// A row without (a, b) terms is left out when it admits 0, else BadInput.
[[gnu::noinline]] void checkEmptyRow(RowKind kind, int joint, double s, double lo, double hi) {
  if (lo <= 0 && 0 <= hi) return;
  throwBadInput(std::string(kind == RowKind::Torque ? "torque" : "acceleration") + " limit of joint " + std::to_string(joint + 1) +
                " excluded at s = " + formatNumber(s) + ": the bound [" + formatNumber(lo) + ", " + formatNumber(hi) +
                "] does not contain 0 and no speed can change that");
}

}  // namespace

StageRowGenerator::StageRowGenerator(const PathCoefficients& pc, const ToppProblem& p)
    : pc_(pc), p_(p), n_(p.path->dof()), N_(pc.grid.size() - 1), scheme_(p.scheme) {
  const Bounds acc = accelerationBounds(p.limits, n_), trq = torqueBounds(p.limits, n_);
  acc_ = acc.lo.size() > 0;
  trq_ = trq.lo.size() > 0;
  accLo_ = acc.lo;
  accHi_ = acc.hi;
  trqLo_ = trq.lo;
  trqHi_ = trq.hi;
  auto bounded = [&](const Bounds& b, std::vector<int>& joints) {
    for (int i = 0; i < b.lo.size(); ++i)
      if (std::isfinite(b.lo[i]) || std::isfinite(b.hi[i])) joints.push_back(i);
  };
  bounded(acc, accJoints_);
  bounded(trq, trqJoints_);
  accScale_.assign(n_, 1.0);
  for (Eigen::Index i = 0; i < acc.lo.size(); ++i) accScale_[i] = boundScale(acc.lo[i], acc.hi[i]);
  const int families = (acc_ ? 1 : 0) + (trq_ ? 1 : 0);
  switch (scheme_) {
    case ToppScheme::Midpoint: max_ = n_ * (families + (acc_ ? 2 : 0)); break;
    case ToppScheme::Interpolation: max_ = 2 * families * n_; break;
    case ToppScheme::Collocation: max_ = families * n_; break;
  }
}

template <bool torque>
int StageRowGenerator::family(const PointCoefficients& at, int j, double d, At where, UxRow* out, RowTag* tags) const {
  constexpr RowKind kind = torque ? RowKind::Torque : RowKind::Acceleration;
  const double* M = (torque ? at.m : at.dq).col(j).data();
  const double* C = (torque ? at.c : at.ddq).col(j).data();
  const double* g = torque ? at.g.col(j).data() : nullptr;
  const double* lo = (torque ? trqLo_ : accLo_).data();
  const double* hi = (torque ? trqHi_ : accHi_).data();
  // the multiple of q″ (or c) in the u coefficient (§O4.4, UxRow)
  const double cu = where == At::Start ? 0.0 : where == At::End ? 2 * d : d;
  int count = 0;
  for (int i : torque ? trqJoints_ : accJoints_) {
    UxRow r{M[i] + cu * C[i], C[i], lo[i], hi[i]};
    double scale = accScale_[i];
    if constexpr (torque) {
      r.lo -= g[i];
      r.hi -= g[i];
      scale = boundScale(r.lo, r.hi);
    }
    if (std::max(std::abs(r.au), std::abs(r.ax)) <= 1e-14 * scale) [[unlikely]] {
      checkEmptyRow(kind, i, at.s[j], r.lo, r.hi);
      continue;
    }
    if (tags) tags[count] = {kind, i, at.s[j]};
    out[count++] = r;
  }
  return count;
}

int StageRowGenerator::point(const PointCoefficients& at, int j, double d, At where, UxRow* out, RowTag* tags) const {
  int count = 0;
  if (acc_) count += family<false>(at, j, d, where, out, tags);
  if (trq_) count += family<true>(at, j, d, where, out + count, tags ? tags + count : nullptr);
  return count;
}

std::pair<const PointCoefficients*, int> StageRowGenerator::endPoint(int k) const {
  const auto c = std::find(pc_.corner_k.begin(), pc_.corner_k.end(), k + 1);
  if (c != pc_.corner_k.end()) return {&pc_.before_corner, static_cast<int>(c - pc_.corner_k.begin())};
  return {&pc_.grid, k + 1};
}

int StageRowGenerator::rows(int k, UxRow* out, RowTag* tags) const {
  const double d = p_.grid[k + 1] - p_.grid[k];
  auto tagsAt = [&](int count) { return tags ? tags + count : nullptr; };
  int count = 0;
  if (scheme_ == ToppScheme::Midpoint) {
    count += point(pc_.mid, k, d, At::Mid, out, tags);
    // q̈ also at both gridpoints, with the interval's (a_k, b_k) and (a_k, b_{k+1}) as the time
    // law has them: the midpoint row bounds only the mean q̈ of the interval, and on a
    // rest-to-rest spline q̈ = q′a + q″b at the ends of the first and last intervals
    // exceeded q̈max by up to 1.99× [measured on the clamped spline, K = 100…1000].
    // Torque rows stay at the midpoint only (the §O7 midpoint tables).
    if (acc_) {
      count += family<false>(pc_.grid, k, d, At::Start, out + count, tagsAt(count));
      const auto [end, j] = endPoint(k);
      count += family<false>(*end, j, d, At::End, out + count, tagsAt(count));
    }
    return count;
  }
  count += point(pc_.grid, k, d, At::Start, out, tags);
  if (scheme_ == ToppScheme::Interpolation) {
    const auto [end, j] = endPoint(k);
    count += point(*end, j, d, At::End, out + count, tagsAt(count));
  }
  return count;
}

void checkStaticTorques(const PathCoefficients& pc, const ToppProblem& p) {
  if (!p.limits.hasTorque()) return;
  const int n = p.path->dof();
  const Bounds trq = torqueBounds(p.limits, n);
  for (int k = 0; k < pc.grid.size(); ++k)
    for (int i = 0; i < n; ++i) {
      const double g = pc.grid.g(i, k);
      if (g > trq.hi[i] || g < trq.lo[i])
        throwBadInput("the static torque of joint " + std::to_string(i + 1) + " at s = " + formatNumber(pc.grid.s[k]) + " (gridpoint " +
                      std::to_string(k) + ") is " + formatNumber(g) + " N·m, beyond its limits [" + formatNumber(trq.lo[i]) + ", " +
                      formatNumber(trq.hi[i]) + "]: the robot cannot hold the path there");
    }
}

StageRows buildStageRows(const PathCoefficients& pc, const ToppProblem& p) {
  checkStaticTorques(pc, p);
  const StageRowGenerator gen(pc, p);
  const int N = gen.intervals();
  StageRows rows;
  rows.offset.reserve(N + 1);
  for (auto* v : {&rows.alpha, &rows.beta, &rows.lo, &rows.hi}) v->reserve(static_cast<std::size_t>(gen.maxRows()) * N);
  rows.tag.reserve(static_cast<std::size_t>(gen.maxRows()) * N);
  std::vector<UxRow> ux(gen.maxRows());
  std::vector<RowTag> tags(gen.maxRows());
  for (int k = 0; k < N; ++k) {
    rows.offset.push_back(static_cast<int>(rows.alpha.size()));
    const double d = p.grid[k + 1] - p.grid[k];
    const int count = gen.rows(k, ux.data(), tags.data());
    for (int j = 0; j < count; ++j) {
      const double beta = ux[j].au / (2 * d);  // au = 2Δβ, ax = α + β
      rows.alpha.push_back(ux[j].ax - beta);
      rows.beta.push_back(beta);
      rows.lo.push_back(ux[j].lo);
      rows.hi.push_back(ux[j].hi);
      rows.tag.push_back(tags[j]);
    }
  }
  rows.offset.push_back(static_cast<int>(rows.alpha.size()));
  return rows;
}

}  // namespace trajkit::optimize

#include "trajkit/optimize/topp_trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "trajkit/core/error.hpp"

namespace trajkit::optimize {
namespace {

/// Interval k containing t (t_k ≤ t < t_{k+1}), clamped to 0..N−1.
int intervalAt(const ToppResult& r, double t) {
  const auto it = std::upper_bound(r.t.begin(), r.t.end(), t);
  return std::clamp(static_cast<int>(it - r.t.begin()) - 1, 0, static_cast<int>(r.t.size()) - 2);
}

/// The joint state at the phase state (s, ṡ, s̈) inside interval k (the piece before s_{k+1}
/// at its right end, so that corners use the right one-sided derivatives).
struct StateEval {
  const ToppProblem& p;
  VecX q, dq, ddq, qd, qdd, tau;
  DynamicsWorkspace ws;
  void at(int k, double s, double sd, double sdd, bool torque) {
    if (s >= p.grid[k + 1]) p.path->evalBefore(s, q, dq, ddq);
    else p.path->eval(s, q, dq, ddq);
    qd = dq * sd;                   // q̇ = q′ṡ
    qdd = dq * sdd + ddq * sd * sd; // q̈ = q′s̈ + q″ṡ²   (§O4.1)
    if (torque) toppInverseDynamics(p, q, qd, qdd, ws, tau);
  }
};

void phaseInInterval(const ToppResult& r, int k, double tau, double& s, double& sd, double& sdd) {
  const double r0 = std::sqrt(std::max(r.b[k], 0.0));
  sdd = r.a[k];
  sd = std::max(0.0, r0 + r.a[k] * tau);
  s = std::clamp(r.s[k] + r0 * tau + 0.5 * r.a[k] * tau * tau, r.s[k], r.s[k + 1]);  // (§O4.8)
}

}  // namespace

void toppPhaseState(const ToppResult& r, double t, double& s, double& sd, double& sdd) {
  t = std::clamp(t, 0.0, r.duration);
  const int k = intervalAt(r, t);
  if (t >= r.t[k + 1]) {  // the very end
    s = r.s[k + 1];
    sd = std::sqrt(std::max(r.b[k + 1], 0.0));
    sdd = r.a[k];
    return;
  }
  phaseInInterval(r, k, t - r.t[k], s, sd, sdd);
}

ToppTrajectory sampleToppTrajectory(const ToppProblem& p, const ToppResult& r, double dt) {
  if (!r.ok()) throwNumerical("no trajectory: the path timing did not succeed (" + r.message + ")");
  if (!(dt > 0)) throwBadInput("sample_dt must be positive");
  std::vector<double> times(r.t.begin(), r.t.end());
  const long steps = static_cast<long>(std::floor(r.duration / dt + 1e-9));
  for (long i = 0; i <= steps; ++i) times.push_back(std::min(i * dt, r.duration));
  std::sort(times.begin(), times.end());
  std::vector<double> merged;
  for (double t : times)
    if (merged.empty() || t - merged.back() > 1e-9 * dt) merged.push_back(t);
    else if (std::binary_search(r.t.begin(), r.t.end(), t)) merged.back() = t;  // keep the gridpoint time exactly
  const int n = p.path->dof();
  const bool torque = p.robot != nullptr;
  const Eigen::Index m = static_cast<Eigen::Index>(merged.size());
  ToppTrajectory out;
  out.t.resize(m);
  out.s.resize(m);
  out.sd.resize(m);
  out.q.resize(m, n);
  out.qd.resize(m, n);
  out.qdd.resize(m, n);
  if (torque) out.tau.resize(m, n);
  StateEval ev{p, {}, {}, {}, {}, {}, {}, {}};
  for (Eigen::Index i = 0; i < m; ++i) {
    const double t = merged[i];
    int k = intervalAt(r, t);
    double s, sd, sdd;
    if (t >= r.t[k + 1]) {
      s = r.s[k + 1];
      sd = std::sqrt(std::max(r.b[k + 1], 0.0));
      sdd = r.a[k];
    } else {
      phaseInInterval(r, k, t - r.t[k], s, sd, sdd);
    }
    ev.at(k, s, sd, sdd, torque);
    out.t[i] = t;
    out.s[i] = s;
    out.sd[i] = sd;
    out.q.row(i) = ev.q.transpose();
    out.qd.row(i) = ev.qd.transpose();
    out.qdd.row(i) = ev.qdd.transpose();
    if (torque) out.tau.row(i) = ev.tau.transpose();
  }
  return out;
}

ToppLimitRatios toppLimitRatios(const ToppProblem& p, const ToppResult& r, int per_interval) {
  const int n = p.path->dof();
  const PathLimits& l = p.limits;
  const bool torque = p.robot != nullptr;
  ToppLimitRatios out;
  out.per_interval = per_interval;
  const VecX nan = VecX::Constant(n, NAN);
  out.qd_points = out.qd_between = out.qdd_points = out.qdd_between = nan;
  if (torque) out.tau_points = out.tau_between = nan;
  if (!r.ok()) return out;
  auto bound = [n](const VecX& lo, const VecX& hi, bool negate, VecX& L, VecX& H) {
    H = hi.size() ? hi : VecX::Constant(n, INFINITY);
    L = lo.size() ? lo : (hi.size() && negate ? VecX(-hi) : VecX::Constant(n, -INFINITY));
  };
  VecX aLo, aHi, tLo, tHi;
  bound(l.qdd_min, l.qdd_max, true, aLo, aHi);
  bound(l.tau_min, l.tau_max, true, tLo, tHi);
  auto ratio = [](double v, double lo, double hi) {
    if (v >= 0) return std::isfinite(hi) && hi > 0 ? v / hi : NAN;
    return std::isfinite(lo) && lo < 0 ? v / lo : NAN;
  };
  auto update = [](double& target, double value) {
    if (std::isnan(value)) return;
    if (std::isnan(target) || value > target) target = value;
  };
  StateEval ev{p, {}, {}, {}, {}, {}, {}, {}};
  auto record = [&](VecX& qdR, VecX& qddR, VecX& tauR) {
    for (int i = 0; i < n; ++i) {
      if (l.qd_max.size() && std::isfinite(l.qd_max[i])) update(qdR[i], std::abs(ev.qd[i]) / l.qd_max[i]);
      update(qddR[i], ratio(ev.qdd[i], aLo[i], aHi[i]));
      if (torque) update(tauR[i], ratio(ev.tau[i], tLo[i], tHi[i]));
    }
  };
  const int N = static_cast<int>(r.s.size()) - 1;
  // the limits as reported where no limit applies are NaN; a limit that exists starts at 0
  auto zeroWhereLimited = [&](VecX& v, const VecX& hi, const VecX& lo) {
    for (int i = 0; i < n; ++i)
      if ((hi.size() && std::isfinite(hi[i])) || (lo.size() && std::isfinite(lo[i]))) v[i] = 0;
  };
  zeroWhereLimited(out.qd_points, l.qd_max, VecX());
  zeroWhereLimited(out.qd_between, l.qd_max, VecX());
  zeroWhereLimited(out.qdd_points, aHi, aLo);
  zeroWhereLimited(out.qdd_between, aHi, aLo);
  if (torque) {
    zeroWhereLimited(out.tau_points, tHi, tLo);
    zeroWhereLimited(out.tau_between, tHi, tLo);
  }
  for (int k = 0; k < N; ++k) {
    const double r0 = std::sqrt(std::max(r.b[k], 0.0)), r1 = std::sqrt(std::max(r.b[k + 1], 0.0));
    // both ends of interval k with its s̈ = a_k: the gridpoint values of either side
    ev.at(k, r.s[k], r0, r.a[k], torque);
    record(out.qd_points, out.qdd_points, out.tau_points);
    ev.at(k, r.s[k + 1], r1, r.a[k], torque);
    record(out.qd_points, out.qdd_points, out.tau_points);
    const double dt = r.t[k + 1] - r.t[k];
    for (int j = 1; j < per_interval; ++j) {
      double s, sd, sdd;
      phaseInInterval(r, k, dt * j / per_interval, s, sd, sdd);
      ev.at(k, s, sd, sdd, torque);
      record(out.qd_between, out.qdd_between, out.tau_between);
    }
  }
  return out;
}

}  // namespace trajkit::optimize

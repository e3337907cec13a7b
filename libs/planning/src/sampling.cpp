// Sampling at the servo period (§S5.2 [IMPL] SamplingMode) and the coarse/fine scheme (§S6.3).
#include "trajkit/planning/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "trajkit/core/error.hpp"

namespace trajkit {
namespace {

void checkDt(double dt, const char* name) {
  if (!(std::isfinite(dt) && dt > 0))
    throwBadInput(std::string(name) + " must be positive and finite, got " + std::to_string(dt),
                  {"", 0, 0, name});
}

SampledTrajectory sampleAt(const StateFunction& f, int dim, const std::vector<double>& times) {
  SampledTrajectory out;
  const auto n = static_cast<Eigen::Index>(times.size());
  out.t.resize(n);
  out.q.resize(n, dim);
  out.qd.resize(n, dim);
  out.qdd.resize(n, dim);
  VecX q(dim), qd(dim), qdd(dim);
  for (Eigen::Index k = 0; k < n; ++k) {
    f(times[k], q, qd, qdd);
    if (q.size() != dim || qd.size() != dim || qdd.size() != dim)
      throwNumerical("sampling: the state function changed the dimension");
    if (!q.allFinite() || !qd.allFinite() || !qdd.allFinite())
      throwNumerical("sampling: non-finite state at t = " + std::to_string(times[k]));
    out.t[k] = times[k];
    out.q.row(k) = q.transpose();
    out.qd.row(k) = qd.transpose();
    out.qdd.row(k) = qdd.transpose();
  }
  return out;
}

}  // namespace

SampledTrajectory sampleFixedRate(const StateFunction& f, int dim, double t0, double t1,
                                  double dt) {
  checkDt(dt, "dt");
  if (!(std::isfinite(t0) && std::isfinite(t1) && t1 >= t0))
    throwBadInput("sampling interval must satisfy t0 <= t1");
  // Times are computed as t₀ + k·Δt from the integer k, so they are exact multiples of Δt
  // (T-J8) and do not drift; the overshoot r across a switch is implicit.
  const auto K = static_cast<long>(std::ceil((t1 - t0) / dt - 1e-9));
  std::vector<double> times;
  times.reserve(K + 1);
  for (long k = 0; k <= K; ++k) times.push_back(t0 + k * dt);
  return sampleAt(f, dim, times);
}

std::vector<double> bookSampleTimes(const std::vector<double>& switches, double dt) {
  checkDt(dt, "dt");
  if (switches.size() < 2) throwBadInput("book sampling needs at least one segment");
  std::vector<double> times{switches.front()};
  for (size_t j = 0; j + 1 < switches.size(); ++j) {
    const double a = switches[j], b = switches[j + 1];
    if (!(b > a)) throwBadInput("book sampling: switch times must increase strictly");
    // §4.4.1 step 3: t := t + Δ if t + Δ ≤ T − τ, else t := T − τ (a shortened last step).
    for (long k = 1;; ++k) {
      const double t = a + k * dt;
      if (t >= b - 1e-9 * dt) break;
      times.push_back(t);
    }
    times.push_back(b);  // the switch sample, emitted once (old P and new P agree there)
  }
  return times;
}

SampledTrajectory sampleBook(const StateFunction& f, int dim, const std::vector<double>& switches,
                             double dt) {
  return sampleAt(f, dim, bookSampleTimes(switches, dt));
}

StateFunction stateFunction(const Trajectory& traj) {
  return [&traj](double t, VecX& q, VecX& qd, VecX& qdd) {
    JointState s = traj.state(t);
    q = std::move(s.q);
    qd = std::move(s.qd);
    qdd = std::move(s.qdd);
  };
}

SampledTrajectory sample(const Trajectory& traj, double dt, SamplingMode mode) {
  if (traj.empty()) throwBadInput("cannot sample an empty trajectory");
  const StateFunction f = stateFunction(traj);
  if (mode == SamplingMode::Book) return sampleBook(f, traj.dof(), traj.switchTimes(), dt);
  return sampleFixedRate(f, traj.dof(), traj.startTime(), traj.endTime(), dt);
}

SampledTrajectory refineCoarseFine(const SampledTrajectory& coarse, double fineDt) {
  checkDt(fineDt, "fine_dt");
  const Eigen::Index n = coarse.t.size();
  if (n == 0) throwBadInput("coarse/fine: no coarse samples");
  const Eigen::Index dim = coarse.q.cols();
  std::vector<double> times;
  std::vector<VecX> qs, slopes;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double tk = coarse.t[k];
    VecX slope = VecX::Zero(dim);  // before the second coarse sample: at rest
    if (k > 0) {
      const double h = tk - coarse.t[k - 1];
      if (!(h > 0)) throwBadInput("coarse/fine: coarse times must increase strictly");
      slope = (coarse.q.row(k) - coarse.q.row(k - 1)).transpose() / h;
    }
    const VecX qk = coarse.q.row(k).transpose();
    const double tNext = k + 1 < n ? coarse.t[k + 1] : tk;  // the last sample alone
    for (long j = 0;; ++j) {
      const double t = tk + j * fineDt;
      if (j > 0 && t >= tNext - 1e-9 * fineDt) break;
      // §S6.3: q_k + (q_k − q_{k−1})(t − t_k)/(t_k − t_{k−1}) — extrapolation, no look-ahead
      times.push_back(t);
      qs.push_back(qk + slope * (t - tk));
      slopes.push_back(slope);
      if (k + 1 == n) break;
    }
  }
  SampledTrajectory out;
  const auto m = static_cast<Eigen::Index>(times.size());
  out.t.resize(m);
  out.q.resize(m, dim);
  out.qd.resize(m, dim);
  out.qdd = MatX::Zero(m, dim);
  for (Eigen::Index i = 0; i < m; ++i) {
    out.t[i] = times[i];
    out.q.row(i) = qs[i].transpose();
    out.qd.row(i) = slopes[i].transpose();
  }
  return out;
}

SampledTrajectory sampleCoarseFine(const StateFunction& f, int dim, double t0, double t1,
                                   const CoarseFineOptions& options) {
  checkDt(options.coarse_dt, "coarse_dt");
  checkDt(options.fine_dt, "fine_dt");
  if (options.fine_dt > options.coarse_dt)
    throwBadInput("coarse/fine: fine_dt must not exceed coarse_dt");
  return refineCoarseFine(sampleFixedRate(f, dim, t0, t1, options.coarse_dt), options.fine_dt);
}

}  // namespace trajkit

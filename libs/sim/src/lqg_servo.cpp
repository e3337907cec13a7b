// LQG joint servo: design on the ZOH-discretised linearisation, the sampled controller, and the
// Monte Carlo check in the nonlinear simulator (see lqg_servo.hpp for the equations).
#include "trajkit/sim/lqg_servo.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <string>

#include "trajkit/control/c2d.hpp"
#include "trajkit/control/kalman.hpp"
#include "trajkit/control/linearise.hpp"
#include "trajkit/control/lqr.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/sim/simulate.hpp"

namespace trajkit {
namespace {

std::string shape(const MatX& M) { return std::to_string(M.rows()) + "x" + std::to_string(M.cols()); }

void requireMatrix(const MatX& M, Eigen::Index size, const char* what) {
  if (M.rows() != size || M.cols() != size)
    throwBadInput(std::string("designLqgServo: ") + what + " must be " + std::to_string(size) + "x" +
                  std::to_string(size) + ", got " + shape(M));
  if (!M.allFinite()) throwBadInput(std::string("designLqgServo: ") + what + " must be finite");
}

/// One σ per joint, each finite and > 0 (strict) or ≥ 0.
void requireSigmas(const VecX& s, Eigen::Index n, const std::string& who, const char* what, bool strict,
                   const char* why) {
  if (s.size() != n)
    throwBadInput(who + ": " + what + " has " + std::to_string(s.size()) + " entries for a robot with " +
                  std::to_string(n) + " joints");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!std::isfinite(s[i]) || (strict ? !(s[i] > 0) : s[i] < 0))
      throwBadInput(who + ": " + what + "[" + std::to_string(i) + "] = " + std::to_string(s[i]) + ", expected " +
                    (strict ? "a finite value > 0" : "a finite value >= 0") + why);
}

}  // namespace

LqgServoDesign designLqgServo(const Robot& robot, const VecX& q0, double Ts, const MatX& Q, const MatX& R,
                              const LqgServoNoise& noise, const DynamicsOptions& dynamics) {
  const Eigen::Index n = robot.dof();
  if (n == 0) throwBadInput("designLqgServo: the robot has no joints");
  if (q0.size() != n)
    throwBadInput("designLqgServo: q0 has " + std::to_string(q0.size()) + " entries for a robot with " +
                  std::to_string(n) + " joints");
  if (!q0.allFinite()) throwBadInput("designLqgServo: q0 must be finite");
  if (!(Ts > 0) || !std::isfinite(Ts))
    throwBadInput("designLqgServo: the control period Ts must be finite and > 0, got " + std::to_string(Ts));
  requireMatrix(Q, 2 * n, "the state weight Q (on [q - q0; qd])");
  requireMatrix(R, n, "the torque weight R");
  requireSigmas(noise.position_std, n, "designLqgServo", "position_std", true, " (the filter needs R_n > 0)");
  requireSigmas(noise.torque_std, n, "designLqgServo", "torque_std", true,
                " (the torque noise must excite every mode)");

  LqgServoDesign d;
  d.q0 = q0;
  d.Ts = Ts;
  d.noise = noise;
  d.dynamics = dynamics;
  const control::RobotLinearisation lin = control::lineariseAtRest(robot, q0, dynamics);
  d.tau0 = lin.u0;
  const control::Discretization dz = control::c2d(lin.sys.A, lin.sys.B, Ts);  // (F.24)
  d.Phi = dz.Phi;
  d.Gamma = dz.Gamma;
  d.C = lin.sys.C;
  const control::LqrResult lq = control::dlqr(d.Phi, d.Gamma, Q, R);  // (G.40)
  d.K = lq.K;
  d.S = lq.S;
  d.regulatorPoles = lq.poles;
  d.regulatorSummary = lq.summary;
  // The torque noise is held over the period like the control: Q_n = Γ diag(σ_τ²) Γᵀ exactly.
  d.Qn = d.Gamma * noise.torque_std.array().square().matrix().asDiagonal() * d.Gamma.transpose();
  d.Rn = noise.position_std.array().square().matrix().asDiagonal();
  const control::KalmanSteadyState kf = control::steadyStateKalman(d.Phi, d.C, d.Qn, d.Rn);  // dual DARE (H)
  d.Kf = kf.Kf;
  d.G = kf.G;
  d.P = kf.SigmaFiltered;
  d.Sigma = kf.Sigma;
  d.estimatorPoles = kf.poles;
  d.estimatorSummary = kf.summary;
  d.closedLoopPoles = Eigen::EigenSolver<MatX>(lqgServoClosedLoopMatrix(d), false).eigenvalues();
  return d;
}

MatX lqgServoClosedLoopMatrix(const LqgServoDesign& d) {
  const Eigen::Index m = d.Phi.rows();
  const MatX I = MatX::Identity(m, m);
  const MatX F = d.Phi - d.Gamma * d.K;
  const MatX KfC = d.Kf * d.C;
  MatX Acl(2 * m, 2 * m);
  Acl << d.Phi - d.Gamma * d.K * KfC, -d.Gamma * d.K * (I - KfC), F * KfC, F * (I - KfC);
  return Acl;
}

LqgServoController::LqgServoController(LqgServoDesign design, LqgServoNoise noise, unsigned seed)
    : d_(std::move(design)), sigmaQ_(std::move(noise.position_std)), sigmaTau_(std::move(noise.torque_std)),
      seed_(seed) {
  const Eigen::Index n = d_.q0.size();
  if (n == 0 || d_.K.rows() != n || d_.K.cols() != 2 * n || d_.Kf.rows() != 2 * n || d_.Kf.cols() != n ||
      d_.Phi.rows() != 2 * n || d_.Gamma.cols() != n || d_.tau0.size() != n)
    throwBadInput("LqgServoController: the design is empty or inconsistent (use designLqgServo)");
  requireSigmas(sigmaQ_, n, "LqgServoController", "position_std", false, "");
  requireSigmas(sigmaTau_, n, "LqgServoController", "torque_std", false, "");
}

void LqgServoController::reset() {
  rng_.seed(seed_);
  normal_.reset();  // drop a cached second deviate, so that every run replays the same sequence
  started_ = false;
  log_.clear();
}

void LqgServoController::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  const Eigen::Index n = q.size();
  if (n != d_.q0.size() || qd.size() != n)
    throwBadInput("LqgServoController: the state has " + std::to_string(n) + " joints, the design " +
                  std::to_string(d_.q0.size()));
  VecX y = q - d_.q0;
  for (Eigen::Index i = 0; i < n; ++i) y[i] += sigmaQ_[i] * normal_(rng_);
  if (!started_) {  // x̂_0 = [y_0; 0]: the first measurement starts the estimate (at rest)
    xhat_ = VecX::Zero(2 * n);
    xhat_.head(n) = y;
    started_ = true;
  }
  xhat_ += d_.Kf * (y - d_.C * xhat_);  // correction x̂_{k|k}
  const VecX u = -d_.K * xhat_;
  VecX w(n);
  for (Eigen::Index i = 0; i < n; ++i) w[i] = sigmaTau_[i] * normal_(rng_);
  tau = d_.tau0 + u + w;
  VecX x(2 * n);
  x << q - d_.q0, qd;
  log_.push_back({t, q, qd, tau, d_.q0 + xhat_.head(n), x - xhat_});
  xhat_ = d_.Phi * xhat_ + d_.Gamma * u;  // prediction x̂_{k+1}
}

LqgServoResponse lqgServoResponse(const std::vector<LqgServoSample>& log, const VecX& q0, const VecX& offset,
                                  double band) {
  if (log.empty()) throwBadInput("lqgServoResponse: the log is empty");
  if (offset.size() != q0.size() || log.front().q.size() != q0.size())
    throwBadInput("lqgServoResponse: q0, offset and the logged q must have the same size");
  if (!offset.allFinite() || offset.cwiseAbs().maxCoeff() == 0)
    throwBadInput("lqgServoResponse: expected a finite, non-zero initial offset (the response is measured against it)");
  if (!(band > 0 && band < 1)) throwBadInput("lqgServoResponse: the settling band must be in (0, 1)");
  LqgServoResponse r;
  const Eigen::Index n = q0.size();
  r.overshoot_pct.resize(n);
  r.final_error.resize(n);
  const double maxOffset = offset.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double ref = offset[i] != 0 ? std::abs(offset[i]) : maxOffset;
    const double sign = offset[i] > 0 ? 1.0 : offset[i] < 0 ? -1.0 : 0.0;
    double settle = log.front().t, over = 0;
    bool inside = true;
    for (const LqgServoSample& s : log) {
      const double dev = s.q[i] - q0[i];
      if (std::abs(dev) > band * ref) {
        settle = s.t;  // last time outside the band; settled from the next sample on
        inside = false;
      } else if (!inside) {
        inside = true;
        settle = s.t;
      }
      over = std::max(over, sign != 0 ? -sign * dev : std::abs(dev));
    }
    if (!inside) r.settled = false;
    r.settling_time.push_back(inside ? std::optional<double>(settle) : std::nullopt);
    r.overshoot_pct[i] = 100.0 * over / ref;
    r.final_error[i] = std::abs(log.back().q[i] - q0[i]);
  }
  return r;
}

LqgServoSummary runLqgServoMonteCarlo(const Robot& robot, const LqgServoDesign& design, const VecX& offset,
                                      const LqgServoOptions& options) {
  const Eigen::Index n = robot.dof();
  if (design.q0.size() != n || design.Phi.rows() != 2 * n)
    throwBadInput("runLqgServoMonteCarlo: the design is for " + std::to_string(design.q0.size()) +
                  " joints, the robot has " + std::to_string(n));
  if (offset.size() != n || !offset.allFinite() || offset.cwiseAbs().maxCoeff() == 0)
    throwBadInput("runLqgServoMonteCarlo: expected a finite, non-zero initial offset with " + std::to_string(n) +
                  " entries (the response is measured against it)");
  if (!(options.duration > 0) || !std::isfinite(options.duration))
    throwBadInput("runLqgServoMonteCarlo: duration must be finite and > 0");
  if (!(options.integrator_step >= 0) || !std::isfinite(options.integrator_step))
    throwBadInput("runLqgServoMonteCarlo: integrator_step must be >= 0 (0 selects Ts / 5)");
  if (options.runs < 2) throwBadInput("runLqgServoMonteCarlo: expected at least 2 runs, got " + std::to_string(options.runs));
  if (!(options.settling_band > 0 && options.settling_band < 1))
    throwBadInput("runLqgServoMonteCarlo: settling_band must be in (0, 1)");

  SimulationOptions o;
  o.duration = options.duration;
  o.integrator = Integrator::RK4;
  o.step = options.integrator_step > 0 ? options.integrator_step : design.Ts / 5;
  o.control_period = design.Ts;
  o.log_period = options.duration;  // the controller keeps its own log at every control instant
  o.dynamics = design.dynamics;
  SimulationInput in;
  in.q0 = design.q0 + offset;
  in.qd0 = VecX::Zero(n);

  LqgServoSummary out;
  auto run = [&](const LqgServoNoise& noise, unsigned s) {
    LqgServoController c(design, noise, s);
    const SimulationResult r = simulate(robot, c, in, o);
    if (!r.ok()) throwNumerical(std::string("simulation stopped (") + toString(r.status) + "): " + r.message);
    out.simulation_wall_time += r.summary.wall_time;
    return c.log();
  };
  // Noise-free response: the deterministic LQG transient (the filter starts at x̂ = [y_0; 0]).
  out.nominal_log = run({VecX::Zero(n), VecX::Zero(n)}, 0);
  out.response = lqgServoResponse(out.nominal_log, design.q0, offset, options.settling_band);

  // Monte Carlo: x − x̂_{k|k} at the last control instant (independent across runs) and pooled
  // over the second half of every run (correlated in time: informative only).
  LqgServoMonteCarlo& mc = out.monte_carlo;
  const int runs = options.runs;
  const Eigen::Index m = 2 * n;
  MatX endCov = MatX::Zero(m, m), avgCov = MatX::Zero(m, m);
  long avgCount = 0;
  VecX endPosSq = VecX::Zero(n);
  double endTime = 0;
  for (int k = 0; k < runs; ++k) {
    std::vector<LqgServoSample> log = run(design.noise, options.seed + static_cast<unsigned>(k));
    const LqgServoSample& last = log.back();
    endTime = last.t;
    endCov += last.error * last.error.transpose();
    endPosSq += (last.q - design.q0).array().square().matrix();
    for (std::size_t j = log.size() / 2; j < log.size(); ++j) {
      avgCov += log[j].error * log[j].error.transpose();
      ++avgCount;
    }
    if (k == 0) out.first_run_log = std::move(log);
  }
  endCov /= runs;
  avgCov /= static_cast<double>(avgCount);
  const VecX pd = design.P.diagonal();
  mc.runs = runs;
  mc.seed = options.seed;
  mc.time = endTime;
  mc.empirical_covariance = endCov;
  mc.predicted_diag = pd;
  mc.empirical_diag = endCov.diagonal();
  mc.ratio = endCov.diagonal().cwiseQuotient(pd);
  mc.time_averaged_covariance = avgCov;
  mc.time_averaged_ratio = avgCov.diagonal().cwiseQuotient(pd);
  mc.time_averaged_samples = avgCount;
  // The zero-mean sample variance of N Gaussian samples has relative std sqrt(2/N).
  mc.tolerance = 3.0 * std::sqrt(2.0 / runs);
  mc.pass = ((mc.ratio.array() - 1.0).abs() <= mc.tolerance).all();
  mc.rms_position_error_end = (endPosSq / runs).cwiseSqrt();
  return out;
}

}  // namespace trajkit

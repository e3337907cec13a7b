// LQG joint servo (sim/lqg_servo.hpp): separation principle on the hand-assembled closed loop,
// the DARE and filter identities, the nonlinear closed loop at and near q₀, second-order
// agreement of the linear discrete model with the simulator, the Monte Carlo covariance check,
// and bad input.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <iostream>

#include "sim_test_robots.hpp"
#include "trajkit/control/linalg.hpp"
#include "trajkit/control/linearise.hpp"
#include "trajkit/dynamics/forward_dynamics.hpp"
#include "trajkit/dynamics/rnea.hpp"
#include "trajkit/sim/lqg_servo.hpp"
#include "trajkit/sim/simulate.hpp"

namespace trajkit {
namespace {

constexpr double kDeg = M_PI / 180;

struct ServoCase {
  Robot robot;
  VecX q0;
  double Ts = 0.005;
  MatX Q, R;
  LqgServoNoise noise;
};

DynamicsOptions noFriction() {
  DynamicsOptions o;
  o.friction = false;  // Coulomb friction has no linearisation at rest
  return o;
}

/// problems/design/planar2r_servo.yaml
ServoCase planarCase() {
  ServoCase c;
  c.robot = simtest::planar2r();
  c.q0 = Eigen::Vector2d(30 * kDeg, 45 * kDeg);
  c.Q = Eigen::Vector4d(1000, 1000, 10, 10).asDiagonal();
  c.R = 0.01 * MatX::Identity(2, 2);
  c.noise = {VecX::Constant(2, 1e-3), VecX::Constant(2, 0.5)};
  return c;
}

/// problems/design/puma560_servo.yaml
ServoCase pumaCase() {
  ServoCase c;
  c.robot = simtest::puma560();
  c.q0.resize(6);
  c.q0 << 0, -45 * kDeg, 90 * kDeg, 0, 30 * kDeg, 0;
  VecX qd(12), rd(6), st(6);
  qd << 1000, 1000, 1000, 1000, 1000, 1000, 10, 10, 10, 1, 1, 1;
  rd << 0.01, 0.01, 0.01, 0.1, 0.1, 0.1;
  st << 1, 1, 1, 0.1, 0.1, 0.1;
  c.Q = qd.asDiagonal();
  c.R = rd.asDiagonal();
  c.noise = {VecX::Constant(6, 1e-3), st};
  return c;
}

LqgServoDesign design(const ServoCase& c) {
  return designLqgServo(c.robot, c.q0, c.Ts, c.Q, c.R, c.noise, noFriction());
}

LqgServoNoise noNoise(Eigen::Index n) { return {VecX::Zero(n), VecX::Zero(n)}; }

control::CVec eig(const MatX& M) { return Eigen::EigenSolver<MatX>(M, false).eigenvalues(); }

control::CVec concat(const control::CVec& a, const control::CVec& b) {
  control::CVec c(a.size() + b.size());
  c << a, b;
  return c;
}

/// Runs the controller in the nonlinear simulator from (q_start, 0) and returns its log.
std::vector<LqgServoSample> runServo(const Robot& robot, LqgServoController& c, const VecX& q_start,
                                     double duration, double step, SimulationResult* result = nullptr) {
  SimulationOptions o;
  o.duration = duration;
  o.integrator = Integrator::RK4;
  o.step = step;
  o.control_period = c.design().Ts;
  o.log_period = duration;
  o.dynamics = c.design().dynamics;
  const SimulationResult r = simulate(robot, c, {q_start, VecX::Zero(q_start.size())}, o);
  EXPECT_TRUE(r.ok()) << r.briefReport();
  if (result) *result = r;
  return c.log();
}

class LqgServo : public ::testing::TestWithParam<int> {
 protected:
  ServoCase servoCase() const { return GetParam() == 0 ? planarCase() : pumaCase(); }
};

TEST_P(LqgServo, ClosedLoopPolesSeparate) {
  const ServoCase c = servoCase();
  const LqgServoDesign d = design(c);
  const Eigen::Index n = c.q0.size(), m = 2 * n;
  // The loop written by hand in (x_k, x̂_{k|k}), not the library's (x_k, x̂_k) coordinates:
  //   x_{k+1}     = Φx − ΓK x̂
  //   x̂_{k+1|k+1} = F x̂ + K^f C (x_{k+1} − F x̂) = K^fCΦ x + (Φ − ΓK − K^fCΦ) x̂,  F = Φ − ΓK.
  const MatX KfCPhi = d.Kf * d.C * d.Phi;
  MatX M(2 * m, 2 * m);
  M << d.Phi, -d.Gamma * d.K, KfCPhi, d.Phi - d.Gamma * d.K - KfCPhi;
  const control::CVec loop = eig(M);
  const control::CVec regulator = eig(d.Phi - d.Gamma * d.K);
  const control::CVec estimator = eig(d.Phi - KfCPhi);  // filtered error x̃_{k+1|k+1} = (I − K^fC)Φ x̃
  const double sep = control::spectrumMismatch(loop, concat(regulator, estimator));
  EXPECT_LE(sep, 1e-9) << control::formatSpectrum(loop);
  EXPECT_LE(control::spectrumMismatch(d.closedLoopPoles, loop), 1e-9);
  EXPECT_LE(control::spectrumMismatch(d.regulatorPoles, regulator), 1e-9);
  EXPECT_LE(control::spectrumMismatch(d.estimatorPoles, estimator), 1e-9);
  EXPECT_LE(control::spectrumMismatch(eig(d.Phi - d.G * d.C), estimator), 1e-9);  // predictor form, same error poles
  EXPECT_LT(loop.cwiseAbs().maxCoeff(), 1.0);
  EXPECT_LT(d.closedLoopPoles.cwiseAbs().maxCoeff(), 1.0);
  std::cout << "[ lqg ] " << c.robot.name << ": separation mismatch " << sep << ", max |pole| "
            << loop.cwiseAbs().maxCoeff() << "\n";
}

TEST_P(LqgServo, GainsSolveTheirRiccatiEquations) {
  const ServoCase c = servoCase();
  const LqgServoDesign d = design(c);
  const Eigen::Index n = c.q0.size();
  // Regulator DARE (G.37), written out: Q + ΦᵀSΦ − S − ΦᵀSΓ(R + ΓᵀSΓ)⁻¹ΓᵀSΦ = 0.
  const MatX& S = d.S;
  const MatX W = c.R + d.Gamma.transpose() * S * d.Gamma;
  const MatX M = d.Gamma.transpose() * S * d.Phi;
  const MatX res = c.Q + d.Phi.transpose() * S * d.Phi - S - M.transpose() * W.ldlt().solve(M);
  const double scale = 1 + c.Q.norm() + S.norm();
  EXPECT_LE(res.norm() / scale, 1e-10);
  EXPECT_LE((d.K - W.ldlt().solve(M)).norm(), 1e-9 * (1 + d.K.norm()));  // K = W⁻¹ΓᵀSΦ (G.40)
  // Filter DARE (dual): Σ = ΦΣΦᵀ + Q_n − ΦΣCᵀ(CΣCᵀ + R_n)⁻¹CΣΦᵀ, with the noise of the design.
  const MatX Qn = d.Gamma * c.noise.torque_std.array().square().matrix().asDiagonal() * d.Gamma.transpose();
  const MatX Rn = c.noise.position_std.array().square().matrix().asDiagonal();
  const MatX& Sig = d.Sigma;
  const MatX V = d.C * Sig * d.C.transpose() + Rn;
  const MatX fres = d.Phi * Sig * d.Phi.transpose() + Qn -
                    d.Phi * Sig * d.C.transpose() * V.ldlt().solve(d.C * Sig * d.Phi.transpose()) - Sig;
  EXPECT_LE(fres.norm() / (1 + Qn.norm() + Sig.norm()), 1e-10);
  const MatX Kf = Sig * d.C.transpose() * V.inverse();
  EXPECT_LE((d.Kf - Kf).norm(), 1e-9 * (1 + Kf.norm()));
  EXPECT_LE((d.G - d.Phi * Kf).norm(), 1e-9 * (1 + d.G.norm()));
  EXPECT_LE((d.P - (Sig - Kf * d.C * Sig)).norm(), 1e-9 * Sig.norm());
  EXPECT_LE((d.Qn - Qn).norm(), 1e-15 * Qn.norm());
  EXPECT_EQ(d.Rn, Rn);
  // τ₀ holds the robot at q₀; C picks the positions.
  EXPECT_LE((d.tau0 - computeGravity<double>(c.robot, c.q0)).cwiseAbs().maxCoeff(), 1e-12 * (1 + d.tau0.norm()));
  MatX C = MatX::Zero(n, 2 * n);
  C.leftCols(n).setIdentity();
  EXPECT_EQ(d.C, C);
  std::cout << "[ lqg ] " << c.robot.name << ": DARE relative residual " << res.norm() / scale
            << ", filter DARE " << fres.norm() / (1 + Qn.norm() + Sig.norm()) << "\n";
}

TEST_P(LqgServo, NoiseFreeLoopConvergesToTheOperatingPoint) {
  const ServoCase c = servoCase();
  const LqgServoDesign d = design(c);
  const Eigen::Index n = c.q0.size();
  VecX offset(n);
  for (Eigen::Index i = 0; i < n; ++i) offset[i] = (i % 2 == 0 ? 5 : -5) * kDeg;
  LqgServoController servo(d, noNoise(n), 0);
  SimulationResult r;
  const std::vector<LqgServoSample> log = runServo(c.robot, servo, c.q0 + offset, 4.0, c.Ts / 5, &r);
  ASSERT_FALSE(log.empty());
  const double error = (r.q_final - c.q0).cwiseAbs().maxCoeff();
  EXPECT_LT(error, 1e-6);
  EXPECT_LT(r.qd_final.cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((log.back().tau - d.tau0).cwiseAbs().maxCoeff(), 1e-4 * (1 + d.tau0.norm()));
  EXPECT_EQ(static_cast<long>(log.size()), r.summary.controller_calls);
  std::cout << "[ lqg ] " << c.robot.name << ": |q - q0| after 4 s " << error << " rad\n";
}

TEST_P(LqgServo, AtTheOperatingPointTheTorqueStaysTau0) {
  const ServoCase c = servoCase();
  const LqgServoDesign d = design(c);
  const Eigen::Index n = c.q0.size();
  LqgServoController servo(d, noNoise(n), 0);
  const std::vector<LqgServoSample> log = runServo(c.robot, servo, c.q0, 0.5, c.Ts / 5);
  ASSERT_EQ(log.size(), 100u);
  const VecX g = computeGravity<double>(c.robot, c.q0);
  double worst = 0, drift = 0;
  for (const LqgServoSample& s : log) {
    worst = std::max(worst, (s.tau - g).cwiseAbs().maxCoeff());
    drift = std::max(drift, (s.q - c.q0).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, 1e-9);
  EXPECT_LE(drift, 1e-9);
}

TEST_P(LqgServo, DesignModelMatchesFiniteDifferencesOfTheDynamics) {
  // The design is only as good as A: ∂q̈/∂q and ∂q̈/∂q̇ at rest against central differences of the
  // plant's forward dynamics (the simulator's model), B = [0; H⁻¹] against ∂q̈/∂τ.
  const ServoCase c = servoCase();
  const Eigen::Index n = c.q0.size();
  const control::RobotLinearisation lin = control::lineariseAtRest(c.robot, c.q0, noFriction());
  const VecX tau0 = lin.u0, zero = VecX::Zero(n);
  const double h = 1e-6;
  MatX A = MatX::Zero(2 * n, 2 * n), B = MatX::Zero(2 * n, n);
  A.topRightCorner(n, n).setIdentity();
  for (Eigen::Index j = 0; j < n; ++j) {
    const VecX e = h * VecX::Unit(n, j);
    auto fd = [&](const VecX& dq, const VecX& dqd, const VecX& dtau) {
      return VecX((forwardDynamics(c.robot, VecX(c.q0 + dq), dqd, VecX(tau0 + dtau), noFriction()) -
                   forwardDynamics(c.robot, VecX(c.q0 - dq), VecX(-dqd), VecX(tau0 - dtau), noFriction())) / (2 * h));
    };
    A.block(n, j, n, 1) = fd(e, zero, zero);
    A.block(n, n + j, n, 1) = fd(zero, e, zero);
    B.block(n, j, n, 1) = fd(zero, zero, e);
  }
  const double errA = (lin.sys.A - A).cwiseAbs().maxCoeff() / (1 + A.cwiseAbs().maxCoeff());
  const double errB = (lin.sys.B - B).cwiseAbs().maxCoeff() / (1 + B.cwiseAbs().maxCoeff());
  EXPECT_LT(errA, 1e-6) << "A =\n" << lin.sys.A << "\nfinite differences =\n" << A;
  EXPECT_LT(errB, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Robots, LqgServo, ::testing::Values(0, 1),
                         [](const auto& info) { return info.param == 0 ? "planar2r" : "puma560"; });

/// max_k |q_k − q₀ − δq_k| between the simulator and the linear discrete loop written by hand
/// (same controller equations, same start), for a start perturbation eps·dir.
double linearModelError(const Robot& robot, const LqgServoDesign& d, const VecX& dir, double eps) {
  const Eigen::Index n = d.q0.size();
  LqgServoController servo(d, noNoise(n), 0);
  const std::vector<LqgServoSample> log = runServo(robot, servo, d.q0 + eps * dir, 0.5, d.Ts / 20);
  VecX x = VecX::Zero(2 * n);
  x.head(n) = eps * dir;
  VecX xhat = VecX::Zero(2 * n);
  xhat.head(n) = x.head(n);  // x̂_0 = [y_0; 0]
  double err = 0;
  for (const LqgServoSample& s : log) {
    const VecX y = d.C * x;
    xhat += d.Kf * (y - d.C * xhat);
    const VecX u = -d.K * xhat;
    err = std::max(err, (s.q - d.q0 - x.head(n)).cwiseAbs().maxCoeff());
    x = d.Phi * x + d.Gamma * u;
    xhat = d.Phi * xhat + d.Gamma * u;
  }
  return err;
}

TEST(LqgServoModel, LinearDiscreteLoopMatchesTheSimulatorToSecondOrder) {
  const ServoCase c = planarCase();
  const LqgServoDesign d = design(c);
  const VecX dir = Eigen::Vector2d(1.0, -0.6);
  const double eps = 1e-4;
  const double e1 = linearModelError(c.robot, d, dir, eps), e2 = linearModelError(c.robot, d, dir, eps / 2);
  // The neglected terms are O(ε²): halving ε quarters the error, and error / ε² stays O(1).
  EXPECT_GT(e1, 0.0);
  EXPECT_LT(e1 / (eps * eps), 5.0);
  EXPECT_GT(e1 / e2, 3.5);
  EXPECT_LT(e1 / e2, 4.5);
  std::cout << "[ lqg ] planar2r linear vs nonlinear: error " << e1 << " rad at eps " << eps << " (error/eps^2 "
            << e1 / (eps * eps) << "), ratio e(eps)/e(eps/2) " << e1 / e2 << "\n";
}

TEST(LqgServoMonteCarlo, EmpiricalCovarianceMatchesP) {
  const ServoCase c = planarCase();
  const LqgServoDesign d = design(c);
  LqgServoOptions o;
  o.duration = 1.0;
  o.runs = 100;
  o.seed = 3;
  // By the last instant (k = 199) the error covariance has forgotten its start (x̂_0 = [y_0; 0]:
  // error [−z_0; 0]): what remains of the transient decays like |λ|^{2k} of the estimator.
  ASSERT_LT(std::pow(d.estimatorPoles.cwiseAbs().maxCoeff(), 2 * 199), 1e-6);
  const VecX offset = Eigen::Vector2d(5 * kDeg, -5 * kDeg);
  const LqgServoSummary s = runLqgServoMonteCarlo(c.robot, d, offset, o);
  const LqgServoMonteCarlo& mc = s.monte_carlo;
  const double tol = 3 * std::sqrt(2.0 / o.runs);
  EXPECT_DOUBLE_EQ(mc.tolerance, tol);
  ASSERT_EQ(mc.ratio.size(), 4);
  for (Eigen::Index i = 0; i < 4; ++i) {
    EXPECT_NEAR(mc.ratio[i], 1.0, tol) << "state " << i;
    EXPECT_DOUBLE_EQ(mc.ratio[i], mc.empirical_covariance(i, i) / d.P(i, i));
  }
  EXPECT_TRUE(mc.pass);
  EXPECT_EQ(mc.runs, 100);
  EXPECT_NEAR(mc.time, 1.0 - c.Ts, 1e-12);  // the last control instant before the end
  const long perRun = static_cast<long>(s.first_run_log.size() - s.first_run_log.size() / 2);
  EXPECT_EQ(mc.time_averaged_samples, o.runs * perRun);
  EXPECT_LE((mc.empirical_covariance - mc.empirical_covariance.transpose()).norm(), 1e-15 * mc.empirical_covariance.norm());
  // The noise-free run settles; with noise the end position error is of the order of sqrt(P).
  EXPECT_TRUE(s.response.settled);
  for (Eigen::Index i = 0; i < 2; ++i) {
    EXPECT_GT(mc.rms_position_error_end[i], 0.0);
    EXPECT_LT(mc.rms_position_error_end[i], 0.05);
  }
  // Reproducible: the same seed replays run 1, and one controller replays itself after reset().
  LqgServoOptions o2 = o;
  o2.runs = 2;
  const LqgServoSummary s2 = runLqgServoMonteCarlo(c.robot, d, offset, o2);
  ASSERT_EQ(s2.first_run_log.size(), s.first_run_log.size());
  for (std::size_t k = 0; k < s.first_run_log.size(); ++k) ASSERT_EQ(s2.first_run_log[k].tau, s.first_run_log[k].tau) << k;
  LqgServoController servo(d, c.noise, 5);
  const std::vector<LqgServoSample> a = runServo(c.robot, servo, c.q0 + offset, 0.2, c.Ts / 5);
  const std::vector<LqgServoSample> b = runServo(c.robot, servo, c.q0 + offset, 0.2, c.Ts / 5);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k].tau, b[k].tau) << k;
  std::cout << "[ lqg ] planar2r Monte Carlo N=" << o.runs << ": ratio " << mc.ratio.transpose() << " (tol " << tol
            << "), wall " << s.simulation_wall_time << " s\n";
}

LqgServoSample sample(double t, double q) {
  LqgServoSample s;
  s.t = t;
  s.q = VecX::Constant(1, q);
  return s;
}

TEST(LqgServoResponse, SettlingAndOvershootOfAHandMadeLog) {
  // Offset +1 from q₀ = 0: leaves the 2 % band last at t = 0.3 (overshoot −0.05), inside after.
  const std::vector<LqgServoSample> log = {sample(0, 1), sample(0.1, 0.4), sample(0.2, -0.05), sample(0.3, 0.03),
                                           sample(0.4, 0.01), sample(0.5, -0.005)};
  const LqgServoResponse r = lqgServoResponse(log, VecX::Zero(1), VecX::Constant(1, 1.0));
  EXPECT_TRUE(r.settled);
  ASSERT_TRUE(r.settling_time[0].has_value());
  EXPECT_DOUBLE_EQ(*r.settling_time[0], 0.4);
  EXPECT_DOUBLE_EQ(r.overshoot_pct[0], 5.0);
  EXPECT_DOUBLE_EQ(r.final_error[0], 0.005);
  // Outside the band at the end: no settling time.
  const LqgServoResponse r2 = lqgServoResponse({sample(0, 1), sample(0.1, 0.5)}, VecX::Zero(1), VecX::Constant(1, 1.0));
  EXPECT_FALSE(r2.settled);
  EXPECT_FALSE(r2.settling_time[0].has_value());
  EXPECT_DOUBLE_EQ(r2.overshoot_pct[0], 0.0);
}

/// The tests' helper style (test_failures.cpp), with the message checked too.
template <class F>
::testing::AssertionResult throwsBadInput(F&& f, const std::string& expected) {
  try {
    f();
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::BadInput) return ::testing::AssertionFailure() << "not BadInput: " << e.message();
    if (e.message().find(expected) == std::string::npos)
      return ::testing::AssertionFailure() << "message \"" << e.message() << "\" does not name \"" << expected << "\"";
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no exception";
}

TEST(LqgServoBadInput, Throws) {
  const ServoCase c = planarCase();
  auto designWith = [&](const ServoCase& k, double Ts) {
    return [k, Ts] { designLqgServo(k.robot, k.q0, Ts, k.Q, k.R, k.noise, noFriction()); };
  };
  ServoCase k = c;
  k.Q = MatX::Identity(3, 4);
  EXPECT_TRUE(throwsBadInput(designWith(k, c.Ts), "Q (on [q - q0; qd]) must be 4x4, got 3x4"));
  k = c;
  k.Q = MatX::Identity(2, 2);
  EXPECT_TRUE(throwsBadInput(designWith(k, c.Ts), "must be 4x4, got 2x2"));
  k = c;
  k.R = MatX::Identity(1, 2);
  EXPECT_TRUE(throwsBadInput(designWith(k, c.Ts), "the torque weight R must be 2x2, got 1x2"));
  k = c;
  k.Q(0, 1) = 1;  // not symmetric: the DARE solver says so
  EXPECT_TRUE(throwsBadInput(designWith(k, c.Ts), "symmetric"));
  k = c;
  k.q0 = VecX::Zero(3);
  EXPECT_TRUE(throwsBadInput(designWith(k, c.Ts), "q0 has 3 entries for a robot with 2 joints"));
  EXPECT_TRUE(throwsBadInput(designWith(c, 0.0), "control period Ts must be finite and > 0"));
  EXPECT_TRUE(throwsBadInput(designWith(c, -0.005), "control period Ts"));
  EXPECT_TRUE(throwsBadInput(designWith(c, NAN), "control period Ts"));
  k = c;
  k.noise.position_std[1] = -1e-3;
  EXPECT_TRUE(throwsBadInput(designWith(k, c.Ts), "position_std[1]"));
  k = c;
  k.noise.torque_std[0] = -0.5;
  EXPECT_TRUE(throwsBadInput(designWith(k, c.Ts), "torque_std[0]"));
  k = c;
  k.noise.torque_std = VecX::Constant(3, 0.5);
  EXPECT_TRUE(throwsBadInput(designWith(k, c.Ts), "torque_std has 3 entries"));

  const LqgServoDesign d = design(c);
  EXPECT_TRUE(throwsBadInput([&] { LqgServoController(d, {VecX::Zero(2), Eigen::Vector2d(0, -1)}, 0); },
                             "LqgServoController: torque_std[1]"));
  EXPECT_TRUE(throwsBadInput([&] { LqgServoController(LqgServoDesign{}, noNoise(2), 0); }, "inconsistent"));
  const VecX offset = Eigen::Vector2d(0.1, 0);
  LqgServoOptions o;
  o.runs = 1;
  EXPECT_TRUE(throwsBadInput([&] { runLqgServoMonteCarlo(c.robot, d, offset, o); }, "at least 2 runs"));
  o = {};
  o.duration = 0;
  EXPECT_TRUE(throwsBadInput([&] { runLqgServoMonteCarlo(c.robot, d, offset, o); }, "duration"));
  EXPECT_TRUE(throwsBadInput([&] { runLqgServoMonteCarlo(c.robot, d, VecX::Zero(2), {}); }, "non-zero initial offset"));
  EXPECT_TRUE(throwsBadInput([&] { runLqgServoMonteCarlo(simtest::puma560(), d, offset, {}); }, "the robot has 6"));
  EXPECT_TRUE(throwsBadInput([&] { lqgServoResponse({}, VecX::Zero(1), VecX::Ones(1)); }, "log is empty"));
}

}  // namespace
}  // namespace trajkit

// Computed torque (spec/40 §2.2, T-08…T-10) and the multi-rate model stage (T-32) on REF-ARM2.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "trajkit/core/error.hpp"

#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

#include "control_test_setup.hpp"
#include "trajkit/control/joint_control.hpp"
#include "trajkit/dynamics/regressor.hpp"

namespace trajkit {
namespace {

using ctltest::refArm2;
using ctltest::rk4;
using ctltest::sinCos;

TEST(ComputedTorque, PidFromPolesT09) {
  const PidPolynomialGains g = pidFromPoles(10, 10);
  EXPECT_DOUBLE_EQ(g.kD, 30);
  EXPECT_DOUBLE_EQ(g.kP, 300);
  EXPECT_DOUBLE_EQ(g.kI, 1000);
  const PidPolynomialGains h = pidFromPoles(5, 10);
  EXPECT_DOUBLE_EQ(h.kD, 25);
  EXPECT_DOUBLE_EQ(h.kP, 200);
  EXPECT_DOUBLE_EQ(h.kI, 500);
  EXPECT_TRUE(pidStable(30, 300, 1000));
  EXPECT_FALSE(pidStable(1, 1, 2));
}

// Max over the log of |e(t) − e_model(t)|, e = q_a − q.
double maxModelDeviation(const SimulationResult& r, const Reference& ref, const std::function<VecX(double)>& model) {
  VecX a(2), ad(2), add(2);
  double worst = 0;
  for (Eigen::Index k = 0; k < r.log.size(); ++k) {
    ref.evaluate(r.log.t[k], a, ad, add);
    const VecX e = a - r.log.q.row(k).transpose();
    worst = std::max(worst, (e - model(r.log.t[k])).cwiseAbs().maxCoeff());
  }
  return worst;
}

// T-08: with the exact model the error follows ë + 20ė + 100e = 0, e = e0 (1 + 10t) e^{−10t}.
// Sampling (zero-order hold) is the only deviation, and it shrinks in proportion to T_s:
// the loop tracks to integration/sampling accuracy.
TEST(ComputedTorque, ExactModelFollowsTheErrorModelT08) {
  const Robot arm = refArm2();
  const Reference ref = sinCos(1, 1, 2);
  const Eigen::Vector2d e0(0.1, -0.05);
  auto model = [&](double t) -> VecX { return e0 * (1 + 10 * t) * std::exp(-10 * t); };
  double previous = 0;
  for (double Ts : {1e-3, 1e-4}) {
    ComputedTorque ct(arm, ref, VecX::Constant(2, 100), VecX::Constant(2, 20), VecX::Zero(2));
    SimulationInput in;
    in.q0 = Eigen::Vector2d(0, 1) - e0;
    in.qd0 = Eigen::Vector2d(1, 0);
    const SimulationResult r = simulate(arm, ct, in, rk4(2, Ts, Ts / 10));
    ASSERT_TRUE(r.ok()) << r.message;
    const double dev = maxModelDeviation(r, ref, model);
    if (Ts == 1e-3) EXPECT_LE(dev, 5e-4);  // spec: sampled 1 ms ≤ 5e−4 [1.95e−4]
    else EXPECT_LE(dev, 0.15 * previous);  // first order in T_s
    previous = dev;
  }
  EXPECT_LE(previous, 5e-5);
}

// T-09: the PID error (∫e, e, ė) follows the matrix exponential of (5.92).
TEST(ComputedTorque, PidFollowsTheMatrixExponentialT09) {
  const Robot arm = refArm2();
  const Reference ref = sinCos(1, 1, 1.5);
  const PidPolynomialGains g = pidFromPoles(10, 10);
  ComputedTorque ct(arm, ref, VecX::Constant(2, g.kP), VecX::Constant(2, g.kD), VecX::Constant(2, g.kI));
  const Eigen::Vector2d e0(0.1, -0.05);
  SimulationInput in;
  in.q0 = Eigen::Vector2d(0, 1) - e0;
  in.qd0 = Eigen::Vector2d(1, 0);
  const SimulationResult r = simulate(arm, ct, in, rk4(1.5, 1e-4, 1e-4));
  ASSERT_TRUE(r.ok());
  Eigen::Matrix3d A;
  A << 0, 1, 0, 0, 0, 1, -g.kI, -g.kP, -g.kD;  // d/dt (∫e, e, ė)
  auto model = [&](double t) -> VecX {
    const Eigen::Matrix3d E = (A * t).exp();
    return Eigen::Vector2d(E(1, 1) * e0[0], E(1, 1) * e0[1]);
  };
  EXPECT_LE(maxModelDeviation(r, ref, model), 1e-4);
}

// T-10: α̂ = 0.8α (every inertial parameter scaled) and e(0) = 0 leaves a bounded non-zero error.
TEST(ComputedTorque, ModelMismatchGivesBoundedErrorT10) {
  const Robot arm = refArm2();
  VecX p = dynamicParameters(arm);
  p *= 0.8;
  const Robot estimate = withDynamicParameters(arm, p);
  const Reference ref = sinCos(1, 1, 10);
  ComputedTorque ct(estimate, ref, VecX::Constant(2, 100), VecX::Constant(2, 20), VecX::Zero(2));
  SimulationInput in;
  in.q0 = Eigen::Vector2d(0, 1);
  in.qd0 = Eigen::Vector2d(1, 0);
  const SimulationResult r = simulate(arm, ct, in, rk4(10, 1e-3, 1e-4));
  ASSERT_TRUE(r.ok());
  VecX a(2), ad(2), add(2), worst = VecX::Zero(2);
  for (Eigen::Index k = 0; k < r.log.size(); ++k) {
    ref.evaluate(r.log.t[k], a, ad, add);
    worst = worst.cwiseMax((a - r.log.q.row(k).transpose()).cwiseAbs());
  }
  for (int i = 0; i < 2; ++i) {
    EXPECT_GE(worst[i], 0.01);
    EXPECT_LE(worst[i], 0.1);
  }
}

// T-32: the model stage at T_model = T_s is bit-identical to the single-rate controller; slower
// model stages (ZOH of Ĥ, ĥ) degrade the tracking gracefully.
TEST(ComputedTorque, MultiRateModelStageT32) {
  const Robot arm = refArm2();
  const Reference ref = sinCos(1, 2, 3);
  SimulationInput in;
  in.q0 = Eigen::Vector2d(0, 1);
  in.qd0 = Eigen::Vector2d(1, 0);
  auto run = [&](double Tm) {
    ComputedTorque ct(arm, ref, VecX::Constant(2, 100), VecX::Constant(2, 20), VecX::Zero(2), Tm);
    return simulate(arm, ct, in, rk4(3, 1e-3, 1e-3));
  };
  const SimulationResult single = run(0), same = run(1e-3);
  ASSERT_TRUE(single.ok());
  EXPECT_EQ(single.log.q, same.log.q);
  EXPECT_EQ(single.log.tau, same.log.tau);
  double last = 0;
  for (double Tm : {1e-3, 10e-3, 30e-3, 60e-3}) {
    const SimulationResult r = run(Tm);
    ASSERT_TRUE(r.ok());
    VecX a(2), ad(2), add(2);
    double worst = 0;
    for (Eigen::Index k = 0; k < r.log.size(); ++k) {
      ref.evaluate(r.log.t[k], a, ad, add);
      worst = std::max(worst, (a - r.log.q.row(k).transpose()).cwiseAbs().maxCoeff());
    }
    EXPECT_GT(worst, last) << "T_model = " << Tm;
    EXPECT_LT(worst, 0.2) << "T_model = " << Tm;
    last = worst;
  }
}

TEST(ComputedTorque, RejectsBadGainsAndReferences) {
  const Robot arm = refArm2();
  const Reference ref = sinCos(1, 1, 1);
  EXPECT_THROW(ComputedTorque(arm, ref, VecX::Constant(3, 1), VecX::Constant(2, 1), VecX::Zero(2)), Error);
  EXPECT_THROW(ComputedTorque(arm, ref, VecX::Constant(2, -1), VecX::Constant(2, 1), VecX::Zero(2)), Error);
  EXPECT_THROW(ComputedTorque(arm, ref, VecX::Constant(2, 1), VecX::Constant(2, 1), VecX::Constant(2, 5)), Error);  // Routh
  EXPECT_THROW(ComputedTorque(arm, ctltest::constant(VecX::Zero(3), 1), VecX::Constant(2, 1), VecX::Constant(2, 1), VecX::Zero(2)),
               Error);
}

}  // namespace
}  // namespace trajkit

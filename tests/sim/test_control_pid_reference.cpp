// The joint PID of Arimoto–Miyazaki (spec/40 §2.1.5–2.1.6, T-07) and the quintic-Hermite
// sampled reference of the controllers.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "trajkit/core/error.hpp"

#include "control_test_setup.hpp"
#include "trajkit/control/joint_control.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/rnea.hpp"

namespace trajkit {
namespace {

// T-07 (b): gravity on, a = 100, b = 20, c = 10: q → q0 and the integral action ends up
// cancelling gravity, ∫(q0 − q)dt → B⁻¹ g(q0) = (0.711285, 0.065604).
TEST(JointPid, IntegralActionCancelsGravityT07) {
  const Robot arm = ctltest::refArm2();
  const Eigen::Vector2d q0(0.5, 0.8);
  JointPid pid(arm, ctltest::constant(q0, 60), VecX::Constant(2, 100), VecX::Constant(2, 20), VecX::Constant(2, 10), false);
  SimulationInput in;
  in.q0 = q0 + Eigen::Vector2d(0.1, -0.1);
  in.qd0 = VecX::Zero(2);
  const SimulationResult r = simulate(arm, pid, in, ctltest::rk4(60, 1e-3, 1e-3));
  ASSERT_TRUE(r.ok());
  EXPECT_LE((r.q_final - q0).cwiseAbs().maxCoeff(), 1e-5);
  VecX integral = VecX::Zero(2);  // trapezoid over the log
  for (Eigen::Index k = 1; k < r.log.size(); ++k)
    integral += 0.5 * (r.log.t[k] - r.log.t[k - 1]) * (2 * q0 - r.log.q.row(k).transpose() - r.log.q.row(k - 1).transpose());
  const VecX expected = computeGravity<double>(arm, VecX(q0)) / 20;
  EXPECT_NEAR(expected[0], 0.711285, 1e-6);
  EXPECT_NEAR(expected[1], 0.065604, 1e-6);
  EXPECT_LE((integral - expected).cwiseAbs().maxCoeff(), 1e-4);
}

// §2.1.6 rule: α = c_min/(2λ_max(H) + c_min), a > c, 0 < b < α(a − c)/2.
TEST(JointPid, ArimotoRule) {
  const Robot arm = ctltest::refArm2();
  const MatX H = crba<double>(arm, VecX(Eigen::Vector2d(0.5, 0.0)));
  const double lmax = Eigen::SelfAdjointEigenSolver<MatX>(H).eigenvalues().maxCoeff();
  const VecX a = VecX::Constant(2, 100), c = VecX::Constant(2, 10);
  const double alpha = 10 / (2 * lmax + 10);
  EXPECT_NEAR(arimotoRuleAlpha(a, VecX::Constant(2, 0.9 * alpha * 45), c, lmax), alpha, 1e-15);
  EXPECT_EQ(arimotoRuleAlpha(a, VecX::Constant(2, 1.1 * alpha * 45), c, lmax), 0);
  EXPECT_EQ(arimotoRuleAlpha(VecX::Constant(2, 5), VecX::Constant(2, 0.01), c, lmax), 0);  // a ≤ c
}

// The interpolant reproduces a quintic exactly (with consistent derivatives) and passes
// through every sample.
TEST(Reference, QuinticHermiteIsExactForQuintics) {
  auto p = [](double t) { return 0.3 - 0.2 * t + 0.5 * t * t - 0.1 * std::pow(t, 3) + 0.04 * std::pow(t, 4) - 0.01 * std::pow(t, 5); };
  auto dp = [](double t) { return -0.2 + t - 0.3 * t * t + 0.16 * std::pow(t, 3) - 0.05 * std::pow(t, 4); };
  auto ddp = [](double t) { return 1 - 0.6 * t + 0.48 * t * t - 0.2 * std::pow(t, 3); };
  VecX t(4);
  t << 0, 0.4, 1.1, 2.0;
  MatX x(4, 1), xd(4, 1), xdd(4, 1);
  for (int k = 0; k < 4; ++k) {
    x(k, 0) = p(t[k]);
    xd(k, 0) = dp(t[k]);
    xdd(k, 0) = ddp(t[k]);
  }
  const Reference ref(t, x, xd, xdd);
  VecX a(1), ad(1), add(1);
  for (double s = 0; s <= 2.0; s += 0.01) {
    ref.evaluate(s, a, ad, add);
    EXPECT_NEAR(a[0], p(s), 1e-13);
    EXPECT_NEAR(ad[0], dp(s), 1e-12);
    EXPECT_NEAR(add[0], ddp(s), 1e-11);
  }
  ref.evaluate(5.0, a, ad, add);  // held after the end
  EXPECT_NEAR(a[0], p(2.0), 1e-15);
  EXPECT_EQ(ad[0], 0);
  EXPECT_THROW(Reference(VecX::Zero(2), MatX::Zero(2, 1), MatX::Zero(2, 1), MatX::Zero(2, 1)), Error);  // t not increasing
}

}  // namespace
}  // namespace trajkit

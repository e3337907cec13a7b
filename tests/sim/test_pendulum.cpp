// Analytic oracle: the physical pendulum. Released at rest at angle θ0 from the bottom it swings
// with period T = 4 √(I/(m g l_c)) K(sin(θ0/2)) (complete elliptic integral of the first kind),
// reaching −θ0 at T/2, and its energy ½ I q̇² + m g l_c sin q stays constant.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim_test_robots.hpp"
#include "trajkit/sim/simulate.hpp"

namespace trajkit {
namespace {

using simtest::Pendulum;
using simtest::ZeroTorque;

constexpr double kPi = std::numbers::pi;

double period(double inertia, double gravity_moment, double theta0) {
  return 4 * std::sqrt(inertia / gravity_moment) * std::comp_ellint_1(std::sin(theta0 / 2));
}

struct Case {
  Integrator integrator;
  bool armature_in_model;  // Jm ≠ 0 in the robot
  bool armature_option;    // DynamicsOptions::armature
};

class PendulumPeriod : public ::testing::TestWithParam<Case> {};

TEST_P(PendulumPeriod, SwingsWithTheEllipticIntegralPeriodAndConstantEnergy) {
  const Case c = GetParam();
  Pendulum p;
  if (c.armature_in_model) {
    p.Jm = 1e-4;
    p.G = 30;  // G²·Jm = 0.09 kg·m², comparable to m l²/3 = 0.32
  }
  const Robot robot = p.robot();
  const double inertia = p.pivotInertia() + (c.armature_option ? p.armature() : 0.0);
  const double theta0 = 2.0;  // rad: far outside the small-angle regime (T/T_small ≈ 1.35)
  const double T = period(inertia, p.gravityMoment(), theta0);

  SimulationOptions o;
  o.duration = T;
  o.integrator = c.integrator;
  o.step = 1e-3;
  o.abs_tol = o.rel_tol = 1e-12;
  o.control_period = T / 8;
  o.log_period = T / 2;  // rows at 0, T/2, T
  o.log_energy = true;
  o.dynamics.armature = c.armature_option ? Armature::full : Armature::none;
  ZeroTorque zero;
  const double q0 = -kPi / 2 + theta0;
  const SimulationResult r = simulate(robot, zero, {VecX::Constant(1, q0), VecX::Zero(1)}, o);
  ASSERT_TRUE(r.ok()) << r.briefReport();
  ASSERT_EQ(r.log.size(), 3);
  EXPECT_DOUBLE_EQ(r.log.t[1], T / 2);
  EXPECT_DOUBLE_EQ(r.log.t[2], T);
  EXPECT_NEAR(r.log.q(1, 0), -kPi / 2 - theta0, 1e-8);  // the other turning point
  EXPECT_NEAR(r.log.qd(1, 0), 0, 1e-8);
  EXPECT_NEAR(r.log.q(2, 0), q0, 1e-8);  // back after one period
  EXPECT_NEAR(r.log.qd(2, 0), 0, 1e-8);
  EXPECT_NEAR(r.q_final[0], q0, 1e-8);
  EXPECT_EQ(r.summary.controller_calls, 8);
}

TEST_P(PendulumPeriod, EnergyMatchesTheClosedForm) {
  const Case c = GetParam();
  Pendulum p;
  if (c.armature_in_model) {
    p.Jm = 1e-4;
    p.G = 30;
  }
  const Robot robot = p.robot();
  const double inertia = p.pivotInertia() + (c.armature_option ? p.armature() : 0.0);
  SimulationOptions o;
  o.duration = 3.0;
  o.integrator = c.integrator;
  o.step = 1e-3;
  o.abs_tol = o.rel_tol = 1e-12;
  o.control_period = 0.01;
  o.log_period = 0.05;
  o.log_energy = true;
  o.dynamics.armature = c.armature_option ? Armature::full : Armature::none;
  ZeroTorque zero;
  const double q0 = 0.3, qd0 = 2.5;  // swings over the top? E decides; either way a smooth motion
  const SimulationResult r = simulate(robot, zero, {VecX::Constant(1, q0), VecX::Constant(1, qd0)}, o);
  ASSERT_TRUE(r.ok()) << r.briefReport();
  ASSERT_EQ(r.log.size(), 61);
  const double E0 = 0.5 * inertia * qd0 * qd0 + p.gravityMoment() * std::sin(q0);
  for (Eigen::Index k = 0; k < r.log.size(); ++k) {
    const double q = r.log.q(k, 0), qd = r.log.qd(k, 0);
    // The dynamics module's energies against the closed forms (P up to its constant).
    EXPECT_NEAR(r.log.kinetic[k], 0.5 * inertia * qd * qd, 1e-12 * (1 + r.log.kinetic[k]));
    EXPECT_NEAR(r.log.potential[k] - r.log.potential[0], p.gravityMoment() * (std::sin(q) - std::sin(q0)), 1e-12);
    // And the simulated motion keeps the closed-form energy.
    EXPECT_NEAR(0.5 * inertia * qd * qd + p.gravityMoment() * std::sin(q), E0, 1e-8 * std::abs(E0));
    // q̈ in the log is the plant's: I q̈ = −m g l_c cos q.
    EXPECT_NEAR(r.log.qdd(k, 0), -p.gravityMoment() * std::cos(q) / inertia, 1e-10);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Integrators, PendulumPeriod,
    ::testing::Values(Case{Integrator::DormandPrince, false, true}, Case{Integrator::RK4, false, true},
                      Case{Integrator::DormandPrince, true, true}, Case{Integrator::RK4, true, true},
                      Case{Integrator::DormandPrince, true, false}),
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string name = info.param.integrator == Integrator::RK4 ? "RK4" : "DormandPrince";
      if (info.param.armature_in_model) name += info.param.armature_option ? "_Armature" : "_ArmatureSwitchedOff";
      return name;
    });

/// Viscous friction only, small swings: the linearised pendulum I q̈ + b q̇ + k q = 0 is a damped
/// oscillator; at small amplitude the simulated decay of the energy follows e^{−(b/I) t}
/// on average, and the logged energy never increases.
TEST(Pendulum, ViscousFrictionDissipatesMonotonically) {
  Pendulum p;
  p.G = 10;
  p.B = 2e-3;  // link side G²B = 0.2 N·m·s/rad
  const Robot robot = p.robot();
  SimulationOptions o;
  o.duration = 4.0;
  o.control_period = 0.01;
  o.log_period = 0.01;
  o.log_energy = true;
  o.abs_tol = o.rel_tol = 1e-11;
  ZeroTorque zero;
  const double q0 = -kPi / 2 + 0.05;
  const SimulationResult r = simulate(robot, zero, {VecX::Constant(1, q0), VecX::Zero(1)}, o);
  ASSERT_TRUE(r.ok()) << r.briefReport();
  // Energy at rest at the bottom, from the logged P(q0) and the closed form of P.
  const double e_min = r.log.potential[0] + p.gravityMoment() * (-1 - std::sin(q0));
  for (Eigen::Index k = 1; k < r.log.size(); ++k) EXPECT_LE(r.log.energy[k], r.log.energy[k - 1] + 1e-13);
  // Damped oscillator: E − E_min ∝ e^{−(b/I) t} averaged over a period (small amplitude).
  const double I = p.pivotInertia(), b = p.G * p.G * p.B;
  const double expected = std::exp(-(b / I) * o.duration);
  const double measured = (r.log.energy[r.log.size() - 1] - e_min) / (r.log.energy[0] - e_min);
  EXPECT_NEAR(measured / expected, 1.0, 0.2);  // within the within-period ripple of the decay
}

}  // namespace
}  // namespace trajkit

// Regularised Coulomb friction (Actuator::Tc_velocity) under the adaptive integrator: a joint
// that comes to rest inside its friction dead band used to make Dormand–Prince's step collapse
// (q̇ chatters around the jump of sign q̇); with the C¹ regularisation the run finishes in a
// bounded number of steps, the energy never increases, and RK4 agrees with Dormand–Prince.
#include <gtest/gtest.h>

#include <iostream>
#include <limits>
#include <string>

#include "sim_test_robots.hpp"
#include "trajkit/control/linearise.hpp"
#include "trajkit/sim/simulate.hpp"

namespace trajkit {
namespace {

using simtest::ZeroTorque;

constexpr double kHalfPi = 1.57079632679489661923;

/// The rod pendulum with Coulomb friction 0.8 N·m (against a gravity moment of 5.886 N·m: the
/// dead band around the bottom is |q + π/2| < asin(0.8/5.886) = 0.136 rad) and a little viscous
/// friction, released from rest 0.6 rad off the bottom: it swings a few times and sticks.
Robot frictionPendulum(double tcVelocity) {
  simtest::Pendulum p;
  p.B = 0.01;
  Robot r = p.robot();
  r.actuators[0].Tc_pos = 0.8;
  r.actuators[0].Tc_neg = -0.8;
  r.actuators[0].Tc_velocity = tcVelocity;
  return r;
}

SimulationInput pendulumStart() { return {VecX::Constant(1, -kHalfPi + 0.6), VecX::Zero(1)}; }

SimulationOptions adaptive(double duration) {
  SimulationOptions o;
  o.duration = duration;
  o.integrator = Integrator::DormandPrince;
  o.abs_tol = o.rel_tol = 1e-10;
  o.control_period = 0.1;  // τ = 0 throughout: long segments, so the step count is the integrator's
  o.log_period = 0.01;
  o.log_energy = true;
  return o;
}

double energyScale(const SimulationLog& log) {
  return std::max(std::abs(log.energy[0]), log.kinetic.maxCoeff());
}

/// Checks E(t_k) ≤ E(t_{k−1}) + tol·scale at every sample and prints the largest rise seen.
void expectEnergyNonIncreasing(const SimulationResult& r, double tol) {
  const double scale = energyScale(r.log);
  double rise = -std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 1; k < r.log.size(); ++k) {
    rise = std::max(rise, r.log.energy[k] - r.log.energy[k - 1]);
    ASSERT_LE(r.log.energy[k], r.log.energy[k - 1] + tol * scale) << "at t = " << r.log.t[k];
  }
  std::cout << "[ friction ] largest E(t_k) - E(t_k-1): " << rise << " J (scale " << scale << " J)\n";
}

TEST(RegularisedFriction, AdaptiveIntegratorBringsAStickingPendulumToRest) {
  ZeroTorque zero;
  const double vs = 1e-3;  // rad/s
  const SimulationResult r = simulate(frictionPendulum(vs), zero, pendulumStart(), adaptive(5.0));
  ASSERT_TRUE(r.ok()) << r.briefReport();
  // It came to rest inside the dead band (creeping below v_s), not at the bottom.
  const double offset = r.q_final[0] + kHalfPi;
  EXPECT_LT(std::abs(r.qd_final[0]), vs);
  EXPECT_LT(std::abs(offset), 0.136);
  EXPECT_GT(std::abs(offset), 0.01);
  // Bounded work: a few thousand steps (the band's damping 1.5·Tc/v_s = 1200 N·m·s/rad on an
  // inertia of 0.32 kg·m² limits the explicit step to about 1 ms while it sticks).
  EXPECT_LT(r.summary.steps + r.summary.rejected_steps, 20000) << r.summary.briefReport();
  expectEnergyNonIncreasing(r, 1e-10);
  EXPECT_LT(r.log.energy[r.log.size() - 1], r.log.energy[0] - 0.5);  // friction took most of it
  std::cout << "[ friction ] regularised v_s = " << vs << ": offset " << offset << " rad, "
            << r.briefReport() << "\n";
}

TEST(RegularisedFriction, ExactCoulombStallsTheAdaptiveIntegrator) {
  ZeroTorque zero;
  // The same case with the exact sign: the step collapses once the pendulum sticks. A step
  // budget 20× what the regularised run needs (about 5000 attempted steps) ends it long before
  // t = 5 s (measured: 500000 attempted steps reach only t = 1.48 s).
  SimulationOptions o = adaptive(5.0);
  o.max_steps = 100000;
  const SimulationResult exact = simulate(frictionPendulum(0.0), zero, pendulumStart(), o);
  EXPECT_FALSE(exact.ok());
  EXPECT_TRUE(exact.status == SimulationStatus::StepLimitReached || exact.status == SimulationStatus::StepSizeUnderflow)
      << exact.briefReport();
  EXPECT_LT(exact.final_time, 5.0);
  std::cout << "[ friction ] exact Coulomb: " << exact.briefReport() << "\n";
}

TEST(RegularisedFriction, Rk4AgreesWithDormandPrince) {
  ZeroTorque zero;
  const Robot robot = frictionPendulum(1e-2);
  SimulationOptions dp = adaptive(4.0), rk = adaptive(4.0);
  dp.abs_tol = dp.rel_tol = 1e-12;
  rk.integrator = Integrator::RK4;
  rk.step = 1e-4;
  const SimulationResult a = simulate(robot, zero, pendulumStart(), dp);
  const SimulationResult b = simulate(robot, zero, pendulumStart(), rk);
  ASSERT_TRUE(a.ok()) << a.briefReport();
  ASSERT_TRUE(b.ok()) << b.briefReport();
  ASSERT_EQ(a.log.size(), b.log.size());
  const double dq = (a.log.q - b.log.q).cwiseAbs().maxCoeff();
  const double dqd = (a.log.qd - b.log.qd).cwiseAbs().maxCoeff();
  const double dE = (a.log.energy - b.log.energy).cwiseAbs().maxCoeff();
  EXPECT_LT(dq, 1e-8);
  EXPECT_LT(dqd, 1e-7);
  EXPECT_LT(dE, 1e-7);
  expectEnergyNonIncreasing(a, 1e-11);
  expectEnergyNonIncreasing(b, 1e-11);
  std::cout << "[ friction ] RK4 vs DP: max |dq| " << dq << " rad, |dqd| " << dqd << " rad/s, |dE| " << dE
            << " J; DP " << a.summary.briefReport() << "; RK4 " << b.summary.briefReport() << "\n";
}

TEST(RegularisedFriction, Puma560WithCoulombFrictionUnderTheAdaptiveIntegrator) {
  ZeroTorque zero;
  // The case test_energy.cpp has to leave Coulomb friction out of: the unforced PUMA 560 with
  // its full friction model, every joint regularised over 0.01 rad/s.
  Robot robot = simtest::puma560();
  for (Actuator& act : robot.actuators) act.Tc_velocity = 0.01;
  VecX qd(6);
  qd << 0.8, -0.5, 0.7, 1.5, -1.2, 2.0;
  SimulationOptions o = adaptive(3.0);
  o.control_period = 0.01;
  const SimulationResult r = simulate(robot, zero, {simtest::pumaPose(), qd}, o);
  ASSERT_TRUE(r.ok()) << r.briefReport();
  expectEnergyNonIncreasing(r, 1e-9);
  const double scale = energyScale(r.log);
  EXPECT_LT(r.log.energy[r.log.size() - 1], r.log.energy[0] - 0.01 * scale);
  EXPECT_LT(r.summary.steps + r.summary.rejected_steps, 200000) << r.summary.briefReport();
  std::cout << "[ friction ] puma560 regularised, Dormand-Prince: E " << r.log.energy[0] << " -> "
            << r.log.energy[r.log.size() - 1] << " J; " << r.briefReport() << "\n";
}

TEST(RegularisedFriction, LinearisationAtRestHasTheBandSlopeAndNoKink) {
  // Hanging pendulum: q̈ = −(m g l_c/I)·δq − (B + 1.5·Tc/v_s)/I·δq̇ near rest (G = 1, Jm = 0).
  const double vs = 1e-3, inertia = simtest::Pendulum().pivotInertia();
  const VecX bottom = VecX::Constant(1, -kHalfPi);
  const auto reg = control::lineariseAtRest(frictionPendulum(vs), bottom);
  EXPECT_TRUE(reg.coulombKinks.empty());
  EXPECT_NEAR(reg.sys.A(1, 1), -(0.01 + 1.5 * 0.8 / vs) / inertia, 1e-9);
  EXPECT_NEAR(reg.sys.A(1, 0), -simtest::Pendulum().gravityMoment() / inertia, 1e-9);
  const auto exact = control::lineariseAtRest(frictionPendulum(0.0), bottom);
  ASSERT_EQ(exact.coulombKinks.size(), 1u);  // the jump: only the viscous slope is seen
  EXPECT_NEAR(exact.sys.A(1, 1), -0.01 / inertia, 1e-12);
  Robot asym = frictionPendulum(vs);
  asym.actuators[0].Tc_neg = -0.4;  // one-sided slopes differ: still listed, mean slope
  const auto a = control::lineariseAtRest(asym, bottom);
  EXPECT_EQ(a.coulombKinks.size(), 1u);
  EXPECT_NEAR(a.sys.A(1, 1), -(0.01 + 1.5 * 0.6 / vs) / inertia, 1e-9);
}

TEST(RegularisedFriction, RobotFileKey) {
  const std::string head =
      "name: p\njoints:\n  - dh: {theta: 0, d: 0, a: 0.8, alpha: 0}\n"
      "    link: {mass: 1.5, com: [-0.4, 0, 0], inertia: [0, 0.08, 0.08]}\n";
  const Robot r = parseRobot(head + "    actuator: {Tc: [0.8, -0.8], Tc_velocity: 2.5e-3}\n", "p.yaml");
  EXPECT_EQ(r.actuators[0].Tc_velocity, 2.5e-3);
  EXPECT_EQ(parseRobot(head + "    actuator: {Tc: [0.8, -0.8]}\n", "p.yaml").actuators[0].Tc_velocity, 0.0);
  try {
    parseRobot(head + "    actuator: {Tc: [0.8, -0.8], Tc_velocity: -1}\n", "p.yaml");
    ADD_FAILURE() << "a negative Tc_velocity was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_EQ(e.where().file, "p.yaml");
    EXPECT_EQ(e.where().line, 5) << e.what();
  }
}

}  // namespace
}  // namespace trajkit

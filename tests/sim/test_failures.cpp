// Failures are reported in the status with the time, never as NaN output; bad input throws.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim_test_robots.hpp"
#include "trajkit/sim/simulate.hpp"

namespace trajkit {
namespace {

using simtest::Pendulum;

void expectFiniteLog(const SimulationResult& r) {
  EXPECT_TRUE(r.log.t.allFinite());
  EXPECT_TRUE(r.log.q.allFinite());
  EXPECT_TRUE(r.log.qd.allFinite());
  EXPECT_TRUE(r.log.qdd.allFinite());
  EXPECT_TRUE(r.log.tau.allFinite());
  EXPECT_TRUE(r.q_final.allFinite());
  EXPECT_TRUE(r.qd_final.allFinite());
}

class Divergence : public ::testing::TestWithParam<Integrator> {};

TEST_P(Divergence, UnstableFeedbackIsStoppedAtTheDivergenceLimit) {
  // No gravity, τ = +k q with k = I: I q̈ = k q, so q = q0 cosh t (q̇ = q0 sinh t < q), which
  // crosses the limit L at t* = acosh(L/q0). The 0.1 ms hold delays this by O(T_s) only.
  Pendulum p;
  const Robot robot = p.robot();
  const double k = p.pivotInertia();
  FunctionController positive([k](double, const VecX& q, const VecX&) { return VecX(k * q); });
  SimulationOptions o;
  o.integrator = GetParam();
  o.duration = 20.0;
  o.control_period = 1e-4;
  o.log_period = 0.01;
  o.step = 1e-4;
  o.dynamics.gravity = false;
  o.divergence_limit = 1e3;
  const double q0 = 0.01;
  const SimulationResult r = simulate(robot, positive, {VecX::Constant(1, q0), VecX::Zero(1)}, o);
  EXPECT_EQ(r.status, SimulationStatus::NumericalFailure);
  EXPECT_NE(r.message.find("diverged"), std::string::npos) << r.message;
  const double t_star = std::acosh(1e3 / q0);
  EXPECT_NEAR(r.failure_time, t_star, 2e-3) << r.briefReport();
  EXPECT_LE(r.final_time, r.failure_time);
  EXPECT_GT(r.final_time, r.failure_time - 0.01);
  EXPECT_LE(std::abs(r.q_final[0]), 1e3);
  expectFiniteLog(r);
  EXPECT_LE(r.log.t[r.log.size() - 1], r.failure_time);
  EXPECT_NEAR(static_cast<double>(r.log.size()), std::floor(t_star / 0.01) + 1, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Integrators, Divergence, ::testing::Values(Integrator::DormandPrince, Integrator::RK4),
                         [](const ::testing::TestParamInfo<Integrator>& info) {
                           return std::string(info.param == Integrator::RK4 ? "RK4" : "DormandPrince");
                         });

TEST(Failures, NonFiniteTorqueStopsTheRunAtItsControlInstant) {
  const Robot robot = Pendulum{}.robot();
  FunctionController bad([](double t, const VecX&, const VecX&) {
    return VecX::Constant(1, t >= 0.5 - 1e-12 ? std::numeric_limits<double>::quiet_NaN() : 0.1);
  });
  SimulationOptions o;
  o.duration = 1.0;
  o.control_period = 0.1;
  o.log_period = 0.05;
  const SimulationResult r = simulate(robot, bad, {VecX::Constant(1, -1.0), VecX::Zero(1)}, o);
  EXPECT_EQ(r.status, SimulationStatus::NumericalFailure);
  EXPECT_DOUBLE_EQ(r.failure_time, 0.5);
  EXPECT_DOUBLE_EQ(r.final_time, 0.5);  // the state at 0.5 s was still good
  EXPECT_EQ(r.log.size(), 10);          // rows 0 .. 0.45 s
  EXPECT_NE(r.message.find("non-finite torque"), std::string::npos) << r.message;
  expectFiniteLog(r);
  EXPECT_NE(r.briefReport().find("NumericalFailure"), std::string::npos);
}

TEST(Failures, SingularInertiaAtTheStartIsReportedNotLooped) {
  // A massless link without armature: H(q0) is singular, so the very first log sample fails.
  // (Regression: the logging loop used to retry the failed sample forever.)
  Pendulum p;
  Robot r = p.robot();
  r.links[0].mass = 0;
  r.links[0].inertia.setZero();
  r.actuators[0].Jm = 0;
  FunctionController zero([](double, const VecX& q, const VecX&) { return VecX::Zero(q.size()); });
  for (Integrator integrator : {Integrator::RK4, Integrator::DormandPrince}) {
    SimulationOptions o;
    o.duration = 0.1;
    o.integrator = integrator;
    const SimulationResult res = simulate(r, zero, {VecX::Zero(1), VecX::Zero(1), 0.0}, o);
    EXPECT_EQ(res.status, SimulationStatus::NumericalFailure);
    EXPECT_NE(res.message.find("not positive definite"), std::string::npos) << res.message;
    EXPECT_EQ(res.log.size(), 0);
  }
}

TEST(Failures, StepLimit) {
  const Robot robot = Pendulum{}.robot();
  simtest::ZeroTorque zero;
  SimulationOptions o;
  o.duration = 1.0;
  o.integrator = Integrator::RK4;
  o.step = 1e-3;
  o.max_steps = 100;
  const SimulationResult r = simulate(robot, zero, {VecX::Constant(1, 0.0), VecX::Zero(1)}, o);
  EXPECT_EQ(r.status, SimulationStatus::StepLimitReached);
  EXPECT_EQ(r.summary.steps, 100);
  EXPECT_NEAR(r.final_time, 0.1, 1e-12);
  expectFiniteLog(r);
}

TEST(Failures, StiffFrictionUnderflowsTheAdaptiveStep) {
  // Link-side damping G²B / I ≈ 3e8 1/s: explicit Dormand–Prince is stable only for steps of
  // about 1e-8 s, below min_step = 1e-6 s.
  Pendulum p;
  p.B = 1e8;
  const Robot robot = p.robot();
  simtest::ZeroTorque zero;
  SimulationOptions o;
  o.duration = 0.01;
  o.min_step = 1e-6;
  const SimulationResult r = simulate(robot, zero, {VecX::Constant(1, 0.0), VecX::Constant(1, 1.0)}, o);
  EXPECT_EQ(r.status, SimulationStatus::StepSizeUnderflow) << r.briefReport();
  EXPECT_GT(r.summary.rejected_steps, 0);
  expectFiniteLog(r);
}

TEST(Failures, BadInputThrows) {
  const Robot robot = Pendulum{}.robot();
  simtest::ZeroTorque zero;
  const SimulationInput good{VecX::Zero(1), VecX::Zero(1)};
  auto throwsBadInput = [&](const SimulationInput& in, const SimulationOptions& o) {
    try {
      simulate(robot, zero, in, o);
    } catch (const Error& e) {
      return e.kind() == ErrorKind::BadInput;
    }
    return false;
  };
  EXPECT_TRUE(throwsBadInput({VecX::Zero(2), VecX::Zero(1)}, {}));
  EXPECT_TRUE(throwsBadInput({VecX::Constant(1, NAN), VecX::Zero(1)}, {}));
  SimulationOptions o;
  o.duration = -1;
  EXPECT_TRUE(throwsBadInput(good, o));
  o = {};
  o.control_period = 0;
  EXPECT_TRUE(throwsBadInput(good, o));
  o = {};
  o.torque_limits = TorqueLimitMode::Explicit;  // but no tau_max
  EXPECT_TRUE(throwsBadInput(good, o));
  o.tau_max = VecX::Constant(1, -1.0);
  EXPECT_TRUE(throwsBadInput(good, o));
  o = {};
  o.integrator = Integrator::RK4;
  o.step = 0;
  EXPECT_TRUE(throwsBadInput(good, o));
  o = {};
  o.abs_tol = o.rel_tol = 0;
  EXPECT_TRUE(throwsBadInput(good, o));
  EXPECT_FALSE(throwsBadInput(good, {}));
}

}  // namespace
}  // namespace trajkit

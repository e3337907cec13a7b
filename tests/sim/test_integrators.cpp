// Independent integrators agree on a smooth case, and the adaptive one's dense output (log rows
// inside its steps) matches RK4, which lands on every log instant.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_robots.hpp"
#include "trajkit/dynamics/forward_dynamics.hpp"
#include "trajkit/sim/simulate.hpp"
#include "trajkit/sim/torque_profile.hpp"

namespace trajkit {
namespace {

TEST(Integrators, Rk4AndDormandPrinceAgreeOnPuma560) {
  const Robot robot = simtest::puma560();
  TorqueProfile profile([](double t) {
    VecX tau(6);
    for (int i = 0; i < 6; ++i) tau[i] = (i < 3 ? 5.0 : 0.5) * std::sin((1.0 + i) * t + 0.3 * i);
    return tau;
  });
  SimulationOptions o;
  o.duration = 1.0;
  o.control_period = 1e-3;
  o.log_period = 7e-4;  // not a multiple of the control period: DP logs from its dense output
  o.dynamics.friction = false;  // Coulomb friction is discontinuous in q̇: not a smooth case
  const SimulationInput in{simtest::pumaPose(), VecX::Constant(6, 0.3)};

  o.integrator = Integrator::RK4;
  o.step = 2.5e-4;
  const SimulationResult rk4 = simulate(robot, profile, in, o);
  o.integrator = Integrator::DormandPrince;
  o.abs_tol = o.rel_tol = 1e-12;
  const SimulationResult dp = simulate(robot, profile, in, o);
  ASSERT_TRUE(rk4.ok()) << rk4.briefReport();
  ASSERT_TRUE(dp.ok()) << dp.briefReport();
  ASSERT_EQ(rk4.log.size(), dp.log.size());
  EXPECT_EQ(rk4.log.t, dp.log.t);
  const double dq = (rk4.log.q - dp.log.q).cwiseAbs().maxCoeff();
  const double dqd = (rk4.log.qd - dp.log.qd).cwiseAbs().maxCoeff();
  EXPECT_LT(dq, 1e-9);
  EXPECT_LT(dqd, 1e-8);
  EXPECT_EQ(rk4.log.tau, dp.log.tau);  // the same held torques
  // The motion is large compared with the agreement.
  EXPECT_GT((dp.log.q.bottomRows(1) - dp.log.q.topRows(1)).cwiseAbs().maxCoeff(), 0.1);
  std::cout << "[ integrators ] max |Δq| " << dq << ", |Δq̇| " << dqd << "\n  RK4: " << rk4.briefReport()
            << "\n  DP:  " << dp.briefReport() << "\n";
}

TEST(Integrators, LoggedAccelerationIsThePlants) {
  const Robot robot = simtest::puma560();
  TorqueProfile profile([](double t) { return VecX(VecX::Constant(6, std::cos(5 * t))); });
  SimulationOptions o;
  o.duration = 0.3;
  o.log_period = 0.013;
  // Started at rest, Coulomb friction would make the joints stick and q̇ chatter (see
  // test_energy.cpp); this test is about the log, so the plant is frictionless.
  o.dynamics.friction = false;
  const SimulationResult r = simulate(robot, profile, {simtest::pumaPose(), VecX::Zero(6)}, o);
  ASSERT_TRUE(r.ok()) << r.briefReport();
  for (Eigen::Index k = 0; k < r.log.size(); ++k) {
    const VecX qdd = forwardDynamics(robot, r.log.q.row(k).transpose(), r.log.qd.row(k).transpose(),
                                     r.log.tau.row(k).transpose(), o.dynamics);
    EXPECT_LT((qdd - r.log.qdd.row(k).transpose()).cwiseAbs().maxCoeff(), 1e-12 * (1 + qdd.norm()));
  }
}

TEST(Integrators, DormandPrinceTakesLargeStepsWhenTheControlPeriodAllows) {
  // One control instant per second: the adaptive integrator should need far fewer steps than
  // RK4 at 1e-3 would (error control, not the instants, sets the step).
  const Robot robot = simtest::planar2r();
  simtest::ZeroTorque zero;
  SimulationOptions o;
  o.duration = 5.0;
  o.control_period = 1.0;
  o.log_period = 0.5;
  o.abs_tol = o.rel_tol = 1e-8;
  const SimulationResult r = simulate(robot, zero, {Eigen::Vector2d(0.3, 0.2), VecX::Zero(2)}, o);
  ASSERT_TRUE(r.ok()) << r.briefReport();
  EXPECT_LT(r.summary.steps, 2000);
  EXPECT_GT(r.summary.steps, 5);
  EXPECT_EQ(r.summary.controller_calls, 5);
  EXPECT_NE(r.briefReport().find("Finished"), std::string::npos);
}

}  // namespace
}  // namespace trajkit

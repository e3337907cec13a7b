// PD + gravity compensation τ = Kp(q_d − q) − Kd q̇ + g(q) regulates any set point of the
// rigid robot (Lyapunov/LaSalle); plain PD leaves the gravity sag Kp⁻¹ g(q_∞).
#include <gtest/gtest.h>

#include "sim_test_robots.hpp"
#include "trajkit/dynamics/rnea.hpp"
#include "trajkit/sim/pd_gravity.hpp"
#include "trajkit/sim/simulate.hpp"

namespace trajkit {
namespace {

struct RegulationCase {
  Robot robot;
  VecX q0, q_d, kp, kd;
  double duration;
};

RegulationCase pumaSetup() {
  RegulationCase s;
  s.robot = simtest::puma560();
  s.q0 = simtest::pumaPose();
  s.q_d.resize(6);
  s.q_d << -0.3, -0.2, 0.5, -0.4, 1.2, 0.6;
  s.kp.resize(6);
  s.kp << 400, 400, 200, 50, 50, 50;
  s.kd.resize(6);
  s.kd << 100, 100, 50, 10, 10, 10;
  s.duration = 6.0;
  return s;
}

RegulationCase planarSetup() {
  RegulationCase s;
  s.robot = simtest::planar2r();
  s.q0 = Eigen::Vector2d(-1.2, 0.4);
  s.q_d = Eigen::Vector2d(0.7, -0.9);
  s.kp = Eigen::Vector2d(100, 60);
  s.kd = Eigen::Vector2d(30, 15);
  s.duration = 6.0;
  return s;
}

SimulationOptions settleOptions(double duration) {
  SimulationOptions o;
  o.duration = duration;
  o.control_period = 1e-3;
  o.log_period = 0.1;
  o.dynamics.friction = false;  // Coulomb friction would leave a dead band around q_d
  return o;
}

class PdGravity : public ::testing::TestWithParam<int> {
 protected:
  RegulationCase regulationCase() const { return GetParam() == 0 ? pumaSetup() : planarSetup(); }
};

TEST_P(PdGravity, SettlesToTheSetPoint) {
  const RegulationCase s = regulationCase();
  PdGravityController pd(s.robot, s.q_d, s.kp.asDiagonal(), s.kd.asDiagonal());
  const SimulationResult r = simulate(s.robot, pd, {s.q0, VecX::Zero(s.q0.size())}, settleOptions(s.duration));
  ASSERT_TRUE(r.ok()) << r.briefReport();
  const double error = (r.q_final - s.q_d).cwiseAbs().maxCoeff();
  EXPECT_LT(error, 1e-4) << r.briefReport();
  EXPECT_LT(r.qd_final.cwiseAbs().maxCoeff(), 1e-3);
  // At rest at q_d the controller's torque is the gravity torque that holds the arm there.
  const VecX g = computeGravity<double>(s.robot, s.q_d);
  const VecX tau_end = r.log.tau.row(r.log.size() - 1).transpose();
  EXPECT_LT((tau_end - g).cwiseAbs().maxCoeff(), 1e-2 * (1 + g.cwiseAbs().maxCoeff()));
  std::cout << "[ pd ] " << s.robot.name << " final error " << error << " rad; " << r.briefReport() << "\n";
}

TEST_P(PdGravity, PlainPdSagsUnderGravity) {
  const RegulationCase s = regulationCase();
  PdGravityController pd(s.robot, s.q_d, s.kp.asDiagonal(), s.kd.asDiagonal(), /*gravity_compensation=*/false);
  const SimulationResult r = simulate(s.robot, pd, {s.q0, VecX::Zero(s.q0.size())}, settleOptions(s.duration));
  ASSERT_TRUE(r.ok()) << r.briefReport();
  // Equilibrium Kp (q_d − q_∞) = g(q_∞): the error is the gravity sag, to first order Kp⁻¹ g(q_d).
  const VecX e = s.q_d - r.q_final;
  const VecX g = computeGravity<double>(s.robot, r.q_final);
  EXPECT_LT((s.kp.asDiagonal() * e - g).cwiseAbs().maxCoeff(), 1e-3 * (1 + g.cwiseAbs().maxCoeff()));
  EXPECT_GT(e.cwiseAbs().maxCoeff(), 1e-2);
}

INSTANTIATE_TEST_SUITE_P(Robots, PdGravity, ::testing::Values(0, 1),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return std::string(info.param == 0 ? "Puma560" : "Planar2R");
                         });

TEST(PdGravityController, RejectsInconsistentSizes) {
  const Robot robot = simtest::planar2r();
  EXPECT_THROW(PdGravityController(robot, VecX::Zero(3), MatX::Identity(2, 2), MatX::Identity(2, 2)), Error);
  EXPECT_THROW(PdGravityController(robot, VecX::Zero(2), MatX::Identity(3, 3), MatX::Identity(2, 2)), Error);
}

}  // namespace
}  // namespace trajkit

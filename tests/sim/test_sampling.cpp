// The sampled controller: called exactly at t0 + k·T_s with the state at that instant, its torque
// held (zero-order hold) until the next instant, and clipped by the torque limits.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim_test_robots.hpp"
#include "trajkit/sim/pd_gravity.hpp"
#include "trajkit/sim/simulate.hpp"
#include "trajkit/sim/torque_profile.hpp"

namespace trajkit {
namespace {

struct Call {
  double t;
  VecX q, qd, tau;
};

/// PD + gravity that records every call.
class Recording final : public Controller {
 public:
  explicit Recording(Controller& inner) : inner_(inner) {}
  void reset() override { calls.clear(); inner_.reset(); }
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override {
    inner_.compute(t, q, qd, tau);
    calls.push_back({t, q, qd, tau});
  }
  std::vector<Call> calls;

 private:
  Controller& inner_;
};

class ZeroOrderHold : public ::testing::TestWithParam<Integrator> {};

TEST_P(ZeroOrderHold, TorqueIsPiecewiseConstantBetweenControlInstants) {
  const Robot robot = simtest::planar2r();
  PdGravityController pd(robot, Eigen::Vector2d(0.5, -0.5), Eigen::Vector2d(80, 40).asDiagonal(),
                         Eigen::Vector2d(10, 5).asDiagonal());
  Recording rec(pd);
  SimulationOptions o;
  o.integrator = GetParam();
  o.duration = 0.5;
  o.control_period = 0.01;
  o.log_period = 0.001;  // ten log rows per held torque
  const VecX q0 = Eigen::Vector2d(-0.5, 0.3);
  const SimulationResult r = simulate(robot, rec, {q0, VecX::Zero(2)}, o);
  ASSERT_TRUE(r.ok()) << r.briefReport();
  ASSERT_EQ(r.log.size(), 501);
  ASSERT_EQ(rec.calls.size(), 50u);
  EXPECT_EQ(r.summary.controller_calls, 50);
  int changes = 0;
  for (Eigen::Index k = 0; k < r.log.size(); ++k) {
    const double t = r.log.t[k];
    EXPECT_NEAR(t, 0.001 * static_cast<double>(k), 1e-12);
    // The held torque is the one computed at the last control instant at or before t
    // (at the end time: the torque held over the last period).
    const std::size_t j = std::min<std::size_t>(static_cast<std::size_t>(std::floor(t / 0.01 + 1e-9)), 49);
    EXPECT_EQ(r.log.tau.row(k), rec.calls[j].tau.transpose()) << "at t = " << t;
    if (k > 0 && r.log.tau.row(k) != r.log.tau.row(k - 1)) {
      ++changes;
      EXPECT_EQ(k % 10, 0) << "the torque changed between control instants, at t = " << t;
    }
  }
  EXPECT_EQ(changes, 49);  // it does change at every control instant (the arm moves)
  for (std::size_t j = 0; j < rec.calls.size(); ++j) {
    EXPECT_NEAR(rec.calls[j].t, 0.01 * static_cast<double>(j), 1e-12);
    // The controller saw the state of the plant at its instant: the log row at that instant.
    const Eigen::Index k = static_cast<Eigen::Index>(10 * j);
    EXPECT_EQ(rec.calls[j].q.transpose(), r.log.q.row(k));
    EXPECT_EQ(rec.calls[j].qd.transpose(), r.log.qd.row(k));
  }
}

TEST_P(ZeroOrderHold, TorqueProfileIsSampledAtTheControlInstants) {
  const Robot robot = simtest::planar2r();
  TorqueProfile profile([](double t) { return VecX(Eigen::Vector2d(std::sin(7 * t), 2 * std::cos(3 * t))); });
  SimulationOptions o;
  o.integrator = GetParam();
  o.duration = 0.2;
  o.control_period = 0.004;
  o.log_period = 0.0005;
  const SimulationResult r = simulate(robot, profile, {VecX::Zero(2), VecX::Zero(2)}, o);
  ASSERT_TRUE(r.ok()) << r.briefReport();
  for (Eigen::Index k = 0; k + 1 < r.log.size(); ++k) {
    const double tk = 0.004 * std::floor(r.log.t[k] / 0.004 + 1e-9);
    EXPECT_DOUBLE_EQ(r.log.tau(k, 0), std::sin(7 * tk));
    EXPECT_DOUBLE_EQ(r.log.tau(k, 1), 2 * std::cos(3 * tk));
  }
}

INSTANTIATE_TEST_SUITE_P(Integrators, ZeroOrderHold,
                         ::testing::Values(Integrator::DormandPrince, Integrator::RK4),
                         [](const ::testing::TestParamInfo<Integrator>& info) {
                           return std::string(info.param == Integrator::RK4 ? "RK4" : "DormandPrince");
                         });

TEST(ZeroOrderHold, UnalignedPeriodsAndEndTime) {
  // Control 3 ms, log 2 ms, end at 10 ms: control instants 0,3,6,9 ms; log rows 0,2,4,6,8,10 ms.
  const Robot robot = simtest::planar2r();
  simtest::ZeroTorque zero;
  Recording rec(zero);
  SimulationOptions o;
  o.duration = 0.010;
  o.control_period = 0.003;
  o.log_period = 0.002;
  const SimulationResult r = simulate(robot, rec, {VecX::Zero(2), VecX::Zero(2)}, o);
  ASSERT_TRUE(r.ok()) << r.briefReport();
  ASSERT_EQ(rec.calls.size(), 4u);
  EXPECT_NEAR(rec.calls[3].t, 0.009, 1e-15);
  ASSERT_EQ(r.log.size(), 6);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(r.log.t[k], 0.002 * k, 1e-15);
  EXPECT_DOUBLE_EQ(r.final_time, 0.010);
}

class TorqueLimits : public ::testing::TestWithParam<TorqueLimitMode> {};

TEST_P(TorqueLimits, AppliedTorqueStaysWithinTheBounds) {
  Robot robot = simtest::planar2r();
  const Eigen::Vector2d bound(40, 15);
  robot.joints[0].limits.tau_max = bound[0];
  robot.joints[1].limits.tau_max = bound[1];
  // Stiff gains and a far set point: the unlimited torque would be several times the bounds.
  PdGravityController pd(robot, Eigen::Vector2d(1.0, -1.0), Eigen::Vector2d(400, 200).asDiagonal(),
                         Eigen::Vector2d(40, 20).asDiagonal());
  SimulationOptions o;
  o.duration = 1.0;
  o.log_period = 0.001;
  o.torque_limits = GetParam();
  if (GetParam() == TorqueLimitMode::Explicit) o.tau_max = bound;
  const SimulationInput in{Eigen::Vector2d(-0.5, 0.5), VecX::Zero(2)};
  const SimulationResult r = simulate(robot, pd, in, o);
  ASSERT_TRUE(r.ok()) << r.briefReport();
  for (int i = 0; i < 2; ++i) {
    EXPECT_LE(r.log.tau.col(i).cwiseAbs().maxCoeff(), bound[i]);
    EXPECT_EQ(r.log.tau.col(i).cwiseAbs().maxCoeff(), bound[i]);  // the bound is reached
  }
  EXPECT_GT(r.summary.saturated_controls, 0);
  EXPECT_LT(r.summary.saturated_controls, r.summary.controller_calls);

  // Without limits the same run needs far more torque: the check above is not vacuous.
  o.torque_limits = TorqueLimitMode::Off;
  const SimulationResult free = simulate(robot, pd, in, o);
  ASSERT_TRUE(free.ok());
  EXPECT_GT(free.log.tau.col(0).cwiseAbs().maxCoeff(), 3 * bound[0]);
  EXPECT_EQ(free.summary.saturated_controls, 0);
}

INSTANTIATE_TEST_SUITE_P(Modes, TorqueLimits,
                         ::testing::Values(TorqueLimitMode::FromRobot, TorqueLimitMode::Explicit),
                         [](const ::testing::TestParamInfo<TorqueLimitMode>& info) {
                           return std::string(info.param == TorqueLimitMode::FromRobot ? "FromRobot" : "Explicit");
                         });

TEST(TorqueProfile, TableInterpolation) {
  VecX times(3);
  times << 0.0, 1.0, 3.0;
  MatX values(3, 2);
  values << 0, 10, 2, 20, 6, 0;
  const TorqueProfile linear(times, values, Interpolation::Linear);
  const TorqueProfile zoh(times, values, Interpolation::ZeroOrder);
  EXPECT_EQ(linear.at(0.5), Eigen::Vector2d(1, 15));
  EXPECT_EQ(linear.at(2.0), Eigen::Vector2d(4, 10));
  EXPECT_EQ(linear.at(-1.0), Eigen::Vector2d(0, 10));  // held before the first sample
  EXPECT_EQ(linear.at(5.0), Eigen::Vector2d(6, 0));    // and after the last
  EXPECT_EQ(zoh.at(0.5), Eigen::Vector2d(0, 10));
  EXPECT_EQ(zoh.at(1.0), Eigen::Vector2d(2, 20));
  EXPECT_EQ(zoh.at(2.999), Eigen::Vector2d(2, 20));
  EXPECT_EQ(zoh.at(3.0), Eigen::Vector2d(6, 0));

  VecX bad_times(3);
  bad_times << 0.0, 1.0, 1.0;
  EXPECT_THROW(TorqueProfile(bad_times, values, Interpolation::Linear), Error);
  EXPECT_THROW(TorqueProfile(times, MatX::Zero(2, 2), Interpolation::Linear), Error);
}

TEST(TorqueProfile, TableDrivesTheSimulationAndChecksItsWidth) {
  const Robot robot = simtest::planar2r();
  VecX times(2);
  times << 0.0, 0.1;
  MatX values(2, 2);
  values << 0, 0, 1, -1;
  TorqueProfile profile(times, values, Interpolation::Linear);
  SimulationOptions o;
  o.duration = 0.2;
  o.control_period = 0.01;
  o.log_period = 0.01;
  const SimulationResult r = simulate(robot, profile, {VecX::Zero(2), VecX::Zero(2)}, o);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.log.tau(5, 0), 0.5, 1e-12);
  EXPECT_NEAR(r.log.tau(5, 1), -0.5, 1e-12);
  EXPECT_EQ(r.log.tau(15, 0), 1.0);

  TorqueProfile three(times, MatX::Zero(2, 3), Interpolation::Linear);
  EXPECT_THROW(simulate(robot, three, {VecX::Zero(2), VecX::Zero(2)}, o), Error);
}

}  // namespace
}  // namespace trajkit

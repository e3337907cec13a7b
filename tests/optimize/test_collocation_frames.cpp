// Tool-frame goals and vias solved by collocation (spec/70 §O10 T-O15, T-O16): a frame goal
// reaches the same optimum as the joint goal it stands for, and frame vias are passed exactly.
#include <gtest/gtest.h>

#include <numbers>

#include "collocation_fixtures.hpp"
#include "trajkit/io/robot_file.hpp"

namespace trajkit::optimize {
namespace {

constexpr double kPi = std::numbers::pi;

struct Arm {
  Robot robot = loadRobot("ref_arm2");
  CollocationProblem problem() const {  // REF-ARM2 minimum energy, T = 1 s, (−π/2, 0) → (0.3, 1.2)
    VecX q0(2), q1(2);
    q0 << -kPi / 2, 0;
    q1 << 0.3, 1.2;
    CollocationProblem p = testing::restToRest(robot, q0, q1);
    p.limits.qd_max = VecX::Constant(2, 3.0);
    p.limits.tau_max = VecX::Constant(2, 40.0), p.limits.tau_min = -p.limits.tau_max;
    p.objective.time = 0, p.objective.energy = 1;
    p.time.fixed = true, p.time.T = 1;
    p.intervals = 30;
    return p;
  }
};

FrameTarget positionOf(const Robot& robot, const VecX& q) {
  FrameTarget t;
  t.tool = robot.tool;
  t.target = toolFrame(robot, robot.tool, q);
  t.position = {true, true, false};
  t.orientation = FrameTarget::Orientation::None;
  return t;
}

CollocationResult solve(CollocationProblem p) {
  guessFrameWaypoints(p);
  checkWellPosed(p);
  return solveTrajectory(p, SolverOptions{}, fromPlanner(p, BlendKind::Quartic));
}

TEST(CollocationFrames, PositionGoalGivesTheJointGoalsOptimum) {  // T-O15
  const Arm arm;
  const CollocationResult joint = solve(arm.problem());
  CollocationProblem p = arm.problem();
  p.goal.frame = positionOf(arm.robot, p.goal.q);
  p.goal.q = p.start.q;  // only the guess: replaced by the IK branch nearest to the start
  const CollocationResult frame = solve(p);
  ASSERT_EQ(joint.summary.status, Status::Optimal);
  ASSERT_EQ(frame.summary.status, Status::Optimal);
  EXPECT_NEAR(frame.objective.value, joint.objective.value, 1e-6 * joint.objective.value);
  ASSERT_TRUE(frame.goal_frame_error);
  EXPECT_LE(frame.goal_frame_error->position, 1e-8);
  EXPECT_TRUE(std::isnan(frame.goal_frame_error->orientation));
  EXPECT_NEAR(frame.q(frame.q.rows() - 1, 0), 0.3, 1e-6);
  EXPECT_NEAR(frame.q(frame.q.rows() - 1, 1), 1.2, 1e-6);
  EXPECT_EQ(frame.transcription.constraints, joint.transcription.constraints + 2);
}

TEST(CollocationFrames, FrameViaIsPassedAtItsTimeAndFreeTimeIsNoWorse) {  // T-O16
  const Arm arm;
  VecX qv(2);
  qv << -0.6, 0.9;
  CollocationProblem p = arm.problem();  // minimum time through a position via at t = 0.5 s
  p.objective.time = 1, p.objective.energy = 0, p.objective.reg_torque = 1e-2;
  p.objective.normalise = Normalise::Limits;
  p.time.fixed = false;
  p.vias.push_back({qv, 0.5, false, std::nullopt, std::nullopt});
  p.intervals = 20;
  const CollocationResult joint = solve(p);
  p.vias[0].frame = positionOf(arm.robot, qv);
  p.vias[0].q = p.start.q;  // only the guess
  const CollocationResult timed = solve(p);
  ASSERT_EQ(joint.summary.status, Status::Optimal) << joint.summary.message;
  ASSERT_EQ(timed.summary.status, Status::Optimal) << timed.summary.message;
  EXPECT_NEAR(timed.phase_durations[0], 0.5, 1e-8);
  ASSERT_TRUE(timed.via_frame_errors[0]);
  EXPECT_LE(timed.via_frame_errors[0]->position, 1e-8);
  EXPECT_NEAR(timed.objective.value, joint.objective.value, 1e-6 * joint.objective.value);  // same via q
  p.vias[0].time.reset();
  const CollocationResult free = solve(p);
  ASSERT_EQ(free.summary.status, Status::Optimal) << free.summary.message;
  EXPECT_LE(free.via_frame_errors[0]->position, 1e-8);
  EXPECT_LE(free.objective.value, timed.objective.value * (1 + 1e-8));
  EXPECT_NEAR(free.phase_durations[0] + free.phase_durations[1], free.duration, 1e-12);
}

}  // namespace
}  // namespace trajkit::optimize

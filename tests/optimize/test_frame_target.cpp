// Tool-frame goal and via rows (spec/70 §O2.6, §O2.7): residual values, Jacobians against
// central differences, the θ = π branch excluded, and the IK initial guess.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "trajkit/core/rotation.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/optimize/frame_target.hpp"

namespace trajkit::optimize {
namespace {

FrameTarget at(const Robot& robot, const VecX& q) {
  FrameTarget t;
  t.tool = robot.tool;
  t.target = toolFrame(robot, robot.tool, q);
  return t;
}

TEST(FrameTarget, ResidualVanishesAtTheTargetAndJacobianMatchesDifferences) {  // T-O3 (FK rows)
  const Robot puma = loadRobot("puma560");
  VecX q0(6), q(6);
  q0 << 1.0, 0.4, -0.8, 0.6, -0.7, 1.3;
  q << 0.9, 0.5, -0.6, 0.4, -0.5, 1.1;
  for (auto o : {FrameTarget::Orientation::Full, FrameTarget::Orientation::ZAxis, FrameTarget::Orientation::None}) {
    FrameTarget t = at(puma, q0);
    t.orientation = o;
    t.tool.p = Vec3(0.01, -0.02, 0.1);  // a tool E′ other than the robot's
    t.target = toolFrame(puma, t.tool, q0);
    if (o == FrameTarget::Orientation::None) t.position = {true, false, true};
    const int m = frameRowCount(t);
    std::vector<double> r(static_cast<std::size_t>(m)), J(static_cast<std::size_t>(m * 6)), rp(r), rm(r);
    frameResidual(puma, t, q0.data(), r.data());
    for (int i = 0; i < m; ++i) {
      const bool safeguard = o != FrameTarget::Orientation::None && i == m - 1;
      EXPECT_NEAR(r[static_cast<std::size_t>(i)], safeguard ? (o == FrameTarget::Orientation::Full ? 3.0 : 1.0) : 0.0, 1e-14);
    }
    frameResidual(puma, t, q.data(), r.data(), J.data());
    for (int j = 0; j < 6; ++j) {
      VecX a = q, b = q;
      a[j] += 1e-6, b[j] -= 1e-6;
      frameResidual(puma, t, a.data(), rp.data());
      frameResidual(puma, t, b.data(), rm.data());
      for (int i = 0; i < m; ++i)
        EXPECT_NEAR(J[static_cast<std::size_t>(i * 6 + j)], (rp[static_cast<std::size_t>(i)] - rm[static_cast<std::size_t>(i)]) / 2e-6, 1e-8);
    }
  }
}

TEST(FrameTarget, HalfTurnIsExcludedBySafeguard) {  // T-O15: R = R*·Rot(z, π) gives r_R = 0, c_R = −1
  const Robot puma = loadRobot("puma560");
  VecX q(6);
  q << 0.2, 0.3, -0.4, 0.5, 0.6, 0.7;
  FrameTarget t = at(puma, q);
  t.target.R = t.target.R * rotZ(std::numbers::pi);
  std::vector<double> r(7), lo(7), hi(7);
  frameResidual(puma, t, q.data(), r.data());
  frameRowBounds(t, lo.data(), hi.data());
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(r[static_cast<std::size_t>(i)], 0.0, 1e-15);
  EXPECT_NEAR(r[6], -1.0, 1e-14);
  EXPECT_LT(r[6], lo[6]);  // infeasible: never accepted
  EXPECT_NEAR(frameError(puma, t, q).orientation, std::numbers::pi, 1e-12);
}

TEST(FrameTarget, GuessReachesTheFrameFromAnalyticAndNumericStarts) {
  const Robot puma = loadRobot("puma560");
  VecX q(6), seed(6);
  q << 1.0, 0.4, -0.8, 0.6, -0.7, 1.3;
  seed << 0.8, 0.3, -0.6, 0.5, -0.5, 1.0;
  FrameTarget t = at(puma, q);
  const VecX lo = VecX::Constant(6, -10), hi = VecX::Constant(6, 10);
  const VecX g = frameGuess(puma, t, seed, lo, hi);  // analytic branch nearest to the seed
  EXPECT_LT((g - q).norm(), 1e-9);
  t.orientation = FrameTarget::Orientation::ZAxis;  // numeric (Levenberg–Marquardt)
  const FrameError e = frameError(puma, t, frameGuess(puma, t, seed, lo, hi));
  EXPECT_LT(e.position, 1e-9);
  EXPECT_LT(e.orientation, 1e-9);
  t.target.p = Vec3(5, 0, 0);  // out of reach
  EXPECT_THROW(frameGuess(puma, t, seed, lo, hi), Error);
}

}  // namespace
}  // namespace trajkit::optimize

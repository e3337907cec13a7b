// The active-set outer loop of the clearance-constrained collocation (spec/80 §S10 O5) on a
// two-axis gantry carrying a ball past a post: the guess arches far from the post, so no pair is
// active in round 1; the straight minimum-time line then passes 0.01 m from the post (< margin
// 0.02), so round 2 adds the pair and its solution keeps the margin and is certified.
#include <gtest/gtest.h>

#include <cmath>

#include "trajkit/collision/clearance_optimize.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/optimize/limits.hpp"

namespace trajkit::test {
namespace {

using namespace collision;

// K_1 = Trans(z, q1)·Rot(x, −90°), then Trans(z_1, q2): the ball is at (0, q2, q1) in K_B.
const char* kGantry = R"(
name: gantry_yz
joints:
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: -90}}
    variable: d
    limits: {q: [-2, 2], qd: 1, qdd: 1, tau: 100}
    link: {mass: 1, com: [0, 0, 0], inertia: [0.01, 0.01, 0.01]}
  - dh: {theta: 0, d: 0, a: 0, alpha: 0}
    variable: d
    limits: {q: [-2, 2], qd: 1, qdd: 1, tau: 100}
    link: {mass: 1, com: [0, 0, 0], inertia: [0.01, 0.01, 0.01]}
geometry:
  links:
    - link: 2
      shapes: [{name: ball, type: sphere, radius: 0.05}]
)";

TEST(ClearanceActiveSet, O5APairOutsideTheActiveSetEntersTheNextRound) {
  const Robot robot = parseRobot(kGantry, "gantry_yz.yaml");
  Scene scene;
  scene.obstacles.push_back({"post", ShapeSpec::sphere(0.05, Frame(Mat3::Identity(), Vec3(0, 0.5, 0.11)))});
  const CollisionWorld world(robot, scene, AllowedCollisionMatrix::allPairs(robot));
  ASSERT_EQ(world.pairs().size(), 1u);

  optimize::CollocationProblem p;
  p.robot = &robot;
  p.dynamics.gravity = false;
  p.limits = optimize::fromRobot(robot);
  p.start.q = VecX::Zero(2), p.start.qd = VecX::Zero(2);
  p.goal.q = (VecX(2) << 0, 1).finished(), p.goal.qd = VecX::Zero(2);
  p.objective.reg_torque = 1e-2;  // makes the straight line (q1 ≡ 0) the unique optimum
  p.intervals = 20;
  // A guess that arches to q1 = −0.5, 0.55 m and more from the post.
  const int m = 61;
  const double T0 = 3;
  std::vector<double> t(m);
  MatX q(m, 2), qd(m, 2), qdd(m, 2);
  for (int k = 0; k < m; ++k) {
    const double s = T0 * k / (m - 1), w = M_PI / T0;
    t[static_cast<std::size_t>(k)] = s;
    q.row(k) << -0.5 * std::sin(w * s) * std::sin(w * s), 0.5 * (1 - std::cos(w * s));
    qd.row(k) << -0.5 * w * std::sin(2 * w * s), 0.5 * w * std::sin(w * s);
    qdd.row(k) << -w * w * std::cos(2 * w * s), 0.5 * w * w * std::cos(w * s);
  }
  const optimize::InitialGuess guess = optimize::fromSamples(p, t, q, qd, qdd);

  ClearanceOptimizeOptions o;
  o.margin = 0.02;
  o.activationDistance = 0.10;
  o.checkDt = 0.01;
  const ClearanceOptimizeResult r = optimizeWithClearance(world, p, optimize::SolverOptions{}, guess, o);
  ASSERT_EQ(r.status, ClearanceStatus::Certified) << r.message;
  ASSERT_EQ(r.rounds.size(), 2u);
  // Round 1: nothing active, no clearance rows; its straight line comes within the margin.
  EXPECT_TRUE(r.rounds[0].pairs.empty());
  EXPECT_EQ(r.rounds[0].constraints, 0);
  EXPECT_EQ(r.rounds[0].added, (std::vector<std::string>{"ball|post"}));
  // Round 2: the pair is active, one row per collocation point, and the solution keeps the margin.
  EXPECT_EQ(r.rounds[1].pairs, (std::vector<std::string>{"ball|post"}));
  EXPECT_EQ(r.rounds[1].constraints, 21);
  // (T): n dynamics rows per point and 2n defect rows per interval, then the clearance block
  EXPECT_EQ(r.result.transcription.constraints, 2 * 21 + 4 * 20 + 21);
  EXPECT_GE(r.minKnotClearance, o.margin - 1e-7);
  EXPECT_TRUE(r.certificate.ok);
  EXPECT_GT(r.certificate.minClearance, 0.005);
  EXPECT_GT(r.result.duration, 2.0);  // the bang-bang line takes exactly 2 s; the detour longer
}

}  // namespace
}  // namespace trajkit::test

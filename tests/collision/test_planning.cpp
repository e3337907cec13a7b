// Certification, OMPL planning and blended trajectories on the PUMA cell scenes
// (spec/80 §S10 B: C1–C3, C5; C: P1–P9, P11, P13; D: T1, T4).
#include <gtest/gtest.h>

#include "collision_fixture.hpp"
#include "trajkit/collision/plan.hpp"
#include "trajkit/collision/to_trajectory.hpp"

namespace trajkit::test {
namespace {

using namespace collision;

PlanRequest shelfRequest(std::uint32_t seed = 42) {
  const ReferenceProblem a = referenceProblem("shelf");
  PlanRequest r;
  r.start = a.start;
  r.goal.q = a.goal;
  r.seed = seed;
  return r;
}

/// Every state on every segment at joint steps <= h (rad) is collision-free.
bool validAtResolution(const CollisionWorld& w, const std::vector<VecX>& path, double h) {
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const int steps = std::max(1, static_cast<int>(std::ceil((path[k + 1] - path[k]).norm() / h)));
    for (int s = 0; s <= steps; ++s)
      if (w.inCollision(path[k] + (path[k + 1] - path[k]) * (static_cast<double>(s) / steps))) return false;
  }
  return true;
}

TEST(Certify, StraightSegmentsOfTheReferenceScenesCollideP9) {
  for (const std::string scene : {"shelf", "pillars", "narrow", "bottle"}) {
    const auto w = referenceWorld(scene);
    const ReferenceProblem p = referenceProblem(scene);
    const SegmentCertificate c = certifySegment(*w, p.start, p.goal, 0, {});
    EXPECT_FALSE(c.ok) << scene;
    EXPECT_GT(c.failT, 0) << scene;
    EXPECT_FALSE(validAtResolution(*w, {p.start, p.goal}, 1e-3)) << scene;
  }
}

TEST(Certify, RejectionC2AndChordMarginC3) {
  const auto w = referenceWorld("shelf");
  const ReferenceProblem a = referenceProblem("shelf");
  // The straight segment start → goal: first contact is gripper|shelf_side_r at s ≈ 0.4175.
  const SegmentCertificate through = certifySegment(*w, a.start, a.goal, 0, {});
  EXPECT_FALSE(through.ok);
  EXPECT_LT(through.failT, 0.4175);
  EXPECT_GT(through.failT, 0.3);
  // A start in collision fails at t = 0.
  VecX bad = a.goal;
  bad[1] += 8 * deg;
  const SegmentCertificate atStart = certifySegment(*w, bad, a.goal, 0, {});
  EXPECT_FALSE(atStart.ok);
  EXPECT_EQ(atStart.failT, 0);
  EXPECT_NE(atStart.pair.find("board_1"), std::string::npos) << atStart.pair;
  // A segment whose clearance stays at 5e-6 (< min_distance 1e-5) is rejected (functor form).
  const VecX r = VecX::Ones(2);
  auto flat = [](const VecX&) { return std::make_pair(5e-6, std::string("probe")); };
  EXPECT_FALSE(certifySegment(flat, r, VecX::Zero(2), VecX::Ones(2), 0, {}).ok);
  // §S4.2: the PUMA's chord margin at check_dt = 0.005 s is 5.80e-5 m.
  const VecX qdd = (VecX(6) << 4, 4, 4, 8, 8, 8).finished();
  const VecX rRef = (VecX(6) << 1.06306, 1.06306, 0.60608, 0.60608, 0.17308, 0.17308).finished();
  EXPECT_NEAR(chordMargin(w->displacementBound(), qdd, 0.005), chordMargin(rRef, qdd, 0.005), 1e-9);
  EXPECT_NEAR(chordMargin(rRef, qdd, 0.005), 5.80e-5, 5e-8);
}

TEST(Certify, AcceptedSegmentsAreFreeWhenCheckedDenselyC1) {
  const auto w = referenceWorld("shelf");
  std::uint64_t state = 21;
  int accepted = 0;
  for (int k = 0; k < 60 && accepted < 15; ++k) {
    VecX q0(6), q1(6);
    for (int i = 0; i < 6; ++i) {
      const JointLimits& l = pumaCell().joints[i].limits;
      q0[i] = l.q_min + (l.q_max - l.q_min) * portableUniform(state);
      q1[i] = std::clamp(q0[i] + 0.6 * (portableUniform(state) - 0.5), l.q_min, l.q_max);
    }
    if (!certifySegment(*w, q0, q1, 0, {}).ok) continue;
    ++accepted;
    EXPECT_TRUE(validAtResolution(*w, {q0, q1}, 1e-3));
  }
  EXPECT_GE(accepted, 5);
}

TEST(Certify, PaddedDiscreteMotionsAreFreeC4) {
  // §S3.4 padded-discrete rule, p = 0.01: states with D(Δq_step) ≤ 2p free of padded contact.
  const Scene sc = referenceProblem("shelf").scene;
  WorldOptions o;
  o.robotPadding = 0.01;
  const CollisionWorld padded(pumaCell(), sc, buildAcm(pumaCell(), AcmOptions{}), o);
  const auto plain = referenceWorld("shelf");
  std::uint64_t state = 23;
  int accepted = 0, rejected = 0;
  for (int k = 0; k < 200 && accepted < 40; ++k) {
    VecX q0(6), q1(6);
    for (int i = 0; i < 6; ++i) {
      const JointLimits& l = pumaCell().joints[i].limits;
      q0[i] = l.q_min + (l.q_max - l.q_min) * portableUniform(state);
      q1[i] = std::clamp(q0[i] + 0.6 * (portableUniform(state) - 0.5), l.q_min, l.q_max);
    }
    const PaddedMotion m = checkPaddedMotion(padded, q0, q1);
    EXPECT_EQ(m.checks, m.ok ? static_cast<int>(std::ceil(padded.displacement(q1 - q0) / 0.02)) + 1 : m.checks);
    if (!m.ok) {
      ++rejected;
      continue;
    }
    ++accepted;
    EXPECT_TRUE(validAtResolution(*plain, {q0, q1}, 1e-3)) << q0.transpose() << " -> " << q1.transpose();
  }
  EXPECT_GE(accepted, 20);
  EXPECT_GE(rejected, 20);
  EXPECT_THROW(checkPaddedMotion(*plain, readyPose(), readyPose()), Error);  // no padding
  // Planning with it (§S3.3 motion_check: padded): solved, and the final path certified.
  PlanRequest req = shelfRequest();
  req.motionCheck = MotionCheck::Padded;
  const PlanResult r = planCollisionFree(padded, req);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_TRUE(r.certificate.ok);
  EXPECT_TRUE(validAtResolution(*plain, r.path, 1e-3));
}

TEST(Plan, PrmStarChecksFromTwoThreadsP14) {
  // §S10 P14: PRM* for 2 s on scene A. PRM* samples goal states in a second thread
  // (checkForSolution), so the validity checker and the world's queries run concurrently; under
  // ThreadSanitizer (build only this binary with -fsanitize=thread) this test is the race check.
  const auto w = referenceWorld("shelf");
  PlanRequest req = shelfRequest();
  req.planner = "PRMstar";
  req.optimize = true;
  req.timeLimit = 2;
  const PlanResult r = planCollisionFree(*w, req);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_FALSE(r.reproducible);
  EXPECT_TRUE(r.certificate.ok);
  EXPECT_GT(w->counters().state_checks, 1000);
}

TEST(Plan, ShelfIsSolvedCertifiedWithExactEndpointsP1P2P5P11) {
  const auto w = referenceWorld("shelf");
  const PlanRequest req = shelfRequest();
  const PlanResult r = planCollisionFree(*w, req);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_EQ(r.omplStatus, "Exact solution");
  EXPECT_EQ(r.terminatedBy, "solution");
  EXPECT_TRUE(r.reproducible);
  EXPECT_TRUE(r.certificate.ok);
  EXPECT_GE(r.certificate.minClearance, req.certify.minDistance);
  EXPECT_EQ(r.path.front(), req.start);  // bitwise
  EXPECT_EQ(r.path.back(), *req.goal.q);
  EXPECT_LE(r.length, r.rawLength + 1e-12);
  EXPECT_TRUE(validAtResolution(*w, r.path, 1e-3));
  EXPECT_NEAR(r.maxExtent, 14.0672, 1e-4);
  EXPECT_NEAR(r.validSegmentFraction, 0.01 / r.maxExtent, 1e-12);
  EXPECT_NEAR(r.validSegmentFraction, 7.10872e-4, 1e-9);
}

TEST(Plan, SameSeedSamePathOtherSeedOtherPathP3P4) {
  const auto w = referenceWorld("shelf");
  const PlanResult a = planCollisionFree(*w, shelfRequest(42));
  const PlanResult b = planCollisionFree(*w, shelfRequest(42));
  const PlanResult c = planCollisionFree(*w, shelfRequest(43));
  ASSERT_EQ(a.status, PlanStatus::Solved);
  ASSERT_EQ(c.status, PlanStatus::Solved);
  EXPECT_EQ(a.raw, b.raw);
  EXPECT_EQ(a.path, b.path);
  EXPECT_NE(a.raw, c.raw);
}

// RRTstar and InformedRRTstar stop at their first exact solution (optimize: false).
// InformedRRTstar crashed in every solve while the executables exported trajkit's Eigen
// instantiations: OMPL's ProlateHyperspheroid (Debian's libompl, another Eigen version) then ran
// trajkit's copy of an Eigen evaluator with a different layout (cmake/TrajkitExports.cmake).
TEST(Plan, PillarsWithFivePlannersP1) {
  const auto w = referenceWorld("pillars");
  const ReferenceProblem p = referenceProblem("pillars");
  for (const std::string planner : {"RRTConnect", "KPIECE1", "LazyPRM", "RRTstar", "InformedRRTstar"}) {
    PlanRequest req;
    req.start = p.start;
    req.goal.q = p.goal;
    req.planner = planner;
    req.timeLimit = 10;
    const PlanResult r = planCollisionFree(*w, req);
    ASSERT_EQ(r.status, PlanStatus::Solved) << planner << ": " << r.message;
    EXPECT_TRUE(r.certificate.ok);
    EXPECT_EQ(r.path.back(), p.goal);
    EXPECT_TRUE(validAtResolution(*w, r.path, 1e-3)) << planner;
  }
}

TEST(Plan, InvalidGoalAndStartAreRejectedBeforeOmplP7P8) {
  const auto w = referenceWorld("shelf");
  PlanRequest req = shelfRequest();
  VecX bad = *req.goal.q;
  bad[1] += 8 * deg;
  req.goal.q = bad;
  PlanResult r = planCollisionFree(*w, req);
  EXPECT_EQ(r.status, PlanStatus::InvalidGoal);
  EXPECT_NE(r.message.find("wrist|board_1"), std::string::npos) << r.message;
  EXPECT_EQ(r.omplStatus, "");  // OMPL was not called
  req = shelfRequest();
  req.start = bad;
  r = planCollisionFree(*w, req);
  EXPECT_EQ(r.status, PlanStatus::InvalidStart);
  EXPECT_NE(r.message.find("wrist|board_1"), std::string::npos) << r.message;
}

TEST(Plan, InfeasibleBottleIsNoSolutionP6) {
  const auto w = referenceWorld("bottle");
  const ReferenceProblem d = referenceProblem("bottle");
  PlanRequest req;
  req.start = d.start;
  req.goal.q = d.goal;
  req.iterations = 300;
  const PlanResult r = planCollisionFree(*w, req);
  EXPECT_EQ(r.status, PlanStatus::NoSolution);
  EXPECT_TRUE(r.path.empty());
  EXPECT_TRUE(r.omplStatus == "Approximate solution" || r.omplStatus == "Timeout") << r.omplStatus;
  EXPECT_NE(r.message.find("no solution within"), std::string::npos);
  if (!r.approximate.empty()) EXPECT_GT(r.approximateDistance, 0.1);
}

TEST(Plan, GoalFrameBranchesP13) {
  const auto w = referenceWorld("shelf");
  const ReferenceProblem a = referenceProblem("shelf");
  const std::vector<IkCandidate> c = goalCandidates(*w, *a.goalFrame, {});
  auto find = [&](const VecX& qdeg) -> const IkCandidate* {
    for (const IkCandidate& x : c)
      if ((x.q / deg - qdeg).cwiseAbs().maxCoeff() < 2e-3) return &x;
    return nullptr;
  };
  const IkCandidate* up = find((VecX(6) << 0, -48.529, 172.779, 0, -34.250, 90).finished());
  const IkCandidate* other = find((VecX(6) << -153.946, -131.471, 7.221, 40.981, 42.047, -122.825).finished());
  const IkCandidate* down = find((VecX(6) << 0, 34.367, 7.221, 0, 48.412, 90).finished());
  ASSERT_TRUE(up && other && down);
  EXPECT_TRUE(up->valid);
  EXPECT_TRUE(other->valid);
  EXPECT_FALSE(down->valid);
  EXPECT_EQ(down->reason, "collision: forearm|board_1");
  // Valid: the two branches and the +2π variant of the second one's joint 6 (237.175° < 266°).
  int valid = 0;
  for (const IkCandidate& x : c) valid += x.valid;
  EXPECT_EQ(valid, 3);
  const IkCandidate* wrapped = find((VecX(6) << -153.946, -131.471, 7.221, 40.981, 42.047, 237.175).finished());
  ASSERT_TRUE(wrapped);
  EXPECT_TRUE(wrapped->valid);
  PlanRequest req = shelfRequest();
  req.goal = GoalSpec{};
  req.goal.frame = a.goalFrame;
  const PlanResult r = planCollisionFree(*w, req);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_LT((r.goal - up->q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.goal / deg - (VecX(6) << 0, -48.529, 172.779, 0, -34.250, 90).finished()).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_EQ(r.path.back(), up->q);
  EXPECT_EQ(r.goalBranch, up->branch);
}

TEST(Plan, CoarseResolutionReturnsUncertifiedRawPathsC5) {
  // OMPL's default fraction (δ = 0.1407 rad on the PUMA): some raw paths are not certified,
  // which is why trajkit certifies (with repair off such a plan is validation_failed).
  const auto w = referenceWorld("shelf");
  int failed = 0;
  for (std::uint32_t seed = 1000; seed < 1030; ++seed) {
    PlanRequest req = shelfRequest(seed);
    req.resolution = 0.1407;
    req.repair = false;
    req.simplify.enabled = false;
    const PlanResult r = planCollisionFree(*w, req);
    failed += r.status == PlanStatus::ValidationFailed;
    if (r.status == PlanStatus::Solved) EXPECT_TRUE(r.certificate.ok);
  }
  EXPECT_GE(failed, 1);
  // With repair (the default) every one of them ends certified.
  for (std::uint32_t seed = 1000; seed < 1004; ++seed) {
    PlanRequest req = shelfRequest(seed);
    req.resolution = 0.1407;
    const PlanResult r = planCollisionFree(*w, req);
    ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
    EXPECT_TRUE(validAtResolution(*w, r.path, 1e-3));
  }
}

TEST(Trajectory, BlendedShelfTrajectoryIsCertifiedT1T4) {
  const auto w = referenceWorld("shelf");
  const PlanResult p = planCollisionFree(*w, shelfRequest());
  ASSERT_EQ(p.status, PlanStatus::Solved);
  const VecX qd = (VecX(6) << 2, 2, 2, 4, 4, 4).finished(), qdd = (VecX(6) << 4, 4, 4, 8, 8, 8).finished();
  for (const BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
    TrajectoryOptions o;
    o.blend = kind;
    const BlendedTrajectory b = blendCertified(*w, p.path, qd, qdd, o);
    ASSERT_TRUE(b.certified);
    const Trajectory& t = b.plan.trajectory;
    const double t0 = t.startTime();
    EXPECT_LT((t.position(t0) - p.path.front()).norm(), 1e-15);
    EXPECT_LT((t.position(t0 + b.duration) - p.path.back()).norm(), 1e-12);
    EXPECT_LT(t.velocity(t0 + b.duration).norm(), 1e-12);
    EXPECT_LE((b.plan.max_velocity - qd).maxCoeff(), 1e-12);
    EXPECT_LE((b.plan.max_acceleration - qdd).maxCoeff(), 1e-12);
    for (double s = 0; s <= b.duration; s += 1e-3) ASSERT_FALSE(w->inCollision(t.position(t0 + s))) << s;
  }
}

}  // namespace
}  // namespace trajkit::test

namespace trajkit::test {
namespace {

TEST(Plan, ContinuousJointIsUnwrappedP12) {
  // §S10 P12: a planar 2-link arm, joint 1 continuous (SO(2), §S3.1), no obstacles; from
  // q1 = −3.0 to q1 = 3.0 the short way crosses ±π: the path runs monotonically from −3.0 to
  // 3.0 − 2π = −3.283185, total |Δq1| = 2π − 6 = 0.283185.
  Robot r;
  r.name = "planar_continuous";
  r.joints.resize(2);
  r.links.resize(2);
  r.actuators.resize(2);
  r.joints[0].a = 0.5, r.joints[1].a = 0.4;
  r.joints[0].limits.continuous = true;
  r.joints[0].limits.qd_max = r.joints[1].limits.qd_max = 1;
  r.joints[0].limits.qdd_max = r.joints[1].limits.qdd_max = 1;
  r.joints[1].limits.q_min = -2, r.joints[1].limits.q_max = 2;
  r.geometry.links = {{}, {ShapeSpec::capsule(0.03, Vec3(-0.5, 0, 0), Vec3(0, 0, 0))},
                      {ShapeSpec::capsule(0.03, Vec3(-0.4, 0, 0), Vec3(0, 0, 0))}};
  r.geometry.links[1][0].name = "link1";
  r.geometry.links[2][0].name = "link2";
  const CollisionWorld w(r, Scene{}, AllowedCollisionMatrix{});  // the two links touch at the elbow: no self pair
  PlanRequest req;
  req.start = (VecX(2) << -3.0, 0.0).finished();
  req.goal.q = (VecX(2) << 3.0, 0.0).finished();
  req.seed = 42;
  const PlanResult p = planCollisionFree(w, req);
  ASSERT_EQ(p.status, PlanStatus::Solved) << p.message;
  ASSERT_GE(p.path.size(), 2u);
  EXPECT_EQ(p.path.front(), req.start);
  EXPECT_NEAR(p.path.back()[0], 3.0 - 2 * M_PI, 1e-12);
  EXPECT_NEAR(p.path.back()[1], 0.0, 1e-12);
  double variation = 0;
  for (std::size_t k = 0; k + 1 < p.path.size(); ++k) {
    EXPECT_LE(p.path[k + 1][0], p.path[k][0] + 1e-12) << "not monotone at " << k;
    variation += std::abs(p.path[k + 1][0] - p.path[k][0]);
  }
  EXPECT_NEAR(variation, 2 * M_PI - 6, 1e-9);  // 0.283185
  EXPECT_TRUE(p.certificate.ok);
}

}  // namespace
}  // namespace trajkit::test

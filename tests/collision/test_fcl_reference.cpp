// FCL accuracy against independent references and documented FCL 0.7 behaviour (spec/80 §S10
// A: G5 capsule–box distance, G7 broadphase = pairwise, G8 AABB refresh, G12 continuous
// collision) and the Planner Arena
// log of the benchmark (§S10 F: B1 grammar, B4 success = certified).
#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/continuous_collision.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "collision_fixture.hpp"
#include "trajkit/collision/benchmark.hpp"

namespace trajkit::test {
namespace {

using namespace collision;

/// Signed distance of point p to the axis-aligned box [−h, h] (inside: minus the depth).
double pointBoxSigned(const Vec3& p, const Vec3& h) {
  const Vec3 q = p.cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

Mat3 randomRotation(std::uint64_t& state) {
  Vec3 axis(portableUniform(state) - 0.5, portableUniform(state) - 0.5, portableUniform(state) - 0.5);
  return Eigen::AngleAxisd(2 * M_PI * portableUniform(state), axis.normalized()).toRotationMatrix();
}

TEST(SignedDistance, CapsuleBoxAgainstGoldenSectionReferenceG5) {
  // Reference: the signed point–box distance is convex along the capsule's core segment, so a
  // golden-section search over the segment finds its minimum; minus r it is the distance.
  std::uint64_t state = 11;
  int checked = 0;
  double worst = 0;
  while (checked < 2000) {
    const Vec3 h(0.05 + 0.3 * portableUniform(state), 0.05 + 0.3 * portableUniform(state), 0.05 + 0.3 * portableUniform(state));
    const Mat3 R = randomRotation(state);
    const Vec3 c(0.8 * (portableUniform(state) - 0.5), 0.8 * (portableUniform(state) - 0.5), 0.8 * (portableUniform(state) - 0.5));
    const Vec3 a(1.6 * (portableUniform(state) - 0.5), 1.6 * (portableUniform(state) - 0.5), 1.6 * (portableUniform(state) - 0.5));
    const Vec3 b = a + 0.4 * Vec3(portableUniform(state) - 0.5, portableUniform(state) - 0.5, portableUniform(state) - 0.5);
    const double r = 0.01 + 0.08 * portableUniform(state);
    if ((b - a).norm() < 1e-3) continue;
    auto f = [&](double u) { return pointBoxSigned(R.transpose() * (a + u * (b - a) - c), h); };
    double lo = 0, hi = 1;
    const double g = (std::sqrt(5.0) - 1) / 2;
    for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
      const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
      (f(x1) < f(x2) ? hi : lo) = f(x1) < f(x2) ? x2 : x1;
    }
    const double ref = std::min({f(0), f(1), f(0.5 * (lo + hi))}) - r;
    if (ref < 1e-3) continue;  // separated pairs only
    const double d = pairDistance(ShapeSpec::capsule(r, a, b), ShapeSpec::box(2 * h, Frame(R, c))).d;
    worst = std::max(worst, std::abs(d - ref));
    ++checked;
  }
  EXPECT_LE(worst, 1e-4);  // [VER] 2.0e-5 (GJK, GST_INDEP)
}

TEST(FclPitfalls, SetTransformDoesNotRefreshTheAabbG8) {
  // Raw FCL: two spheres moved into overlap with setTransform + update() are not reported
  // until computeAABB() refreshes the cached AABB (§S2.7).
  auto g = std::make_shared<fcl::Sphered>(0.1);
  fcl::CollisionObjectd a(g), b(g);
  int tag = 0;
  a.setUserData(&tag);
  b.setUserData(&tag);
  fcl::Transform3d far = fcl::Transform3d::Identity();
  far.translation() = fcl::Vector3d(1, 0, 0);
  b.setTransform(far);
  b.computeAABB();
  a.computeAABB();
  fcl::DynamicAABBTreeCollisionManagerd manager;
  manager.registerObject(&a);
  manager.registerObject(&b);
  manager.setup();
  struct Data {
    bool hit = false;
  } data;
  auto callback = [](fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* p) {
    fcl::CollisionRequestd req;
    fcl::CollisionResultd res;
    fcl::collide(o1, o2, req, res);
    static_cast<Data*>(p)->hit = static_cast<Data*>(p)->hit || res.isCollision();
    return false;
  };
  fcl::Transform3d near = fcl::Transform3d::Identity();
  near.translation() = fcl::Vector3d(0.15, 0, 0);
  b.setTransform(near);
  manager.update();
  manager.collide(&data, callback);
  EXPECT_FALSE(data.hit) << "FCL now refreshes AABBs in setTransform: review §S2.7";
  b.computeAABB();
  manager.update();
  manager.collide(&data, callback);
  EXPECT_TRUE(data.hit);

  // trajkit: a new configuration that moves a link into an obstacle is found (poses per query).
  const auto w = referenceWorld("shelf");
  const ReferenceProblem p = referenceProblem("shelf");
  EXPECT_FALSE(w->inCollision(p.goal));
  VecX q = p.goal;
  q[1] += 8 * deg;  // the wrist drops into board_1 (§S10 P7)
  CollisionReport report;
  EXPECT_TRUE(w->inCollision(q, false, &report));
  EXPECT_EQ(report.a + "|" + report.b, "wrist|board_1");
}

TEST(FclPitfalls, ContinuousCollisionDefaultsIgnoreRotationG12) {
  // A capsule (r 0.02, l 0.4) spins 90° about its centre past a thin box on its swept arc.
  auto capsule = std::make_shared<fcl::Capsuled>(0.02, 0.4);
  auto box = std::make_shared<fcl::Boxd>(0.02, 0.02, 0.5);
  fcl::Transform3d beg = fcl::Transform3d::Identity(), end = fcl::Transform3d::Identity(), boxPose = fcl::Transform3d::Identity();
  beg.linear() = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()).toRotationMatrix();
  end.linear() = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix() * beg.linear();
  boxPose.translation() = fcl::Vector3d(0.15 * std::cos(M_PI / 4), 0.15 * std::sin(M_PI / 4), 0);
  auto run = [&](fcl::CCDMotionType motion, fcl::CCDSolverType solver, double& toc) {
    fcl::ContinuousCollisionRequestd req(10, 1e-4, motion, fcl::GST_LIBCCD, solver);
    fcl::ContinuousCollisionResultd res;
    toc = fcl::continuousCollide(capsule.get(), beg, end, box.get(), boxPose, boxPose, req, res);
    return res.is_collide;
  };
  double toc = 0;
  EXPECT_FALSE(run(fcl::CCDM_TRANS, fcl::CCDC_NAIVE, toc));
  EXPECT_FALSE(run(fcl::CCDM_TRANS, fcl::CCDC_CONSERVATIVE_ADVANCEMENT, toc));
  ASSERT_TRUE(run(fcl::CCDM_SCREW, fcl::CCDC_CONSERVATIVE_ADVANCEMENT, toc));
  // Analytic first contact: 0.15·sin(45° − θ) = 0.02 + 0.01(sin θ + cos θ), θ = 31.986°.
  double lo = 0, hi = M_PI / 4;
  for (int it = 0; it < 100; ++it) {
    const double th = 0.5 * (lo + hi);
    (0.15 * std::sin(M_PI / 4 - th) > 0.02 + 0.01 * (std::sin(th) + std::cos(th)) ? lo : hi) = th;
  }
  const double analytic = lo / (M_PI / 2);
  EXPECT_NEAR(analytic, 0.3554, 1e-4);
  EXPECT_NEAR(toc, analytic, 1e-3);
  run(fcl::CCDM_SCREW, fcl::CCDC_RAY_SHOOTING, toc);
  EXPECT_EQ(toc, -1);
}

TEST(Backends, BroadphaseAndPairwiseAgreeG7) {
  // 5000 uniform configurations per reference scene (the spec's 20 000, reduced for CI time),
  // unpadded and with 0.01 m padding: identical validity.
  for (const char* scene : {"shelf", "pillars", "narrow", "bottle"}) {
    const Scene sc = referenceProblem(scene).scene;
    const AllowedCollisionMatrix acm = buildAcm(pumaCell(), AcmOptions{});
    WorldOptions bo, po;
    po.backend = Backend::Pairwise;
    bo.robotPadding = po.robotPadding = 0.01;
    const CollisionWorld broad(pumaCell(), sc, acm, WorldOptions{}), pair(pumaCell(), sc, acm, [] {
      WorldOptions o;
      o.backend = Backend::Pairwise;
      return o;
    }());
    const CollisionWorld broadPadded(pumaCell(), sc, acm, bo), pairPadded(pumaCell(), sc, acm, po);
    std::uint64_t state = 2024;
    int valid = 0, mismatches = 0;
    const int N = 5000;
    for (int k = 0; k < N; ++k) {
      const VecX q = uniformPumaConfiguration(state);
      const bool b = broad.inCollision(q);
      mismatches += b != pair.inCollision(q);
      mismatches += broadPadded.inCollision(q, true) != pairPadded.inCollision(q, true);
      valid += !b;
    }
    EXPECT_EQ(mismatches, 0) << scene;
    EXPECT_GT(valid, N / 2) << scene;  // [VER] valid fractions 0.797, 0.782, 0.724, 0.834
  }
}

TEST(Backends, TreeClearanceEqualsPairwiseClearance) {
  // §S2.8: clr(q) by the static tree with the pruning distance callback gives the same minimum
  // (d and d − margin, bitwise), pair and witness points as the pairwise lower-bound search.
  for (const char* scene : {"shelf", "pillars", "narrow", "bottle"}) {
    const Scene sc = referenceProblem(scene).scene;
    const AllowedCollisionMatrix acm = buildAcm(pumaCell(), AcmOptions{});
    WorldOptions po;
    po.backend = Backend::Pairwise;
    const CollisionWorld broad(pumaCell(), sc, acm, WorldOptions{}), pair(pumaCell(), sc, acm, po);
    std::uint64_t state = 77;
    int mismatches = 0, penetrating = 0;
    const int N = 2000;
    for (int k = 0; k < N; ++k) {
      const VecX q = uniformPumaConfiguration(state);
      const Clearance b = broad.clearance(q), p = pair.clearance(q);
      const bool same = b.d == p.d && b.certified == p.certified && b.pair == p.pair && b.detail.pA == p.detail.pA &&
                        b.detail.pB == p.detail.pB;
      if (!same && mismatches++ < 3)
        ADD_FAILURE() << scene << " q = " << q.transpose() << ": tree " << b.d << " " << b.pair << ", pairwise " << p.d << " " << p.pair;
      penetrating += b.d < 0;
    }
    EXPECT_EQ(mismatches, 0) << scene;
    EXPECT_GT(penetrating, 100) << scene;  // both signs are exercised
  }
}

// §S10 B3 (BIT* regression): BIT* through ompl::tools::Benchmark, 3 runs × 2 s on scene A,
// completes; every run is reported with its time and an OMPL status code. (The time is wall
// clock, so it is not compared with the budget here: on a loaded machine a run may end late.)
TEST(Benchmark, BitStarCompletesB3) {
  const auto w = referenceWorld("shelf");
  const ReferenceProblem p = referenceProblem("shelf");
  PlanRequest base;
  base.start = p.start;
  base.goal.q = p.goal;
  base.seed = 7;
  BenchmarkRequest req;
  req.name = "trajkit-shelf-bitstar";
  req.scene = "shelf";
  req.planners = {{"BITstar", {}}};
  req.runs = 3;
  req.timeLimit = 2;
  const BenchmarkResult b = runBenchmark(*w, base, req);
  ASSERT_EQ(b.rows.size(), 3u);
  for (const BenchmarkRow& r : b.rows) {
    EXPECT_EQ(r.planner, "BITstar");
    EXPECT_GE(r.status, 0);
    EXPECT_TRUE(std::isfinite(r.time) && r.time > 0) << r.time;
  }
  ASSERT_EQ(b.summary.size(), 1u);
  EXPECT_EQ(b.summary[0].runs, 3);
  EXPECT_EQ(b.log.rfind("OMPL version 1.5.2\n", 0), 0u);
}

TEST(Benchmark, PlannerArenaLogGrammarAndSuccessB1B4) {
  const auto w = referenceWorld("pillars");
  const ReferenceProblem p = referenceProblem("pillars");
  PlanRequest base;
  base.start = p.start;
  base.goal.q = p.goal;
  base.seed = 7;
  BenchmarkRequest req;
  req.name = "trajkit-pillars";
  req.scene = "pillars";
  req.planners = {{"RRTConnect", {}}, {"KPIECE1", {}}};
  req.runs = 3;
  req.timeLimit = 2;
  const BenchmarkResult b = runBenchmark(*w, base, req);
  std::istringstream in(b.log);
  std::string line;
  auto next = [&] {
    EXPECT_TRUE(static_cast<bool>(std::getline(in, line)));
    return line;
  };
  auto count = [&](const std::string& s) {  // the leading integer of "<k> ..."
    const std::size_t digits = s.find_first_not_of("0123456789");
    EXPECT_GT(digits, 0u) << "expected a count: '" << s << "'";
    return digits == 0 ? -1 : std::stoi(s.substr(0, digits));
  };
  EXPECT_EQ(next(), "OMPL version 1.5.2");
  EXPECT_EQ(next(), "Experiment trajkit-pillars");
  const int props = count(next());
  EXPECT_NE(line.find("experiment properties"), std::string::npos);
  for (int k = 0; k < props; ++k) next();
  // Skip to the planners block: "<P> planners".
  int planners = -1;
  while (std::getline(in, line))
    if (line.size() > 9 && line.substr(line.size() - 9) == " planners") {
      planners = count(line);
      break;
    }
  ASSERT_EQ(planners, 2);
  for (int k = 0; k < planners; ++k) {
    EXPECT_EQ(next().rfind("geometric_", 0), 0u) << line;
    const int common = count(next());
    EXPECT_NE(line.find("common properties"), std::string::npos);
    for (int c = 0; c < common; ++c) next();
    const int r = count(next());
    EXPECT_NE(line.find("properties for each run"), std::string::npos);
    bool certifiedColumn = false;
    for (int c = 0; c < r; ++c)
      if (next() == "trajkit certified BOOLEAN") certifiedColumn = true;
    EXPECT_TRUE(certifiedColumn);
    EXPECT_EQ(count(next()), 3);
    for (int run = 0; run < 3; ++run) {
      next();
      EXPECT_EQ(static_cast<int>(std::count(line.begin(), line.end(), ';')), r) << line;
    }
    // An optional progress block, then "." ends the planner.
    while (std::getline(in, line) && line != ".") {
    }
    EXPECT_EQ(line, ".");
  }
  // B4: success = exact (status 6) and certified.
  ASSERT_EQ(b.summary.size(), 2u);
  for (const PlannerSummary& s : b.summary) {
    int count = 0;
    for (const BenchmarkRow& row : b.rows) count += row.planner == s.planner && row.status == 6 && row.certified;
    EXPECT_EQ(s.successes, count) << s.planner;
    EXPECT_DOUBLE_EQ(s.successRate, static_cast<double>(count) / 3) << s.planner;
  }
}

}  // namespace
}  // namespace trajkit::test

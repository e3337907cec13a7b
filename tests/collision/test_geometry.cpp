// Robot geometry, the PUMA cell, FCL shape conventions and the signed-distance recipe
// (spec/80 §S10 A: G1–G3, G10, G11, G13, G15, R1, R4).
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include "collision_fixture.hpp"
#include "trajkit/collision/acm.hpp"
#include "trajkit/io/geometry_file.hpp"
#include "trajkit/io/yaml_value.hpp"
#include "trajkit/kinematics/forward.hpp"

namespace trajkit::test {
namespace {

using namespace collision;

TEST(PumaCell, PlacementLimitsAndShapes) {
  const Robot& r = pumaCell();
  ASSERT_EQ(r.dof(), 6);
  EXPECT_EQ(r.geometry.shapeCount(), 7);
  EXPECT_EQ(robotShapeNames(r), (std::vector<std::string>{"pedestal", "shoulder", "upper_arm", "forearm", "wrist", "flange", "gripper"}));
  EXPECT_NEAR(r.joints[1].limits.q_min, -225 * deg, 1e-12);
  EXPECT_NEAR(r.joints[5].limits.q_max, 266 * deg, 1e-12);
  EXPECT_EQ(r.joints[3].limits.qd_max, 4);
  EXPECT_EQ(r.joints[0].limits.qdd_max, 4);
  // spec/10 §15.4 (G15): T_{0,6} at (30, −45, 60, 20, 50, −30)°
  const VecX q = (VecX(6) << 30, -45, 60, 20, 50, -30).finished() * deg;
  const Frame f = flangeFrame(r, q);
  EXPECT_NEAR(f.p.x(), 0.321553, 1e-6);
  EXPECT_NEAR(f.p.y(), 0.374641, 1e-6);
  EXPECT_NEAR(f.p.z(), 0.748052, 1e-6);
  // §S5.4: TCP at q_ready is (0.1490, −0.7470, 1.2506) with R = [[0,1,0],[0,0,−1],[−1,0,0]]
  const Frame tcp = forwardKinematics(r, readyPose());
  EXPECT_NEAR((tcp.p - Vec3(0.1490, -0.7470, 1.2506)).norm(), 0, 1e-4);
  Mat3 R;
  R << 0, 1, 0, 0, 0, -1, -1, 0, 0;
  EXPECT_NEAR((tcp.R - R).norm(), 0, 1e-9);
  // Segment form: the upper arm's core runs from the joint-2 axis to the elbow (§S2.4)
  const ShapeSpec& upper = r.geometry.links[2][0];
  EXPECT_EQ(upper.type, ShapeType::Capsule);
  EXPECT_NEAR(upper.length, 0.432, 1e-15);
  EXPECT_NEAR((upper.pose.p - Vec3(-0.216, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((upper.pose.R.col(2) - Vec3(1, 0, 0)).norm(), 0, 1e-15);
}

TEST(PumaCell, DisplacementBoundR1) {
  const VecX r = displacementBound(pumaCell());
  const VecX expected = (VecX(6) << 1.06306, 1.06306, 0.60608, 0.60608, 0.17308, 0.17308).finished();
  EXPECT_LT((r - expected).cwiseAbs().maxCoeff(), 1e-5) << r.transpose();
}

TEST(PumaCell, DisplacementBoundHoldsOnRandomSegments) {
  // G11: the path of shape origins and offset points along random segments is at most D(Δq).
  const auto w = referenceWorld("shelf");
  std::uint64_t state = 3;
  for (int k = 0; k < 100; ++k) {
    VecX q0(6), q1(6);
    for (int i = 0; i < 6; ++i) q0[i] = -2 + 4 * portableUniform(state), q1[i] = q0[i] + (portableUniform(state) - 0.5);
    const double D = w->displacement(q1 - q0);
    std::vector<double> travelled(w->robotShapeCount(), 0.0);
    std::vector<Frame> prev = w->shapePoses(q0);
    for (int s = 1; s <= 200; ++s) {
      const std::vector<Frame> T = w->shapePoses(q0 + (q1 - q0) * (s / 200.0));
      for (int j = 0; j < w->robotShapeCount(); ++j) {
        const double rho = boundingRadius(w->shape(j));
        const Vec3 offset(rho, 0, 0);  // a point on the bounding sphere
        travelled[j] += (T[j] * offset - prev[j] * offset).norm();
      }
      prev = T;
    }
    for (double t : travelled) EXPECT_LE(t, D + 1e-12);
  }
}

TEST(PumaCell, SelfCollisionMatrixG10) {
  const Robot& r = pumaCell();
  const AllowedCollisionMatrix acm = buildAcm(r, AcmOptions{});
  const std::vector<std::string> names = robotShapeNames(r);
  int adjacent = 0, def = 0, always = 0;
  std::string defaultPair;
  for (const auto& d : acm.disabled) {
    adjacent += d.why == DisabledReason::Adjacent;
    always += d.why == DisabledReason::Always;
    if (d.why == DisabledReason::Default) ++def, defaultPair = names[d.a] + "|" + names[d.b];
  }
  EXPECT_EQ(adjacent, 6);
  EXPECT_EQ(def, 1);
  EXPECT_EQ(defaultPair, "wrist|gripper");
  EXPECT_EQ(always, 0);
  ASSERT_EQ(acm.enabled.size(), 14u);
  std::vector<std::string> enabled;
  for (const auto& [a, b] : acm.enabled) enabled.push_back(names[a] + "|" + names[b]);
  EXPECT_EQ(enabled, (std::vector<std::string>{"pedestal|upper_arm", "pedestal|forearm", "pedestal|wrist", "pedestal|flange",
                                               "pedestal|gripper", "shoulder|forearm", "shoulder|wrist", "shoulder|flange",
                                               "shoulder|gripper", "upper_arm|wrist", "upper_arm|flange", "upper_arm|gripper",
                                               "forearm|flange", "forearm|gripper"}));
  // Same seed, same lists; `never` is a subset of the enabled pairs.
  EXPECT_EQ(buildAcm(r, AcmOptions{}).enabled, acm.enabled);
  AcmOptions never;
  never.neverSamples = 1000;
  const AllowedCollisionMatrix n = buildAcm(r, never);
  for (const auto& d : n.disabled)
    if (d.why == DisabledReason::Never)
      EXPECT_NE(std::find(acm.enabled.begin(), acm.enabled.end(), std::make_pair(d.a, d.b)), acm.enabled.end());
  // A user pair by link name.
  AcmOptions user;
  user.disable = {{"pedestal", "link3"}};
  EXPECT_EQ(buildAcm(r, user).enabled.size(), 13u);
  user.disable = {{"pedestal", "nothing"}};
  EXPECT_THROW(buildAcm(r, user), Error);
}

TEST(PumaCell, StartAndGoalClearancesR4) {
  const auto shelf = referenceWorld("shelf");
  ASSERT_EQ(shelf->staticPairsIgnored().size(), 1u);
  EXPECT_EQ(shelf->staticPairsIgnored()[0].a + "|" + shelf->staticPairsIgnored()[0].b, "pedestal|floor");
  const ReferenceProblem a = referenceProblem("shelf");
  Clearance c = shelf->clearance(a.start);
  EXPECT_NEAR(c.d, 0.0341, 1e-4);
  EXPECT_EQ(shelf->pairName(c.pair), "pedestal|upper_arm");
  c = shelf->clearance(a.goal);
  EXPECT_NEAR(c.d, 0.0200, 1e-4);
  EXPECT_EQ(shelf->pairName(c.pair), "gripper|target");
  EXPECT_FALSE(shelf->inCollision(a.start));
  EXPECT_FALSE(shelf->inCollision(a.goal));
  const auto pillars = referenceWorld("pillars");
  EXPECT_NEAR(pillars->clearance(referenceProblem("pillars").start).d, 0.0341, 1e-4);
  EXPECT_NEAR(pillars->clearance(referenceProblem("pillars").goal).d, 0.0341, 1e-4);
  EXPECT_NEAR(referenceWorld("narrow")->clearance(referenceProblem("narrow").goal).d, 0.0341, 1e-4);
  const auto bottle = referenceWorld("bottle");
  c = bottle->clearance(referenceProblem("bottle").goal);
  EXPECT_NEAR(c.d, 0.0100, 1e-4);
  // The forearm sits centred in the 0.11 m square hole: 0.010 m from its right and bottom walls.
  EXPECT_TRUE(bottle->pairName(c.pair) == "forearm|hole_wall_right" || bottle->pairName(c.pair) == "forearm|hole_wall_bottom")
      << bottle->pairName(c.pair);
  // P7: the shelf goal with q2 + 8° puts the wrist into board_1.
  VecX bad = a.goal;
  bad[1] += 8 * deg;
  CollisionReport rep;
  EXPECT_TRUE(shelf->inCollision(bad, false, &rep));
  EXPECT_EQ(rep.a + "|" + rep.b, "wrist|board_1");
}

TEST(ShapeConventions, G1) {
  const ShapeSpec probe = ShapeSpec::sphere(1e-3, Frame::Trans(Vec3(0, 0, 0.5)));
  EXPECT_NEAR(pairDistance(ShapeSpec::capsule(0.05, 0.4), probe).d, 0.249, 1e-9);
  EXPECT_NEAR(pairDistance(ShapeSpec::cylinder(0.05, 0.4), ShapeSpec::sphere(1e-3, Frame::Trans(Vec3(0, 0, 0.25)))).d, 0.049, 1e-6);
  EXPECT_NEAR(pairDistance(ShapeSpec::box(Vec3(0.4, 0.6, 0.8)), ShapeSpec::sphere(0.01, Frame::Trans(Vec3(0.25, 0, 0)))).d, 0.04, 1e-9);
}

TEST(SignedDistance, AnalyticSphereBoxG2IncludingPenetration) {
  // Box size (0.4, 0.6, 0.8), pose Trans(0.5, −0.2, 0.3)·Rot(z, 30°); sphere r = 0.1.
  const Frame pose(rotZ(30 * deg), Vec3(0.5, -0.2, 0.3));
  const ShapeSpec box = ShapeSpec::box(Vec3(0.4, 0.6, 0.8), pose);
  const Vec3 h(0.2, 0.3, 0.4);
  const std::vector<std::pair<Vec3, double>> cases = {
      {{0.45, 0, 0}, 0.15}, {{0.35, 0.45, 0}, 0.15 * std::sqrt(2.0) - 0.1}, {{0.3, 0.4, 0.5}, 0.1 * std::sqrt(3.0) - 0.1},
      {{0.3001, 0.05, 0.1}, 1e-4}, {{0.27, 0, 0}, -0.03}, {{0.15, 0, 0}, -0.15}, {{0, 0, 0}, -0.30}};
  for (const auto& [local, reference] : cases) {
    const Vec3 c = pose * local;
    const SignedDistance sd = pairDistance(ShapeSpec::sphere(0.1, Frame::Trans(c)), box);
    EXPECT_NEAR(sd.d, reference, 1e-9) << local.transpose();
    EXPECT_EQ(sd.penetrating, reference < 0);
    if (reference > 0) {
      const Vec3 pBox = pose * local.cwiseMax(-h).cwiseMin(h);
      const Vec3 pSph = c + 0.1 * (pBox - c).normalized();
      EXPECT_NEAR((sd.pB - pBox).norm(), 0, 1e-9);
      EXPECT_NEAR((sd.pA - pSph).norm(), 0, 1e-9);
    }
  }
}

TEST(SignedDistance, PenetratingShapesNeverAbortAndAgreeWithCollide) {
  // G4 (reduced): penetrating and separated random pairs of every primitive type return a
  // finite signed distance whose sign matches a collision check (the §S2.8 pitfall: FCL's own
  // enable_signed_distance asserts on most of these in the Debian build).
  std::uint64_t state = 11;
  auto u = [&] { return portableUniform(state); };
  auto randomShape = [&](int type, const Vec3& centre) {
    const Frame pose(rotAxis(Vec3(Vec3(u() - 0.5, u() - 0.5, u() - 0.5).normalized()), 6 * u()), centre);
    switch (type) {
      case 0: return ShapeSpec::sphere(0.05 + 0.1 * u(), pose);
      case 1: return ShapeSpec::box(Vec3(0.1 + 0.2 * u(), 0.1 + 0.2 * u(), 0.1 + 0.2 * u()), pose);
      case 2: return ShapeSpec::capsule(0.03 + 0.05 * u(), 0.1 + 0.3 * u(), pose);
      default: return ShapeSpec::cylinder(0.03 + 0.05 * u(), 0.1 + 0.3 * u(), pose);
    }
  };
  int penetrating = 0;
  for (int ta = 0; ta < 4; ++ta)
    for (int tb = 0; tb < 4; ++tb)
      for (int k = 0; k < 40; ++k) {
        const ShapeSpec a = randomShape(ta, Vec3::Zero());
        const ShapeSpec b = randomShape(tb, Vec3(0.4 * (u() - 0.5), 0.4 * (u() - 0.5), 0.4 * (u() - 0.5)));
        const auto w = pairWorld(a, b);
        const SignedDistance sd = w->signedDistance(0, 1, VecX::Zero(1));
        ASSERT_TRUE(std::isfinite(sd.d));
        const bool hit = w->inCollision(VecX::Zero(1));
        if (std::abs(sd.d) > 1e-4) EXPECT_EQ(sd.d < 0, hit) << ta << " " << tb << " d = " << sd.d;
        penetrating += sd.d < 0;
      }
  EXPECT_GT(penetrating, 100);
}

TEST(SignedDistance, BoxBoxUsesExactMeshDistanceFcl508) {
  // G3: 1×1×1 boxes at (0, 4, 0) and the origin are 3.0 apart; raw LIBCCD says 3.16228.
  const ShapeSpec a = ShapeSpec::box(Vec3::Ones(), Frame::Trans(Vec3(0, 4, 0))), b = ShapeSpec::box(Vec3::Ones());
  EXPECT_NEAR(pairDistance(a, b).d, 3.0, 1e-12);
  fcl::Boxd ga(1, 1, 1), gb(1, 1, 1);
  fcl::Transform3d ta = fcl::Transform3d::Identity(), tb = fcl::Transform3d::Identity();
  ta.translation() = fcl::Vector3d(0, 4, 0);
  fcl::DistanceRequestd req;
  req.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd res;
  EXPECT_NEAR(fcl::distance(&ga, ta, &gb, tb, req, res), 3.16228, 1e-5) << "FCL fixed fcl#508: review the mesh path";
  // G6 (reduced): axis-aligned separated boxes against the closed form.
  std::uint64_t state = 5;
  for (int k = 0; k < 200; ++k) {
    const Vec3 s1(0.1 + portableUniform(state), 0.1 + portableUniform(state), 0.1 + portableUniform(state));
    const Vec3 s2(0.1 + portableUniform(state), 0.1 + portableUniform(state), 0.1 + portableUniform(state));
    const Vec3 c(3 * (portableUniform(state) - 0.5), 3 * (portableUniform(state) - 0.5), 3 * (portableUniform(state) - 0.5));
    const double ref = (c.cwiseAbs() - 0.5 * (s1 + s2)).cwiseMax(0.0).norm();
    if (ref < 1e-3) continue;
    EXPECT_NEAR(pairDistance(ShapeSpec::box(s1, Frame::Trans(c)), ShapeSpec::box(s2)).d, ref, 1e-12);
  }
}

TEST(SignedDistance, HalfspaceAndPadding) {
  const ShapeSpec ground = ShapeSpec::halfspace(Vec3(0, 0, 2), 0.2);  // z <= 0.1
  EXPECT_NEAR(pairDistance(ShapeSpec::sphere(0.05, Frame::Trans(Vec3(1, 2, 0.3))), ground).d, 0.15, 1e-15);
  EXPECT_NEAR(pairDistance(ShapeSpec::box(Vec3(0.2, 0.2, 0.2), Frame::Trans(Vec3(0, 0, 0.15))), ground).d, -0.05, 1e-15);
  // G13: padding inflates during planning checks only.
  const ShapeSpec s = ShapeSpec::sphere(0.1, Frame::Trans(Vec3(0, 0, 0.3))), b = ShapeSpec::sphere(0.1);
  const auto w = pairWorld(s, b, 0.05);
  EXPECT_NEAR(w->signedDistance(0, 1, VecX::Zero(1)).d, 0.1, 1e-12);
  EXPECT_FALSE(w->inCollision(VecX::Zero(1), false));
  EXPECT_FALSE(w->inCollision(VecX::Zero(1), true));
  const auto w2 = pairWorld(s, b, 0.11);
  EXPECT_TRUE(w2->inCollision(VecX::Zero(1), true));
  EXPECT_FALSE(w2->inCollision(VecX::Zero(1), false));
}

TEST(RobotFile, GeometryErrorsNameTheKey) {
  const std::string head = "name: t\njoints:\n  - dh: {theta: 0, d: 0, a: 0.3, alpha: 0}\ngeometry:\n  links:\n    - link: 1\n      shapes: ";
  EXPECT_NO_THROW(parseRobot(head + "[{name: c, type: capsule, radius: 0.1, from: [0, 0, 0], to: [0.3, 0, 0]}]\n", "t.yaml"));
  auto message = [&](const std::string& shapes) {
    try {
      parseRobot(head + shapes + "\n", "t.yaml");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("[{name: c, type: capsule, radius: 0.1, from: [0, 0, 0], to: [0, 0, 0]}]").find("expected 'to' to differ from 'from'"), std::string::npos);
  EXPECT_NE(message("[{name: c, type: box, size: [0.1, -0.2, 0.1]}]").find("expected positive side lengths"), std::string::npos);
  EXPECT_NE(message("[{name: c, type: sphere, radius: 0.1}, {name: c, type: sphere, radius: 0.2}]").find("used twice"), std::string::npos);
  EXPECT_NE(message("[{name: c, type: mesh, file: missing.stl}]").find("does not exist"), std::string::npos);
  EXPECT_NE(message("[{name: c, type: sphere, radius: 0.1, size: [1, 1, 1]}]").find("does not apply"), std::string::npos);
  EXPECT_NE(message("[{name: c, type: halfspace, normal: [0, 0, 1]}]").find("expected one of"), std::string::npos);
}

}  // namespace
}  // namespace trajkit::test

namespace trajkit::test {
namespace {

using namespace collision;

std::string meshFile(const std::string& name) { return std::string(TRAJKIT_SOURCE_DIR) + "/tests/collision/data/" + name; }

TEST(Mesh, StlAndObjCubesG14) {
  for (const std::string f : {"cube.obj", "cube_ascii.stl"}) {
    const auto m = io::loadMesh(meshFile(f), Vec3::Ones());
    EXPECT_EQ(m->triangles.size(), 12u) << f;
    const auto b = m->bounds();
    EXPECT_NEAR((b[0] - Vec3::Constant(-0.5)).norm(), 0, 1e-12) << f;
    EXPECT_NEAR((b[1] - Vec3::Constant(0.5)).norm(), 0, 1e-12) << f;
  }
  const auto mm = io::loadMesh(meshFile("cube_1mm_binary.stl"), Vec3::Constant(0.001));
  EXPECT_EQ(mm->triangles.size(), 12u);
  EXPECT_NEAR(mm->bounds()[1].maxCoeff(), 5e-4, 1e-9);  // 0.5 mm in metres
  EXPECT_THROW(io::loadMesh(meshFile("missing.stl"), Vec3::Ones()), Error);
}

TEST(Mesh, IsASurfaceAndItsDistanceIsExact) {
  const auto cube = io::loadMesh(meshFile("cube.obj"), Vec3::Ones());
  // A sphere wholly inside the closed mesh touches no triangle: no collision (§S2.3 pitfall),
  // and the world flags the enclosing risk.
  const auto inside = pairWorld(ShapeSpec::sphere(0.1), ShapeSpec::meshShape(cube));
  EXPECT_FALSE(inside->inCollision(VecX::Zero(1)));
  bool flagged = false;
  for (const std::string& w : inside->warnings()) flagged = flagged || w.rfind("enclosing_risk", 0) == 0;
  EXPECT_TRUE(flagged);
  // Outside: the mesh distance equals the primitive box distance.
  const ShapeSpec sphere = ShapeSpec::sphere(0.1, Frame::Trans(Vec3(1.0, 0.2, -0.1)));
  EXPECT_NEAR(pairDistance(sphere, ShapeSpec::meshShape(cube)).d, 0.4, 1e-6);
  EXPECT_NEAR(pairDistance(sphere, ShapeSpec::box(Vec3::Ones())).d, 0.4, 1e-12);
}

}  // namespace
}  // namespace trajkit::test

// The inverse-geometry dispatcher: analytic family by Robot::ik_family, numeric otherwise;
// indicators(); and (when the io module is built) the catalogue robots with their limits.
#include <gtest/gtest.h>

#include "analytic_ik_test_util.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/kinematics/analytic_ik.hpp"

#ifdef TRAJKIT_HAVE_IO_MODEL
#include "trajkit/io/robot_file.hpp"
#endif

namespace trajkit {
namespace {

using namespace iktest;
namespace cf = closed_forms;

TEST(InverseGeometry, DispatchesToTheFamilySolver) {
  Rng rng(1001);
  const Robot robots[] = {cf::pumaBook(0.149, 0.432, 0.433, 0.056), cf::puma560(), cf::elbow(0.5, 0.4, 0.1),
                          cf::stanford(0.15), cf::scara(0.4, 0.3)};
  for (const Robot& r : robots) {
    for (int k = 0; k < 50; ++k) {
      VecX q = rng.angles(r.dof());
      if (r.ik_family == "stanford") q[2] = rng.uniform(0.2, 1.0);
      if (r.ik_family == "scara") q[0] = rng.uniform(0, 0.5);
      const Frame T = forwardKinematics(r, q);
      const IkResult res = inverseGeometry(r, T);
      ASSERT_FALSE(res.solutions.empty()) << r.name << " " << res.message;
      checkSolutions(r, T, res, 1e-9);
      checkRecovers(r, res, q, 1e-8);
      // With a seed the nearest solution comes first: seeding with q returns q first.
      InverseGeometryOptions o;
      o.seed = q;
      const IkResult sorted = inverseGeometry(r, T, o);
      ASSERT_EQ(sorted.solutions.size(), res.solutions.size());
      EXPECT_LE(jointDiff(r, sorted.solutions[0].q, q), 1e-8) << r.name;
      EXPECT_EQ(sorted.solutions[0].branch, indicators(r, q));
    }
  }
}

TEST(InverseGeometry, NumericForRobotsWithoutFamily) {
  Robot r = cf::puma560();
  r.ik_family = "";
  Robot analytic = cf::puma560();
  Rng rng(1002);
  for (int k = 0; k < 20; ++k) {
    const VecX q = rng.angles(6);
    const Frame T = forwardKinematics(r, q);
    EXPECT_EQ(indicators(r, q), "");
    InverseGeometryOptions o;
    o.seed = q + 0.05 * rng.angles(6) / kPi;  // close to q: converges to q's branch
    const IkResult res = inverseGeometry(r, T, o);
    ASSERT_EQ(res.status, IkStatus::Ok) << res.message;
    ASSERT_EQ(res.solutions.size(), 1u);
    EXPECT_EQ(res.solutions[0].branch, "");
    EXPECT_LE(frameDiff(forwardKinematics(r, res.solutions[0].q), T), 1e-9);
    // the numeric answer is the analytic solution of the same branch
    const IkResult all = inverseGeometry(analytic, T);
    const IkSolution* same = findBranch(all, indicators(analytic, q));
    ASSERT_NE(same, nullptr);
    EXPECT_LE(jointDiff(r, res.solutions[0].q, same->q), 1e-7);
  }
  // force_numeric on a family robot, seeded with zeros plus deterministic restarts
  InverseGeometryOptions o;
  o.force_numeric = true;
  const Frame T = forwardKinematics(analytic, deg({10, -30, 40, 20, 30, 40}));
  const IkResult res = inverseGeometry(analytic, T, o);
  ASSERT_EQ(res.status, IkStatus::Ok) << res.message;
  EXPECT_LE(frameDiff(forwardKinematics(analytic, res.solutions[0].q), T), 1e-9);
  EXPECT_EQ(inverseGeometry(analytic, T, o).solutions[0].q, res.solutions[0].q);  // deterministic
}

TEST(InverseGeometry, BadInput) {
  Robot r = cf::puma560();
  r.ik_family = "kuka";
  EXPECT_THROW(inverseGeometry(r, Frame()), Error);
  EXPECT_THROW(indicators(r, VecX::Zero(6)), Error);
  InverseGeometryOptions o;
  o.seed = VecX::Zero(4);
  EXPECT_THROW(inverseGeometry(cf::puma560(), Frame(), o), Error);
  EXPECT_THROW(indicators(cf::puma560(), VecX::Zero(5)), Error);
  Frame nan_target;
  nan_target.p.x() = std::nan("");
  Frame not_rotation;
  not_rotation.R(0, 1) = 0.5;
  for (const Robot& f : {cf::pumaBook(0.149, 0.432, 0.433), cf::puma560(), cf::elbow(0.5, 0.4, 0.1),
                         cf::stanford(0.15), cf::scara(0.4, 0.3)}) {
    EXPECT_THROW(inverseGeometry(f, nan_target), Error) << f.name;
    EXPECT_THROW(inverseGeometry(f, not_rotation), Error) << f.name;
  }
  try {
    inverseGeometry(r, Frame());
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
  }
}

TEST(InverseGeometry, UnreachableReported) {
  for (const Robot& r : {cf::pumaBook(0.149, 0.432, 0.433), cf::puma560(), cf::elbow(0.5, 0.4, 0.1),
                         cf::scara(0.4, 0.3)}) {
    const IkResult res = inverseGeometry(r, Frame::Trans(Vec3(5, 5, 5)));
    EXPECT_EQ(res.status, IkStatus::Unreachable) << r.name;
    EXPECT_TRUE(res.solutions.empty());
    EXPECT_FALSE(res.message.empty());
  }
  // An unlimited prismatic boom reaches everywhere; with d3 ∈ [0.2, 1] m the far target is
  // outside the joint limits: Unreachable, the solutions returned and flagged.
  Robot s = cf::stanford(0.15);
  s.joints[2].limits.q_min = 0.2;
  s.joints[2].limits.q_max = 1.0;
  const IkResult res = inverseGeometry(s, Frame::Trans(Vec3(5, 5, 5)));
  EXPECT_EQ(res.status, IkStatus::Unreachable);
  EXPECT_EQ(res.solutions.size(), 8u);
  for (const IkSolution& sol : res.solutions) EXPECT_FALSE(sol.within_limits);
  EXPECT_NE(res.message.find("joint limits"), std::string::npos) << res.message;
}

#ifdef TRAJKIT_HAVE_IO_MODEL
TEST(InverseGeometry, CatalogueRobotsWithinLimits) {
  Rng rng(1003);
  for (const char* name : {"puma560", "puma_book", "elbow", "stanford", "scara"}) {
    const Robot r = loadRobot(name);
    ASSERT_FALSE(r.ik_family.empty()) << name;
    for (int k = 0; k < 300; ++k) {
      VecX q(r.dof());
      for (int i = 0; i < r.dof(); ++i) {
        const JointLimits& l = r.joints[i].limits;
        const double lo = std::isfinite(l.q_min) ? l.q_min : -kPi, hi = std::isfinite(l.q_max) ? l.q_max : kPi;
        q[i] = rng.uniform(lo, hi);
      }
      const Frame T = forwardKinematics(r, q);
      const IkResult res = inverseGeometry(r, T);
      ASSERT_FALSE(res.solutions.empty()) << name << ": " << res.message;
      checkSolutions(r, T, res, 1e-9);
      const IkSolution* own = findBranch(res, indicators(r, q));
      ASSERT_NE(own, nullptr) << name;
      if (!own->singular) {
        EXPECT_TRUE(own->within_limits) << name;
        EXPECT_LE(jointDiff(r, own->q, q), 1e-8) << name;
      }
    }
  }
}
#endif

}  // namespace
}  // namespace trajkit

// Stanford arm + Euler wrist (decomposition, spec/10 §5.1) and SCARA + roll inverse geometry.
#include <gtest/gtest.h>

#include "analytic_ik_test_util.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/kinematics/analytic_ik.hpp"

namespace trajkit {
namespace {

using namespace iktest;
namespace cf = closed_forms;

VecX stanfordQ(const Robot& r, Rng& rng, double m = 0.05) {
  for (;;) {
    VecX q = rng.angles(6);
    q[2] = rng.sign() * rng.uniform(0.1, 1.0);  // the boom extension d3, both signs
    const Vec3 w = linkFrames(r, q)[3].p;
    const double e = std::cos(q[0]) * w.x() + std::sin(q[0]) * w.y();  // = S2 d3
    if (std::abs(std::sin(q[4])) > m && std::abs(e) > m * 0.5) return q;
  }
}

TEST(StanfordIk, RandomRoundTripAllBranches) {
  Rng rng(808);
  double worst_fk = 0;
  for (int k = 0; k < 10000; ++k) {
    Robot r = cf::stanford(rng.uniform(0.02, 0.4));
    if (k % 3 == 1) r.joints[5].d = rng.uniform(0, 0.2);
    if (k % 2 == 1) {
      r.base = rng.frame();
      r.tool = rng.frame(0.2);
    }
    const VecX q = stanfordQ(r, rng);
    const Frame T = forwardKinematics(r, q);
    const IkResult res = stanfordInverse(r, T);
    ASSERT_EQ(res.status, IkStatus::Ok) << res.message;
    ASSERT_EQ(res.solutions.size(), 8u);
    worst_fk = std::max(worst_fk, checkSolutions(r, T, res, 1e-9));
    checkRecovers(r, res, q, 1e-9);
    if (testing::Test::HasFailure()) break;
  }
  EXPECT_LT(worst_fk, 1e-12);
}

TEST(StanfordIk, ExtensionLimitsFlagBackwardBoom) {
  Robot r = cf::stanford(0.15);
  r.joints[2].limits.q_min = 0.2;  // the catalogue's d3 ∈ [0.2, 1.0] m
  r.joints[2].limits.q_max = 1.0;
  const VecX q = VecX((VecX(6) << 0.3, 0.8, 0.6, -0.4, 1.1, 0.2).finished());
  const IkResult res = stanfordInverse(r, forwardKinematics(r, q));
  ASSERT_EQ(res.status, IkStatus::Ok);
  ASSERT_EQ(res.solutions.size(), 8u);
  for (const IkSolution& s : res.solutions)
    EXPECT_EQ(s.within_limits, s.branch.find("d3=+1") != std::string::npos) << s.branch;
  checkRecovers(r, res, q, 1e-12);
}

TEST(StanfordIk, SingularAndUnreachable) {
  const Robot r = cf::stanford(0.15);
  {  // wrist singular: S5 = 0
    const VecX q = VecX((VecX(6) << 0.3, 0.8, 0.6, -0.4, 0.0, 0.2).finished());
    const Frame T = forwardKinematics(r, q);
    const IkResult res = stanfordInverse(r, T);
    EXPECT_EQ(res.status, IkStatus::Singular);
    checkSolutions(r, T, res, 1e-9);
    AnalyticIkOptions o;
    o.q_ref = q;
    checkRecovers(r, stanfordInverse(r, T, o), q, 1e-12);
  }
  {  // wrist centre at the shoulder (d3 = 0): θ2 free
    const VecX q = VecX((VecX(6) << 0.3, 0.8, 0.0, -0.4, 0.9, 0.2).finished());
    const Frame T = forwardKinematics(r, q);
    const IkResult res = stanfordInverse(r, T);
    EXPECT_EQ(res.status, IkStatus::Singular);
    checkSolutions(r, T, res, 1e-9, /*distinct_branches=*/true);
  }
  {  // Unimate-like d2 = 0 with the wrist centre on z0: θ1 free
    const Robot u = cf::stanford(0.0);
    const VecX q = VecX((VecX(6) << 0.3, 0.0, 0.5, -0.4, 0.9, 0.2).finished());
    const Frame T = forwardKinematics(u, q);
    const IkResult res = stanfordInverse(u, T);
    EXPECT_EQ(res.status, IkStatus::Singular);
    checkSolutions(u, T, res, 1e-9);
  }
  // wrist centre inside the d2 cylinder
  const IkResult in = stanfordInverse(r, Frame::Trans(Vec3(0.05, 0.0, 0.5)));
  EXPECT_EQ(in.status, IkStatus::Unreachable);
  EXPECT_TRUE(in.solutions.empty());
  EXPECT_FALSE(in.message.empty());
  Robot bad = r;
  bad.joints[2].variable = JointVariable::Theta;
  EXPECT_THROW(stanfordInverse(bad, Frame()), Error);
}

TEST(ScaraIk, RandomRoundTripBothBranches) {
  Rng rng(909);
  for (int k = 0; k < 10000; ++k) {
    Robot r = cf::scara(rng.uniform(0.2, 0.6), rng.uniform(0.1, 0.6), rng.uniform(-0.2, 0.2));
    r.joints[1].d = rng.uniform(-0.1, 0.1);
    if (k % 2 == 1) {
      r.base = rng.frame();
      r.tool = rng.frame(0.2);
    }
    VecX q = rng.angles(4);
    q[0] = rng.uniform(-0.5, 0.5);
    if (std::abs(std::sin(q[2])) < 0.05) continue;
    const Frame T = forwardKinematics(r, q);
    const IkResult res = scaraInverse(r, T);
    ASSERT_EQ(res.status, IkStatus::Ok) << res.message;
    ASSERT_EQ(res.solutions.size(), 2u);
    checkSolutions(r, T, res, 1e-9);
    checkRecovers(r, res, q, 1e-9);
    if (testing::Test::HasFailure()) break;
  }
}

TEST(ScaraIk, OrientationMustBeRotationAboutZ) {
  const Robot r = cf::scara(0.4, 0.3);
  Frame T = forwardKinematics(r, VecX((VecX(4) << 0.2, 0.3, 0.9, -0.5).finished()));
  T.R = T.R * rotX(0.01);
  const IkResult res = scaraInverse(r, T);
  EXPECT_EQ(res.status, IkStatus::Unreachable);
  EXPECT_TRUE(res.solutions.empty());
  EXPECT_NE(res.message.find("rotation about z0"), std::string::npos) << res.message;
}

TEST(ScaraIk, StraightArmSingularAndOutOfReach) {
  const Robot r = cf::scara(0.4, 0.3);
  const VecX q = VecX((VecX(4) << 0.2, 0.3, 0.0, -0.5).finished());
  const Frame T = forwardKinematics(r, q);
  const IkResult res = scaraInverse(r, T);
  EXPECT_EQ(res.status, IkStatus::Singular);
  ASSERT_EQ(res.solutions.size(), 2u);  // the two elbow branches coincide
  checkSolutions(r, T, res, 1e-12);
  EXPECT_LE(jointDiff(r, res.solutions[0].q, res.solutions[1].q), 1e-12);
  checkRecovers(r, res, q, 1e-12);
  EXPECT_EQ(scaraInverse(r, Frame::Trans(Vec3(0.8, 0, 0))).status, IkStatus::Unreachable);
  EXPECT_EQ(scaraInverse(r, Frame::Trans(Vec3(0.05, 0, 0))).status, IkStatus::Unreachable);  // inside |a2 − a3|
}

}  // namespace
}  // namespace trajkit

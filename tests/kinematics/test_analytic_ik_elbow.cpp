// Elbow manipulator inverse geometry by single-unknown equations (spec/10 §5.5, Ex. 1.21 with
// fixes #19–#21): spec §15.2 items 14–15 and the §15.4 reference case.
#include <gtest/gtest.h>

#include "analytic_ik_test_util.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/core/trig_equation.hpp"
#include "trajkit/kinematics/analytic_ik.hpp"

namespace trajkit {
namespace {

using namespace iktest;
namespace cf = closed_forms;

TEST(ElbowIk, ReferenceSolutions) {
  const Robot r = cf::elbow(0.5, 0.4, 0.1);
  const VecX q = deg({30, 40, -60, 50, 50, -30});
  const Frame T = forwardKinematics(r, q);
  const Frame expected = cf::M(+0.302302176, -0.325465757, +0.895927137, +0.732226047,
                               +0.940578686, +0.254368223, -0.224963425, +0.422750905,
                               -0.154677502, +0.910696902, +0.383022222, +0.234585748);
  EXPECT_LE(frameDiff(T, expected), 6e-10);
  const IkResult res = elbowInverse(r, T);
  ASSERT_EQ(res.status, IkStatus::Ok) << res.message;
  ASSERT_EQ(res.solutions.size(), 4u);
  struct Ref { const char* branch; double q[6]; };
  const Ref refs[4] = {
      {"d1=+1,d234=+1,d3=+1", {30, -12.659007, 60, -17.340993, 50, -30}},
      {"d1=+1,d234=+1,d3=-1", {30, 40, -60, 50, 50, -30}},
      {"d1=-1,d234=+1,d3=+1", {-150, 140, 60, -50, 130, 150}},
      {"d1=-1,d234=+1,d3=-1", {-150, -167.340993, -60, 17.340993, 130, 150}},
  };
  for (const Ref& ref : refs) {
    const IkSolution* s = findBranch(res, ref.branch);
    ASSERT_NE(s, nullptr) << ref.branch;
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(rad2deg(angleDiff(s->q[i], deg2rad(ref.q[i]))), 0.0, 1e-6) << ref.branch << " q" << i + 1;
  }
  // The four d234 = −1 branches are unreachable (|C3| > 1): reported, not returned.
  EXPECT_NE(res.message.find("d1=+1,d234=-1 unreachable"), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("d1=-1,d234=-1 unreachable"), std::string::npos) << res.message;
  checkSolutions(r, T, res, 1e-12);
}

/// Random q away from the singular sets: |S5|, |S3| > m, the flange off z0 and K_4's origin
/// off the joint-2 axis.
VecX elbowQ(const Robot& r, Rng& rng, double m = 0.05) {
  const double L = r.joints[1].a + r.joints[2].a + r.joints[3].a;
  for (;;) {
    const VecX q = rng.angles(6);
    const std::vector<Frame> F = linkFrames(r, q);
    const Vec3 p = F[5].p;  // flange (K_5 origin); K_3's origin must be off the joint-2 axis
    if (std::abs(std::sin(q[4])) > m && std::abs(std::sin(q[2])) > m && std::hypot(p.x(), p.y()) > m * L &&
        (F[3].p - F[1].p).norm() > m * L)
      return q;
  }
}

TEST(ElbowIk, RandomRoundTripAllBranches) {
  Rng rng(606);
  double worst_fk = 0;
  int total = 0;
  for (int k = 0; k < 10000; ++k) {
    Robot r = cf::elbow(rng.uniform(0.2, 1.0), rng.uniform(0.2, 1.0), rng.uniform(0.02, 0.3));
    if (k % 3 == 1) r.joints[5].d = rng.uniform(0, 0.2);  // flange distance d6
    if (k % 2 == 1) {
      r.base = rng.frame();
      r.tool = rng.frame(0.2);
    }
    const VecX q = elbowQ(r, rng);
    const Frame T = forwardKinematics(r, q);
    const IkResult res = elbowInverse(r, T);
    ASSERT_EQ(res.status, IkStatus::Ok) << res.message;
    // Branches come in δ3 pairs; q's own pair always reaches, the other (d1, d234) pairs may not.
    EXPECT_GE(res.solutions.size(), 2u);
    EXPECT_LE(res.solutions.size(), 8u);
    EXPECT_EQ(res.solutions.size() % 2, 0u);
    total += static_cast<int>(res.solutions.size());
    worst_fk = std::max(worst_fk, checkSolutions(r, T, res, 1e-9));
    checkRecovers(r, res, q, 1e-9);
    if (testing::Test::HasFailure()) break;
  }
  EXPECT_LT(worst_fk, 1e-12);
  RecordProperty("mean_solutions", std::to_string(total / 10000.0));
}

TEST(ElbowIk, FlangeOnBaseAxisIsSingular) {
  // p_x = p_y = 0: q1 undetermined. Choose q2 so that a2 C2 + a3 C23 + a4 C234 = 0.
  const double a2 = 0.5, a3 = 0.4, a4 = 0.1;
  const Robot r = cf::elbow(a2, a3, a4);
  const double q3 = 0.6, q4 = -0.3;
  const TrigSolution s = solveTrigLinear(a2 + a3 * std::cos(q3) + a4 * std::cos(q3 + q4),
                                         -(a3 * std::sin(q3) + a4 * std::sin(q3 + q4)), 0.0);
  ASSERT_EQ(s.count, 2);
  const VecX q = VecX((VecX(6) << 0.7, s.roots[0].alpha, q3, q4, 0.9, -0.4).finished());
  const Frame T = forwardKinematics(r, q);
  ASSERT_LT(std::hypot(T.p.x(), T.p.y()), 1e-15);
  const IkResult res = elbowInverse(r, T);
  EXPECT_EQ(res.status, IkStatus::Singular) << res.message;
  EXPECT_FALSE(res.solutions.empty());
  checkSolutions(r, T, res, 1e-9);
  for (const IkSolution& sol : res.solutions) EXPECT_TRUE(sol.singular);
  AnalyticIkOptions o;
  o.q_ref = q;
  const IkResult res2 = elbowInverse(r, T, o);
  checkSolutions(r, T, res2, 1e-9);
  // On the singular set the d1 label of q is sign(≈0), so look for q itself among the solutions.
  bool found = false;
  for (const IkSolution& sol : res2.solutions) found = found || jointDiff(r, sol.q, q) < 1e-9;
  EXPECT_TRUE(found);
}

TEST(ElbowIk, WristSingularS5Zero) {
  const Robot r = cf::elbow(0.5, 0.4, 0.1);
  Rng rng(707);
  for (int k = 0; k < 200; ++k) {
    VecX q = rng.angles(6);
    q[4] = k % 2 ? 0.0 : kPi;  // S5 = 0: q2+q3+q4 and q6 only determined together
    const Frame T = forwardKinematics(r, q);
    const IkResult res = elbowInverse(r, T);
    ASSERT_NE(res.status, IkStatus::NotConverged) << res.message;
    checkSolutions(r, T, res, 1e-9);
    if (res.status == IkStatus::Unreachable) {  // the free-q234 choice did not reach: reported
      EXPECT_FALSE(res.message.empty());
      continue;
    }
    EXPECT_EQ(res.status, IkStatus::Singular);
    // With the reference the pose is recovered exactly.
    AnalyticIkOptions o;
    o.q_ref = q;
    const IkResult res2 = elbowInverse(r, T, o);
    checkSolutions(r, T, res2, 1e-9);
    bool found = false;
    for (const IkSolution& s : res2.solutions) found = found || jointDiff(r, s.q, q) < 1e-9;
    EXPECT_TRUE(found) << q.transpose();
  }
}

TEST(ElbowIk, UnreachableAndBadInput) {
  const Robot r = cf::elbow(0.5, 0.4, 0.1);
  const IkResult far = elbowInverse(r, Frame::Trans(Vec3(1.5, 0.3, 0.2)));
  EXPECT_EQ(far.status, IkStatus::Unreachable);
  EXPECT_TRUE(far.solutions.empty());
  EXPECT_NE(far.message.find("|C3|"), std::string::npos) << far.message;
  Robot bad = r;
  bad.joints[1].d = 0.1;  // a lateral offset: not the book's Elbow
  EXPECT_THROW(elbowInverse(bad, Frame()), Error);
  EXPECT_THROW(elbowInverse(cf::pumaBook(0.1, 0.4, 0.4), Frame()), Error);
}

}  // namespace
}  // namespace trajkit

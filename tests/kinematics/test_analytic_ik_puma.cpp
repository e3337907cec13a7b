// Puma inverse geometry: the book's simplified model by decomposition (spec/10 §5.3, Ex. 1.20
// with fix #18) and the real PUMA 560 (a3, d3 offsets). spec §15.2 item 13, 15; §15.4.
#include <gtest/gtest.h>

#include "analytic_ik_test_util.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/kinematics/analytic_ik.hpp"

namespace trajkit {
namespace {

using namespace iktest;
namespace cf = closed_forms;

// ---- §15.4 reference values ------------------------------------------------------------------

TEST(PumaBookIk, ReferenceSolutions) {
  const Robot r = cf::pumaBook(0.149, 0.432, 0.433, 0.056);
  const VecX q = deg({30, -45, 60, 20, 50, -30});
  const Frame T = forwardKinematics(r, q);
  const Frame expected = cf::M(+0.571660352, -0.542849619, +0.615238761, +0.321552558,
                               +0.007362781, +0.753206574, +0.657742842, +0.374640772,
                               -0.820457330, -0.371475637, +0.434575218, +0.748052224);
  EXPECT_LE(frameDiff(T, expected), 6e-10);
  const IkResult res = pumaBookInverse(r, T);
  ASSERT_EQ(res.status, IkStatus::Ok) << res.message;
  ASSERT_EQ(res.solutions.size(), 8u);
  struct Ref { const char* branch; double q[6]; };
  const Ref refs[8] = {
      {"d1=+1,d23=+1,d5=+1", {30.0, -45.0, 60.0, 20.0, 50.0, -30.0}},
      {"d1=+1,d23=+1,d5=-1", {30.0, -45.0, 60.0, -160.0, -50.0, 150.0}},
      {"d1=+1,d23=-1,d5=+1", {30.0, -75.035497, 120.0, 40.889214, 23.593768, -55.264668}},
      {"d1=+1,d23=-1,d5=-1", {30.0, -75.035497, 120.0, -139.110786, -23.593768, 124.735332}},
      {"d1=-1,d23=+1,d5=+1", {-110.721804, -104.964503, 60.0, 129.46955, 26.355864, 12.920339}},
      {"d1=-1,d23=+1,d5=-1", {-110.721804, -104.964503, 60.0, -50.53045, -26.355864, -167.079661}},
      {"d1=-1,d23=-1,d5=+1", {-110.721804, -135.0, 120.0, 153.654256, 50.555273, -17.032388}},
      {"d1=-1,d23=-1,d5=-1", {-110.721804, -135.0, 120.0, -26.345744, -50.555273, 162.967612}},
  };
  for (const Ref& ref : refs) {
    const IkSolution* s = findBranch(res, ref.branch);
    ASSERT_NE(s, nullptr) << ref.branch;
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(rad2deg(angleDiff(s->q[i], deg2rad(ref.q[i]))), 0.0, 1e-6) << ref.branch << " q" << i + 1;
    EXPECT_FALSE(s->singular);
    EXPECT_LT(s->residual, 1e-14);
  }
  checkSolutions(r, T, res, 1e-12);
}

// ---- random round trips ----------------------------------------------------------------------

/// Random q of the book Puma away from the singular sets: |S5|, |C3| > m; the wrist centre
/// at least m·L from the plane of the shoulder (|e| > m L) and from the joint-2 axis.
VecX pumaBookQ(const Robot& r, Rng& rng, double m = 0.05) {
  const double L = r.joints[1].d + r.joints[1].a + r.joints[3].d;
  for (;;) {
    const VecX q = rng.angles(6);
    const Vec3 w = linkFrames(r, q)[4].p;
    const double e = std::cos(q[0]) * w.x() + std::sin(q[0]) * w.y();
    if (std::abs(std::sin(q[4])) > m && std::abs(std::cos(q[2])) > m && std::abs(e) > m * L &&
        std::hypot(e, w.z()) > m * L)
      return q;
  }
}

TEST(PumaBookIk, RandomRoundTripAllBranches) {
  Rng rng(101);
  double worst_fk = 0, worst_q = 0;
  const int n = 10000;
  for (int k = 0; k < n; ++k) {
    Robot r = cf::pumaBook(rng.uniform(0.02, 0.5), rng.uniform(0.2, 1.0), rng.uniform(0.2, 1.0),
                           k % 4 == 0 ? 0.0 : rng.uniform(0.0, 0.2));
    if (k % 2 == 1) {  // base and tool frames are honoured via (1.119)
      r.base = rng.frame();
      r.tool = rng.frame(0.2);
    }
    const VecX q = pumaBookQ(r, rng);
    const Frame T = forwardKinematics(r, q);
    const IkResult res = pumaBookInverse(r, T);
    ASSERT_EQ(res.status, IkStatus::Ok) << res.message;
    ASSERT_EQ(res.solutions.size(), 8u) << "k = " << k;  // reachable, non-singular: exactly 8
    worst_fk = std::max(worst_fk, checkSolutions(r, T, res, 1e-9));
    worst_q = std::max(worst_q, checkRecovers(r, res, q, 1e-9));
    for (const IkSolution& s : res.solutions) EXPECT_FALSE(s.singular);
    if (testing::Test::HasFailure()) break;
  }
  RecordProperty("worst_fk_error", std::to_string(worst_fk));
  RecordProperty("worst_q_error", std::to_string(worst_q));
  EXPECT_LT(worst_fk, 1e-12);
}

/// The physical meaning of d1·d23 (header): with a2, d4 > 0 the elbow (origin of K_2) lies above
/// the line from the shoulder (origin of K_1) to the wrist centre iff d1·d23 = −1.
template <class MakeRobot>
void checkElbowUpRule(MakeRobot make, unsigned seed) {
  Rng rng(seed);
  int up = 0, down = 0;
  for (int k = 0; k < 2000; ++k) {
    const Robot r = make(rng);
    const VecX q = rng.angles(6);
    const std::vector<Frame> F = linkFrames(r, q);
    const double C1 = std::cos(q[0]), S1 = std::sin(q[0]);
    const Vec3 E = F[2].p - F[1].p, W = F[4].p - F[1].p;
    const double hE = C1 * E.x() + S1 * E.y(), hW = C1 * W.x() + S1 * W.y();
    if (std::abs(hW) < 1e-3) continue;
    const double above = E.z() - W.z() * hE / hW;  // elbow height over the shoulder–wrist line
    if (std::abs(above) < 1e-6) continue;
    const std::string b = indicators(r, q);
    const bool d1_pos = b.find("d1=+1") != std::string::npos, d23_pos = b.find("d23=+1") != std::string::npos;
    EXPECT_EQ(above > 0, d1_pos != d23_pos) << b;
    (above > 0 ? up : down)++;
  }
  EXPECT_GT(up, 100);
  EXPECT_GT(down, 100);
}

TEST(PumaBookIk, ElbowUpIndicator) {
  checkElbowUpRule([](Rng& g) { return cf::pumaBook(g.uniform(0.02, 0.5), g.uniform(0.2, 1), g.uniform(0.2, 1)); },
                   7);
}

TEST(Puma560Ik, ElbowUpIndicator) {
  checkElbowUpRule([](Rng&) { return cf::puma560(); }, 8);
}

TEST(Puma560Ik, RealPumaRoundTripAllBranches) {
  Rng rng(202);
  const Robot base_robot = cf::puma560();
  double worst_fk = 0;
  for (int k = 0; k < 10000; ++k) {
    Robot r = base_robot;
    if (k % 2 == 1) {
      r.base = rng.frame();
      r.tool = rng.frame(0.2);
    }
    const VecX q = rng.angles(6);
    // away from the singular sets: wrist (S5), elbow (d4 C3 + a3 S3), shoulder (reach)
    const Vec3 w = linkFrames(r, q)[4].p;
    const double reach = std::cos(q[0]) * w.x() + std::sin(q[0]) * w.y();
    if (std::abs(std::sin(q[4])) < 0.05 || std::abs(0.4318 * std::cos(q[2]) + 0.0203 * std::sin(q[2])) < 0.02 ||
        std::abs(reach) < 0.05) {
      --k;
      continue;
    }
    const Frame T = forwardKinematics(r, q);
    const IkResult res = puma560Inverse(r, T);
    ASSERT_EQ(res.status, IkStatus::Ok) << res.message;
    ASSERT_EQ(res.solutions.size(), 8u);
    worst_fk = std::max(worst_fk, checkSolutions(r, T, res, 1e-9));
    checkRecovers(r, res, q, 1e-9);
    if (testing::Test::HasFailure()) break;
  }
  EXPECT_LT(worst_fk, 1e-12);
}

/// The general form: random twist signs σ1, σ3, σ4, random dimensions including a1, d1, d2, d6
/// and random θ offsets. With a1 ≠ 0 the two shoulder branches have different reaches, so one
/// elbow pair of the other shoulder may be out of reach (4 solutions); with a1 = 0 there are 8.
TEST(Puma560Ik, GeneralSignsAndOffsetsRoundTrip) {
  Rng rng(303);
  int four = 0;
  for (int k = 0; k < 10000; ++k) {
    const int s1 = rng.sign(), s3 = rng.sign(), s4 = rng.sign();
    const double a1 = k % 2 ? rng.uniform(-0.1, 0.1) : 0.0;
    using cf::dh;
    Robot r = cf::makeRobot("puma_general",
                            {dh(rng.angle(), rng.uniform(-0.3, 0.3), a1, s1 * cf::h90),
                             dh(rng.angle(), rng.uniform(-0.2, 0.2), rng.uniform(0.2, 0.8), 0),
                             dh(rng.angle(), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), s3 * cf::h90),
                             dh(rng.angle(), rng.uniform(0.1, 0.8), 0, s4 * cf::h90),
                             dh(rng.angle(), 0, 0, -s4 * cf::h90), dh(rng.angle(), rng.uniform(0, 0.2), 0, 0)},
                            "puma560");
    r.base = rng.frame();
    r.tool = rng.frame(0.2);
    const VecX q = rng.angles(6);
    const Frame T = forwardKinematics(r, q);
    const IkResult res = puma560Inverse(r, T);
    ASSERT_NE(res.status, IkStatus::Unreachable) << res.message;
    if (res.status == IkStatus::Singular) continue;  // rare: a random pose near a singular set
    if (a1 == 0) {
      EXPECT_EQ(res.solutions.size(), 8u);
    } else {
      EXPECT_TRUE(res.solutions.size() == 8u || res.solutions.size() == 4u) << res.solutions.size();
      four += res.solutions.size() == 4u;
    }
    checkSolutions(r, T, res, 1e-9);
    checkRecovers(r, res, q, 1e-7);
    if (testing::Test::HasFailure()) break;
  }
  EXPECT_GT(four, 0);
}

/// Two independent closed forms agree: on the book's structure the puma560 solver (Paul/Lee
/// form) returns the same 8 solutions, with the same branch labels, as the book's decomposition.
TEST(Puma560Ik, AgreesWithBookDecompositionOnBookStructure) {
  Rng rng(404);
  for (int k = 0; k < 2000; ++k) {
    Robot book = cf::pumaBook(rng.uniform(0.02, 0.5), rng.uniform(0.2, 1), rng.uniform(0.2, 1), rng.uniform(0, 0.2));
    Robot general = book;
    general.ik_family = "puma560";
    const VecX q = pumaBookQ(book, rng);
    const Frame T = forwardKinematics(book, q);
    const IkResult a = pumaBookInverse(book, T), b = puma560Inverse(general, T);
    ASSERT_EQ(a.solutions.size(), 8u);
    ASSERT_EQ(b.solutions.size(), 8u);
    for (const IkSolution& s : a.solutions) {
      const IkSolution* t = findBranch(b, s.branch);
      ASSERT_NE(t, nullptr) << s.branch;
      EXPECT_LE(jointDiff(book, s.q, t->q), 1e-9) << s.branch;
    }
  }
}

// ---- joint limits ----------------------------------------------------------------------------

TEST(Puma560Ik, JointLimitsFlaggedAndRepresentativeChosen) {
  Robot r = cf::puma560();
  const double lim[6][2] = {{-160, 160}, {-225, 45}, {-45, 225}, {-110, 170}, {-100, 100}, {-266, 266}};
  for (int i = 0; i < 6; ++i) {
    r.joints[i].limits.q_min = deg2rad(lim[i][0]);
    r.joints[i].limits.q_max = deg2rad(lim[i][1]);
  }
  Rng rng(505);
  int outside = 0, shifted = 0;
  for (int k = 0; k < 2000; ++k) {
    VecX q(6);
    for (int i = 0; i < 6; ++i) q[i] = deg2rad(rng.uniform(lim[i][0], lim[i][1]));
    const Frame T = forwardKinematics(r, q);
    const IkResult res = puma560Inverse(r, T);
    if (res.status == IkStatus::Singular) continue;
    checkSolutions(r, T, res, 1e-9);
    const IkSolution* own = findBranch(res, indicators(r, q));
    ASSERT_NE(own, nullptr);
    EXPECT_TRUE(own->within_limits);
    // (no singularity margins here, so the tolerance allows for near-singular draws)
    EXPECT_LE(jointDiff(r, own->q, q), 1e-7);
    for (int i = 0; i < 6; ++i)  // a joint whose range is shorter than 2π has one representative
      if (lim[i][1] - lim[i][0] < 360) {
        EXPECT_NEAR(own->q[i], q[i], 1e-7) << "q" << i + 1;
      }
    for (const IkSolution& s : res.solutions) {
      bool inside = true;
      for (int i = 0; i < 6; ++i) {
        bool any = false;
        for (int m = -2; m <= 2; ++m) {
          const double v = s.q[i] + m * kTwoPi;
          any = any || (v >= r.joints[i].limits.q_min && v <= r.joints[i].limits.q_max);
        }
        inside = inside && any;
        if (s.within_limits) {
          EXPECT_GE(s.q[i], r.joints[i].limits.q_min);
          EXPECT_LE(s.q[i], r.joints[i].limits.q_max);
          if (s.q[i] <= -kPi || s.q[i] > kPi) ++shifted;
        }
      }
      EXPECT_EQ(s.within_limits, inside) << s.branch;
      if (!inside) ++outside;
    }
  }
  EXPECT_GT(outside, 0);
  EXPECT_GT(shifted, 0);  // q2 ∈ [−225°, −180°) or q3 ∈ (180°, 225°] must be returned as such
}

// ---- singular and unreachable inputs (§15.2 item 15) ------------------------------------------

void expectNoNaNAndFk(const Robot& r, const Frame& T, const IkResult& res) {
  for (const IkSolution& s : res.solutions) {
    EXPECT_TRUE(s.q.allFinite());
    EXPECT_TRUE(std::isfinite(s.residual));
  }
  checkSolutions(r, T, res, 1e-9, /*distinct_branches=*/true);
}

TEST(PumaBookIk, WristSingularZeroPose) {
  const Robot r = cf::pumaBook(0.149, 0.432, 0.433);
  const Frame T = forwardKinematics(r, VecX(VecX::Zero(6)));  // [[I, (a2, d2, d4)]]: S5 = 0
  const IkResult res = pumaBookInverse(r, T);
  EXPECT_EQ(res.status, IkStatus::Singular);
  EXPECT_FALSE(res.message.empty());
  expectNoNaNAndFk(r, T, res);
  const IkSolution* s = findBranch(res, indicators(r, VecX::Zero(6)));
  ASSERT_NE(s, nullptr);
  EXPECT_TRUE(s->singular);
  EXPECT_LE(s->q.cwiseAbs().maxCoeff(), 1e-12);  // θ4 + θ6 = 0 split with θ6 = 0
  // With a reference, the undetermined θ4 + θ6 is split by the previous-value rule (1.69).
  AnalyticIkOptions o;
  o.q_ref = VecX::Zero(6);
  o.q_ref[3] = 0.3;
  o.q_ref[5] = -0.3;
  const IkResult res2 = pumaBookInverse(r, T, o);
  const IkSolution* s2 = findBranch(res2, "d1=+1,d23=+1,d5=+1");
  ASSERT_NE(s2, nullptr);
  EXPECT_LE((s2->q - o.q_ref).cwiseAbs().maxCoeff(), 1e-12);
  expectNoNaNAndFk(r, T, res2);
}

TEST(PumaBookIk, WristCentreOnBaseAxis) {
  // d2 = 0 and the wrist centre on z0: q1 is undetermined (shoulder singularity)
  const Robot r = cf::pumaBook(0.0, 0.432, 0.433, 0.05);
  const VecX q = VecX((VecX(6) << 0.4, kPi / 2, -kPi / 2, 0.3, 0.7, -0.2).finished());
  const Frame T = forwardKinematics(r, q);
  const IkResult res = pumaBookInverse(r, T);
  EXPECT_EQ(res.status, IkStatus::Singular);
  EXPECT_FALSE(res.solutions.empty());
  expectNoNaNAndFk(r, T, res);
  for (const IkSolution& s : res.solutions) EXPECT_TRUE(s.singular);
  AnalyticIkOptions o;
  o.q_ref = q;
  const IkResult res2 = pumaBookInverse(r, T, o);
  expectNoNaNAndFk(r, T, res2);
  bool found = false;
  for (const IkSolution& s : res2.solutions) found = found || jointDiff(r, s.q, q) < 1e-9;
  EXPECT_TRUE(found);
}

TEST(PumaBookIk, ShoulderTangencyAndJoint2Axis) {
  {  // e = 0 with d2 > 0: the two q1 roots coincide (double root), flagged
    const Robot r = cf::pumaBook(0.149, 0.432, 0.433);
    const VecX q = VecX((VecX(6) << 0.4, kPi / 2, -kPi / 2, 0.3, 0.7, -0.2).finished());
    const Frame T = forwardKinematics(r, q);
    const IkResult res = pumaBookInverse(r, T);
    EXPECT_EQ(res.status, IkStatus::Singular) << res.message;
    expectNoNaNAndFk(r, T, res);
  }
  {  // a2 = d4, wrist centre on the joint-2 axis (e = p*_z = 0): q2 + q3 is undetermined
    const Robot r = cf::pumaBook(0.1, 0.4, 0.4);
    const VecX q = VecX((VecX(6) << 0.3, 0.5, -kPi / 2, 0.2, 0.8, 0.1).finished());
    const Frame T = forwardKinematics(r, q);
    const IkResult res = pumaBookInverse(r, T);
    EXPECT_EQ(res.status, IkStatus::Singular) << res.message;
    EXPECT_FALSE(res.solutions.empty());
    expectNoNaNAndFk(r, T, res);
  }
}

TEST(PumaBookIk, UnreachableTargets) {
  const Robot r = cf::pumaBook(0.149, 0.432, 0.433, 0.056);
  {  // far away
    const IkResult res = pumaBookInverse(r, Frame::Trans(Vec3(3, 1, 2)));
    EXPECT_EQ(res.status, IkStatus::Unreachable);
    EXPECT_TRUE(res.solutions.empty());
    EXPECT_NE(res.message.find("reach"), std::string::npos) << res.message;
  }
  {  // wrist centre inside the cylinder of radius d2 about z0
    const IkResult res = pumaBookInverse(r, Frame::Trans(Vec3(0.05, 0, 0.3)));
    EXPECT_EQ(res.status, IkStatus::Unreachable);
    EXPECT_TRUE(res.solutions.empty());
    EXPECT_NE(res.message.find("d2"), std::string::npos) << res.message;
  }
}

TEST(PumaBookIk, RejectsOtherStructures) {
  Robot r = cf::pumaBook(0.149, 0.432, 0.433);
  r.joints[2].alpha = -cf::h90;
  EXPECT_THROW(pumaBookInverse(r, Frame()), Error);
  try {
    pumaBookInverse(r, Frame());
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("joint 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(pumaBookInverse(cf::elbow(0.5, 0.4, 0.1), Frame()), Error);
  Robot a3 = cf::pumaBook(0.149, 0.432, 0.433);
  a3.joints[2].a = 0.02;  // the real PUMA's a3: not the book's model
  EXPECT_THROW(pumaBookInverse(a3, Frame()), Error);
  EXPECT_THROW(puma560Inverse(cf::elbow(0.5, 0.4, 0.1), Frame()), Error);
  AnalyticIkOptions o;
  o.q_ref = VecX::Zero(5);
  EXPECT_THROW(pumaBookInverse(cf::pumaBook(0.149, 0.432, 0.433), Frame(), o), Error);
}

TEST(Puma560Ik, SingularInputsNoNaN) {
  const Robot r = cf::puma560();
  for (const VecX& q : {VecX(VecX::Zero(6)), VecX((VecX(6) << 0.3, -0.4, 0.7, 0.2, 0.0, 0.5).finished())}) {
    const Frame T = forwardKinematics(r, q);
    const IkResult res = puma560Inverse(r, T);
    EXPECT_EQ(res.status, IkStatus::Singular);
    expectNoNaNAndFk(r, T, res);
    EXPECT_NE(findBranch(res, indicators(r, q)), nullptr);
  }
  EXPECT_EQ(puma560Inverse(r, Frame::Trans(Vec3(0, 0, 0.3))).status, IkStatus::Unreachable);  // |d3| cylinder
  EXPECT_EQ(puma560Inverse(r, Frame::Trans(Vec3(2, 0, 0))).status, IkStatus::Unreachable);
}

}  // namespace
}  // namespace trajkit

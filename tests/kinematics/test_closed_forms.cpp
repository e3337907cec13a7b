// The book's closed forms (spec/10 §4.2–§4.14) equal the generic DH chain (1.120)/(1.113) at
// random q for all 7 arms and 4 wrists (spec §15.2 items 9–11), and the exact cases of §15.3.
#include <gtest/gtest.h>

#include <random>

#include "closed_forms.hpp"
#include "trajkit/kinematics/forward.hpp"

namespace trajkit {
namespace {

using namespace closed_forms;

/// T_{i,j} of the generic chain: the product of the rows i+1..j (0-based rows i..j−1)   (1.112)
Frame chainT(const Robot& r, const VecX& q, int i, int j) {
  Frame t;
  for (int k = i; k < j; ++k) t = t * dhTransform(r.joints[k], q[k]);
  return t;
}

double maxDiff(const Frame& a, const Frame& b) { return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff(); }

constexpr double kTol = 1e-12;
constexpr int kDraws = 300;

struct Rng {
  std::mt19937 g{20261213};
  double angle() { return std::uniform_real_distribution<double>(-kPi, kPi)(g); }
  double len() { return std::uniform_real_distribution<double>(0.05, 1.0)(g); }
  double signedLen() { return std::uniform_real_distribution<double>(-1.0, 1.0)(g); }
};

VecX vec(std::initializer_list<double> v) {
  VecX q(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

TEST(ClosedForms, StanfordArm) {  // (1.122)–(1.125)
  Rng r;
  for (int k = 0; k < kDraws; ++k) {
    const double d2 = r.len();
    const Robot arm = stanfordArm(d2);
    const VecX q = vec({r.angle(), r.angle(), r.signedLen()});
    EXPECT_LE(maxDiff(chainT(arm, q, 0, 1), stanfordT01(q[0])), kTol);
    EXPECT_LE(maxDiff(chainT(arm, q, 1, 2), stanfordT12(q[1], d2)), kTol);
    EXPECT_LE(maxDiff(chainT(arm, q, 2, 3), transZ(q[2])), kTol);
    EXPECT_LE(maxDiff(flangeFrame(arm, q), stanfordT03(q[0], q[1], q[2], d2)), kTol);
  }
}

TEST(ClosedForms, ElbowArm) {  // (1.126)–(1.129)
  Rng r;
  for (int k = 0; k < kDraws; ++k) {
    const double a2 = r.len(), a3 = r.len();
    const Robot arm = elbowArm(a2, a3);
    const VecX q = vec({r.angle(), r.angle(), r.angle()});
    EXPECT_LE(maxDiff(chainT(arm, q, 0, 1), elbowT01(q[0])), kTol);
    EXPECT_LE(maxDiff(chainT(arm, q, 1, 2), planarLink(q[1], a2)), kTol);
    EXPECT_LE(maxDiff(chainT(arm, q, 2, 3), planarLink(q[2], a3)), kTol);
    EXPECT_LE(maxDiff(flangeFrame(arm, q), elbowT03(q[0], q[1], q[2], a2, a3)), kTol);
  }
}

TEST(ClosedForms, IbmCartesianArm) {  // (1.130)–(1.133)
  Rng r;
  const Robot arm = ibmArm();
  for (int k = 0; k < kDraws; ++k) {
    const VecX q = vec({r.signedLen(), r.signedLen(), r.signedLen()});
    EXPECT_LE(maxDiff(chainT(arm, q, 0, 1), ibmT01(q[0])), kTol);
    EXPECT_LE(maxDiff(chainT(arm, q, 1, 2), ibmT12(q[1])), kTol);
    EXPECT_LE(maxDiff(chainT(arm, q, 2, 3), transZ(q[2])), kTol);
    EXPECT_LE(maxDiff(flangeFrame(arm, q), ibmT03(q[0], q[1], q[2])), kTol);
  }
}

TEST(ClosedForms, FanucCylindricalArm) {  // (1.134)–(1.137)
  Rng r;
  for (int k = 0; k < kDraws; ++k) {
    const double a2 = r.len();
    const Robot arm = fanucArm(a2);
    const VecX q = vec({r.signedLen(), r.angle(), r.signedLen()});
    EXPECT_LE(maxDiff(chainT(arm, q, 0, 1), transZ(q[0])), kTol);
    EXPECT_LE(maxDiff(chainT(arm, q, 1, 2), fanucT12(q[1], a2)), kTol);
    EXPECT_LE(maxDiff(chainT(arm, q, 2, 3), transZ(q[2])), kTol);
    EXPECT_LE(maxDiff(flangeFrame(arm, q), fanucT03(q[0], q[1], q[2], a2)), kTol);
  }
}

TEST(ClosedForms, UnimateSphericalArm) {  // (1.138)–(1.141)
  Rng r;
  const Robot arm = unimateArm();
  for (int k = 0; k < kDraws; ++k) {
    const VecX q = vec({r.angle(), r.angle(), r.signedLen()});
    EXPECT_LE(maxDiff(chainT(arm, q, 1, 2), stanfordT12(q[1], 0)), kTol);
    EXPECT_LE(maxDiff(flangeFrame(arm, q), unimateT03(q[0], q[1], q[2])), kTol);
  }
}

TEST(ClosedForms, PumaArm) {  // (1.142)–(1.145)
  Rng r;
  for (int k = 0; k < kDraws; ++k) {
    const double d2 = r.len(), a2 = r.len();
    const Robot arm = pumaArm(d2, a2);
    const VecX q = vec({r.angle(), r.angle(), r.angle()});
    EXPECT_LE(maxDiff(chainT(arm, q, 0, 1), pumaT01(q[0])), kTol);
    EXPECT_LE(maxDiff(chainT(arm, q, 1, 2), pumaT12(q[1], d2, a2)), kTol);
    EXPECT_LE(maxDiff(chainT(arm, q, 2, 3), pumaT23(q[2])), kTol);
    EXPECT_LE(maxDiff(flangeFrame(arm, q), pumaT03(q[0], q[1], q[2], d2, a2)), kTol);
  }
}

TEST(ClosedForms, ScaraArm) {  // (1.146)–(1.149)
  Rng r;
  for (int k = 0; k < kDraws; ++k) {
    const double a2 = r.len(), a3 = r.len();
    const Robot arm = scaraArm(a2, a3);
    const VecX q = vec({r.signedLen(), r.angle(), r.angle()});
    EXPECT_LE(maxDiff(chainT(arm, q, 0, 1), transZ(q[0])), kTol);
    EXPECT_LE(maxDiff(flangeFrame(arm, q), scaraT03(q[0], q[1], q[2], a2, a3)), kTol);
  }
}

TEST(ClosedForms, EulerWrist) {  // (1.150)–(1.153), fix #14
  Rng r;
  const Robot w = eulerWrist();
  for (int k = 0; k < kDraws; ++k) {
    const VecX q = vec({r.angle(), r.angle(), r.angle()});
    EXPECT_LE(maxDiff(chainT(w, q, 0, 1), eulerT34(q[0])), kTol);
    EXPECT_LE(maxDiff(chainT(w, q, 1, 2), eulerT45(q[1])), kTol);
    EXPECT_LE(maxDiff(chainT(w, q, 2, 3), rotZ4(q[2])), kTol);
    EXPECT_LE(maxDiff(flangeFrame(w, q), eulerT36(q[0], q[1], q[2])), kTol);
    // Euler(θ4,θ5,θ6) = Rz Ry Rz   (1.65)
    EXPECT_LE((eulerMatrix(q[0], q[1], q[2]) - rotZ(q[0]) * rotY(q[1]) * rotZ(q[2])).cwiseAbs().maxCoeff(), kTol);
  }
  // Fix #14: element (3,1) is −S5C6, not S5C6 (θ5 = θ6 = 0.5 makes the two differ).
  EXPECT_NEAR(flangeFrame(w, vec({0.0, 0.5, 0.5})).R(2, 0), -std::sin(0.5) * std::cos(0.5), 1e-15);
}

TEST(ClosedForms, RpyWrist) {  // (1.154)–(1.157)
  Rng r;
  const Robot w = rpyWrist();
  for (int k = 0; k < kDraws; ++k) {
    const VecX q = vec({r.angle(), r.angle(), r.angle()});
    EXPECT_LE(maxDiff(chainT(w, q, 2, 3), rotX4(q[2])), kTol);
    EXPECT_LE(maxDiff(flangeFrame(w, q), rpyT36(q[0], q[1], q[2])), kTol);
    EXPECT_LE((rpyT36(q[0], q[1], q[2]).R - rotZ(q[0]) * rotY(q[1]) * rotX(q[2])).cwiseAbs().maxCoeff(), kTol);
  }
}

TEST(ClosedForms, ElbowWrist) {  // (1.158)–(1.161)
  Rng r;
  for (int k = 0; k < kDraws; ++k) {
    const double a4 = r.len();
    const Robot w = elbowWrist(a4);
    const VecX q = vec({r.angle(), r.angle(), r.angle()});
    EXPECT_LE(maxDiff(chainT(w, q, 0, 1), elbowT34(q[0], a4)), kTol);
    EXPECT_LE(maxDiff(chainT(w, q, 1, 2), eulerT45(q[1])), kTol);
    EXPECT_LE(maxDiff(chainT(w, q, 2, 3), rotZ4(q[2])), kTol);
    EXPECT_LE(maxDiff(flangeFrame(w, q), elbowT36(q[0], q[1], q[2], a4)), kTol);
  }
}

TEST(ClosedForms, PumaWrist) {  // (1.162)–(1.163), with d6
  Rng r;
  for (int k = 0; k < kDraws; ++k) {
    const double d4 = r.len(), d6 = r.len();
    const Robot w = pumaWrist(d4, d6);
    const VecX q = vec({r.angle(), r.angle(), r.angle()});
    EXPECT_LE(maxDiff(chainT(w, q, 0, 1), pumaT34(q[0], d4)), kTol);
    EXPECT_LE(maxDiff(flangeFrame(w, q), pumaT36(q[0], q[1], q[2], d4, d6)), kTol);
    EXPECT_LE(maxDiff(flangeFrame(pumaWrist(d4), q), pumaT36(q[0], q[1], q[2], d4)), kTol);
  }
}

TEST(ClosedForms, PumaComplete) {  // (1.164)–(1.169)
  Rng r;
  for (int k = 0; k < kDraws; ++k) {
    const double d2 = r.len(), a2 = r.len(), d4 = r.len(), d6 = r.len(), dE = r.len();
    Robot puma = pumaBook(d2, a2, d4, d6);
    const VecX q = vec({r.angle(), r.angle(), r.angle(), r.angle(), r.angle(), r.angle()});
    EXPECT_LE(maxDiff(flangeFrame(puma, q), pumaT06(q, d2, a2, d4, d6)), kTol);
    // T_{0,6} = T_{0,3} T_{3,6}   (1.164)
    EXPECT_LE(maxDiff(flangeFrame(puma, q),
                      pumaT03(q[0], q[1], q[2], d2, a2) * pumaT36(q[3], q[4], q[5], d4, d6)),
              kTol);
    // T_{0,E} with the gripper T_{6,E} = Trans(z, d_E)   (1.168)–(1.169)
    Robot tcp = pumaBook(d2, a2, d4);
    tcp.tool = transZ(dE);
    EXPECT_LE(maxDiff(forwardKinematics(tcp, q), pumaT0E(q, d2, a2, d4, dE)), kTol);
  }
}

TEST(ClosedForms, StanfordEulerComplete) {  // (2.62)–(2.73)
  Rng r;
  for (int k = 0; k < kDraws; ++k) {
    const double d2 = r.len();
    const Robot s = stanford(d2);
    const VecX q = vec({r.angle(), r.angle(), r.signedLen(), r.angle(), r.angle(), r.angle()});
    EXPECT_LE(maxDiff(chainT(s, q, 4, 6), stanfordT46(q[4], q[5])), kTol);
    EXPECT_LE(maxDiff(chainT(s, q, 3, 6), eulerT36(q[3], q[4], q[5])), kTol);
    EXPECT_LE(maxDiff(chainT(s, q, 2, 6), Frame(eulerMatrix(q[3], q[4], q[5]), Vec3(0, 0, q[2]))), kTol);  // (2.65)
    EXPECT_LE(maxDiff(chainT(s, q, 1, 6), stanfordT16(q, d2)), kTol);
    EXPECT_LE(maxDiff(flangeFrame(s, q), stanfordT06(q, d2)), kTol);
  }
}

TEST(ClosedForms, ElbowManipulatorPieces) {  // (1.185), (1.192), (1.193), (1.213)
  Rng r;
  for (int k = 0; k < kDraws; ++k) {
    const double a2 = r.len(), a3 = r.len(), a4 = r.len();
    const Robot e = elbow(a2, a3, a4);
    const VecX q = vec({r.angle(), r.angle(), r.angle(), r.angle(), r.angle(), r.angle()});
    EXPECT_LE(maxDiff(chainT(e, q, 1, 3), elbowT13(q[1], q[2], a2, a3)), kTol);
    EXPECT_LE(maxDiff(chainT(e, q, 0, 4), elbowT04(q, a2, a3, a4)), kTol);
    EXPECT_LE(maxDiff(chainT(e, q, 0, 4).inverse(), elbowT04inv(q, a2, a3, a4)), kTol);
    EXPECT_LE((chainT(e, q, 0, 5).R.transpose() - elbowA05inv(q)).cwiseAbs().maxCoeff(), kTol);
    // T_{0,6} = T_{0,3} T_{3,6}   (1.164) with the Elbow wrist (1.161)
    EXPECT_LE(maxDiff(flangeFrame(e, q),
                      elbowT03(q[0], q[1], q[2], a2, a3) * elbowT36(q[3], q[4], q[5], a4)),
              kTol);
  }
}

// §15.3 exact reference cases
TEST(ClosedForms, ExactCases) {
  const double d2 = 0.15, a2 = 0.5, a3 = 0.4, a4 = 0.1, d4 = 0.433;
  // Stanford, q1 = q2 = 0: T_{0,3} = [[I, (0, d2, d3)]]
  EXPECT_LE(maxDiff(flangeFrame(stanfordArm(d2), vec({0, 0, 0.7})), Frame::Trans(Vec3(0, d2, 0.7))), 1e-15);
  // Elbow arm, q = 0
  EXPECT_LE(maxDiff(flangeFrame(elbowArm(a2, a3), vec({0, 0, 0})),
                    M(1, 0, 0, a2 + a3, 0, 0, -1, 0, 0, 1, 0, 0)),
            1e-15);
  // IBM: Trans(a1, d2, d3) for all q
  EXPECT_LE(maxDiff(flangeFrame(ibmArm(), vec({0.3, -0.2, 0.9})), Frame::Trans(Vec3(0.3, -0.2, 0.9))), 1e-15);
  // Fanuc, θ2 = 0
  EXPECT_LE(maxDiff(flangeFrame(fanucArm(a2), vec({0.25, 0, 0.6})), M(1, 0, 0, a2, 0, 0, 1, 0.6, 0, -1, 0, 0.25)),
            1e-15);
  // SCARA, θ2 = θ3 = 0: Trans(a2 + a3, 0, d1)
  EXPECT_LE(maxDiff(flangeFrame(scaraArm(a2, a3), vec({0.2, 0, 0})), Frame::Trans(Vec3(a2 + a3, 0, 0.2))), 1e-15);
  // Puma, q = 0: [[I, (a2, d2, d4)]]
  EXPECT_LE(maxDiff(flangeFrame(pumaBook(d2, a2, d4), VecX(VecX::Zero(6))), Frame::Trans(Vec3(a2, d2, d4))), 1e-15);
  // Euler / RPY wrists at q = 0: I; Elbow wrist: Trans(a4, 0, 0)
  EXPECT_LE(maxDiff(flangeFrame(eulerWrist(), VecX(VecX::Zero(3))), Frame()), 1e-15);
  EXPECT_LE(maxDiff(flangeFrame(rpyWrist(), VecX(VecX::Zero(3))), Frame()), 1e-15);
  EXPECT_LE(maxDiff(flangeFrame(elbowWrist(a4), VecX(VecX::Zero(3))), Frame::Trans(Vec3(a4, 0, 0))), 1e-15);
}

}  // namespace
}  // namespace trajkit

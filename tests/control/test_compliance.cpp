// Compliance, compliance centre, virtual compliance and the generalised centroid (spec/40 §3.2–§3.3):
// T-18 (Example 6.1, the corrected SCARA) and T-19 (the compliance algebra).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "trajkit/control/compliance.hpp"
#include "trajkit/core/rotation.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/jacobian.hpp"

namespace trajkit::control {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Fig. 6.11 corrected: α3 = 180° (spec/40 §3.3); joint variables ϑ1, ϑ2, ϑ3, d4.
Robot scara() {
  Robot r;
  r.name = "scara_example_6_1";
  auto joint = [](double d, double a, double alpha, JointVariable v) {
    DHJoint j;
    j.d = d;
    j.a = a;
    j.alpha = alpha;
    j.variable = v;
    return j;
  };
  r.joints = {joint(0.3, 0.4, 0, JointVariable::Theta), joint(0, 0.25, 0, JointVariable::Theta),
              joint(0, 0, M_PI, JointVariable::Theta), joint(0, 0, 0, JointVariable::D)};
  r.links.resize(4);
  r.actuators.resize(4);
  return r;
}

const VecX kScaraStiffness = (VecX(4) << 600, 1000, 200, 5e4).finished();

Mat6X scaraJacobian(double theta1, double theta2) {
  return jacobian(scara(), VecX((VecX(4) << theta1, theta2, 0, 0.1).finished()), JacobianFrame::Reference);
}

TEST(Compliance, T18ScaraJacobianAndPosition) {
  const Robot robot = scara();
  const VecX q = (VecX(4) << 30 * kDeg, 60 * kDeg, 0, 0.1).finished();
  KinematicsData data(robot);
  const Frame T04 = computeLinkFrames(robot, data, q);
  EXPECT_NEAR(T04.p[0], 0.3464102, 1e-7);
  EXPECT_NEAR(T04.p[1], 0.45, 1e-12);
  EXPECT_NEAR(T04.p[2], 0.2, 1e-12);
  Mat6X expected(6, 4);  // (6.47), columns of Table 6.2
  expected.col(0) << -0.45, 0.3464101615137755, 0, 0, 0, 1;
  expected.col(1) << -0.25, 0, 0, 0, 0, 1;
  expected.col(2) << 0, 0, 0, 0, 0, 1;
  expected.col(3) << 0, 0, -1, 0, 0, 0;
  EXPECT_LT((scaraJacobian(30 * kDeg, 60 * kDeg) - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Compliance, T18ScaraComplianceCentre) {
  const double t1 = 30 * kDeg, t2 = 60 * kDeg;
  const Mat6 C = complianceMatrix(scaraJacobian(t1, t2), kScaraStiffness);
  const Mat3 C11 = C.topLeftCorner<3, 3>(), C12 = C.topRightCorner<3, 3>(), C22 = C.bottomRightCorner<3, 3>();
  // The closed forms (6.49b), with the corrected sign of B.
  const double k1 = 1 / 600.0, k2 = 1 / 1000.0, a1 = 0.4, a2 = 0.25;
  const double s1 = std::sin(t1), c1 = std::cos(t1), s12 = std::sin(t1 + t2), c12 = std::cos(t1 + t2);
  const double A = k1 * std::pow(a2 * s12 + a1 * s1, 2) + k2 * std::pow(a2 * s12, 2);
  const double B = -k1 * (a2 * s12 + a1 * s1) * (a2 * c12 + a1 * c1) - k2 * a2 * a2 * s12 * c12;
  const double Cc = k1 * std::pow(a2 * c12 + a1 * c1, 2) + k2 * std::pow(a2 * c12, 2);
  EXPECT_NEAR(C11(0, 0), A, 1e-18);
  EXPECT_NEAR(C11(0, 1), B, 1e-18);
  EXPECT_NEAR(C11(1, 1), Cc, 1e-18);
  // T-18's numbers.
  EXPECT_NEAR(A, 4.0e-4, 1e-12);
  EXPECT_NEAR(B, -2.598076e-4, 1e-10);
  EXPECT_NEAR(Cc, 2.0e-4, 1e-12);
  EXPECT_NEAR(C11(2, 2), 2.0e-5, 1e-15);
  EXPECT_NEAR(C12(0, 2), -1.0e-3, 1e-12);
  EXPECT_NEAR(C12(1, 2), 5.773503e-4, 1e-10);
  EXPECT_NEAR(C12(2, 2), 0, 1e-18);
  EXPECT_NEAR(C22(2, 2), 7.666667e-3, 1e-9);

  const std::optional<Vec3> rc = complianceCentre(C);
  ASSERT_TRUE(rc.has_value());
  // (6.29): −b/c = −(0.3464102/600)/(23/3000) = −0.07530656; T-18 prints −0.0753074, a slip in
  // its 6th digit (its C11 − [r_c×]C22[r_c×]ᵀ below holds with the exact value).
  EXPECT_NEAR((*rc)[0], -0.3464101615137755 / 600 / (23.0 / 3000), 1e-15);
  EXPECT_NEAR((*rc)[1], -0.1304348, 1e-7);  //          a/c
  EXPECT_NEAR((*rc)[2], 0, 1e-15);          // free: the minimum-norm choice
  EXPECT_LT((C12 - skew(*rc) * C22).norm(), 1e-17);
  // C_r from J_r (6.19) is block-diagonal at r_c.
  const Mat6X Jr = shiftJacobian(scaraJacobian(t1, t2), *rc);
  const Mat6 Crc = Jr * kScaraStiffness.cwiseInverse().asDiagonal() * Jr.transpose();
  EXPECT_LE(Crc.block(0, 3, 3, 3).cwiseAbs().maxCoeff(), 1e-15);
  const Mat3 C11c = C11 - skew(*rc) * C22 * skew(*rc).transpose();
  Mat3 expected;
  expected << 2.695652e-4, -1.845011e-4, 0, -1.845011e-4, 1.565217e-4, 0, 0, 0, 2.0e-5;
  EXPECT_LT((C11c - expected).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((Crc.topLeftCorner<3, 3>() - C11c).cwiseAbs().maxCoeff(), 1e-17);
  const ExtremalDirections d = extremalDirections(C, *rc);
  EXPECT_NEAR(d.eigenvalues[0], 2.0e-5, 1e-11);
  EXPECT_NEAR(d.eigenvalues[1], 2.007884e-5, 1e-11);
  EXPECT_NEAR(d.eigenvalues[2], 4.060081e-4, 1e-10);
  EXPECT_NEAR((C11c * d.nMax() - d.lambdaMax() * d.nMax()).norm(), 0, 1e-18);
}

TEST(Compliance, T18FoldedScaraIsDecoupledAtTheTcp) {
  // ϑ2 = 180° with a1/a2 = 1.6 = 1 + k1/k2: C12 = 0 at the TCP   (6.50)–(6.52)
  const Mat6 C = complianceMatrix(scaraJacobian(30 * kDeg, 180 * kDeg), kScaraStiffness);
  EXPECT_LT(C.block(0, 3, 3, 3).cwiseAbs().maxCoeff(), 1e-18);
  const Mat6 bent = complianceMatrix(scaraJacobian(30 * kDeg, 170 * kDeg), kScaraStiffness);
  EXPECT_GT(bent.block(0, 3, 3, 3).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(Compliance, T18OnlyAlpha180ReproducesT03) {
  // (6.45): the rotation of T_{0,3} is [[C123, S123, 0], [S123, −C123, 0], [0, 0, −1]].
  const Robot robot = scara();
  const double t1 = 0.3, t2 = -0.4, t3 = 0.9;
  KinematicsData data(robot);
  computeLinkFrames(robot, data, VecX((VecX(4) << t1, t2, t3, 0.05).finished()));
  const double c = std::cos(t1 + t2 + t3), s = std::sin(t1 + t2 + t3);
  Mat3 expected;
  expected << c, s, 0, s, -c, 0, 0, 0, -1;
  EXPECT_LT((data.oMi[3].R - expected).cwiseAbs().maxCoeff(), 1e-15);
  Robot printed = robot;
  printed.joints[2].alpha = 0;  // the printed table's α3 = 0
  KinematicsData data0(printed);
  computeLinkFrames(printed, data0, VecX((VecX(4) << t1, t2, t3, 0.05).finished()));
  EXPECT_GT((data0.oMi[3].R - expected).cwiseAbs().maxCoeff(), 0.5);
}

struct RandomCompliance : ::testing::Test {
  std::mt19937 rng{20261221};
  std::uniform_real_distribution<double> u{-1, 1};
  Mat6X randomJacobian(int n) {
    Mat6X J(6, n);
    for (Eigen::Index i = 0; i < J.size(); ++i) J.data()[i] = u(rng);
    return J;
  }
  VecX randomStiffness(int n) {
    VecX k(n);
    for (int i = 0; i < n; ++i) k[i] = 100 + 900 * (u(rng) + 1);
    return k;
  }
  Vec3 randomVector() { return Vec3(u(rng), u(rng), u(rng)); }
};

TEST_F(RandomCompliance, T19ShiftedComplianceEqualsTheShiftedJacobians) {
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 4 + trial % 4;
    const Mat6X J = randomJacobian(n);
    const VecX k = randomStiffness(n);
    const Vec3 r = randomVector();
    const Mat6X Jr = shiftJacobian(J, r);
    const Mat6 direct = Jr * k.cwiseInverse().asDiagonal() * Jr.transpose();
    EXPECT_LT((shiftPoint(complianceMatrix(J, k), r) - direct).cwiseAbs().maxCoeff(), 1e-14);  // (6.22)
  }
}

TEST_F(RandomCompliance, T19StiffnessIsTheInverseOfComplianceForSquareJacobians) {
  for (int trial = 0; trial < 50; ++trial) {
    const Mat6X J = randomJacobian(6);
    const VecX k = randomStiffness(6);
    const Mat6 KC = stiffnessMatrix(J, k) * complianceMatrix(J, k);  // (6.10)·(6.11)
    EXPECT_LT((KC - Mat6::Identity()).cwiseAbs().maxCoeff(), 1e-8 * J.jacobiSvd().singularValues()[0] /
                                                                   J.jacobiSvd().singularValues()[5]);
  }
  EXPECT_THROW(stiffnessMatrix(randomJacobian(4), randomStiffness(4)), Error);
}

TEST_F(RandomCompliance, T19VirtualComplianceClosedFormAndGradient) {
  for (int trial = 0; trial < 50; ++trial) {
    const Mat6X J = randomJacobian(6);
    const Mat6 C = complianceMatrix(J, randomStiffness(6));
    const Vec3 r = randomVector(), n = randomVector().normalized();
    const Mat3 C11 = C.topLeftCorner<3, 3>(), C12 = C.topRightCorner<3, 3>(), C22 = C.bottomRightCorner<3, 3>();
    const Mat3 N = skew(n);
    // the corrected (6.33): + 2[n×]C12ᵀn
    const double closed = n.dot(C11 * n) + (2.0 * N * C12.transpose() * n + N.transpose() * C22 * N * r).dot(r);
    const double cr = virtualCompliance(C, r, n);
    EXPECT_NEAR(closed, cr, 1e-15 + 1e-12 * std::abs(cr));
    const Vec3 g = virtualComplianceGradient(C, r, n);
    for (int i = 0; i < 3; ++i) {
      const double h = 1e-6;
      Vec3 rp = r, rm = r;
      rp[i] += h;
      rm[i] -= h;
      const double fd = (virtualCompliance(C, rp, n) - virtualCompliance(C, rm, n)) / (2 * h);
      EXPECT_NEAR(g[i], fd, 1e-8 * (1 + std::abs(fd)));  // exact for a quadratic up to rounding
    }
    // and (6.34c) ⇔ (6.35)
    EXPECT_LT((g - 2.0 * N * (C12.transpose() - C22 * skew(r).transpose()) * n).norm(), 1e-14 * (1 + g.norm()));
  }
}

TEST_F(RandomCompliance, T19PlanarComplianceCentreIsStationaryForEveryDirection) {
  for (int trial = 0; trial < 20; ++trial) {
    Mat6X J = randomJacobian(3);  // planar motion: no v_z, ω only about z (6.25)–(6.28)
    J.row(2).setZero();
    J.row(3).setZero();
    J.row(4).setZero();
    const Mat6 C = complianceMatrix(J, randomStiffness(3));
    const std::optional<Vec3> rc = complianceCentre(C);
    ASSERT_TRUE(rc.has_value());
    EXPECT_NEAR((*rc)[0], -C(1, 5) / C(5, 5), 1e-12);  // (6.29): r_x = −b/c
    EXPECT_NEAR((*rc)[1], C(0, 5) / C(5, 5), 1e-12);   //          r_y = a/c
    for (int k = 0; k < 10; ++k) {
      const Vec3 n = randomVector().normalized();
      EXPECT_LT(virtualComplianceGradient(C, *rc, n).norm(), 1e-12 * C.norm());  // (6.35)
      // the eigenvalues at r_c are those of C11 − [r_c×]C22[r_c×]ᵀ
    }
    const Mat3 C11c = C.topLeftCorner<3, 3>() - skew(*rc) * C.bottomRightCorner<3, 3>() * skew(*rc).transpose();
    const Vec3 expected = Eigen::SelfAdjointEigenSolver<Mat3>(C11c).eigenvalues();
    EXPECT_LT((extremalDirections(C, *rc).eigenvalues - expected).norm(), 1e-14 * C.norm());
  }
}

TEST_F(RandomCompliance, T19A6DofArmHasNoComplianceCentreInGeneral) {
  const Mat6 C = complianceMatrix(randomJacobian(6), randomStiffness(6));
  EXPECT_FALSE(complianceCentre(C).has_value());  // [r_c×] = C12 C22⁻¹ is not skew (6.24)
}

TEST_F(RandomCompliance, GeneralisedCentroidDecouplesTranslationAndRotation) {
  // Planar SCARA-like Jacobian and a random SPD inertia: at the centroid a force gives no
  // angular acceleration, computed independently as ω̇ = J2 H⁻¹ J_rcᵀ [f; 0] (h1 = h2 = 0).
  for (int trial = 0; trial < 20; ++trial) {
    Mat6X J = randomJacobian(3);
    J.row(2).setZero();
    J.row(3).setZero();
    J.row(4).setZero();
    MatX L = MatX::Random(3, 3);
    const MatX H = L * L.transpose() + 0.5 * MatX::Identity(3, 3);
    const std::optional<Vec3> rc = generalizedCentroid(J, H);
    ASSERT_TRUE(rc.has_value());
    const Mat6X Jrc = shiftJacobian(J, *rc);
    Vec6 wrench;
    wrench << u(rng), u(rng), 0, 0, 0, 0;
    const VecX qdd = H.llt().solve(Jrc.transpose() * wrench);
    EXPECT_LT((J.bottomRows<3>() * qdd).norm(), 1e-12 * (1 + qdd.norm()));
    const Vec3 p = randomVector();  // elsewhere the same force turns the body
    const VecX qdd2 = H.llt().solve(shiftJacobian(J, *rc + p).transpose() * wrench);
    EXPECT_GT((J.bottomRows<3>() * qdd2).norm(), 1e-6);
  }
  EXPECT_THROW(inverseInertia(randomJacobian(3), -MatX::Identity(3, 3)), Error);
}

}  // namespace
}  // namespace trajkit::control

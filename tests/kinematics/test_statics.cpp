// Statics (spec/10 §12, §15.2 item 26, §15.3) and manipulability / singularity measures.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "kin_test_robots.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/kinematics/manipulability.hpp"
#include "trajkit/kinematics/statics.hpp"

namespace trajkit {
namespace {

using namespace kintest;

Vec6 randomVec6(std::mt19937& rng) { return Vec6(randomVec(6, rng)); }

Frame randomFrame(std::mt19937& rng) {
  const Vec3 axis = Vec3(randomVec(3, rng)).normalized();
  return Frame(rotAxis(axis, 2.5 * randomVec(1, rng)[0]), Vec3(randomVec(3, rng)));
}

TEST(Statics, PowerBalanceInBothFrames) {  // τ·q̇ = F·(J q̇), τ = Jᵀ F (2.176)
  std::mt19937 rng(21);
  for (const Robot& r : testRobots()) {
    const VecX q = randomQ(r, rng), qd = randomVec(r.dof(), rng);
    const Vec6 F0 = randomVec6(rng);
    const Mat6X J0 = jacobian(r, q, JacobianFrame::Reference), Jm = jacobian(r, q, JacobianFrame::Flange);
    const VecX tau = jointTorquesFromWrench(J0, F0);
    EXPECT_NEAR(tau.dot(qd), F0.dot(J0 * qd), 1e-12) << r.name;
    // The same wrench in K_m coordinates (same point) gives the same joint torques.
    const Mat3 A = flangeFrame(r, q).R;
    Vec6 Fm;
    Fm << A.transpose() * F0.head<3>(), A.transpose() * F0.tail<3>();
    EXPECT_LT((jointTorquesFromWrench(Jm, Fm) - tau).cwiseAbs().maxCoeff(), 1e-12) << r.name;
  }
}

TEST(Statics, WrenchTransferConservesPowerAndMatchesClosedForm) {  // (2.3), (2.174)
  std::mt19937 rng(22);
  for (int trial = 0; trial < 50; ++trial) {
    const Frame T = randomFrame(rng);
    const Vec6 V1 = randomVec6(rng), F1 = randomVec6(rng);
    const Vec6 V2 = twistTransfer(T, V1), F2 = wrenchTransfer(T, F1);
    EXPECT_NEAR(F2.dot(V2), F1.dot(V1), 1e-12);
    EXPECT_LT((F2.head<3>() - T.R.transpose() * F1.head<3>()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((F2.tail<3>() - T.R.transpose() * (F1.tail<3>() + F1.head<3>().cross(T.p))).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((twistTransferMatrix(T) * V1 - V2).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((wrenchTransferMatrix(T) * F1 - F2).cwiseAbs().maxCoeff(), 1e-14);
    // (2.174) is the inverse transpose of (2.3).
    EXPECT_LT((wrenchTransferMatrix(T) * twistTransferMatrix(T).transpose() - Mat6::Identity()).cwiseAbs().maxCoeff(),
              1e-14);
  }
}

TEST(Statics, TwistTransferToTheToolEqualsTheToolJacobian) {  // (2.56)–(2.57)
  std::mt19937 rng(23);
  for (const Robot& r : testRobots()) {
    const VecX q = randomQ(r, rng), qd = randomVec(r.dof(), rng);
    const Vec6 Vm = jacobian(r, q, JacobianFrame::Flange) * qd;
    const Vec6 VE = jacobian(r, q, JacobianFrame::Tool) * qd;
    EXPECT_LT((twistTransfer(r.tool, Vm) - VE).cwiseAbs().maxCoeff(), 1e-12) << r.name;
  }
}

TEST(Statics, TwoLinkReferenceCase) {  // §15.3: F = (f_x, f_y, 0, 0, 0, 0) in K_0
  const Robot r = planar2r(1, 1);
  const double fx = 2.5, fy = -0.75;
  Vec6 F;
  F << fx, fy, 0, 0, 0, 0;
  const VecX tau = jointTorquesFromWrench(jacobian(r, vec({0, kPi / 2})), F);
  EXPECT_NEAR(tau[0], -fx + fy, 1e-15);
  EXPECT_NEAR(tau[1], -fx, 1e-15);
}

TEST(Manipulability, PlanarArmAndSingularities) {
  const double l1 = 0.7, l2 = 0.4;
  const Robot r = planar2r(l1, l2);
  for (double q2 : {0.3, 1.2, -2.0}) {
    const Mat6X J = jacobian(r, vec({0.5, q2}));
    const MatX Jxy = J.topRows<2>();  // the two position rows a planar task uses (§7.2 (a))
    EXPECT_NEAR(yoshikawaManipulability(Jxy), l1 * l2 * std::abs(std::sin(q2)), 1e-14);
    EXPECT_FALSE(isSingular(Jxy));
    EXPECT_EQ(yoshikawaManipulability(J), 0.0);  // 6 task rows, 2 joints
  }
  const MatX Jstretched = jacobian(r, vec({0.5, 0.0})).topRows<2>();
  EXPECT_TRUE(isSingular(Jstretched));
  EXPECT_EQ(jacobianRank(Jstretched), 1);
  EXPECT_TRUE(std::isinf(conditionNumber(Jstretched)) || conditionNumber(Jstretched) > 1e15);
}

TEST(Manipulability, PumaWristSingularityAndRedundantArm) {
  const Robot puma = puma560();
  VecX q = vec({0.3, -0.8, 0.5, 0.4, 0.0, -0.2});  // q5 = 0: axes 4 and 6 aligned
  EXPECT_TRUE(isSingular(jacobian(puma, q)));
  EXPECT_EQ(jacobianRank(jacobian(puma, q)), 5);
  q[4] = 0.9;
  const Mat6X J = jacobian(puma, q);
  const ManipulabilityMeasures m = manipulability(J);
  EXPECT_FALSE(m.singular);
  EXPECT_EQ(m.rank, 6);
  EXPECT_NEAR(m.yoshikawa, std::abs(Mat6(J).determinant()), 1e-14);
  EXPECT_NEAR(m.condition_number, m.sigma_max / m.sigma_min, 1e-9 * m.condition_number);
  EXPECT_EQ(smallestSingularValue(J), m.sigma_min);
  const Robot seven = sevenJoint();
  const Mat6X J7 = jacobian(seven, vec({0.1, 0.5, -0.3, 1.2, 0.4, -0.7, 0.2}));
  EXPECT_NEAR(yoshikawaManipulability(J7), std::sqrt(Mat6(J7 * J7.transpose()).determinant()), 1e-13);
}

}  // namespace
}  // namespace trajkit

// Jacobians (spec/10 §7, §15.2 items 16–19, §15.3), partial velocities and Δ (§6.2, §3.4).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "kin_test_robots.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/kinematics/partial_velocities.hpp"

// Counts heap allocations so that the "no allocation in the hot path" promise is tested.
namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  // Replaced too (std::stable_sort's buffer uses it): a sanitizer's own nothrow new must not
  // meet the free() below (AddressSanitizer: alloc-dealloc-mismatch).
  ++g_allocations;
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace trajkit {
namespace {

using namespace kintest;

Mat6X blockDiag(const Mat3& A, const Mat6X& J) {
  Mat6X out(6, J.cols());
  out.topRows<3>() = A * J.topRows<3>();
  out.bottomRows<3>() = A * J.bottomRows<3>();
  return out;
}

TEST(Jacobian, ColumnsEqualCentralDifferencesOfForwardKinematics) {  // §15.2 item 16
  std::mt19937 rng(1);
  for (const Robot& r : testRobots()) {
    for (int trial = 0; trial < 20; ++trial) {
      const VecX q = randomQ(r, rng);
      const Mat6X J = jacobian(r, q, JacobianFrame::Reference);
      const Mat6X Jfd = finiteDifferenceJacobian(r, q);
      EXPECT_LT((J - Jfd).cwiseAbs().maxCoeff(), 1e-7) << r.name << " trial " << trial;
    }
  }
}

TEST(Jacobian, FlangeJacobianIsRotatedReferenceJacobianAndPartialVelocities) {  // (2.26), (2.30), item 17
  std::mt19937 rng(2);
  for (const Robot& r : testRobots()) {
    const VecX q = randomQ(r, rng);
    const Mat6X J0 = jacobian(r, q, JacobianFrame::Reference);
    const Mat6X Jm = jacobian(r, q, JacobianFrame::Flange);
    const Frame T0m = flangeFrame(r, q);
    EXPECT_LT((J0 - blockDiag(T0m.R, Jm)).cwiseAbs().maxCoeff(), 1e-13) << r.name;
    const PartialVelocities pv = partialVelocities(r, q);
    EXPECT_LT((Jm.topRows<3>() - pv.d).cwiseAbs().maxCoeff(), 1e-13) << r.name;     // ^m d_{i−1}
    EXPECT_LT((Jm.bottomRows<3>() - pv.t).cwiseAbs().maxCoeff(), 1e-13) << r.name;  // ^m t_{i−1}
  }
}

TEST(Jacobian, TcpJacobiansEqualFiniteDifferencesOfBaseToToolFrame) {  // (2.56), twist shift
  std::mt19937 rng(3);
  for (const Robot& r : testRobots()) {
    const VecX q = randomQ(r, rng);
    const Frame T = forwardKinematics(r, q);
    Mat6X Jfd(6, r.dof());
    const double h = 1e-6;
    for (int i = 0; i < r.dof(); ++i) {
      VecX qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Frame Tp = forwardKinematics(r, qp), Tm = forwardKinematics(r, qm);
      Jfd.col(i) << (Tp.p - Tm.p) / (2 * h), vex(Mat3((Tp.R - Tm.R) / (2 * h) * T.R.transpose()));
    }
    const Mat6X JB = jacobian(r, q, JacobianFrame::World);
    const Mat6X JE = jacobian(r, q, JacobianFrame::Tool);
    EXPECT_LT((JB - Jfd).cwiseAbs().maxCoeff(), 1e-7) << r.name;
    EXPECT_LT((JB - blockDiag(T.R, JE)).cwiseAbs().maxCoeff(), 1e-13) << r.name;
  }
}

TEST(Jacobian, TwoLinkReferenceCase) {  // §15.3: l1 = l2 = 1, q = (0, π/2)
  const Robot r = planar2r(1, 1);
  const Mat6X J = jacobian(r, vec({0, kPi / 2}), JacobianFrame::Reference);
  Mat6X expected(6, 2);
  expected << -1, -1, 1, 0, 0, 0, 0, 0, 0, 0, 1, 1;
  EXPECT_LT((J - expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Jacobian, CartesianArmWithEulerWristMatchesClosedForm) {  // (2.91), (2.93), item 19
  const double h = kPi / 2;
  const Robot r = chain("ibm+euler", {row(0, 0, 0, -h, JointVariable::A), row(0, 0, 0, h, JointVariable::D),
                                      row(0, 0, 0, 0, JointVariable::D), row(0, 0, 0, -h), row(0, 0, 0, h), row(0, 0, 0, 0)});
  std::mt19937 rng(4);
  const VecX q = randomQ(r, rng);
  const double S4 = std::sin(q[3]), C4 = std::cos(q[3]), S5 = std::sin(q[4]), C5 = std::cos(q[4]);
  const double S6 = std::sin(q[5]), C6 = std::cos(q[5]);
  Mat6X J0(6, 6);
  J0 << 1, 0, 0, 0, 0, 0,  //
      0, 1, 0, 0, 0, 0,    //
      0, 0, 1, 0, 0, 0,    //
      0, 0, 0, 0, -S4, C4 * S5, 0, 0, 0, 0, C4, S4 * S5, 0, 0, 0, 1, 0, C5;
  EXPECT_LT((jacobian(r, q, JacobianFrame::Reference) - J0).cwiseAbs().maxCoeff(), 1e-14);
  Mat6X J6(6, 6);
  J6 << C4 * C5 * C6 - S4 * S6, S4 * C5 * C6 + C4 * S6, -S5 * C6, 0, 0, 0,  //
      -C4 * C5 * S6 - S4 * C6, -S4 * C5 * S6 + C4 * C6, S5 * S6, 0, 0, 0,    //
      C4 * S5, S4 * S5, C5, 0, 0, 0,                                         //
      0, 0, 0, -S5 * C6, S6, 0, 0, 0, 0, S5 * S6, C6, 0, 0, 0, 0, C5, 0, 1;
  EXPECT_LT((jacobian(r, q, JacobianFrame::Flange) - J6).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Jacobian, StanfordPartialVelocitiesMatchClosedForm) {  // (2.74)–(2.80), item 19
  const Robot r = stanfordEuler();
  std::mt19937 rng(5);
  const VecX q = randomQ(r, rng);
  const double d2 = r.joints[1].d, d3 = r.joints[2].d + q[2];
  const double S2 = std::sin(q[1]), C2 = std::cos(q[1]), S4 = std::sin(q[3]), C4 = std::cos(q[3]);
  const double S5 = std::sin(q[4]), C5 = std::cos(q[4]), S6 = std::sin(q[5]), C6 = std::cos(q[5]);
  Mat6X J(6, 6);
  J.col(5) << 0, 0, 0, 0, 0, 1;
  J.col(4) << 0, 0, 0, S6, C6, 0;
  J.col(3) << 0, 0, 0, -S5 * C6, S5 * S6, C5;
  J.col(2) << -S5 * C6, S5 * S6, C5, 0, 0, 0;
  J.col(1) << d3 * (C4 * C5 * C6 - S4 * S6), -d3 * (C4 * C5 * S6 + S4 * C6), d3 * C4 * S5, S4 * C5 * C6 + C4 * S6,
      -S4 * C5 * S6 + C4 * C6, S4 * S5;
  J.col(0) << -d2 * (C2 * (C4 * C5 * C6 - S4 * S6) - S2 * S5 * C6) + d3 * S2 * (S4 * C5 * C6 + C4 * S6),
      -d2 * (-C2 * (C4 * C5 * S6 + S4 * C6) + S2 * S5 * S6) + d3 * S2 * (-S4 * C5 * S6 + C4 * C6),
      -d2 * (C2 * C4 * S5 + S2 * C5) + d3 * S2 * S4 * S5, -S2 * (C4 * C5 * C6 - S4 * S6) - C2 * S5 * C6,
      S2 * (C4 * C5 * S6 + S4 * C6) + C2 * S5 * S6, -S2 * C4 * S5 + C2 * C5;
  const Mat6X Jm = jacobian(r, q, JacobianFrame::Flange);
  EXPECT_LT((Jm - J).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_EQ((Jm.topRightCorner<3, 3>().cwiseAbs().maxCoeff()), 0.0);  // spherical wrist: upper-right block 0
}

TEST(DifferentialOperator, DerivativesOfTheChainAreDeltaProducts) {  // (2.20)–(2.23), §3.4, item 18
  std::mt19937 rng(6);
  const double h = 1e-6;
  for (const Robot& r : testRobots()) {
    const VecX q = randomQ(r, rng);
    const Frame T0m = flangeFrame(r, q);
    for (int i = 1; i <= r.dof(); ++i) {
      const DHJoint& j = r.joints[i - 1];
      // Analytic ∂T_{i−1,i}/∂q_i against central differences, and = Δ_{i−1} T_{i−1,i}.
      const Mat4 Tfd = (dhTransform(j, q[i - 1] + h).matrix() - dhTransform(j, q[i - 1] - h).matrix()) / (2 * h);
      const Mat4 dT = dhTransformDerivative(j, q[i - 1]);
      EXPECT_LT((dT - Tfd).cwiseAbs().maxCoeff(), 1e-8) << r.name << " joint " << i;
      const Mat4 Delta = differentialOperator(r, q, i);
      EXPECT_LT((Delta * dhTransform(j, q[i - 1]).matrix() - dT).cwiseAbs().maxCoeff(), 1e-14) << r.name;
      // T_{0,m}⁻¹ ∂T_{0,m}/∂q_i = ^mΔ_{i−1} = [[ [^m t×], ^m d ], [0, 0]].
      VecX qp = q, qm = q;
      qp[i - 1] += h;
      qm[i - 1] -= h;
      const Mat4 dT0m = (flangeFrame(r, qp).matrix() - flangeFrame(r, qm).matrix()) / (2 * h);
      const Mat4 mDelta = flangeDifferentialOperator(r, q, i);
      EXPECT_LT((T0m.matrix() * mDelta - dT0m).cwiseAbs().maxCoeff(), 1e-7) << r.name << " joint " << i;
      const Mat6X Jm = jacobian(r, q, JacobianFrame::Flange);
      EXPECT_LT((mDelta.topLeftCorner<3, 3>() - skew(Vec3(Jm.col(i - 1).tail<3>()))).cwiseAbs().maxCoeff(), 1e-13);
      EXPECT_LT((mDelta.topRightCorner<3, 1>() - Jm.col(i - 1).head<3>()).cwiseAbs().maxCoeff(), 1e-13);
    }
  }
}

TEST(Jacobian, WorkspaceFunctionsAllocateNothingAndFollowRobotChanges) {
  Robot r = ibmRpy();
  KinematicsData data(r);
  Mat6X J(6, r.dof());
  std::mt19937 rng(8);
  const VecX q = randomQ(r, rng);
  computeJacobian(r, data, q, JacobianFrame::Tool, J);  // warm-up
  const long before = g_allocations.load();
  for (JacobianFrame f : {JacobianFrame::Reference, JacobianFrame::Flange, JacobianFrame::World, JacobianFrame::Tool}) {
    computeJacobian(r, data, q, f, J);
    computeJacobian(r, data, q, f);
  }
  const Frame T = computeForwardKinematics(r, data, q);
  EXPECT_EQ(g_allocations.load(), before);
  EXPECT_LT((T.matrix() - forwardKinematics(r, q).matrix()).cwiseAbs().maxCoeff(), 1e-15);
  // Changing a DH constant after the data was built must not give a stale result.
  r.joints[3].alpha += 0.3;
  r.joints[5].theta -= 0.2;
  computeJacobian(r, data, q, JacobianFrame::Reference, J);
  EXPECT_LT((J - jacobian(r, q, JacobianFrame::Reference)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((J - finiteDifferenceJacobian(r, q)).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(Jacobian, RejectsAJointVectorOfTheWrongLength) {
  const Robot r = puma560();
  try {
    jacobian(r, VecX(VecX::Zero(5)));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
  }
  EXPECT_THROW(partialVelocities(r, VecX(VecX::Zero(6)), 7), Error);
  EXPECT_THROW(differentialOperator(r, VecX(VecX::Zero(6)), 0), Error);
}

}  // namespace
}  // namespace trajkit

// Forward geometry (spec/10 §4, §15.2 items 9–11, §15.3, §15.4): forward.hpp and the fast
// workspace path computeLinkFrames / computeForwardKinematics of jacobian.hpp.
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include "kin_test_robots.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/jacobian.hpp"

namespace trajkit {
namespace {

using namespace kintest;

double maxAbs(const Mat4& a, const Mat4& b) { return (a - b).cwiseAbs().maxCoeff(); }

Robot bookPuma(double d2, double a2, double d4, double d6) {
  const double h = kPi / 2;
  return chain("puma_book", {row(0, 0, 0, -h), row(0, d2, a2, 0), row(0, 0, 0, h), row(0, d4, 0, -h),
                             row(0, 0, 0, h), row(0, d6, 0, 0)});
}

TEST(Forward, BookPumaEqualsClosedForm) {  // (1.167), item 11
  const double d2 = 0.149, a2 = 0.432, d4 = 0.433;
  const Robot r = bookPuma(d2, a2, d4, 0);
  std::mt19937 rng(41);
  for (int trial = 0; trial < 20; ++trial) {
    const VecX q = randomQ(r, rng);
    const double C1 = std::cos(q[0]), S1 = std::sin(q[0]), C2 = std::cos(q[1]), S2 = std::sin(q[1]);
    const double C23 = std::cos(q[1] + q[2]), S23 = std::sin(q[1] + q[2]), C4 = std::cos(q[3]), S4 = std::sin(q[3]);
    const double C5 = std::cos(q[4]), S5 = std::sin(q[4]), C6 = std::cos(q[5]), S6 = std::sin(q[5]);
    Mat4 T = Mat4::Identity();
    T.col(0).head<3>() << C1 * C23 * (C4 * C5 * C6 - S4 * S6) - S1 * (S4 * C5 * C6 + C4 * S6) - C1 * S23 * S5 * C6,
        S1 * C23 * (C4 * C5 * C6 - S4 * S6) + C1 * (S4 * C5 * C6 + C4 * S6) - S1 * S23 * S5 * C6,
        -S23 * (C4 * C5 * C6 - S4 * S6) - C23 * S5 * C6;
    T.col(1).head<3>() << -C1 * C23 * (C4 * C5 * S6 + S4 * C6) - S1 * (-S4 * C5 * S6 + C4 * C6) + C1 * S23 * S5 * S6,
        -S1 * C23 * (C4 * C5 * S6 + S4 * C6) + C1 * (-S4 * C5 * S6 + C4 * C6) + S1 * S23 * S5 * S6,
        S23 * (C4 * C5 * S6 + S4 * C6) + C23 * S5 * S6;
    T.col(2).head<3>() << C1 * C23 * C4 * S5 - S1 * S4 * S5 + C1 * S23 * C5, S1 * C23 * C4 * S5 + C1 * S4 * S5 + S1 * S23 * C5,
        -S23 * C4 * S5 + C23 * C5;
    T.col(3).head<3>() << C1 * C2 * a2 - S1 * d2 + C1 * S23 * d4, S1 * C2 * a2 + C1 * d2 + S1 * S23 * d4, -S2 * a2 + C23 * d4;
    EXPECT_LT(maxAbs(flangeFrame(r, q).matrix(), T), 1e-15);
    KinematicsData data(r);
    EXPECT_LT(maxAbs(computeLinkFrames(r, data, q).matrix(), T), 1e-15);
  }
}

TEST(Forward, RegressionValuesOfSection15_4) {  // [computed] values of §15.4
  const double deg = kPi / 180;
  const Robot puma = bookPuma(0.149, 0.432, 0.433, 0.056);
  Mat4 T;
  T << +0.571660352, -0.542849619, +0.615238761, +0.321552558,  //
      +0.007362781, +0.753206574, +0.657742842, +0.374640772,    //
      -0.820457330, -0.371475637, +0.434575218, +0.748052224,    //
      0, 0, 0, 1;
  EXPECT_LT(maxAbs(flangeFrame(puma, VecX(vec({30, -45, 60, 20, 50, -30}) * deg)).matrix(), T), 1e-9);
  const double h = kPi / 2;
  const Robot elbow = chain("elbow", {row(0, 0, 0, h), row(0, 0, 0.5, 0), row(0, 0, 0.4, 0), row(0, 0, 0.1, -h),
                                      row(0, 0, 0, h), row(0, 0, 0, 0)});
  T << +0.302302176, -0.325465757, +0.895927137, +0.732226047,  //
      +0.940578686, +0.254368223, -0.224963425, +0.422750905,    //
      -0.154677502, +0.910696902, +0.383022222, +0.234585748,    //
      0, 0, 0, 1;
  KinematicsData data(elbow);
  EXPECT_LT(maxAbs(computeLinkFrames(elbow, data, VecX(vec({30, 40, -60, 50, 50, -30}) * deg)).matrix(), T), 1e-9);
}

TEST(Forward, ReferenceCasesOfSection15_3) {
  const Robot puma = bookPuma(0.149, 0.432, 0.433, 0);
  Mat4 T = Mat4::Identity();
  T.col(3).head<3>() << 0.432, 0.149, 0.433;
  EXPECT_LT(maxAbs(flangeFrame(puma, VecX(VecX::Zero(6))).matrix(), T), 1e-15);
  const double h = kPi / 2;
  const Robot ibm = chain("ibm", {row(0, 0, 0, -h, JointVariable::A), row(0, 0, 0, h, JointVariable::D),
                                  row(0, 0, 0, 0, JointVariable::D)});
  const VecX q = vec({0.3, -0.2, 0.7});
  EXPECT_LT(maxAbs(flangeFrame(ibm, q).matrix(), Frame::Trans(Vec3(0.3, -0.2, 0.7)).matrix()), 1e-15);  // Trans(a1, d2, d3)
  const Robot rpy = chain("rpy", {row(0, 0, 0, -h), row(0, 0, 0, h), row(0, 0, 0, 0, JointVariable::Alpha)});
  EXPECT_LT(maxAbs(flangeFrame(rpy, VecX(VecX::Zero(3))).matrix(), Mat4::Identity()), 1e-15);
  // RPY wrist (1.157): T_{3,6} = RPY(θ4, θ5, α6) = Rz Ry Rx.
  const VecX w = vec({0.4, -0.9, 1.3});
  EXPECT_LT((flangeFrame(rpy, w).R - rotZ(w[0]) * rotY(w[1]) * rotX(w[2])).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Forward, WorkspacePathEqualsGenericChainOnAllRobots) {
  std::mt19937 rng(42);
  for (const Robot& r : testRobots()) {
    KinematicsData data(r);
    for (int trial = 0; trial < 10; ++trial) {
      const VecX q = randomQ(r, rng);
      const std::vector<Frame> frames = linkFrames(r, q);
      const Frame TBE = computeForwardKinematics(r, data, q);
      EXPECT_LT(maxAbs(TBE.matrix(), forwardKinematics(r, q).matrix()), 1e-14) << r.name;
      for (int i = 0; i <= r.dof(); ++i) EXPECT_LT(maxAbs(data.oMi[i].matrix(), frames[i].matrix()), 1e-14) << r.name;
      // Transformation graph (1.119): T_{0,m} = T_{B,0}⁻¹ T_{B,E} T_{m,E}⁻¹
      EXPECT_LT(maxAbs(toFlange(r, TBE).matrix(), frames.back().matrix()), 1e-14) << r.name;
    }
  }
}

// The templated chain on ceres::Jet: values equal the double results bit for bit (the constant
// DH trig stays double) and the derivatives are the Jacobian: ∂p_{0,m}/∂q_i = ^0J_m linear rows,
// ∂A_{0,m}/∂q_i = [ω_i]× A_{0,m} (2.30).
TEST(Forward, JetDerivativesAreTheJacobian) {
  using J = ceres::Jet<double, 8>;
  std::mt19937 rng(43);
  for (const Robot& r : testRobots()) {
    if (r.dof() > 8) continue;
    for (int trial = 0; trial < 5; ++trial) {
      const VecX q = randomQ(r, rng);
      VecXT<J> qj(r.dof());
      for (int i = 0; i < r.dof(); ++i) qj[i] = J(q[i], i);
      const FrameT<J> Tj = flangeFrame(r, qj);
      const Frame T = flangeFrame(r, q);
      const Mat6X Jac = jacobian(r, q, JacobianFrame::Reference);
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(Tj.p[c].a, T.p[c]) << r.name;
        for (int k = 0; k < 3; ++k) EXPECT_EQ(Tj.R(c, k).a, T.R(c, k)) << r.name;
      }
      for (int i = 0; i < r.dof(); ++i) {
        const Mat3 dR = skew(Vec3(Jac.col(i).tail<3>())) * T.R;
        for (int c = 0; c < 3; ++c) {
          EXPECT_NEAR(Tj.p[c].v[i], Jac(c, i), 1e-13) << r.name << " joint " << i;
          for (int k = 0; k < 3; ++k) EXPECT_NEAR(Tj.R(c, k).v[i], dR(c, k), 1e-13) << r.name << " joint " << i;
        }
      }
    }
  }
}

}  // namespace
}  // namespace trajkit

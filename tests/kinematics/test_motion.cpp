// Link velocities and accelerations: recursive (§9) vs direct (§10) vs finite differences, J̇q̇
// (2.97)/(2.98), and the 2-DOF arm of Ex. 2.6 by three methods (§11, fixes #32, #33; §15.3).
#include <gtest/gtest.h>

#include "kin_test_robots.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/kinematics/motion.hpp"

namespace trajkit {
namespace {

using namespace kintest;

double maxAbs(const Vec3& a, const Vec3& b) { return (a - b).cwiseAbs().maxCoeff(); }

TEST(Motion, RecursiveEqualsDirectForEveryLink) {  // §15.2 item 23
  std::mt19937 rng(11);
  for (const Robot& r : testRobots()) {
    for (int trial = 0; trial < 5; ++trial) {
      const VecX q = randomQ(r, rng), qd = randomVec(r.dof(), rng, 2.0), qdd = randomVec(r.dof(), rng, 3.0);
      const RecursiveKinematics rk = recursiveKinematics(r, q, qd, qdd);
      for (int i = 1; i <= r.dof(); ++i) {
        const LinkMotion d = directKinematics(r, q, qd, qdd, i);
        const LinkMotion& c = rk.link[i];
        EXPECT_LT(maxAbs(c.omega, d.omega), 1e-12) << r.name << " link " << i;
        EXPECT_LT(maxAbs(c.epsilon, d.epsilon), 1e-12) << r.name << " link " << i;
        EXPECT_LT(maxAbs(c.v, d.v), 1e-12) << r.name << " link " << i;
        EXPECT_LT(maxAbs(c.a, d.a), 1e-12) << r.name << " link " << i;
        // (2.108)–(2.111)
        EXPECT_LT(maxAbs(c.omega, rk.Gamma[i] * qd), 1e-12);
        EXPECT_LT(maxAbs(c.v, rk.Omega[i] * qd), 1e-12);
        EXPECT_LT(maxAbs(c.epsilon, rk.Gamma[i] * qdd + rk.Phi[i]), 1e-12);
        EXPECT_LT(maxAbs(c.a, rk.Omega[i] * qdd + rk.Theta[i]), 1e-12);
      }
      // ^mJ_m = [Ω_m; Γ_m] at the end of the recursion.
      const Mat6X Jm = jacobian(r, q, JacobianFrame::Flange);
      EXPECT_LT((Jm.topRows<3>() - rk.Omega.back()).cwiseAbs().maxCoeff(), 1e-12) << r.name;
      EXPECT_LT((Jm.bottomRows<3>() - rk.Gamma.back()).cwiseAbs().maxCoeff(), 1e-12) << r.name;
    }
  }
}

TEST(Motion, AccelerationsEqualFiniteDifferencesAlongATrajectory) {  // items 23, 27
  std::mt19937 rng(12);
  for (const Robot& r : testRobots()) {
    const VecX q0 = randomQ(r, rng), qd = randomVec(r.dof(), rng, 2.0), qdd = randomVec(r.dof(), rng, 3.0);
    auto q_at = [&](double t) { return VecX(q0 + qd * t + 0.5 * qdd * t * t); };
    auto qd_at = [&](double t) { return VecX(qd + qdd * t); };
    const RecursiveKinematics rk = recursiveKinematics(r, q0, qd, qdd);
    const std::vector<Frame> T = linkFrames(r, q0);
    // Pure FK: second central difference of the position of every link origin.
    const double h = 1e-4;
    const std::vector<Frame> Tp = linkFrames(r, q_at(h)), Tm = linkFrames(r, q_at(-h));
    for (int i = 1; i <= r.dof(); ++i) {
      const Vec3 a_fd = (Tp[i].p - 2 * T[i].p + Tm[i].p) / (h * h);
      EXPECT_LT(maxAbs(T[i].R * rk.link[i].a, a_fd), 2e-6) << r.name << " link " << i;
      const Vec3 v_fd = (Tp[i].p - Tm[i].p) / (2 * h);
      EXPECT_LT(maxAbs(T[i].R * rk.link[i].v, v_fd), 1e-6) << r.name << " link " << i;
    }
    // Flange and TCP: derivative of the (finite-difference-validated) Jacobian twists.
    const double e = 1e-5;
    for (JacobianFrame f : {JacobianFrame::Reference, JacobianFrame::World}) {
      const Vec6 Vp = jacobian(r, q_at(e), f) * qd_at(e), Vm = jacobian(r, q_at(-e), f) * qd_at(-e);
      const Vec6 A_fd = (Vp - Vm) / (2 * e);
      const Vec6 A = jacobian(r, q0, f) * qdd + jacobianDotTimesQdot(r, q0, qd, f);  // (2.102)
      EXPECT_LT((A - A_fd).cwiseAbs().maxCoeff(), 1e-7) << r.name;
      if (f == JacobianFrame::Reference) {
        // ^0J'_m (2.97) element by element, against differences of ^0J_m along q(t) = q0 + q̇ t.
        const Mat6X Jd_fd = (jacobian(r, VecX(q0 + e * qd)) - jacobian(r, VecX(q0 - e * qd))) / (2 * e);
        const Mat6X Jd = jacobianDot(r, q0, qd);
        EXPECT_LT((Jd - Jd_fd).cwiseAbs().maxCoeff(), 1e-7) << r.name;
        EXPECT_LT((Jd * qd - jacobianDotTimesQdot(r, q0, qd, f)).cwiseAbs().maxCoeff(), 1e-12) << r.name;
      }
    }
    // Moving-frame forms (2.98)/(2.99) and the tool frame are the same vectors in other axes.
    const Frame T0m = T.back(), TBE = forwardKinematics(r, q0);
    const Vec6 a0 = jacobianDotTimesQdot(r, q0, qd, JacobianFrame::Reference);
    const Vec6 am = jacobianDotTimesQdot(r, q0, qd, JacobianFrame::Flange);
    EXPECT_LT(maxAbs(T0m.R * am.head<3>(), a0.head<3>()), 1e-12);
    EXPECT_LT(maxAbs(T0m.R * am.tail<3>(), a0.tail<3>()), 1e-12);
    const Vec6 aB = jacobianDotTimesQdot(r, q0, qd, JacobianFrame::World);
    const Vec6 aE = jacobianDotTimesQdot(r, q0, qd, JacobianFrame::Tool);
    EXPECT_LT(maxAbs(TBE.R * aE.head<3>(), aB.head<3>()), 1e-12);
    EXPECT_LT(maxAbs(TBE.R * aE.tail<3>(), aB.tail<3>()), 1e-12);
  }
}

TEST(Motion, WorkspaceFormsEqualTheRecursionBitForBit) {
  // jacobianDotTimesQdot(Flange) is [Θ_m; Φ_m] of the full recursion at q̈ = 0 (2.98), exactly;
  // computeJacobianDot with one workspace reused across robots and poses equals jacobianDot exactly.
  std::mt19937 rng(5);
  JacobianDotData data;
  Mat6X Jd;
  for (const Robot& r : testRobots()) {
    for (int trial = 0; trial < 3; ++trial) {
      const VecX q = randomQ(r, rng), qd = randomVec(r.dof(), rng, 2.0);
      const RecursiveKinematics rk = recursiveKinematics(r, q, qd, VecX(VecX::Zero(r.dof())));
      Vec6 flange;
      flange << rk.Theta[static_cast<std::size_t>(r.dof())], rk.Phi[static_cast<std::size_t>(r.dof())];
      EXPECT_EQ((jacobianDotTimesQdot(r, q, qd, JacobianFrame::Flange) - flange).cwiseAbs().maxCoeff(), 0.0) << r.name;
      computeJacobianDot<double>(r, data, q, qd, Jd);
      EXPECT_EQ((Jd - jacobianDot(r, q, qd)).cwiseAbs().maxCoeff(), 0.0) << r.name;
    }
  }
}

TEST(Motion, BaseAccelerationPropagatesAsAUniformField) {  // optional ^0a_0 (e.g. −g)
  const Robot r = stanfordEuler();
  std::mt19937 rng(13);
  const VecX q = randomQ(r, rng), qd = randomVec(6, rng), qdd = randomVec(6, rng);
  const Vec3 g(0.3, -1.0, 9.81);
  const RecursiveKinematics a = recursiveKinematics(r, q, qd, qdd), b = recursiveKinematics(r, q, qd, qdd, g);
  const std::vector<Frame> T = linkFrames(r, q);
  for (int i = 0; i <= r.dof(); ++i) {
    EXPECT_LT(maxAbs(b.link[i].a - a.link[i].a, T[i].R.transpose() * g), 1e-12);
    EXPECT_LT(maxAbs(b.link[i].a, b.Omega[i] * qdd + b.Theta[i]), 1e-12);
  }
}

// Ex. 2.6 with l1, l2 and a general state: each method against the book's closed forms.
class TwoLinkArm : public ::testing::Test {
 protected:
  const double l1 = 0.8, l2 = 0.55, lc2 = 0.3;
  const Robot r = planar2r(l1, l2);
  const VecX q = vec({0.4, -1.1}), qd = vec({0.7, -1.3}), qdd = vec({2.1, 0.9});
  const double S1 = std::sin(q[0]), C1 = std::cos(q[0]), S2 = std::sin(q[1]), C2 = std::cos(q[1]);
  const double S12 = std::sin(q[0] + q[1]), C12 = std::cos(q[0] + q[1]);
  const double q1d = qd[0], q2d = qd[1], q1dd = qdd[0], q2dd = qdd[1];
  // (2.161) = (2.171) with fix #33
  Vec3 a2_local() const {
    return Vec3(l1 * S2 * q1dd - (l2 + l1 * C2) * q1d * q1d - 2 * l2 * q1d * q2d - l2 * q2d * q2d,
                (l2 + l1 * C2) * q1dd + l2 * q2dd + l1 * S2 * q1d * q1d, 0);
  }
};

TEST_F(TwoLinkArm, Method1FixedFrame) {  // (2.147)–(2.151)
  Mat6X J(6, 2);
  J << -l2 * S12 - l1 * S1, -l2 * S12, l2 * C12 + l1 * C1, l2 * C12, 0, 0, 0, 0, 0, 0, 1, 1;
  EXPECT_LT((jacobian(r, q) - J).cwiseAbs().maxCoeff(), 1e-15);
  const Vec3 a0(-(l2 * S12 + l1 * S1) * q1dd - l2 * S12 * q2dd - (l2 * C12 + l1 * C1) * q1d * q1d -
                    2 * l2 * C12 * q1d * q2d - l2 * C12 * q2d * q2d,
                (l2 * C12 + l1 * C1) * q1dd + l2 * C12 * q2dd - (l2 * S12 + l1 * S1) * q1d * q1d -
                    2 * l2 * S12 * q1d * q2d - l2 * S12 * q2d * q2d,
                0);  // (2.150)
  const Vec6 A = jacobian(r, q) * qdd + jacobianDot(r, q, qd) * qd;  // (2.97)
  EXPECT_LT(maxAbs(A.head<3>(), a0), 1e-14);
  EXPECT_LT(maxAbs(A.tail<3>(), Vec3(0, 0, q1dd + q2dd)), 1e-15);  // (2.151)
  // The printed ^0J'_2 (linear rows).
  Mat6X Jd = Mat6X::Zero(6, 2);
  Jd.topRows<2>() << -l2 * C12 * (q1d + q2d) - l1 * C1 * q1d, -l2 * C12 * (q1d + q2d),
      -l2 * S12 * (q1d + q2d) - l1 * S1 * q1d, -l2 * S12 * (q1d + q2d);
  EXPECT_LT((jacobianDot(r, q, qd) - Jd).cwiseAbs().maxCoeff(), 1e-15);
  // All three methods agree: ^2a_2 = A_{0,2}ᵀ ^0a_2.
  EXPECT_LT(maxAbs(flangeFrame(r, q).R.transpose() * a0, a2_local()), 1e-14);
}

TEST_F(TwoLinkArm, Method2Recursive) {  // (2.152)–(2.164)
  const RecursiveKinematics rk = recursiveKinematics(r, q, qd, qdd);
  EXPECT_LT(maxAbs(rk.Omega[1].col(0), Vec3(0, l1, 0)), 1e-15);                              // (2.155)
  EXPECT_LT(maxAbs(rk.Theta[1], Vec3(-l1 * q1d * q1d, 0, 0)), 1e-15);                        // (2.156)
  EXPECT_LT(maxAbs(rk.link[1].a, Vec3(-l1 * q1d * q1d, l1 * q1dd, 0)), 1e-15);
  EXPECT_LT(maxAbs(rk.Omega[2].col(0), Vec3(l1 * S2, l2 + l1 * C2, 0)), 1e-15);              // (2.158)
  EXPECT_LT(maxAbs(rk.Omega[2].col(1), Vec3(0, l2, 0)), 1e-15);                              // (2.159)
  EXPECT_LT(maxAbs(rk.Phi[2], Vec3::Zero()), 1e-15);                                         // (2.157)
  EXPECT_LT(maxAbs(rk.link[2].omega, Vec3(0, 0, q1d + q2d)), 1e-15);
  EXPECT_LT(maxAbs(rk.link[2].epsilon, Vec3(0, 0, q1dd + q2dd)), 1e-15);
  EXPECT_LT(maxAbs(rk.Theta[2], Vec3(-(l2 + l1 * C2) * q1d * q1d - 2 * l2 * q1d * q2d - l2 * q2d * q2d,
                                     l1 * S2 * q1d * q1d, 0)),
            1e-14);                                                                           // (2.160)
  EXPECT_LT(maxAbs(rk.link[2].a, a2_local()), 1e-14);                                        // (2.161)
  // Centre of mass of link 2, at l_c2 from joint 2: r = (l_c2 − l2, 0, 0) from O_2 in K_2.
  const Vec3 rc(lc2 - l2, 0, 0);
  const LinkMotion& m2 = rk.link[2];
  const Vec3 ac2 = m2.a + m2.epsilon.cross(rc) + m2.omega.cross(m2.omega.cross(rc));
  const Vec3 ac2_book(l1 * S2 * q1dd - (lc2 + l1 * C2) * q1d * q1d - 2 * lc2 * q1d * q2d - lc2 * q2d * q2d,  // fix #32
                      (lc2 + l1 * C2) * q1dd + lc2 * q2dd + l1 * S2 * q1d * q1d, 0);                     // (2.164)
  EXPECT_LT(maxAbs(ac2, ac2_book), 1e-14);
  const Vec3 vc2 = m2.v + m2.omega.cross(rc);
  EXPECT_LT(maxAbs(vc2, Vec3(l1 * S2 * q1d, (lc2 + l1 * C2) * q1d + lc2 * q2d, 0)), 1e-15);     // (2.163)
}

TEST_F(TwoLinkArm, Method3Direct) {  // (2.165)–(2.171)
  const LinkMotion d1 = directKinematics(r, q, qd, qdd, 1), d2 = directKinematics(r, q, qd, qdd, 2);
  EXPECT_LT(maxAbs(d1.a, Vec3(-l1 * q1d * q1d, l1 * q1dd, 0)), 1e-15);  // (2.168)
  EXPECT_LT(maxAbs(d2.epsilon, Vec3(0, 0, q1dd + q2dd)), 1e-15);         // (2.170)
  EXPECT_LT(maxAbs(d2.a, a2_local()), 1e-14);                            // (2.171), fix #33
}

TEST(Motion, TwoLinkReferenceCase) {  // §15.3: l = 1, q = (0, π/2), q̇ = (1, 1), q̈ = 0
  const Robot r = planar2r(1, 1);
  const VecX q = vec({0, kPi / 2}), qd = vec({1, 1}), qdd = vec({0, 0});
  const Vec6 A0 = jacobian(r, q) * qdd + jacobianDotTimesQdot(r, q, qd, JacobianFrame::Reference);
  EXPECT_LT(maxAbs(A0.head<3>(), Vec3(-1, -4, 0)), 1e-14);
  const RecursiveKinematics rk = recursiveKinematics(r, q, qd, qdd);
  EXPECT_LT(maxAbs(rk.link[2].a, Vec3(-4, 1, 0)), 1e-14);
  EXPECT_LT(maxAbs(rk.link[2].epsilon, Vec3::Zero()), 1e-15);
  EXPECT_LT(maxAbs(directKinematics(r, q, qd, qdd).a, Vec3(-4, 1, 0)), 1e-14);
}

}  // namespace
}  // namespace trajkit

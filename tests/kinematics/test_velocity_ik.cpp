// Velocity and acceleration inverse kinematics (spec/10 §7.2–§7.4, §7.10; §15.2 items 20, 21, 27):
// the velocity algorithm (2.33)/(2.41)/(2.46), the spherical-wrist decomposition (2.52)–(2.61),
// the acceleration algorithm (2.103) with the wrist-centre shift (2.104)–(2.105), and singular
// configurations reported by a flag, never by NaN.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include "kin_test_robots.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/core/linalg.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/kinematics/manipulability.hpp"
#include "trajkit/kinematics/motion.hpp"
#include "trajkit/kinematics/velocity_ik.hpp"

namespace trajkit {
namespace {

using namespace kintest;

constexpr int kConfigs = 1000;  // random non-singular configurations per robot (§15.2: 1000 seeds)
constexpr double kMaxCondition = 1e4;

double maxAbs(const VecX& a, const VecX& b) { return (a - b).cwiseAbs().maxCoeff(); }

/// A random rigid frame (rotation about a random axis, translation up to `reach` per axis).
Frame randomFrame(std::mt19937& rng, double reach) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const Vec3 axis = Vec3(U(rng), U(rng), U(rng)).normalized();
  return Frame(rotAxis(axis, kPi * U(rng)), reach * Vec3(U(rng), U(rng), U(rng)));
}

/// 6-joint robots with a spherical wrist, each with a random base T_{B,0} and tool T_{6,E}
/// (spec item 20: "with a random T_{6,E}").
std::vector<Robot> sphericalWristRobots() {
#ifndef TRAJKIT_HAVE_IO_MODEL
  std::vector<Robot> robots = {puma560(), stanfordEuler(), ibmRpy()};
#else
  std::vector<Robot> robots = {ibmRpy()};  // x-type joints of §3.4 (q1 = a1, q6 = α6)
  for (const char* name : {"puma560", "puma_book", "stanford", "ibm_rs7565", "fanuc_m1", "unimate_4000b",
                           "stanford_arm+rpy_wrist", "elbow_arm+euler_wrist"})
    robots.push_back(loadRobot(name));
#endif
  std::mt19937 rng(2024);
  for (Robot& r : robots) {
    r.base = randomFrame(rng, 0.5);
    r.tool = randomFrame(rng, 0.15);
  }
  return robots;
}

/// A random configuration whose TCP Jacobian has condition number below kMaxCondition.
VecX nonSingularQ(const Robot& r, std::mt19937& rng) {
  double best = 0;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const VecX q = randomQ(r, rng);
    const double c = conditionNumber(jacobian(r, q, JacobianFrame::World));
    if (c < kMaxCondition) return q;
    best = attempt == 0 ? c : std::min(best, c);
  }
  ADD_FAILURE() << r.name << ": no configuration with condition number below " << kMaxCondition
                << " in 1000 tries (best " << best << ")";
  throw std::runtime_error("nonSingularQ");
}

/// f'(0) by the five-point central difference (f(−2h) − 8f(−h) + 8f(h) − f(2h))/(12h), error O(h⁴).
template <class F>
auto centralDifference(const F& f, double h) {
  return decltype(f(0.0))((f(-2 * h) - 8 * f(-h) + 8 * f(h) - f(2 * h)) / (12 * h));
}

/// TCP twist [^Bv_E; ^Bω_E] by central differences of FK along q(t) = q + t q̇:
/// v = ṗ, ω = vex(Ṙ Rᵀ).
Vec6 finiteDifferenceTcpTwist(const Robot& r, const VecX& q, const VecX& qd, double h) {
  auto T_at = [&](double t) { return forwardKinematics(r, VecX(q + t * qd)).matrix(); };
  const Mat4 dT = centralDifference(T_at, h);
  const Mat3 R = forwardKinematics(r, q).R;
  Vec6 out;
  out << dT.topRightCorner<3, 1>(), vex(Mat3(dT.topLeftCorner<3, 3>() * R.transpose()));
  return out;
}

/// TCP acceleration [^Ba_E; ^Bε_E] from the recursion of §9 (flange link motion, (2.122)–(2.128))
/// moved to the TCP by the rigid-body rule (B.26) in the test itself.
Vec6 recursiveTcpAcceleration(const Robot& r, const VecX& q, const VecX& qd, const VecX& qdd) {
  const RecursiveKinematics rk = recursiveKinematics(r, q, qd, qdd);
  const LinkMotion& m = rk.link.back();  // ^6ω_6, ^6ε_6, ^6a_6 in K_6
  const Vec3 p = r.tool.p;
  const Vec3 aE = m.a + m.epsilon.cross(p) + m.omega.cross(m.omega.cross(p));
  const Mat3 A_B6 = r.base.R * flangeFrame(r, q).R;
  Vec6 out;
  out << A_B6 * aE, A_B6 * m.epsilon;
  return out;
}

TEST(VelocityIK, SquareJacobianRecoversJointRatesOnSphericalWristRobots) {  // (2.33)
  std::mt19937 rng(101);
  double worst = 0, worst_frames = 0;
  for (const Robot& r : sphericalWristRobots()) {
    for (int n = 0; n < kConfigs; ++n) {
      const VecX q = nonSingularQ(r, rng), qd = randomVec(6, rng, 2.0);
      const Mat6X J = jacobian(r, q, JacobianFrame::World);
      const VelocityIkResult res = velocityIK(J, Vec6(J * qd));
      ASSERT_EQ(res.status, DifferentialIkStatus::Ok) << r.name;
      ASSERT_EQ(res.method, DifferentialIkMethod::Inverse);
      ASSERT_FALSE(res.singular);
      ASSERT_EQ(res.rank, 6);
      const double e = maxAbs(res.qd, qd);
      worst = std::max(worst, e);
      ASSERT_LT(e, 1e-9) << r.name << " q = " << q.transpose();
      EXPECT_LT(res.residual, 1e-12);
      // Robot level in the other frames: the same q̇ from the twist of each frame.
      if (n % 4 == 0) {
        for (JacobianFrame f : {JacobianFrame::Tool, JacobianFrame::Reference, JacobianFrame::Flange}) {
          const Vec6 t = jacobian(r, q, f) * qd;
          const VelocityIkResult rf = velocityIK(r, q, t.head<3>(), t.tail<3>(), f);
          worst_frames = std::max(worst_frames, maxAbs(rf.qd, qd));
          ASSERT_LT(maxAbs(rf.qd, qd), 1e-9) << r.name;
        }
      }
    }
  }
  std::printf("[ velocityIK ] square: worst |q̇ − q̇*| = %.3g (World), %.3g (other frames)\n", worst, worst_frames);
}

TEST(SphericalWristVelocityIK, WristCentreJacobianIsBlockLowerTriangular) {  // (2.58), item 20
  std::mt19937 rng(102);
  double worst_block = 0, worst_inv = 0, worst_shift = 0;
  for (const Robot& r : sphericalWristRobots()) {
    ASSERT_TRUE(hasSphericalWrist(r)) << r.name;
    for (int n = 0; n < 50; ++n) {
      const VecX q = nonSingularQ(r, rng), qd = randomVec(6, rng, 2.0);
      const Mat6 Jw = wristCentreJacobian(r, q);
      const double block = Jw.topRightCorner<3, 3>().cwiseAbs().maxCoeff();
      worst_block = std::max(worst_block, block);
      EXPECT_LT(block, 1e-14) << r.name;
      // (2.48) equals the general inverse.
      const Mat6 inv = Jw.inverse();
      const double ei = (blockLowerTriangularInverse<double>(Jw) - inv).cwiseAbs().maxCoeff() /
                        inv.cwiseAbs().maxCoeff();
      worst_inv = std::max(worst_inv, ei);
      EXPECT_LT(ei, 1e-10) << r.name;
      // Item 27: the twist shift (2.56)–(2.57) equals finite differences of the wrist-centre
      // trajectory (position of K_{6*} in K_0, rotated into K_6 axes) and core's (2.1)–(2.2).
      const SphericalWristFrames f = sphericalWristFrames(r, q);
      const double h = 1e-5;
      const SphericalWristFrames fp = sphericalWristFrames(r, VecX(q + h * qd)),
                                 fm = sphericalWristFrames(r, VecX(q - h * qd));
      const Vec3 vw_fd = f.T_06s.R.transpose() * (fp.T_06s.p - fm.T_06s.p) / (2 * h);
      const Vec6 tE = jacobian(r, q, JacobianFrame::Tool) * qd;  // [^Ev_E; ^Eω_E]
      const Vec6 tw = tcpToWristCentreVelocity(f.T_6sE, tE.head<3>(), tE.tail<3>());
      worst_shift = std::max(worst_shift, (tw.head<3>() - vw_fd).cwiseAbs().maxCoeff());
      EXPECT_LT((tw.head<3>() - vw_fd).cwiseAbs().maxCoeff(), 1e-7) << r.name;
      // (2.56)–(2.57) written out: A_{6*,E}{v_E + ω_E × (−A_{6*,E}⁻¹ p_{6*,E})}, A_{6*,E} ω_E.
      const Mat3& A6E = f.T_6sE.R;
      const Vec3 rE = -(A6E.transpose() * f.T_6sE.p);
      EXPECT_LT((tw.head<3>() - A6E * (tE.head<3>() + tE.tail<3>().cross(rE))).cwiseAbs().maxCoeff(), 1e-13);
      EXPECT_LT((tw.tail<3>() - A6E * tE.tail<3>()).cwiseAbs().maxCoeff(), 1e-13);
      EXPECT_LT((tw - Jw * qd).cwiseAbs().maxCoeff(), 1e-12) << r.name;
    }
  }
  std::printf("[ sphericalWrist ] |upper-right block| ≤ %.3g, (2.48) vs inverse %.3g, shift vs FD %.3g\n",
              worst_block, worst_inv, worst_shift);
}

TEST(SphericalWristVelocityIK, RecoversJointRatesAndAgreesWithVelocityIK) {  // (2.55)–(2.61), item 20
  std::mt19937 rng(103);
  double worst_exact = 0, worst_agree = 0, worst_fd = 0;
  for (const Robot& r : sphericalWristRobots()) {
    for (int n = 0; n < kConfigs; ++n) {
      const VecX q = nonSingularQ(r, rng), qd = randomVec(6, rng, 2.0);
      const Vec6 t = jacobian(r, q, JacobianFrame::World) * qd;  // [^Bv_E; ^Bω_E]
      const SphericalWristVelocityIkResult res = sphericalWristVelocityIK(r, q, t.head<3>(), t.tail<3>());
      ASSERT_EQ(res.status, DifferentialIkStatus::Ok) << r.name;
      ASSERT_EQ(res.method, DifferentialIkMethod::BlockTriangular);
      ASSERT_FALSE(res.arm_singular || res.wrist_singular);
      const double e = maxAbs(res.qd, qd);
      worst_exact = std::max(worst_exact, e);
      ASSERT_LT(e, 1e-9) << r.name << " q = " << q.transpose();
      const VelocityIkResult v = velocityIK(r, q, t.head<3>(), t.tail<3>());
      worst_agree = std::max(worst_agree, maxAbs(res.qd, v.qd));
      ASSERT_LT(maxAbs(res.qd, v.qd), 1e-9);
      // The (v_E, ω_E) of FK finite differences (spec item 20).
      if (n % 4 == 0) {
        const Vec6 tfd = finiteDifferenceTcpTwist(r, q, qd, 2e-4);
        const SphericalWristVelocityIkResult rfd = sphericalWristVelocityIK(r, q, tfd.head<3>(), tfd.tail<3>());
        worst_fd = std::max(worst_fd, maxAbs(rfd.qd, qd));
        ASSERT_LT(maxAbs(rfd.qd, qd), 1e-7) << r.name;
      }
    }
  }
  std::printf("[ sphericalWristVelocityIK ] worst |q̇ − q̇*| = %.3g (J q̇ twist), %.3g (FK differences); "
              "vs velocityIK %.3g\n", worst_exact, worst_fd, worst_agree);
}

TEST(AccelerationIK, RecoversJointAccelerationsFromRecursiveAndFiniteDifferenceMotion) {  // (2.103)–(2.105)
  std::mt19937 rng(104);
  double worst_rec = 0, worst_wc = 0, worst_fd = 0, worst_generic = 0;
  for (const Robot& r : sphericalWristRobots()) {
    for (int n = 0; n < kConfigs; ++n) {
      const VecX q = nonSingularQ(r, rng), qd = randomVec(6, rng, 2.0), qdd = randomVec(6, rng, 3.0);
      const Vec6 acc = recursiveTcpAcceleration(r, q, qd, qdd);
      const AccelerationIkResult res = accelerationIK(r, q, qd, acc.head<3>(), acc.tail<3>());
      ASSERT_EQ(res.status, DifferentialIkStatus::Ok);
      worst_rec = std::max(worst_rec, maxAbs(res.qdd, qdd));
      ASSERT_LT(maxAbs(res.qdd, qdd), 1e-9) << r.name;
      const SphericalWristAccelerationIkResult wc =
          sphericalWristAccelerationIK(r, q, qd, acc.head<3>(), acc.tail<3>());
      ASSERT_EQ(wc.status, DifferentialIkStatus::Ok);
      worst_wc = std::max(worst_wc, maxAbs(wc.qdd, qdd));
      ASSERT_LT(maxAbs(wc.qdd, qdd), 1e-9) << r.name;
      // The matrix form with a J̇q̇ of another frame (flange, (2.98)), transformed by the test:
      // [^6a_6; ^6ε_6] are the flange quantities, so use the flange Jacobian and recursion.
      if (n % 4 == 0) {
        const RecursiveKinematics rk = recursiveKinematics(r, q, qd, qdd);
        const Mat6X Jm = jacobian(r, q, JacobianFrame::Flange);
        const AccelerationIkResult g = accelerationIK(Jm, jacobianDotTimesQdot(r, q, qd, JacobianFrame::Flange),
                                                      rk.link.back().a, rk.link.back().epsilon);
        worst_generic = std::max(worst_generic, maxAbs(g.qdd, qdd));
        ASSERT_LT(maxAbs(g.qdd, qdd), 1e-9);
        // Central differences of the TCP twist V(t) = ^BJ_E(q(t)) q̇(t), q(t) = q + q̇t + q̈t²/2.
        auto twist_at = [&](double s) {
          const VecX qs = q + qd * s + 0.5 * qdd * s * s, qds = qd + qdd * s;
          return Vec6(jacobian(r, qs, JacobianFrame::World) * qds);
        };
        const Vec6 afd = centralDifference(twist_at, 2e-4);
        const AccelerationIkResult f1 = accelerationIK(r, q, qd, afd.head<3>(), afd.tail<3>());
        const SphericalWristAccelerationIkResult f2 =
            sphericalWristAccelerationIK(r, q, qd, afd.head<3>(), afd.tail<3>());
        worst_fd = std::max({worst_fd, maxAbs(f1.qdd, qdd), maxAbs(f2.qdd, qdd)});
        ASSERT_LT(maxAbs(f1.qdd, qdd), 1e-7) << r.name;
        ASSERT_LT(maxAbs(f2.qdd, qdd), 1e-7) << r.name;
      }
    }
  }
  std::printf("[ accelerationIK ] worst |q̈ − q̈*| = %.3g (World), %.3g (wrist centre), %.3g (flange J), "
              "%.3g (finite differences)\n", worst_rec, worst_wc, worst_generic, worst_fd);
}

TEST(AccelerationIK, WristCentreAccelerationShiftEqualsSecondDifferences) {  // (2.104)–(2.105), item 27
  std::mt19937 rng(105);
  for (const Robot& r : sphericalWristRobots()) {
    for (int n = 0; n < 20; ++n) {
      const VecX q = nonSingularQ(r, rng), qd = randomVec(6, rng, 2.0), qdd = randomVec(6, rng, 3.0);
      auto q_at = [&](double s) { return VecX(q + qd * s + 0.5 * qdd * s * s); };
      const double h = 1e-4;
      const SphericalWristFrames f = sphericalWristFrames(r, q), fp = sphericalWristFrames(r, q_at(h)),
                                 fm = sphericalWristFrames(r, q_at(-h));
      const Vec3 aw_fd = f.T_06s.R.transpose() * (fp.T_06s.p - 2 * f.T_06s.p + fm.T_06s.p) / (h * h);
      // TCP quantities in K_E from the recursion (B.26), then the shift (2.104)–(2.105).
      const Vec6 accB = recursiveTcpAcceleration(r, q, qd, qdd);
      const Mat3 At = f.T_BE.R.transpose();
      const Vec3 wE = (jacobian(r, q, JacobianFrame::Tool) * qd).tail<3>();
      const Vec6 aw = tcpToWristCentreAcceleration(f.T_6sE, wE, At * accB.head<3>(), At * accB.tail<3>());
      EXPECT_LT((aw.head<3>() - aw_fd).cwiseAbs().maxCoeff(), 2e-5) << r.name;
      // ε is the same vector for every point of the body: ^{6*}ε = A_{6*,E} ^Eε_E.
      const RecursiveKinematics rk = recursiveKinematics(r, q, qd, qdd);
      EXPECT_LT((aw.tail<3>() - rk.link.back().epsilon).cwiseAbs().maxCoeff(), 1e-12) << r.name;
    }
  }
}

TEST(VelocityIK, RedundantChainGivesExactMinimumNormRates) {  // (2.34)–(2.41), item 21
  std::mt19937 rng(106);
  std::mt19937 chain_rng(5);
  const std::vector<Robot> robots = {sevenJoint(), randomChain(chain_rng, 8)};
  double worst_eq = 0, worst_null = 0, worst_formula = 0;
  for (const Robot& r : robots) {
    for (int n = 0; n < kConfigs; ++n) {
      const VecX q = nonSingularQ(r, rng);
      const Vec6 y = randomVec(6, rng, 1.0);
      const Mat6X J = jacobian(r, q, JacobianFrame::World);
      const VelocityIkResult res = velocityIK(J, y);
      ASSERT_EQ(res.method, DifferentialIkMethod::MinimumNorm);
      ASSERT_EQ(res.status, DifferentialIkStatus::Ok);
      ASSERT_EQ(res.rank, 6);
      const double eq = (J * res.qd - y).cwiseAbs().maxCoeff();  // J q̇ = y exactly
      worst_eq = std::max(worst_eq, eq);
      ASSERT_LT(eq, 1e-10) << r.name;
      // q̇ ⟂ null(J): the right singular vectors beyond the rank span null(J).
      Eigen::JacobiSVD<MatX> svd(J, Eigen::ComputeFullV);
      const MatX N = svd.matrixV().rightCols(r.dof() - 6);
      const double nul = (N.transpose() * res.qd).cwiseAbs().maxCoeff() / res.qd.norm();
      worst_null = std::max(worst_null, nul);
      ASSERT_LT(nul, 1e-12) << r.name;
      // The book's formula Jᵀ(JJᵀ)⁻¹y (2.41).
      const Mat6 JJt = J * J.transpose();
      const VecX book = J.transpose() * JJt.ldlt().solve(y);
      worst_formula = std::max(worst_formula, maxAbs(res.qd, book) / book.norm());
      ASSERT_LT(maxAbs(res.qd, book), 1e-9 * book.norm());
    }
  }
  std::printf("[ velocityIK ] m > 6: |Jq̇ − y| ≤ %.3g, |Nᵀq̇|/|q̇| ≤ %.3g, vs (2.41) %.3g\n", worst_eq, worst_null,
              worst_formula);
}

/// A chain of the first n rows of r (its tool and base kept).
Robot firstJoints(const Robot& r, int n) {
  Robot out = r;
  out.name = r.name + "_first" + std::to_string(n);
  out.joints.resize(n);
  out.links.resize(n);
  out.actuators.resize(n);
  return out;
}

TEST(VelocityIK, ChainsWithFewerThanSixJointsGiveLeastSquaresRates) {  // (2.42)–(2.46), errata #25, item 21
  std::mt19937 rng(107);
  std::mt19937 chain_rng(9);
  const std::vector<Robot> robots = {firstJoints(puma560(), 5), randomChain(chain_rng, 5), planar2r(0.7, 0.4)};
  double worst_normal = 0, worst_formula = 0, worst_reach = 0;
  for (const Robot& r : robots) {
    for (int n = 0; n < kConfigs; ++n) {
      const VecX q = nonSingularQ(r, rng);
      const Vec6 y = randomVec(6, rng, 1.0);
      const Mat6X J = jacobian(r, q, JacobianFrame::World);
      const VelocityIkResult res = velocityIK(J, y);
      ASSERT_EQ(res.method, DifferentialIkMethod::LeastSquares);
      ASSERT_EQ(res.status, DifferentialIkStatus::Ok);
      ASSERT_EQ(res.rank, r.dof());
      // Normal equations Jᵀ(Jq̇ − y) = 0, relative to ‖J‖‖y‖.
      const double ne = (J.transpose() * (J * res.qd - y)).cwiseAbs().maxCoeff() / (J.norm() * y.norm());
      worst_normal = std::max(worst_normal, ne);
      ASSERT_LT(ne, 1e-12) << r.name;
      EXPECT_NEAR(res.residual, (J * res.qd - y).norm(), 1e-12);
      // The book's formula (JᵀJ)⁻¹Jᵀy (2.46); forming JᵀJ squares the condition number, so the
      // formula itself is only accurate to about ε·cond(J)².
      const MatX JtJ = J.transpose() * J;
      const VecX book = JtJ.ldlt().solve(J.transpose() * y);
      const double cond = res.sigma_max / res.sigma_min;
      worst_formula = std::max(worst_formula, maxAbs(res.qd, book) / book.norm() / (cond * cond));
      ASSERT_LT(maxAbs(res.qd, book), 1e-14 * cond * cond * book.norm()) << r.name;
      // A twist the chain can produce is met exactly.
      const VecX qd = randomVec(r.dof(), rng, 2.0);
      const VelocityIkResult exact = velocityIK(J, Vec6(J * qd));
      worst_reach = std::max(worst_reach, maxAbs(exact.qd, qd));
      ASSERT_LT(maxAbs(exact.qd, qd), 1e-9);
      ASSERT_LT(exact.residual, 1e-12);
    }
  }
  std::printf("[ velocityIK ] m < 6: |Jᵀ(Jq̇ − y)|/(|J||y|) ≤ %.3g, vs (2.46) %.3g·cond², reachable twist %.3g\n",
              worst_normal, worst_formula, worst_reach);
}

TEST(VelocityIK, WristSingularityOnThePumaIsFlaggedNotNaN) {  // §7.2 singular configurations
  std::mt19937 rng(108);
  std::vector<Robot> robots = {puma560()};
#ifdef TRAJKIT_HAVE_IO_MODEL
  robots.push_back(loadRobot("puma_book"));
#endif
  for (const Robot& r : robots) {
    for (int n = 0; n < 200; ++n) {
      VecX q = randomQ(r, rng);
      q[4] = 0;  // θ5 = 0: axes 4 and 6 line up
      if (n == 0) q.setZero();  // the book's wrist-singular pose q = 0 (§15.3)
      const VecX qd0 = randomVec(6, rng, 2.0), qdd0 = randomVec(6, rng, 3.0);
      const Mat6X J = jacobian(r, q, JacobianFrame::World);
      const Vec6 reachable = J * qd0;
      const Vec6 arbitrary = randomVec(6, rng, 1.0);
      for (const Vec6& y : {reachable, arbitrary}) {
        const VelocityIkResult v = velocityIK(J, y);
        EXPECT_TRUE(v.singular);
        EXPECT_EQ(v.status, DifferentialIkStatus::Singular);
        EXPECT_EQ(v.rank, 5);
        EXPECT_TRUE(v.qd.allFinite());
        EXPECT_TRUE(std::isfinite(v.residual));
        // The truncated pseudo-inverse still solves the normal equations.
        EXPECT_LT((J.transpose() * (J * v.qd - y)).norm(), 1e-9 * (1 + y.norm()));
        const SphericalWristVelocityIkResult s = sphericalWristVelocityIK(r, q, y.head<3>(), y.tail<3>());
        EXPECT_TRUE(s.singular);
        EXPECT_TRUE(s.wrist_singular);
        EXPECT_EQ(s.status, DifferentialIkStatus::Singular);
        EXPECT_TRUE(s.qd.allFinite());
        EXPECT_TRUE(std::isfinite(s.det_A) && std::isfinite(s.det_C));
      }
      // A reachable twist is reproduced by both (only the component along the lost direction,
      // which is absent, is undetermined).
      EXPECT_LT((J * velocityIK(J, reachable).qd - reachable).norm(), 1e-9);
      const SphericalWristVelocityIkResult s = sphericalWristVelocityIK(r, q, reachable.head<3>(), reachable.tail<3>());
      EXPECT_LT((J * s.qd - reachable).norm(), 1e-9) << r.name;
      // Accelerations: flagged and finite as well.
      const Vec6 acc = recursiveTcpAcceleration(r, q, qd0, qdd0);
      const AccelerationIkResult a = accelerationIK(r, q, qd0, acc.head<3>(), acc.tail<3>());
      EXPECT_TRUE(a.singular);
      EXPECT_TRUE(a.qdd.allFinite());
      EXPECT_LT(a.residual, 1e-9);
      const SphericalWristAccelerationIkResult aw = sphericalWristAccelerationIK(r, q, qd0, acc.head<3>(), acc.tail<3>());
      EXPECT_TRUE(aw.wrist_singular);
      EXPECT_TRUE(aw.qdd.allFinite());
      EXPECT_LT(aw.residual, 1e-9);
    }
  }
}

TEST(SphericalWristVelocityIK, ElbowSingularityOfThePumaFlagsTheArmBlock) {
  // Real PUMA 560: the arm is stretched (A singular) where d4 C3 + a3 S3 = 0 (the d23 indicator).
  std::mt19937 rng(109);
  const Robot r = puma560();
  const double a3 = r.joints[2].a, d4 = r.joints[3].d;
  for (double q3 : {std::atan2(-d4, a3), std::atan2(d4, -a3)}) {
    for (int n = 0; n < 50; ++n) {
      VecX q = randomQ(r, rng);
      q[2] = q3;
      q[4] = 0.7;  // wrist away from its singularity
      const Vec6 y = randomVec(6, rng, 1.0);
      const SphericalWristVelocityIkResult s = sphericalWristVelocityIK(r, q, y.head<3>(), y.tail<3>());
      EXPECT_TRUE(s.arm_singular) << "det A = " << s.det_A;
      EXPECT_FALSE(s.wrist_singular);
      EXPECT_TRUE(s.qd.allFinite());
      const VelocityIkResult v = velocityIK(r, q, y.head<3>(), y.tail<3>());
      EXPECT_TRUE(v.singular);
      EXPECT_TRUE(v.qd.allFinite());
    }
  }
}

TEST(SphericalWristVelocityIK, RefusesRobotsWithoutASphericalWrist) {
  std::vector<Robot> robots = {sevenJoint(), planar2r(), firstJoints(puma560(), 5)};
  {  // a Puma whose wrist axes miss one point: d5 ≠ 0
    Robot r = puma560();
    r.joints[4].d = 0.05;
    robots.push_back(r);
  }
  {  // last joint prismatic
    Robot r = puma560();
    r.joints[5].variable = JointVariable::D;
    robots.push_back(r);
  }
#ifdef TRAJKIT_HAVE_IO_MODEL
  robots.push_back(loadRobot("elbow"));  // a4 ≠ 0
  robots.push_back(loadRobot("scara"));
#endif
  for (const Robot& r : robots) {
    EXPECT_FALSE(hasSphericalWrist(r)) << r.name;
    const VecX q = VecX::Constant(r.dof(), 0.3), qd = VecX::Constant(r.dof(), 0.1);
    try {
      sphericalWristVelocityIK(r, q, Vec3(0.1, 0, 0), Vec3(0, 0, 0.1));
      ADD_FAILURE() << r.name << ": no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput) << r.name;
      EXPECT_NE(std::string(e.what()).find("spherical wrist"), std::string::npos) << e.what();
    }
    EXPECT_THROW(sphericalWristAccelerationIK(r, q, qd, Vec3::Zero(), Vec3::Zero()), Error) << r.name;
  }
}

TEST(VelocityIK, RejectsBadInput) {
  const Robot r = puma560();
  const VecX q = VecX::Constant(6, 0.3);
  auto expectBadInput = [](auto&& f) {
    try {
      f();
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput) << e.what();
    }
  };
  const double nan = std::nan("");
  expectBadInput([&] { velocityIK(r, VecX::Zero(5), Vec3::Zero(), Vec3::Zero()); });
  expectBadInput([&] { velocityIK(r, q, Vec3(nan, 0, 0), Vec3::Zero()); });
  expectBadInput([&] { velocityIK(Mat6X(6, 0), Vec6::Zero()); });
  expectBadInput([&] { accelerationIK(r, q, VecX::Zero(4), Vec3::Zero(), Vec3::Zero()); });
  expectBadInput([&] { accelerationIK(jacobian(r, q), Vec6::Zero(), Vec3(0, nan, 0), Vec3::Zero()); });
  expectBadInput([&] { sphericalWristVelocityIK(r, VecX::Zero(7), Vec3::Zero(), Vec3::Zero()); });
  expectBadInput([&] { sphericalWristVelocityIK(r, q, Vec3::Zero(), Vec3(0, 0, nan)); });
  expectBadInput([&] { sphericalWristAccelerationIK(r, q, VecX::Constant(6, nan), Vec3::Zero(), Vec3::Zero()); });
}

}  // namespace
}  // namespace trajkit

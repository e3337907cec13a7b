// The operational-space method (spec/40 §3.6, T-23…T-25): identities of the redundant form,
// the constrained law (6.101) against (6.102) and T-23, free motion against its analytic error
// model (6.88), the goal-only motion (6.89)–(6.91) of T-25, null-space damping (6.123) on the
// PUMA 560 and the singular region (6.128).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Dense>

#include "control_test_setup.hpp"
#include "trajkit/control/opspace_constrained.hpp"
#include "trajkit/control/opspace_free.hpp"
#include "trajkit/control/opspace_redundant.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/rnea.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/kinematics/motion.hpp"
#include "trajkit/sim/signal_recorder.hpp"

namespace trajkit {
namespace {

/// REF-ARM2 (l1 = l2 = 1) joint angles of the TCP at (x, y), elbow q2 > 0.
Eigen::Vector2d arm2Ik(double x, double y) {
  const double c2 = (x * x + y * y - 2) / 2;
  const double q2 = std::acos(c2);
  return {std::atan2(y, x) - std::atan2(std::sin(q2), 1 + c2), q2};
}

OpspaceMotionGains motionGains(int m, double kp, double kv) {
  OpspaceMotionGains g;
  g.Kp = VecX::Constant(m, kp);
  g.Kv = VecX::Constant(m, kv);
  return g;
}

TaskSpace planarTask() {
  TaskSpace t;
  t.rows = {0, 1};
  return t;
}

// T-24: random SPD H (3×3) and J (2×3), fixed seed.
TEST(Opspace, RedundancyIdentitiesT24) {
  std::mt19937 rng(24);
  std::normal_distribution<double> N01;
  auto random = [&](int r, int c) {
    MatX M(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) M(i, j) = N01(rng);
    return M;
  };
  for (int trial = 0; trial < 100; ++trial) {
    const MatX A = random(3, 3);
    const MatX H = A * A.transpose() + 0.1 * MatX::Identity(3, 3);
    const MatX J = random(2, 3);
    const MatX Js = dynamicallyConsistentInverse(H, J);
    EXPECT_LE((J * Js - MatX::Identity(2, 2)).norm(), 1e-9) << trial;  // J J# = I
    const MatX N = nullSpaceProjector(H, J);
    EXPECT_LE((J * H.inverse() * N).norm(), 1e-9) << trial;  // null-space torques: no ẍ
    // (6.121): (I − JᵀJ#ᵀ)(−k Ĥ q̇) = −k Ĥ q̇ + Jᵀ Ĥ* (k J q̇)
    const VecX qd = random(3, 1);
    const double k = 3.7;
    const MatX Hstar = operationalInertia(H, J);
    const VecX lhs = N * (-k * H * qd), rhs = -k * H * qd + J.transpose() * Hstar * (k * J * qd);
    EXPECT_LE((lhs - rhs).norm(), 1e-9 * (1 + rhs.norm())) << trial;
    // (6.125) corrected: D > 0 for k_v ≥ k_v,stab > 0; it is the velocity part of (6.123):
    // Jᵀ Ĥ* (−k_v J q̇ + k_v,stab J q̇) − k_v,stab Ĥ q̇ = −D q̇.
    for (double kv : {0.5, 1.0, 20.0}) {
      const double kvs = 0.5;
      const MatX D = redundantDamping(H, J, kv, kvs);
      EXPECT_LE((D - D.transpose()).norm(), 1e-9 * D.norm());
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatX>(0.5 * (D + D.transpose())).eigenvalues().minCoeff(), 0) << trial;
      const VecX diss = J.transpose() * Hstar * ((kvs - kv) * J * qd) - kvs * H * qd;
      EXPECT_LE((diss + D * qd).norm(), 1e-9 * (1 + diss.norm()));
    }
    // The printed sign (6.125) would be negative definite.
    EXPECT_LT(Eigen::SelfAdjointEigenSolver<MatX>(-redundantDamping(H, J, 2, 1)).eigenvalues().maxCoeff(), 0);
  }
  // Square J: H* = J⁻ᵀ H J⁻¹ (6.85b) and w = |det J| (6.128).
  const MatX A = random(3, 3), J = random(3, 3);
  const MatX H = A * A.transpose() + MatX::Identity(3, 3);
  EXPECT_LE((operationalInertia(H, J) - J.inverse().transpose() * H * J.inverse()).norm(),
            1e-9 * operationalInertia(H, J).norm());
  EXPECT_NEAR(singularityMeasure(J), std::abs(J.determinant()), 1e-12);
  const MatX J2 = J.topRows(2);
  EXPECT_NEAR(singularityMeasure(J2), std::sqrt((J2 * J2.transpose()).determinant()), 1e-12);
}

struct Wall : ctltest::Wall {
  Reference ref = ctltest::alongTheWall();
  OpspaceForceGains forceGains() const {
    OpspaceForceGains f;
    f.S = Eigen::Vector2d(0, 1).asDiagonal();
    f.Kvf = VecX::Constant(2, 30);
    f.KPF = VecX::Constant(2, 0.5);
    f.KIF = VecX::Constant(2, 10);
    f.F_a = Eigen::Vector2d(20, 0);
    return f;
  }
};

// (6.101) ≡ (6.102): τ = Ĥ J⁻¹{S F*_mozg + S̃ F*_csill − α} + Jᵀ S̃ F*_aktiv + ĥ, at random states
// in contact (first call: ∫ = 0), every term computed here from the model directly.
TEST(Opspace, ConstrainedLawEqualsItsJointForm6102) {
  const Wall w;
  const OpspaceForceGains f = w.forceGains();
  std::mt19937 rng(101);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const VecX q = arm2Ik(1.201 + 0.01 * (1 + U(rng)), 0.6 + 0.3 * U(rng));
    const VecX qd = Eigen::Vector2d(U(rng), U(rng));
    const double t = 3 * (1 + U(rng));
    OpspaceConstrained c(w.arm, planarTask(), w.ref, motionGains(2, 100, 20), f, w.planes);
    c.reset();
    VecX tau = VecX::Zero(2);
    c.compute(t, q, qd, tau);

    VecX xa(2), xda(2), xdda(2);
    w.ref.evaluate(t, xa, xda, xdda);
    const Frame T = forwardKinematics<double>(w.arm, q);
    const MatX J = jacobian<double>(w.arm, q, JacobianFrame::World).topRows(2);
    const VecX xd = J * qd;
    const VecX alpha = jacobianDotTimesQdot<double>(w.arm, q, qd, JacobianFrame::World).head(2);
    const VecX Fmozg = xdda + 100 * (xa - T.p.head<2>()) + 20 * (xda - xd);  // (6.87)
    const double Fx = -environmentForce(w.planes, T.p, Vec3(xd[0], xd[1], 0)).x();  // sensed
    ASSERT_GT(Fx, 0);
    const Eigen::Vector2d inner(-30 * xd[0], Fmozg[1]);                            // S F*_mozg + S̃ F*_csill
    const Eigen::Vector2d aktiv(20 + 0.5 * (20 - Fx), 0);                          // S̃ F*_aktiv (6.100)
    const VecX expected = crba<double>(w.arm, q) * J.inverse() * (inner - alpha) + J.transpose() * aktiv +
                          nonLinearEffects<double>(w.arm, q, qd);  // (6.102)
    EXPECT_LE((tau - expected).norm(), 1e-9 * (1 + expected.norm())) << trial;
  }
}

// T-23: the wall task of T-22 with the operational-space law (6.101).
TEST(Opspace, ConstrainedWallT23) {
  const Wall w;
  OpspaceConstrained c(w.arm, planarTask(), w.ref, motionGains(2, 100, 20), w.forceGains(), w.planes);
  SimulationOptions o = ctltest::rk4(6, 2e-4, 2e-4);
  o.environment = w.planes;
  const SimulationResult r = simulate(w.arm, c, w.in, o);
  ASSERT_TRUE(r.ok()) << r.message;
  const Eigen::Index last = r.log.size() - 1;
  EXPECT_LE(std::abs(r.log.force(last, 0) - 20), 1e-3);  // spec [4e−7]
  const Frame T = forwardKinematics<double>(w.arm, r.q_final);
  EXPECT_LE(std::abs(0.6 + 0.05 * std::sin(6.0) - T.p.y()), 1e-5);  // spec [5e−7]
}

// Impact mode (§3.6.3): for impact_duration after the first contact F*_aktiv = 0 (damping
// only) and nothing integrates; the contact then settles to the same force as T-23.
TEST(Opspace, ConstrainedImpactModeDampsFirst) {
  const Wall w;
  OpspaceForceGains f = w.forceGains();
  f.impact_duration = 0.05;
  OpspaceConstrained c(w.arm, planarTask(), w.ref, motionGains(2, 100, 20), f, w.planes);
  SignalRecorder rec(c);
  SimulationOptions o = ctltest::rk4(6, 2e-4, 2e-4);
  o.environment = w.planes;
  const SimulationResult r = simulate(w.arm, rec, w.in, o);
  ASSERT_TRUE(r.ok()) << r.message;
  const std::vector<std::string> names = c.signalNames();
  ASSERT_EQ(names.back(), "impact");
  const Eigen::Index impact = static_cast<Eigen::Index>(names.size()) - 1;
  double first = -1, last = -1;
  for (std::size_t k = 0; k < rec.rows().size(); ++k) {
    const double t = 2e-4 * static_cast<double>(k);
    if (rec.rows()[k][impact] == 1) {
      if (first < 0) first = t;
      last = t;
    }
  }
  ASSERT_GE(first, 0);  // a contact happened
  EXPECT_GT(rec.rows()[static_cast<std::size_t>(std::llround(first / 2e-4))][0], 0);  // F_x > 0 from then on
  EXPECT_NEAR(last - first, 0.05 - 2e-4, 1e-9);  // exactly impact_duration of samples
  const Eigen::Index end = r.log.size() - 1;
  EXPECT_LE(std::abs(r.log.force(end, 0) - 20), 1e-3);
}

// (6.76)–(6.78): S = blkdiag(A_fᵀΣ_fA_f, A_τᵀΣ_τA_τ) is a symmetric projector, S̃ = I − S; with
// Σ_f = diag(1, 1, 0) S̃ is the projector on the force direction f_a = z_f (the third row of A_f).
TEST(Opspace, SelectionMatricesOfTheTaskSpecification) {
  TaskSpec ts;
  const double c = std::cos(0.4), s = std::sin(0.4);
  ts.A_f << c, s, 0, -s, c, 0, 0, 0, 1;  // rows: K_f axes in K_0
  ts.A_f = (ts.A_f * Eigen::AngleAxisd(0.3, Vec3::UnitX()).toRotationMatrix()).eval();
  ts.Sigma_f = Vec3(1, 1, 0);
  ts.Sigma_tau = Vec3(0, 1, 1);
  const Mat6 S = selectionMatrix(ts);
  EXPECT_LE((S - S.transpose()).norm(), 1e-12);
  EXPECT_LE((S * S - S).norm(), 1e-12);
  const Vec3 fa = ts.A_f.row(2).transpose();
  EXPECT_LE((Mat3(Mat3::Identity() - S.topLeftCorner<3, 3>()) - fa * fa.transpose()).norm(), 1e-12);
  const double trace_tau = S.bottomRightCorner<3, 3>().trace(), coupling = S.topRightCorner<3, 3>().norm();
  EXPECT_NEAR(trace_tau, 2, 1e-12);
  EXPECT_EQ(coupling, 0);
  ts.Sigma_f[0] = 0.5;
  EXPECT_THROW(selectionMatrix(ts), Error);
}

// The T-23 task on a wall inclined by 30°: K_f with z_f = n, Σ_f = diag(1, 1, 0), so S̃ = n nᵀ
// over the planar task; 20 N along n while the TCP slides along the wall.
TEST(Opspace, ConstrainedInclinedWallWithRotatedTaskFrame) {
  Wall w;
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const Vec3 n(c, s, 0), tangent(-s, c, 0), xE(1.2, 0.6, 0);
  w.planes[0].normal = n;
  w.planes[0].point = xE;
  TaskSpec ts;
  ts.A_f.row(0) = tangent.transpose();
  ts.A_f.row(1) = Vec3::UnitZ().transpose();
  ts.A_f.row(2) = n.transpose();
  ts.Sigma_f = Vec3(1, 1, 0);
  OpspaceForceGains f = w.forceGains();
  f.S = selectionMatrix(ts).topLeftCorner<2, 2>();
  f.F_a = 20 * n.head<2>();
  const Reference ref(2, [=](double t, VecX& x, VecX& xd, VecX& xdd) {
    x = (xE + 0.05 * std::sin(t) * tangent).head<2>();
    xd = (0.05 * std::cos(t) * tangent).head<2>();
    xdd = (-0.05 * std::sin(t) * tangent).head<2>();
  }, 6);
  OpspaceConstrained ctl(w.arm, planarTask(), ref, motionGains(2, 100, 20), f, w.planes);
  SimulationOptions o = ctltest::rk4(6, 2e-4, 2e-4);
  o.environment = w.planes;
  const SimulationResult r = simulate(w.arm, ctl, w.in, o);
  ASSERT_TRUE(r.ok()) << r.message;
  const Eigen::Index last = r.log.size() - 1;
  EXPECT_LE(std::abs(Vec3(r.log.force.row(last).transpose()).dot(n) - 20), 1e-3);
  const Vec3 p = forwardKinematics<double>(w.arm, r.q_final).p;
  EXPECT_LE(std::abs((p - xE).dot(tangent) - 0.05 * std::sin(6.0)), 1e-5);
}

// Free motion (6.86)–(6.88) with the exact model: each task coordinate follows
// ë + 20ė + 100e = 0, e = (e0 + (ė0 + 10 e0) t) e^{−10t}, decoupled; only the zero-order hold
// deviates, in proportion to T_s.
TEST(Opspace, FreeMotionFollowsTheDecoupledErrorModel) {
  const Robot arm = ctltest::refArm2();
  const Reference ref(2, [](double t, VecX& x, VecX& xd, VecX& xdd) {
    x << 1.2 + 0.2 * std::cos(t), 0.6 + 0.2 * std::sin(t);
    xd << -0.2 * std::sin(t), 0.2 * std::cos(t);
    xdd << -0.2 * std::cos(t), -0.2 * std::sin(t);
  }, 2);
  SimulationInput in;
  in.q0 = arm2Ik(1.35, 0.58);  // e0 = (0.05, 0.02)
  in.qd0 = VecX::Zero(2);
  const Eigen::Vector2d e0(0.05, 0.02), ed0(0, 0.2);  // ė0 = ẋ_a(0) − J q̇0
  double previous = 0;
  for (double Ts : {1e-3, 1e-4}) {
    OpspaceFree c(arm, planarTask(), ref, motionGains(2, 100, 20));
    const SimulationResult r = simulate(arm, c, in, ctltest::rk4(2, Ts, Ts));
    ASSERT_TRUE(r.ok()) << r.message;
    double worst = 0;
    VecX xa(2), xda(2), xdda(2);
    for (Eigen::Index k = 0; k < r.log.size(); ++k) {
      const double t = r.log.t[k];
      ref.evaluate(t, xa, xda, xdda);
      const VecX e = xa - forwardKinematics<double>(arm, VecX(r.log.q.row(k).transpose())).p.head<2>();
      const VecX model = (e0 + (ed0 + 10 * e0) * t) * std::exp(-10 * t);
      worst = std::max(worst, (e - model).cwiseAbs().maxCoeff());
    }
    if (Ts == 1e-3) EXPECT_LE(worst, 1e-3);
    else EXPECT_LE(worst, 0.15 * previous);  // first order in T_s
    previous = worst;
  }
  EXPECT_LE(previous, 1e-4);
}

// T-25: goal-only motion of REF-ARM2 from rest at the TCP (1.15, 0.6) to (0.2, 1.5) with
// v_max = 0.5, K_P = 100, K_V = 20, exact model, 5 s: a straight line at ≤ v_max, then the goal.
struct GoalOnlyRun {
  double max_speed = 0, max_dev = 0, final_distance = 0;
  SimulationResult r;
};

GoalOnlyRun goalOnlyT25(const SimulationOptions& o) {
  const Robot arm = ctltest::refArm2();
  const Eigen::Vector2d goal(0.2, 1.5), x0(1.15, 0.6);
  OpspaceMotionGains g = motionGains(2, 100, 20);
  g.v_max = 0.5;
  SimulationInput in;
  in.q0 = arm2Ik(x0.x(), x0.y());
  in.qd0 = VecX::Zero(2);
  const Eigen::Vector2d d = (goal - x0).normalized();
  OpspaceFree c(arm, planarTask(), ctltest::constant(goal, 5), g);
  GoalOnlyRun run;
  run.r = simulate(arm, c, in, o);
  EXPECT_TRUE(run.r.ok()) << run.r.message;
  for (Eigen::Index k = 0; k < run.r.log.size(); ++k) {
    const VecX q = run.r.log.q.row(k).transpose(), qd = run.r.log.qd.row(k).transpose();
    const Eigen::Vector2d x = forwardKinematics<double>(arm, q).p.head<2>();
    const Eigen::Vector2d v = jacobian<double>(arm, q, JacobianFrame::World).topRows(2) * qd;
    run.max_speed = std::max(run.max_speed, v.norm());
    const Eigen::Vector2d dx = x - x0;
    run.max_dev = std::max(run.max_dev, (dx - dx.dot(d) * d).norm());
  }
  run.final_distance = (goal - forwardKinematics<double>(arm, run.r.q_final).p.head<2>()).norm();
  EXPECT_GT(run.max_speed, 0.5 * (1 - 1e-3));  // the limit is reached (cruise phase)
  EXPECT_LT(run.final_distance, 1e-6);
  return run;
}

// Sampled: the simulator holds the torque over T_s, which adds a deviation of first order in T_s
// (checked here: 1 ms → 0.1 ms shrinks it ≥ 6×).
TEST(Opspace, GoalOnlyStraightLineT25) {
  const GoalOnlyRun coarse = goalOnlyT25(ctltest::rk4(5, 1e-3, 1e-3)), fine = goalOnlyT25(ctltest::rk4(5, 1e-4, 1e-4));
  const double over_coarse = coarse.max_speed / 0.5 - 1, over_fine = fine.max_speed / 0.5 - 1;
  EXPECT_LE(fine.max_dev, coarse.max_dev / 6);
  EXPECT_LE(over_fine, std::max(over_coarse / 6, 1e-6));
  EXPECT_LE(fine.max_dev, 2e-5);
  EXPECT_LE(over_fine, 5e-5);
}

// As the spec states it (§7.6 common setup: RK4 0.2 ms, continuous evaluation): with the
// controller evaluated at every RK4 stage the closed loop is the continuous law: speed within
// v_max(1 + 1e−6), the TCP within 1e−6 m of the straight line, the goal reached to 1e−6 m.
TEST(Opspace, GoalOnlyStraightLineT25Continuous) {
  SimulationOptions o = ctltest::rk4(5, 2e-4, 2e-4);
  o.evaluation = ControllerEvaluation::Continuous;
  const GoalOnlyRun run = goalOnlyT25(o);
  EXPECT_EQ(run.r.summary.controller_calls, 4 * run.r.summary.steps + run.r.log.size());  // every stage + every log row
  EXPECT_LE(run.max_speed, 0.5 * (1 + 1e-6));
  EXPECT_LT(run.max_dev, 1e-6);
  std::printf("T-25 continuous: max speed - v_max = %.3e m/s, line deviation %.3e m\n", run.max_speed - 0.5, run.max_dev);
}

// (6.123) on the PUMA 560 with a position-only task (3 of 6 DoF), friction neglected, set
// point: the self-motion started in the null space (J q̇0 = 0) decays under the null-space
// damping (D > 0, (6.124)–(6.126)) but persists without it ((6.117)–(6.118), k_v,stab → 0),
// and the task error follows (6.88) as in free motion (null-space torques cause no ẍ).
TEST(Opspace, RedundantNullSpaceMotionIsDamped) {
  const Robot puma = loadRobot("puma560");
  VecX q0(6);
  q0 << 0.1, -0.7, 1.4, 0.2, 0.6, -0.1;
  TaskSpace task;
  task.rows = {0, 1, 2};
  const Vec3 p0 = forwardKinematics<double>(puma, q0).p;
  const Vec3 e0(0.01, -0.02, 0.015);
  const VecX goal = p0 + e0;
  const MatX J = jacobian<double>(puma, q0, JacobianFrame::World).topRows(3);
  const VecX qd0 = (MatX::Identity(6, 6) - J.completeOrthogonalDecomposition().pseudoInverse() * J) *
                   (VecX(6) << 0.3, -0.2, 0.4, 1.0, -0.8, 0.6).finished();  // J q̇0 = 0
  ASSERT_GT(qd0.norm(), 0.5);
  DynamicsOptions terms;
  terms.friction = false;
  SimulationOptions o = ctltest::rk4(2, 2e-4, 2e-4);
  o.dynamics = terms;
  SimulationInput in;
  in.q0 = q0;
  in.qd0 = qd0;
  auto run = [&](double kv_stab) {
    OpspaceRedundant c(puma, task, ctltest::constant(goal, 2), motionGains(3, 100, 20), kv_stab, {}, terms);
    return simulate(puma, c, in, o);
  };
  const SimulationResult r = run(10.0);
  ASSERT_TRUE(r.ok()) << r.message;
  double worst = 0;
  for (Eigen::Index k = 0; k < r.log.size(); ++k) {
    const Vec3 e = goal - forwardKinematics<double>(puma, VecX(r.log.q.row(k).transpose())).p;
    const double t = r.log.t[k];
    worst = std::max(worst, (e - e0 * (1 + 10 * t) * std::exp(-10 * t)).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, 1e-4);  // task error as in free motion (sampling only)
  const Eigen::Index last = r.log.size() - 1;
  EXPECT_LT(r.log.qd.row(last).norm(), 1e-6 * qd0.norm());  // self-motion damped: e^{−k_v,stab t}
  const SimulationResult undamped = run(1e-9);
  ASSERT_TRUE(undamped.ok()) << undamped.message;
  EXPECT_GT(undamped.log.qd.row(last).norm(), 0.1 * qd0.norm());
}

// Singular region (6.128): the reference leaves the workspace (r = 2.05 > l1 + l2) and
// returns. Without the handling Ĥ* inverts the vanishing singular value and the torques blow
// up; with D_ε = {|det J| ≤ 0.2} the radial direction is damped and the robot is moved out
// along the singular direction, the torques stay bounded and tracking resumes after the
// reference is back inside.
TEST(Opspace, SingularRegionKeepsTorquesBounded) {
  const Robot arm = ctltest::refArm2();
  const double th = 0.5;
  const Reference ref(2, [th](double t, VecX& x, VecX& xd, VecX& xdd) {
    const double w = M_PI / 2, s = t < 2 ? 0.45 * std::sin(w * t) : 0.0, sd = t < 2 ? 0.45 * w * std::cos(w * t) : 0.0,
                 sdd = t < 2 ? -0.45 * w * w * std::sin(w * t) : 0.0;
    x << (1.6 + s) * std::cos(th), (1.6 + s) * std::sin(th);
    xd << sd * std::cos(th), sd * std::sin(th);
    xdd << sdd * std::cos(th), sdd * std::sin(th);
  }, 4);
  SimulationInput in;
  in.q0 = arm2Ik(1.6 * std::cos(th), 1.6 * std::sin(th));
  in.qd0 = VecX::Zero(2);
  auto run = [&](OpspaceSingularRegion sr) {
    OpspaceFree c(arm, planarTask(), ref, motionGains(2, 100, 20), sr);
    return simulate(arm, c, in, ctltest::rk4(4, 1e-3, 1e-4));
  };
  const SimulationResult handled = run({0.2, 50});
  ASSERT_TRUE(handled.ok()) << handled.message;
  const double tau_max = handled.log.tau.cwiseAbs().maxCoeff();
  EXPECT_LT(tau_max, 100);
  EXPECT_GT(handled.log.q.col(1).minCoeff(), 0);  // stays on the q2 > 0 branch
  VecX xa(2), xda(2), xdda(2);
  ref.evaluate(4, xa, xda, xdda);
  EXPECT_LT((xa - forwardKinematics<double>(arm, handled.q_final).p.head<2>()).norm(), 1e-3);
  const SimulationResult raw = run({});
  EXPECT_TRUE(!raw.ok() || raw.log.tau.cwiseAbs().maxCoeff() > 10 * tau_max);
}

TEST(Opspace, RejectsBadSetups) {
  const Wall w;
  const Robot& arm = w.arm;
  TaskSpace one;
  one.rows = {0};
  EXPECT_THROW(OpspaceFree(arm, one, ctltest::constant(VecX::Zero(1), 1), motionGains(1, 1, 1)), Error);  // not square
  EXPECT_THROW(OpspaceRedundant(arm, planarTask(), w.ref, motionGains(2, 1, 1), 1.0), Error);  // not redundant
  EXPECT_THROW(OpspaceRedundant(arm, one, ctltest::constant(VecX::Zero(1), 1), motionGains(1, 1, 1), 0.0), Error);
  EXPECT_THROW(OpspaceFree(arm, planarTask(), w.ref, motionGains(2, -1, 1)), Error);
  EXPECT_THROW(OpspaceFree(arm, planarTask(), w.ref, motionGains(2, 1, 1), {0.1, 0}), Error);  // kv_stab missing
  OpspaceForceGains f = w.forceGains();
  f.S(0, 0) = 0.5;
  EXPECT_THROW(OpspaceConstrained(arm, planarTask(), w.ref, motionGains(2, 1, 1), f, w.planes), Error);
}

}  // namespace
}  // namespace trajkit

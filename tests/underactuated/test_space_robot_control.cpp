// Controllers of spec/60 §5 (the §5.3 regression case: PFL and underactuated Wen–Bayard from a
// consistent and an offset start), the task-space laws, and the fully actuated Wen–Bayard law.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "trajkit/core/error.hpp"
#include "trajkit/underactuated/simulate.hpp"

namespace trajkit::underactuated {
namespace {

auto robot() { return std::make_shared<const PlanarFreeFloating2Link>(); }

SpaceSimulationResult runJointCase(ActuatedLaw law, const Vec3d& q0, int steps = 8000) {
  auto r = robot();
  auto path = std::make_shared<const RampPath>(Vec2(0, 0), Vec2(1, -0.5), M_PI);
  auto ref = std::make_shared<const JointMomentumReference>(r, path, r->angularMomentum(q0, Vec3d::Zero()));
  const MomentumTrackingController c(r, ref, law, 25 * Mat2::Identity(), 10 * Mat2::Identity());
  return simulate(*r, c, q0, Vec3d::Zero(), {M_PI, steps, 100});
}

TEST(SpaceRobotControl, ConsistentStartReproducesTheCompletedReference) {
  for (ActuatedLaw law : {ActuatedLaw::CollocatedPfl, ActuatedLaw::UnderactuatedWenBayard}) {
    const SpaceSimulationResult r = runJointCase(law, Vec3d::Zero());
    EXPECT_NEAR(r.q_final[0], -0.356650714, 1e-9);
    EXPECT_NEAR(r.q_final[1], 1.0, 1e-9);
    EXPECT_NEAR(r.q_final[2], -0.5, 1e-9);
    EXPECT_LT(r.qd_final.norm(), 1e-9);
    EXPECT_LT(r.log.momentum.cwiseAbs().maxCoeff(), 1e-12);
    // the integrated base reference equals the actual base angle along the whole run
    EXPECT_LT((r.log.q_desired - r.log.q).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(SpaceRobotControl, OffsetStartLeavesAPersistentBaseError) {
  const SpaceSimulationResult pfl = runJointCase(ActuatedLaw::CollocatedPfl, Vec3d(0, 0.1, 0));
  EXPECT_NEAR(pfl.q_final[0], -0.315341657, 1e-9);
  EXPECT_NEAR(pfl.q_final[1], 1.000000252, 1e-9);
  EXPECT_NEAR(pfl.q_final[2], -0.500000000, 1e-9);
  const double base_error = pfl.q_final[0] - pfl.log.q_desired(pfl.log.q_desired.rows() - 1, 0);
  EXPECT_NEAR(base_error, 0.041309057, 1e-9);
  const SpaceSimulationResult wb = runJointCase(ActuatedLaw::UnderactuatedWenBayard, Vec3d(0, 0.1, 0));
  EXPECT_NEAR(wb.q_final[0], -0.315393464, 1e-9);
  EXPECT_NEAR(wb.q_final[1], 1.000149831, 1e-9);
  EXPECT_NEAR(wb.q_final[2], -0.499946595, 1e-9);
}

TEST(SpaceRobotControl, ReferenceAccelerationIsTheDerivativeOfTheMomentumRate) {
  // §5.3 step 2: q̈0_d from row 0 must match the time derivative of q̇0_d.
  auto r = robot();
  auto path = std::make_shared<const RampPath>(Vec2(0.2, -0.1), Vec2(1, -0.5), 2.0);
  const JointMomentumReference ref(r, path, 0.7);
  VecX zdot;
  const VecX z = VecX::Constant(1, 0.3);
  const double t = 0.8, h = 1e-5;
  const CompletedReference c = ref.evaluate(t, z, zdot);
  const double fd = (ref.evaluate(t + h, z, zdot).qd[0] - ref.evaluate(t - h, z, zdot).qd[0]) / (2 * h);
  EXPECT_NEAR(c.qdd[0], fd, 1e-8);
  EXPECT_NEAR(r->angularMomentum(c.q, c.qd), 0.7, 1e-12);
}

TEST(SpaceRobotControl, EndEffectorPathWithMomentumRegulatedBase) {
  // A straight end-effector segment from the start pose: the reference joints are integrated
  // through J* with L0 conserved; PFL tracks them and the end effector follows the path.
  auto r = robot();
  const Vec3d q0(0, 0.6, -1.2);
  const Vec2 p0 = r->endEffector(q0);
  auto path = std::make_shared<const RampPath>(p0, p0 + Vec2(-0.3, 0.2), 3.0);
  auto ref = std::make_shared<const TaskMomentumReference>(r, path, 0.0);
  const MomentumTrackingController c(r, ref, ActuatedLaw::CollocatedPfl, 25 * Mat2::Identity(), 10 * Mat2::Identity());
  const SpaceSimulationResult s = simulate(*r, c, q0, Vec3d::Zero(), {3.0, 3000, 10});
  EXPECT_LT((s.log.ee - s.log.ee_desired).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((r->endEffector(s.q_final) - (p0 + Vec2(-0.3, 0.2))).norm(), 1e-9);
  EXPECT_LT(s.max_momentum_drift, 1e-12);
}

TEST(SpaceRobotControl, TaskSpaceDecouplingConvergesFromAnOffset) {
  // ë + K_D ė + K_P e = 0 exactly: from an initial EE error e0 at rest with K_P = 25, K_D = 10
  // (critically damped, double pole −5), e(t) = e0 (1 + 5t) e^{−5t}.
  auto r = robot();
  const Vec3d q0(0, 0.6, -1.2);
  const Vec2 p0 = r->endEffector(q0), e0(0.02, -0.01);
  auto hold = std::make_shared<const RampPath>(p0 + e0, p0 + e0, 1.0);
  const TaskSpaceDecouplingController c(r, hold, 25 * Mat2::Identity(), 10 * Mat2::Identity());
  const SpaceSimulationResult s = simulate(*r, c, q0, Vec3d::Zero(), {2.0, 4000, 4000});
  const double t = 2.0;
  const Vec2 e = p0 + e0 - r->endEffector(s.q_final);
  EXPECT_LT((e - e0 * (1 + 5 * t) * std::exp(-5 * t)).norm(), 1e-9);
  EXPECT_LT(s.max_momentum_drift, 1e-12);
}

TEST(SpaceRobotControl, SingularGeneralisedJacobianIsANumericalFailureNamingTheTime) {
  // A stretched arm (q2 = 0) cannot move its end effector radially outward.
  auto r = robot();
  const Vec3d q0(0, 0.3, 0.05);
  const Vec2 p0 = r->endEffector(q0);
  auto path = std::make_shared<const RampPath>(p0, p0 * 1.5, 1.0);
  auto ref = std::make_shared<const TaskMomentumReference>(r, path, 0.0, 1e-3);
  const MomentumTrackingController c(r, ref, ActuatedLaw::CollocatedPfl, 25 * Mat2::Identity(), 10 * Mat2::Identity());
  try {
    simulate(*r, c, q0, Vec3d::Zero(), {1.0, 1000, 10});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Numerical);
    EXPECT_NE(std::string(e.what()).find("unreachable at t = "), std::string::npos) << e.what();
  }
}

TEST(SpaceRobotControl, FullyActuatedWenBayardConverges) {
  // (2.14) needs u ∈ ℝ³: give the base a thruster torque (H = I) and track a smooth q_d(t).
  const PlanarFreeFloating2Link r;
  FullyActuatedModel m{[&](const VecX& q) { return MatX(r.massMatrix(q)); },
                       [&](const VecX& q, const VecX& qd) { return VecX(r.coriolisVector(q, qd)); }};
  auto qd_of = [](double t, Vec3d& q, Vec3d& v, Vec3d& a) {
    q << 0.3 * std::sin(t), 0.5 * (1 - std::cos(t)), -0.2 * std::sin(2 * t);
    v << 0.3 * std::cos(t), 0.5 * std::sin(t), -0.4 * std::cos(2 * t);
    a << -0.3 * std::sin(t), 0.5 * std::cos(t), 0.8 * std::sin(2 * t);
  };
  // Gains that make the slowest error mode about e^{−3t} over the whole inertia range of M.
  const MatX P = 900 * MatX::Identity(3, 3), D = 300 * MatX::Identity(3, 3);
  Vec3d q(0.1, -0.1, 0.1), v = Vec3d::Zero();
  const double h = 1e-3;
  auto f = [&](double t, const Vec3d& x, const Vec3d& xd, Vec3d& acc) {
    Vec3d a, b, c;
    qd_of(t, a, b, c);
    const VecX u = wenBayardControl(m, x, xd, a, b, c, P, D);
    acc = r.massMatrix(x).llt().solve(u - r.coriolisVector(x, xd));
  };
  for (int k = 0; k < 6000; ++k) {  // classical RK4 on (q, q̇) to t = 6
    const double t = k * h;
    Vec3d a1, a2, a3, a4;
    const Vec3d v1 = v;
    f(t, q, v1, a1);
    const Vec3d v2 = v + h / 2 * a1;
    f(t + h / 2, q + h / 2 * v1, v2, a2);
    const Vec3d v3 = v + h / 2 * a2;
    f(t + h / 2, q + h / 2 * v2, v3, a3);
    const Vec3d v4 = v + h * a3;
    f(t + h, q + h * v3, v4, a4);
    q += h / 6 * (v1 + 2 * v2 + 2 * v3 + v4);
    v += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
  }
  Vec3d qd_, vd_, ad_;
  qd_of(6.0, qd_, vd_, ad_);
  EXPECT_LT((q - qd_).norm(), 1e-6);
}

}  // namespace
}  // namespace trajkit::underactuated

// Implicit stiffness / impedance and hybrid position/force control against a wall
// (spec/40 §3.4–3.5, §7.6 T-20…T-22): REF-ARM2 with gravity, wall x = 1.2 m (normal +x),
// K_E = 5000 N/m, start at the TCP (1.15, 0.6).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "trajkit/core/error.hpp"

#include "control_test_setup.hpp"
#include "sim_test_robots.hpp"
#include "trajkit/control/force_control.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/kinematics/forward.hpp"

namespace trajkit {
namespace {

using ctltest::Wall;

TEST(Force, StartPoseIsTheSpecsT20) {
  const Wall w;
  const Frame T = forwardKinematics<double>(w.arm, w.in.q0);
  EXPECT_NEAR(T.p.x(), 1.15, 1e-6);
  EXPECT_NEAR(T.p.y(), 0.6, 1e-6);
}

TEST(Force, EnvironmentForceIsUnilateral) {
  const std::vector<ContactPlane> planes = Wall().planes;
  EXPECT_EQ(environmentForce(planes, Vec3(1.1, 0, 0), Vec3(1, 0, 0)), Vec3::Zero());
  EXPECT_NEAR(environmentForce(planes, Vec3(1.21, 0, 0), Vec3::Zero()).x(), -50, 1e-9);
}

// T-20: static contact x* = (K_p + K_E)⁻¹(K_p x_a + K_E x_E) = 1.2045455, F_x = 22.727273 N.
TEST(Force, ImpedanceStaticContactT20) {
  const Wall w;
  Impedance c(w.arm, w.task, ctltest::constant(Eigen::Vector2d(1.25, 0.6), 3), VecX::Constant(2, 500), VecX::Constant(2, 50));
  const SimulationResult r = simulate(w.arm, c, w.in, w.options(3, true));
  ASSERT_TRUE(r.ok()) << r.message;
  const Frame T = forwardKinematics<double>(w.arm, r.q_final);
  EXPECT_NEAR(T.p.x(), 1.2045455, 1e-4 * 1.2);
  EXPECT_NEAR(T.p.y(), 0.6, 1e-4);
  const Eigen::Index last = r.log.size() - 1;
  EXPECT_NEAR(r.log.force(last, 0), 22.727273, 1e-4 * 22.7);
  EXPECT_NEAR(r.log.force(last, 1), 0, 1e-9);
}

// T-21: in free space V = ½q̇ᵀHq̇ + ½eᵀK_p e (6.62) is non-increasing (up to the sampling
// error of the held torque) and x → x_a; an under-estimated gravity leaves an offset.
TEST(Force, ImpedanceFreeSpaceLyapunovT21) {
  const Wall w;
  const Eigen::Vector2d xa(1.0, 0.8);
  Impedance c(w.arm, w.task, ctltest::constant(xa, 3), VecX::Constant(2, 500), VecX::Constant(2, 50));
  const SimulationResult r = simulate(w.arm, c, w.in, w.options(3, false));
  ASSERT_TRUE(r.ok());
  double maxInc = 0, Vprev = 0;
  for (Eigen::Index k = 0; k < r.log.size(); ++k) {
    const VecX q = r.log.q.row(k).transpose(), qd = r.log.qd.row(k).transpose();
    const Vec3 p = forwardKinematics<double>(w.arm, q).p;
    const Eigen::Vector2d e = xa - p.head<2>();
    const double V = 0.5 * qd.dot(crba<double>(w.arm, q) * qd) + 0.5 * 500 * e.squaredNorm();
    if (k) maxInc = std::max(maxInc, V - Vprev);
    Vprev = V;
  }
  EXPECT_LE(maxInc, 1e-3);
  EXPECT_LE((xa - forwardKinematics<double>(w.arm, r.q_final).p.head<2>()).norm(), 1e-6);

  Robot light = w.arm;
  light.gravity *= 0.9;  // ĥ_g = 0.9 g
  Impedance c2(light, w.task, ctltest::constant(xa, 3), VecX::Constant(2, 500), VecX::Constant(2, 50));
  const SimulationResult r2 = simulate(w.arm, c2, w.in, w.options(3, false));
  EXPECT_GT((xa - forwardKinematics<double>(w.arm, r2.q_final).p.head<2>()).norm(), 1e-3);
}

// T-22: S = diag(0, 1): force 20 N along x against the wall, y tracks 0.6 + 0.05 sin t.
TEST(Force, HybridPositionForceT22) {
  const Wall w;
  const Reference ref = ctltest::alongTheWall();
  HybridGains g;
  g.S = Eigen::Vector2d(0, 1);
  g.KP = VecX::Constant(2, 400);
  g.KD = VecX::Constant(2, 40);
  g.KI = VecX::Zero(2);
  g.KPF = VecX::Constant(2, 0.5);
  g.KIF = VecX::Constant(2, 20);
  g.lim = VecX::Constant(2, 50);
  g.Kvf = VecX::Constant(2, 50);
  g.F_a = Eigen::Vector2d(20, 0);
  HybridPositionForce c(w.arm, w.task, ref, g, w.planes);
  const SimulationResult r = simulate(w.arm, c, w.in, w.options(6, true));
  ASSERT_TRUE(r.ok()) << r.message;
  const Eigen::Index last = r.log.size() - 1;
  EXPECT_LE(std::abs(r.log.force(last, 0) - 20), 0.05);
  const Frame T = forwardKinematics<double>(w.arm, r.q_final);
  EXPECT_LE(std::abs(0.6 + 0.05 * std::sin(6.0) - T.p.y()), 1e-3);
}

TEST(Force, RejectsBadSetups) {
  const Wall w;
  const Reference ref = ctltest::constant(Eigen::Vector2d(1, 1), 1);
  EXPECT_THROW(Impedance(w.arm, w.task, ref, VecX::Constant(3, 1), VecX::Constant(2, 1)), Error);
  EXPECT_THROW(Impedance(w.arm, w.task, ctltest::constant(VecX::Zero(3), 1), VecX::Constant(2, 1), VecX::Constant(2, 1)), Error);
  HybridGains g;
  g.S = Eigen::Vector2d(0.5, 1);
  EXPECT_THROW(HybridPositionForce(w.arm, w.task, ref, g, w.planes), Error);
}

// Implicit stiffness (6.60) on puma560 against a wall, the set-up of
// problems/control/puma560_stiffness_wall: all six task axes, start at rest at a pose away from the
// shoulder and elbow singularities (tool axis +x), wall 1 cm ahead (K_E = 20000 N/m), x_a 1 cm
// behind it. (6.60) has no damping term; the robot's viscous friction C_s = G²B of (6.59) is the
// damping of (6.66). Coulomb friction is removed (its stiction would hold the tool off).
struct PumaWall {
  Robot arm = simtest::puma560();
  TaskSpace task;
  std::vector<ContactPlane> planes;
  SimulationInput in;
  Frame T0;
  Vec3 xa;
  static constexpr double KE = 20000, Kp = 2000;
  PumaWall() {
    for (Actuator& a : arm.actuators) a.Tc_pos = a.Tc_neg = 0;
    in.q0 = (VecX(6) << 0, 0.6, 3.14159, 0, 0.9708, 0).finished();
    in.qd0 = VecX::Zero(6);
    T0 = forwardKinematics<double>(arm, in.q0);
    task.rows = {0, 1, 2, 3, 4, 5};
    task.R_a = T0.R;
    ContactPlane c;
    c.normal = Vec3::UnitX();
    c.point = T0.p + Vec3(0.01, 0, 0);
    c.stiffness = KE;
    planes = {c};
    xa = T0.p + Vec3(0.02, 0, 0);
  }
  SimulationResult run(const Robot& model, const Robot& plant, double duration) const {
    VecX x(6);
    x << xa, 0, 0, 0;
    Impedance law(model, task, ctltest::constant(x, duration), (VecX(6) << Kp, Kp, Kp, 50, 50, 50).finished(), VecX::Zero(6));
    SimulationOptions o = ctltest::rk4(duration, 1e-3, 5e-4);  // step 5e-4: F error 9e-6 N (the problem, 1e-4: 8.5e-6 N)
    o.environment = planes;
    return simulate(plant, law, in, o);
  }
};

// Static contact (spec/40 §3.4): at rest K_p (x_a − x*) = K_E (x* − x_E), so x* − x_E = K_p/(K_p + K_E)·1 cm
// and F = K_E (x* − x_E) = 18.181818 N; the tangential axes and the orientation stay at the reference.
TEST(Force, StiffnessStaticContactPuma560) {
  const PumaWall w;
  ASSERT_GT(w.T0.R.col(2).x(), 1 - 1e-6);  // the tool points into the wall
  const SimulationResult r = w.run(w.arm, w.arm, 10);
  ASSERT_TRUE(r.ok()) << r.message;
  const Eigen::Index last = r.log.size() - 1;
  const double F = w.KE * w.Kp / (w.Kp + w.KE) * 0.01;
  EXPECT_NEAR(F, 18.181818, 1e-6);
  RecordProperty("force_error", std::to_string(r.log.force(last, 0) - F));
  RecordProperty("qd_final", std::to_string(r.log.qd.row(last).cwiseAbs().maxCoeff()));
  EXPECT_NEAR(r.log.force(last, 0), F, 1e-5 * F);  // [8.5e-6 N]
  EXPECT_NEAR(r.log.force(last, 1), 0, 1e-12);
  EXPECT_NEAR(r.log.force(last, 2), 0, 1e-12);
  const Frame T = forwardKinematics<double>(w.arm, r.q_final);
  EXPECT_NEAR(T.p.x(), w.planes[0].point.x() + F / w.KE, 1e-7);
  EXPECT_NEAR(T.p.y(), w.xa.y(), 1e-6);
  EXPECT_NEAR(T.p.z(), w.xa.z(), 1e-6);
  EXPECT_LT((T.R - w.T0.R).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT(r.log.qd.row(last).cwiseAbs().maxCoeff(), 1e-4);  // at rest [1.5e-5 rad/s]

  // The check bites: a gravity estimate 1 % low moves the equilibrium off the formula, and
  // without the viscous friction (6.60) leaves the arm ringing against the wall.
  Robot light = w.arm;
  light.gravity *= 0.99;
  const SimulationResult r2 = w.run(light, w.arm, 10);
  ASSERT_TRUE(r2.ok()) << r2.message;
  RecordProperty("force_error_light_gravity", std::to_string(r2.log.force(r2.log.size() - 1, 0) - F));
  EXPECT_GT(std::abs(r2.log.force(r2.log.size() - 1, 0) - F), 1e-3);
  Robot frictionless = w.arm;
  for (Actuator& a : frictionless.actuators) a.B = 0;
  const SimulationResult r3 = w.run(frictionless, frictionless, 3);
  ASSERT_TRUE(r3.ok()) << r3.message;
  RecordProperty("qd_frictionless", std::to_string(r3.log.qd.row(r3.log.size() - 1).cwiseAbs().maxCoeff()));
  EXPECT_GT(r3.log.qd.row(r3.log.size() - 1).cwiseAbs().maxCoeff(), 1e-2);
}

}  // namespace
}  // namespace trajkit

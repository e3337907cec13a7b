// Slotine–Li adaptive control in Cartesian coordinates (spec/40 §4.4, T-29).
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Dense>

#include "control_test_setup.hpp"
#include "trajkit/control/slotine_li_cartesian.hpp"
#include "trajkit/core/axis_angle.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/coriolis.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/regressor.hpp"
#include "trajkit/dynamics/rnea.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/kinematics/motion.hpp"
#include "trajkit/sim/signal_recorder.hpp"

namespace trajkit {
namespace {

double relErr(const VecX& a, const VecX& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1 + b.cwiseAbs().maxCoeff());
}

// tcpJacobianDot: J̇q̇ equals the recursive jacobianDotTimesQdot(World) and J̇ equals the central
// difference of J(q + h q̇) (base rotated, tool offset, rotation rows included).
TEST(SlotineLiCartesian, TcpJacobianDotAgreesWithRecursionAndDifferences) {
  Robot robot = loadRobot("puma560");
  robot.base.R = rotationFromVector<double>(Vec3(0.3, -0.2, 0.5));
  robot.tool.p = Vec3(0.05, -0.02, 0.1);
  std::srand(11);
  for (int trial = 0; trial < 5; ++trial) {
    const VecX q = VecX::Random(6), qd = VecX::Random(6);
    const Mat6X Jd = tcpJacobianDot(robot, q, qd);
    const Vec6 a = jacobianDotTimesQdot<double>(robot, q, qd, JacobianFrame::World);
    EXPECT_LE(relErr(Jd * qd, a), 1e-12);
    const double h = 1e-6;
    const Mat6X fd = (jacobian<double>(robot, VecX(q + h * qd), JacobianFrame::World) -
                      jacobian<double>(robot, VecX(q - h * qd), JacobianFrame::World)) / (2 * h);
    EXPECT_LE((Jd - fd).cwiseAbs().maxCoeff(), 1e-8);
  }
}

// T-29: for random states on REF-ARM2, the Cartesian update (7.49) with Y* = J⁻ᵀY equals the
// joint update (7.39) with q̇_r = J⁻¹ẋ_r, and τ = JᵀF of (7.48d) equals (7.48e) evaluated with
// H, C (Christoffel) and D of crba/coriolis/gravity; the controller computes exactly these.
TEST(SlotineLiCartesian, CartesianAndJointFormsAgreeT29) {
  const Robot arm = ctltest::refArm2();
  const Robot model = withDynamicParameters(arm, 1.3 * dynamicParameters(arm));  // some α̂
  const VecX alpha = dynamicParameters(model);
  const int p = parameterCount(arm);
  DynamicsOptions terms;
  terms.friction = false;
  std::srand(29);
  for (int trial = 0; trial < 10; ++trial) {
    const VecX q = VecX::Random(2) + Eigen::Vector2d(0, 1.5);  // away from the singular q2 = 0
    const VecX qd = VecX::Random(2), xd_r = VecX::Random(2), xdd_r = VecX::Random(2);
    const VecX Gamma = (VecX::Random(p).array() + 1.5).matrix();
    const VecX KD = Eigen::Vector2d(7, 3);
    const MatX J = jacobian<double>(arm, q, JacobianFrame::World).topRows(2);
    const MatX Jd = tcpJacobianDot(arm, q, qd).topRows(2);
    const Eigen::PartialPivLU<MatX> lu(J);
    VecX qd_r, qdd_r;
    fictitiousJointReferences(lu, Jd, xd_r, xdd_r, qd_r, qdd_r);
    DynamicsWorkspace ws(arm);
    RegressorScratch scratch;
    MatX Y(2, p);
    slotineLiRegressor(arm, q, qd, qd_r, qdd_r, ws, scratch, Y, terms);
    const MatX Ystar = J.transpose().fullPivLu().solve(Y);  // (7.50b) Y* = J⁻ᵀ Y
    const VecX xd = J * qd;
    const VecX cartesian = (Ystar.transpose() * (xd_r - xd)).cwiseQuotient(Gamma);  // (7.49)
    const VecX joint = (Y.transpose() * (qd_r - qd)).cwiseQuotient(Gamma);          // (7.39)
    EXPECT_LE(relErr(cartesian, joint), 1e-12);
    // (7.48d) F = Ĥ*ẍ_r + Ĉ*ẋ_r + D̂* + K_D(ẋ_r − ẋ) with K_P = 0, and (7.48e).
    const VecX F = Ystar * alpha + KD.cwiseProduct(xd_r - xd);
    const MatX H = crba<double>(model, q, terms);
    const MatX C = computeCoriolisMatrix<double>(model, q, qd, terms);
    const VecX Jinv_xdr = J.inverse() * xd_r;
    const VecX tau48e = H * J.inverse() * (xdd_r - Jd * Jinv_xdr) + C * Jinv_xdr + computeGravity<double>(model, q) +
                        J.transpose() * KD.cwiseProduct(xd_r - xd);
    EXPECT_LE(relErr(VecX(J.transpose() * F), tau48e), 1e-12);

    // The controller: ẋ_r of (7.48b), s̃ = q̇_r − q̇, and the estimate moves by (7.49) over 1 s.
    const Eigen::Vector2d xa(0.9, 0.7), xda(0.3, -0.2), xdda(-1, 0.5);
    Reference ref(2, [&](double, VecX& x, VecX& v, VecX& a) { x = xa; v = xda; a = xdda; }, 2);
    SlotineLiGains g;
    g.Lambda = Eigen::Vector2d(4, 6);
    g.KD = KD;
    g.Gamma = Gamma;
    TaskSpace task;
    task.rows = {0, 1};
    SlotineLiCartesian c(model, task, ref, g, terms);
    VecX tau(2);
    c.compute(0, q, qd, tau);
    const VecX x = forwardKinematics<double>(arm, q).p.head(2);
    const VecX xdr = xda + g.Lambda.cwiseProduct(xa - x);
    const VecX xddr = xdda + g.Lambda.cwiseProduct(xda - xd);
    EXPECT_LE(relErr(c.xdRef(), xdr), 1e-14);
    EXPECT_LE(relErr(c.xddRef(), xddr), 1e-14);
    fictitiousJointReferences(lu, Jd, xdr, xddr, qd_r, qdd_r);
    slotineLiRegressor(model, q, qd, qd_r, qdd_r, ws, scratch, Y, terms);
    const MatX Ys = J.transpose().fullPivLu().solve(Y);
    const VecX st = J.inverse() * (xdr - xd);  // s̃ = q̇_r − q̇ = J⁻¹(ẋ_r − ẋ)
    EXPECT_LE(relErr(VecX(J.transpose() * (Ys * alpha) + KD.cwiseProduct(st)), VecX(Y * alpha + KD.cwiseProduct(qd_r - qd))), 1e-12);
    EXPECT_LE(relErr(tau, VecX(J.transpose() * (Ys * alpha) + KD.cwiseProduct(st))), 1e-12);  // (7.50c), K̃_P = 0
    c.compute(1, q, qd, tau);
    const VecX rate = (Ys.transpose() * (xdr - xd)).cwiseQuotient(Gamma);  // (7.49)
    EXPECT_LE(relErr(VecX(c.estimate() - alpha), rate), 1e-12);
  }
}

// REF-ARM2 with the 0.5 kg tip payload the model does not know, tracking the circle
// x_a = (1 + 0.2 cos t, 0.8 + 0.2 sin t): adapting from the nominal parameters the Cartesian
// error converges and ends far below the same law with the estimate frozen (Γ → ∞).
struct PayloadRun {
  double finalWindowError;  // max |x_a − x| over the last 2 s
  double maxV_increase, V0, Vend, tMaxInc = 0;
};

PayloadRun runPayload(double gamma, double Ts = 1e-3, double duration = 12) {
  const Robot plant = loadRobot("ref_arm2_payload");
  const Robot model = ctltest::refArm2();
  Reference ref(2, [](double t, VecX& x, VecX& v, VecX& a) {
    x << 1 + 0.2 * std::cos(t), 0.8 + 0.2 * std::sin(t);
    v << -0.2 * std::sin(t), 0.2 * std::cos(t);
    a << -0.2 * std::cos(t), -0.2 * std::sin(t);
  }, 12);
  SlotineLiGains g;
  g.Lambda = VecX::Constant(2, 10);
  g.KD = VecX::Constant(2, 20);
  g.Gamma = VecX::Constant(parameterCount(model), gamma);
  TaskSpace task;
  task.rows = {0, 1};
  SlotineLiCartesian c(model, task, ref, g);
  SignalRecorder rec(c);
  SimulationInput in;
  in.q0 = Eigen::Vector2d(-0.16724672, 1.57334633);  // TCP (1.15, 0.82)
  in.qd0 = VecX::Zero(2);
  const SimulationResult r = simulate(plant, rec, in, ctltest::rk4(duration, Ts, Ts));
  EXPECT_TRUE(r.ok()) << r.message;
  PayloadRun out{0, 0, 0, 0, 0};
  VecX xa(2), v(2), a(2);
  const VecX alpha = dynamicParameters(plant);
  double Vprev = 0;
  for (Eigen::Index k = 0; k + 1 < r.log.size(); ++k) {
    const VecX q = r.log.q.row(k).transpose();
    ref.evaluate(r.log.t[k], xa, v, a);
    if (r.log.t[k] >= 10) out.finalWindowError = std::max(out.finalWindowError, (xa - forwardKinematics<double>(plant, q).p.head(2)).cwiseAbs().maxCoeff());
    const VecX& sig = rec.rows()[static_cast<std::size_t>(k)];
    const VecX s = sig.head(2), at = alpha - sig.tail(alpha.size());
    const double V = 0.5 * s.dot(crba<double>(plant, q) * s) + 0.5 * at.dot(g.Gamma.cwiseProduct(at));  // (7.28), K̃_P = 0
    if (k == 0) out.V0 = V;
    else if (V - Vprev > out.maxV_increase) { out.maxV_increase = V - Vprev; out.tMaxInc = r.log.t[k]; }
    Vprev = out.Vend = V;
  }
  return out;
}

TEST(SlotineLiCartesian, PayloadMismatchTrackingConverges) {
  const PayloadRun adapt = runPayload(0.2), frozen = runPayload(1e30);
  std::printf("max |e| over the last 2 s: adapting %.3e m, frozen estimate %.3e m; V: %.4g -> %.4g, max increase %.2e at t = %.3f s\n",
              adapt.finalWindowError, frozen.finalWindowError, adapt.V0, adapt.Vend, adapt.maxV_increase, adapt.tMaxInc);
  EXPECT_LT(adapt.finalWindowError, 0.1 * frozen.finalWindowError);
  EXPECT_LT(adapt.Vend, 0.25 * adapt.V0);
  // V is non-increasing up to the sampling: the largest per-sample increase (in the first
  // transient) falls from 2.2e-4 V0 at 1 ms to 3e-6 V0 at 0.25 ms.
  const PayloadRun fine = runPayload(0.2, 2.5e-4, 2);
  std::printf("max V increase per sample: %.3e at %.3f s (1 ms), %.3e at %.4f s (0.25 ms)\n", adapt.maxV_increase,
              adapt.tMaxInc, fine.maxV_increase, fine.tMaxInc);
  EXPECT_LE(adapt.maxV_increase, 5e-4 * adapt.V0);
  EXPECT_LE(fine.maxV_increase, 1e-5 * fine.V0);
}

TEST(SlotineLiCartesian, RejectsBadGains) {
  const Robot arm = ctltest::refArm2();
  SlotineLiGains g;
  g.Lambda = VecX::Constant(2, 5);
  g.KD = VecX::Constant(2, 20);
  g.Gamma = VecX::Constant(parameterCount(arm), 1);
  TaskSpace task;
  task.rows = {0, 1, 5};
  const Reference ref3 = ctltest::constant(VecX::Zero(3), 1);
  EXPECT_THROW(SlotineLiCartesian(arm, task, ref3, g), Error);  // J not square
  task.rows = {0, 1};
  const Reference ref2 = ctltest::constant(VecX::Zero(2), 1);
  SlotineLiGains kp = g;
  kp.KP = VecX::Constant(2, 1);
  EXPECT_THROW(SlotineLiCartesian(arm, task, ref2, kp), Error);  // K̃_P = 0
  SlotineLiGains dz = g;
  dz.dead_zone = true;
  EXPECT_THROW(SlotineLiCartesian(arm, task, ref2, dz), Error);  // the dead zone needs phi
}

}  // namespace
}  // namespace trajkit

// Robot sliding-mode control (spec/40 §2.3.5, T-14 style) and RMAC (§2.4, T-15, T-16) on REF-ARM2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/Dense>

#include "trajkit/core/error.hpp"

#include "control_test_setup.hpp"
#include "trajkit/sim/signal_recorder.hpp"
#include "trajkit/control/free_motion.hpp"
#include "trajkit/core/axis_angle.hpp"
#include "trajkit/dynamics/regressor.hpp"
#include "trajkit/kinematics/forward.hpp"

namespace trajkit {
namespace {

// With α̂ = 0.8α and k large enough for the model error, s starts at 0 (5.162c), stays in the
// layer |s_i| ≤ φ_i, and the error stays within the layer's precision |q̃_i| ≤ 2φ_i/λ.
TEST(SlidingRobot, StaysInTheBoundaryLayer) {
  const Robot arm = ctltest::refArm2();
  const Robot estimate = withDynamicParameters(arm, 0.8 * dynamicParameters(arm));
  const Reference ref = ctltest::sinCos(1, 2, 6);
  SlidingRobotGains g;
  g.lambda = 10;
  g.k = VecX::Constant(2, 30);
  g.phi = VecX::Constant(2, 0.5);
  SlidingRobot c(estimate, ref, g);
  SignalRecorder rec(c);
  SimulationInput in;
  in.q0 = Eigen::Vector2d(0, 1);
  in.qd0 = Eigen::Vector2d(1, 0);
  const SimulationResult r = simulate(arm, rec, in, ctltest::rk4(6, 1e-4, 1e-4));
  ASSERT_TRUE(r.ok());
  double maxS = 0, maxRatio = 0;
  VecX a(2), ad(2), add(2);
  for (std::size_t k = 0; k < rec.rows().size(); ++k) {
    maxS = std::max(maxS, rec.rows()[k].cwiseAbs().maxCoeff());
    ref.evaluate(r.log.t[static_cast<Eigen::Index>(k)], a, ad, add);
    maxRatio = std::max(maxRatio, (a - r.log.q.row(static_cast<Eigen::Index>(k)).transpose()).cwiseAbs().maxCoeff() / (2 * 0.5 / 10));
  }
  EXPECT_LE(maxS, 0.5);
  EXPECT_LE(maxRatio, 1.0);
  EXPECT_GT(maxS, 1e-3);  // the model error is visible
  EXPECT_EQ(rec.rows().front().cwiseAbs().maxCoeff(), 0.0);  // s(0) = 0
  const VecX phi = balancedLayer(g);
  EXPECT_DOUBLE_EQ(phi[0], 3.0);
}

// T-15: (5.169) returns t sin φ; the exact extraction returns tφ.
TEST(Rmac, OrientationErrorsT15) {
  std::srand(3);
  for (double phi : {1e-8, 0.01, 0.5, 1.5, 3.0, M_PI - 1e-4}) {
    const Vec3 t = Vec3::Random().normalized();
    const Mat3 R = rotationFromVector<double>(Vec3(Vec3::Random()));
    const Mat3 Ra = rotationFromVector<double>(Vec3(phi * t)) * R;
    const Vec3 approx = 0.5 * (R.col(0).cross(Ra.col(0)) + R.col(1).cross(Ra.col(1)) + R.col(2).cross(Ra.col(2)));
    EXPECT_LE((approx - std::sin(phi) * t).norm(), 1e-12) << phi;
    EXPECT_LE((rotationVector<double>(Mat3(Ra * R.transpose())) - phi * t).norm(), 1e-9) << phi;
  }
}

// T-16: REF-ARM2 tracking x_a = (1 + 0.2 cos t, 0.8 + 0.2 sin t) with RMAC, k1 = 20, k2 = 100,
// the exact model, e(0) = (0.05, −0.02), ė(0) = 0, 2 s; returns the largest deviation of the
// position error from e(0)(1 + 10t)e^{−10t} over the log rows.
double t16Deviation(const SimulationOptions& o, Eigen::Index* rows = nullptr) {
  const Robot arm = ctltest::refArm2();
  TaskSpace task;
  task.rows = {0, 1};
  const Reference ref(2, [](double t, VecX& x, VecX& xd, VecX& xdd) {
    x << 1.0 + 0.2 * std::cos(t), 0.8 + 0.2 * std::sin(t);
    xd << -0.2 * std::sin(t), 0.2 * std::cos(t);
    xdd << -0.2 * std::cos(t), -0.2 * std::sin(t);
  }, 2);
  Rmac c(arm, task, ref, 20, 100);
  // Start with e(0) = (0.05, −0.02), ė(0) = 0: solve the IK for p = x_a(0) − e(0) (q2 > 0 branch).
  const Eigen::Vector2d p(1.2 - 0.05, 0.8 + 0.02);
  const double c2 = (p.squaredNorm() - 2) / 2, q2 = std::acos(c2);
  const double q1 = std::atan2(p.y(), p.x()) - std::atan2(std::sin(q2), 1 + c2);
  SimulationInput in;
  in.q0 = Eigen::Vector2d(q1, q2);
  const MatX J = jacobian<double>(arm, in.q0, JacobianFrame::World).topRows(2);
  in.qd0 = J.lu().solve(Eigen::Vector2d(0, 0.2));  // ẋ(0) = ẋ_a(0)
  const SimulationResult r = simulate(arm, c, in, o);
  EXPECT_TRUE(r.ok()) << r.message;
  if (rows) *rows = r.log.size();
  VecX a(2), ad(2), add(2);
  double worst = 0;
  for (Eigen::Index k = 0; k < r.log.size(); ++k) {
    const double t = r.log.t[k];
    ref.evaluate(t, a, ad, add);
    const Vec3 x = forwardKinematics<double>(arm, VecX(r.log.q.row(k).transpose())).p;
    const Eigen::Vector2d e = a - x.head<2>(), model = Eigen::Vector2d(0.05, -0.02) * (1 + 10 * t) * std::exp(-10 * t);
    worst = std::max(worst, (e - model).cwiseAbs().maxCoeff());
  }
  return worst;
}

// Sampled at 0.1 ms: the deviation is the zero-order hold's error only.
TEST(Rmac, PositionErrorFollowsTheModelT16) {
  EXPECT_LE(t16Deviation(ctltest::rk4(2, 1e-4, 1e-4)), 5e-5);
}

// As the spec states it: continuous evaluation (the law at every RK4 stage), RK4 1 ms; the error
// follows the model to 1e−8 on [0, 2] s.
TEST(Rmac, PositionErrorFollowsTheModelT16Continuous) {
  SimulationOptions o = ctltest::rk4(2, 1e-3, 1e-3);
  o.evaluation = ControllerEvaluation::Continuous;
  Eigen::Index rows = 0;
  const double worst = t16Deviation(o, &rows);
  EXPECT_EQ(rows, 2001);
  EXPECT_LE(worst, 1e-8);
  std::printf("T-16 continuous: worst deviation from the error model %.3e m\n", worst);
}

// Continuous evaluation with the error-controlled Dormand–Prince integrator: the same ODE, so
// the same error model to the integrator's tolerance.
TEST(Rmac, PositionErrorFollowsTheModelT16ContinuousDormandPrince) {
  SimulationOptions o;
  o.duration = 2;
  o.control_period = 1e-3;
  o.abs_tol = o.rel_tol = 1e-11;
  o.evaluation = ControllerEvaluation::Continuous;
  EXPECT_LE(t16Deviation(o), 1e-8);
}

}  // namespace
}  // namespace trajkit

// T-05 (spec/40 §7.2): one REF-SERVO drive on the joint model (5.35) with F* = 0, i.e. the plant
// (D̄ + ν²Θ) q̈ + (ν² f_m + f_gear) q̇ = τ, τ = ν A_m (u − c1 ν q̇), D̄ = 1.5 kg·m², L_r = 0,
// under DecentralizedServo (5.36) sampled at 1e-5 s (zero-order hold, one RK4 step per sample).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "sim_test_robots.hpp"
#include "trajkit/control/decentralized_servo.hpp"

namespace trajkit {
namespace {

const DcMotorParams kRefServo{2e-4, 50, 1e-4, 0.05, 0.05, 0.05, 1};
constexpr double kDbar = 1.5;

ServoDesign refServoDesign() {
  const double Ts = kRefServo.Theta + kDbar / (kRefServo.nu * kRefServo.nu);  // Θ* = Θ0* = Θ*_set
  return designServo(kRefServo, kDbar, 10, Ts, Ts);
}

/// Runs the loop for `duration` from rest at q(0) = 0 and returns e(t) = q_a − q at every sample.
std::vector<double> runServo(const Reference& ref, ServoFeedforward ff, double duration) {
  simtest::Pendulum motorised;  // the controller's model: one joint with the REF-SERVO rotor (no load feedforward used)
  motorised.Jm = kRefServo.Theta;
  motorised.G = kRefServo.nu;
  motorised.B = kRefServo.f_m;
  DecentralizedServo servo(motorised.robot(), ref, {kRefServo}, {refServoDesign()}, VecX::Constant(1, kDbar), ff);
  servo.reset();
  const double Ts = 1e-5, nu = kRefServo.nu;
  const double inertia = kDbar + nu * nu * kRefServo.Theta, friction = nu * nu * kRefServo.f_m + kRefServo.f_gear;
  VecX q = VecX::Zero(1), qd = VecX::Zero(1), tau = VecX::Zero(1), a(1), ad(1), add(1);
  std::vector<double> e;
  const int steps = static_cast<int>(std::lround(duration / Ts));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * Ts;
    ref.evaluate(t, a, ad, add);
    e.push_back(a[0] - q[0]);
    tau.setZero();
    servo.compute(t, q, qd, tau);
    auto qdd = [&](double v) { return (tau[0] - friction * v) / inertia; };
    const double k1x = qd[0], k1v = qdd(qd[0]);
    const double k2x = qd[0] + Ts / 2 * k1v, k2v = qdd(k2x);
    const double k3x = qd[0] + Ts / 2 * k2v, k3v = qdd(k3x);
    const double k4x = qd[0] + Ts * k3v, k4v = qdd(k4x);
    q[0] += Ts / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    qd[0] += Ts / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return e;
}

Reference polynomial(double c1, double c2) {  // q_a = c1 t + c2 t²
  return Reference(1, [c1, c2](double t, VecX& q, VecX& qd, VecX& qdd) {
    q << c1 * t + c2 * t * t;
    qd << c1 + 2 * c2 * t;
    qdd << 2 * c2;
  }, 1);
}

// (a) step 0.1 rad: the critically damped error 0.1(1 + ω0 t)e^{−ω0 t} on [0, 0.3] s.
TEST(DecentralizedServo, StepFollowsTheCriticallyDampedErrorT05a) {
  const Reference step(1, [](double, VecX& q, VecX& qd, VecX& qdd) {
    q << 0.1;
    qd << 0;
    qdd << 0;
  }, 0.3);
  const std::vector<double> e = runServo(step, {}, 0.3);
  const double w0 = refServoDesign().omega0;
  double worst = 0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double t = 1e-5 * static_cast<double>(k);
    worst = std::max(worst, std::abs(e[k] - 0.1 * (1 + w0 * t) * std::exp(-w0 * t)));
  }
  EXPECT_LE(worst, 1e-5);  // [5.8e-6]
}

// (b) ramp 0.5 rad/s: e(1 s) = 0.5/K without feedforward, ~0 with the velocity feedforward (5.53).
TEST(DecentralizedServo, RampErrorIsVelocityOverLoopGainT05b) {
  const double K = refServoDesign().K;
  EXPECT_NEAR(runServo(polynomial(0.5, 0), {}, 1).back(), 0.5 / K, 1e-6);
  EXPECT_NEAR(0.5 / K, 0.0318310, 1e-7);
  ServoFeedforward ff;
  ff.velocity = true;
  EXPECT_LE(std::abs(runServo(polynomial(0.5, 0), ff, 1).back()), 1e-9);
}

// (c) q̈_a = 2 rad/s²: û_v alone leaves 2/ω0², û_v + û_a (5.55) removes it.
TEST(DecentralizedServo, AccelerationFeedforwardT05c) {
  const double w0 = refServoDesign().omega0;
  ServoFeedforward ff;
  ff.velocity = true;
  EXPECT_NEAR(runServo(polynomial(0, 1), ff, 1).back(), 2 / (w0 * w0), 1e-5);
  EXPECT_NEAR(2 / (w0 * w0), 2.0264e-3, 1e-7);
  ff.acceleration = true;
  EXPECT_LE(std::abs(runServo(polynomial(0, 1), ff, 1).back()), 1e-6);  // [3.3e-8]
}

}  // namespace
}  // namespace trajkit

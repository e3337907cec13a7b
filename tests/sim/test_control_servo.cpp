// Decentralized DC-motor servos (spec/40 §2.1): the design numbers T-04 and the load
// feedforward T-06 on REF-ARM2 with two REF-SERVO drives.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "control_test_setup.hpp"
#include "trajkit/control/decentralized_servo.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/io/robot_file.hpp"

namespace trajkit {
namespace {

DcMotorParams refServo() {
  DcMotorParams p;
  p.Theta = 2e-4;
  p.nu = 50;
  p.f_m = 1e-4;
  p.f_gear = 0.05;
  p.c1 = 0.05;
  p.c2 = 0.05;
  p.R = 1;
  return p;
}

TEST(DecentralizedServo, DesignNumbersT04) {
  const DcMotorParams p = refServo();
  const double Ts = p.Theta + 1.5 / (50.0 * 50.0);
  const ServoDesign d = designServo(p, 1.5, 10, Ts, Ts);
  auto rel = [](double a, double b) { return std::abs(a - b) / std::abs(b); };
  EXPECT_LE(rel(d.Theta_star, 8.0e-4), 1e-6);
  EXPECT_LE(rel(d.f, 1.2e-4), 1e-6);
  EXPECT_LE(rel(d.Am, 0.05), 1e-6);
  EXPECT_LE(rel(d.Ae, 789.568352), 1e-6);
  EXPECT_LE(rel(d.G, 1.7771532), 1e-6);
  EXPECT_LE(rel(d.Av, 1.0029096), 1e-6);
  EXPECT_LE(rel(d.Av_impl, 0.9529096), 1e-6);
  EXPECT_LE(rel(d.omega0, 31.415927), 1e-6);
  EXPECT_LE(rel(d.xi, 1.0), 1e-6);
  EXPECT_LE(rel(d.K, 15.707963), 1e-6);
  EXPECT_LE(rel(d.Tv, 0.0159155), 1e-5);
  // A_v fixed for Θ*_set, plant at Θ*: ξ = sqrt(Θ*_set/Θ*).
  const DcMotorParams q = refServo();
  const double Tset = 2 * Ts;
  const ServoDesign e = designServo(q, 1.5, 10, Ts, Tset);
  EXPECT_LE(rel(e.xi, std::sqrt(2.0)), 1e-9);
  EXPECT_THROW(designServo(q, 1.5, -1, Ts, Ts), Error);
}

// T-06: q_a = (0.5 sin t, 1 + 0.5 cos t), matched start; û_v + û_a leaves the coupling error,
// adding the on-line load feedforward û* (5.57) removes it (exact model, L_r = 0); holding û*
// for 30 ms (RT-2) degrades gracefully.
TEST(DecentralizedServo, LoadFeedforwardT06) {
  Robot arm = loadRobot("ref_arm2_servo");
  const Reference ref(2, [](double t, VecX& q, VecX& qd, VecX& qdd) {
    q << 0.5 * std::sin(t), 1 + 0.5 * std::cos(t);
    qd << 0.5 * std::cos(t), -0.5 * std::sin(t);
    qdd << -0.5 * std::sin(t), -0.5 * std::cos(t);
  }, 3);
  DcMotorParams m = refServo();
  m.f_gear = 0;  // the plant's friction is the motor's B only
  const VecX Dbar = Eigen::Vector2d(1.5, 0.3333);
  std::vector<DcMotorParams> motors = {m, m};
  std::vector<ServoDesign> designs;
  for (int i = 0; i < 2; ++i) {
    const double Ts = m.Theta + Dbar[i] / (m.nu * m.nu);
    designs.push_back(designServo(m, Dbar[i], 10, Ts, Ts));
  }
  SimulationInput in;
  in.q0 = Eigen::Vector2d(0, 1.5);
  in.qd0 = Eigen::Vector2d(0.5, 0);
  auto maxError = [&](ServoFeedforward ff) {
    DecentralizedServo c(arm, ref, motors, designs, Dbar, ff);
    SimulationOptions o = ctltest::rk4(3, 1e-4, 1e-4);
    o.dynamics.friction = true;
    const SimulationResult r = simulate(arm, c, in, o);
    EXPECT_TRUE(r.ok());
    VecX a(2), ad(2), add(2);
    double worst = 0;
    for (Eigen::Index k = 0; k < r.log.size(); ++k) {
      ref.evaluate(r.log.t[k], a, ad, add);
      worst = std::max(worst, (a - r.log.q.row(k).transpose()).cwiseAbs().maxCoeff());
    }
    return worst;
  };
  ServoFeedforward ff;
  ff.velocity = ff.acceleration = true;
  const double without = maxError(ff);
  ff.load = true;
  const double with = maxError(ff);
  ff.load_period = 0.03;
  const double held = maxError(ff);
  EXPECT_GT(without, 1e-3);
  EXPECT_LE(with, 1e-5);
  EXPECT_GT(held, with);
  EXPECT_LT(held, without);
}

}  // namespace
}  // namespace trajkit

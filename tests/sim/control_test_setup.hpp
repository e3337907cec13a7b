#pragma once
// Shared set-ups of the closed-loop controller tests (spec/40 §7): REF-ARM2 and analytic
// references.
#include <cmath>

#include "trajkit/control/force_control.hpp"
#include "trajkit/control/reference.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/model/robot.hpp"
#include "trajkit/sim/simulate.hpp"

namespace trajkit::ctltest {

inline Robot refArm2() { return loadRobot("ref_arm2"); }

/// q_a = (sin ω1 t, cos ω2 t) with its derivatives.
inline Reference sinCos(double w1, double w2, double duration) {
  return Reference(2, [w1, w2](double t, VecX& q, VecX& qd, VecX& qdd) {
    q << std::sin(w1 * t), std::cos(w2 * t);
    qd << w1 * std::cos(w1 * t), -w2 * std::sin(w2 * t);
    qdd << -w1 * w1 * std::sin(w1 * t), -w2 * w2 * std::cos(w2 * t);
  }, duration);
}

/// A constant (set-point) reference.
inline Reference constant(const VecX& x, double duration) {
  return Reference(static_cast<int>(x.size()), [x](double, VecX& q, VecX& qd, VecX& qdd) {
    q = x;
    qd.setZero();
    qdd.setZero();
  }, duration);
}

inline SimulationOptions rk4(double duration, double control_period, double step) {
  SimulationOptions o;
  o.duration = duration;
  o.integrator = Integrator::RK4;
  o.control_period = control_period;
  o.step = step;
  return o;
}

/// The wall tasks of spec/40 §7.6 (T-20…T-23): REF-ARM2 with its TCP at (1.15, 0.6), a wall x = 1.2 m
/// (normal +x, K_E = 5000 N/m), task rows x, y.
struct Wall {
  Robot arm = refArm2();
  TaskSpace task;
  std::vector<ContactPlane> planes;
  SimulationInput in;
  Wall() {
    task.rows = {0, 1};
    ContactPlane c;
    c.normal = Vec3::UnitX();
    c.point = Vec3(1.2, 0, 0);
    c.stiffness = 5000;
    planes = {c};
    in.q0 = Eigen::Vector2d(-0.384223, 1.730221);
    in.qd0 = VecX::Zero(2);
  }
  SimulationOptions options(double duration, bool contact) const {
    SimulationOptions o = rk4(duration, 1e-3, 2e-4);
    if (contact) o.environment = planes;
    return o;
  }
};

/// Along the wall: x = 1.2, y = 0.6 + 0.05 sin t (T-22, T-23), 6 s.
inline Reference alongTheWall() {
  return Reference(2, [](double t, VecX& x, VecX& xd, VecX& xdd) {
    x << 1.2, 0.6 + 0.05 * std::sin(t);
    xd << 0, 0.05 * std::cos(t);
    xdd << 0, -0.05 * std::sin(t);
  }, 6);
}

}  // namespace trajkit::ctltest

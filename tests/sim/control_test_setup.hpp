#pragma once
// Shared set-ups of the closed-loop controller tests (spec/40 §7): REF-ARM2 and analytic
// references.
#include <cmath>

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

}  // namespace trajkit::ctltest

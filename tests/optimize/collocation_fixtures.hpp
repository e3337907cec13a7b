#pragma once
// Robots and problems shared by the collocation tests: the 1-DOF double integrator (τ = q̈) and
// the pendulum of spec/70 §O7 (τ = q̈/3 + 4.905 cos q), built from robot-file text.
#include "trajkit/io/robot_file.hpp"
#include "trajkit/optimize/trajectory_optimizer.hpp"

namespace trajkit::optimize::testing {

inline Robot doubleIntegrator() {
  return parseRobot(R"(name: double_integrator
joints:
  - dh: {theta: 0, d: 0, a: 0, alpha: 0}
    link: {mass: 1, com: [0, 0, 0], inertia: [0.5, 0.5, 1]}
)", "double_integrator.yaml");
}

inline Robot pendulum() {
  return parseRobot(R"(name: pendulum
gravity: [0, -9.81, 0]
joints:
  - dh: {theta: 0, d: 0, a: 1, alpha: 0}
    link: {mass: 1, com: [-0.5, 0, 0], inertia: [0, 0.083333333333333329, 0.083333333333333329]}
)", "pendulum.yaml");
}

/// A rest-to-rest problem q0 → q1 with all limits infinite.
inline CollocationProblem restToRest(const Robot& robot, VecX q0, VecX q1) {
  CollocationProblem p;
  p.robot = &robot;
  const int n = robot.dof();
  p.limits = unlimited(n);
  p.start = {std::move(q0), VecX::Zero(n), std::nullopt};
  p.goal = {std::move(q1), VecX::Zero(n), std::nullopt};
  p.objective.normalise = Normalise::None;
  return p;
}

inline VecX vec1(double x) { return VecX::Constant(1, x); }

}  // namespace trajkit::optimize::testing

#pragma once
// Floating-base robot files: the `floating_base:` form of data/robots (the space robot of
// spec/60), read into the underactuated module's parameters.
#include <string>

#include "trajkit/io/problem.hpp"
#include "trajkit/underactuated/space_robot.hpp"

namespace trajkit::io {

struct FloatingBaseRobot {
  std::string name, description;
  underactuated::SpaceRobotParams params;
};

/// A robot map with `floating_base: {model: planar_free_floating_2link, phi0, mass, inertia,
/// length[, input_matrix]}`. BadInput (file:line:column, key) on any error, including
/// non-physical parameters and an input matrix that is not the 3×2 H of spec/60 §1.5.
FloatingBaseRobot parseFloatingBaseRobot(const Value& v);
/// A catalogue name (space_robot) or a robot file path.
FloatingBaseRobot loadFloatingBaseRobot(const std::string& nameOrPath);
/// The problem's `robot:` key: catalogue name, file relative to the problem, or an inline map.
FloatingBaseRobot floatingBaseRobot(const Value& root, const ProblemContext& context);

}  // namespace trajkit::io

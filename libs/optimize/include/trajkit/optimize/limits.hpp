#pragma once
// Joint limits of an optimisation problem as vectors of n (spec/70 §O0, §O2.5), link side.
// Every entry may be ±∞ ("no limit"); τ_min defaults to −τ_max.
#include <string>

#include "trajkit/core/types.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit::optimize {

struct JointLimits {
  VecX q_min, q_max;      ///< q_min ≤ q ≤ q_max (rad or m)
  VecX qd_max;            ///< |q̇_i| ≤ qd_max_i, > 0
  VecX qdd_max;           ///< |q̈_i| ≤ qdd_max_i, > 0
  VecX tau_min, tau_max;  ///< tau_min_i ≤ τ_i ≤ tau_max_i, tau_min < tau_max

  int size() const { return static_cast<int>(q_min.size()); }
};

/// All limits infinite, for n joints.
JointLimits unlimited(int n);

/// The robot file's limits (DHJoint::limits), with tau_min = −tau_max.
JointLimits fromRobot(const Robot& robot);

/// Checks sizes (all n), q_min < q_max, qd_max > 0, qdd_max > 0, tau_max > 0, tau_min < tau_max, no NaN.
/// Throws BadInput naming the limit and the joint (1-based), e.g. "limits.tau_max: joint 2
/// is -3; expected a positive number or null".
void validate(const JointLimits& limits, int n);

}  // namespace trajkit::optimize

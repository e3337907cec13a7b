#pragma once
// Joint-space inertia matrix H(q) by the composite-rigid-body algorithm, O(m²) after an O(m)
// composite pass. Equals H_K of (3.39) and D_ij of (3.61); with options.armature it also
// contains the rotor matrix H^R of (3.131) (diagonal G²Jm and the gyroscopic couplings).
#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// H(q) (symmetric, both triangles filled). Only options.armature is used.
template <class S>
MatXT<S> crba(const Robot& robot, const VecXT<S>& q, const DynamicsOptions& options = {});

/// Allocation-free variant (H is resized only if its size is wrong).
template <class S>
void crba(const Robot& robot, const VecXT<S>& q, DynamicsWorkspaceT<S>& ws, MatXT<S>& H,
          const DynamicsOptions& options = {});

}  // namespace trajkit

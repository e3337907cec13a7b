#pragma once
// Forward dynamics q̈ = H(q)⁻¹ (τ − h(q,q̇) − g(q) − τ_f(q̇))   (2.107), (3.137)
// H by the composite-rigid-body algorithm, the bias by Newton–Euler with q̈ = 0, the solve by
// Cholesky (LLT). Every term follows `options` exactly as in rnea, so
// rnea(q, q̇, forwardDynamics(q, q̇, τ)) == τ.
#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// q̈ for the link-side joint torques τ. Throws BadInput on wrong sizes or non-finite inputs,
/// Numerical when H(q) is not positive definite (e.g. massless links without armature).
VecX forwardDynamics(const Robot& robot, const VecX& q, const VecX& qd, const VecX& tau,
                     const DynamicsOptions& options = {});

/// Same, allocation-free once the workspace has been sized for the robot: writes into qdd
/// (which must not alias q, qd or tau).
void forwardDynamics(const Robot& robot, const VecX& q, const VecX& qd, const VecX& tau,
                     DynamicsWorkspace& ws, VecX& qdd, const DynamicsOptions& options = {});

/// Scalar-templated versions (ceres::Jet via jet.hpp); the double overloads above forward to
/// forwardDynamics<double>.
template <class S>
VecXT<S> forwardDynamics(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd,
                          const VecXT<S>& tau, const DynamicsOptions& options = {});
template <class S>
void forwardDynamics(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd, const VecXT<S>& tau,
                      DynamicsWorkspaceT<S>& ws, VecXT<S>& qdd, const DynamicsOptions& options = {});

}  // namespace trajkit

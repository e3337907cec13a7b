#pragma once
// Definitions for forward_dynamics.hpp; included only by the .cpp files that instantiate them.
#include <type_traits>

#include "trajkit/dynamics/crba.hxx"
#include "trajkit/dynamics/forward_dynamics.hpp"
#include "trajkit/dynamics/rnea.hxx"

namespace trajkit {
namespace dynamics_detail {

/// Solves L Lᵀ x = b in place from the factor of `llt`, by plain forward and back substitution.
/// Eigen 3.4's triangular solves skip a component whose value compares equal to zero, and a
/// ceres::Jet compares by its value only: the derivatives of an exactly zero component — q̈ = 0
/// at an equilibrium, the usual linearisation point — would be dropped (Eigen fixed this only
/// in 5.0, through is_identically_zero; see Drake #17037). Jets therefore solve here.
template <class S>
void cholSolveInPlaceKeepingDerivatives(const Eigen::LLT<MatXT<S>>& llt, VecXT<S>& b) {
  const MatXT<S>& L = llt.matrixLLT();  // lower triangle holds L
  const Eigen::Index n = b.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index k = 0; k < i; ++k) b[i] -= L(i, k) * b[k];
    b[i] /= L(i, i);
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    for (Eigen::Index k = i + 1; k < n; ++k) b[i] -= L(k, i) * b[k];
    b[i] /= L(i, i);
  }
}

}  // namespace dynamics_detail

template <class S>
void forwardDynamics(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd, const VecXT<S>& tau,
                      DynamicsWorkspaceT<S>& ws, VecXT<S>& qdd, const DynamicsOptions& options) {
  using namespace dynamics_detail;
  checkRobot(robot);
  checkVector(robot, q, "q");
  checkVector(robot, qd, "qd");
  checkVector(robot, tau, "tau");
  const int n = robot.dof();
  ws.resize(n);
  qdd.resize(n);
  crbaKernel(robot, q, ws, ws.H, options);
  rneaKernel(robot, q, qd, ws.zero, ws, ws.tmp1, options);  // bias: h_K + h^R + g + τ_f
  ws.llt.compute(ws.H);
  if (ws.llt.info() != Eigen::Success)
    throwNumerical("forward dynamics: the inertia matrix H(q) of robot '" + robot.name +
                   "' is not positive definite (massless links or degenerate joints?)");
  qdd = tau - ws.tmp1;
  if constexpr (std::is_floating_point_v<S>)
    ws.llt.solveInPlace(qdd);
  else
    cholSolveInPlaceKeepingDerivatives(ws.llt, qdd);
  for (int i = 0; i < n; ++i)
    if (!isFiniteScalar(qdd[i]))
      throwNumerical("forward dynamics: non-finite joint acceleration (H(q) of robot '" + robot.name +
                     "' is numerically singular)");
}

template <class S>
VecXT<S> forwardDynamics(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd,
                          const VecXT<S>& tau, const DynamicsOptions& options) {
  DynamicsWorkspaceT<S> ws(robot);
  VecXT<S> qdd(robot.dof());
  forwardDynamics<S>(robot, q, qd, tau, ws, qdd, options);
  return qdd;
}

}  // namespace trajkit

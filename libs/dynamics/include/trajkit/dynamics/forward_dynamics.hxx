#pragma once
// Definitions for forward_dynamics.hpp; included only by the .cpp files that instantiate them.
#include "trajkit/dynamics/crba.hxx"
#include "trajkit/dynamics/forward_dynamics.hpp"
#include "trajkit/dynamics/rnea.hxx"

namespace trajkit {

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
  ws.llt.solveInPlace(qdd);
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

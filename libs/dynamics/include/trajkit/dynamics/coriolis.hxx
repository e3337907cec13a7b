#pragma once
// Definitions for coriolis.hpp; included only by the .cpp files that instantiate them.
#include "trajkit/dynamics/coriolis.hpp"
#include "trajkit/dynamics/rnea.hxx"

namespace trajkit {

template <class S>
void computeCoriolisMatrix(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd,
                           DynamicsWorkspaceT<S>& ws, MatXT<S>& C, const DynamicsOptions& options) {
  using namespace dynamics_detail;
  checkRobot(robot);
  checkVector(robot, q, "q");
  checkVector(robot, qd, "qd");
  const int n = robot.dof();
  ws.resize(n);
  if (C.rows() != n || C.cols() != n) C.resize(n, n);
  const DynamicsOptions velocityOnly{false, options.armature, false};
  VecXT<S>& v = ws.rhs;
  for (int k = 0; k < n; ++k) {
    v = qd;
    v[k] += S(1);
    rneaKernel(robot, q, v, ws.zero, ws, ws.tmp1, velocityOnly);
    v[k] = qd[k] - S(1);
    rneaKernel(robot, q, v, ws.zero, ws, ws.tmp2, velocityOnly);
    C.col(k) = (ws.tmp1 - ws.tmp2) * S(0.25);
  }
}

template <class S>
MatXT<S> computeCoriolisMatrix(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd,
                               const DynamicsOptions& options) {
  DynamicsWorkspaceT<S> ws(robot);
  MatXT<S> C(robot.dof(), robot.dof());
  computeCoriolisMatrix(robot, q, qd, ws, C, options);
  return C;
}

}  // namespace trajkit

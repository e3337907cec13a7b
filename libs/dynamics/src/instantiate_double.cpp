// double instantiations of the scalar-templated dynamics, and the non-template forward
// dynamics overloads the simulator calls.
#include "trajkit/dynamics/detail/instantiate.hpp"

namespace trajkit {

TRAJKIT_INSTANTIATE_DYNAMICS(double)

VecX forwardDynamics(const Robot& robot, const VecX& q, const VecX& qd, const VecX& tau,
                     const DynamicsOptions& options) {
  return forwardDynamics<double>(robot, q, qd, tau, options);
}

void forwardDynamics(const Robot& robot, const VecX& q, const VecX& qd, const VecX& tau,
                     DynamicsWorkspace& ws, VecX& qdd, const DynamicsOptions& options) {
  forwardDynamics<double>(robot, q, qd, tau, ws, qdd, options);
}

}  // namespace trajkit

// Explicit instantiation of the partial velocities and differential operators for double.
#include "trajkit/kinematics/partial_velocities.hxx"

namespace trajkit {

template PartialVelocities partialVelocities<double>(const Robot&, const VecX&, int);
template Mat4 dhTransformDerivative<double>(const DHJoint&, const double&);
template Mat4 differentialOperator<double>(const Robot&, const VecX&, int);
template Mat4 flangeDifferentialOperator<double>(const Robot&, const VecX&, int);

}  // namespace trajkit

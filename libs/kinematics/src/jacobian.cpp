// Explicit instantiation of the Jacobian algorithms for double.
#include "trajkit/kinematics/jacobian.hxx"

namespace trajkit {

template struct KinematicsDataT<double>;
template const Frame& computeLinkFrames<double>(const Robot&, KinematicsData&, const JointRef<double>&);
template Frame computeForwardKinematics<double>(const Robot&, KinematicsData&, const JointRef<double>&);
template void computeJacobian<double>(const Robot&, KinematicsData&, const JointRef<double>&,
                                      JacobianFrame, Mat6X&);
template const Mat6X& computeJacobian<double>(const Robot&, KinematicsData&, const JointRef<double>&,
                                              JacobianFrame);
template Mat6X jacobian<double>(const Robot&, const VecX&, JacobianFrame);
template void changeJacobianFrame<double>(const Robot&, const Frame&, JacobianFrame, Mat6X&);

}  // namespace trajkit

// Explicit instantiation of the link-motion algorithms for double.
#include "trajkit/kinematics/motion.hxx"

namespace trajkit {

template RecursiveKinematics recursiveKinematics<double>(const Robot&, const VecX&, const VecX&, const VecX&,
                                                         const Vec3&);
template LinkMotion directKinematics<double>(const Robot&, const VecX&, const VecX&, const VecX&, int);
template void computeJacobianDot<double>(const Robot&, JacobianDotData&, const JointRef<double>&,
                                         const JointRef<double>&, Mat6X&);
template Mat6X jacobianDot<double>(const Robot&, const VecX&, const VecX&);
template Vec6 jacobianDotTimesQdot<double>(const Robot&, const VecX&, const VecX&, JacobianFrame);

}  // namespace trajkit

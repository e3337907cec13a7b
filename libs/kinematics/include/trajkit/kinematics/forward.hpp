#pragma once
// Forward geometry of a DH chain (spec/10 §4): T_{0,m}(q) = T_{0,1} ⋯ T_{m−1,m}   (1.113)
// and T_{B,E} = T_{B,0} · T_{0,m} · T_{m,E}   (1.114). Each T_{i−1,i} (1.120) is multiplied into
// the running frame by detail::composeJoint (dh_step.hpp): one sincos and 48 flops per joint.
#include <vector>

#include "trajkit/core/error.hpp"
#include "trajkit/kinematics/dh_step.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

inline void checkJointVector(const Robot& robot, Eigen::Index size) {
  if (size != robot.dof())
    throwBadInput("robot '" + robot.name + "' has " + std::to_string(robot.dof()) +
                  " joints, got a joint vector of length " + std::to_string(size));
}

/// T_{0,m}(q): the flange frame in the robot reference frame K_0   (1.113)
template <class S>
FrameT<S> flangeFrame(const Robot& robot, const VecXT<S>& q) {
  checkJointVector(robot, q.size());
  FrameT<S> t;  // T_{0,0} = I
  for (int i = 0; i < robot.dof(); ++i) {
    const DHJoint& j = robot.joints[i];
    detail::composeJoint(t, j, q[i], detail::constantTrig(j), t);  // T_{0,i} = T_{0,i−1} T_{i−1,i}
  }
  return t;
}

/// T_{B,E}(q): the tool frame in the base frame   (1.114). The chain is multiplied into T_{B,0}
/// directly (T_{B,i} = T_{B,i−1} T_{i−1,i}), which saves the product with T_{B,0}.
template <class S>
FrameT<S> forwardKinematics(const Robot& robot, const VecXT<S>& q) {
  checkJointVector(robot, q.size());
  FrameT<S> t = robot.base.cast<S>();
  for (int i = 0; i < robot.dof(); ++i) {
    const DHJoint& j = robot.joints[i];
    detail::composeJoint(t, j, q[i], detail::constantTrig(j), t);
  }
  return t * robot.tool.cast<S>();
}

/// T_{0,i}(q) for i = 0..m (element 0 is the identity)   (1.112)
template <class S>
std::vector<FrameT<S>> linkFrames(const Robot& robot, const VecXT<S>& q) {
  checkJointVector(robot, q.size());
  std::vector<FrameT<S>> frames(robot.dof() + 1);
  for (int i = 0; i < robot.dof(); ++i) {
    const DHJoint& j = robot.joints[i];
    detail::composeJoint(frames[i], j, q[i], detail::constantTrig(j), frames[i + 1]);
  }
  return frames;
}

/// T_{0,m} from T_{B,E} by the transformation graph: T_{B,0}⁻¹ T_{B,E} T_{m,E}⁻¹   (1.119)
inline Frame toFlange(const Robot& robot, const Frame& T_BE) {
  return robot.base.inverse() * T_BE * robot.tool.inverse();
}

}  // namespace trajkit

#pragma once
// Forward geometry of a DH chain (spec/10 §4): T_{0,m}(q) = T_{0,1} ⋯ T_{m−1,m}   (1.113)
// and T_{B,E} = T_{B,0} · T_{0,m} · T_{m,E}   (1.114).
#include <vector>

#include "trajkit/core/error.hpp"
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
  FrameT<S> t;
  for (int i = 0; i < robot.dof(); ++i) t = t * dhTransform(robot.joints[i], q[i]);
  return t;
}

/// T_{B,E}(q): the tool frame in the base frame   (1.114)
template <class S>
FrameT<S> forwardKinematics(const Robot& robot, const VecXT<S>& q) {
  return robot.base.cast<S>() * flangeFrame(robot, q) * robot.tool.cast<S>();
}

/// T_{0,i}(q) for i = 0..m (element 0 is the identity)   (1.112)
template <class S>
std::vector<FrameT<S>> linkFrames(const Robot& robot, const VecXT<S>& q) {
  checkJointVector(robot, q.size());
  std::vector<FrameT<S>> frames(robot.dof() + 1);
  for (int i = 0; i < robot.dof(); ++i) frames[i + 1] = frames[i] * dhTransform(robot.joints[i], q[i]);
  return frames;
}

/// T_{0,m} from T_{B,E} by the transformation graph: T_{B,0}⁻¹ T_{B,E} T_{m,E}⁻¹   (1.119)
inline Frame toFlange(const Robot& robot, const Frame& T_BE) {
  return robot.base.inverse() * T_BE * robot.tool.inverse();
}

}  // namespace trajkit

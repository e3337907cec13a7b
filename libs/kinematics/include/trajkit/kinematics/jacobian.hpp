#pragma once
// Robot Jacobians (spec/10 §7, (2.24)–(2.30), (2.84)), linear rows first: [v; ω] = J q̇.
//
// Two layers, Pinocchio style:
//  * workspace functions `computeLinkFrames` / `computeJacobian` that take a KinematicsData
//    (the preallocated Data of the Model/Data split) and do no heap allocation when the data
//    and the output matrix already have the robot's size: one forward pass over the chain with
//    fixed-size 3×3 math, the constant DH trigonometry cached in the data;
//  * allocating conveniences `jacobian(robot, q, frame)`.
// Joints along x (q = a_i or α_i) follow the joint-axis rule of §3.4.
#include <type_traits>
#include <vector>

#include <Eigen/Geometry>  // cross products

#include "trajkit/core/frame.hpp"
#include "trajkit/kinematics/dh_step.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// A joint vector argument that binds to VecX (and contiguous blocks) without a copy; its scalar
/// is not deduced from it (it comes from the data), so plain VecX arguments work.
template <class S>
using JointRef = Eigen::Ref<const VecXT<std::type_identity_t<S>>>;

/// Which point's velocity and which axes a Jacobian uses.
enum class JacobianFrame {
  Reference,  ///< ^0J_m: origin of the flange K_m, coordinates in K_0   (2.30), (2.84)
  Flange,     ///< ^mJ_m: origin of K_m, coordinates in K_m   (2.26)
  World,      ///< ^BJ_E: origin of the TCP frame K_E, coordinates in the base frame K_B   (2.56)
  Tool,       ///< ^EJ_E: origin of K_E, coordinates in K_E   (2.3), (2.56)
};

/// Workspace for the kinematic algorithms of one robot (Pinocchio's Data). Build it once per
/// robot; the algorithms resize it if the robot's number of joints differs and refresh the
/// cached constant trigonometry whenever a DH constant changed, so a stale data cannot give a
/// wrong result (only a slower first call).
template <class S>
struct KinematicsDataT {
  /// cos/sin of the DH angles that are constant for a joint (α for θ/d/a joints, θ for d/a/α
  /// joints), together with the angles and joint type they were computed from.
  struct ConstantTrig {
    double theta = 0, alpha = 0;
    JointVariable variable = JointVariable::Theta;
    detail::ConstantDHTrig k;
    bool valid = false;
  };

  KinematicsDataT() = default;
  explicit KinematicsDataT(const Robot& robot) { resize(robot.dof()); }
  void resize(int dof) {
    oMi.assign(dof + 1, FrameT<S>());
    trig.assign(dof, ConstantTrig());
    J.setZero(6, dof);
  }

  std::vector<FrameT<S>> oMi;      ///< T_{0,i}(q), i = 0..m (oMi[0] = identity)   (1.112)
  std::vector<ConstantTrig> trig;  ///< per joint
  Mat6XT<S> J;                     ///< output of computeJacobian(robot, data, q, frame)
};
using KinematicsData = KinematicsDataT<double>;

/// T_{0,i}(q) for i = 0..m into data.oMi; returns T_{0,m}   (1.112), (1.113), (1.120)
template <class S>
const FrameT<S>& computeLinkFrames(const Robot& robot, KinematicsDataT<S>& data,
                                   const JointRef<S>& q);

/// T_{B,E}(q) with the link frames left in data.oMi   (1.114)
template <class S>
FrameT<S> computeForwardKinematics(const Robot& robot, KinematicsDataT<S>& data,
                                   const JointRef<S>& q);

/// The Jacobian of the chosen point/frame into J (resized to 6×m, a no-op when it already is).
/// Also leaves T_{0,i} in data.oMi.
template <class S>
void computeJacobian(const Robot& robot, KinematicsDataT<S>& data, const JointRef<S>& q,
                     JacobianFrame frame, Mat6XT<S>& J);

/// Same, into data.J.
template <class S>
const Mat6XT<S>& computeJacobian(const Robot& robot, KinematicsDataT<S>& data,
                                 const JointRef<S>& q,
                                 JacobianFrame frame = JacobianFrame::Reference);

/// Allocating convenience: the Jacobian of the chosen point/frame at q.
template <class S>
Mat6XT<S> jacobian(const Robot& robot, const VecXT<S>& q, JacobianFrame frame = JacobianFrame::Reference);

/// Re-expresses the flange Jacobian ^0J_m (Reference) in another frame of the same robot pose:
/// given T_{0,m} (and the robot's base and tool frames), returns the Jacobian for `frame`.
/// Flange: diag(A_{0,m}ᵀ, A_{0,m}ᵀ)·^0J_m (2.30); World/Tool: the twist shift to the TCP
/// v_E = v_m + ω × (A_{0,m} p_{m,E})  (2.2), (2.56), then the axes of K_B or K_E.
template <class S>
void changeJacobianFrame(const Robot& robot, const FrameT<S>& T_0m, JacobianFrame frame, Mat6XT<S>& J);

}  // namespace trajkit

#pragma once
// Definitions of jacobian.hpp; included by src/jacobian.cpp (explicit instantiation for double)
// and by code that needs other scalar types (e.g. ceres::Jet).
#include <cmath>

#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/jacobian.hpp"

namespace trajkit {
namespace detail {

/// (Re)computes the cached cos/sin of the constant DH angles of a joint when they changed.
template <class Trig>
inline void refreshConstantTrig(const DHJoint& j, Trig& c) {
  if (c.valid && c.theta == j.theta && c.alpha == j.alpha && c.variable == j.variable) return;
  c.theta = j.theta;
  c.alpha = j.alpha;
  c.variable = j.variable;
  c.k = constantTrig(j);
  c.valid = true;
}

}  // namespace detail

template <class S>
const FrameT<S>& computeLinkFrames(const Robot& robot, KinematicsDataT<S>& data,
                                   const JointRef<S>& q) {
  checkJointVector(robot, q.size());
  const int m = robot.dof();
  if (static_cast<int>(data.trig.size()) != m || static_cast<int>(data.oMi.size()) != m + 1) data.resize(m);
  FrameT<S>* oMi = data.oMi.data();
  oMi[0] = FrameT<S>();
  for (int i = 0; i < m; ++i) {  // T_{0,i} = T_{0,i−1} · T_{i−1,i}(q_i)   (1.112), (1.120)
    const DHJoint& j = robot.joints[i];
    auto& c = data.trig[i];
    detail::refreshConstantTrig(j, c);
    detail::composeJoint(oMi[i], j, S(q[i]), c.k, oMi[i + 1]);
  }
  return oMi[m];
}

template <class S>
FrameT<S> computeForwardKinematics(const Robot& robot, KinematicsDataT<S>& data,
                                   const JointRef<S>& q) {
  const FrameT<S>& T0m = computeLinkFrames(robot, data, q);
  return robot.base.cast<S>() * T0m * robot.tool.cast<S>();  // (1.114)
}

template <class S>
void changeJacobianFrame(const Robot& robot, const FrameT<S>& T_0m, JacobianFrame frame, Mat6XT<S>& J) {
  const Eigen::Index m = J.cols();
  switch (frame) {
    case JacobianFrame::Reference: return;
    case JacobianFrame::Flange: {  // (2.30) read backwards: ^mJ_m = diag(Aᵀ, Aᵀ) ^0J_m
      const Mat3T<S> At = T_0m.R.transpose();
      for (Eigen::Index i = 0; i < m; ++i) {
        const Vec3T<S> v = At * J.col(i).template head<3>();
        const Vec3T<S> w = At * J.col(i).template tail<3>();
        J.col(i) << v, w;
      }
      return;
    }
    case JacobianFrame::World:
    case JacobianFrame::Tool: {
      // Twist shift from O_m to O_E (rigid body, (2.2)/(2.56)): v_E = v_m + ω × r with
      // r = A_{0,m} p_{m,E} in K_0, then the axes of K_B (A_{B,0}) or of K_E (A_{0,E}ᵀ).
      const Vec3T<S> r = T_0m.R * robot.tool.p.cast<S>();
      const Mat3T<S> Rot = frame == JacobianFrame::World
                               ? Mat3T<S>(robot.base.R.cast<S>())
                               : Mat3T<S>((T_0m.R * robot.tool.R.cast<S>()).transpose());
      for (Eigen::Index i = 0; i < m; ++i) {
        const Vec3T<S> w0 = J.col(i).template tail<3>();
        const Vec3T<S> v0 = J.col(i).template head<3>() + w0.cross(r);
        const Vec3T<S> v = Rot * v0;
        const Vec3T<S> w = Rot * w0;
        J.col(i) << v, w;
      }
      return;
    }
  }
}

template <class S>
void computeJacobian(const Robot& robot, KinematicsDataT<S>& data, const JointRef<S>& q,
                     JacobianFrame frame, Mat6XT<S>& J) {
  const FrameT<S>& T0m = computeLinkFrames(robot, data, q);
  const int m = robot.dof();
  J.resize(6, m);
  const Vec3T<S>& pm = T0m.p;
  // Column i of ^0J_m (2.82)–(2.84), general axis rule §3.4:
  //   θ joint: u = n_{0,i−1} through p_{0,i−1};   d joint: u = n_{0,i−1};
  //   a joint: u = l_{0,i} (x_i);                  α joint: u = l_{0,i} through p_{0,i};
  //   revolute: [u × (p_{0,m} − point); u],  prismatic: [u; 0].
  for (int i = 0; i < m; ++i) {
    switch (robot.joints[i].variable) {
      case JointVariable::Theta: {
        const Vec3T<S> u = data.oMi[i].R.col(2);
        J.col(i) << u.cross(pm - data.oMi[i].p), u;
        break;
      }
      case JointVariable::D: J.col(i) << data.oMi[i].R.col(2), Vec3T<S>::Zero(); break;
      case JointVariable::A: J.col(i) << data.oMi[i + 1].R.col(0), Vec3T<S>::Zero(); break;
      case JointVariable::Alpha: {
        const Vec3T<S> u = data.oMi[i + 1].R.col(0);
        J.col(i) << u.cross(pm - data.oMi[i + 1].p), u;
        break;
      }
      case JointVariable::Revolute: {  // general form: axis fixed in K_i through O_i
        const Vec3T<S> u = data.oMi[i + 1].R * robot.joints[i].axis.template cast<S>();
        J.col(i) << u.cross(pm - data.oMi[i + 1].p), u;
        break;
      }
      case JointVariable::Prismatic:
        J.col(i) << data.oMi[i + 1].R * robot.joints[i].axis.template cast<S>(), Vec3T<S>::Zero();
        break;
    }
  }
  changeJacobianFrame(robot, T0m, frame, J);
}

template <class S>
const Mat6XT<S>& computeJacobian(const Robot& robot, KinematicsDataT<S>& data,
                                 const JointRef<S>& q, JacobianFrame frame) {
  computeJacobian(robot, data, q, frame, data.J);
  return data.J;
}

template <class S>
Mat6XT<S> jacobian(const Robot& robot, const VecXT<S>& q, JacobianFrame frame) {
  KinematicsDataT<S> data(robot);
  Mat6XT<S> J(6, robot.dof());
  computeJacobian(robot, data, q, frame, J);
  return J;
}

}  // namespace trajkit

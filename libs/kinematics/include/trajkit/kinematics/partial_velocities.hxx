#pragma once
// Definitions of partial_velocities.hpp; included by src/partial_velocities.cpp (explicit
// instantiation for double) and by code that needs other scalar types.
#include <vector>

#include "trajkit/core/error.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/partial_velocities.hpp"

namespace trajkit {

template <class S>
PartialVelocitiesT<S> partialVelocities(const Robot& robot, const VecXT<S>& q, int k) {
  checkJointVector(robot, q.size());
  const int m = robot.dof();
  if (k < 0) k = m;
  if (k > m) throwBadInput("partialVelocities: frame index " + std::to_string(k) + " > m = " + std::to_string(m));
  PartialVelocitiesT<S> out;
  out.t.setZero(3, k);
  out.d.setZero(3, k);
  // Backward over j = k..1 with T_{j−1,k} = T_{j−1,j} T_{j,k}   (1.112), then (2.7)–(2.9):
  // ^k t_{j−1} = Aᵀ κ t_{j−1},  ^k d_{j−1} = Aᵀ{(1−κ) t_{j−1} + κ t_{j−1} × (p − point)}.
  FrameT<S> T_jk;  // T_{j,k}, starts as T_{k,k} = I
  for (int j = k; j >= 1; --j) {
    const DHJoint& joint = robot.joints[j - 1];
    const FrameT<S> T_prev_j = dhTransform(joint, q[j - 1]);
    const FrameT<S> T_prev_k = T_prev_j * T_jk;  // T_{j−1,k} = [[l m n p],[0 1]]   (2.7)
    const JointAxisT<S> axis = jointAxis(joint, T_prev_j);
    const Mat3T<S> At = T_prev_k.R.transpose();
    if (axis.revolute) out.t.col(j - 1) = At * axis.t;                              // (2.8), (2.10)–(2.12)
    out.d.col(j - 1) = At * jointPointVelocity(axis, T_prev_k.p);                    // (2.9), (2.13)–(2.19)
    T_jk = T_prev_k;
  }
  return out;
}

template <class S>
Mat4T<S> dhTransformDerivative(const DHJoint& joint, const S& q) {
  using std::cos;
  using std::sin;
  if (joint.general()) {  // T = origin · M(q): ∂T/∂q = T · [u×] (revolute), [0, A_o u; 0, 0] (prismatic)
    Mat4T<S> D = Mat4T<S>::Zero();
    const FrameT<S> T = dhTransform(joint, q);
    const Vec3T<S> u = joint.axis.template cast<S>();
    if (joint.variable == JointVariable::Revolute) D.template topLeftCorner<3, 3>() = T.R * skew(u);
    else D.template topRightCorner<3, 1>() = joint.origin.R.template cast<S>() * u;
    return D;
  }
  S theta(joint.theta), d(joint.d), a(joint.a), alpha(joint.alpha);
  switch (joint.variable) {
    case JointVariable::Theta: theta += q; break;
    case JointVariable::D: d += q; break;
    case JointVariable::A: a += q; break;
    case JointVariable::Alpha: alpha += q; break;
    default: break;
  }
  const S ct = cos(theta), st = sin(theta), ca = cos(alpha), sa = sin(alpha);
  const S z(0);
  Mat4T<S> D = Mat4T<S>::Zero();
  switch (joint.variable) {
    case JointVariable::Theta:  // ∂(1.120)/∂θ
      D << -st, -ct * ca, ct * sa, -a * st,  //
          ct, -st * ca, st * sa, a * ct,     //
          z, z, z, z,                        //
          z, z, z, z;
      break;
    case JointVariable::D: D(2, 3) = S(1); break;  // ∂/∂d: only p_z = d
    case JointVariable::A:                          // ∂/∂a: p_x = a C_θ, p_y = a S_θ
      D(0, 3) = ct;
      D(1, 3) = st;
      break;
    case JointVariable::Alpha:  // ∂(1.120)/∂α
      D << z, st * sa, st * ca, z,  //
          z, -ct * sa, -ct * ca, z, //
          z, ca, -sa, z,            //
          z, z, z, z;
      break;
    default: break;
  }
  return D;
}

template <class S>
Mat4T<S> differentialOperator(const Robot& robot, const VecXT<S>& q, int i) {
  checkJointVector(robot, q.size());
  if (i < 1 || i > robot.dof()) throwBadInput("differentialOperator: joint index " + std::to_string(i) + " out of 1..m");
  const DHJoint& joint = robot.joints[i - 1];
  const JointAxisT<S> axis = jointAxis(joint, dhTransform(joint, q[i - 1]));
  // (2.20): the joint's screw in K_{i−1}; the translational part of a rotation about an axis
  // through `point` is point × t (it is 0 for the DH z axis through the origin).
  Mat4T<S> D = Mat4T<S>::Zero();
  if (axis.revolute) {
    D.template topLeftCorner<3, 3>() = skew(axis.t);
    D.template topRightCorner<3, 1>() = axis.point.cross(axis.t);
  } else {
    D.template topRightCorner<3, 1>() = axis.t;
  }
  return D;
}

template <class S>
Mat4T<S> flangeDifferentialOperator(const Robot& robot, const VecXT<S>& q, int i) {
  checkJointVector(robot, q.size());
  if (i < 1 || i > robot.dof()) throwBadInput("flangeDifferentialOperator: joint index " + std::to_string(i) + " out of 1..m");
  FrameT<S> T_prev_m;  // T_{i−1,m}
  for (int j = i; j <= robot.dof(); ++j) T_prev_m = T_prev_m * dhTransform(robot.joints[j - 1], q[j - 1]);
  const Mat4T<S> Tm = T_prev_m.matrix();
  return T_prev_m.inverse().matrix() * differentialOperator(robot, q, i) * Tm;  // (2.23)
}

}  // namespace trajkit

#pragma once
// Partial velocities of a frame due to single joints and the differential operator Δ
// (spec/10 §6.2, (2.7)–(2.23)), with the general joint-axis rule of §3.4 for the x-type joints
// (q = a_i prismatic along x_i, q = α_i revolute about x_i through the origin of K_i).
#include <Eigen/Geometry>  // cross products

#include "trajkit/core/frame.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

template <class S> using Mat3XT = Eigen::Matrix<S, 3, Eigen::Dynamic>;

/// The axis of joint i written in K_{i−1} (§3.4): unit direction t_{i−1}, a point on it and κ_i.
/// z-type joints (θ, d): t = k = (0,0,1), point = origin of K_{i−1}.
/// x-type joints (a, α): t = x_i = Rot(z,θ_i)·i = first column of A_{i−1,i}; for α the axis
/// passes through the origin of K_i, i.e. point = p_{i−1,i}. For prismatic joints the point
/// does not matter and is the origin.
template <class S>
struct JointAxisT {
  Vec3T<S> t;
  Vec3T<S> point;
  bool revolute;
};

/// jointAxis from the joint's transform T_{i−1,i}(q_i) (only its rotation's first column and
/// its translation are used, both of which are needed for the x-type joints only).
template <class S>
JointAxisT<S> jointAxis(const DHJoint& joint, const FrameT<S>& T_prev_i) {
  switch (joint.variable) {
    case JointVariable::Theta: return {Vec3T<S>::UnitZ(), Vec3T<S>::Zero(), true};
    case JointVariable::D: return {Vec3T<S>::UnitZ(), Vec3T<S>::Zero(), false};
    case JointVariable::A: return {T_prev_i.R.col(0), Vec3T<S>::Zero(), false};
    case JointVariable::Alpha: return {T_prev_i.R.col(0), T_prev_i.p, true};
    case JointVariable::Revolute: return {T_prev_i.R * joint.axis.template cast<S>(), T_prev_i.p, true};
    case JointVariable::Prismatic: return {T_prev_i.R * joint.axis.template cast<S>(), Vec3T<S>::Zero(), false};
  }
  return {Vec3T<S>::UnitZ(), Vec3T<S>::Zero(), true};
}

/// Velocity of the origin of K_i relative to K_{i−1} per unit q̇_i, in K_{i−1}:
/// (1 − κ_i) t_{i−1} + κ_i t_{i−1} × (p_{i−1,i} − point)   (2.9), (2.112), general rule §3.4.
/// For θ joints this is (2.112) exactly; for α joints it is 0 (the origin of K_i is on the axis).
template <class S>
Vec3T<S> jointPointVelocity(const JointAxisT<S>& axis, const Vec3T<S>& p) {
  return axis.revolute ? Vec3T<S>(axis.t.cross(p - axis.point)) : axis.t;
}

/// ^k t_{j−1} and ^k d_{j−1} for j = 1..k: the angular velocity and the velocity of the origin
/// of K_k, in K_k coordinates, per unit q̇_j   (2.8)–(2.19). Column j−1 belongs to joint j.
/// Stacked [d; t] they are the columns of the frame-k Jacobian ^kJ_k   (2.26).
template <class S>
struct PartialVelocitiesT {
  Mat3XT<S> t;  ///< ^k t_{j−1}   (2.10)–(2.12), (2.16)
  Mat3XT<S> d;  ///< ^k d_{j−1}   (2.13)–(2.15), (2.17)–(2.19)
};
using PartialVelocities = PartialVelocitiesT<double>;

/// Partial velocities of frame K_k (k = 0..m; k = −1 means the flange K_m).
template <class S>
PartialVelocitiesT<S> partialVelocities(const Robot& robot, const VecXT<S>& q, int k = -1);

/// ∂T_{i−1,i}/∂q_i: the analytic derivative of (1.120) with respect to whichever DH parameter
/// is the joint variable (§3.4).
template <class S>
Mat4T<S> dhTransformDerivative(const DHJoint& joint, const S& q);

/// Δ_{i−1} = [[ [κ t_{i−1} ×], (1−κ) t_{i−1} + κ point × t_{i−1} ], [0, 0]] in K_{i−1}
/// (2.20), generalised to axes that do not pass through the origin of K_{i−1} (§3.4);
/// ∂T_{i−1,i}/∂q_i = Δ_{i−1} T_{i−1,i}. `i` is 1-based (joint i).
template <class S>
Mat4T<S> differentialOperator(const Robot& robot, const VecXT<S>& q, int i);

/// ^mΔ_{i−1} = T_{i−1,m}⁻¹ Δ_{i−1} T_{i−1,m} = [[ [^m t_{i−1} ×], ^m d_{i−1} ], [0, 0]]
/// (2.21), (2.23); T_{0,m}⁻¹ ∂T_{0,m}/∂q_i equals it (§3.4). `i` is 1-based.
template <class S>
Mat4T<S> flangeDifferentialOperator(const Robot& robot, const VecXT<S>& q, int i);

}  // namespace trajkit

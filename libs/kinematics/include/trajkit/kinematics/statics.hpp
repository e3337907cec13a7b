#pragma once
// Transfer of differential motions (twists) and of static forces/torques (wrenches) between
// two frames of one rigid body, and the joint torques equivalent to an end-effector wrench
// (spec/10 §6.1 (2.1)–(2.3), §12 (2.172)–(2.176)). Twists are [d; t dφ] (or [v; ω]), wrenches
// [f; τ]: linear part first, like the Jacobians.
#include <Eigen/Geometry>  // cross products

#include "trajkit/core/error.hpp"
#include "trajkit/core/frame.hpp"

namespace trajkit {

/// The matrix of (2.3): [d_2; t_2] = [[Aᵀ, −Aᵀ[p×]], [0, Aᵀ]] [d_1; t_1], where T_{1,2} = (A, p),
/// the twist [d_1; t_1] is at the origin of K_1 in K_1 coordinates and the result at the origin
/// of K_2 in K_2 coordinates. (Rows l, m, n and (p×l), … of (2.3).)
template <class S>
Mat6T<S> twistTransferMatrix(const FrameT<S>& T_12) {
  const Mat3T<S> At = T_12.R.transpose();
  Mat6T<S> M = Mat6T<S>::Zero();
  M.template topLeftCorner<3, 3>() = At;
  M.template topRightCorner<3, 3>() = -At * skew(T_12.p);
  M.template bottomRightCorner<3, 3>() = At;
  return M;
}

/// (2.1)–(2.2): t_2 = Aᵀ t_1,  d_2 = Aᵀ (d_1 + t_1 × p)
template <class S>
Vec6T<S> twistTransfer(const FrameT<S>& T_12, const Vec6T<S>& twist_1) {
  const Mat3T<S> At = T_12.R.transpose();
  const Vec3T<S> d1 = twist_1.template head<3>(), t1 = twist_1.template tail<3>();
  Vec6T<S> out;
  out << At * (d1 + t1.cross(T_12.p)), At * t1;
  return out;
}

/// The matrix of (2.174), the inverse transpose of twistTransferMatrix:
/// [f_2; τ_2] = [[Aᵀ, 0], [−Aᵀ[p×], Aᵀ]] [f_1; τ_1].
template <class S>
Mat6T<S> wrenchTransferMatrix(const FrameT<S>& T_12) {
  const Mat3T<S> At = T_12.R.transpose();
  Mat6T<S> M = Mat6T<S>::Zero();
  M.template topLeftCorner<3, 3>() = At;
  M.template bottomLeftCorner<3, 3>() = -At * skew(T_12.p);
  M.template bottomRightCorner<3, 3>() = At;
  return M;
}

/// (2.174): moves the wrench (f_1, τ_1) acting at the origin of K_1 (K_1 coordinates) to the
/// origin of K_2 (K_2 coordinates): f_2 = Aᵀ f_1, τ_2 = Aᵀ (τ_1 + f_1 × p).
template <class S>
Vec6T<S> wrenchTransfer(const FrameT<S>& T_12, const Vec6T<S>& wrench_1) {
  const Mat3T<S> At = T_12.R.transpose();
  const Vec3T<S> f1 = wrench_1.template head<3>(), tau1 = wrench_1.template tail<3>();
  Vec6T<S> out;
  out << At * f1, At * (tau1 + f1.cross(T_12.p));
  return out;
}

/// τ = Jᵀ F (2.176): the joint torques (forces for prismatic joints) equivalent, by virtual
/// work (2.175), to the wrench F = [f; τ] at the Jacobian's point: the drives apply τ so that
/// the end effector exerts F on its environment (i.e. balances an external wrench −F).
/// J and F must use the same frame (^0J with ^0F, or ^mJ with ^mF).
template <class S>
VecXT<S> jointTorquesFromWrench(const Mat6XT<S>& J, const Vec6T<S>& F) {
  return J.transpose() * F;
}

}  // namespace trajkit

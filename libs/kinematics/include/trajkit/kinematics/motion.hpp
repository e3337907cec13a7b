#pragma once
// Velocity and acceleration of every link (spec/10 §9–§10): the recursive method
// (2.106)–(2.128) with Vukobratović's Γ, Φ, Ω, Θ, and the direct (non-recursive) method
// (2.129)–(2.138); the acceleration terms J̇q̇ of (2.97)/(2.98).
// All link quantities refer to the origin of K_i and are written in K_i coordinates.
// Joints along x (q = a_i, α_i) use the joint-axis rule of §3.4 (see partial_velocities.hpp).
#include <vector>

#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/kinematics/partial_velocities.hpp"

namespace trajkit {

/// Motion of link i: ^iω_i, ^iε_i, ^iv_i, ^ia_i (origin of K_i, coordinates in K_i).
template <class S>
struct LinkMotionT {
  Vec3T<S> omega = Vec3T<S>::Zero();    ///< angular velocity, rad/s
  Vec3T<S> epsilon = Vec3T<S>::Zero();  ///< angular acceleration, rad/s²
  Vec3T<S> v = Vec3T<S>::Zero();        ///< velocity of the origin of K_i, m/s
  Vec3T<S> a = Vec3T<S>::Zero();        ///< acceleration of the origin of K_i, m/s²
};
using LinkMotion = LinkMotionT<double>;

/// Result of the recursion, per link i = 0..m (index 0 is the fixed base):
///   ^iω_i = Γ_i q̇ (2.108),  ^iv_i = Ω_i q̇ (2.109),  ^iε_i = Γ_i q̈ + Φ_i (2.110),
///   ^ia_i = Ω_i q̈ + Θ_i (2.111).  Γ_i and Ω_i are 3×m with zero columns j > i, so
///   [Ω_m; Γ_m] = ^mJ_m, and [Θ_m; Φ_m] is the velocity term of (2.98).
template <class S>
struct RecursiveKinematicsT {
  std::vector<LinkMotionT<S>> link;
  std::vector<Mat3XT<S>> Gamma, Omega;
  std::vector<Vec3T<S>> Phi, Theta;
};
using RecursiveKinematics = RecursiveKinematicsT<double>;

/// The forward recursion (2.122)–(2.128) from a fixed base with ^0ω_0 = ^0ε_0 = ^0v_0 = 0 and
/// ^0a_0 = base_acceleration (0 by default; the dynamics may pass −g, which then appears in Θ_i
/// and a_i).
template <class S>
RecursiveKinematicsT<S> recursiveKinematics(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd,
                                            const VecXT<S>& qdd,
                                            const Vec3T<S>& base_acceleration = Vec3T<S>::Zero());

/// Motion of link i (1..m; −1 means m) by the direct formulas (2.135)–(2.138) from the partial
/// velocities ^i t_{j−1}, ^i d_{j−1} of frame K_i.
template <class S>
LinkMotionT<S> directKinematics(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd, const VecXT<S>& qdd,
                                int i = -1);

/// Workspace of computeJacobianDot (Pinocchio's Data): T_{0,i} and ^0J_m in `kin`, the joint
/// axes in K_0. Build it once per robot; it is resized when the robot's number of joints differs.
template <class S>
struct JacobianDotDataT {
  JacobianDotDataT() = default;
  explicit JacobianDotDataT(const Robot& robot) { resize(robot.dof()); }
  void resize(int dof) {
    kin.resize(dof);
    axes.assign(dof, JointAxisT<S>{Vec3T<S>::Zero(), Vec3T<S>::Zero(), true});
  }
  KinematicsDataT<S> kin;
  std::vector<JointAxisT<S>> axes;  ///< u_j and a point o_j on it, in K_0
};
using JacobianDotData = JacobianDotDataT<double>;

/// jacobianDot into Jd (resized to 6×m, a no-op when it already is); no heap allocation once
/// data and Jd have the robot's size. Leaves ^0J_m in data.kin.J and T_{0,i} in data.kin.oMi.
template <class S>
void computeJacobianDot(const Robot& robot, JacobianDotDataT<S>& data, const JointRef<S>& q, const JointRef<S>& qd,
                        Mat6XT<S>& Jd);

/// d/dt ^0J_m, element by element, in the fixed frame K_0 (the matrix ^0J'_m of (2.97)), from
/// u̇ = ω_{i−1} × u for the joint axes and the velocities of the points they pass through.
template <class S>
Mat6XT<S> jacobianDot(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd);

/// The acceleration [a; ε] of the Jacobian's point at q̈ = 0, in the Jacobian's coordinates, so
/// that [a; ε] = J q̈ + jacobianDotTimesQdot(...) (2.102):
///   Reference: ^0J'_m q̇ (2.97);  Flange: [^mΩ' + (^mΓq̇) × ^mΩ; ^mΓ'] q̇ = [Θ_m; Φ_m] (2.98);
///   World / Tool: the TCP, by the rigid-body rule (B.26)/(2.105) with ε_E = ε_m.
/// Computed by the link-motion part of the recursion of §9 with q̈ = 0; no heap allocation.
template <class S>
Vec6T<S> jacobianDotTimesQdot(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd,
                              JacobianFrame frame = JacobianFrame::Reference);

}  // namespace trajkit

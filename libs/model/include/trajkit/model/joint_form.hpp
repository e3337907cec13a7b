#pragma once
// Re-expressing a DH chain in the general joint form (origin transform + joint axis, the form of
// URDF, KDL and Pinocchio), with the link inertias moved into the new link frames.
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// The same robot with every DH row written as a general joint. A DH row splits as
///   θ, d joints: T_{i−1,i}(q) = M(z, q) · T_{i−1,i}(0)     (Rot(z,·), Trans(z,·) commute with Rot(z,θ))
///   a, α joints: T_{i−1,i}(q) = T_{i−1,i}(0) · M(x, q)     (Trans(x,·), Rot(x,·) commute with Rot(x,α))
/// (1.120), so with the general link frame L_i taken right after the motion M, K_i = L_i · P_i
/// with P_i = T_{i−1,i}(0) for z-type and I for x-type joints, joint i's origin is P_{i−1} · T_{i−1,i}(0)
/// (x-type) or P_{i−1} (z-type), each link's centre of mass and inertia are carried from K_i into
/// L_i (and so are its collision shapes), and the tool frame becomes P_m · T_{m,E}. q means the same, so limits, actuators, base
/// and gravity are unchanged; ik_family is cleared (the closed forms read DH rows). Joints already
/// in the general form are kept.
Robot toGeneralJoints(const Robot& robot);

}  // namespace trajkit

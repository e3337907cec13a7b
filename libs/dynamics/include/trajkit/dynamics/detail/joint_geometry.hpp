#pragma once
// Internal helpers shared by the dynamics kernels: per-joint constants, the local DH transform
// split into what depends on q and what does not, argument checks. Not part of the public API.
#include <cmath>
#include <string>
#include <type_traits>

#include <Eigen/Geometry>  // cross products

#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/friction.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit::dynamics_detail {

/// Refreshes ws.joint[i] from the DH row if any constant entry changed.   (2.8), (2.9)
inline void refreshJointConstants(const Robot& robot, std::vector<JointConstants>& jc) {
  for (int i = 0; i < robot.dof(); ++i) {
    const DHJoint& j = robot.joints[i];
    JointConstants& c = jc[i];
    if (c.valid && c.key_theta == j.theta && c.key_d == j.d && c.key_a == j.a && c.key_alpha == j.alpha &&
        c.key_variable == j.variable && (!j.general() || (c.key_origin.R == j.origin.R &&
                                                          c.key_origin.p == j.origin.p && c.key_axis == j.axis)))
      continue;
    c.key_theta = j.theta; c.key_d = j.d; c.key_a = j.a; c.key_alpha = j.alpha; c.key_variable = j.variable;
    c.key_origin = j.origin; c.key_axis = j.axis;
    c.ct = std::cos(j.theta); c.st = std::sin(j.theta);
    c.ca = std::cos(j.alpha); c.sa = std::sin(j.alpha);
    switch (j.variable) {
      case JointVariable::Theta:  // axis z_{i−1}: t = Aᵀe_z, d = Aᵀ(e_z × p), both constant in K_i
        c.t = Vec3(0, c.sa, c.ca); c.d = Vec3(0, j.a * c.ca, -j.a * c.sa); c.axis = c.t; c.kappa = 1;
        break;
      case JointVariable::D:      // translation along z_{i−1}: d = Aᵀe_z
        c.t.setZero(); c.d = Vec3(0, c.sa, c.ca); c.axis = c.d; c.kappa = 0;
        break;
      case JointVariable::Alpha:  // rotation about x_i through O_i (book's x-type joint)
        c.t = Vec3::UnitX(); c.d.setZero(); c.axis = c.t; c.kappa = 1;
        break;
      case JointVariable::A:      // translation along x_i
        c.t.setZero(); c.d = Vec3::UnitX(); c.axis = c.d; c.kappa = 0;
        break;
      case JointVariable::Revolute:   // general form: axis u fixed in K_i through O_i, so d = 0
        c.t = j.axis; c.d.setZero(); c.axis = c.t; c.kappa = 1;
        break;
      case JointVariable::Prismatic:  // general form: translation along u, fixed in K_i
        c.t.setZero(); c.d = j.axis; c.axis = c.d; c.kappa = 0;
        break;
    }
    c.R0 = j.origin.R;
    c.R0u = j.origin.R * skew(j.axis);
    c.R0uu = c.R0u * skew(j.axis);
    c.ps0 = j.origin.R.transpose() * j.origin.p;
    c.valid = true;
  }
}

/// localTransform for every joint type but the book's revolute z-type joint.
template <class S>
void localTransformOther(const DHJoint& j, const JointConstants& c, const S& q, Mat3T<S>& R, Vec3T<S>& ps) {
  using std::cos;
  using std::sin;
  if (j.variable == JointVariable::Revolute) {  // A = R0 Rot(u, q), p* = Aᵀ p0   (1.33)
    const S s = sin(q), vc = S(1) - cos(q);
    R = c.R0.template cast<S>() + s * c.R0u.template cast<S>() + vc * c.R0uu.template cast<S>();
    ps = R.transpose() * j.origin.p.template cast<S>();
    return;
  }
  if (j.variable == JointVariable::Prismatic) {  // A = R0, p* = R0ᵀ p0 + u q
    R = c.R0.template cast<S>();
    ps = c.ps0.template cast<S>() + j.axis.template cast<S>() * q;
    return;
  }
  S ct(c.ct), st(c.st), ca(c.ca), sa(c.sa), d(j.d), a(j.a);
  switch (j.variable) {
    case JointVariable::D: d = d + q; break;
    case JointVariable::A: a = a + q; break;
    case JointVariable::Alpha: ca = cos(q + j.alpha); sa = sin(q + j.alpha); break;
    default: break;
  }
  R << ct, -st * ca, st * sa, st, ct * ca, -ct * sa, S(0), sa, ca;
  ps << a, d * sa, d * ca;
}

/// A_{i−1,i}(q) and p*_i = A_{i−1,i}ᵀ p_{i−1,i} = (a, d·sin α, d·cos α)   (1.120)
/// The revolute z-type joint, the common case, inline; the others out of line.
template <class S>
inline void localTransform(const DHJoint& j, const JointConstants& c, const S& q, Mat3T<S>& R,
                           Vec3T<S>& ps) {
  using std::cos;
  using std::sin;
  if (j.variable != JointVariable::Theta) {
    localTransformOther(j, c, q, R, ps);
    return;
  }
  const S ct = cos(q + j.theta), st = sin(q + j.theta), ca(c.ca), sa(c.sa);
  R << ct, -st * ca, st * sa, st, ct * ca, -ct * sa, S(0), sa, ca;
  ps << S(j.a), S(j.d) * sa, S(j.d) * ca;
}

template <class S>
inline bool isFiniteScalar(const S& x) {
  using std::isfinite;
  return isfinite(x);
}

/// Size and finiteness checks common to every entry point: BadInput naming the argument.
template <class S>
inline void checkVector(const Robot& robot, const VecXT<S>& v, const char* name) {
  if constexpr (std::is_floating_point_v<S>)
    if (v.size() == robot.dof() && v.allFinite()) return;  // the common case, vectorised
  if (v.size() != robot.dof())
    throwBadInput(std::string(name) + ": robot '" + robot.name + "' has " + std::to_string(robot.dof()) +
                  " joints, got a vector of length " + std::to_string(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!isFiniteScalar(v[i]))
      throwBadInput(std::string(name) + "[" + std::to_string(i) + "] is not a finite number");
}

inline void checkRobot(const Robot& robot) {
  if (static_cast<int>(robot.links.size()) != robot.dof() ||
      static_cast<int>(robot.actuators.size()) != robot.dof())
    throwBadInput("robot '" + robot.name + "': expected one link and one actuator per joint (" +
                  std::to_string(robot.dof()) + " joints, " + std::to_string(robot.links.size()) +
                  " links, " + std::to_string(robot.actuators.size()) + " actuators)");
}

/// Gravity in K_0: g_0 = A_{B,0}ᵀ g_B (the model gives g in the base frame K_B).
inline Vec3 gravityInK0(const Robot& robot) { return robot.base.R.transpose() * robot.gravity; }

/// Link-side Coulomb + viscous friction of one joint: G²B q̇ + |G| Tc(sign q̇)   (spec/20 §8.4)
/// With Actuator::Tc_velocity > 0, sign q̇ is regularised inside |q̇| < Tc_velocity
/// (trajkit/dynamics/friction.hpp); outside the band, and always for the exact model, the
/// expression is the original one, so those results are bit-identical.
template <class S>
inline S frictionTorque(const Actuator& act, const S& qd) {
  S tau = S(act.G * act.G * act.B) * qd;
  if (inCoulombBand(act, qd)) {
    const CoulombWeights<S> w = coulombWeights(act, qd);
    return tau + S(std::abs(act.G) * act.Tc_pos) * w.pos + S(std::abs(act.G) * act.Tc_neg) * w.neg;
  }
  if (qd > S(0)) tau += S(std::abs(act.G) * act.Tc_pos);
  else if (qd < S(0)) tau += S(std::abs(act.G) * act.Tc_neg);
  return tau;
}

}  // namespace trajkit::dynamics_detail

#pragma once
// Internal helpers shared by the dynamics kernels: per-joint constants, the local DH transform
// split into what depends on q and what does not, argument checks. Not part of the public API.
#include <cmath>
#include <cstring>
#include <string>
#include <type_traits>

#include <Eigen/Geometry>  // cross products

#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/friction.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit::dynamics_detail {

/// Refreshes ws.joint[i] from the DH row if any constant entry changed.   (2.8), (2.9)
/// The general form's key (origin and axis) compared bit for bit: a −0 for a +0 costs one refresh
/// too many, never one too few; cheaper than Eigen's coefficient-wise == of 15 numbers.
inline bool sameGeneralKey(const JointConstants& c, const DHJoint& j) {
  static_assert(sizeof(Frame) == 12 * sizeof(double) && sizeof(Vec3) == 3 * sizeof(double), "no padding");
  return std::memcmp(&c.key_origin, &j.origin, sizeof(Frame)) == 0 &&
         std::memcmp(&c.key_axis, &j.axis, sizeof(Vec3)) == 0;
}

inline void refreshJointConstants(const Robot& robot, std::vector<JointConstants>& jc) {
  for (int i = 0; i < robot.dof(); ++i) {
    const DHJoint& j = robot.joints[i];
    JointConstants& c = jc[i];
    if (c.valid && c.key_theta == j.theta && c.key_d == j.d && c.key_a == j.a && c.key_alpha == j.alpha &&
        c.key_variable == j.variable && (!j.general() || sameGeneralKey(c, j)))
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

/// A 3-vector as three scalars, for the recursions of the kernels. GCC keeps these in registers,
/// whereas Eigen's Vector3 results (cross products, vectors built from coefficients) are written
/// to memory one coefficient at a time and read back at once by packed loads, which stalls store
/// forwarding (a fifth of rnea's and crba's time, measured with perf). The operands' scalars may
/// differ: S with the model's double constants (Jet × double is cheaper than Jet × Jet).
template <class S>
struct V3 {
  S x, y, z;
  /// The coefficients of an Eigen vector: a double constant of the model or an S of the workspace.
  template <class Derived>
  static V3 of(const Eigen::MatrixBase<Derived>& v) {
    return {S(v[0]), S(v[1]), S(v[2])};
  }
  Vec3T<S> eigen() const { return Vec3T<S>(x, y, z); }
};

template <class A, class B>
inline auto operator+(const V3<A>& a, const V3<B>& b) -> V3<decltype(a.x + b.x)> {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class A, class B>
inline auto operator-(const V3<A>& a, const V3<B>& b) -> V3<decltype(a.x - b.x)> {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class K, class A>
inline auto operator*(const K& k, const V3<A>& a) -> V3<decltype(k * a.x)> {
  return {k * a.x, k * a.y, k * a.z};
}
template <class A, class K>
inline auto operator*(const V3<A>& a, const K& k) -> V3<decltype(a.x * k)> {
  return {a.x * k, a.y * k, a.z * k};
}
template <class A, class B>
inline auto cross(const V3<A>& a, const V3<B>& b) -> V3<decltype(a.x * b.x)> {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class A, class B>
inline auto dot(const V3<A>& a, const V3<B>& b) -> decltype(a.x * b.x) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
/// M v for a 3×3 matrix (the model's double constants or the workspace's S).
template <class Derived, class B>
inline auto mul(const Eigen::MatrixBase<Derived>& M, const V3<B>& v) -> V3<decltype(M(0, 0) * v.x)> {
  return {M(0, 0) * v.x + M(0, 1) * v.y + M(0, 2) * v.z, M(1, 0) * v.x + M(1, 1) * v.y + M(1, 2) * v.z,
          M(2, 0) * v.x + M(2, 1) * v.y + M(2, 2) * v.z};
}
/// Mᵀ v
template <class Derived, class B>
inline auto mulTransposed(const Eigen::MatrixBase<Derived>& M, const V3<B>& v) -> V3<decltype(M(0, 0) * v.x)> {
  return {M(0, 0) * v.x + M(1, 0) * v.y + M(2, 0) * v.z, M(0, 1) * v.x + M(1, 1) * v.y + M(2, 1) * v.z,
          M(0, 2) * v.x + M(1, 2) * v.y + M(2, 2) * v.z};
}

/// The rotation A = A_{i−1,i} of one joint, for applying it to vectors. Every DH joint type has
/// A = Rz(θ)·Rx(α) (1.120), applied as two plane rotations (no 3×3 product); a general joint's
/// A is the full matrix.
template <class S>
struct JointRotation {
  const Mat3T<S>* A;  ///< general form: the matrix; null for DH joints
  S ct, st, ca, sa;   ///< DH joints: cos θ, sin θ, cos α, sin α

  /// From the matrix localTransform stored: cos θ = A00, sin θ = A10, cos α = A22, sin α = A21.
  static JointRotation stored(const DHJoint& j, const Mat3T<S>& A) {
    if (j.general()) return {&A, S(0), S(0), S(0), S(0)};
    return {nullptr, A(0, 0), A(1, 0), A(2, 2), A(2, 1)};
  }
  /// Aᵀ v: a vector of K_{i−1} in K_i, Rx(α)ᵀ Rz(θ)ᵀ v.
  V3<S> inverse(const V3<S>& v) const {
    if (A) return mulTransposed(*A, v);
    const S u1 = ct * v.y - st * v.x;
    return {ct * v.x + st * v.y, ca * u1 + sa * v.z, ca * v.z - sa * u1};
  }
  /// A v: a vector of K_i in K_{i−1}, Rz(θ) Rx(α) v.
  V3<S> apply(const V3<S>& v) const {
    if (A) return mul(*A, v);
    const S w1 = ca * v.y - sa * v.z;
    return {ct * v.x - st * w1, st * v.x + ct * w1, sa * v.y + ca * v.z};
  }
};

/// localTransform for every joint type but the book's revolute z-type joint.
template <class S>
JointRotation<S> localTransformOther(const DHJoint& j, const JointConstants& c, const S& q, Mat3T<S>& R,
                                     Vec3T<S>& ps) {
  using std::cos;
  using std::sin;
  if (j.variable == JointVariable::Revolute) {  // A = R0 Rot(u, q)   (1.33)
    const S s = sin(q), vc = S(1) - cos(q);
    R = c.R0.template cast<S>() + s * c.R0u.template cast<S>() + vc * c.R0uu.template cast<S>();
    // p* = Aᵀ p0 = Rot(u, −q) p*0 = p*0 − s u × p*0 + (1 − cos q)(u (u·p*0) − p*0), p*0 = R0ᵀ p0,
    // from the constants (not from R just stored, whose reload would stall store forwarding)
    const V3<double> u = V3<double>::of(j.axis), p0 = V3<double>::of(c.ps0);
    ps = ((p0 - s * cross(u, p0)) + vc * (u * dot(u, p0) - p0)).eigen();
    return {&R, S(0), S(0), S(0), S(0)};
  }
  if (j.variable == JointVariable::Prismatic) {  // A = R0, p* = R0ᵀ p0 + u q
    R = c.R0.template cast<S>();
    ps = c.ps0.template cast<S>() + j.axis.template cast<S>() * q;
    return {&R, S(0), S(0), S(0), S(0)};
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
  return {nullptr, ct, st, ca, sa};
}

/// A_{i−1,i}(q) and p*_i = A_{i−1,i}ᵀ p_{i−1,i} = (a, d·sin α, d·cos α)   (1.120), and the
/// rotation for applying A (it refers to R for general joints).
/// The revolute z-type joint, the common case, inline; the others out of line.
template <class S>
inline JointRotation<S> localTransform(const DHJoint& j, const JointConstants& c, const S& q, Mat3T<S>& R,
                                       Vec3T<S>& ps) {
  using std::cos;
  using std::sin;
  if (j.variable != JointVariable::Theta) return localTransformOther(j, c, q, R, ps);
  const S ct = cos(q + j.theta), st = sin(q + j.theta), ca(c.ca), sa(c.sa);
  R << ct, -st * ca, st * sa, st, ct * ca, -ct * sa, S(0), sa, ca;
  ps << S(j.a), S(j.d) * sa, S(j.d) * ca;
  return {nullptr, ct, st, ca, sa};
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

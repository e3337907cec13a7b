#pragma once
// The robot model: a DH chain in the book's (standard, distal) convention with joint limits,
// link inertial parameters, actuators and base/tool frames (spec/10 §3.3, spec/20).
// A Robot is an immutable value; algorithms take it by const reference and keep their
// workspaces elsewhere (Pinocchio's Model/Data split).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "trajkit/core/frame.hpp"
#include "trajkit/core/types.hpp"
#include "trajkit/model/geometry.hpp"

namespace trajkit {

/// Which DH parameter of a row is the joint variable q (spec/10 §3.3–§3.4).
/// Theta and Alpha are revolute (κ = 1), D and A prismatic (κ = 0). A and Alpha are the
/// book's special joints along x (IBM RS-7565 q1 = a1, RPY wrist q6 = α6).
/// Revolute and Prismatic are the general joint form (URDF, KDL, Pinocchio): the DH entries
/// are unused and T_{i−1,i}(q) = origin · Rot(axis, q) or origin · Trans(axis·q), so the
/// joint axis passes through O_i and is fixed in K_i (see DHJoint::origin).
enum class JointVariable { Theta, D, A, Alpha, Revolute, Prismatic };

struct JointLimits {
  static constexpr double inf = std::numeric_limits<double>::infinity();
  double q_min = -inf, q_max = inf;  ///< rad or m
  double qd_max = inf;               ///< |q̇| bound, rad/s or m/s
  double qdd_max = inf;              ///< |q̈| bound
  double tau_max = inf;              ///< |τ| bound on the link side, N·m or N
  bool continuous = false;           ///< unlimited revolute joint: SO(2) in joint-space planning (spec/80 §S3.1)
};

/// One row of the DH table: T_{i−1,i} = Rot(z,θ)·Trans(z,d)·Trans(x,a)·Rot(x,α)   (1.120)
/// The entry named by `variable` is the joint's offset: that parameter equals offset + q.
/// A joint of the general form (variable Revolute or Prismatic) uses `origin` and `axis`
/// instead of the DH entries.
struct DHJoint {
  double theta = 0, d = 0, a = 0, alpha = 0;
  JointVariable variable = JointVariable::Theta;
  JointLimits limits;
  /// General form only: the joint frame at q = 0 in the parent's frame, T_{i−1,i}(0) = origin.
  Frame origin;
  /// General form only: unit joint axis in K_i (= in the origin frame; the motion does not move it).
  Vec3 axis = Vec3::UnitZ();

  bool revolute() const {
    return variable == JointVariable::Theta || variable == JointVariable::Alpha || variable == JointVariable::Revolute;
  }
  /// The joint is of the general form (origin + axis), not a DH row.
  bool general() const { return variable == JointVariable::Revolute || variable == JointVariable::Prismatic; }
};

/// Inertial parameters of link i, in frame K_i.
struct LinkInertia {
  double mass = 0;                      ///< kg
  Vec3 com = Vec3::Zero();              ///< centre of mass r_i in K_i, m
  Mat3 inertia = Mat3::Zero();          ///< inertia about the centre of mass, axes of K_i, kg·m²
};

/// Drive of joint i. Jm, B and Tc are motor-side values; on the link side they act as the
/// armature inertia G²·Jm, the viscous friction G²·B·q̇ and the Coulomb friction |G|·Tc
/// (Tc_pos for q̇ > 0, Tc_neg for q̇ < 0; Tc_neg is normally negative).
struct Actuator {
  double Jm = 0;      ///< rotor inertia, kg·m²
  double G = 1;       ///< gear ratio (motor angle / joint angle), sign gives the direction
  double B = 0;       ///< viscous friction, N·m·s/rad (motor side)
  double Tc_pos = 0;  ///< Coulomb friction for q̇ > 0, N·m (motor side)
  double Tc_neg = 0;  ///< Coulomb friction for q̇ < 0, N·m (motor side)
  /// Coulomb regularisation width v_s, rad/s or m/s (joint side; ≥ 0). 0: the exact
  /// discontinuous sign(q̇). > 0: sign(q̇) becomes s(q̇/v_s), s(x) = x(3 − x²)/2 for |x| < 1
  /// and exactly ±1 beyond (C¹; see trajkit/dynamics/friction.hpp), so an adaptive integrator
  /// can bring the joint to rest. Not a dynamic parameter (the regressor stays linear in Tc).
  double Tc_velocity = 0;
  /// Optional DC-motor armature circuit (spec/20 §8.4, (5.16)–(5.17)): u = R i + L di/dt + Ke·G·q̇,
  /// motor torque Kt·i, joint-side drive torque τ = G·Kt·i. All zero: the drive is commanded
  /// in torque and only τ exists as an input.
  double Kt = 0;  ///< torque constant c₂, N·m/A
  double Ke = 0;  ///< back-EMF constant c₁, V·s/rad (motor side)
  double R = 0;   ///< armature resistance, Ω
  double L = 0;   ///< armature inductance, H (0: the current follows the voltage at once)
  /// The actuator model says the input is the motor voltage.
  bool voltageDriven() const { return Kt > 0 && R > 0; }
};

struct Robot {
  std::string name;
  std::string description;
  std::vector<DHJoint> joints;
  std::vector<LinkInertia> links;     ///< one per joint (link i is moved by joint i)
  std::vector<Actuator> actuators;    ///< one per joint
  Frame base;                         ///< T_{B,0}: robot reference frame in the base frame
  Frame tool;                         ///< T_{m,E}: tool (TCP) frame in the flange frame
  Vec3 gravity = Vec3(0, 0, -9.81);   ///< gravitational acceleration in the base frame K_B
  /// Family of the closed-form inverse geometry solver that fits this chain ("puma560",
  /// "puma_book", "elbow", "stanford", "scara"), empty when only the numeric solver applies.
  std::string ik_family;
  /// Link collision geometry (spec/80 §S2.2): empty, or one shape list per link 0..n.
  RobotGeometry geometry;

  int dof() const { return static_cast<int>(joints.size()); }
};

/// T_{i−1,i}(q) for one joint: the DH row's (1.120), or origin · Rot(axis, q) (Rodrigues (1.33))
/// and origin · Trans(axis·q) for the general form.
template <class S>
FrameT<S> dhTransform(const DHJoint& j, const S& q) {
  using std::cos;
  using std::sin;
  if (j.variable == JointVariable::Revolute)
    return FrameT<S>(j.origin.R.cast<S>() * rotAxis(Vec3T<S>(j.axis.cast<S>()), q), j.origin.p.cast<S>());
  if (j.variable == JointVariable::Prismatic)
    return FrameT<S>(j.origin.R.cast<S>(), j.origin.p.cast<S>() + (j.origin.R * j.axis).cast<S>() * q);
  S theta(j.theta), d(j.d), a(j.a), alpha(j.alpha);
  switch (j.variable) {
    case JointVariable::Theta: theta += q; break;
    case JointVariable::D: d += q; break;
    case JointVariable::A: a += q; break;
    case JointVariable::Alpha: alpha += q; break;
    default: break;  // general form: handled above
  }
  const S ct = cos(theta), st = sin(theta), ca = cos(alpha), sa = sin(alpha);
  FrameT<S> t;
  t.R << ct, -st * ca, st * sa, st, ct * ca, -ct * sa, S(0), sa, ca;
  t.p << a * ct, a * st, d;
  return t;
}

/// Checks the model's internal consistency (sizes, finite numbers, positive masses,
/// positive semi-definite inertias satisfying the triangle inequality, orthonormal frames).
/// Throws trajkit::Error (BadInput) naming the joint and field.
void validate(const Robot& robot);

/// Concatenates chains (arm + wrist): the joints, links and actuators of `second` follow
/// those of `first`; the result keeps first's base, second's tool, first's gravity.
Robot concatenate(const Robot& first, const Robot& second, const std::string& name);

}  // namespace trajkit

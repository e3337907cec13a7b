#pragma once
// Velocity and acceleration inverse kinematics (spec/10 §7.2–§7.4, §7.10):
//  * the velocity algorithm q̇ = J^# [v; ω] (2.33) — J⁻¹ for a square Jacobian, the minimum-norm
//    solution Jᵀ(JJᵀ)⁻¹y (2.41) for m > 6, the least-squares solution (JᵀJ)⁻¹Jᵀy (2.46) for
//    m < 6 (errata #25: the condition is dim q < 6);
//  * the decomposition for a spherical wrist (2.52)–(2.61) with the corrected superscripts ^{6*}
//    (errata #27): the TCP twist is moved to the wrist centre, where ^{6*}J_{6*} = [[A, 0], [B, C]]
//    (2.58) is block lower triangular, and q̇_A = A⁻¹ ^{6*}v, q̇_B = C⁻¹(^{6*}ω − B q̇_A);
//  * the acceleration algorithm q̈ = J^# {[a; ε] − J̇q̇} (2.103), and its spherical-wrist form with
//    the TCP → wrist-centre acceleration shift (2.104)–(2.105).
//
// Singular configurations (rank J below min(6, m), or a singular A or C block) are reported by a
// flag and status, never by NaN: the joint rates are then the truncated-SVD pseudo-inverse
// solution J⁺y (the minimum-norm least-squares one; for the wrist decomposition, block by block),
// which is finite but reproduces only the part of the twist the robot can produce.
//
// Not templated on the scalar (unlike jacobian.hpp / motion.hpp): the pseudo-inverse solvers of
// core (minNormSolve / leastSquaresSolve, SVD with rank decisions) are double-only, and rank
// decisions have no meaningful derivative.
#include "trajkit/core/frame.hpp"
#include "trajkit/core/types.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// Which formula of §7.2 was applied (by the shape of J, 6×m).
enum class DifferentialIkMethod {
  Inverse,       ///< m = 6: J^# = J⁻¹   (2.33)
  MinimumNorm,   ///< m > 6: Jᵀ(JJᵀ)⁻¹    (2.41)
  LeastSquares,  ///< m < 6: (JᵀJ)⁻¹Jᵀ    (2.46)
  BlockTriangular,  ///< spherical-wrist decomposition (2.60)–(2.61)
};

enum class DifferentialIkStatus {
  Ok,        ///< the formula applied: J (or A and C) invertible in the sense of the method
  Singular,  ///< rank deficient (see `singular`): result is the pseudo-inverse fallback
};

const char* toString(DifferentialIkMethod method);
const char* toString(DifferentialIkStatus status);

struct VelocityIkOptions {
  /// Singular values below rank_tol·σ_max count as zero (core's LinearSolveOptions). Default
  /// 1e-10: a Jacobian whose condition number exceeds 1e10 is treated as singular.
  double rank_tol = 1e-10;
  /// Spherical wrist: the 3×3 block M ∈ {A, C} is singular when |det M| ≤ block_tol·‖M‖_F³
  /// (the scale-free test of inverse3x3Cofactor). Default 1e-10.
  double block_tol = 1e-10;
  /// Spherical-wrist structure test: the three wrist axes must pass within wrist_tol·L of one
  /// point (L = sum of the chain's constant |d|, |a| plus ‖p_{m,E}‖) and adjacent wrist axes
  /// must not be parallel (sine of their angle above wrist_tol). Default 1e-9.
  double wrist_tol = 1e-9;
};

/// What every solve reports besides the joint rates / accelerations.
struct DifferentialIkReport {
  DifferentialIkStatus status = DifferentialIkStatus::Ok;
  DifferentialIkMethod method = DifferentialIkMethod::Inverse;
  bool singular = false;  ///< rank < min(6, m) (or A / C singular); never signalled by NaN
  int rank = 0;           ///< numerical rank of J (of the 6×6 ^{6*}J_{6*} for the wrist decomposition)
  double sigma_min = 0;   ///< smallest of the min(6, m) singular values of J (of ^{6*}J_{6*})
  double sigma_max = 0;   ///< largest singular value of J (of ^{6*}J_{6*})
  /// ‖J x − y‖ with y the right-hand side: 0 up to rounding when the twist (acceleration) is
  /// reachable; the least-squares residual for m < 6 or at a singularity.
  double residual = 0;
};

struct VelocityIkResult : DifferentialIkReport {
  VecX qd;  ///< joint rates, rad/s or m/s
};

struct AccelerationIkResult : DifferentialIkReport {
  VecX qdd;  ///< joint accelerations, rad/s² or m/s²
};

/// The velocity algorithm (2.33): q̇ = J^# twist, twist = [v; ω] in the Jacobian's point/frame.
/// m = 6: J⁻¹ (2.33); m > 6: minimum norm (2.41); m < 6: least squares (2.46), via core's
/// minNormSolve / leastSquaresSolve (SVD). BadInput for non-finite input or an empty J.
VelocityIkResult velocityIK(const Mat6X& J, const Vec6& twist, const VelocityIkOptions& options = {});

/// Robot level: J of the chosen point/frame at q (jacobian.hpp), then velocityIK. (v, ω) are
/// given at that point in that frame's axes, e.g. World: the TCP velocity in K_B, Tool: in K_E.
VelocityIkResult velocityIK(const Robot& robot, const VecX& q, const Vec3& v, const Vec3& omega,
                            JacobianFrame frame = JacobianFrame::World,
                            const VelocityIkOptions& options = {});

/// The acceleration algorithm (2.103): q̈ = J^# {[a; ε] − J̇q̇}, with Jdot_qdot = J̇q̇ in the same
/// point/frame as J (e.g. jacobianDotTimesQdot). Method choice as in velocityIK.
AccelerationIkResult accelerationIK(const Mat6X& J, const Vec6& Jdot_qdot, const Vec3& a, const Vec3& epsilon,
                                    const VelocityIkOptions& options = {});

/// Robot level: J and J̇q̇ = jacobianDotTimesQdot(robot, q, qd, frame) (motion.hpp), then (2.103).
/// (a, ε) are the acceleration and angular acceleration of the frame's point in its axes.
AccelerationIkResult accelerationIK(const Robot& robot, const VecX& q, const VecX& qd, const Vec3& a,
                                    const Vec3& epsilon, JacobianFrame frame = JacobianFrame::World,
                                    const VelocityIkOptions& options = {});

// ---- spherical-wrist decomposition (2.52)–(2.61), (2.104)–(2.105) ----------------------------

/// The frames of (2.52)–(2.54) at q. K_{6*} has the orientation of K_6 and its origin at the wrist
/// centre (the common point of the last three joint axes), so T_{0,6*} = (A_{0,6}, w).
struct SphericalWristFrames {
  Frame T_06;       ///< T_{0,6} (flange)
  Frame T_06s;      ///< T_{0,6*}: wrist centre w = T_06s.p in K_0, axes of K_6
  Frame T_6sE;      ///< T_{6*,E} = T_{0,6*}⁻¹ T_{0,6} T_{6,E}   ((2.54) for a wrist with a6 = 0)
  Frame T_BE;       ///< T_{B,E} (1.114)
};

/// Whether the robot has m = 6 and a spherical wrist: joints 4–6 revolute (about z, or about x by
/// §3.4) with axes through one point and no two adjacent axes parallel. A configuration-free
/// property of the DH constants (checked at q = 0).
bool hasSphericalWrist(const Robot& robot, const VelocityIkOptions& options = {});

/// The frames at q. BadInput (saying why) when the robot has no spherical wrist.
SphericalWristFrames sphericalWristFrames(const Robot& robot, const VecX& q, const VelocityIkOptions& options = {});

/// ^{6*}J_{6*} = [[A, 0], [B, C]] (2.58): the Jacobian of the wrist centre in K_6 axes, from ^0J_m
/// by the twist shift v_w = v_m + ω × (w − p_{0,6}) and the rotation A_{0,6}ᵀ. The upper-right
/// block is zero up to rounding for a spherical wrist. BadInput as sphericalWristFrames.
Mat6 wristCentreJacobian(const Robot& robot, const VecX& q, const VelocityIkOptions& options = {});

/// (2.56)–(2.57): [^{6*}v_{6*}; ^{6*}ω_{6*}] from the TCP twist [^Ev_E; ^Eω_E] (K_E axes),
/// = A_{6*,E}{^Ev_E + ^Eω_E × (−A_{6*,E}⁻¹ p_{6*,E})}, A_{6*,E} ^Eω_E (the rigid-body rule (2.1)–(2.2)).
Vec6 tcpToWristCentreVelocity(const Frame& T_6sE, const Vec3& v_E, const Vec3& omega_E);

/// (2.104)–(2.105): [^{6*}a_{6*}; ^{6*}ε_{6*}] from ^Ea_E, ^Eε_E and ^Eω_E (K_E axes), with
/// r = −A_{6*,E}⁻¹ p_{6*,E}: A_{6*,E}{a_E + ε_E × r + ω_E × (ω_E × r)}, A_{6*,E} ε_E (rule (B.26)).
Vec6 tcpToWristCentreAcceleration(const Frame& T_6sE, const Vec3& omega_E, const Vec3& a_E, const Vec3& epsilon_E);

/// What the decomposition reports besides the joint vector.
struct SphericalWristReport : DifferentialIkReport {  // method = BlockTriangular
  bool arm_singular = false;    ///< A singular: |det A| ≤ block_tol·‖A‖_F³ (q̇_A from A⁺)
  bool wrist_singular = false;  ///< C singular (e.g. θ5 = 0 on a Puma; q̇_B from C⁺)
  double det_A = 0, det_C = 0;  ///< by the cofactors (2.51)
  Mat6 J_wc = Mat6::Zero();     ///< ^{6*}J_{6*} (2.58)
  Vec6 rhs = Vec6::Zero();      ///< the wrist-centre twist (2.56)–(2.57), or [a; ε]_{6*} − J̇_{6*}q̇
  SphericalWristFrames frames;
};

struct SphericalWristVelocityIkResult : SphericalWristReport {
  VecX qd;
};

struct SphericalWristAccelerationIkResult : SphericalWristReport {
  VecX qdd;
};

/// (2.55)–(2.61): q̇ from the TCP velocity ^Bv_E and angular velocity ^Bω_E (base frame K_B).
/// ^Ev_E = A_{B,E}ᵀ ^Bv_E, ^Eω_E = A_{B,E}ᵀ ^Bω_E (2.55); the wrist-centre twist (2.56)–(2.57);
/// q̇_A = A⁻¹ ^{6*}v_{6*} (2.60), q̇_B = C⁻¹{^{6*}ω_{6*} − B q̇_A} (2.61), the inverses by the
/// cofactors (2.49)–(2.51). A singular A or C is flagged and its block solved by the truncated
/// pseudo-inverse. BadInput for a robot without a spherical wrist or wrong sizes.
SphericalWristVelocityIkResult sphericalWristVelocityIK(const Robot& robot, const VecX& q, const Vec3& v_E,
                                                        const Vec3& omega_E, const VelocityIkOptions& options = {});

/// (2.103) with the decomposition: the TCP acceleration ^Ba_E, ^Bε_E (K_B) is moved to the wrist
/// centre by (2.104)–(2.105) (ω_E from q̇), J̇_{6*}q̇ is jacobianDotTimesQdot (Flange) shifted to
/// the wrist centre by (B.26), and [[A, 0], [B, C]] q̈ = [a; ε]_{6*} − J̇_{6*}q̇ is solved as in
/// (2.60)–(2.61).
SphericalWristAccelerationIkResult sphericalWristAccelerationIK(const Robot& robot, const VecX& q, const VecX& qd,
                                                                const Vec3& a_E, const Vec3& epsilon_E,
                                                                const VelocityIkOptions& options = {});

}  // namespace trajkit

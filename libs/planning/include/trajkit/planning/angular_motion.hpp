#pragma once
// Angular velocity and angular acceleration along a planned orientation, spec/30 §S9
// (book §4.5.3, Examples 4.1–4.4). Every ω and ε here is the FIXED-frame one, [ω×] = A′A⁻¹
// (B.9), expressed in the frame in which the planned rotation is applied.
#include "trajkit/core/frame.hpp"
#include "trajkit/core/types.hpp"

namespace trajkit {

/// Angular velocity and angular acceleration of one orientation function A(t).
struct AngularMotion {
  Vec3 omega = Vec3::Zero();    ///< ω, rad/s
  Vec3 epsilon = Vec3::Zero();  ///< ε = ω′, rad/s²
};

/// Linear and angular velocity and acceleration of a frame origin / frame.
struct FrameRates {
  Vec3 v = Vec3::Zero();        ///< origin velocity, m/s
  Vec3 a = Vec3::Zero();        ///< origin acceleration, m/s²
  Vec3 omega = Vec3::Zero();    ///< angular velocity, rad/s
  Vec3 epsilon = Vec3::Zero();  ///< angular acceleration, rad/s²
};

// --- Example 4.2: Rot(t(t), ϑ(t)) with a unit, time-varying axis -----------------------------

/// ω = t ϑ̇ + (1 − C_ϑ)(t × t′) + S_ϑ t′   (4.109). Needs ‖t‖ = 1 and ⟨t, t′⟩ = 0.
Vec3 axisAngleOmega(const Vec3& t, const Vec3& td, double theta, double thetad);

/// ε = d/dt (4.109) = t ϑ̈ + t′ϑ̇ + S_ϑϑ̇(t × t′) + (1 − C_ϑ)(t × t″) + C_ϑϑ̇ t′ + S_ϑ t″ (S9 [DER]).
Vec3 axisAngleEpsilon(const Vec3& t, const Vec3& td, const Vec3& tdd, double theta,
                      double thetad, double thetadd);

/// ω and ε of A(t) = exp([r(t)×]) = Rot(r/|r|, |r|) for a rotation vector r(t) (S9 [DER]):
/// t = r/|r|, φ̇ = tᵀr′, t′ = (r′ − tφ̇)/φ, t″ = (r″ − 2t′φ̇ − tφ̈)/φ, φ̈ = t′ᵀr′ + tᵀr″, then
/// (4.109) and its derivative. Below |r| < smallAngle the equivalent form ω = J_l(r) r′ with the
/// series of J_l(r) = I + (1−C)/φ²[r×] + (φ−S)/φ³[r×]² is used (it tends to ω = r′, ε = r″),
/// so r = 0 is allowed.
AngularMotion rotationVectorMotion(const Vec3& r, const Vec3& rd, const Vec3& rdd,
                                   double smallAngle = 1e-4);

/// The same quantities by the left-Jacobian form ω = J_l(r) r′, ε = J_l r″ + J̇_l r′ (any |r|,
/// series below smallAngle). An independent method, used to cross-check (4.109).
AngularMotion rotationVectorMotionJl(const Vec3& r, const Vec3& rd, const Vec3& rdd,
                                     double smallAngle = 1e-4);

// --- Example 4.1 / S1.3: Euler ZYZ angles e = (φ, ϑ, ψ) ---------------------------------------

/// J_E(φ, ϑ) (ω = J_E ė, rows 4–6 of (2.91)) is core's eulerRatesMatrix (core/euler.hpp).
/// J̇_E: ε = J_E ë + J̇_E ė, rows 4–6 of (2.100).
Mat3 eulerZYZRateMatrixDot(double phi, double theta, double phid, double thetad);
AngularMotion eulerZYZMotion(const Vec3& e, const Vec3& ed, const Vec3& edd);

// --- Example 4.3: Paul's Rot(t(φ), ϑ)·Rot(z, ψ), t = (−S_φ, C_φ, 0) ---------------------------

/// M(φ, ϑ) of (4.114): ω₁ = M (φ̇, ϑ̇, ψ̇).
Mat3 paulRateMatrix(double phi, double theta);
/// Ṁ of (4.115): ε₁ = M (φ̈, ϑ̈, ψ̈) + Ṁ (φ̇, ϑ̇, ψ̇).
Mat3 paulRateMatrixDot(double phi, double theta, double phid, double thetad);
/// ang = (φ, ϑ, ψ) with rates; ω₁, ε₁ in the POS_BC frame   (4.114), (4.115).
AngularMotion paulDriveMotion(const Vec3& ang, const Vec3& angd, const Vec3& angdd);

// --- Example 4.4 (corrected, FIX-E9): the flange K_m along T_{0,m} = COORD·X(t)·TOOL⁻¹ --------

/// Rates of K_m in K₀ for T_{0,m}(t) = COORD(s(t))·X(t)·TOOL⁻¹ where COORD has constant
/// orientation (conveyor (4.119)):
///   v = ċ + A⋆{p′ + ω₁ × p₁}                          (4.124)
///   a = c̈ + A⋆{p″ + ε₁ × p₁ + ω₁ × (ω₁ × p₁)}         (4.125)
///   ω = A⋆ω₁, ε = A⋆ε₁                                 (4.126), (4.127)
/// with p₁ = R_rel·(−A_TOOLᵀ p_TOOL)   (4.123).
/// For Paul's method X = POS_BC·D(t), A⋆ = A_COORD·A_{POS,BC} [FIX-E9], R_rel = Rot(t,ϑ)Rot(z,ψ)
/// and p′, ω₁ are expressed in POS_BC; for the other methods A⋆ = A_COORD and R_rel = A_POS(t).
/// coordOriginVel/Acc = A_{B,0}ᵀ e_CONV ṡ and A_{B,0}ᵀ e_CONV s̈ (the COORD origin's motion).
FrameRates flangeRates(const Vec3& coordOriginVel, const Vec3& coordOriginAcc,
                       const Mat3& Astar, const Mat3& Rrel, const Vec3& dp, const Vec3& ddp,
                       const Vec3& omega1, const Vec3& epsilon1, const Frame& tool);

}  // namespace trajkit

#pragma once
// Orientation interpolation of one Cartesian segment B′ → B → C (spec/30 §S6.2, §S7, §S8):
// every orientation mode of §4.5, all expressed relative to B (A_B is the segment's base).
//
//  * EulerZYZ      §4.5 (i), Ex. 4.1: (φ, ϑ, ψ) of A_B′, A_B, A_C blended as fictitious joints;
//                  ω = J_E ė, ε = J_E ë + J̇_E ė (S1.3). ω is nonlinear in t on the straight part.
//  * SingleAxis    (4.54), (4.58a): the rotation vector tφ goes aα → 0 → bβ, blended
//                  coordinate-wise; A = A_B·Rot(t(t), φ(t)). With BlendKind::Quartic this is
//                  the rotation-vector quartic of §4.5.2.
//  * TwoAxis       (4.58b): A = A_B·Rot(a, α(t))·Rot(b, β(t)) with α: α → 0 → 0, β: 0 → 0 → β.
//  * RotVecQuartic (4.75)–(4.82): SingleAxis with the quartic blend, whatever BlendKind says.
//  * PaulDrive     (4.89)–(4.104): Rot(t(φ(t)), ϑ(t))·Rot(z, ψ(t)) after B, φ linear on [−τ, τ)
//                  (4.104) then held (φ̇ is the right limit at t = τ, so a segment with T = 2τ
//                  switches on the held axis), ϑ and ψ blended; axis flip of fig. 4.9 (S8.3).
//                  ω jumps by 2|sin(ϑ/2)|·|φ̇| at ±τ (S8.3 [DER]); translation stays C².
// Rotation vectors come from (4.50)–(4.51) / (4.75)–(4.76): Rot(a, α) = A_B⁻¹A_B′,
// Rot(b, β) = A_B⁻¹A_C, α, β ∈ [0, π] (S1.1), i.e. core's axisAngle / rotationVector.
#include <string>

#include "trajkit/core/types.hpp"
#include "trajkit/planning/blend.hpp"
#include "trajkit/planning/drive_transform.hpp"

namespace trajkit {

enum class OrientationMode {
  EulerZYZ,       ///< §4.5 (i), Example 4.1
  SingleAxis,     ///< (4.58a): one time-varying axis, rotation vector blended
  TwoAxis,        ///< (4.58b): two fixed axes a, b
  RotVecQuartic,  ///< (4.80)–(4.82): SingleAxis with the quartic blend
  PaulDrive,      ///< (4.89)–(4.104): Paul's drive transform
};

const char* toString(OrientationMode mode);
/// "euler_zyz", "single_axis", "two_axis", "rotvec_quartic", "paul" (S14.2); throws (bad
/// input) on anything else, listing the accepted names.
OrientationMode orientationModeFromString(const std::string& name);

/// Orientation, angular velocity and angular acceleration at one instant (fixed frame, the
/// frame in which A_B is given).
struct OrientationSample {
  Mat3 R = Mat3::Identity();
  Vec3 omega = Vec3::Zero();
  Vec3 epsilon = Vec3::Zero();
};

/// The Euler ZYZ angles of R closest to `reference` (both branches, each angle shifted by
/// multiples of 2π; in the gimbal cases the free angle is split so that φ stays at the
/// reference). Used to keep the fictitious TTTRRR coordinates continuous.
Vec3 eulerZYZNear(const Mat3& R, const Vec3& reference);

/// The orientation part of one planning unit, in relative time t ∈ [−τ, T] (t = 0 at B).
class OrientationSegment {
 public:
  OrientationSegment() = default;
  /// Plans the orientation from A_B′ (at t = −τ) through (near) A_B to A_C (at t = T).
  /// Throws (bad input) if τ ≤ 0 or T < 2τ.
  OrientationSegment(OrientationMode mode, BlendKind kind, const Mat3& A_Bprime, const Mat3& A_B,
                     const Mat3& A_C, double tau, double T);

  OrientationSample evaluate(double t) const;

  /// The angle that sets T through ω_max for this mode (T ≥ angle/ω_max): β for the
  /// rotation-vector and two-axis modes (4.56), (4.88); √(ϑ_C² + ψ_C²) for Paul (S8.3);
  /// |Δφ| + |Δϑ| + |Δψ| for Euler angles (|ω| ≤ |φ̇| + |ϑ̇| + |ψ̇| since J_E has unit columns).
  static double travelAngle(OrientationMode mode, const Mat3& A_Bprime, const Mat3& A_B,
                            const Mat3& A_C);

  OrientationMode mode() const { return mode_; }
  BlendKind kind() const { return kind_; }
  double tau() const { return tau_; }
  double T() const { return T_; }
  /// (a, α) and (b, β) of (4.50)–(4.51) as rotation vectors aα and bβ.
  const Vec3& rotvecBprime() const { return aAlpha_; }
  const Vec3& rotvecC() const { return bBeta_; }
  /// Paul's end parameters after the degenerate-axis rule and the axis flip (PaulDrive only).
  const DriveParams& driveBprime() const { return driveBp_; }
  const DriveParams& driveC() const { return driveC_; }
  bool axisFlipped() const { return flipped_; }

 private:
  OrientationMode mode_ = OrientationMode::RotVecQuartic;
  BlendKind kind_ = BlendKind::Quartic;
  double tau_ = 0, T_ = 0;
  Mat3 A_B_ = Mat3::Identity();
  Vec3 aAlpha_ = Vec3::Zero(), bBeta_ = Vec3::Zero();
  // SingleAxis/RotVecQuartic: the rotation vector; EulerZYZ: (φ, ϑ, ψ) (absolute, not A_B-relative)
  BlendSegment<Vec3> vec_;
  // TwoAxis: α(t), β(t); PaulDrive: ϑ(t), ψ(t)
  BlendSegment<double> s1_, s2_;
  Vec3 axisA_ = Vec3::UnitX(), axisB_ = Vec3::UnitX();
  DriveParams driveBp_, driveC_;
  bool flipped_ = false;
};

}  // namespace trajkit

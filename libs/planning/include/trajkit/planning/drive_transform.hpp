#pragma once
// Paul's "drive transform" (spec/30 §S8.3, book (4.89)–(4.104); Paul 1981 pp. 139–151):
// D = Trans(x,y,z)·Rot(t(φ), ϑ)·Rot(z, ψ) with the axis t(φ) = Rot(z, φ)·(0,1,0) — the y axis
// turned by φ about z. Extraction of (x, y, z, φ, ϑ, ψ) from two frames, and the axis flip of
// fig. 4.9 that keeps the change of the axis azimuth within ±90°.
#include "trajkit/core/frame.hpp"

namespace trajkit {

/// The six drive parameters. x, y, z are expressed in the first frame (POS_BC).
struct DriveParams {
  double x = 0, y = 0, z = 0;
  double phi = 0;    ///< azimuth of the axis t = (−S_φ, C_φ, 0)   (4.95)
  double theta = 0;  ///< rotation about t; ∈ [0, π] as extracted, may be negative after a flip
  double psi = 0;    ///< twist about z
  /// false when |S_ϑ| < tol at extraction: φ is undefined (atan2(0, 0)) and was set to 0.
  bool axisDefined = true;

  Vec3 position() const { return Vec3(x, y, z); }
};

/// t(φ) = Rot(z, φ)(0, 1, 0)ᵀ = (−S_φ, C_φ, 0)ᵀ   (4.90), (4.95) [E8: a direction]
Vec3 driveAxis(double phi);

/// R = Rot(t(φ), ϑ), the closed form of (4.95) with V = 1 − C_ϑ.
Mat3 driveAxisRotation(double phi, double theta);

/// R·Rot(z, ψ): the rotational part of D   (4.96)
Mat3 driveRotation(double phi, double theta, double psi);

/// D(x, y, z, φ, ϑ, ψ)   (4.91), (4.96)
Frame driveMatrix(const DriveParams& d);

/// (x, y, z, φ, ϑ, ψ) with D = P₁⁻¹P₂   (4.97)–(4.103): φ = atan2(m₁ᵀn₂, l₁ᵀn₂),
/// ϑ = atan2(C_φ l₁ᵀn₂ + S_φ m₁ᵀn₂, n₁ᵀn₂) ∈ [0, π], ψ = atan2(S_ψ, C_ψ) by (4.103).
/// If S_ϑ < degenerateTol, φ is set to 0 and axisDefined = false (S8.3 [IMPL]).
DriveParams driveFromFrames(const Frame& P1, const Frame& P2, double degenerateTol = 1e-10);

/// Prepares the B′ and C ends of one segment for (4.104), S8.3 [IMPL]:
///  1. degenerate axis: an undefined φ takes the other end's φ (0 if both are undefined);
///  2. axis flip (fig. 4.9): φ_B′ is shifted by a multiple of 2π so that d = φ_C − φ_B′ ∈ [−π, π);
///     if |d| > π/2, then t_B′ := −t_B′ (φ_B′ += π·sign d) and ϑ_B′ := −ϑ_B′. D(B′) is unchanged
///     because Rot(−t, −ϑ) = Rot(t, ϑ); afterwards |φ_C − φ_B′| ≤ π/2.
/// Returns true if the axis was flipped.
bool applyAxisFlip(DriveParams& Bprime, DriveParams& C);

}  // namespace trajkit

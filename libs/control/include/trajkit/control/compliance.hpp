#pragma once
// Compliance of a robot held by joint stiffnesses, the compliance centre, virtual compliance in a
// direction, and the generalised centroid of the inverse inertia (spec/40 §3.2–§3.3, book §6.2).
// Twists and wrenches are ordered [linear; angular], as the Jacobians of trajkit/kinematics are.
#include <optional>

#include "trajkit/core/types.hpp"

namespace trajkit::control {

/// C = J diag(k⁻¹) Jᵀ   (6.11); any J (6×n, e.g. the 6×4 SCARA). k > 0 per joint.
Mat6 complianceMatrix(const Mat6X& J, const VecX& k);

/// K = J⁻ᵀ diag(k) J⁻¹   (6.10); J must be square (6×6) and non-singular (Numerical error otherwise).
Mat6 stiffnessMatrix(const Mat6X& J, const VecX& k);

/// J_r = [J1 − [r×]J2; J2], the Jacobian of the point r (from the Jacobian's origin, same axes)   (6.19)
Mat6X shiftJacobian(const Mat6X& J, const Vec3& r);

/// C_r, the compliance about the point r   (6.22); equals J_r diag(k⁻¹) J_rᵀ for C of (6.11).
Mat6 shiftPoint(const Mat6& C, const Vec3& r);

/// The compliance centre r_c with C12 − [r_c×]C22 = 0   (6.23), when one exists: the
/// least-squares solution of the 9 linear equations in r_c, accepted when its residual is at most
/// `tolerance`·max(‖C12‖, ‖C22‖). Where r_c is not unique (planar motion: C22 = diag(0, 0, c)), the
/// minimum-norm one is returned, (−b/c, a/c, 0) of (6.29) with a = C12[0,2], b = C12[1,2].
std::optional<Vec3> complianceCentre(const Mat6& C, double tolerance = 1e-10);

/// c_r = nᵀ C11,r n, the compliance at the point r in the unit direction n   (6.30), (6.31)
double virtualCompliance(const Mat6& C, const Vec3& r, const Vec3& n);

/// ∂c_r/∂r = 2([n×]C12ᵀn + [n×]ᵀC22[n×]r) = 2[n×](C12ᵀ − C22[r×]ᵀ)n, from the corrected (6.33)
/// ("+2[n×]C12ᵀn"); zero where r is stationary for the direction n   (6.34c), (6.35)
Vec3 virtualComplianceGradient(const Mat6& C, const Vec3& r, const Vec3& n);

/// The principal directions of C11,r: its eigenvalues in increasing order and unit eigenvectors
/// (columns), n_min/n_max of the smallest and largest compliance   (6.34a), (6.34b)
struct ExtremalDirections {
  Vec3 eigenvalues;  ///< λ_min, λ_mid, λ_max
  Mat3 directions;   ///< column k: the unit direction of eigenvalues[k]
  double lambdaMin() const { return eigenvalues[0]; }
  double lambdaMax() const { return eigenvalues[2]; }
  Vec3 nMin() const { return directions.col(0); }
  Vec3 nMax() const { return directions.col(2); }
};
ExtremalDirections extremalDirections(const Mat6& C, const Vec3& r);

/// G = J H⁻¹ Jᵀ, the inverse inertia seen at the Jacobian's point (Asada–Ogawa; Table 6.1:
/// diag(k⁻¹) ↔ H⁻¹)   (6.36). H symmetric positive definite (Numerical error otherwise).
Mat6 inverseInertia(const Mat6X& J, const MatX& H);

/// The generalised centroid: the compliance centre of G = J H⁻¹ Jᵀ, where G_rc is block-diagonal
/// (6.36) and a force through it causes no angular acceleration when h1, h2 vanish (6.37)–(6.38).
std::optional<Vec3> generalizedCentroid(const Mat6X& J, const MatX& H, double tolerance = 1e-10);

}  // namespace trajkit::control

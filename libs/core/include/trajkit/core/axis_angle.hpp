#pragma once
// Orientation as a rotation by φ about a unit axis t (spec/10 §2.8, book §1.4): extraction
// from a rotation matrix, and the rotation vector r = φ t with its inverse.
#include "trajkit/core/types.hpp"

namespace trajkit {

enum class AxisAngleStatus {
  Ok,        ///< φ ∈ (0, π) well away from both ends: (t, φ) is the unique solution
  AnyAxis,   ///< φ ≈ 0 (φ < Options::tol): every t is a solution; t is a best guess
  HalfTurn,  ///< φ ≈ π (π − φ < Options::tol): t and −t are both solutions
};

const char* toString(AxisAngleStatus status);

enum class AxisAngleMethod {
  /// Book formulas away from the ends; t = vex-part / (2 S_φ) for φ ≤ π/2 and the symmetric
  /// part (R + Rᵀ)/2 = C_φ I + (1 − C_φ) t tᵀ for φ > π/2 (accurate up to and at φ = π).
  Robust,
  /// The book variant (1.55)–(1.59) as printed. It is undefined at φ = π (all the signs are
  /// lost) and ill-conditioned near 0; throws a numerical Error when S_φ < tol and C_φ < 0.
  Book,
};

struct AxisAngleOptions {
  AxisAngleMethod method = AxisAngleMethod::Robust;
  /// Width (rad) of the bands φ < tol ("any axis") and π − φ < tol ("half turn").
  /// Default 1e-10: far above rounding (≈1e-16) and far below any angle a robot resolves.
  double tol = 1e-10;
};

template <class S>
struct AxisAngleT {
  Vec3T<S> t = Vec3T<S>::UnitZ();  ///< unit axis
  S phi = S(0);                    ///< rotation angle, φ ∈ [0, π]   (1.53)
  AxisAngleStatus status = AxisAngleStatus::AnyAxis;
};
using AxisAngle = AxisAngleT<double>;

/// (t, φ) with Rot(t, φ) = R, φ ∈ [0, π]   (1.55)–(1.59). R must be a rotation matrix.
template <class S>
AxisAngleT<S> axisAngle(const Mat3T<S>& R, const AxisAngleOptions& options = {});

/// The rotation vector φ t ∈ R³, ‖φ t‖ ≤ π; 0 for the identity. At φ = π either sign.
template <class S>
Vec3T<S> rotationVector(const Mat3T<S>& R);

/// Rot(r/‖r‖, ‖r‖) = I + (S_φ/φ)[r×] + ((1 − C_φ)/φ²)[r×]², the Rodrigues formula (1.44)
/// written in r; series coefficients near φ = 0, so it is exact and smooth there too.
template <class S>
Mat3T<S> rotationFromVector(const Vec3T<S>& r);

extern template AxisAngleT<double> axisAngle(const Mat3T<double>&, const AxisAngleOptions&);
extern template Vec3T<double> rotationVector(const Mat3T<double>&);
extern template Mat3T<double> rotationFromVector(const Vec3T<double>&);

}  // namespace trajkit

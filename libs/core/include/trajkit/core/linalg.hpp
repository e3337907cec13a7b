#pragma once
// Small linear-algebra helpers of spec/10 §7.2–§7.3: the 3×3 cofactor inverse (2.49)–(2.51),
// the block-lower-triangular 6×6 inverse (2.48), and the pseudo-inverse solutions of the
// velocity algorithm, minimum norm (2.41) and least squares (2.46), with rank reporting.
#include <cmath>

#include "trajkit/core/error.hpp"
#include "trajkit/core/types.hpp"

namespace trajkit {

/// det M by (2.51): a11 A11 + a12 A12 + a13 A13.
template <class S>
S det3x3Cofactor(const Mat3T<S>& M) {
  return M(0, 0) * (M(1, 1) * M(2, 2) - M(1, 2) * M(2, 1)) +
         M(0, 1) * (M(1, 2) * M(2, 0) - M(1, 0) * M(2, 2)) +
         M(0, 2) * (M(1, 0) * M(2, 1) - M(1, 1) * M(2, 0));
}

/// M⁻¹ = adj(M) / det M   (2.49)–(2.51). Throws a numerical Error when
/// |det M| ≤ singular_tol · ‖M‖_F³ (M singular to working precision).
template <class S>
Mat3T<S> inverse3x3Cofactor(const Mat3T<S>& M, double singular_tol = 1e-14) {
  using std::abs;
  const auto& a = M;
  // Cofactors A_ij   (2.50)
  const S A11 = a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1), A12 = a(1, 2) * a(2, 0) - a(1, 0) * a(2, 2),
          A13 = a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0);
  const S A21 = a(0, 2) * a(2, 1) - a(0, 1) * a(2, 2), A22 = a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0),
          A23 = a(0, 1) * a(2, 0) - a(0, 0) * a(2, 1);
  const S A31 = a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1), A32 = a(0, 2) * a(1, 0) - a(0, 0) * a(1, 2),
          A33 = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
  const S det = a(0, 0) * A11 + a(0, 1) * A12 + a(0, 2) * A13;  // (2.51)
  const S scale = M.norm();
  if (!(abs(det) > S(singular_tol) * scale * scale * scale))
    throwNumerical("inverse3x3Cofactor: the matrix is singular (|det| below tolerance)");
  Mat3T<S> inv;  // transposed cofactor matrix   (2.49)
  inv << A11, A21, A31, A12, A22, A32, A13, A23, A33;
  return inv / det;
}

/// [[A, 0], [B, C]]⁻¹ = [[A⁻¹, 0], [−C⁻¹ B A⁻¹, C⁻¹]] for 3×3 blocks A, C   (2.47)–(2.48).
/// Throws a numerical Error if A or C is singular.
template <class S>
Mat6T<S> blockLowerTriangularInverse(const Mat6T<S>& J, double singular_tol = 1e-14) {
  const Mat3T<S> Ainv = inverse3x3Cofactor<S>(J.template topLeftCorner<3, 3>(), singular_tol);
  const Mat3T<S> Cinv = inverse3x3Cofactor<S>(J.template bottomRightCorner<3, 3>(), singular_tol);
  Mat6T<S> out = Mat6T<S>::Zero();
  out.template topLeftCorner<3, 3>() = Ainv;
  out.template bottomRightCorner<3, 3>() = Cinv;
  out.template bottomLeftCorner<3, 3>() = -Cinv * J.template bottomLeftCorner<3, 3>() * Ainv;
  return out;
}

struct LinearSolveOptions {
  /// Singular values below rank_tol · σ_max count as zero. Default 1e-10: a Jacobian whose
  /// condition number exceeds 1e10 is treated as singular (its solution would be ≥1e10 ‖y‖).
  double rank_tol = 1e-10;
};

struct LinearSolveResult {
  VecX x;                 ///< the minimum-norm least-squares solution J⁺ y (always defined)
  int rank = 0;           ///< numerical rank of J
  /// rank == rows for minNormSolve (J J^T invertible), rank == cols for leastSquaresSolve
  /// (J^T J invertible). When false, x is still J⁺ y but the book formula does not apply.
  bool full_rank = false;
  double sigma_min = 0;   ///< smallest of the min(rows, cols) singular values
  double sigma_max = 0;
  double residual = 0;    ///< ‖J x − y‖
};

/// Redundant case (rows ≤ cols): x = Jᵀ (J Jᵀ)⁻¹ y, the minimum-norm solution of J x = y
/// (2.34)–(2.41), computed via the SVD as J⁺ y (identical when J has full row rank).
LinearSolveResult minNormSolve(const MatX& J, const VecX& y, const LinearSolveOptions& options = {});

/// Over-determined case (rows ≥ cols): x = (Jᵀ J)⁻¹ Jᵀ y, the least-squares solution
/// (2.42)–(2.46), computed via the SVD as J⁺ y (identical when J has full column rank).
LinearSolveResult leastSquaresSolve(const MatX& J, const VecX& y,
                                    const LinearSolveOptions& options = {});

}  // namespace trajkit

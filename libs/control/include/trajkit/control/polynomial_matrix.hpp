#pragma once
// Dense matrices of real polynomials (spec/50 E.1): degrees, the column/row-degree expansions
// (E.1)–(E.3) with the leading coefficient matrices Γ_c, Γ_r, properness tests, the
// determinant (E.4), unimodularity, the adjugate, elementary column/row operations and exact
// right division A·B^{-1}.
#include <vector>

#include "trajkit/control/linalg.hpp"
#include "trajkit/control/polynomial.hpp"

namespace trajkit::control {

class PolyMatrix {
 public:
  PolyMatrix() = default;
  PolyMatrix(int rows, int cols) : rows_(rows), cols_(cols), e_(static_cast<size_t>(rows * cols)) {}
  static PolyMatrix identity(int n);
  /// The constant matrix M as a polynomial matrix.
  static PolyMatrix constant(const Mat& M);
  /// Σ_k C_k s^k from constant coefficient matrices in ascending order (all the same size).
  static PolyMatrix fromCoefficients(const std::vector<Mat>& ascending);
  static PolyMatrix diagonal(const std::vector<Polynomial>& d);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  Polynomial& operator()(int i, int j) { return e_[static_cast<size_t>(i * cols_ + j)]; }
  const Polynomial& operator()(int i, int j) const { return e_[static_cast<size_t>(i * cols_ + j)]; }

  int degree() const;           ///< ∂[R]: maximum entry degree (−1 for the zero matrix)
  int colDegree(int j) const;   ///< ∂c_j (−1 for a zero column)
  int rowDegree(int i) const;   ///< ∂r_i (−1 for a zero row)
  std::vector<int> colDegrees() const;
  std::vector<int> rowDegrees() const;
  /// Constant matrix of the coefficients of s^k.
  Mat coefficient(int k) const;
  /// R_0, R_1, ..., R_{∂[R]} with R(s) = Σ R_k s^k (E.4b); empty for the zero matrix.
  std::vector<Mat> coeffsAsc() const;
  /// (E.9) highest power first for a given L ≥ ∂[R]: R(s) = R_0 s^L + R_1 s^{L−1} + ... + R_L.
  std::vector<Mat> coeffsDesc(int L) const;
  /// (E.2) Γ_c[R]: column j holds the coefficients of s^{∂c_j} (zero for a zero column).
  Mat leadingColCoeff() const;
  /// (E.3c) Γ_r[R]: row i holds the coefficients of s^{∂r_i} (zero for a zero row).
  Mat leadingRowCoeff() const;
  /// (E.2) column-proper (column-reduced) iff Γ_c has full column rank (rankTol with tol).
  bool isColumnProper(double tol = kDefaultTol) const;
  /// (E.3c) row-proper iff Γ_r has full row rank.
  bool isRowProper(double tol = kDefaultTol) const;

  /// det R as a polynomial (square only), by Laplace expansion over column subsets: exact
  /// polynomial arithmetic, O(2^m m) products. Leading rounding residue is not trimmed.
  Polynomial det() const;
  /// adj R (square only): adj(R)_{ji} = (−1)^{i+j} det(R without row i and column j).
  PolyMatrix adjugate() const;
  /// det R is a non-zero constant: the non-constant coefficients of det R are ≤ tol times its
  /// largest coefficient, and that coefficient exceeds tol·Π_i (max coefficient of row i).
  bool isUnimodular(double tol = 1e-9) const;

  PolyMatrix transpose() const;
  PolyMatrix block(int i0, int j0, int nr, int nc) const;
  static PolyMatrix vstack(const PolyMatrix& top, const PolyMatrix& bottom);
  /// Coefficients with |c| ≤ tol·maxAbsCoeff() set to zero.
  PolyMatrix trimmed(double tol) const;
  double maxAbsCoeff() const;

  PolyMatrix operator*(const PolyMatrix& o) const;
  PolyMatrix operator*(const Mat& M) const;
  PolyMatrix operator*(double a) const;
  PolyMatrix operator+(const PolyMatrix& o) const;
  PolyMatrix operator-(const PolyMatrix& o) const;
  CMat eval(Complex s) const;

  // Elementary operations (E.1): each is right (column) or left (row) multiplication by an
  // elementary unimodular matrix.
  void swapColumns(int a, int b);
  void scaleColumn(int j, double c);  ///< c ≠ 0
  void addColumnMultiple(int target, int source, const Polynomial& q);  ///< col_t += q·col_s
  void swapRows(int a, int b);
  void scaleRow(int i, double c);
  void addRowMultiple(int target, int source, const Polynomial& q);     ///< row_t += q·row_s

 private:
  int rows_ = 0, cols_ = 0;
  std::vector<Polynomial> e_;
};

inline PolyMatrix operator*(const Mat& M, const PolyMatrix& P) {
  return PolyMatrix::constant(M) * P;
}

/// Exact right division X = A·B^{-1} for square nonsingular B, computed as (A adj B)/det B
/// entry by entry. The leading coefficients of det B below tol·max|coeff| are rounding residue
/// and are dropped. Throws Numerical if some remainder exceeds tol·max(1, max coefficient of
/// A adj B) (B is then no right divisor of A), BadInput for mismatched sizes or singular B.
PolyMatrix rightDivide(const PolyMatrix& A, const PolyMatrix& B, double tol = 1e-8);

}  // namespace trajkit::control

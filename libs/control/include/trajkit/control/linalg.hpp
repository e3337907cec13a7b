#pragma once
// Small linear-algebra helpers shared by the design algorithms of spec/50 §D–F: tolerance-based
// independence tests (§0.4), rank, null spaces, and spectrum comparison. All decisions about
// "linearly independent" go through these functions so that one tolerance policy applies.
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace trajkit::control {

using Mat = Eigen::MatrixXd;
using Vec = Eigen::VectorXd;
using CMat = Eigen::MatrixXcd;
using CVec = Eigen::VectorXcd;
using Complex = std::complex<double>;

/// Default independence tolerance ε of (D.14)/(D.17) and §0.4.
inline constexpr double kDefaultTol = 1e-10;

/// Incremental modified Gram–Schmidt with one re-orthogonalisation pass (§0.4).
/// A vector f is independent of the basis iff its residual y satisfies ‖y‖ > ε·max(1,‖f‖).
class IncrementalBasis {
 public:
  IncrementalBasis(int dim, double eps = kDefaultTol);
  /// Adds f if it is independent of the vectors kept so far; returns whether it was kept.
  bool tryAdd(const Vec& f);
  /// Residual of f after projection onto the current basis (does not modify the basis).
  Vec residual(const Vec& f) const;
  int size() const { return count_; }
  int dim() const { return static_cast<int>(basis_.rows()); }
  /// Orthonormal basis g_1..g_k as columns (n × k).
  Mat basis() const { return basis_.leftCols(count_); }

 private:
  Mat basis_;
  int count_ = 0;
  double eps_;
};

/// Result of the Gram–Schmidt selection (D.14)–(D.19).
struct GramSchmidtSelection {
  std::vector<int> kept;  ///< indices i_1 < i_2 < ... of the kept columns (0-based)
  Mat basis;              ///< orthonormal g_1, g_2, ... as columns
};

/// Scans the columns of `vectors` left to right and keeps each one that is independent of
/// those kept before it (D.14)–(D.19).
GramSchmidtSelection gramSchmidtSelect(const Mat& vectors, double eps = kDefaultTol);

/// Numerical rank: singular values σ_i > tol·max(1, σ_max).
int rankTol(const Mat& M, double tol = kDefaultTol);

/// Orthonormal basis (columns) of ker M, from the SVD, with the rank rule of rankTol.
Mat nullSpace(const Mat& M, double tol = kDefaultTol);

/// Orthonormal basis (columns) of range(M)^⊥ in R^{rows(M)}.
Mat orthComplement(const Mat& M, double tol = kDefaultTol);

/// Greedy nearest matching of two spectra (§11.0): returns max_i |a_i − b_i| / max(1,|b_i|).
/// Returns +inf when the sizes differ.
double spectrumMismatch(const CVec& a, const CVec& b);

/// Eigenvalues of a real square matrix.
CVec eigenvalues(const Mat& A);

/// Throws BadInput unless the set is closed under complex conjugation (within tol relative),
/// naming the first pole without a partner.
void requireConjugateClosed(const CVec& poles, const char* what, double tol = 1e-9);

/// Throws BadInput unless M is square; `name` is used in the message.
void requireSquare(const Mat& M, const char* name);
/// Throws BadInput unless M has `rows` rows.
void requireRows(const Mat& M, Eigen::Index rows, const char* name, const char* why);
/// Throws BadInput unless M has `cols` columns.
void requireCols(const Mat& M, Eigen::Index cols, const char* name, const char* why);
/// Throws BadInput if M contains NaN or infinity.
void requireFinite(const Mat& M, const char* name);

/// "[a, b, c]" with complex numbers written as "x+yi"; used in error messages.
std::string formatSpectrum(const CVec& v);

}  // namespace trajkit::control

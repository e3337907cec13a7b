#pragma once
// Real polynomials in ascending coefficient order (c_0 + c_1 s + ... + c_n s^n), companion
// matrices (D.30) and the Leverrier–Faddeev characteristic polynomial (F.19)–(F.21).
#include <utility>
#include <vector>

#include "trajkit/control/linalg.hpp"

namespace trajkit::control {

class Polynomial {
 public:
  Polynomial() = default;  ///< the zero polynomial
  /// Ascending coefficients; trailing exact zeros are removed.
  explicit Polynomial(std::vector<double> ascending);
  static Polynomial constant(double c) { return Polynomial({c}); }
  static Polynomial monomial(int k, double c = 1.0);
  /// Π (s − r_i) with real coefficients; throws BadInput unless the roots are closed under
  /// conjugation (D.29). Imaginary rounding residue of the coefficients is discarded.
  static Polynomial fromRoots(const CVec& roots);

  int degree() const { return static_cast<int>(c_.size()) - 1; }  ///< −1 for zero
  bool isZero() const { return c_.empty(); }
  double coeff(int k) const { return k >= 0 && k < static_cast<int>(c_.size()) ? c_[k] : 0.0; }
  const std::vector<double>& coeffs() const { return c_; }
  double leading() const { return c_.empty() ? 0.0 : c_.back(); }

  Polynomial operator+(const Polynomial& o) const;
  Polynomial operator-(const Polynomial& o) const;
  Polynomial operator*(const Polynomial& o) const;
  Polynomial operator*(double a) const;
  Polynomial operator-() const { return *this * -1.0; }
  Polynomial& operator+=(const Polynomial& o) { return *this = *this + o; }
  Polynomial& operator-=(const Polynomial& o) { return *this = *this - o; }
  Polynomial& operator*=(const Polynomial& o) { return *this = *this * o; }
  /// Euclidean division: *this = q·d + r with deg r < deg d. Throws BadInput for d = 0.
  std::pair<Polynomial, Polynomial> divmod(const Polynomial& d) const;

  Complex eval(Complex s) const;
  double eval(double s) const;
  Polynomial derivative() const;
  /// Roots as eigenvalues of the companion matrix (empty for degree ≤ 0).
  CVec roots() const;
  Polynomial monic() const;
  /// Drops leading coefficients with |c| ≤ tol·max|c|.
  Polynomial trimmed(double tol) const;
  /// Max |coefficient| (0 for the zero polynomial).
  double maxAbsCoeff() const;

  /// Monic greatest common divisor by the Euclidean algorithm with relative tolerance.
  static Polynomial gcd(const Polynomial& a, const Polynomial& b, double tol = 1e-9);

 private:
  void trim();
  std::vector<double> c_;
};

inline Polynomial operator*(double a, const Polynomial& p) { return p * a; }

/// Companion matrix of a monic polynomial (D.30): row k = e_{k+1}^T for k < n, last row
/// (−a_0, ..., −a_{n−1}); det(sI − A) = p(s) (D.31). Throws BadInput unless p is monic.
Mat companion(const Polynomial& monicPoly);

/// Leverrier–Faddeev (F.19)–(F.21): det(sI−A) = s^n − q_1 s^{n−1} − ... − q_n and
/// adj(sI−A) = s^{n−1}I + s^{n−2}R_1 + ... + R_{n−1}.
struct LeverrierResult {
  std::vector<double> q;  ///< q_1..q_n (q[0] = q_1), minus convention (F.19)
  std::vector<Mat> R;     ///< R_0 = I, R_1, ..., R_n (R_n ≈ 0 is the built-in check)
  Polynomial charPoly;    ///< det(sI − A) in ascending order
  double residual = 0.0;  ///< ‖R_n‖_max / max(1, ‖A‖^n): rounding indicator
};
LeverrierResult charPolyLeverrier(const Mat& A);

}  // namespace trajkit::control

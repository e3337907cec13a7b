#include "trajkit/control/polynomial.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "trajkit/core/error.hpp"

namespace trajkit::control {

Polynomial::Polynomial(std::vector<double> ascending) : c_(std::move(ascending)) { trim(); }

void Polynomial::trim() {
  while (!c_.empty() && c_.back() == 0.0) c_.pop_back();
}

Polynomial Polynomial::monomial(int k, double c) {
  std::vector<double> v(static_cast<size_t>(k) + 1, 0.0);
  v.back() = c;
  return Polynomial(std::move(v));
}

Polynomial Polynomial::fromRoots(const CVec& roots) {
  requireConjugateClosed(roots, "polynomial from roots");
  std::vector<Complex> c{Complex(1.0)};
  for (Eigen::Index i = 0; i < roots.size(); ++i) {
    std::vector<Complex> n(c.size() + 1, Complex(0.0));
    for (size_t k = 0; k < c.size(); ++k) {
      n[k + 1] += c[k];
      n[k] -= roots(i) * c[k];
    }
    c = std::move(n);
  }
  std::vector<double> re(c.size());
  for (size_t k = 0; k < c.size(); ++k) re[k] = c[k].real();  // imaginary parts are rounding
  return Polynomial(std::move(re));
}

Polynomial Polynomial::operator+(const Polynomial& o) const {
  std::vector<double> r(std::max(c_.size(), o.c_.size()), 0.0);
  for (size_t k = 0; k < c_.size(); ++k) r[k] += c_[k];
  for (size_t k = 0; k < o.c_.size(); ++k) r[k] += o.c_[k];
  return Polynomial(std::move(r));
}

Polynomial Polynomial::operator-(const Polynomial& o) const { return *this + o * -1.0; }

Polynomial Polynomial::operator*(const Polynomial& o) const {
  if (isZero() || o.isZero()) return {};
  std::vector<double> r(c_.size() + o.c_.size() - 1, 0.0);
  for (size_t i = 0; i < c_.size(); ++i)
    for (size_t j = 0; j < o.c_.size(); ++j) r[i + j] += c_[i] * o.c_[j];
  return Polynomial(std::move(r));
}

Polynomial Polynomial::operator*(double a) const {
  std::vector<double> r = c_;
  for (double& x : r) x *= a;
  return Polynomial(std::move(r));
}

std::pair<Polynomial, Polynomial> Polynomial::divmod(const Polynomial& d) const {
  if (d.isZero()) throwBadInput("polynomial division by the zero polynomial");
  std::vector<double> r = c_;
  const int dd = d.degree();
  if (degree() < dd) return {Polynomial(), *this};
  std::vector<double> q(static_cast<size_t>(degree() - dd) + 1, 0.0);
  for (int k = degree() - dd; k >= 0; --k) {
    const double f = r[static_cast<size_t>(k + dd)] / d.leading();
    q[static_cast<size_t>(k)] = f;
    for (int j = 0; j <= dd; ++j) r[static_cast<size_t>(k + j)] -= f * d.coeff(j);
    r[static_cast<size_t>(k + dd)] = 0.0;  // exact by construction
  }
  r.resize(static_cast<size_t>(dd));
  return {Polynomial(std::move(q)), Polynomial(std::move(r))};
}

Complex Polynomial::eval(Complex s) const {
  Complex v(0.0);
  for (size_t k = c_.size(); k-- > 0;) v = v * s + c_[k];
  return v;
}

double Polynomial::eval(double s) const {
  double v = 0.0;
  for (size_t k = c_.size(); k-- > 0;) v = v * s + c_[k];
  return v;
}

Polynomial Polynomial::derivative() const {
  if (c_.size() <= 1) return {};
  std::vector<double> r(c_.size() - 1);
  for (size_t k = 1; k < c_.size(); ++k) r[k - 1] = static_cast<double>(k) * c_[k];
  return Polynomial(std::move(r));
}

CVec Polynomial::roots() const {
  if (degree() <= 0) return CVec();
  return eigenvalues(companion(monic()));
}

Polynomial Polynomial::monic() const {
  if (isZero()) throwBadInput("the zero polynomial has no monic form");
  return *this * (1.0 / leading());
}

double Polynomial::maxAbsCoeff() const {
  double m = 0.0;
  for (double x : c_) m = std::max(m, std::abs(x));
  return m;
}

Polynomial Polynomial::trimmed(double tol) const {
  const double thr = tol * maxAbsCoeff();
  std::vector<double> r = c_;
  while (!r.empty() && std::abs(r.back()) <= thr) r.pop_back();
  return Polynomial(std::move(r));
}

Polynomial Polynomial::gcd(const Polynomial& a0, const Polynomial& b0, double tol) {
  Polynomial a = a0, b = b0;
  if (a.isZero() && b.isZero()) throwBadInput("gcd of two zero polynomials is undefined");
  const double scale = std::max(a.maxAbsCoeff(), b.maxAbsCoeff());
  if (a.degree() < b.degree()) std::swap(a, b);
  while (!b.isZero() && b.maxAbsCoeff() > tol * scale) {
    Polynomial r = a.divmod(b).second;
    // Remainders below the tolerance (relative to the inputs) are zero: exact GCDs are
    // destroyed by rounding otherwise.
    r = r.trimmed(0.0);
    std::vector<double> rc = r.coeffs();
    for (double& x : rc)
      if (std::abs(x) <= tol * scale) x = 0.0;
    a = b;
    b = Polynomial(rc);
  }
  return a.monic();
}

Mat companion(const Polynomial& p) {
  const int n = p.degree();
  if (n < 1) throwBadInput("companion matrix needs a polynomial of degree >= 1");
  if (std::abs(p.leading() - 1.0) > 1e-12)
    throwBadInput("companion matrix needs a monic polynomial (leading coefficient 1)");
  Mat A = Mat::Zero(n, n);
  for (int k = 0; k + 1 < n; ++k) A(k, k + 1) = 1.0;            // (D.30) shift rows
  for (int j = 0; j < n; ++j) A(n - 1, j) = -p.coeff(j);         // last row −a_j
  return A;
}

LeverrierResult charPolyLeverrier(const Mat& A) {
  requireSquare(A, "A");
  const int n = static_cast<int>(A.rows());
  LeverrierResult out;
  out.R.push_back(Mat::Identity(n, n));
  const Mat I = Mat::Identity(n, n);
  for (int i = 1; i <= n; ++i) {  // (F.21)
    Mat Ri = A * out.R.back();
    const double qi = Ri.trace() / i;
    Ri -= qi * I;
    out.q.push_back(qi);
    out.R.push_back(Ri);
  }
  // det(sI−A) = s^n − q_1 s^{n−1} − ... − q_n (F.19).
  std::vector<double> c(static_cast<size_t>(n) + 1, 0.0);
  c[static_cast<size_t>(n)] = 1.0;
  for (int i = 1; i <= n; ++i) c[static_cast<size_t>(n - i)] = -out.q[static_cast<size_t>(i - 1)];
  out.charPoly = Polynomial(std::move(c));
  const double an = std::pow(std::max(1.0, A.cwiseAbs().maxCoeff()), n);
  out.residual = n == 0 ? 0.0 : out.R.back().cwiseAbs().maxCoeff() / an;
  return out;
}

}  // namespace trajkit::control

#include "trajkit/control/polynomial_matrix.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include "trajkit/core/error.hpp"

namespace trajkit::control {

PolyMatrix PolyMatrix::identity(int n) {
  PolyMatrix I(n, n);
  for (int i = 0; i < n; ++i) I(i, i) = Polynomial::constant(1.0);
  return I;
}

PolyMatrix PolyMatrix::constant(const Mat& M) {
  PolyMatrix P(static_cast<int>(M.rows()), static_cast<int>(M.cols()));
  for (int i = 0; i < P.rows(); ++i)
    for (int j = 0; j < P.cols(); ++j) P(i, j) = Polynomial::constant(M(i, j));
  return P;
}

PolyMatrix PolyMatrix::fromCoefficients(const std::vector<Mat>& asc) {
  if (asc.empty()) throwBadInput("polynomial matrix needs at least one coefficient matrix");
  const int r = static_cast<int>(asc[0].rows()), c = static_cast<int>(asc[0].cols());
  PolyMatrix P(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) {
      std::vector<double> v(asc.size());
      for (size_t k = 0; k < asc.size(); ++k) {
        if (asc[k].rows() != r || asc[k].cols() != c)
          throwBadInput("polynomial matrix coefficients must all have the same size");
        v[k] = asc[k](i, j);
      }
      P(i, j) = Polynomial(std::move(v));
    }
  return P;
}

PolyMatrix PolyMatrix::diagonal(const std::vector<Polynomial>& d) {
  const int n = static_cast<int>(d.size());
  PolyMatrix P(n, n);
  for (int i = 0; i < n; ++i) P(i, i) = d[static_cast<size_t>(i)];
  return P;
}

int PolyMatrix::degree() const {
  int d = -1;
  for (const Polynomial& p : e_) d = std::max(d, p.degree());
  return d;
}

int PolyMatrix::colDegree(int j) const {
  int d = -1;
  for (int i = 0; i < rows_; ++i) d = std::max(d, (*this)(i, j).degree());
  return d;
}

int PolyMatrix::rowDegree(int i) const {
  int d = -1;
  for (int j = 0; j < cols_; ++j) d = std::max(d, (*this)(i, j).degree());
  return d;
}

std::vector<int> PolyMatrix::colDegrees() const {
  std::vector<int> d(static_cast<size_t>(cols_));
  for (int j = 0; j < cols_; ++j) d[static_cast<size_t>(j)] = colDegree(j);
  return d;
}

std::vector<int> PolyMatrix::rowDegrees() const {
  std::vector<int> d(static_cast<size_t>(rows_));
  for (int i = 0; i < rows_; ++i) d[static_cast<size_t>(i)] = rowDegree(i);
  return d;
}

Mat PolyMatrix::coefficient(int k) const {
  Mat C(rows_, cols_);
  for (int i = 0; i < rows_; ++i)
    for (int j = 0; j < cols_; ++j) C(i, j) = (*this)(i, j).coeff(k);
  return C;
}

std::vector<Mat> PolyMatrix::coeffsAsc() const {
  std::vector<Mat> out;
  for (int k = 0; k <= degree(); ++k) out.push_back(coefficient(k));
  return out;
}

std::vector<Mat> PolyMatrix::coeffsDesc(int L) const {
  if (L < degree()) throwBadInput("coeffsDesc: L = " + std::to_string(L) + " is below the degree " + std::to_string(degree()));
  std::vector<Mat> out;
  for (int t = 0; t <= L; ++t) out.push_back(coefficient(L - t));
  return out;
}

Mat PolyMatrix::leadingColCoeff() const {
  Mat G = Mat::Zero(rows_, cols_);
  for (int j = 0; j < cols_; ++j) {
    const int d = colDegree(j);  // (E.1b): column j of R_l multiplies s^{∂c_j}
    for (int i = 0; i < rows_; ++i) G(i, j) = (*this)(i, j).coeff(d);
  }
  return G;
}

Mat PolyMatrix::leadingRowCoeff() const {
  Mat G = Mat::Zero(rows_, cols_);
  for (int i = 0; i < rows_; ++i) {
    const int d = rowDegree(i);  // (E.3b)
    for (int j = 0; j < cols_; ++j) G(i, j) = (*this)(i, j).coeff(d);
  }
  return G;
}

bool PolyMatrix::isColumnProper(double tol) const {
  for (int j = 0; j < cols_; ++j)
    if (colDegree(j) < 0) return false;
  return rankTol(leadingColCoeff(), tol) == cols_;
}

bool PolyMatrix::isRowProper(double tol) const {
  for (int i = 0; i < rows_; ++i)
    if (rowDegree(i) < 0) return false;
  return rankTol(leadingRowCoeff(), tol) == rows_;
}

namespace {
void requireSquarePoly(const PolyMatrix& P, const char* what) {
  if (P.rows() != P.cols())
    throwBadInput(std::string(what) + " needs a square polynomial matrix, got " +
                  std::to_string(P.rows()) + "x" + std::to_string(P.cols()));
}
}  // namespace

Polynomial PolyMatrix::det() const {
  requireSquarePoly(*this, "determinant");
  const int n = rows_;
  if (n == 0) return Polynomial::constant(1.0);
  if (n > 16) throwBadInput("polynomial determinant is limited to 16 x 16 matrices");
  // minor[S] = det of rows 0..|S|−1 and the columns in the bit set S; expanding along the
  // last row, the sign of column c is (−1)^{#columns of S greater than c}.
  std::vector<Polynomial> minor(size_t{1} << n);
  minor[0] = Polynomial::constant(1.0);
  for (unsigned S = 1; S < (1u << n); ++S) {
    const int r = std::popcount(S) - 1;
    Polynomial acc;
    for (int c = 0; c < n; ++c) {
      if (!(S & (1u << c)) || (*this)(r, c).isZero()) continue;
      const unsigned rest = S & ~(1u << c);
      if (minor[rest].isZero()) continue;
      const int greater = std::popcount(S >> (c + 1));
      const Polynomial t = (*this)(r, c) * minor[rest];
      acc = (greater % 2 == 0) ? acc + t : acc - t;
    }
    minor[S] = acc;
  }
  return minor.back();
}

PolyMatrix PolyMatrix::adjugate() const {
  requireSquarePoly(*this, "adjugate");
  const int n = rows_;
  PolyMatrix A(n, n);
  if (n == 1) {
    A(0, 0) = Polynomial::constant(1.0);
    return A;
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      PolyMatrix Mij(n - 1, n - 1);
      for (int r = 0, rr = 0; r < n; ++r) {
        if (r == i) continue;
        for (int c = 0, cc = 0; c < n; ++c) {
          if (c == j) continue;
          Mij(rr, cc++) = (*this)(r, c);
        }
        ++rr;
      }
      const Polynomial d = Mij.det();
      A(j, i) = ((i + j) % 2 == 0) ? d : -d;
    }
  return A;
}

bool PolyMatrix::isUnimodular(double tol) const {
  requireSquarePoly(*this, "unimodularity test");
  const Polynomial d = det();
  double scale = 1.0;
  for (int i = 0; i < rows_; ++i) {
    double rmax = 0.0;
    for (int j = 0; j < cols_; ++j) rmax = std::max(rmax, (*this)(i, j).maxAbsCoeff());
    scale *= rmax;
  }
  if (d.maxAbsCoeff() <= tol * scale) return false;  // singular
  return d.trimmed(tol).degree() == 0;
}

PolyMatrix PolyMatrix::transpose() const {
  PolyMatrix T(cols_, rows_);
  for (int i = 0; i < rows_; ++i)
    for (int j = 0; j < cols_; ++j) T(j, i) = (*this)(i, j);
  return T;
}

PolyMatrix PolyMatrix::block(int i0, int j0, int nr, int nc) const {
  if (i0 < 0 || j0 < 0 || i0 + nr > rows_ || j0 + nc > cols_)
    throwBadInput("polynomial matrix block out of range");
  PolyMatrix B(nr, nc);
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < nc; ++j) B(i, j) = (*this)(i0 + i, j0 + j);
  return B;
}

PolyMatrix PolyMatrix::vstack(const PolyMatrix& top, const PolyMatrix& bottom) {
  if (top.cols() != bottom.cols()) throwBadInput("vstack: column counts differ");
  PolyMatrix S(top.rows() + bottom.rows(), top.cols());
  for (int j = 0; j < top.cols(); ++j) {
    for (int i = 0; i < top.rows(); ++i) S(i, j) = top(i, j);
    for (int i = 0; i < bottom.rows(); ++i) S(top.rows() + i, j) = bottom(i, j);
  }
  return S;
}

double PolyMatrix::maxAbsCoeff() const {
  double m = 0.0;
  for (const Polynomial& p : e_) m = std::max(m, p.maxAbsCoeff());
  return m;
}

PolyMatrix PolyMatrix::trimmed(double tol) const {
  const double thr = tol * maxAbsCoeff();
  PolyMatrix T(rows_, cols_);
  for (size_t k = 0; k < e_.size(); ++k) {
    std::vector<double> c = e_[k].coeffs();
    for (double& x : c)
      if (std::abs(x) <= thr) x = 0.0;
    T.e_[k] = Polynomial(std::move(c));
  }
  return T;
}

PolyMatrix PolyMatrix::operator*(const PolyMatrix& o) const {
  if (cols_ != o.rows_) throwBadInput("polynomial matrix product: inner dimensions differ");
  PolyMatrix r(rows_, o.cols_);
  for (int i = 0; i < rows_; ++i)
    for (int j = 0; j < o.cols_; ++j)
      for (int k = 0; k < cols_; ++k) r(i, j) += (*this)(i, k) * o(k, j);
  return r;
}

PolyMatrix PolyMatrix::operator*(const Mat& M) const { return *this * constant(M); }

PolyMatrix PolyMatrix::operator*(double a) const {
  PolyMatrix r = *this;
  for (Polynomial& p : r.e_) p = p * a;
  return r;
}

PolyMatrix PolyMatrix::operator+(const PolyMatrix& o) const {
  if (rows_ != o.rows_ || cols_ != o.cols_) throwBadInput("polynomial matrix sum: sizes differ");
  PolyMatrix r(rows_, cols_);
  for (size_t k = 0; k < e_.size(); ++k) r.e_[k] = e_[k] + o.e_[k];
  return r;
}

PolyMatrix PolyMatrix::operator-(const PolyMatrix& o) const {
  if (rows_ != o.rows_ || cols_ != o.cols_) throwBadInput("polynomial matrix difference: sizes differ");
  PolyMatrix r(rows_, cols_);
  for (size_t k = 0; k < e_.size(); ++k) r.e_[k] = e_[k] - o.e_[k];
  return r;
}

CMat PolyMatrix::eval(Complex s) const {
  CMat M(rows_, cols_);
  for (int i = 0; i < rows_; ++i)
    for (int j = 0; j < cols_; ++j) M(i, j) = (*this)(i, j).eval(s);
  return M;
}

void PolyMatrix::swapColumns(int a, int b) {
  for (int i = 0; i < rows_; ++i) std::swap((*this)(i, a), (*this)(i, b));
}
void PolyMatrix::scaleColumn(int j, double c) {
  if (c == 0.0) throwBadInput("elementary column scaling needs a non-zero constant");
  for (int i = 0; i < rows_; ++i) (*this)(i, j) = (*this)(i, j) * c;
}
void PolyMatrix::addColumnMultiple(int target, int source, const Polynomial& q) {
  if (target == source) throwBadInput("elementary column operation needs two different columns");
  for (int i = 0; i < rows_; ++i) (*this)(i, target) += q * (*this)(i, source);
}
void PolyMatrix::swapRows(int a, int b) {
  for (int j = 0; j < cols_; ++j) std::swap((*this)(a, j), (*this)(b, j));
}
void PolyMatrix::scaleRow(int i, double c) {
  if (c == 0.0) throwBadInput("elementary row scaling needs a non-zero constant");
  for (int j = 0; j < cols_; ++j) (*this)(i, j) = (*this)(i, j) * c;
}
void PolyMatrix::addRowMultiple(int target, int source, const Polynomial& q) {
  if (target == source) throwBadInput("elementary row operation needs two different rows");
  for (int j = 0; j < cols_; ++j) (*this)(target, j) += q * (*this)(source, j);
}

PolyMatrix rightDivide(const PolyMatrix& A, const PolyMatrix& B, double tol) {
  if (B.rows() != B.cols()) throwBadInput("right division needs a square divisor");
  if (A.cols() != B.rows()) throwBadInput("right division: A must have as many columns as B");
  const Polynomial d = B.det().trimmed(tol);
  if (d.isZero()) throwBadInput("right division by a singular polynomial matrix");
  const PolyMatrix num = A * B.adjugate();
  const double scale = std::max(1.0, num.maxAbsCoeff());
  PolyMatrix X(A.rows(), A.cols());
  for (int i = 0; i < A.rows(); ++i)
    for (int j = 0; j < A.cols(); ++j) {
      auto [q, r] = num(i, j).divmod(d);
      if (r.maxAbsCoeff() > tol * scale)
        throwNumerical("polynomial matrix division is not exact: remainder " +
                       std::to_string(r.maxAbsCoeff() / scale) + " (relative) in entry (" +
                       std::to_string(i + 1) + "," + std::to_string(j + 1) + ")");
      X(i, j) = q;
    }
  return X;
}

}  // namespace trajkit::control

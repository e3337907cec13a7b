#include "trajkit/control/linalg.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "trajkit/core/error.hpp"

namespace trajkit::control {

IncrementalBasis::IncrementalBasis(int dim, double eps) : basis_(dim, dim), eps_(eps) {
  basis_.setZero();
}

Vec IncrementalBasis::residual(const Vec& f) const {
  Vec y = f;
  // Modified Gram–Schmidt, then one re-orthogonalisation pass (§0.4): the second pass
  // removes the components reintroduced by rounding when f is nearly dependent.
  for (int pass = 0; pass < 2; ++pass)
    for (int j = 0; j < count_; ++j) y -= basis_.col(j).dot(y) * basis_.col(j);
  return y;
}

bool IncrementalBasis::tryAdd(const Vec& f) {
  if (count_ >= dim()) return false;
  const Vec y = residual(f);
  // (D.14)/(D.17) with the relative rule of §0.4.
  if (!(y.norm() > eps_ * std::max(1.0, f.norm()))) return false;
  basis_.col(count_++) = y / y.norm();
  return true;
}

GramSchmidtSelection gramSchmidtSelect(const Mat& vectors, double eps) {
  IncrementalBasis gs(static_cast<int>(vectors.rows()), eps);
  GramSchmidtSelection out;
  for (Eigen::Index i = 0; i < vectors.cols(); ++i)
    if (gs.tryAdd(vectors.col(i))) out.kept.push_back(static_cast<int>(i));
  out.basis = gs.basis();
  return out;
}

namespace {
int svdRank(const Eigen::JacobiSVD<Mat>& svd, double tol) {
  const Vec& s = svd.singularValues();
  if (s.size() == 0) return 0;
  const double thr = tol * std::max(1.0, s(0));
  int r = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(i) > thr) ++r;
  return r;
}
}  // namespace

int rankTol(const Mat& M, double tol) {
  if (M.size() == 0) return 0;
  Eigen::JacobiSVD<Mat> svd(M);
  return svdRank(svd, tol);
}

Mat nullSpace(const Mat& M, double tol) {
  if (M.rows() == 0) return Mat::Identity(M.cols(), M.cols());
  Eigen::JacobiSVD<Mat> svd(M, Eigen::ComputeFullV);
  const int r = svdRank(svd, tol);
  return svd.matrixV().rightCols(M.cols() - r);
}

Mat orthComplement(const Mat& M, double tol) {
  if (M.cols() == 0) return Mat::Identity(M.rows(), M.rows());
  Eigen::JacobiSVD<Mat> svd(M, Eigen::ComputeFullU);
  const int r = svdRank(svd, tol);
  return svd.matrixU().rightCols(M.rows() - r);
}

double spectrumMismatch(const CVec& a, const CVec& b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  std::vector<bool> used(static_cast<size_t>(b.size()), false);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    Eigen::Index bj = -1;
    for (Eigen::Index j = 0; j < b.size(); ++j) {
      if (used[static_cast<size_t>(j)]) continue;
      const double d = std::abs(a(i) - b(j));
      if (d < best) best = d, bj = j;
    }
    used[static_cast<size_t>(bj)] = true;
    worst = std::max(worst, best / std::max(1.0, std::abs(b(bj))));
  }
  return worst;
}

CVec eigenvalues(const Mat& A) {
  if (A.rows() == 0) return CVec();
  Eigen::EigenSolver<Mat> es(A, false);
  if (es.info() != Eigen::Success) throwNumerical("eigenvalue computation did not converge");
  return es.eigenvalues();
}

std::string formatSpectrum(const CVec& v) {
  std::ostringstream os;
  os.precision(10);
  os << "{";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) os << ", ";
    const double re = v(i).real(), im = v(i).imag();
    os << re;
    if (im != 0.0) os << (im > 0 ? "+" : "-") << std::abs(im) << "i";
  }
  os << "}";
  return os.str();
}

void requireConjugateClosed(const CVec& poles, const char* what, double tol) {
  std::vector<bool> used(static_cast<size_t>(poles.size()), false);
  for (Eigen::Index i = 0; i < poles.size(); ++i) {
    const Complex p = poles(i);
    if (!std::isfinite(p.real()) || !std::isfinite(p.imag()))
      throwBadInput(std::string(what) + ": pole " + std::to_string(i) + " is not finite");
    if (used[static_cast<size_t>(i)]) continue;
    const double scale = std::max(1.0, std::abs(p));
    if (std::abs(p.imag()) <= tol * scale) continue;  // real pole
    used[static_cast<size_t>(i)] = true;
    bool found = false;
    for (Eigen::Index j = 0; j < poles.size() && !found; ++j) {
      if (used[static_cast<size_t>(j)]) continue;
      if (std::abs(poles(j) - std::conj(p)) <= tol * scale) {
        used[static_cast<size_t>(j)] = true;
        found = true;
      }
    }
    if (!found) {
      CVec one(1);
      one(0) = p;
      throwBadInput(std::string(what) + ": complex pole " + formatSpectrum(one) +
                    " has no conjugate partner; complex poles must come in conjugate pairs so "
                    "that the gain is real");
    }
  }
}

void requireSquare(const Mat& M, const char* name) {
  if (M.rows() != M.cols())
    throwBadInput(std::string(name) + " must be square, got " + std::to_string(M.rows()) +
                  "x" + std::to_string(M.cols()));
  requireFinite(M, name);
}

void requireRows(const Mat& M, Eigen::Index rows, const char* name, const char* why) {
  if (M.rows() != rows)
    throwBadInput(std::string(name) + " must have " + std::to_string(rows) + " rows (" + why +
                  "), got " + std::to_string(M.rows()) + "x" + std::to_string(M.cols()));
  requireFinite(M, name);
}

void requireCols(const Mat& M, Eigen::Index cols, const char* name, const char* why) {
  if (M.cols() != cols)
    throwBadInput(std::string(name) + " must have " + std::to_string(cols) + " columns (" + why +
                  "), got " + std::to_string(M.rows()) + "x" + std::to_string(M.cols()));
  requireFinite(M, name);
}

void requireFinite(const Mat& M, const char* name) {
  if (!M.allFinite()) throwBadInput(std::string(name) + " contains NaN or infinite entries");
}

}  // namespace trajkit::control

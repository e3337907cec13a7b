#include "trajkit/control/state_space.hpp"

#include <cmath>
#include <string>

#include <Eigen/LU>

#include "trajkit/core/error.hpp"

namespace trajkit::control {

namespace {
std::string dims(const Mat& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}
}  // namespace

void validatePair(const Mat& A, const Mat& B, const char* bName) {
  requireSquare(A, "A");
  if (A.rows() == 0) throwBadInput("A must have at least one state (got 0x0)");
  if (B.rows() != A.rows())
    throwBadInput(std::string(bName) + " must have as many rows as A (" +
                  std::to_string(A.rows()) + "), got " + dims(B));
  if (B.cols() == 0) throwBadInput(std::string(bName) + " must have at least one column");
  requireFinite(B, bName);
}

void validate(const StateSpace& s) {
  validatePair(s.A, s.B);
  if (s.C.cols() != s.A.rows())
    throwBadInput("C must have as many columns as A has rows (" + std::to_string(s.A.rows()) +
                  "), got " + dims(s.C));
  requireFinite(s.C, "C");
  if (s.D.rows() != s.C.rows() || s.D.cols() != s.B.cols())
    throwBadInput("D must be " + std::to_string(s.C.rows()) + "x" + std::to_string(s.B.cols()) +
                  " (outputs x inputs), got " + dims(s.D));
  requireFinite(s.D, "D");
  if (!std::isfinite(s.Ts) || s.Ts < 0.0)
    throwBadInput("sample time Ts must be 0 (continuous) or positive, got " +
                  std::to_string(s.Ts));
}

StateSpace makeStateSpace(Mat A, Mat B, Mat C, Mat D, double Ts) {
  StateSpace s;
  s.A = std::move(A);
  s.B = std::move(B);
  s.C = std::move(C);
  if (D.size() == 0) D = Mat::Zero(s.C.rows(), s.B.cols());
  s.D = std::move(D);
  s.Ts = Ts;
  validate(s);
  return s;
}

Mat controllabilityMatrix(const Mat& A, const Mat& B) {
  validatePair(A, B);
  const Eigen::Index n = A.rows(), r = B.cols();
  Mat L(n, n * r);
  Mat blk = B;
  for (Eigen::Index k = 0; k < n; ++k) {  // (D.5)
    L.middleCols(k * r, r) = blk;
    blk = A * blk;
  }
  return L;
}

Mat observabilityMatrix(const Mat& A, const Mat& C) {
  return controllabilityMatrix(A.transpose(), C.transpose()).transpose();
}

bool isControllable(const Mat& A, const Mat& B, double tol) {
  return controllabilityIndices(A, B, tol).sigma == A.rows();
}

bool isObservable(const Mat& A, const Mat& C, double tol) {
  return observabilityIndices(A, C, tol).sigma == A.rows();
}

ControllabilityIndices controllabilityIndices(const Mat& A, const Mat& B, double tol) {
  validatePair(A, B);
  const int n = static_cast<int>(A.rows()), r = static_cast<int>(B.cols());
  IncrementalBasis gs(n, tol);
  ControllabilityIndices out;
  out.d.assign(static_cast<size_t>(r), 0);
  std::vector<bool> alive(static_cast<size_t>(r), true);
  Mat blk = B;  // column j of blk is A^k b_j
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < r; ++j) {
      if (!alive[static_cast<size_t>(j)]) continue;  // A^k b_j skipped once a power was dependent
      if (gs.tryAdd(blk.col(j)))
        ++out.d[static_cast<size_t>(j)];
      else
        alive[static_cast<size_t>(j)] = false;
    }
    blk = A * blk;
  }
  out.sigma = gs.size();
  out.keptBasis = gs.basis();
  return out;
}

ControllabilityIndices observabilityIndices(const Mat& A, const Mat& C, double tol) {
  if (C.cols() != A.rows())
    throwBadInput("C must have as many columns as A has rows (" + std::to_string(A.rows()) +
                  "), got " + dims(C));
  return controllabilityIndices(A.transpose(), C.transpose(), tol);
}

CMat evalTransfer(const StateSpace& s, Complex z) {
  validate(s);
  const Eigen::Index n = s.A.rows();
  CMat M = z * CMat::Identity(n, n) - s.A.cast<Complex>();
  Eigen::PartialPivLU<CMat> lu(M);
  if (!(std::abs(lu.determinant()) > 0.0))
    throwBadInput("transfer matrix evaluated at an eigenvalue of A");
  return s.C.cast<Complex>() * lu.solve(s.B.cast<Complex>()) + s.D.cast<Complex>();
}

}  // namespace trajkit::control

#include "trajkit/control/c2d.hpp"

#include <cmath>
#include <string>

#include <unsupported/Eigen/MatrixFunctions>

#include "trajkit/core/error.hpp"

namespace trajkit::control {

Mat expm(const Mat& M) {
  requireSquare(M, "matrix exponential argument");
  if (M.rows() == 0) return M;
  return M.exp();
}

Mat expmSeries(const Mat& M, int terms) {
  requireSquare(M, "matrix exponential argument");
  const Eigen::Index n = M.rows();
  Mat S = Mat::Identity(n, n), term = Mat::Identity(n, n);
  for (int i = 1; i < terms; ++i) {  // (F.26)
    term = term * M / static_cast<double>(i);
    S += term;
  }
  return S;
}

Mat logm(const Mat& M) {
  requireSquare(M, "matrix logarithm argument");
  const CVec ev = eigenvalues(M);
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    const Complex l = ev(i);
    if (l.real() <= 0.0 && std::abs(l.imag()) <= 1e-12 * std::max(1.0, std::abs(l)))
      throwBadInput("matrix has eigenvalue " + std::to_string(l.real()) +
                    " on the closed negative real axis: no real principal logarithm (F.25)");
  }
  return M.log();
}

LogmNewtonResult logmNewton(const Mat& Phi, double tol, int maxIter) {
  requireSquare(Phi, "Phi");
  const Eigen::Index n = Phi.rows();
  const Mat I = Mat::Identity(n, n);
  LogmNewtonResult out;
  out.X = Phi - I;  // X_0 = Φ − I [spec]: every iterate is a function of Φ and commutes with it
  for (int it = 1; it <= maxIter; ++it) {
    const Mat Xn = out.X - I + expm(-out.X) * Phi;  // (F.30)
    const double step = (Xn - out.X).norm();
    const double ref = out.X.norm();
    out.X = Xn;
    out.iterations = it;
    out.lastStep = ref > 0 ? step / ref : step;
    if (!out.X.allFinite()) break;
    if (step <= tol * ref || step == 0.0) return out;
  }
  throwNumerical("Newton iteration for ln(Phi) (F.30) did not converge in " +
                 std::to_string(maxIter) + " iterations (last relative step " +
                 std::to_string(out.lastStep) + ")");
}

Discretization c2d(const Mat& A, const Mat& B, double tau) {
  validatePair(A, B);
  if (!(tau > 0.0) || !std::isfinite(tau))
    throwBadInput("sampling time tau must be positive and finite, got " + std::to_string(tau));
  const Eigen::Index n = A.rows(), r = B.cols();
  Mat M = Mat::Zero(n + r, n + r);
  M.topLeftCorner(n, n) = A * tau;
  M.topRightCorner(n, r) = B * tau;
  const Mat E = expm(M);  // exp([A B; 0 0]τ) = [Φ Γ; 0 I]
  return {E.topLeftCorner(n, n), E.topRightCorner(n, r)};
}

StateSpace c2d(const StateSpace& sys, double tau) {
  validate(sys);
  if (sys.isDiscrete()) throwBadInput("c2d needs a continuous model (Ts = 0)");
  const Discretization d = c2d(sys.A, sys.B, tau);
  return makeStateSpace(d.Phi, d.Gamma, sys.C, sys.D, tau);
}

ContinuousPair d2c(const Mat& Phi, const Mat& Gamma, double tau) {
  validatePair(Phi, Gamma, "Gamma");
  if (!(tau > 0.0) || !std::isfinite(tau))
    throwBadInput("sampling time tau must be positive and finite, got " + std::to_string(tau));
  const Eigen::Index n = Phi.rows(), r = Gamma.cols();
  Mat M = Mat::Identity(n + r, n + r);
  M.topLeftCorner(n, n) = Phi;
  M.topRightCorner(n, r) = Gamma;
  const Mat L = logm(M) / tau;  // (1/τ) ln [Φ Γ; 0 I] = [A B; 0 0]
  return {L.topLeftCorner(n, n), L.topRightCorner(n, r)};
}

StateSpace d2c(const StateSpace& sys) {
  validate(sys);
  if (!sys.isDiscrete()) throwBadInput("d2c needs a sampled model (Ts > 0)");
  const ContinuousPair c = d2c(sys.A, sys.B, sys.Ts);
  return makeStateSpace(c.A, c.B, sys.C, sys.D, 0.0);
}

}  // namespace trajkit::control

#include "trajkit/control/pole_placement.hpp"

#include <cmath>
#include <random>
#include <string>

#include <Eigen/Dense>

#include "trajkit/control/polynomial.hpp"
#include "trajkit/control/state_space.hpp"
#include "trajkit/core/error.hpp"

namespace trajkit::control {

namespace {

CVec concat(const CVec& a, const CVec& b) {
  CVec c(a.size() + b.size());
  c << a, b;
  return c;
}

void checkPoles(const CVec& poles) { requireConjugateClosed(poles, "pole placement"); }

// Fills achieved/poleError/coeffError; throws Numerical if the characteristic polynomial is
// clearly wrong (coefficient comparison is well conditioned even for repeated poles).
void finish(PolePlacementResult& res, const Mat& A, const Mat& B, const CVec& poles,
            const char* method) {
  res.K_book = -res.K;
  const Mat Acl = A - B * res.K;
  res.achieved = eigenvalues(Acl);
  const CVec target = concat(poles, res.fixedModes);
  res.poleError = spectrumMismatch(res.achieved, target);
  res.coeffError = charPolyError(Acl, target);
  if (!res.K.allFinite() || !(res.coeffError <= 1e-6))
    throwNumerical(std::string(method) +
                   ": closed-loop characteristic polynomial misses the requested one (relative "
                   "coefficient error " + std::to_string(res.coeffError) +
                   "); the pair is too close to uncontrollable for these poles");
}

std::string uncontrollableMessage(const CVec& fixed, int sigma, int n) {
  return "system is uncontrollable; fixed modes " + formatSpectrum(fixed) +
         " (rank of the controllability matrix sigma_r = " + std::to_string(sigma) +
         " < n = " + std::to_string(n) + "); these modes cannot be moved (D.28): give exactly " +
         std::to_string(sigma) + " poles for the controllable part";
}

}  // namespace

double charPolyError(const Mat& M, const CVec& poles) {
  // Coefficients of det(sI − M) from its eigenvalues (backward stable), versus Π(s − p_i).
  const Polynomial got = Polynomial::fromRoots(eigenvalues(M));
  const Polynomial want = Polynomial::fromRoots(poles);
  if (got.degree() != want.degree()) return std::numeric_limits<double>::infinity();
  double err = 0.0;
  for (int k = 0; k <= want.degree(); ++k)
    err = std::max(err, std::abs(got.coeff(k) - want.coeff(k)) /
                            std::max(1.0, std::abs(want.coeff(k))));
  return err;
}

PolePlacementResult placeLuenberger(const Mat& A, const Mat& B, const CVec& poles, double tol) {
  validatePair(A, B);
  checkPoles(poles);
  PolePlacementResult res;
  res.form = luenbergerControllable(A, B, tol);
  const LuenbergerForm& f = res.form;
  const int n = static_cast<int>(A.rows()), r = static_cast<int>(B.cols()), s = f.sigma;
  res.fixedModes = eigenvalues(f.uncontrollableBlock());
  if (poles.size() != s) {
    if (s < n) throwBadInput(uncontrollableMessage(res.fixedModes, s, n));
    throwBadInput("pole placement needs exactly n = " + std::to_string(n) + " poles, got " +
                  std::to_string(poles.size()));
  }
  // (D.29)–(D.31): desired polynomial and its companion matrix.
  const Mat Aphi = companion(Polynomial::fromRoots(poles));
  // (D.32)–(D.33): Π e_j = e_{p_j}; target Π A_φ Π^T, whose first r rows are A*_φ.
  Mat Pi = Mat::Zero(s, s);
  for (int j = 0; j < s; ++j) Pi(f.perm[static_cast<size_t>(j)], j) = 1.0;
  const Mat target = Pi * Aphi * Pi.transpose();
  const Mat Astar = target.topRows(r);
  // (D.34)–(D.35): K̃_c = B_LUE^{-1}(A*_φ − A_LUE); B_LUE is unit upper triangular.
  const Mat Blue = f.Bt.topRows(r);
  const Mat Alue = f.At.topLeftCorner(r, s);
  const Mat Kc = Blue.triangularView<Eigen::Upper>().solve(Astar - Alue);
  // (D.36, corrected LHS): K_book = [K̃_c 0] T.
  Mat Kt = Mat::Zero(r, n);
  Kt.leftCols(s) = Kc;
  res.K = -(Kt * f.T);
  finish(res, A, B, poles, "placeLuenberger");
  return res;
}

PolePlacementResult ackermann(const Mat& A, const Mat& b, const CVec& poles, double tol) {
  validatePair(A, b);
  if (b.cols() != 1)
    throwBadInput("Ackermann's formula needs a single input (B with one column), got " +
                  std::to_string(b.cols()) + " columns; use placeLuenberger or placeRobust");
  checkPoles(poles);
  const int n = static_cast<int>(A.rows());
  const ControllabilityIndices ci = controllabilityIndices(A, b, tol);
  if (ci.sigma < n) {
    const LuenbergerForm f = luenbergerControllable(A, b, tol);
    throwBadInput(uncontrollableMessage(eigenvalues(f.uncontrollableBlock()), ci.sigma, n));
  }
  if (poles.size() != n)
    throwBadInput("pole placement needs exactly n = " + std::to_string(n) + " poles, got " +
                  std::to_string(poles.size()));
  const Polynomial phi = Polynomial::fromRoots(poles);
  Mat phiA = Mat::Zero(n, n);  // Horner: φ(A)
  for (int k = n; k >= 0; --k) phiA = phiA * A + phi.coeff(k) * Mat::Identity(n, n);
  const Mat L = controllabilityMatrix(A, b);
  // w^T = e_n^T 𝓛^{-1}  ⇔  𝓛^T w = e_n (solved, not inverted: §0.4).
  const Vec w = L.transpose().colPivHouseholderQr().solve(Vec::Unit(n, n - 1));
  PolePlacementResult res;
  res.K = w.transpose() * phiA;
  res.fixedModes = CVec();
  finish(res, A, b, poles, "ackermann");
  return res;
}

PolePlacementResult placeRobust(const Mat& A, const Mat& B, const CVec& poles,
                                const RobustPlacementOptions& opt) {
  validatePair(A, B);
  checkPoles(poles);
  const int n = static_cast<int>(A.rows()), r = static_cast<int>(B.cols());
  if (poles.size() != n)
    throwBadInput("pole placement needs exactly n = " + std::to_string(n) + " poles, got " +
                  std::to_string(poles.size()));
  const int rankB = rankTol(B, opt.tol);
  if (rankB < r)
    throwBadInput("placeRobust needs B of full column rank; rank B = " + std::to_string(rankB) +
                  " < r = " + std::to_string(r));
  const ControllabilityIndices ci = controllabilityIndices(A, B, opt.tol);
  if (ci.sigma < n) {
    const LuenbergerForm f = luenbergerControllable(A, B, opt.tol);
    throwBadInput(uncontrollableMessage(eigenvalues(f.uncontrollableBlock()), ci.sigma, n));
  }
  // Multiplicity check: an eigenvalue can have at most rank B independent eigenvectors.
  for (int i = 0; i < n; ++i) {
    int mult = 0;
    for (int j = 0; j < n; ++j)
      if (std::abs(poles(i) - poles(j)) <= 1e-9 * std::max(1.0, std::abs(poles(i)))) ++mult;
    if (mult > rankB) {
      CVec one(1);
      one(0) = poles(i);
      throwBadInput("pole " + formatSpectrum(one) + " is requested " + std::to_string(mult) +
                    " times but rank B = " + std::to_string(rankB) +
                    ": the eigenvector method cannot place a pole more than rank B times; "
                    "use placeLuenberger or ackermann (non-diagonalisable closed loop)");
    }
  }
  // Order poles: real ones, then conjugate pairs as (λ, conj λ) with Im λ > 0 first.
  std::vector<Complex> ordered;
  std::vector<int> partner;  // index of the conjugate column, or −1 for real poles
  {
    std::vector<bool> used(static_cast<size_t>(n), false);
    for (int i = 0; i < n; ++i) {
      if (used[static_cast<size_t>(i)]) continue;
      const Complex p = poles(i);
      used[static_cast<size_t>(i)] = true;
      if (std::abs(p.imag()) <= 1e-9 * std::max(1.0, std::abs(p))) {
        ordered.push_back(Complex(p.real(), 0.0));
        partner.push_back(-1);
        continue;
      }
      for (int j = 0; j < n; ++j)
        if (!used[static_cast<size_t>(j)] &&
            std::abs(poles(j) - std::conj(p)) <= 1e-9 * std::max(1.0, std::abs(p))) {
          used[static_cast<size_t>(j)] = true;
          break;
        }
      const Complex up(p.real(), std::abs(p.imag()));
      const int k = static_cast<int>(ordered.size());
      ordered.push_back(up);
      ordered.push_back(std::conj(up));
      partner.push_back(k + 1);
      partner.push_back(k);
    }
  }
  // B = U [Z; 0] (Householder QR).
  const Eigen::HouseholderQR<Mat> qr(B);
  const Mat U = qr.householderQ() * Mat::Identity(n, n);
  const Mat U0 = U.leftCols(r), U1 = U.rightCols(n - r);
  const Mat Z = qr.matrixQR().topRows(r).triangularView<Eigen::Upper>();
  // S_j: orthonormal basis of ker U1^T (A − λ_j I) (the admissible eigenvectors).
  std::vector<CMat> S(static_cast<size_t>(n));
  const CMat Ac = A.cast<Complex>();
  for (int j = 0; j < n; ++j) {
    if (r == n) {
      S[static_cast<size_t>(j)] = CMat::Identity(n, n);
      continue;
    }
    const CMat Mj = U1.transpose().cast<Complex>() *
                    (Ac - ordered[static_cast<size_t>(j)] * CMat::Identity(n, n));
    Eigen::JacobiSVD<CMat> svd(Mj, Eigen::ComputeFullV);
    S[static_cast<size_t>(j)] = svd.matrixV().rightCols(r);  // rank of Mj is n − r (controllable)
  }
  // Initial X: a generic (fixed pseudo-random) combination of each S_j, so that repeated poles
  // and the case r = n start from independent vectors; conjugate columns are conjugates.
  CMat X(n, n);
  {
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    for (int j = 0; j < n; ++j) {
      const int pj = partner[static_cast<size_t>(j)];
      if (pj >= 0 && pj < j) {
        X.col(j) = X.col(pj).conjugate();
        continue;
      }
      CVec c(r);
      for (int k = 0; k < r; ++k) c(k) = Complex(uni(rng), pj >= 0 ? uni(rng) : 0.0);
      X.col(j) = S[static_cast<size_t>(j)] * c;
      X.col(j).normalize();
    }
  }
  PolePlacementResult res;
  auto absDet = [&]() { return std::abs(X.fullPivLu().determinant()); };
  double prev = absDet();
  for (int sweep = 1; sweep <= opt.maxSweeps && r > 1; ++sweep) {
    for (int j = 0; j < n; ++j) {
      const int pj = partner[static_cast<size_t>(j)];
      if (pj >= 0 && pj < j) continue;  // second of a pair follows its partner
      // y_j ⟂ all other columns: last column of Q in the QR of X without column j.
      CMat Xo(n, n - 1);
      for (int c = 0, k = 0; c < n; ++c)
        if (c != j) Xo.col(k++) = X.col(c);
      const Eigen::HouseholderQR<CMat> qx(Xo);
      const CVec y = (qx.householderQ() * CMat::Identity(n, n)).col(n - 1);
      const CMat& Sj = S[static_cast<size_t>(j)];
      CVec x = Sj * (Sj.adjoint() * y);
      if (x.norm() < 1e-14) continue;  // y ⟂ S_j: keep the old vector
      x.normalize();
      X.col(j) = x;
      if (pj >= 0) X.col(pj) = x.conjugate();
    }
    res.iterations = sweep;
    const double cur = absDet();
    if (std::abs(cur - prev) <= opt.stopTol * std::max(cur, 1e-300)) break;
    prev = cur;
  }
  Eigen::JacobiSVD<CMat> svdX(X);
  const Eigen::VectorXd sv = svdX.singularValues();
  res.conditionX = sv(0) / sv(n - 1);
  if (!(sv(n - 1) > 1e-13 * sv(0)))
    throwNumerical("placeRobust: the eigenvector matrix is singular (condition " +
                   std::to_string(res.conditionX) + "); use placeLuenberger");
  // A − BK = X Λ X^{-1} =: M (real up to rounding because X and Λ come in conjugate pairs).
  CVec lam(n);
  for (int j = 0; j < n; ++j) lam(j) = ordered[static_cast<size_t>(j)];
  const CMat Mc = X * lam.asDiagonal() * X.partialPivLu().inverse();
  const Mat Mcl = Mc.real();
  // BK = A − M ⇒ Z K = U0^T (A − M).
  res.K = Z.triangularView<Eigen::Upper>().solve(U0.transpose() * (A - Mcl));
  res.fixedModes = CVec();
  finish(res, A, B, poles, "placeRobust");
  return res;
}

PolePlacementResult placePoles(const Mat& A, const Mat& B, const CVec& poles,
                               PlacementMethod method, double tol) {
  switch (method) {
    case PlacementMethod::Luenberger: return placeLuenberger(A, B, poles, tol);
    case PlacementMethod::Ackermann: return ackermann(A, B, poles, tol);
    case PlacementMethod::Robust: {
      RobustPlacementOptions o;
      o.tol = tol;
      return placeRobust(A, B, poles, o);
    }
    case PlacementMethod::Auto: break;
  }
  validatePair(A, B);
  checkPoles(poles);
  const int n = static_cast<int>(A.rows());
  const int rankB = rankTol(B, tol);
  bool robustOk = rankB == B.cols() && poles.size() == n &&
                  controllabilityIndices(A, B, tol).sigma == n;
  for (int i = 0; robustOk && i < poles.size(); ++i) {
    int mult = 0;
    for (int j = 0; j < poles.size(); ++j)
      if (std::abs(poles(i) - poles(j)) <= 1e-9 * std::max(1.0, std::abs(poles(i)))) ++mult;
    robustOk = mult <= rankB;
  }
  if (robustOk) {
    RobustPlacementOptions o;
    o.tol = tol;
    return placeRobust(A, B, poles, o);
  }
  return placeLuenberger(A, B, poles, tol);
}

Mat staticReferenceGain(const Mat& A, const Mat& B, const Mat& C, const Mat& K) {
  validatePair(A, B);
  if (C.cols() != A.rows()) throwBadInput("C must have as many columns as A has rows");
  if (K.rows() != B.cols() || K.cols() != A.rows())
    throwBadInput("K must be r x n = " + std::to_string(B.cols()) + "x" +
                  std::to_string(A.rows()));
  if (C.rows() != B.cols())
    throwBadInput("static reference gain (D.37a) needs as many outputs as inputs, got m = " +
                  std::to_string(C.rows()) + ", r = " + std::to_string(B.cols()));
  const Eigen::FullPivLU<Mat> lu(B * K - A);  // −(A − BK)
  if (!lu.isInvertible())
    throwBadInput("closed loop A − BK is singular (pole at 0): no static reference gain");
  const Mat G0 = C * lu.solve(B);  // closed-loop DC gain
  const Eigen::FullPivLU<Mat> lg(G0);
  if (!lg.isInvertible())
    throwBadInput("closed-loop DC gain C(BK − A)^{-1}B is singular (transmission zero at 0)");
  return lg.inverse();
}

}  // namespace trajkit::control

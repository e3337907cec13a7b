// Riccati solvers of spec/50 G: ordered Schur (Laub), structure-preserving doubling, the book's
// iterations, finite-horizon recursions. See riccati.hpp for the equations and conventions.
#include "trajkit/control/riccati.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "trajkit/control/c2d.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/core/format.hpp"

namespace trajkit::control {

namespace {

Mat symmetrise(const Mat& P) { return 0.5 * (P + P.transpose()); }  // §0.4

std::string modeList(const std::vector<Complex>& modes) {
  CVec v(static_cast<Eigen::Index>(modes.size()));
  for (size_t i = 0; i < modes.size(); ++i) v(static_cast<Eigen::Index>(i)) = modes[i];
  return formatSpectrum(v);
}

/// Validated data and the N = 0 reduction Ã = A − BR⁻¹Nᵀ, Q̃ = Q − NR⁻¹Nᵀ, G = BR⁻¹Bᵀ.
struct Reduced {
  Mat N;            // n×r (zero if not given)
  Mat At, Qt, G;    // Ã, Q̃, G
  Eigen::LLT<Mat> Rllt;
};

Reduced reduce(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& N,
               const char* who) {
  requireSquare(A, "A");
  const Eigen::Index n = A.rows();
  if (n == 0) throwBadInput(std::string(who) + ": A is empty");
  requireRows(B, n, "B", "one row per state");
  if (B.cols() == 0) throwBadInput(std::string(who) + ": B has no columns (no inputs)");
  const Eigen::Index r = B.cols();
  requireSquare(Q, "Q");
  requireRows(Q, n, "Q", "n×n state weight");
  requireSquare(R, "R");
  requireRows(R, r, "R", "r×r input weight");
  const double qs = (Q - Q.transpose()).norm(), rs = (R - R.transpose()).norm();
  if (qs > 1e-10 * std::max(1.0, Q.norm()))
    throwBadInput(std::string(who) + ": Q must be symmetric (‖Q − Qᵀ‖_F = " + formatNumber(qs) + ")");
  if (rs > 1e-10 * std::max(1.0, R.norm()))
    throwBadInput(std::string(who) + ": R must be symmetric (‖R − Rᵀ‖_F = " + formatNumber(rs) + ")");
  Reduced d;
  d.N = N.size() == 0 ? Mat::Zero(n, r) : N;
  if (N.size() != 0) {
    requireRows(N, n, "N", "n×r cross weight");
    requireCols(N, r, "N", "n×r cross weight");
  }
  d.Rllt.compute(symmetrise(R));
  if (d.Rllt.info() != Eigen::Success)
    throwBadInput(std::string(who) + ": R must be symmetric positive definite");
  const Mat RinvBt = d.Rllt.solve(B.transpose());    // R⁻¹Bᵀ
  const Mat RinvNt = d.Rllt.solve(d.N.transpose());  // R⁻¹Nᵀ
  d.At = A - B * RinvNt;
  d.Qt = symmetrise(symmetrise(Q) - d.N * RinvNt);
  d.G = symmetrise(B * RinvBt);
  return d;
}

// ---- ordered complex Schur form -------------------------------------------------------------

/// Swaps the adjacent diagonal entries k, k+1 of the upper-triangular T by a unitary rotation
/// (as LAPACK ztrexc): T ← QᴴTQ, U ← UQ, keeping M = UTUᴴ.
void swapSchur(CMat& T, CMat& U, Eigen::Index k) {
  const Complex a = T(k, k), b = T(k + 1, k + 1), t = T(k, k + 1);
  const Complex x = t, y = b - a;  // (x, y) is the eigenvector of b of the 2×2 block
  const double rr = std::hypot(std::abs(x), std::abs(y));
  if (rr == 0.0) return;  // equal eigenvalues and zero coupling: nothing to swap
  const Complex c = x / rr, s = y / rr;
  Eigen::Matrix2cd Qr;
  Qr << c, -std::conj(s), s, std::conj(c);
  const Eigen::Index m = T.cols();
  T.block(k, k, 2, m - k) = Qr.adjoint() * T.block(k, k, 2, m - k);
  T.block(0, k, k + 2, 2) = T.block(0, k, k + 2, 2) * Qr;
  U.middleCols(k, 2) = U.middleCols(k, 2) * Qr;
  T(k + 1, k) = 0.0;
}

/// Orthonormal basis of the invariant subspace of M belonging to the eigenvalues selected by
/// `stable`, in the leading columns of U; returns their number and all eigenvalues.
template <class Pred>
CMat stableSubspace(const Mat& M, Pred stable, Eigen::Index& count, CVec& eig) {
  Eigen::ComplexSchur<CMat> schur(M.cast<Complex>());
  if (schur.info() != Eigen::Success) throwNumerical("Riccati Schur method: Schur form failed");
  CMat T = schur.matrixT(), U = schur.matrixU();
  const Eigen::Index m = T.rows();
  eig = T.diagonal();
  count = 0;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (!stable(T(i, i))) continue;
    for (Eigen::Index j = i; j > count; --j) swapSchur(T, U, j - 1);
    ++count;
  }
  return U;
}

/// P = U₂₁U₁₁⁻¹ from the stable subspace [U₁₁; U₂₁].
Mat solutionFromSubspace(const CMat& U, Eigen::Index n, double& rcond, const char* who) {
  const CMat U11 = U.topLeftCorner(n, n), U21 = U.block(n, 0, n, n);
  Eigen::PartialPivLU<CMat> lu(U11.transpose());
  rcond = lu.rcond();
  if (!(rcond > 1e-14))
    throwNumerical(std::string(who) +
                   ": the stable invariant subspace is not a graph (U₁₁ singular, rcond = " +
                   formatNumber(rcond) + "); no stabilising solution can be formed");
  const CMat P = lu.solve(U21.transpose()).transpose();
  return symmetrise(P.real());
}

// ---- methods --------------------------------------------------------------------------------

Mat careSchur(const Reduced& d, RiccatiSummary& s, double boundaryTol) {
  const Eigen::Index n = d.At.rows();
  Mat H(2 * n, 2 * n);  // (G.15) Hamiltonian with the N = 0 reduction
  H << d.At, -d.G, -d.Qt, -d.At.transpose();
  const double scale = std::max(1.0, H.lpNorm<1>());
  Eigen::Index count = 0;
  CVec eig;
  const CMat U =
      stableSubspace(H, [](Complex l) { return l.real() < 0.0; }, count, eig);
  // Eigenvalues of 𝓗 come in pairs (λ, −λ̄); n of them must be strictly stable.
  std::vector<Complex> onAxis;
  for (Eigen::Index i = 0; i < eig.size(); ++i)
    if (std::abs(eig(i).real()) <= boundaryTol * scale) onAxis.push_back(eig(i));
  if (count != n || !onAxis.empty())
    throwNumerical("CARE: no stabilising solution: the Hamiltonian has " +
                   std::to_string(onAxis.size()) + " eigenvalue(s) on the imaginary axis " +
                   modeList(onAxis) + " (" + std::to_string(count) + " stable of " +
                   std::to_string(2 * n) + ")");
  return solutionFromSubspace(U, n, s.rcondU11, "CARE");
}

Mat dareSchur(const Reduced& d, RiccatiSummary& s, double boundaryTol) {
  const Eigen::Index n = d.At.rows();
  Eigen::PartialPivLU<Mat> luA(d.At);
  if (!(luA.rcond() > 1e-12))
    throwNumerical("DARE Schur method needs Ã = A − BR⁻¹Nᵀ invertible (rcond = " +
                   formatNumber(luA.rcond()) + "); use RiccatiMethod::Doubling");
  const Mat AinvT = luA.inverse().transpose();  // Ã⁻ᵀ
  Mat Z(2 * n, 2 * n);  // symplectic matrix of the DARE (Laub 1979)
  Z << d.At + d.G * AinvT * d.Qt, -d.G * AinvT, -AinvT * d.Qt, AinvT;
  Eigen::Index count = 0;
  CVec eig;
  const CMat U = stableSubspace(Z, [](Complex l) { return std::abs(l) < 1.0; }, count, eig);
  std::vector<Complex> onCircle;
  for (Eigen::Index i = 0; i < eig.size(); ++i)
    if (std::abs(std::abs(eig(i)) - 1.0) <= boundaryTol) onCircle.push_back(eig(i));
  if (count != n || !onCircle.empty())
    throwNumerical("DARE: no stabilising solution: the symplectic matrix has " +
                   std::to_string(onCircle.size()) + " eigenvalue(s) on the unit circle " +
                   modeList(onCircle));
  return solutionFromSubspace(U, n, s.rcondU11, "DARE");
}

/// Structure-preserving doubling (Chu, Fan, Lin, Wang 2004) for P = ÃᵀP(I + GP)⁻¹Ã + Q̃:
///   W = I + G_kH_k, A_{k+1} = A_kW⁻¹A_k, G_{k+1} = G_k + A_kW⁻¹G_kA_kᵀ,
///   H_{k+1} = H_k + A_kᵀH_kW⁻¹A_k = H_k + A_kᵀW⁻ᵀH_kA_k;  H_k → P quadratically.
Mat dareDoubling(const Reduced& d, RiccatiSummary& s, const RiccatiOptions& o) {
  const Eigen::Index n = d.At.rows();
  Mat Ak = d.At, Gk = d.G, Hk = d.Qt;
  const Mat I = Mat::Identity(n, n);
  for (int k = 1; k <= o.maxDoublingSteps; ++k) {
    Eigen::PartialPivLU<Mat> lu(I + Gk * Hk);
    if (!(lu.rcond() > 1e-14))
      throwNumerical("DARE doubling: I + G_kH_k is singular at step " + std::to_string(k));
    const Mat WA = lu.solve(Ak);                   // W⁻¹A_k
    const Mat WG = lu.solve(Gk);                   // W⁻¹G_k
    const Mat WtH = lu.transpose().solve(Hk);      // W⁻ᵀH_k
    const Mat Hn = symmetrise(Hk + Ak.transpose() * WtH * Ak);
    Gk = symmetrise(Gk + Ak * WG * Ak.transpose());
    Ak = Ak * WA;
    if (!Hn.allFinite() || !Gk.allFinite() || !Ak.allFinite())
      throwNumerical("DARE doubling diverged (non-finite iterate) at step " + std::to_string(k));
    const double change = (Hn - Hk).norm();
    Hk = Hn;
    s.iterations = k;
    if (change <= o.convergenceTol * Hk.norm()) return Hk;
  }
  throwNumerical("DARE doubling did not converge in " + std::to_string(o.maxDoublingSteps) +
                 " steps (eigenvalues close to the unit circle?)");
}

/// (G.15)–(G.19): P_k = (F₂₁ + F₂₂P_{k+1})(F₁₁ + F₁₂P_{k+1})⁻¹ with F = e^{−𝓗ΔT}, from P = 0,
/// until the relative trace change (G.19) is below tol.
Mat careBook(const Reduced& d, RiccatiSummary& s, const RiccatiOptions& o) {
  const Eigen::Index n = d.At.rows();
  Mat H(2 * n, 2 * n);
  H << d.At, -d.G, -d.Qt, -d.At.transpose();
  const double dT = o.bookStep > 0.0 ? o.bookStep : 1.0 / std::max(1e-300, H.lpNorm<1>());
  const Mat F = expm(-H * dT);  // (G.16)
  const Mat F11 = F.topLeftCorner(n, n), F12 = F.topRightCorner(n, n);
  const Mat F21 = F.bottomLeftCorner(n, n), F22 = F.bottomRightCorner(n, n);
  Mat P = Mat::Zero(n, n);
  for (int k = 1; k <= o.maxBookSteps; ++k) {
    Eigen::PartialPivLU<Mat> lu((F11 + F12 * P).transpose());
    const Mat Pn = symmetrise(lu.solve((F21 + F22 * P).transpose()).transpose());  // (G.18)
    if (!Pn.allFinite())
      throwNumerical("CARE book iteration (G.18) diverged at step " + std::to_string(k));
    const double trN = Pn.trace(), tr = P.trace();
    P = Pn;
    s.iterations = k;
    // (G.19); when the trace is zero (Q̃ = 0) fall back to the norm of the change.
    if (std::abs(tr - trN) <= o.convergenceTol * std::abs(trN) ||
        (trN == 0.0 && tr == 0.0))
      return P;
  }
  throwNumerical("CARE book iteration (G.18) did not converge in " +
                 std::to_string(o.maxBookSteps) + " steps");
}

/// One backward step of the discrete Riccati recursion (G.39)–(G.41a) with cross term.
void riccatiStep(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& N,
                 const Mat& Pn, RiccatiUpdateForm form, Mat& K, Mat& P, int step) {
  const Mat PB = Pn * B;
  Eigen::LLT<Mat> llt(symmetrise(R + B.transpose() * PB));
  if (llt.info() != Eigen::Success)
    throwNumerical("discrete Riccati recursion: R + BᵀP B is not positive definite at step " +
                   std::to_string(step));
  K = llt.solve(PB.transpose() * A + N.transpose());  // (G.40) with N
  if (form == RiccatiUpdateForm::Joseph) {             // (G.41a), second form
    const Mat Acl = A - B * K;
    const Mat NK = N * K;
    P = Acl.transpose() * Pn * Acl + Q + K.transpose() * R * K - NK - NK.transpose();
  } else {                                              // (G.37)
    P = Q + A.transpose() * Pn * A - (A.transpose() * PB + N) * K;
  }
  P = symmetrise(P);
}

Mat dareBook(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& N,
             RiccatiSummary& s, const RiccatiOptions& o) {
  const Eigen::Index n = A.rows();
  Mat P = Mat::Zero(n, n), K, Pn;
  for (int k = 1; k <= o.maxBookSteps; ++k) {
    riccatiStep(A, B, Q, R, N, P, RiccatiUpdateForm::Joseph, K, Pn, k);
    if (!Pn.allFinite())
      throwNumerical("DARE book recursion (G.41a) diverged at step " + std::to_string(k));
    const double change = (Pn - P).norm();
    P = Pn;
    s.iterations = k;
    if (change <= o.convergenceTol * P.norm()) return P;
  }
  throwNumerical("DARE book recursion (G.41a) did not converge in " +
                 std::to_string(o.maxBookSteps) + " steps");
}

// ---- diagnostics ----------------------------------------------------------------------------

bool samePoint(Complex a, Complex b) { return std::abs(a - b) <= 1e-8 * std::max(1.0, std::abs(a)); }

double pbhController(const Mat& At, const Mat& B, Complex l) {
  const Eigen::Index n = At.rows();
  const double a = At.norm() > 0 ? At.norm() : 1.0, b = B.norm();
  if (b == 0.0) return 0.0;
  CMat M(n, n + B.cols());
  M << (At.cast<Complex>() - l * CMat::Identity(n, n)) / a, B.cast<Complex>() / b;
  return Eigen::JacobiSVD<CMat>(M).singularValues().minCoeff();
}

double pbhObserver(const Mat& At, const Mat& Cq, Complex l) {
  const Eigen::Index n = At.rows();
  const double a = At.norm() > 0 ? At.norm() : 1.0, c = Cq.norm();
  if (c == 0.0) return 0.0;
  CMat M(n + Cq.rows(), n);
  M << (At.cast<Complex>() - l * CMat::Identity(n, n)) / a, Cq.cast<Complex>() / c;
  return Eigen::JacobiSVD<CMat>(M).singularValues().minCoeff();
}

ModeDiagnosis diagnose(const Reduced& d, const Mat& B, bool discrete, const RiccatiOptions& o) {
  ModeDiagnosis out;
  const Eigen::Index n = d.At.rows();
  // Q̃ = C_qᵀC_q: PSD square root (negative eigenvalues, if Q̃ is indefinite, are dropped).
  Eigen::SelfAdjointEigenSolver<Mat> es(d.Qt);
  Mat Cq = es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() * es.eigenvectors().transpose();
  const CVec eig = Eigen::EigenSolver<Mat>(d.At, false).eigenvalues();
  std::vector<Complex> seen;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Complex l = eig(i);
    if (std::any_of(seen.begin(), seen.end(), [&](Complex m) { return samePoint(m, l); })) continue;
    seen.push_back(l);
    const double dist = discrete ? std::abs(l) - 1.0 : l.real();  // > 0: unstable
    const double bt = discrete ? o.boundaryTol : o.boundaryTol * std::max(1.0, std::abs(l));
    const bool onBoundary = std::abs(dist) <= bt;
    const bool outside = dist > bt;
    if (!onBoundary && !outside) continue;
    if (pbhController(d.At, B, l) <= o.rankTol) out.uncontrollableUnstable.push_back(l);
    if (pbhObserver(d.At, Cq, l) <= o.rankTol)
      (onBoundary ? out.unobservableOnBoundary : out.unobservableUnstable).push_back(l);
  }
  return out;
}

void requireSolvable(const ModeDiagnosis& m, bool discrete) {
  const char* eq = discrete ? "DARE" : "CARE";
  if (!m.uncontrollableUnstable.empty())
    throwNumerical(std::string(eq) + ": no stabilising solution: (A,B) is not stabilisable: mode(s) " +
                   modeList(m.uncontrollableUnstable) + " of A − BR⁻¹Nᵀ " +
                   (discrete ? "with |λ| ≥ 1" : "with Re λ ≥ 0") + " are uncontrollable");
  if (!m.unobservableOnBoundary.empty())
    throwNumerical(std::string(eq) + ": no stabilising solution: mode(s) " +
                   modeList(m.unobservableOnBoundary) + " on the " +
                   (discrete ? "unit circle" : "imaginary axis") +
                   " are unobservable from Q − NR⁻¹Nᵀ (not detectable)");
}

// ---- verification ---------------------------------------------------------------------------

RiccatiSolution finish(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Reduced& d,
                       Mat P, RiccatiSummary s, bool discrete, const RiccatiOptions& o) {
  const char* eq = discrete ? "DARE" : "CARE";
  if (!P.allFinite()) throwNumerical(std::string(eq) + ": solver produced non-finite entries");
  s.symmetryError = (P - P.transpose()).norm() / std::max(1.0, P.norm());
  P = symmetrise(P);
  RiccatiSolution out;
  if (discrete) {
    const Mat PB = P * B;
    Eigen::PartialPivLU<Mat> lu(R + B.transpose() * PB);
    out.K = lu.solve(PB.transpose() * A + d.N.transpose());  // (G.40)
  } else {
    out.K = d.Rllt.solve(B.transpose() * P + d.N.transpose());  // (G.14b), sign for u = −Kx
  }
  const Mat res = discrete ? dareResidual(A, B, Q, R, d.N, P) : careResidual(A, B, Q, R, d.N, P);
  s.residual = res.norm();
  s.relativeResidual = s.residual / (1.0 + Q.norm() + P.norm());
  s.closedLoopPoles = Eigen::EigenSolver<Mat>(A - B * out.K, false).eigenvalues();
  s.stabilityIndicator = discrete ? s.closedLoopPoles.cwiseAbs().maxCoeff()
                                  : s.closedLoopPoles.real().maxCoeff();
  const bool stable = discrete ? s.stabilityIndicator < 1.0 : s.stabilityIndicator < 0.0;
  if (!stable)
    throwNumerical(std::string(eq) + " (" + toString(s.method) +
                   "): the computed solution is not stabilising: closed-loop poles " +
                   formatSpectrum(s.closedLoopPoles));
  if (!(s.relativeResidual <= o.maxRelativeResidual))
    throwNumerical(std::string(eq) + " (" + toString(s.method) + "): relative residual " +
                   formatNumber(s.relativeResidual) + " exceeds " + formatNumber(o.maxRelativeResidual));
  out.P = std::move(P);
  out.summary = std::move(s);
  return out;
}

/// The preamble shared by care() and dare(): validation and the N = 0 reduction, the mode
/// diagnosis that names why no stabilising solution exists, and the summary with the method
/// that will run (`automatic` replaces RiccatiMethod::Automatic).
struct Prepared {
  Reduced d;
  RiccatiSummary s;
};

Prepared prepare(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& N,
                 bool discrete, const RiccatiOptions& options, RiccatiMethod automatic) {
  Prepared pre{reduce(A, B, Q, R, N, discrete ? "DARE" : "CARE"), RiccatiSummary{}};
  const ModeDiagnosis modes = diagnose(pre.d, B, discrete, options);
  requireSolvable(modes, discrete);
  pre.s.unobservableUnstableModes = modes.unobservableUnstable;
  pre.s.method = options.method == RiccatiMethod::Automatic ? automatic : options.method;
  return pre;
}

}  // namespace

const char* toString(RiccatiMethod m) {
  switch (m) {
    case RiccatiMethod::Automatic: return "automatic";
    case RiccatiMethod::Schur: return "Schur";
    case RiccatiMethod::Doubling: return "doubling";
    case RiccatiMethod::BookIteration: return "book iteration";
  }
  return "?";
}

Mat careResidual(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& N,
                 const Mat& P) {
  const Mat Nf = N.size() == 0 ? Mat::Zero(B.rows(), B.cols()) : N;
  const Mat PBN = P * B + Nf;
  return A.transpose() * P + P * A - PBN * R.llt().solve(PBN.transpose()) + Q;  // (G.14c)
}

Mat dareResidual(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& N,
                 const Mat& P) {
  const Mat Nf = N.size() == 0 ? Mat::Zero(B.rows(), B.cols()) : N;
  const Mat M = A.transpose() * P * B + Nf;
  return Q + A.transpose() * P * A - P -
         M * (R + B.transpose() * P * B).partialPivLu().solve(M.transpose());  // (G.37) steady
}

ModeDiagnosis diagnoseRiccatiModes(const Mat& A, const Mat& B, const Mat& Q, const Mat& R,
                                   const Mat& N, bool discrete, const RiccatiOptions& options) {
  return diagnose(reduce(A, B, Q, R, N, discrete ? "DARE" : "CARE"), B, discrete, options);
}

RiccatiSolution care(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& N,
                     const RiccatiOptions& options) {
  Prepared pre = prepare(A, B, Q, R, N, false, options, RiccatiMethod::Schur);
  const Reduced& d = pre.d;
  RiccatiSummary& s = pre.s;
  Mat P;
  switch (s.method) {
    case RiccatiMethod::Schur: P = careSchur(d, s, options.boundaryTol); break;
    case RiccatiMethod::BookIteration: P = careBook(d, s, options); break;
    default: throwBadInput("CARE: method " + std::string(toString(s.method)) +
                           " is for the DARE only; use Schur or BookIteration");
  }
  return finish(A, B, Q, R, d, std::move(P), std::move(s), false, options);
}

RiccatiSolution dare(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& N,
                     const RiccatiOptions& options) {
  Prepared pre = prepare(A, B, Q, R, N, true, options, RiccatiMethod::Doubling);
  const Reduced& d = pre.d;
  RiccatiSummary& s = pre.s;
  Mat P;
  switch (s.method) {
    case RiccatiMethod::Doubling: P = dareDoubling(d, s, options); break;
    case RiccatiMethod::Schur: P = dareSchur(d, s, options.boundaryTol); break;
    case RiccatiMethod::BookIteration: P = dareBook(A, B, Q, R, d.N, s, options); break;
    default: break;
  }
  return finish(A, B, Q, R, d, std::move(P), std::move(s), true, options);
}

// ---- finite horizon -------------------------------------------------------------------------

namespace {

const Mat& pick(const std::vector<Mat>& v, int k) { return v.size() == 1 ? v[0] : v[size_t(k)]; }

void requireSequence(const std::vector<Mat>& v, int steps, const char* name, bool optional) {
  if (optional && v.empty()) return;
  if (v.size() != 1 && v.size() != size_t(steps))
    throwBadInput(std::string(name) + ": expected 1 or " + std::to_string(steps) +
                  " matrices (one per step), got " + std::to_string(v.size()));
}

/// The checks shared by the time-varying problems: the sequences A, B, Q, R (and N) hold 1 or
/// `steps` matrices, and the terminal weight is n×n. Returns n.
Eigen::Index requireTimeVaryingProblem(const char* who, const std::vector<Mat>& A, const std::vector<Mat>& B,
                                       const std::vector<Mat>& Q, const std::vector<Mat>& R,
                                       const std::vector<Mat>& Ns, int steps, const Mat& terminal,
                                       const char* terminalName) {
  if (A.empty()) throwBadInput(std::string(who) + ": no A matrices");
  requireSequence(A, steps, "A", false);
  requireSequence(B, steps, "B", false);
  requireSequence(Q, steps, "Q", false);
  requireSequence(R, steps, "R", false);
  requireSequence(Ns, steps, "N", true);
  const Eigen::Index n = A[0].rows();
  requireSquare(terminal, terminalName);
  requireRows(terminal, n, terminalName, "n×n terminal weight");
  return n;
}

/// Checks the sizes of the data of step k and returns N_k (zero when not given).
Mat checkStep(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const std::vector<Mat>& Ns,
              int k, Eigen::Index n) {
  const std::string at = " at step " + std::to_string(k);
  if (A.rows() != n || A.cols() != n) throwBadInput("A" + at + " must be " + std::to_string(n) + "x" + std::to_string(n));
  if (B.rows() != n || B.cols() == 0) throwBadInput("B" + at + " must have " + std::to_string(n) + " rows and at least one column");
  if (Q.rows() != n || Q.cols() != n) throwBadInput("Q" + at + " must be " + std::to_string(n) + "x" + std::to_string(n));
  if (R.rows() != B.cols() || R.cols() != B.cols()) throwBadInput("R" + at + " must be r×r with r = columns of B");
  if (!A.allFinite() || !B.allFinite() || !Q.allFinite() || !R.allFinite())
    throwBadInput("non-finite data" + at);
  if (Ns.empty()) return Mat::Zero(n, B.cols());
  const Mat& N = pick(Ns, k);
  if (N.rows() != n || N.cols() != B.cols() || !N.allFinite())
    throwBadInput("N" + at + " must be a finite n×r matrix");
  return N;
}

}  // namespace

FiniteHorizonLQ dlqrFinite(const std::vector<Mat>& A, const std::vector<Mat>& B,
                           const std::vector<Mat>& Q, const std::vector<Mat>& R, const Mat& QN,
                           int steps, const std::vector<Mat>& Ns, RiccatiUpdateForm form) {
  if (steps < 0) throwBadInput("dlqrFinite: steps must be ≥ 0, got " + std::to_string(steps));
  const Eigen::Index n = requireTimeVaryingProblem("dlqrFinite", A, B, Q, R, Ns, steps, QN, "Q_N");
  FiniteHorizonLQ out;
  out.P.resize(size_t(steps) + 1);
  out.K.resize(size_t(steps));
  out.P[size_t(steps)] = symmetrise(QN);  // (G.41b)
  for (int k = steps - 1; k >= 0; --k) {
    const Mat& Ak = pick(A, k);
    const Mat& Bk = pick(B, k);
    const Mat& Qk = pick(Q, k);
    const Mat& Rk = pick(R, k);
    const Mat Nk = checkStep(Ak, Bk, Qk, Rk, Ns, k, n);
    riccatiStep(Ak, Bk, Qk, Rk, Nk, out.P[size_t(k) + 1], form, out.K[size_t(k)],
                out.P[size_t(k)], k);
    if (!out.P[size_t(k)].allFinite())
      throwNumerical("dlqrFinite: non-finite P at step " + std::to_string(k));
  }
  return out;
}

FiniteHorizonLQ dlqrFinite(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& QN,
                           int steps, const Mat& N, RiccatiUpdateForm form) {
  std::vector<Mat> Ns;
  if (N.size() != 0) Ns.push_back(N);
  return dlqrFinite(std::vector<Mat>{A}, std::vector<Mat>{B}, std::vector<Mat>{Q},
                    std::vector<Mat>{R}, QN, steps, Ns, form);
}

RiccatiTrajectory riccatiODEBackward(const std::vector<Mat>& A, const std::vector<Mat>& B,
                                     const std::vector<Mat>& Q, const std::vector<Mat>& R,
                                     const Mat& Qf, const std::vector<double>& t,
                                     const std::vector<Mat>& Ns, double maxStep) {
  if (t.size() < 2) throwBadInput("riccatiODEBackward: need at least two time points");
  const int steps = int(t.size()) - 1;
  const Eigen::Index n = requireTimeVaryingProblem("riccatiODEBackward", A, B, Q, R, Ns, steps, Qf, "Q_f");
  RiccatiTrajectory out;
  out.t = t;
  out.P.resize(t.size());
  out.K.resize(size_t(steps));
  Mat P = symmetrise(Qf);  // (G.13) with terminal cost [spec]
  out.P.back() = P;
  for (int k = steps - 1; k >= 0; --k) {
    const double h = t[size_t(k) + 1] - t[size_t(k)];
    if (!(h > 0.0) || !std::isfinite(h))
      throwBadInput("riccatiODEBackward: time points must increase strictly (t[" +
                    std::to_string(k) + "] = " + formatNumber(t[size_t(k)]) + ", t[" +
                    std::to_string(k + 1) + "] = " + formatNumber(t[size_t(k) + 1]) + ")");
    const Mat Nk = checkStep(pick(A, k), pick(B, k), pick(Q, k), pick(R, k), Ns, k, n);
    const Reduced d = reduce(pick(A, k), pick(B, k), pick(Q, k), pick(R, k), Nk, "Riccati ODE");
    Mat H(2 * n, 2 * n);  // (G.11)
    H << d.At, -d.G, -d.Qt, -d.At.transpose();
    int sub = maxStep > 0.0 ? int(std::ceil(h / maxStep))
                            : std::max(1, int(std::ceil(H.lpNorm<1>() * h)));
    sub = std::max(sub, 1);
    const Mat F = expm(-H * (h / sub));  // (G.16)
    const Mat F11 = F.topLeftCorner(n, n), F12 = F.topRightCorner(n, n);
    const Mat F21 = F.bottomLeftCorner(n, n), F22 = F.bottomRightCorner(n, n);
    for (int j = 0; j < sub; ++j) {
      Eigen::PartialPivLU<Mat> lu((F11 + F12 * P).transpose());
      if (!(lu.rcond() > 1e-14))
        throwNumerical("riccatiODEBackward: F₁₁ + F₁₂P singular in interval " +
                       std::to_string(k) + " (finite escape time of the Riccati ODE)");
      P = symmetrise(lu.solve((F21 + F22 * P).transpose()).transpose());  // (G.18)
    }
    if (!P.allFinite()) throwNumerical("riccatiODEBackward: non-finite P in interval " + std::to_string(k));
    out.P[size_t(k)] = P;
    out.K[size_t(k)] = d.Rllt.solve(pick(B, k).transpose() * P + Nk.transpose());
  }
  return out;
}

}  // namespace trajkit::control

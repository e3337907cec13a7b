#pragma once
// Algebraic and difference/differential Riccati equations of LQ control (spec/50 G) with a
// cross term N, and the diagnostics that explain why a stabilising solution does not exist.
//
// Cost (continuous)  ∫ xᵀQx + uᵀRu + 2xᵀNu dt,   (discrete)  Σ x_kᵀQx_k + u_kᵀRu_k + 2x_kᵀNu_k.
// Gains are for u = −Kx (library rule, spec/50 §0.3); the book's G.1 gain is −K.
//
//   CARE  AᵀP + PA − (PB + N)R⁻¹(BᵀP + Nᵀ) + Q = 0,            K = R⁻¹(BᵀP + Nᵀ)        (G.14)
//   DARE  P = Q + AᵀPA − (AᵀPB + N)(R + BᵀPB)⁻¹(BᵀPA + Nᵀ),  K = (R + BᵀPB)⁻¹(BᵀPA + Nᵀ)  (G.37), (G.40)
//
// Both are reduced to N = 0 by Ã = A − BR⁻¹Nᵀ, Q̃ = Q − NR⁻¹Nᵀ (same P, same closed loop).
// Production solvers: CARE by the ordered Schur form of the Hamiltonian (Laub), DARE by the
// structure-preserving doubling algorithm (SDA, valid for singular A). The book's iterations
// (G.15)–(G.19) and (G.40)–(G.41a) are available as methods for cross-checking. Every result is
// verified (Riccati residual, closed-loop stability) before it is returned.
#include <string>
#include <vector>

#include "trajkit/control/linalg.hpp"

namespace trajkit::control {

enum class RiccatiMethod {
  Automatic,      ///< CARE: Schur; DARE: Doubling
  Schur,          ///< ordered complex Schur form of the Hamiltonian (CARE) or of the
                  ///< symplectic matrix (DARE; needs Ã invertible)
  Doubling,       ///< DARE only: structure-preserving doubling (Chu–Fan–Lin 2005)
  BookIteration,  ///< CARE: Hamiltonian back-stepping (G.15)–(G.19); DARE: recursion (G.40)–(G.41a)
};

const char* toString(RiccatiMethod m);

struct RiccatiOptions {
  RiccatiMethod method = RiccatiMethod::Automatic;
  /// Rank tolerance of the PBH tests that name uncontrollable/unobservable modes: a mode is
  /// uncontrollable when σ_min([ (A−λI)/‖A‖, B/‖B‖ ]) ≤ rankTol (likewise for observability).
  double rankTol = 1e-9;
  /// A mode counts as on the stability boundary when |Re λ| ≤ boundaryTol·max(1,|λ|)
  /// (continuous) or ||λ| − 1| ≤ boundaryTol (discrete).
  double boundaryTol = 1e-9;
  /// Stopping tolerance of the iterative methods: ‖P_{k+1} − P_k‖_F ≤ convergenceTol·‖P_{k+1}‖_F
  /// (Doubling, BookIteration for DARE) or the trace test (G.19) (BookIteration for CARE).
  double convergenceTol = 1e-14;
  /// Iteration limits: doubling steps (each doubles the horizon) and book steps.
  int maxDoublingSteps = 100;
  int maxBookSteps = 1000000;
  /// ΔT of (G.16) for the CARE book iteration; 0 selects ΔT = 1/‖𝓗‖_1 ([spec] ‖𝓗‖ΔT ≲ 1–5).
  double bookStep = 0.0;
  /// Largest relative residual (see RiccatiSummary) accepted; above it Numerical is thrown.
  double maxRelativeResidual = 1e-8;
};

struct RiccatiSummary {
  RiccatiMethod method = RiccatiMethod::Automatic;  ///< the method actually used
  int iterations = 0;            ///< doubling or book steps (0 for Schur)
  double residual = 0.0;         ///< ‖Riccati residual‖_F of the original equation (with N)
  /// residual / (1 + ‖Q‖_F + ‖P‖_F), the measure of spec/50 §11.1.7
  double relativeResidual = 0.0;
  double symmetryError = 0.0;    ///< ‖P − Pᵀ‖_F before the final symmetrisation, relative
  /// Schur: reciprocal condition number (1-norm estimate) of U₁₁ in P = U₂₁U₁₁⁻¹; else 0.
  double rcondU11 = 0.0;
  CVec closedLoopPoles;          ///< eig(A − BK)
  /// Continuous: max Re λ(A − BK) (< 0); discrete: max |λ(A − BK)| (< 1).
  double stabilityIndicator = 0.0;
  /// Unstable modes of Ã that are unobservable from Q̃: a stabilising solution exists, but P is
  /// singular along them and it is not the only P ⪰ 0 solving the equation.
  std::vector<Complex> unobservableUnstableModes;
};

struct RiccatiSolution {
  Mat P;  ///< stabilising solution, symmetric
  Mat K;  ///< optimal gain for u = −Kx
  RiccatiSummary summary;
};

/// Stabilising solution of the CARE. Throws BadInput for wrong sizes, non-finite entries,
/// non-symmetric Q, R not symmetric positive definite; Numerical when no stabilising solution
/// exists, naming the mode: "(A,B) is not stabilisable: mode λ = 1 is uncontrollable", or
/// "mode λ = 2j on the imaginary axis is unobservable from Q" — or when the solver fails or the
/// residual exceeds options.maxRelativeResidual.
RiccatiSolution care(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& N = Mat(),
                     const RiccatiOptions& options = {});

/// Stabilising solution of the DARE, same contract as care (boundary: the unit circle).
RiccatiSolution dare(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& N = Mat(),
                     const RiccatiOptions& options = {});

/// Residual matrices of the original equations (with N), for verification by callers/tests.
Mat careResidual(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& N, const Mat& P);
Mat dareResidual(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& N, const Mat& P);

/// Modes that prevent or weaken a stabilising solution (PBH tests on Ã, B, Q̃ = C_qᵀC_q).
struct ModeDiagnosis {
  /// Modes in the closed unstable region (Re λ ≥ 0, resp. |λ| ≥ 1) that are uncontrollable.
  std::vector<Complex> uncontrollableUnstable;
  /// Modes on the boundary (Re λ = 0, resp. |λ| = 1) unobservable from Q̃.
  std::vector<Complex> unobservableOnBoundary;
  /// Modes strictly outside (Re λ > 0, resp. |λ| > 1) unobservable from Q̃.
  std::vector<Complex> unobservableUnstable;
};
ModeDiagnosis diagnoseRiccatiModes(const Mat& A, const Mat& B, const Mat& Q, const Mat& R,
                                   const Mat& N, bool discrete, const RiccatiOptions& options = {});

// ---- finite horizon, time-varying -----------------------------------------------------------

enum class RiccatiUpdateForm {
  Joseph,    ///< (G.41a) second form: P = (A−BK)ᵀP'(A−BK) + Q + KᵀRK − NK − KᵀNᵀ (default)
  Standard,  ///< (G.37): P = Q + AᵀP'A − (AᵀP'B + N)K
};

/// Backward Riccati recursion of discrete LQ (G.37)–(G.41):
/// K_k = (R_k + B_kᵀP_{k+1}B_k)⁻¹(B_kᵀP_{k+1}A_k + N_kᵀ), P_N = Q_N.
struct FiniteHorizonLQ {
  std::vector<Mat> K;  ///< K[k], k = 0..N−1, for u_k = −K[k] x_k
  std::vector<Mat> P;  ///< P[k], k = 0..N (P[N] = Q_N); optimal cost-to-go x_kᵀP[k]x_k
};

/// Time-varying data: A, B, Q, R have N entries each (one per step), or one entry that is
/// used for every step. Ns may be empty (N = 0) or follow the same rule.
FiniteHorizonLQ dlqrFinite(const std::vector<Mat>& A, const std::vector<Mat>& B,
                           const std::vector<Mat>& Q, const std::vector<Mat>& R, const Mat& QN,
                           int steps, const std::vector<Mat>& Ns = {},
                           RiccatiUpdateForm form = RiccatiUpdateForm::Joseph);
/// Constant matrices.
FiniteHorizonLQ dlqrFinite(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& QN,
                           int steps, const Mat& N = Mat(),
                           RiccatiUpdateForm form = RiccatiUpdateForm::Joseph);

/// Continuous Riccati differential equation (G.12)–(G.13) integrated backwards from
/// P(t_f) = Q_f (with cross term N): −Ṗ = ÃᵀP + PÃ − PBR⁻¹BᵀP + Q̃.
/// The data are constant on each interval [t_k, t_{k+1}) (A[k], ... or one entry for all); on
/// each interval the step is the exact solution (G.16)–(G.18):
/// P(t_k) = (F₂₁ + F₂₂P)(F₁₁ + F₁₂P)⁻¹ with F = e^{−𝓗(t_{k+1}−t_k)}.
/// An interval longer than maxStep is split into equal substeps (so ‖𝓗‖·h stays moderate).
struct RiccatiTrajectory {
  std::vector<double> t;  ///< the given time grid t_0 < ... < t_N
  std::vector<Mat> P;     ///< P(t_k), P.back() = Q_f
  std::vector<Mat> K;     ///< K(t_k) = R⁻¹(BᵀP(t_k) + Nᵀ) with the data of interval k, k < N
};
RiccatiTrajectory riccatiODEBackward(const std::vector<Mat>& A, const std::vector<Mat>& B,
                                     const std::vector<Mat>& Q, const std::vector<Mat>& R,
                                     const Mat& Qf, const std::vector<double>& t,
                                     const std::vector<Mat>& Ns = {}, double maxStep = 0.0);

}  // namespace trajkit::control

#pragma once
// Continuous ↔ discrete conversion in state space (spec/50 F.4) and the matrix functions it
// needs: exponential (Padé scaling-and-squaring, with the series (F.26) as a test oracle) and
// principal logarithm (Newton iteration (F.27)–(F.30), and Schur–Parlett).
#include "trajkit/control/state_space.hpp"

namespace trajkit::control {

/// e^M by Padé approximation with scaling and squaring (production routine, F.4 [spec]).
Mat expm(const Mat& M);
/// Truncated series Σ_{i<terms} M^i / i! (F.26); a test oracle, not for production.
Mat expmSeries(const Mat& M, int terms = 40);

/// Principal matrix logarithm (Schur–Parlett). Throws BadInput if M has an eigenvalue on the
/// closed negative real axis (no real principal logarithm).
Mat logm(const Mat& M);

struct LogmNewtonResult {
  Mat X;            ///< ln Φ
  int iterations = 0;
  double lastStep = 0.0;  ///< ‖X_{n+1} − X_n‖ / ‖X_n‖ at exit
};
/// Newton iteration (F.30) X_{n+1} = X_n − I + e^{−X_n}Φ from X_0 = Φ − I; stops when
/// ‖X_{n+1} − X_n‖ ≤ tol·‖X_n‖. Throws Numerical if it does not converge in maxIter steps.
LogmNewtonResult logmNewton(const Mat& Phi, double tol = 1e-14, int maxIter = 100);

/// ZOH discretisation (F.23)–(F.24).
struct Discretization {
  Mat Phi;    ///< e^{Aτ} (F.24a)
  Mat Gamma;  ///< ∫_0^τ e^{Aϑ}dϑ B (F.24b, corrected integrand)
};
/// Φ and Γ from exp([A B; 0 0]τ) = [Φ Γ; 0 I], valid for singular A (F.24 [spec]).
Discretization c2d(const Mat& A, const Mat& B, double tau);
/// Discretises a continuous model; C and D are unchanged (F.24c). Result has Ts = τ.
StateSpace c2d(const StateSpace& sys, double tau);

struct ContinuousPair {
  Mat A, B;
};
/// Inverse of c2d (F.25) by the augmented logarithm (1/τ) ln [Φ Γ; 0 I] = [A B; 0 0].
ContinuousPair d2c(const Mat& Phi, const Mat& Gamma, double tau);
/// Continuous model from a sampled one (uses sys.Ts).
StateSpace d2c(const StateSpace& sys);

}  // namespace trajkit::control

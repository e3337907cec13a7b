#pragma once
// Realising a state feedback u = −Kx by output feedback (spec/50 D.5, Medanic): projective
// control (static), a dynamic compensator, and PI / PID controllers obtained by projective
// control of the integrator-augmented plant. Sign convention of D.5: u = −Kx (library form).
#include "trajkit/control/linalg.hpp"

namespace trajkit::control {

/// Real eigenbasis (D.69)–(D.70) of F for the selected eigenvalues (conjugate-closed):
/// F X = X Λ with 2×2 blocks [α β; −β α] for pairs α ± jβ (columns u, v of x = u ± jv).
struct RealEigenBasis {
  Mat X;
  Mat Lambda;
};
RealEigenBasis eigRealBasis(const Mat& F, const CVec& selection, double tol = 1e-8);

/// Projective control (D.71)–(D.78): u = −Ky y with Ky = K X_m (C X_m)^{-1}.
struct ProjectiveResult {
  Mat Ky;        ///< static output gain
  Mat Acl;       ///< Ã = A − B Ky C (D.72)
  CVec residual; ///< eig(Ã) without the kept eigenvalues: the residual spectrum (D.78)
  RealEigenBasis kept;
  bool standardOutput = false;  ///< C = [I_m 0]: then N and Ar below are filled
  Mat N;         ///< (D.76) V U^{-1}
  Mat Ar;        ///< (D.77) A_22 − N A_12
};
/// `keep`: m eigenvalues of A − BK (conjugate-closed) to preserve. Any C with C X_m invertible.
ProjectiveResult projectiveControl(const Mat& A, const Mat& B, const Mat& C, const Mat& K,
                                   const CVec& keep);

/// The fictitious system (A_r, B_0, A_12) of (D.96)–(D.102) on which P_0 is designed.
struct FictitiousSystem {
  Mat Ar, B0, A12, N;
  RealEigenBasis p, m;  ///< eigenbases for Λ_p and Λ_m
};
/// Needs C = [I_m 0] (D.66).
FictitiousSystem projectiveFictitious(const Mat& A, const Mat& B, const Mat& C, const Mat& K,
                                      const CVec& lambdaP, const CVec& lambdaM);

/// Dynamic compensator (D.79)–(D.110): ż = Hz + Dy, u = −Kz z − Ky y.
struct DynamicCompensator {
  Mat H, D, Kz, Ky;
  Mat Np, Nm;      ///< (D.100)–(D.101)
  Mat Lbold;       ///< 𝐋 of (D.103)
  Mat Ar1;         ///< A_r + B_0 P_0 A_12 (D.102)
  Mat Acl;         ///< closed loop in [z; x] (dimension p + n)
  CVec achieved;   ///< eig(Acl) = Λ_p ∪ Λ_m ∪ eig(A_r1)
  FictitiousSystem fictitious;
};
/// `P0` (p × m) is the gain of the fictitious loop û = P_0 ŷ (positive sign, D.102);
/// `Wp` (p × p, invertible; empty = identity) the free basis choice (D.108).
DynamicCompensator dynamicProjectiveCompensator(const Mat& A, const Mat& B, const Mat& C,
                                                const Mat& K, const CVec& lambdaP,
                                                const CVec& lambdaM, const Mat& P0,
                                                const Mat& Wp = Mat());

/// PI by projective control (D.111)–(D.114): u = −A_P y − A_I ∫y. K1 = [K_z K_y K_{n−m}] is
/// a state feedback for the augmented plant x_1 = [z; x]; `keep` are 2m of its eigenvalues.
struct PIResult {
  Mat AP, AI;
  Mat Acl;        ///< augmented closed loop
  CVec residual;  ///< residual spectrum
};
PIResult piProjective(const Mat& A, const Mat& B, const Mat& C, const Mat& K1, const CVec& keep);

/// PID by projective control (D.115)–(D.121): u = −A_P y − A_I ∫y − A_D ẏ, keeping 3m
/// eigenvalues of the augmented closed loop (needs n + m ≥ 3m).
struct PIDResult {
  Mat AP, AI, AD;
  Mat Khat;       ///< K̂_1 of (D.120)
  Mat Acl;        ///< augmented closed loop A_1 − B_1 K̂_1 C_1
  CVec residual;
};
PIDResult pidProjective(const Mat& A, const Mat& B, const Mat& C, const Mat& K1, const CVec& keep);

}  // namespace trajkit::control

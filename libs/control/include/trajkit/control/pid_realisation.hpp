#pragma once
// Realising a state feedback u = −Kx by output feedback (spec/50 D.5, Medanic): projective
// control (static), a dynamic compensator, and PI / PID controllers obtained by projective
// control of the integrator-augmented plant, and the generalised PID (D.122). Sign convention
// of D.5: u = −Kx (library form); the fictitious loop of (D.102) is û = P_0 ŷ (positive).
#include <string>
#include <vector>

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

/// P_0 for the fictitious loop û = P_0 ŷ of (D.102) by Seraji's static output-feedback pole
/// placement (D.6 with K = −P_0) on (A_r, B_0, A_12). B_0 and A_12 are first compressed to
/// full rank through their SVDs (B_0 = L Q_bᵀ, A_12 = Q_c R), because D.6 needs rank B = r and
/// rank C = m; then rank B_0 + rank A_12 − 1 poles can be placed (capped at dim A_r by using
/// fewer output directions), the others land where they land.
struct P0Design {
  Mat P0;            ///< p × (outputs), A_r1 = A_r + B_0 P_0 A_12
  int rankB0 = 0;    ///< numerical rank of B_0 (σ > rankTol·max(1, σ_max))
  int rankA12 = 0;   ///< numerical rank of A_12
  int outputDirections = 0;  ///< rank A_12 directions used (fewer when the cap applies)
  int placed = 0;    ///< poles placed: rankB0 + outputDirections − 1
  CVec level1, level2;  ///< the targets placed by Seraji level 1 (rankB0 − 1) and level 2
  CVec achieved;     ///< eig(A_r1), contains level1 ∪ level2
};
/// `targets`: conjugate-closed list; its leading items (a conjugate pair counts as one item)
/// fill level 1 and then level 2, an item that fits neither is skipped. `k1`: the free vector
/// of Seraji level 1 in the coordinates of the used row space of A_12 (outputDirections
/// entries; empty = all ones); `fix`: the coordinate of q_1 and q_2 fixed to 1 (< rankB0).
/// Throws BadInput for too few targets or bad k1/fix, Numerical when B_0 or A_12 is zero,
/// Seraji's linear systems are singular, or the placed poles are not reproduced to 1e-6.
P0Design placeP0Seraji(const FictitiousSystem& f, const CVec& targets, const Vec& k1 = Vec(),
                       int fix = 0, double rankTol = 1e-9);

/// Generalised PID (D.122): u = −A_P y − A_I ∫y − A_z z_1, ż_1 = H z_1 + D y_1, y_1 = [∫y; y].
/// It is the dynamic compensator (D.79)–(D.110) of the PI-augmented plant (D.111)
/// x_1 = [z; x], A_1 = [0 C; 0 A], B_1 = [0; B], C_1 = [I_2m 0] (C = [I_m 0] required).
struct GeneralisedPIDResult {
  Mat AP, AI, Az;  ///< r × m, r × m, r × p
  Mat H;           ///< p × p
  Mat Dz, Dy;      ///< D = [D_z D_y]: ż_1 = H z_1 + D_z ∫y + D_y y (p × m each)
  Mat Acl;         ///< closed loop in [z_1; z; x] (dimension p + m + n)
  CVec achieved;   ///< eig(Acl) = Λ_p ∪ Λ_m ∪ eig(A_r1)
  CVec residual;   ///< eig(A_r1), the n − m residual eigenvalues (D.102)
  DynamicCompensator compensator;  ///< the underlying design on the augmented plant
};

/// The fictitious system (A_r, B_0, A_12) of the PI-augmented plant, on which P_0 is designed
/// (its bases fix the coordinates of P_0). `K1` is r × (m + n) for u = −K_1 x_1; Λ_p (p, with
/// 1 ≤ p ≤ n − m) and Λ_m (2m) are disjoint, conjugate-closed sets of eigenvalues of
/// A_1 − B_1 K_1 (a conjugate pair must not be split between them).
FictitiousSystem generalisedPidFictitious(const Mat& A, const Mat& B, const Mat& C, const Mat& K1,
                                          const CVec& lambdaP, const CVec& lambdaM);

/// Generalised PID for a given P_0 (p × 2m, in the bases of generalisedPidFictitious) and W_p
/// (p × p invertible; empty = identity).
GeneralisedPIDResult generalisedPid(const Mat& A, const Mat& B, const Mat& C, const Mat& K1,
                                    const CVec& lambdaP, const CVec& lambdaM, const Mat& P0,
                                    const Mat& Wp = Mat());

/// Automatic design (D.122): p = dim z_1 = 1, 2, ... until the residual spectrum eig(A_r1) is
/// acceptable, with P_0 from placeP0Seraji.
struct GeneralisedPIDOptions {
  int maxOrder = 0;  ///< largest p tried; 0: n − m (the most Λ_p can hold)
  /// Accept when every residual eigenvalue has Re λ < 0 and Re λ ≤ residualRealPartBound.
  double residualRealPartBound = 0.0;
  /// Poles placed through P_0 (see placeP0Seraji). Empty: real poles −s(1.5 + 0.5k),
  /// k = 0, 1, ..., with s the largest |Re λ| over Λ_p ∪ Λ_m (1 if that is 0), i.e. faster
  /// than every kept eigenvalue (non-dominant residual).
  CVec residualTargets;
  double rankTol = 1e-9;  ///< rank of B_0 and A_12
};
struct GeneralisedPIDAttempt {
  int p = 0;
  int rankB0 = 0, rankA12 = 0, placed = 0;  ///< of the last P_0 tried (0 if none was formed)
  double maxResidualRealPart = 0.0;  ///< best max Re eig(A_r1) over the P_0 tried (+inf: none)
  std::string failure;               ///< empty when accepted
};
struct GeneralisedPIDDesign {
  GeneralisedPIDResult pid;
  CVec lambdaP;   ///< the Λ_p used
  P0Design p0;
  std::vector<GeneralisedPIDAttempt> attempts;  ///< one per p tried, the accepted one last
};
/// `lambdaM`: the 2m kept eigenvalues of A_1 − B_1K_1. `poolP`: ordered candidates for Λ_p
/// (Λ_p = its first p entries; a p that would split a conjugate pair is skipped); empty: the
/// other eigenvalues of A_1 − B_1K_1 by decreasing real part (dominant first). For each p the
/// Seraji free vector k_1 runs over all ones, the unit vectors and three fixed pseudo-random
/// vectors, and the fixed coordinate over 0..rank B_0 − 1; the first acceptable P_0 is used.
/// Throws BadInput for wrong sizes/sets, Numerical when no p ≤ maxOrder is acceptable.
GeneralisedPIDDesign designGeneralisedPid(const Mat& A, const Mat& B, const Mat& C,
                                          const Mat& K1, const CVec& lambdaM,
                                          const CVec& poolP = CVec(),
                                          const GeneralisedPIDOptions& options = {});

}  // namespace trajkit::control

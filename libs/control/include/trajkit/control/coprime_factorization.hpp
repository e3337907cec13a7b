#pragma once
// Minimal (coprime) right factorisation of a transfer matrix, spec/50 E.1: generalised
// Sylvester matrices (E.9) and the McMillan degree from their ranks (fact ii, with the
// book-gap fix ν = k* − 1), the GCRD by echelon forms (E.10), the right-coprimeness rank test
// (erratum: rank of [D; N](s0), not "no common eigenvalues"), Wolovich column reduction and
// the [spec] procedure W = R P^{-1}. Also the controllable realisation of R P^{-1} (structure
// theorem) that turns a partial-state feedback F(s) (E.2) into a constant state gain.
#include <vector>

#include "trajkit/control/polynomial_matrix.hpp"
#include "trajkit/control/state_space.hpp"
#include "trajkit/control/transfer.hpp"

namespace trajkit::control {

struct CoprimeOptions {
  /// Pivot threshold of the echelon forms and rank threshold of Γ_c: an entry (singular
  /// value) is zero when ≤ rankTol·max(1, scale of the matrix), as in §0.4.
  double rankTol = 1e-9;
  /// Largest relative remainder accepted in a polynomial division that must be exact, and
  /// the relative threshold below which polynomial coefficients are rounding residue.
  double divisionTol = 1e-8;
  /// Right-coprimeness: [D; N](s0) is rank deficient at a root s0 of det D when
  /// σ_min/σ_max ≤ coprimeTol. Roots of det D of multiplicity k are only accurate to about
  /// ε^{1/k}, so this is looser than rankTol.
  double coprimeTol = 1e-6;
};

/// (E.9) S_k: 2k block rows (p rows of N over m rows of D, pair j shifted j block columns to
/// the right) and L + k block columns of width m, L = max(∂N, ∂D); block column c holds the
/// coefficients of s^{L+k−1−c} (highest power first). D is m × m, N is p × m, k ≥ 1.
Mat sylvesterMatrix(const PolyMatrix& D, const PolyMatrix& N, int k);

/// Ranks r_i = rank S_i (rankTol) for i = 1, 2, ... until α_i = r_i − r_{i−1} = m (E.9c,d),
/// and the McMillan degree of N D^{-1} by fact (ii): n = r_ν − mν with ν = k* − 1, where k*
/// is the first index with α_{k*} = m (book-gap). Independent of the echelon algorithm.
struct SylvesterRanks {
  std::vector<int> ranks;  ///< r_1..r_{k*}
  std::vector<int> alpha;  ///< α_0 = m + p, α_1..α_{k*} (non-increasing, fact i)
  int stopIndex = 0;       ///< k*
  int nu = 0;              ///< ν = k* − 1
  int mcmillanDegree = 0;  ///< n = r_ν − mν (r_0 = 0)
};
SylvesterRanks sylvesterRanks(const PolyMatrix& D, const PolyMatrix& N,
                              const CoprimeOptions& opt = {});

/// Algorithm gcrd_sylvester (E.9)–(E.10): the GCRD G of D (m × m, nonsingular) and N (p × m)
/// from the reduced row-echelon forms of the growing Sylvester matrices, with the coprime
/// quotients D̄ = D G^{-1}, N̄ = N G^{-1} (verified exact: Numerical error otherwise).
struct GcrdResult {
  PolyMatrix G;            ///< (E.10) G_R = G_0 s^L + ... (rows: the m rows of 𝓔_{k*})
  PolyMatrix Dbar, Nbar;   ///< D = D̄ G, N = N̄ G; D̄, N̄ right coprime
  std::vector<int> ranks;  ///< r_1..r_{k*} = rank 𝓕 after each step
  std::vector<int> alpha;  ///< α_0 = m + p, α_1..α_{k*}
  int stopIndex = 0;       ///< k*: first k with α_k = m
  int nu = 0;              ///< ν = k* − 1 (book-gap)
  int mcmillanDegree = 0;  ///< n = r_ν − mν = ∂det D − ∂det G
};
/// Throws BadInput for wrong sizes or a singular D.
GcrdResult gcrdSylvester(const PolyMatrix& D, const PolyMatrix& N, const CoprimeOptions& opt = {});

/// Rank test of right coprimeness (E.1 erratum): D, N are right coprime iff [D(s0); N(s0)]
/// has full column rank m at every root s0 of det D (elsewhere D(s0) alone has rank m).
struct CoprimenessTest {
  bool coprime = true;
  CVec detRoots;                 ///< roots of det D
  std::vector<double> sigmaRatio;  ///< σ_min/σ_max of [D; N](s0) per root
  CVec commonRoots;              ///< the roots where the rank drops
};
CoprimenessTest rightCoprimeness(const PolyMatrix& D, const PolyMatrix& N,
                                 const CoprimeOptions& opt = {});
inline bool isRightCoprime(const PolyMatrix& D, const PolyMatrix& N,
                           const CoprimeOptions& opt = {}) {
  return rightCoprimeness(D, N, opt).coprime;
}

/// Wolovich column reduction: P ← P U, R ← R U with U unimodular (products of elementary
/// column operations) until Γ_c[P] (E.2) has full rank. Each step takes a null vector a of
/// Γ_c[P], the column j* of largest degree d_{j*} among those with a_j ≠ 0, and adds
/// (a_j/a_{j*}) s^{d_{j*}−d_j}·col_j to col_{j*}, which lowers ∂c_{j*}. Throws BadInput for a
/// non-square P, a zero column of P, or R with a different number of columns.
struct ColumnReduction {
  PolyMatrix P, R, U;
  int steps = 0;
};
ColumnReduction columnReduce(const PolyMatrix& P, const PolyMatrix& R,
                             const CoprimeOptions& opt = {});

/// [spec] procedure minimal_right_factorization(W) (E.1): P_0 = diag(lcd of column j),
/// R_0 = W P_0, G = GCRD(P_0, R_0), P = P_0 G^{-1}, R = R_0 G^{-1}, then column reduction.
/// Result: W = R P^{-1}, R and P right coprime, P column-proper, ∂det P = Σ ∂c_j P = the
/// McMillan degree (checked against fact (ii) of the Sylvester ranks; Numerical otherwise).
struct RightFactorization {
  PolyMatrix R, P;       ///< W = R P^{-1}
  PolyMatrix P0, R0;     ///< step 1
  GcrdResult gcrd;       ///< step 2 (G, ranks, ν)
  PolyMatrix U;          ///< step 4: P = P_0 G^{-1} U
  int mcmillanDegree = 0;
};
/// Throws BadInput for an empty W or a zero denominator.
RightFactorization minimalRightFactorization(const TransferMatrix& W,
                                             const CoprimeOptions& opt = {});

/// Structure theorem: controllable realisation of W = R P^{-1} with P column-proper
/// (d_j = ∂c_j P) and ∂c_j R < d_j. The state is x = S(s)ξ, ξ = P^{-1}u the partial state,
/// S(s) = blockdiag((1, s, ..., s^{d_j−1})^T); P = Γ_c diag(s^{d_j}) + P_l S,
/// R = R_l S give A = A_0 − B_0 Γ_c^{-1} P_l, B = B_0 Γ_c^{-1}, C = R_l.
StateSpace controllableRealization(const PolyMatrix& R, const PolyMatrix& P,
                                   const CoprimeOptions& opt = {});
/// F(s) = F_l S(s) for ∂c_j F < d_j (E.14): the partial-state feedback u = F(s)ξ + Gv (E.2)
/// is the state feedback u = F_l x + Gv (book sign, closed loop A + B F_l) of the
/// realisation above. Throws BadInput if some ∂c_j F ≥ d_j.
Mat partialStateGain(const PolyMatrix& F, const std::vector<int>& d);

}  // namespace trajkit::control

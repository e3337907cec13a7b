#pragma once
// Luenberger controllable and observable canonical forms (spec/50 D.1), with the corrected
// row order of T (D.11 erratum) and the completion vectors g_{σ_r+1..n} (D.1 step 2 erratum).
#include <vector>

#include "trajkit/control/linalg.hpp"

namespace trajkit::control {

/// x̃ = T x, Ã = T A T^{-1}, B̃ = T B (D.12). Row order of T (D.11): q_i^T A^{d_i−1}
/// (i = 1..r), then q_i^T, ..., q_i^T A^{d_i−2} for each i, then g_{σ_r+1}^T..g_n^T.
struct LuenbergerForm {
  Mat T, Tinv;
  Mat At, Bt;           ///< Ã, B̃; rows 1..r of B̃ are B_LUE (unit upper triangular)
  Mat P;                ///< (D.8) raw chain vectors followed by the completion vectors g
  std::vector<int> d;   ///< controllability indices d_1..d_r (D.1.2)
  int sigma = 0;        ///< σ_r = Σ d_j = rank 𝓛
  std::vector<int> perm;  ///< (D.32) permutation p (0-based: p[j] is the T-row of chain slot j)
  /// Uncontrollable part A_c̄ (last n−σ_r rows and columns of Ã).
  Mat uncontrollableBlock() const;
};

/// (D.1.3). Throws BadInput when some input column is dependent on the earlier ones
/// (some d_j = 0, i.e. rank B < r): B_LUE would be singular (D.1.2 book-gap).
LuenbergerForm luenbergerControllable(const Mat& A, const Mat& B, double tol = kDefaultTol);

/// Row index ρ(i,k) (0-based i, k) of q_i^T A^k in T, k = 0..d_i−2 (D.1.4).
int luenbergerRowIndex(const std::vector<int>& d, int i, int k);
/// (D.32) permutation for indices d (0-based result).
std::vector<int> luenbergerPermutation(const std::vector<int>& d);

/// Luenberger observable form (D.20): D.1.3 applied to (A^T, C^T) gives T_LUE; then
/// x_o = T_LUE^{-T} x, Ã = T_LUE^{-T} A T_LUE^T, B̃ = T_LUE^{-T} B, C̃ = C T_LUE^T.
struct LuenbergerObservableForm {
  Mat Tlue;           ///< the dual form's T
  Mat At, Bt, Ct;     ///< Ã, B̃, C̃ = [C_1 0] (C_1 unit lower triangular when observable)
  std::vector<int> d; ///< observability indices d_1..d_m
  int sigma = 0;      ///< rank of the observability matrix
  /// x_o = toObservable · x  (= T_LUE^{-T})
  Mat toObservable() const;
  /// x = fromObservable · x_o (= T_LUE^T)
  Mat fromObservable() const { return Tlue.transpose(); }
};
/// B may be empty (0 columns) when only (A, C) matter.
LuenbergerObservableForm luenbergerObservable(const Mat& A, const Mat& B, const Mat& C,
                                              double tol = kDefaultTol);

}  // namespace trajkit::control

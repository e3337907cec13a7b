#pragma once
// Decoupling in the frequency domain, spec/50 E.3 (p ≤ m): the series (cascade) compensator
// (E.21)–(E.23) and decoupling by partial-state feedback (E.24)–(E.34), with the corrected
// (E.22b,c,f), (E.26) and (E.32). Letters as in E: W is p × m, u ∈ R^m, y ∈ R^p.
// Wolovich's three-level method (E.35)–(E.38) is not implemented.
#include <vector>

#include "trajkit/control/coprime_factorization.hpp"

namespace trajkit::control {

/// (E.22c) R̃ = R̃_diag R̂, R̃_diag = diag(monic GCD of row i of R̃) (corrected: rows of R̃).
/// Throws BadInput for a zero row of R̃.
struct RowGcdSplit {
  PolyMatrix Rdiag, Rhat;
};
RowGcdSplit splitRowGcd(const PolyMatrix& Rt, const CoprimeOptions& opt = {});

/// (E.21) G̃ (m × p): row j_i equals e_i^T, the other rows are zero.
Mat columnSelector(int m, const std::vector<int>& columns);

struct SeriesDecouplerOptions {
  /// j_1..j_p (0-based) of (E.21); empty: the first p columns of W that are independent at a
  /// generic point (greedy, left to right).
  std::vector<int> columns;
  /// R_d (p entries); empty: R_d = R̃_diag (E.22e).
  std::vector<Polynomial> Rd;
  CoprimeOptions coprime;
};

struct SeriesDecoupler {
  std::vector<int> columns;     ///< j_1..j_p
  Mat Gtilde;                   ///< (E.21)
  RightFactorization factorization;  ///< (E.22a) W G̃ = R̃ P̃^{-1}
  PolyMatrix Rdiag, Rhat;       ///< (E.22c)
  std::vector<Polynomial> Rd, Pd;
  TransferMatrix Wc;            ///< (E.22d) W_c = P̃ R̂^{-1} R̃_diag^{-1} R_d P_d^{-1}, p × p
  TransferMatrix precompensator;  ///< G̃ W_c (m × p): W G̃ W_c = R_d P_d^{-1} (E.22b,f)
  bool proper = true;           ///< every entry of W_c has ∂num ≤ ∂den
  /// (E.23) warning data: exact cancellation of det R̂ cannot be relied on, so its roots in
  /// the closed right half plane destabilise the loop even for a stable plant.
  Polynomial detRhat;
  CVec decouplingZeros;         ///< roots of det R̂
  CVec unstableZeros;           ///< those with Re ≥ 0
};
/// (E.21)–(E.23). Pd: the p diagonal entries of P_d (non-zero). Throws BadInput for p > m,
/// rank W < p, a selected column that is zero or out of range, dependent selected columns, a
/// wrong number of P_d or R_d entries.
SeriesDecoupler seriesDecoupler(const TransferMatrix& W, const std::vector<Polynomial>& Pd,
                                const SeriesDecouplerOptions& opt = {});

struct FDDecouplingOptions {
  CoprimeOptions coprime;
  /// Largest accepted relative residual of the (E.32) check at the sample points.
  double residualTol = 1e-7;
};

/// Decoupling by partial-state feedback u = F̃(s) x̃ + G v of W̃ = R̃ P̃^{-1} (E.26)–(E.34).
struct StateFeedbackDecouplingFD {
  PolyMatrix Ft;                 ///< (E.34) F̃ = P̃ − G P̃_d R̂, ∂c_j F̃ < ∂c_j P̃ (E.14)
  Mat G;                         ///< (E.33) G = B̃*^{-1} [P̃_d]_h^{-1}
  PolyMatrix Rdiag, Rhat, Pd;    ///< (E.26), (E.27a)
  Mat Bstar;                     ///< (E.29) B̃*, from Γ_c[P̃_d R̂] = [P̃_d]_h B̃* Γ_c[P̃] (E.33)
  std::vector<int> f;            ///< row relative degrees of W̃ (E.24)
  Polynomial detRhat;
  CVec decouplingZeros;          ///< roots of det R̂: closed-loop modes that become unobservable
  CVec unstableDecouplingZeros;  ///< those with Re ≥ 0 (case (ii): not applicable as is)
  CVec closedLoopPoles;          ///< roots of det(P̃ − F̃) = roots of det P̃_d ∪ det R̂ (·det G)
  double closedLoopResidual = 0; ///< max relative deviation in (E.32) at the sample points
};
/// Rt, Pt: p × p, W̃ = R̃ P̃^{-1} minimal with P̃ column-proper. Pd: p polynomials with
/// ∂P_{d_i} = f_i + ∂R̃_diag,ii (E.27b). Throws BadInput for non-square or mismatched sizes,
/// P̃ not column-proper, wrong ∂P_{d_i}, rank B̃* < p; Numerical if (E.30), (E.14) or the
/// (E.32) check fails numerically.
StateFeedbackDecouplingFD stateFeedbackDecoupleFD(const PolyMatrix& Rt, const PolyMatrix& Pt,
                                                  const std::vector<Polynomial>& Pd,
                                                  const FDDecouplingOptions& opt = {});

/// From a transfer matrix: B*[W] (E.24), G̃ selecting p independent columns of B* (E.25),
/// W G̃ = R̃ P̃^{-1} (E.26, minimalRightFactorization), then stateFeedbackDecoupleFD. The
/// overall law is u = G̃ (F̃(s) x̃ + G v). Throws BadInput for p > m and, when rank B* < p,
/// with "rank B* = r < p = ...: W cannot be decoupled by state feedback (E.25)".
struct FrequencyDecoupling {
  Mat BstarW;                    ///< B*[W] (p × m)
  std::vector<int> columns;      ///< selected inputs j_1..j_p
  Mat Gtilde;                    ///< (E.25)
  RightFactorization factorization;  ///< of W G̃
  StateFeedbackDecouplingFD design;
};
FrequencyDecoupling decoupleByStateFeedbackFD(const TransferMatrix& W,
                                              const std::vector<Polynomial>& Pd,
                                              const FDDecouplingOptions& opt = {});

}  // namespace trajkit::control

#pragma once
// Frequency-domain design with polynomial matrices (spec/50 E.2, Wolovich): the eliminant
// matrix (E.15) and the observer/compensator Q^{-1}{K u + H y} realising a partial-state
// feedback F(s) (E.11)–(E.18), with the corrected start index, row count and (E.17b) index.
#include <vector>

#include "trajkit/control/polynomial.hpp"
#include "trajkit/control/polynomial_matrix.hpp"
#include "trajkit/control/transfer.hpp"

namespace trajkit::control {

/// (E.15a) M_ek of size k(p+m) × (n+mk), column block j in ascending powers 0..d_j+k−1 with
/// d_j = max(∂c_j R, ∂c_j P) (E.15c).
Mat eliminantMatrix(const PolyMatrix& R, const PolyMatrix& P, int k);

struct WolovichCompensator {
  PolyMatrix Q, H, K;       ///< u = Q^{-1}{K u + H y} + G v (E.11)
  int nu = 0;               ///< observability index ν
  std::vector<int> deletedRows;  ///< rows of M_eν removed as dependent (ν p − n of them)
  double identityResidual = 0.0; ///< max coefficient of QF − KP − HR (E.13)
};
/// E.2 algorithm. W = R P^{-1} minimal with P column-proper (p × m and m × m); F (m × m)
/// with ∂c_j F < ∂c_j P (E.14); qPoles: m(ν − 1) distinct stable poles of det Q.
WolovichCompensator wolovichCompensator(const PolyMatrix& R, const PolyMatrix& P,
                                        const PolyMatrix& F, const CVec& qPoles,
                                        double tol = kDefaultTol);

/// (E.24) B*[W] = lim_{s→∞} diag(s^{f_i}) W(s), f_i = relative degree of row i. For
/// W = C(sI − A)^{-1}B, f_i = d_i + 1 and B* is the Gilbert matrix (D.61c). Decoupling by
/// state feedback is possible iff rank B* = p. Throws BadInput for a zero row.
struct DecouplingMatrix {
  Mat Bstar;
  std::vector<int> f;
};
DecouplingMatrix decouplingMatrixBstar(const TransferMatrix& W);

}  // namespace trajkit::control

#pragma once
// Decoupling and compensation by state feedback, Gilbert's method (spec/50 D.4), including
// fixed decoupling modes. The book's law is u = K_book x + Lv (closed loop A + BK_book); the
// library gain is K = −K_book for u = −Kx + Lv (§0.3).
#include <vector>

#include "trajkit/control/linalg.hpp"
#include "trajkit/control/polynomial.hpp"

namespace trajkit::control {

/// Steps 1–3 of D.4: everything that does not depend on the chosen closed-loop poles.
struct GilbertStructure {
  std::vector<int> d;     ///< (D.61a) d_i = min{k : C_i A^k B ≠ 0}
  Mat Dg;                 ///< Gilbert matrix D (D.61c), m × m, nonsingular
  Mat Astar;              ///< A* (D.62e)
  Mat K1, L1;             ///< integrator decoupling (D.62f,g), book sign
  std::vector<int> p;     ///< p_1..p_m, p_{m+1} (last entry) block sizes (D.63)
  std::vector<int> rdim;  ///< r_i = p_i − d_i − 1
  Mat T, Tinv;            ///< (D.63g)
  Mat A2, B2;             ///< (D.63h) canonical decoupled form
  std::vector<Polynomial> alpha;  ///< α_i(s) = det(sI − Φ_i): the zeros of W_ii
  CVec fixedModes;        ///< roots of α_{m+1} (D.64f): cannot be moved
};

/// Steps 1–3. Throws BadInput if m ≠ r, if an output cannot be influenced, if the Gilbert
/// matrix is singular (not decouplable by state feedback), or if (A, B) is uncontrollable.
GilbertStructure gilbertStructure(const Mat& A, const Mat& B, const Mat& C,
                                  double tol = kDefaultTol);

struct GilbertResult {
  GilbertStructure s;
  Mat K;        ///< u = −Kx + Lv (library form)
  Mat K_book;   ///< u = K_book x + Lv (D.65a)
  Mat L;        ///< (D.65b)
  std::vector<Polynomial> psi;  ///< ψ_i (monic, degree p_i)
  Vec lambda;   ///< λ_i of (D.64a)
  CVec achieved;  ///< eig(A − BK) = ∪ roots ψ_i ∪ fixed modes
};

/// Steps 4–5 (D.64)–(D.65). `channelPoles[i]` are the p_i poles of ψ_i (conjugate-closed).
/// `lambda`: empty → unit static gain λ_i = ψ_i(0)/α_i(0) (needs α_i(0) ≠ 0), else given.
GilbertResult gilbertDecouple(const Mat& A, const Mat& B, const Mat& C,
                              const std::vector<CVec>& channelPoles, const Vec& lambda = Vec(),
                              double tol = kDefaultTol);

}  // namespace trajkit::control

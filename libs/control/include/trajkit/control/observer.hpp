#pragma once
// State observers (spec/50 D.3): full order by duality (D.49) and Luenberger's minimal-order
// observer through the observable canonical form (D.58)–(D.60). Observers use the library
// form ż = Fz + Gy + Hu with F = A − GC for the full-order case (§0.3).
#include <vector>

#include "trajkit/control/canonical.hpp"
#include "trajkit/control/polynomial.hpp"
#include "trajkit/control/pole_placement.hpp"

namespace trajkit::control {

/// Full-order observer (D.49a–d): F = A − GC, H = B, 𝒯_z = I.
struct FullOrderObserver {
  Mat G;           ///< output-injection gain (n × m)
  Mat F;           ///< A − GC
  CVec achieved;   ///< eig(F)
};
/// Places eig(A − GC) at `poles` by pole placement on the dual pair (A^T, C^T): G = K^T.
/// Uncontrollable dual ⇔ unobservable: the BadInput message names the unobservable modes.
FullOrderObserver fullOrderObserver(const Mat& A, const Mat& C, const CVec& poles,
                                    PlacementMethod method = PlacementMethod::Auto,
                                    double tol = kDefaultTol);

/// Minimal-order observer ż = Fz + Gy + Hu, x̂ = 𝒯̂ [y; z] (D.38)–(D.60), dim z = n − m.
struct ReducedObserver {
  Mat F, G, H;       ///< (D.59b–d)
  Mat L;             ///< 𝐋 of (D.60c), (n−m) × m, block diagonal over the chains
  Mat That;          ///< 𝒯̂ (n × n): x̂ = 𝒯̂ [y; z]   (D.59g)
  Mat Tz;            ///< 𝒯_z ((n−m) × n): z → 𝒯_z x   (D.48)
  std::vector<int> d;  ///< observability indices
  LuenbergerObservableForm form;
};

/// (D.58)–(D.60). `polys[i]` is the monic P_{d_i−1}(s) of degree d_i − 1 for output i
/// (degree 0, i.e. the constant 1, when d_i = 1). Needs (A, C) observable and rank C = m.
ReducedObserver reducedObserver(const Mat& A, const Mat& B, const Mat& C,
                                const std::vector<Polynomial>& polys, double tol = kDefaultTol);
/// Convenience: poles are dealt out to the chains in order (d_1 − 1 to chain 1, ...). Each
/// chain's share must be closed under conjugation. Total must be n − m.
ReducedObserver reducedObserverFromPoles(const Mat& A, const Mat& B, const Mat& C,
                                         const CVec& poles, double tol = kDefaultTol);
/// Observability indices d_i (chain lengths d_i − 1), to size the arguments above.
std::vector<int> reducedObserverChainLengths(const Mat& A, const Mat& C, double tol = kDefaultTol);

}  // namespace trajkit::control

#pragma once
// A cos α + B sin α = D, the scalar equation every analytic inverse-geometry solver reduces
// to (spec/10 §5.2, book Appendix A (A.1)–(A.6)).
#include <array>

namespace trajkit {

enum class TrigStatus {
  TwoRoots,    ///< D² < A² + B²: two solutions, δ = +1 and δ = −1
  DoubleRoot,  ///< D² = A² + B² (within tol): the two solutions coincide (tangency)
  NoSolution,  ///< D² > A² + B², or A = B = 0 ≠ D: unreachable
  AnyAngle,    ///< A = B = D = 0: every α is a solution
};

const char* toString(TrigStatus status);

struct TrigEquationOptions {
  /// Tangency band, relative to A² + B²: |A² + B² − D²| ≤ tol (A² + B²) counts as a double
  /// root, below −tol (A² + B²) as no solution. Default 1e-12: a few hundred roundings of
  /// the inputs; the equation residual of the snapped root is then ≤ 5e-13·√(A² + B²).
  double tangency_tol = 1e-12;
  /// A and B count as zero when √(A² + B²) ≤ zero_tol; then D must satisfy |D| ≤ zero_tol.
  /// Absolute, in the units of A, B, D. Default 1e-14.
  double zero_tol = 1e-14;
};

struct TrigRoot {
  double alpha = 0;  ///< in (−π, π]
  int delta = +1;    ///< δ ∈ {+1, −1}: A S_α − B C_α = δ √(A² + B² − D²)
};

struct TrigSolution {
  TrigStatus status = TrigStatus::NoSolution;
  int count = 0;                ///< number of valid entries in roots: 2, 1 or 0
  std::array<TrigRoot, 2> roots{};  ///< roots[0] has δ = +1, roots[1] δ = −1 (when count = 2)

  /// The root of branch δ; for a double root the single root serves both branches.
  /// nullptr when there is none (NoSolution, AnyAngle).
  const TrigRoot* branch(int delta) const {
    if (count == 2) return delta > 0 ? &roots[0] : &roots[1];
    if (count == 1) return &roots[0];
    return nullptr;
  }
};

/// All α ∈ (−π, π] with A cos α + B sin α = D:
/// α_δ = atan2(B, A) + δ atan2(√(A² + B² − D²), D)   — the atan2 form of (A.4)–(A.6).
TrigSolution solveTrigLinear(double A, double B, double D, const TrigEquationOptions& options = {});

}  // namespace trajkit

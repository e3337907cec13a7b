#pragma once
// The phase-plane coefficients of a TOPP problem (spec/70 §O4.1) and the discrete rows of
// every interval (§O4.4), shared by the reachability solver and the convex NLP.
#include <vector>

#include "trajkit/core/types.hpp"
#include "trajkit/optimize/topp_problem.hpp"

namespace trajkit::optimize {

/// Path data at the evaluation points: columns are points, rows joints. The torque
/// coefficients m = ID(q, 0, q′) − g, c = ID(q, q′, q″) − g, g = ID(q, 0, 0) (+ Coulomb
/// |G|·Tc(sign q′)) are filled only when the problem has torque limits (else empty).
struct PointCoefficients {
  std::vector<double> s;
  MatX q, dq, ddq, m, c, g;
  int size() const { return static_cast<int>(s.size()); }
};

struct PathCoefficients {
  PointCoefficients grid;  ///< at s_0 … s_N (derivatives of the piece that starts there)
  /// At the gridpoints that are corners (b = 0): the derivatives of the piece that ends there,
  /// used by the rows of the interval before the corner. corner_k lists the gridpoint indices.
  std::vector<int> corner_k;
  PointCoefficients before_corner;
  PointCoefficients mid;   ///< at s_{k+½} (midpoint scheme only)
  VecX b_max;              ///< b̄_k = min_i (q̇max_i/|q′_i(s_k)|)² (≤ 1e12; 0 at corners) (§O4.2)
};

/// Evaluates the path (and, with torque limits, three inverse-dynamics calls per point) at the
/// points the scheme needs. The problem must be valid (validate()).
PathCoefficients computePathCoefficients(const ToppProblem& problem);

/// What a row limits.
enum class RowKind { Acceleration, Torque };
struct RowTag {
  RowKind kind = RowKind::Acceleration;
  int joint = 0;     ///< 0-based
  double s = 0;      ///< where the row is evaluated
};

/// The rows of every interval k on (b_k, b_{k+1}): lo ≤ α b_k + β b_{k+1} ≤ hi (§O4.4), stored
/// flat; interval k owns rows offset[k] … offset[k+1]−1. Rows with α = β = 0 are dropped after
/// checking lo ≤ 0 ≤ hi; one-sided rows keep ±∞ on the other side.
struct StageRows {
  std::vector<int> offset;  ///< N + 1 entries
  std::vector<double> alpha, beta, lo, hi;
  std::vector<RowTag> tag;
  int intervals() const { return static_cast<int>(offset.size()) - 1; }
};

/// The scheme's rows. Throws BadInput when a row without (a, b) terms excludes 0 (e.g. the
/// static gravity torque of a joint beyond its limit at some s), naming the joint and s.
StageRows buildStageRows(const PathCoefficients& coefficients, const ToppProblem& problem);

}  // namespace trajkit::optimize

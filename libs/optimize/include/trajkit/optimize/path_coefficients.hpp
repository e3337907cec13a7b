#pragma once
// The phase-plane coefficients of a TOPP problem (spec/70 §O4.1) and the discrete rows of
// every interval (§O4.4), shared by the reachability solver and the convex NLP.
#include <utility>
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

/// A row of interval k on (u, x) = (a_k, b_k), b_{k+1} = x + 2Δ_k u: lo ≤ au·u + ax·x ≤ hi.
/// For q̈ (and τ alike, with m, c for q′, q″) (§O4.4): at s_k (a_k, b_k) gives (q′_k, q″_k),
/// at s_{k+1} (a_k, b_{k+1}) gives (q′_{k+1} + 2Δq″_{k+1}, q″_{k+1}), at s_{k+½} with
/// b_{k+½} = x + Δu gives (q′ + Δq″, q″).
struct UxRow {
  double au = 0, ax = 0, lo = 0, hi = 0;
};

/// The rows of each interval, generated on demand from the coefficients: the reachability
/// passes stream them stage by stage (nothing stored for the whole grid), buildStageRows
/// stores them. Rows with au = ax = 0 are dropped after checking lo ≤ 0 ≤ hi; one-sided rows
/// keep ±∞ on the other side. Holds references to both arguments.
class StageRowGenerator {
 public:
  StageRowGenerator(const PathCoefficients& coefficients, const ToppProblem& problem);
  int intervals() const { return N_; }
  /// An upper bound on the rows of one interval: the capacity rows() needs.
  int maxRows() const { return max_; }
  /// The rows of interval k into out[0 … count) and, unless null, what each limits into
  /// tags; returns count. Throws BadInput when a row without (a, b) terms excludes 0 (e.g. the
  /// static gravity torque of a joint beyond its limit at some s), naming the joint and s.
  int rows(int k, UxRow* out, RowTag* tags = nullptr) const;

 private:
  /// Where a point's rows are evaluated relative to interval k (the cases of §O4.4).
  enum class At { Start, End, Mid };
  template <bool torque>  ///< τ rows (m, c, g) or q̈ rows (q′, q″)
  int family(const PointCoefficients& at, int j, double d, At where, UxRow* out, RowTag* tags) const;
  int point(const PointCoefficients& at, int j, double d, At where, UxRow* out, RowTag* tags) const;
  /// The coefficients of gridpoint k + 1 as seen from interval k: before_corner at a corner.
  std::pair<const PointCoefficients*, int> endPoint(int k) const;

  const PathCoefficients& pc_;
  const ToppProblem& p_;
  int n_ = 0, N_ = 0, max_ = 0;
  ToppScheme scheme_;
  bool acc_ = false, trq_ = false;
  VecX accLo_, accHi_, trqLo_, trqHi_;  ///< per-joint bounds (±∞ where none)
  std::vector<int> accJoints_, trqJoints_;  ///< the joints with a finite bound on at least one side
  std::vector<double> accScale_;               ///< max(1, |finite bounds|) per joint
};

/// The rows of every interval k on (b_k, b_{k+1}): lo ≤ α b_k + β b_{k+1} ≤ hi (§O4.4), stored
/// flat; interval k owns rows offset[k] … offset[k+1]−1: StageRowGenerator's rows with
/// β = au/(2Δ_k), α = ax − β.
struct StageRows {
  std::vector<int> offset;  ///< N + 1 entries
  std::vector<double> alpha, beta, lo, hi;
  std::vector<RowTag> tag;
  int intervals() const { return static_cast<int>(offset.size()) - 1; }
};

/// With torque limits: BadInput (naming the joint, s and the torque) unless the robot can hold
/// the path at rest at every gridpoint, g(s_k) within the limits (§O10 T-P9).
void checkStaticTorques(const PathCoefficients& coefficients, const ToppProblem& problem);

/// The scheme's rows of every interval, after checkStaticTorques(). Throws BadInput as
/// StageRowGenerator::rows().
StageRows buildStageRows(const PathCoefficients& coefficients, const ToppProblem& problem);

}  // namespace trajkit::optimize

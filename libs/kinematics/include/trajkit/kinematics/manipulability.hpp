#pragma once
// Manipulability and singularity measures of a Jacobian (spec/10 §7.2: singular configurations
// are those with dim Range(J) < 6, or < m for chains with fewer than 6 joints).
// All measures come from the singular values σ_1 ≥ … ≥ σ_r of J, r = min(rows, cols).
// Linear rows are in m/s and angular rows in rad/s, so the values depend on the length unit;
// compare them for one robot, not across robots of very different size.
#include "trajkit/core/types.hpp"

namespace trajkit {

struct ManipulabilityMeasures {
  VecX singular_values;            ///< σ_1 ≥ … ≥ σ_r, r = min(rows, cols)
  double yoshikawa = 0;            ///< sqrt(det(J Jᵀ)); 0 when J has fewer columns than rows
  double volume = 0;               ///< σ_1⋯σ_r (= yoshikawa when cols ≥ rows; sqrt(det(JᵀJ)) otherwise)
  double sigma_min = 0;            ///< σ_r
  double sigma_max = 0;            ///< σ_1
  double condition_number = 0;     ///< σ_1 / σ_r; +∞ when σ_r = 0
  int rank = 0;                    ///< number of σ_i > tolerance · max(σ_1, 1)
  bool singular = false;           ///< rank < r
};

/// Default relative tolerance of the rank decision: σ_i counts when σ_i > tol · max(σ_1, 1).
constexpr double kDefaultRankTolerance = 1e-9;

ManipulabilityMeasures manipulability(const Eigen::Ref<const MatX>& J, double tolerance = kDefaultRankTolerance);

/// sqrt(det(J Jᵀ)) (Yoshikawa); 0 for fewer columns than rows.
double yoshikawaManipulability(const Eigen::Ref<const MatX>& J);
/// σ_max / σ_min over the r = min(rows, cols) singular values; +∞ at a singularity.
double conditionNumber(const Eigen::Ref<const MatX>& J);
double smallestSingularValue(const Eigen::Ref<const MatX>& J);
/// Numerical rank: number of σ_i > tolerance · max(σ_1, 1).
int jacobianRank(const Eigen::Ref<const MatX>& J, double tolerance = kDefaultRankTolerance);
/// rank(J) < min(rows, cols): the chain loses a direction of motion it otherwise has.
bool isSingular(const Eigen::Ref<const MatX>& J, double tolerance = kDefaultRankTolerance);

}  // namespace trajkit

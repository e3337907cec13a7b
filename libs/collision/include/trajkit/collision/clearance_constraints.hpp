#pragma once
// Signed-distance constraints for the collocation optimiser (spec/80 §S4.5): the
// optimize::ClearanceProvider of a CollisionWorld over a fixed list of active pairs, with
// witness-point gradients ∂d/∂q = n̂ᵀ(J_b(q, p_B) − J_a(q, p_A)), and the selection of the
// active pairs on an initial trajectory.
#include <vector>

#include "trajkit/collision/world.hpp"
#include "trajkit/optimize/clearance_provider.hpp"

namespace trajkit::collision {

/// GJK tolerance of optimisation queries (§S2.8): with FCL's default 1e-6 the capsule–box
/// witness gradient is off by 0.65 against central differences; with 1e-10 by 9.4e-6.
inline constexpr double kGradientDistanceTolerance = 1e-10;

/// J_ℓ(q, p)ᵀ-free form of §S4.5: the 3×n Jacobian of a point p (world frame, fixed on link ℓ)
/// at q. Columns j > ℓ are exactly zero; ℓ = −1 (an obstacle) or 0 (the base) gives zeros.
MatX pointJacobian(const Robot& robot, const VecX& q, int link, const Vec3& p);

/// ∂d/∂q of a pair (shapes a, b) from its signed distance at q (witness points and normal, §S4.5).
Eigen::RowVectorXd distanceGradient(const CollisionWorld& world, int shapeA, int shapeB, const VecX& q,
                                    const SignedDistance& sd);

class ClearanceConstraints final : public optimize::ClearanceProvider {
 public:
  /// `activePairs` index world.pairs(); `margin` is m of g = d − m (default 0.02 m).
  ClearanceConstraints(const CollisionWorld& world, std::vector<int> activePairs, double margin = 0.02);

  int numPairs() const override { return static_cast<int>(active_.size()); }
  /// d by the §S2.8 recipe with distance_tolerance 1e-10, gradient by witness points.
  void evaluate(const VecX& q, std::vector<optimize::ClearanceSample>& out) const override;
  /// Joints 0 .. max(link(a), link(b)) − 1.
  std::vector<int> jacobianColumns(int pair) const override;

  const std::vector<int>& activePairs() const { return active_; }
  double margin() const { return margin_; }
  /// The rows to put into CollocationProblem::clearance (this provider must outlive the solve).
  optimize::ClearanceRows rows() const { return {this, margin_}; }

 private:
  const CollisionWorld& world_;
  std::vector<int> active_;
  double margin_;
};

/// Indices of world.pairs() whose minimum distance over the knots is below activationDistance
/// (§S4.5 active set, steps 1–2), ascending.
std::vector<int> selectActivePairs(const CollisionWorld& world, const std::vector<VecX>& knots, double activationDistance);

/// Pairs (indices of world.pairs(), ascending) whose distance at q is below `distance`, pruned
/// by the bounding-sphere lower bound.
std::vector<int> pairsCloserThan(const CollisionWorld& world, const VecX& q, double distance);

}  // namespace trajkit::collision

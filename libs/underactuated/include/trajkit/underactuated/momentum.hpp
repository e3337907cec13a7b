#pragma once
// The nonholonomic momentum constraint of the space robot (spec/60 §1.5, §3): with the angular
// momentum p0 = L0 conserved, the base rotation along a joint path is
//   Δq0 = ∫ (L0 dt − M01 dq1 − M02 dq2) / M00,
// which for L0 = 0 depends on the path only (not its timing), and a closed loop in (q1, q2)
// generally leaves a net base rotation (holonomy): the constraint is not integrable.
#include <vector>

#include "trajkit/underactuated/space_robot.hpp"

namespace trajkit::underactuated {

/// Δq0 along the polyline (q1, q2) vertices with p0 = 0, by composite Gauss–Legendre
/// quadrature (`panels` panels of 10 nodes per edge); M depends on (q1, q2) only.
double baseRotationAlongPath(const PlanarFreeFloating2Link& model, const std::vector<Vec2>& vertices, int panels = 16);

/// Nodes and weights of the n-point Gauss–Legendre rule on [−1, 1] (Newton on P_n).
void gaussLegendre(int n, std::vector<double>& nodes, std::vector<double>& weights);

}  // namespace trajkit::underactuated

#pragma once
// The four verified PUMA cell scenes of spec/80 §S5.4 (coordinates in K_B, metres), with
// their start and goal configurations, for tests and benchmarks. Problem files state the same
// scenes in YAML (problems/collision/).
#include <optional>
#include <string>

#include "trajkit/collision/world.hpp"

namespace trajkit::collision {

struct ReferenceProblem {
  std::string name;
  Scene scene;
  VecX start, goal;
  std::optional<Frame> goalFrame;  ///< T_BE of the goal, when the scene defines one
};

/// q_ready = (−90, −60, 120, 0, 30, 0)°
VecX readyPose();
/// "shelf" (A), "pillars" (B), "narrow" (C), "bottle" (D, infeasible). BadInput otherwise.
ReferenceProblem referenceProblem(const std::string& name);

}  // namespace trajkit::collision

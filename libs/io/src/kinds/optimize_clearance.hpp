#pragma once
// Clearance constraints of optimize.trajectory (spec/80 §S4.5): the section `collision: {scene,
// geometry, margin (synonym min_distance), activation_distance, max_rounds}` (scene and geometry
// as plan.collision_free reads them), the solve through collision::optimizeWithClearance and its
// outputs (result.json `clearance`, clearance.csv, clearance.png).
#include <memory>
#include <optional>

#include "trajkit/collision/clearance_optimize.hpp"
#include "trajkit/io/problem.hpp"

namespace trajkit::io {

struct ClearanceSetup {
  collision::Scene scene;
  collision::AcmOptions acm;
  collision::WorldOptions world;
  collision::ClearanceOptimizeOptions options;
};

/// nullopt without `collision:`; inside it `scene:` is required. `robot` gains the
/// `collision.geometry:` overrides; it must have collision geometry.
std::optional<ClearanceSetup> readClearanceSetup(const Value& root, const ProblemContext& context, Robot& robot);

/// The world of a clearance setup (robot with geometry, scene, the ACM of §S2.5).
std::unique_ptr<collision::CollisionWorld> makeClearanceWorld(const Robot& robot, const ClearanceSetup& setup);

/// result.json `clearance` and the profile at the output samples (clearance.csv, clearance.png);
/// for validation_failed also `status`, `message` and out.fail() (no trajectory then).
void writeClearanceResult(const collision::CollisionWorld& world, const ClearanceSetup& setup,
                          const collision::ClearanceOptimizeResult& result, double sample_dt, Output& out);

}  // namespace trajkit::io

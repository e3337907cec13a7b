#pragma once
// The problem-file keys of a robot's collision geometry and a scene of obstacles (spec/80 §S6),
// shared by plan.collision_free and the clearance constraints of optimize.trajectory (§S4.5).
#include <nlohmann/json.hpp>

#include "trajkit/collision/acm.hpp"
#include "trajkit/collision/world.hpp"
#include "trajkit/io/problem.hpp"

namespace trajkit::io {

/// `geometry: {links, padding, self_collision}` (optional): overrides the robot's link shapes,
/// sets the planning padding and the self-collision (ACM) options.
void readCollisionGeometry(const Value& root, const ProblemContext& context, Robot& robot, collision::AcmOptions& acm,
                           collision::WorldOptions& world);

/// `scene: {obstacles: [...]}` (required): named shapes, distinct from the robot's shape names.
collision::Scene readScene(const Value& root, const ProblemContext& context, const Robot& robot);

/// The ACM options resolved without the sampling steps: BadInput at `geometry` (or `robot`)
/// for unknown shape names in self_collision.disable/enable, so `trajkit check` finds them.
void checkAcmNames(const Value& root, const Robot& robot, const collision::AcmOptions& acm);

/// "a|b" -> ["a", "b"] (null when there is no pair).
nlohmann::json pairJson(const std::string& pair);

}  // namespace trajkit::io

#pragma once
// Test-facing injection point of the planner (spec/80 §S10 P10): the planning pipeline of
// planCollisionFree with the OMPL planner made by a factory instead of by request.planner.
// Private to libs/collision (OMPL types stay out of the public headers); the collision tests
// reach it through their include path (tests/collision/CMakeLists.txt).
#include <functional>

#include <ompl/base/Planner.h>

#include "trajkit/collision/plan.hpp"

namespace trajkit::collision {

/// Makes the planner on the pipeline's SpaceInformation; request.params are then applied to it.
using PlannerFactory = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&)>;

/// planCollisionFree(world, request) with makePlanner's planner (request.planner still names
/// it in the result's bookkeeping: reproducible, the parameter errors).
PlanResult planCollisionFreeWith(const CollisionWorld& world, const PlanRequest& request, const PlannerFactory& makePlanner);

}  // namespace trajkit::collision

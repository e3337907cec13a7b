#pragma once
// Test-facing access to a CollisionWorld's FCL objects and broadphase callbacks (spec/80 §S10
// G9). Private to libs/collision: the collision tests reach it through their include path
// (tests/collision/CMakeLists.txt). No FCL types: objects are described by their shape indices.
#include <cstddef>
#include <string>
#include <vector>

#include "trajkit/collision/world.hpp"

namespace trajkit::collision {

/// One FCL CollisionObject of a world and the user_data it carries.
struct FclObjectTag {
  std::string set;               ///< "obstacle tree", "padded obstacle tree", "moving", "moving padded"
  int shape = -1;                ///< the shape index the object was built for
  const int* userData = nullptr; ///< its user_data: a pointer to that shape index
};

/// What the collision callback of inCollision's broadphase decided for one candidate pair.
struct CollisionCallbackOutcome {
  int shape = -1, obstacle = -1;  ///< the (moving shape, obstacle) it identified from the two objects
  bool hit = false;               ///< collide() of that pair
  bool stop = false;              ///< the callback's return value (stop the traversal)
};

/// What the distance callback of clearance()'s broadphase did with one candidate pair.
struct DistanceCallbackOutcome {
  int shape = -1, obstacle = -1;  ///< the (moving shape, obstacle) it identified
  Clearance clearance;            ///< the running minimum after the pair (from an empty one)
  double pruneDistance = 0;       ///< the distance it handed back to FCL
  bool stop = false;
};

struct WorldInternals {
  /// Every FCL object of the world: the static obstacle trees (unpadded, padded) and the calling
  /// thread's moving-shape query objects (created here if the thread has none yet).
  static std::vector<FclObjectTag> fclObjects(const CollisionWorld& world);
  /// The obstacles in the static trees (the others, halfspaces and meshes, are checked pairwise).
  static std::vector<int> treeObstacles(const CollisionWorld& world);
  /// The broadphase callbacks on moving shape `shape` and tree obstacle `obstacle` at q, FCL
  /// handing the objects as (shape, obstacle), or as (obstacle, shape) when `swapped`.
  static CollisionCallbackOutcome collisionCallback(const CollisionWorld& world, int shape, int obstacle, const VecX& q,
                                                    bool padded, bool swapped);
  static DistanceCallbackOutcome distanceCallback(const CollisionWorld& world, int shape, int obstacle, const VecX& q,
                                                  bool swapped);

 private:
  /// Index of `obstacle` among the tree's objects; std::invalid_argument unless `shape` moves.
  static std::size_t treeIndex(const CollisionWorld& world, int shape, int obstacle);
};

}  // namespace trajkit::collision

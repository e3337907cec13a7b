#pragma once
// A robot with link collision geometry in a static scene of named obstacles (spec/80 §S2):
// collision checks (padded for planning), signed distances by the §S2.8 recipe and the
// clearance clr(q) over the enabled pairs. FCL lives behind a pimpl; queries are const and
// re-entrant (FCL's geometry + transform overloads, no shared mutable state but counters).
#include <atomic>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "trajkit/collision/acm.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit::collision {

struct Obstacle {
  std::string name;
  ShapeSpec shape;  ///< pose T_{B,s} in the base frame K_B
};

struct Scene {
  std::vector<Obstacle> obstacles;
};

/// How inCollision finds the robot–obstacle candidates (§S2.7); both give identical answers.
enum class Backend {
  Broadphase,  ///< a static FCL AABB tree of the obstacles, queried per moving shape (default)
  Pairwise,    ///< every (moving shape, obstacle) pair after a bounding-sphere / box cull
};
const char* toString(Backend backend);

struct WorldOptions {
  double robotPadding = 0;  ///< inflation of every robot shape during planning checks (§S2.6), m
  Backend backend = Backend::Broadphase;
};

/// d(A, B): > 0 separation, < 0 minus the penetration depth (§S0). Witness points and the
/// normal from A to B in world coordinates.
struct SignedDistance {
  double d = std::numeric_limits<double>::infinity();
  Vec3 pA = Vec3::Zero(), pB = Vec3::Zero(), normal = Vec3::Zero();
  bool penetrating = false;
};

/// One checked pair: two shape indices (robot shapes first, then obstacles) and the accuracy
/// margin of its shape types (§S2.8): 1e-6, 1e-4 (capsule–box, meshes), 2e-3 (cylinders).
struct CheckedPair {
  int a = -1, b = -1;
  double margin = 0;
};

/// clr(q) = min over the enabled pairs of d (§S0); `certified` = min of d − margin.
struct Clearance {
  double d = std::numeric_limits<double>::infinity();
  double certified = std::numeric_limits<double>::infinity();
  int pair = -1;  ///< index into CollisionWorld::pairs() of the pair attaining `certified`
  SignedDistance detail;
};

struct CollisionReport {
  std::string a, b;
  double depth = 0;
};

/// Link-0 shape against an obstacle that collides at load (configuration-independent): excluded.
struct StaticPair {
  std::string a, b;
  double depth = 0;
};

struct Counters {
  long long state_checks = 0, distance_queries = 0, fcl_exceptions = 0;
};

class CollisionWorld {
 public:
  /// Builds the FCL geometry of every robot shape (links 0..n of robot.geometry) and obstacle,
  /// the pair list (self pairs enabled in `acm`, every moving shape × obstacle) and evaluates the
  /// link-0/obstacle pairs once. BadInput for an empty robot geometry or duplicate names.
  CollisionWorld(const Robot& robot, Scene scene, AllowedCollisionMatrix acm, WorldOptions options = {});
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  const Robot& robot() const;
  const Scene& scene() const;
  const AllowedCollisionMatrix& acm() const;
  const WorldOptions& options() const;
  int robotShapeCount() const;
  int shapeCount() const;
  const std::string& shapeName(int shape) const;
  /// Link index of a robot shape, −1 for an obstacle.
  int shapeLink(int shape) const;
  const ShapeSpec& shape(int index) const;
  /// "a|b" of a checked pair.
  std::string pairName(int pair) const;
  /// Environment pairs (moving shape × obstacle) first, then the enabled self pairs.
  const std::vector<CheckedPair>& pairs() const;
  /// Index of the first self pair in pairs() (self pair k of acm().enabled is pairs()[offset + k]).
  int selfPairOffset() const;
  const std::vector<StaticPair>& staticPairsIgnored() const;
  /// Warnings of the construction (cylinders on the robot, enclosing meshes, static pairs).
  const std::vector<std::string>& warnings() const;

  /// World poses T_{B,s}(q) of every shape (obstacles constant).
  std::vector<Frame> shapePoses(const VecX& q) const;
  /// Any enabled pair in contact (padded: robot and obstacle shapes inflated, §S2.6).
  bool inCollision(const VecX& q, bool padded = false, CollisionReport* report = nullptr) const;
  /// Signed distance of two shapes at q by the §S2.8 recipe (unpadded).
  SignedDistance signedDistance(int a, int b, const VecX& q) const;
  SignedDistance signedDistance(int a, int b, const std::vector<Frame>& poses) const;
  /// The same with FCL's GJK `distance_tolerance` (default 1e-6; 1e-10 for gradients, §S2.8).
  SignedDistance signedDistance(int a, int b, const std::vector<Frame>& poses, double distanceTolerance) const;
  /// A lower bound on d(a, b) from bounding spheres (and boxes); −∞ for unbounded shapes.
  double distanceLowerBound(int a, int b, const std::vector<Frame>& poses) const;
  /// clr(q) over the enabled pairs (bounding-sphere pruning keeps the exact minimum).
  Clearance clearance(const VecX& q) const;
  /// Indices (into pairs()) of every checked pair in contact at q.
  std::vector<int> collidingPairs(const VecX& q) const;

  /// r_i of §S2.2: bound on the speed of any robot point per unit q̇_i (m/rad or m/m).
  const VecX& displacementBound() const;
  /// D(Δq) = Σ r_i |Δq_i|   (§S2.2)
  double displacement(const VecX& dq) const;

  Counters counters() const;
  void resetCounters() const;

 private:
  friend struct WorldInternals;  ///< test-facing access to the FCL objects (src/world_internals.hpp)
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// r_i = max_{j≥i} max_{s ∈ link j} [Σ_{k=i}^{j} √(a_k² + d_k²) + ‖t_{j,s}‖ + ρ_s] for revolute
/// joints (k from i + 1 for α joints), 1 for prismatic joints   (§S2.2)
VecX displacementBound(const Robot& robot);

}  // namespace trajkit::collision

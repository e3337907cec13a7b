#pragma once
// From a certified waypoint path to a certified trajectory (spec/80 §S4.1–§S4.3): the book's
// parabolic or quartic blends through the waypoints (planning::planJoint, start and stop at
// rest), every chord of the trajectory sampled at check_dt certified with the §S4.2 margin,
// and a blend that cuts a corner into an obstacle repaired by inserting the midpoints of its
// two segments (up to 3 times per via point), then by stopping exactly on the via point.
#include <vector>

#include "trajkit/collision/certify.hpp"
#include "trajkit/planning/joint_planner.hpp"

namespace trajkit::collision {

struct TrajectoryOptions {
  BlendKind blend = BlendKind::Parabolic;
  double checkDt = 0.005;          ///< certification sampling, s
  int maxInsertionsPerVia = 3;     ///< then stop at the via point
  CertifyOptions certify;
};

struct BlendedTrajectory {
  bool certified = false;
  JointPlan plan;                  ///< of the final via points
  std::vector<VecX> waypoints;     ///< start, via points (with insertions), goal
  std::vector<bool> stops;         ///< per waypoint: passed exactly at rest
  int insertions = 0, stopCount = 0, rounds = 0;
  PathCertificate certificate;     ///< of the final trajectory
  double duration = 0;
};

/// The JointPlanner input of waypoints W (W[0] = start, at rest; the rest via points, the last
/// the final point); stops[k] makes W[k] an exact pass.
JointPlannerInput blendInput(const std::vector<VecX>& W, const std::vector<bool>& stops, const VecX& qdMax,
                             const VecX& qddMax, BlendKind blend);

/// §S4.3. `path` must be certified (§S3.4); qdMax, qddMax are the joint limits.
BlendedTrajectory blendCertified(const CollisionWorld& world, const std::vector<VecX>& path, const VecX& qdMax,
                                 const VecX& qddMax, const TrajectoryOptions& options);

}  // namespace trajkit::collision

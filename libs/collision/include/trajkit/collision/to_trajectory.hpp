#pragma once
// From a certified waypoint path to a certified trajectory (spec/80 §S4.1–§S4.3): the book's
// parabolic or quartic blends through the waypoints (planning::planJoint, start and stop at
// rest), every chord of the trajectory sampled at check_dt certified with the §S4.2 margin,
// and a blend that cuts a corner into an obstacle repaired by inserting the midpoints of its
// two segments (up to 3 times per via point), then by stopping exactly on the via point.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "trajkit/collision/certify.hpp"
#include "trajkit/optimize/topp.hpp"
#include "trajkit/optimize/topp_trajectory.hpp"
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
/// The same with a clearance functor and the displacement bound r (tests, §S10 T3).
BlendedTrajectory blendCertified(const ClearanceFunction& clearance, const VecX& r, const std::vector<VecX>& path,
                                 const VecX& qdMax, const VecX& qddMax, const TrajectoryOptions& options);

/// How the TOPP path passes the interior waypoints (§S4.4): TOPP needs a C¹ path, so a
/// polyline corner must either stop or be rounded first.
enum class ToppCorners {
  Blend,  ///< quartic blends through the waypoints (§S4.1), certified and repaired (§S4.3), then retimed
  Stop,   ///< the certified polyline itself, at rest at every interior waypoint
};
const char* toString(ToppCorners corners);

struct ToppOptions {
  ToppCorners corners = ToppCorners::Blend;
  int intervals = 1000;          ///< TOPP grid: at least this many intervals, every breakpoint a gridpoint
  bool torque = true;            ///< apply the robot's finite tau_max (inverse dynamics along the path)
  TrajectoryOptions trajectory;  ///< checkDt, certify, maxInsertionsPerVia (the blend is always quartic)
};

/// A certified waypoint path timed time-optimally by the TOPP of optimize.path_timing
/// (reachability analysis) along a certified curve q(s).
struct ToppCertified {
  bool certified = false;
  std::string message;  ///< why not, when !certified
  std::shared_ptr<const optimize::GeometricPath> path;  ///< the timed curve q(s)
  std::optional<BlendedTrajectory> blend;  ///< Blend: the certified quartic-blend curve (s = its time)
  /// The curve's certificate: Blend — §S4.2 chords of the blend in its own time (|q″| ≤ q̈max);
  /// Stop — §S3.4 on the polyline. Every timing of a certified curve is collision-free (§S4.4).
  PathCertificate pathCertificate;
  optimize::ToppProblem problem;  ///< robot = world.robot(), path = path.get()
  optimize::ToppResult result;
  optimize::ToppLimitRatios ratios;  ///< limit ratios at and between the gridpoints
  /// |q̈_i| bound of the output re-check's chord margin: q̈max_i times the largest ratio found
  /// at and between the gridpoints (at least 1).
  VecX qddBound;
  PathCertificate certificate;  ///< the timed trajectory at check_dt (§S4.2), the §S4.4 re-check
  double duration = 0;
  /// q, q̇ = q′ṡ, q̈ = q′s̈ + q″ṡ² at time t ∈ [0, duration] (§O4.8).
  JointState state(double t) const;
};

/// §S4.4. `path` must be certified (§S3.4); `limits` are the joint velocity and acceleration
/// limits (tau_max is taken from the robot when options.torque).
ToppCertified toppCertified(const CollisionWorld& world, const std::vector<VecX>& path, const VecX& qdMax,
                            const VecX& qddMax, const ToppOptions& options);

}  // namespace trajkit::collision

#pragma once
// Joint-space planning with a stationary conveyor, spec/30 §S5.2 (book §4.4.1, Paul):
// coordinated joints through any number of via points, every segment B′ → B → C planned with
// a parabolic (§4.2) or quartic (§4.3) blend, start and stop at rest (§S3.2).
//
// Style: input struct → planJoint() → output struct with an explicit status. planJoint()
// throws trajkit::Error; tryPlanJoint() returns the same failure as a status instead.
#include <optional>
#include <string>
#include <vector>

#include "trajkit/core/error.hpp"
#include "trajkit/core/types.hpp"
#include "trajkit/planning/blend.hpp"
#include "trajkit/planning/trajectory.hpp"

namespace trajkit {

/// One via point (joint coordinates) after the start point.
struct JointViaPoint {
  VecX q;
  std::string label;  ///< used in messages; "" = "via point <i>"
  /// Pass exactly through q: the point is duplicated (4.22), the robot stops at rest on it.
  bool exact = false;
  /// Minimum duration of the segment arriving at this point: T := max(rule T, T_min) (S2.5).
  double T_min = 0;
  /// Prescribed duration T of the segment arriving at this point (instead of the rule).
  /// Infeasible (shorter than the velocity rule or 2τ) is an error naming the point.
  std::optional<double> duration;
  /// Prescribed nominal passage time (relative time 0 of its segment), measured from the
  /// start point's nominal passage; T of the arriving segment := time − previous passage.
  /// Times must increase along the list. The stop at an exact point adds 2τ before the next
  /// segment starts. (The Trajectory's clock is this one shifted by τ: the first blend starts at
  /// absolute 0 = relative −τ, so the passage of a point with `time` t is at absolute t + τ.)
  std::optional<double> time;
};

struct JointPlannerInput {
  VecX q_start;                      ///< the robot is at rest here
  std::vector<JointViaPoint> via;    ///< at least one; the last one is the final (stop) point
  VecX qd_max;                       ///< q′_{i,max} > 0 (rad/s or m/s)
  VecX qdd_max;                      ///< q″_{i,max} > 0
  BlendKind blend = BlendKind::Quartic;
  std::optional<double> tau;         ///< τ override; default (4.44) with the E3 factor
  std::optional<double> tau_factor;  ///< factor override in (4.44) (S14.2 tau_factor_joint)
  /// Fail when the plan exceeds a limit (possible only with overrides of τ or durations).
  bool check_limits = true;
};

enum class JointPlanStatus {
  Ok,
  InvalidInput,       ///< sizes, non-finite values, no via points, non-positive limits / τ
  TimesOutOfOrder,    ///< a prescribed time is not after the previous passage
  InfeasibleTiming,   ///< a prescribed duration/time/τ violates q′max, q″max or T ≥ 2τ
};
const char* toString(JointPlanStatus status);

/// What happened at one via point (the B of a planning unit).
struct ViaPointReport {
  int via_index = -1;        ///< index into input.via; −1 = the start point
  bool duplicate = false;    ///< the stop copy of an exact / final point
  double nominal_time = 0;   ///< absolute time of relative time 0 (the nominal passage)
  VecX deviation;            ///< q(0) − q_B: (4.20) or (4.43)
  double distance_nominal = 0;  ///< ‖q(0) − q_B‖
  double distance_min = 0;      ///< min over the blend of ‖q(t) − q_B‖ (≤ distance_nominal)
};

struct JointPlan {
  JointPlanStatus status = JointPlanStatus::Ok;
  std::string message;        ///< why, when status ≠ Ok
  int failed_via = -1;        ///< the via point the failure is about (−1 if none)

  Trajectory trajectory;      ///< q, q̇, q̈ at any absolute t
  double tau = 0;             ///< the universal τ used
  /// One entry per planning unit (segment j has B = point j of [start, via…] with duplicates
  /// inserted): its T, absolute start, and the via-point data of its B.
  std::vector<double> segment_times;
  std::vector<double> segment_starts;
  std::vector<int> critical_joint;       ///< joint that set T (−1: T = 2τ, T_min or prescribed)
  std::vector<int> segment_goal;         ///< index into input.via of the unit's C
  std::vector<bool> segment_stops;       ///< C is a stop copy: the unit ends at rest on it
  std::vector<ViaPointReport> via_reports;
  VecX max_velocity;          ///< max_t |q̇_i(t)| reached, per joint (exact, analytic)
  VecX max_acceleration;      ///< max_t |q̈_i(t)| reached, per joint (exact, analytic)
  double duration = 0;        ///< absolute time at which the robot stops on the final point
};

/// Plan; throws trajkit::Error (BadInput for InvalidInput / TimesOutOfOrder, Numerical for
/// InfeasibleTiming) with `where.key` = "via[i].<field>" or the limit's name.
JointPlan planJoint(const JointPlannerInput& input);

/// Plan without throwing for input or feasibility problems: status ≠ Ok and an empty
/// trajectory instead.
JointPlan tryPlanJoint(const JointPlannerInput& input);

// ---- pieces shared with the conveyor planner ----------------------------------------------

/// Validate the limits (size = dof, every entry finite and > 0); throws naming the joint.
void checkJointLimits(const VecX& qdMax, const VecX& qddMax, int dof);

/// Exact maxima of |q̇_i| and |q̈_i| of one planning unit over [−τ, T−τ], per joint, merged
/// into vmax, amax (element-wise max). Uses monotone velocity (T-B5) and max |y″| at t = 0
/// (quartic, (4.40)) or |a₀| (parabolic, (4.15)).
void accumulateSegmentMaxima(const BlendSegmentX& seg, VecX& vmax, VecX& amax);

/// min over t ∈ [−τ, τ] of ‖P(t) − q_B‖ (golden-section refinement of a dense scan).
double minDistanceToVia(const BlendSegmentX& seg);

}  // namespace trajkit

#pragma once
// Cartesian planning, spec/30 §S6–§S9 (book §4.5): straight-line position blends and the
// orientation modes of orientation.hpp through goal frames T_{0,m} = COORD(s)·POS·TOOL⁻¹,
// with discontinuous (parabolic, §4.5.1) or continuous (quartic, §4.5.2) acceleration, and
// with a stationary or a moving conveyor (COORD(s(t)), (4.84)), inverse geometry at every
// sample with branch continuity.
//
// Every segment is planned, as in §4.5.2, as the relative motion POS_{B′C} → POS_{BC} → POS_{CC}
// in the COORD and TOOL of its goal C, re-expressed once at the segment start t = −τ by
// (4.71)–(4.73) (POS_{B′C} from the current commanded pose, S8.1 [IMPL]):
//     T_{0,m}(t) = COORD_C(s(t))·POS(t)·TOOL_C⁻¹   (4.84)
// With a stationary COORD, TOOL = I and COORD = I this is literally the §4.5.1 plan of T_{0,m}
// (4.47)–(4.61); in general it moves the TOOL point (K_E or the grasped object) on the straight
// line, which is what the task frames are for. The relative motion does not depend on s(t),
// so the goal is met exactly at the segment's T for ANY conveyor motion (S8.2 [DER]).
//
// Position: the blend of blend.hpp on p (4.53)/(4.80). This is also Paul's translation: in
// (4.89) x, y, z are A_BCᵀ(p − p_BC) and the blend is linear in its end values.
// Switching (S5.2, S8.2 [IMPL]): the next segment is planned at relative time T−τ with
// B′ := the current pose. Start from rest (B′ = B = start pose); the final via point is
// appended twice (S3.2), so the robot stops on it exactly and then holds it (tracking the
// conveyor if its COORD moves). An exact point is appended twice too. The stop copy (C = B)
// takes T = 2τ (§S3.2 [DER], as the joint planner): it stops at rest on the goal at relative
// τ = T − τ; the goal's T_min bounds only the segment arriving at it.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "trajkit/core/frame.hpp"
#include "trajkit/kinematics/ik_types.hpp"
#include "trajkit/kinematics/inverse.hpp"
#include "trajkit/model/robot.hpp"
#include "trajkit/planning/angular_motion.hpp"
#include "trajkit/planning/blend.hpp"
#include "trajkit/planning/orientation.hpp"
#include "trajkit/planning/sampling.hpp"
#include "trajkit/planning/task_frames.hpp"

namespace trajkit {

/// Cartesian limits of the TOOL point motion relative to COORD (S2.5).
struct CartesianLimits {
  double v_max = 0.5;  ///< m/s
  double a_max = 1.0;  ///< m/s²
  double w_max = 1.0;  ///< rad/s
  double e_max = 2.0;  ///< rad/s²
};

/// How q̇ and q̈ are obtained from the Cartesian plan.
enum class JointRateMethod {
  /// q̇ = J⁻¹[v; ω], q̈ = J⁻¹([a; ε] − J̇q̇) with the flange Jacobian ^0J_m (2.30), (2.102).
  /// Needs a square, regular J (6 joints away from singularities); numerical Error otherwise.
  Jacobian,
  /// Consistent differentiation: central differences of the IK solutions q(t ± h) on the same
  /// branch (h = options.fd_step); works for any dof for which the IK is exact.
  FiniteDifference,
};

/// Inverse geometry used at every sample: all solutions for the flange pose T_{B,E}
/// (the robot's base and tool frames included); q_prev is the previous sample (a seed for
/// iterative solvers). Default (empty): trajkit::inverseGeometry.
using CartesianIkSolver =
    std::function<IkResult(const Robot& robot, const Frame& T_BE, const VecX& q_prev)>;
/// The branch (configuration indicators) of q. Default (empty): trajkit::indicators.
using BranchIndicator = std::function<std::string(const Robot& robot, const VecX& q)>;

struct CartesianPlannerOptions {
  BlendKind blend = BlendKind::Quartic;
  OrientationMode orientation = OrientationMode::RotVecQuartic;
  CartesianLimits limits;
  /// τ; default (4.55) (parabolic) or (4.87) (quartic) from the limits.
  std::optional<double> tau;
  /// Sampling period Δt of the output (FixedRate: uniform multiples of Δt, plus the end time).
  double dt = 0.01;
  /// Where the samples are placed (§S5.2 [IMPL], as in the joint planner). FixedRate (default):
  /// t = kΔt, plus the end time. Book: bookSampleTimes over CartesianPlan::switchTimes() (every
  /// segment starts on its replanning instant exactly and steps by Δt, the last step shortened),
  /// and the hold after the stop as one more such interval ending on duration() + hold_time.
  SamplingMode sampling = SamplingMode::FixedRate;
  /// Time the final pose is held (and tracked on a moving conveyor) after the stop.
  double hold_time = 0.0;
  JointRateMethod joint_rates = JointRateMethod::Jacobian;
  /// h of JointRateMethod::FiniteDifference, s. 1e-4 balances truncation (O(h²)) against
  /// rounding in the second difference (≈1e-16/h²).
  double fd_step = 1e-4;
  /// Smallest singular value of J accepted by JointRateMethod::Jacobian (else numerical Error).
  double min_singular_value = 1e-6;
  /// An IK solution may not move any joint by more than this in one sample (rad or m); a
  /// larger step is reported as a discontinuity (it means the branch tracking failed).
  double max_joint_step = 0.5;
  /// If true (default) a change of the configuration indicators is an Error; if false the
  /// nearest solution is taken whatever its branch.
  bool keep_branch = true;
  /// If true (default) a sample whose q leaves [q_min, q_max] of a joint is an Error.
  bool check_joint_limits = true;
  /// Options of the default solver inverseGeometry; its seed (and analytic.q_ref) are set to
  /// the previous sample at every call.
  InverseGeometryOptions inverse;
  CartesianIkSolver ik;        ///< default: inverseGeometry
  BranchIndicator indicator;   ///< default: indicators
};

/// The relative motion of one segment in its COORD_C frame (POS(t) and its rates).
struct RelativeMotion {
  Frame pos;                      ///< POS(t)   (4.83)
  Vec3 dp = Vec3::Zero();         ///< p′(t), in COORD_C
  Vec3 ddp = Vec3::Zero();        ///< p″(t)
  Vec3 omega = Vec3::Zero();      ///< ω of A(t), in COORD_C
  Vec3 epsilon = Vec3::Zero();    ///< ε of A(t)
};

/// One planning unit B′ → B → C, in relative time t ∈ [−τ, T] (executed on [−τ, T−τ]).
class CartesianSegment {
 public:
  CartesianSegment() = default;
  /// POS_{B′C}, POS_{BC}, POS_{CC} in C's COORD/TOOL, τ, T (T ≥ 2τ).
  CartesianSegment(OrientationMode mode, BlendKind kind, const Frame& posBprime,
                   const Frame& posB, const Frame& posC, double tau, double T);

  RelativeMotion relative(double t) const;

  /// T of (4.56)/(4.88) as corrected, E5/E7, with the mode's travel angle (OrientationSegment::
  /// travelAngle): T = max{‖p_C − p_B‖/v_max, angle/ω_max, 2τ, T_min}.
  static double segmentTime(OrientationMode mode, const Frame& posBprime, const Frame& posB,
                            const Frame& posC, const CartesianLimits& limits, double tau,
                            double Tmin = 0);

  double tau() const { return tau_; }
  double T() const { return T_; }
  const Frame& posBprime() const { return posBp_; }
  const Frame& posB() const { return posB_; }
  const Frame& posC() const { return posC_; }
  const BlendSegment<Vec3>& position() const { return position_; }
  const OrientationSegment& orientation() const { return orientation_; }

 private:
  double tau_ = 0, T_ = 0;
  Frame posBp_, posB_, posC_;
  BlendSegment<Vec3> position_;
  OrientationSegment orientation_;
};

/// One visit of the goal sequence (4.22), S3.2: exact goals and the final goal are visited twice,
/// the second time as the stop (C = B), whose segment takes 2τ (§S3.2 [DER]). A goal's T_min
/// (S2.5) bounds the segment ARRIVING at it, so the stop carries Tmin = 0.
struct GoalVisit {
  int via = -1;       ///< index into the via-point list
  bool stop = false;  ///< the repeated visit of an exact / the final goal
  double Tmin = 0;    ///< lower bound of this visit's segment time
};
/// The sequence for `vias`. BadInput when a via point rides on a conveyor and `haveConveyor` is false.
std::vector<GoalVisit> goalSequence(const std::vector<CartesianViaPoint>& vias, bool haveConveyor);

/// A segment placed on the absolute time axis, with its goal's COORD and TOOL.
struct PlannedSegment {
  CartesianSegment segment;
  CoordFrame coord;     ///< COORD_C
  Frame tool;           ///< TOOL_C
  double start = 0;     ///< absolute time of relative t = −τ
  int via = -1;         ///< index of the goal in the caller's via-point list
  std::string label;    ///< the goal's label
  bool duplicate = false;  ///< the repeated point of an exact stop / the final stop
  double end() const { return start + segment.T(); }  ///< absolute time of relative T − τ
};

/// The Cartesian state of K_m at one instant, in K₀.
struct CartesianState {
  double t = 0;          ///< absolute time
  int segment = -1;      ///< index into CartesianPlan::segments()
  double s = 0;          ///< conveyor travel used
  Frame T0m;             ///< T_{0,m}(t)   (4.84)
  FrameRates rates;      ///< v, a, ω, ε of K_m in K₀, (4.124)–(4.127)
};

/// The continuous-time plan over all via points (no inverse geometry).
class CartesianPlan {
 public:
  /// Plans from the pose T0mStart (at rest, t = 0) through `vias`. With a moving COORD the
  /// conveyor signal must be given (it is read at each segment start and at every evaluation).
  static CartesianPlan build(const Frame& T0mStart, const std::vector<CartesianViaPoint>& vias,
                             const CartesianPlannerOptions& options,
                             const ConveyorSignal& conveyor = {});

  /// The state at absolute time t ∈ [0, ∞): the segment whose [start, end) holds t; after
  /// the last segment's end, the final pose (held).
  CartesianState at(double t) const;
  /// The same for one segment at relative time t (may be evaluated up to t = T and beyond).
  CartesianState atSegment(int segment, double tRelative) const;

  double duration() const { return segments_.empty() ? 0.0 : segments_.back().end(); }
  /// Absolute replanning instants (relative −τ of every segment, = T−τ of the one before),
  /// then duration(): the switches of the Book sampling (as Trajectory::switchTimes).
  std::vector<double> switchTimes() const;
  double tau() const { return tau_; }
  const std::vector<PlannedSegment>& segments() const { return segments_; }

 private:
  double tau_ = 0;
  std::vector<PlannedSegment> segments_;
  ConveyorSignal conveyor_;
};

/// One output sample (S14.2 outputs t, q, qd, T0m, v, a, w, eps).
struct CartesianSample {
  double t = 0;
  int segment = -1;
  VecX q, qd, qdd;
  Frame T0m;            ///< commanded T_{0,m}: p = T0m.p, r11..r33 = T0m.R
  FrameRates rates;     ///< v, a, ω, ε of K_m in K₀
  std::string branch;   ///< configuration indicators of q
};

struct CartesianTrajectory {
  CartesianPlan plan;
  std::vector<CartesianSample> samples;
  JointRateMethod joint_rates = JointRateMethod::Jacobian;
};

/// Picks, among the IK solutions, the one that continues q_prev: same branch (when
/// keep_branch and q_prev's branch is known), revolute angles shifted by 2π multiples to the
/// representative nearest q_prev, nearest in ‖Δq‖. Throws a numerical Error naming time t,
/// the via-point label and the frame if the pose is unreachable, the branch would change, the
/// step exceeds max_joint_step, or (check_joint_limits) q leaves the joint limits.
VecX continueSolution(const Robot& robot, const Frame& T0m, const VecX& q_prev,
                      const std::string& branch_prev, const CartesianPlannerOptions& options,
                      double t, const std::string& label);

/// Plans and samples: the start pose is FK(q_start) (at rest); q at every sample by inverse
/// geometry with branch continuity; q̇, q̈ by options.joint_rates.
CartesianTrajectory planCartesian(const Robot& robot, const VecX& q_start,
                                  const std::vector<CartesianViaPoint>& vias,
                                  const CartesianPlannerOptions& options,
                                  const ConveyorSignal& conveyor = {});

}  // namespace trajkit

#pragma once
// A planned joint trajectory as a continuous-time function of absolute time: the sequence of
// §4.4 planning units, each executed on relative time [−τ, T−τ] and started (relative time −τ)
// when the previous one reaches its own T−τ. Evaluable at any t; before the start it holds the
// start point, after the end it holds the final point (§S3.2 "afterwards the planner holds").
//
// A segment may carry the §4.4.2 conveyor correction q(t) = P(t) + k·(s(t) − s₁); the conveyor
// signal s(t) is then shared by all segments of the trajectory.
#include <functional>
#include <vector>

#include "trajkit/core/types.hpp"
#include "trajkit/planning/blend.hpp"
#include "trajkit/planning/task_frames.hpp"

namespace trajkit {

/// Joint position, velocity and acceleration at one instant.
struct JointState {
  VecX q, qd, qdd;
};

/// A piecewise-linear conveyor signal through the samples (t_i, s_i) (S14.2 `s_profile: table`),
/// t strictly increasing; ṡ is the slope of the interval (0 outside), s̈ = 0, and s is held
/// constant outside the table. Throws (bad input) on fewer than 2 samples or unordered times.
/// (ConveyorSignal, ConveyorState, conveyorProfile and conveyorStopping: task_frames.hpp.)
ConveyorSignal conveyorTable(const std::vector<std::pair<double, double>>& samples);

/// One planning unit placed on the absolute time axis.
struct TrajectorySegment {
  double start = 0;   ///< absolute time of relative time −τ (the replanning instant)
  BlendSegmentX plan; ///< P(t), relative time
  VecX k;             ///< §4.4.2 secant dq/ds (size 0 = no conveyor term)
  double s1 = 0;      ///< conveyor travel at the replanning instant
  /// Absolute time at which the next segment starts: start + T (relative T − τ).
  double end() const { return start + plan.T; }
  /// Relative time of absolute time t.
  double relative(double tAbs) const { return tAbs - start - plan.tau; }
};

class Trajectory {
 public:
  Trajectory() = default;
  /// Segments must be contiguous (start_{j+1} = end_j to 1e-12 relative) and of one dimension.
  explicit Trajectory(std::vector<TrajectorySegment> segments, ConveyorSignal conveyor = {});

  int dof() const;
  bool empty() const { return segments_.empty(); }
  double startTime() const;  ///< start of the first segment
  double endTime() const;    ///< end of the last segment; the final point is held afterwards

  /// Index of the segment active at t: start_j ≤ t < end_j (the first/last one outside).
  int segmentAt(double t) const;

  JointState state(double t) const;
  VecX position(double t) const;
  VecX velocity(double t) const;
  VecX acceleration(double t) const;

  const std::vector<TrajectorySegment>& segments() const { return segments_; }
  /// Absolute replanning instants start_0, start_1, …, plus endTime() at the back.
  std::vector<double> switchTimes() const;
  /// The conveyor signal of the k-terms (empty when no segment has one).
  const ConveyorSignal& conveyor() const { return conveyor_; }

 private:
  std::vector<TrajectorySegment> segments_;
  ConveyorSignal conveyor_;
};

}  // namespace trajkit

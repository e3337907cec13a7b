#pragma once
// Continuity of a sampled trajectory (spec/30 §S10): the largest jump of q, q̇ and q̈ between
// two consecutive samples that the sampled derivative does not explain. Every kind that
// writes a trajectory reports it, so that a velocity step (Paul's drive transform §S8.3, the
// coarse/fine extrapolation §S6.3, a conveyor stop) cannot hide in trajectory.csv.
//
// What "explained" means, for samples k, k+1 with Δt = t_{k+1} − t_k:
//  * position: by the mean-value theorem Δq/Δt = q̇(ξ) for some ξ in the interval. When q̇
//    is monotone there, q̇(ξ) lies between q̇_k and q̇_{k+1}: the jump is the distance of
//    Δq from the interval Δt·[min(q̇_k, q̇_{k+1}), max(q̇_k, q̇_{k+1})] (0 when inside).
//  * velocity: the same with q̇ and q̈. A parabolic blend, whose q̈ steps from 0 to a₀ inside
//    the interval, has Δq̇ = a₀·(part of Δt) inside the interval: no jump, as it should.
//  * acceleration: no jerk is sampled; the change Δq̈_k is explained by its neighbours: its
//    distance from [min, max] of Δq̈_{k−1}, Δq̈_{k+1} (at the first and last interval: of the
//    nearest change and its linear extrapolation). A step of q̈ (parabolic blend at ±τ) stands
//    out; a step of the jerk (quartic blend at ±τ) does not.
// For a smooth trajectory the jumps are remainders of order Δt³ (position: |q⃛|Δt³/8 where
// q̇ turns, velocity: |q⁗|Δt³/8 where q̈ turns, acceleration: O(|q⁽⁵⁾|Δt³)); a true step of
// size J is reported as J − O(Δt).
#include <limits>
#include <vector>

#include "trajkit/core/types.hpp"

namespace trajkit {

/// Which quantities the planning method guarantees to be continuous for one joint (§S10).
struct ContinuityGuarantee {
  bool position = true;
  bool velocity = true;
  bool acceleration = true;
};

/// The largest unexplained jump of one quantity over all joints and sample intervals.
struct JumpReport {
  double max_jump = 0;  ///< ≥ 0, in the quantity's unit (rad or m, per s, per s²)
  double t = std::numeric_limits<double>::quiet_NaN();       ///< t_k: the jump is in (t_k, t_{k+1}]
  double t_after = std::numeric_limits<double>::quiet_NaN();  ///< t_{k+1}
  int joint = -1;       ///< 0-based; −1 when there are fewer than two samples
  double before = 0;    ///< the quantity of that joint at t_k
  double after = 0;     ///< and at t_{k+1}
  /// Whether the method guarantees continuity of this quantity for that joint (for every
  /// joint when joint = −1). A jump above tolerance where it is guaranteed is a defect.
  bool guaranteed = true;
};

struct ContinuityReport {
  JumpReport position, velocity, acceleration;
  /// Every sample interval whose velocity jump exceeds ContinuityOptions::velocity_tolerance
  /// (the largest joint of the interval), in time order, at most max_listed of them.
  std::vector<JumpReport> velocity_jumps;
  /// How many intervals exceeded the tolerance (also those beyond max_listed).
  int velocity_jump_count = 0;
};

struct ContinuityOptions {
  /// Velocity jumps above this are listed in velocity_jumps. Default ∞: none listed.
  double velocity_tolerance = std::numeric_limits<double>::infinity();
  /// Longest velocity_jumps list. Default 20.
  int max_listed = 20;
};

/// The continuity report of samples t (m strictly increasing times) and q, qd, qdd (m × n:
/// row k is the state at t[k], column i is joint i, the layout of SampledTrajectory).
/// `guarantees` has one entry per joint, or a single entry for every joint. Throws
/// std::invalid_argument on inconsistent sizes.
ContinuityReport continuityReport(const VecX& t, const MatX& q, const MatX& qd, const MatX& qdd,
                                  const std::vector<ContinuityGuarantee>& guarantees, const ContinuityOptions& options = {});

}  // namespace trajkit

#pragma once
// Joint-space planning with a moving conveyor, spec/30 §S5.3 (book §4.4.2, Paul's method):
//   q(t) = P(t) + k·(s(t) − s₁),  k = (q_{C,ŝ₂} − q_C)/(ŝ₂ − s₁)
// with the via points' joint goals depending on the conveyor travel s and a linear predictor
// ŝ(t) = s₃ + ṡ_est·(t + τ). Default policy: the CORRECTED replanning step 1′ [FIX-E4]
// (velocity-continuous at every switch); the book's literal step 1 is kept as an option.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "trajkit/core/types.hpp"
#include "trajkit/planning/blend.hpp"
#include "trajkit/planning/trajectory.hpp"

namespace trajkit {

enum class ConveyorJointPolicy {
  Corrected,  ///< q_B := q_{C,old} + k_old·(ŝ₀ − s₁,old)   [FIX-E4], default
  Book,       ///< q_B := q_{C,old} + k_old·(s₃ − s₁,old): velocity jumps ≈ k_old·ṡ per switch
};

/// solve{COORD(s)·POS·TOOL⁻¹}_D: the joint goal of via point `via` when the conveyor has
/// travelled s. `seed` is the previous goal (for branch continuity of the IK).
using ConveyorJointGoal = std::function<VecX(int via, double s, const VecX& seed)>;

/// How ṡ_est is obtained at a replanning instant t₃.
struct ConveyorEstimator {
  /// Backward difference over `window` samples of period `dt`:
  /// ṡ_est = (s(t₃) − s(t₃ − (window−1)·dt))/((window−1)·dt). window = 2 is S14.2's default.
  int window = 2;
  double dt = 0.01;
};

struct ConveyorJointInput {
  VecX q_start;                    ///< at rest
  int via_count = 0;               ///< via points 0 … via_count−1; the last one is the final one
  ConveyorJointGoal goal;          ///< joint goal of a via point at conveyor travel s
  std::vector<std::string> labels; ///< optional names for messages (size 0 or via_count)
  std::vector<bool> exact;         ///< optional (4.22) duplication per via point
  ConveyorSignal conveyor;         ///< measured s(t), ṡ(t), s̈(t) (task_frames.hpp)
  ConveyorEstimator estimator;
  VecX qd_max, qdd_max;
  BlendKind blend = BlendKind::Quartic;
  std::optional<double> tau;         ///< default (4.44) with the E3 factor
  std::optional<double> tau_factor;
  ConveyorJointPolicy policy = ConveyorJointPolicy::Corrected;
  /// T is computed with q′max·velocity_derating (§S5.3 [BOOK]: compensate the conveyor motion
  /// by formally reducing q′max). 0 < derating ≤ 1.
  double velocity_derating = 1.0;
  double k_epsilon = 1e-12;          ///< k := 0 if |ŝ₂ − s₁| < k_epsilon (conveyor stopped)
  /// Sample q̇ every `check_dt` and report joints exceeding q′max (the optional check).
  bool check_velocity = true;
  double check_dt = 0.001;
};

/// Per planning unit: everything step 1 computed (for tests and logs).
struct ConveyorSegmentReport {
  int via_index = -1;     ///< via point that is C of this unit (−1 none)
  double start = 0;       ///< absolute replanning time (relative −τ)
  double s1 = 0, s_hat0 = 0, s_hat2 = 0, sd_est = 0;
  VecX qBprime, qB, qC, qC_hat2, k;
  double T = 0;
};

struct ConveyorJointPlan {
  /// q(t) = P(t) + k(s(t) − s₁) for the given conveyor signal. After the last unit (the stop
  /// copy of the final point) q is held, as in §4.4.1; if the belt still moves, q̇ drops to 0
  /// there (the book gives no tracking rule after the last via point).
  Trajectory trajectory;
  double tau = 0;
  std::vector<ConveyorSegmentReport> segments;
  double duration = 0;    ///< end of the last unit; the final q is held afterwards
  /// Velocity check (sampled): max |q̇_i| / q′_{i,max} per joint, and whether any exceeded 1.
  VecX velocity_ratio;
  bool velocity_limit_exceeded = false;
};

/// Plan; throws trajkit::Error (bad input: sizes, limits, missing goal; numerical: the goal
/// function returned a wrong size or non-finite joints).
ConveyorJointPlan planConveyorJoint(const ConveyorJointInput& input);

}  // namespace trajkit

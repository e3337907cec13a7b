#pragma once
// Cartesian planning on a moving conveyor (spec/30 §S7.2, §S8).
//
//  * Conveyor TRACKING (§4.5.2): planCartesian (cartesian_planner.hpp) with via points whose
//    COORD rides on the conveyor (CoordFrame::onConveyor) and the measured s(t). The relative
//    motion POS(t) does not depend on s(t), and T_{0,m}(T) = COORD(s(T))·POS_C·TOOL_C⁻¹ holds
//    for any conveyor motion: zero tracking error on arrival without prediction.
//  * The PURSUIT version (§4.5.1 moving, Taylor's strategy): below. The commanded pose chases
//    a moving target A_k(t), p_k(t) that runs from B(t) toward C(t), with the corrected
//    (4.67) [FIX-E2]; it is a per-sample recursion, so its rates come from differences.
#include <vector>

#include "trajkit/planning/cartesian_planner.hpp"

namespace trajkit {

/// One pursuit segment, (4.62)–(4.69) in the per-tick order of S7.2 [IMPL]. Frames are T_{0,m}.
class CartesianPursuit {
 public:
  /// `current` = T_{0,m}(−τ) (the commanded pose), B0 and C0 = the goal frames B(−τ), C(−τ)
  /// for T by (4.69) [FIX-E5]: T = max{‖p_C − p_B‖/v_max, β(−τ)/ω_max, 2τ, T_min}.
  CartesianPursuit(const Frame& current, const Frame& B0, const Frame& C0,
                   const CartesianLimits& limits, double tau, double dt, double Tmin = 0);

  /// One tick from relative time t to t + Δt with the goal frames B(t), C(t) recomputed from
  /// the conveyor position: returns the commanded pose at t + Δt.
  Frame step(const Frame& B, const Frame& C);

  double t() const { return t_; }          ///< relative time of pose()
  double T() const { return T_; }
  double tau() const { return tau_; }
  const Frame& pose() const { return pose_; }
  /// The target A_k, p_k of the last step (4.64)–(4.66) and α of (4.62) before it.
  const Frame& target() const { return target_; }
  double lastErrorAngle() const { return alpha_; }
  /// ‖p_k − p‖ before the last step.
  double lastErrorDistance() const { return dist_; }

 private:
  double tau_, dt_, T_, t_;
  Frame pose_, target_;
  double alpha_ = 0, dist_ = 0;
};

/// The pursuit over a via-point list: segments switch at t = T − τ with B′ := the current pose,
/// B := the previous goal (moving), C := the next; the final point is repeated (S3.2) and then
/// pursued (tracked, one sample behind) for options.hold_time. q by inverse geometry with
/// branch continuity; v, ω, q̇ by central differences of the samples (backward at the ends);
/// a, ε and q̈ by second differences. Samples every options.dt (options.sampling must be
/// FixedRate; Book is bad input).
CartesianTrajectory pursueCartesian(const Robot& robot, const VecX& q_start,
                                    const std::vector<CartesianViaPoint>& vias,
                                    const CartesianPlannerOptions& options,
                                    const ConveyorSignal& conveyor);

}  // namespace trajkit

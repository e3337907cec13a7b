#pragma once
// Numeric inverse geometry for any DH chain (not in the book; spec/10 §16 "optional"): a
// Levenberg–Marquardt (damped least squares) iteration on the 6-D pose error of the TCP
//   e = [p_target − p(q);  log(R_target R(q)ᵀ)]   (base frame K_B),
// with the TCP Jacobian ^BJ_E (jacobian.hpp) as the error's derivative, Nielsen's damping
// update, joint limits kept by projecting every iterate onto [q_min, q_max], and optional
// restarts from random joint vectors. Works for m < 6 (least squares: success only when the
// residual is below the tolerance), m = 6 and m > 6 (the step is then Jᵀ(JJᵀ + λI)⁻¹e).
// Once the tolerance is met, up to two lightly damped Gauss–Newton steps polish the result to
// rounding level (kept only when they reduce the residual), so that joint values are accurate
// even where the pose error is amplified by a small singular value.
#include <cstdint>
#include <string>

#include "trajkit/core/frame.hpp"
#include "trajkit/kinematics/ik_types.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

struct NumericIkOptions {
  /// Success when position_weight·‖Δp‖ + orientation_weight·‖Δφ‖ < tolerance (m, rad).
  double tolerance = 1e-10;
  /// Iterations (accepted or rejected LM steps) per start.
  int max_iterations = 100;
  /// Initial damping λ₀ relative to the largest diagonal entry of JᵀJ (Nielsen's τ).
  double initial_damping = 1e-3;
  /// Weights of the position error (1/m) and of the orientation error (1/rad) in the least-
  /// squares cost and in the residual; orientation_weight = 0 solves for the position only.
  double position_weight = 1.0;
  double orientation_weight = 1.0;
  /// Project every iterate onto the joint limits [q_min, q_max] (the seed too).
  bool respect_limits = true;
  /// Extra starts from random joint vectors when the seed does not converge: revolute joints
  /// uniform in their limits (or (−π, π] when unlimited), prismatic joints uniform in their
  /// limits (or seed ± 1 m when unlimited).
  int restarts = 0;
  std::uint64_t random_seed = 1;
};

struct NumericIkSummary {
  int iterations = 0;       ///< over all starts
  int starts = 0;           ///< starts used (1 + restarts actually tried)
  double residual = 0;      ///< weighted residual of the returned joint vector
  std::string termination;  ///< why the last start stopped
};

/// Solves FK(q) = T_BE (the TCP frame in the base frame, (1.114)) from q_seed.
/// status Ok: solutions[0] reproduces T_BE within options.tolerance.
/// status Unreachable: the target is provably outside the workspace (its distance from the
///   origin of K_0 exceeds the chain's maximal reach); solutions is empty.
/// status NotConverged: no start reached the tolerance; solutions[0] is the best iterate (NOT
///   a solution) with its residual, for diagnosis; message says whether the iteration stalled at
///   a stationary point of the error (a local minimum, or a pose outside the reachable set of a
///   chain with fewer than 6 joints or outside the joint limits) or ran out of iterations.
/// Revolute angles of the result are wrapped to (−π, π] when that keeps them within limits.
/// Throws BadInput for a wrong seed length or a non-finite target.
IkResult numericInverseKinematics(const Robot& robot, const Frame& T_BE, const VecX& q_seed,
                                  const NumericIkOptions& options = {}, NumericIkSummary* summary = nullptr);

/// The residual the solver uses: position_weight·‖p − p_target‖ + orientation_weight·φ, with φ the
/// angle of R_targetᵀ R.
double poseResidual(const Frame& T, const Frame& T_target, double position_weight = 1.0,
                    double orientation_weight = 1.0);

/// An upper bound of ‖p_{0,E}(q)‖ over all q within the joint limits (+∞ when a prismatic
/// joint is unlimited): Σ_i ‖(a_i, d_i)‖ over the rows (at the extreme prismatic values) plus ‖p_{m,E}‖.
double maximalReach(const Robot& robot);

}  // namespace trajkit

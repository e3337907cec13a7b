#pragma once
// Finite-horizon, time-varying LQ tracking of a planned joint trajectory (spec/50 G.2, the
// finite-horizon recursion (G.37)–(G.41); linearisation along a trajectory, spec/50 F.4).
//
// Reference samples (t_k, q_ref,k, q̇_ref,k, q̈_ref,k), k = 0..N, t_k = t_0 + k·T_s:
//   feedforward   τ_ff,k = rnea(q_ref,k, q̇_ref,k, q̈_ref,k)          (the exact inverse dynamics)
//   linearisation δẋ = A_k δx + B_k δτ about (x_ref,k, τ_ff,k)         (control::lineariseAlongTrajectory)
//   discretise    δx_{k+1} ≈ Φ_k δx_k + Γ_k δτ_k  (ZOH c2d of the frozen A_k, B_k, F.24)
//   regulator     K_k, P_k of J = Σ_{k<N} δx_kᵀQδx_k + δτ_kᵀRδτ_k + δx_NᵀQ_Nδx_N
//                 (control::dlqrFinite, P_N = Q_N); optimal cost-to-go δx_kᵀP_kδx_k
//   control law   τ_k = τ_ff,k − K_k (x_k − x_ref,k),   x = [q; q̇]
// After the horizon (k ≥ N) the controller holds the last reference sample x_ref,N, τ_ff,N and
// the last gain K_{N−1}.
//
// The sim module does not depend on planning: pass a planned trajectory as its samples, e.g.
// `SampledTrajectory s = sample(plan.trajectory, Ts);  LqTrackingReference r{s.t, s.q, s.qd, s.qdd};`
#include <vector>

#include "trajkit/control/riccati.hpp"
#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/model/robot.hpp"
#include "trajkit/sim/controller.hpp"

namespace trajkit {

/// Reference samples; row k of q, qd, qdd is the reference at time t(k) (the layout of
/// planning's SampledTrajectory). At least 2 samples, equally spaced by the control period.
struct LqTrackingReference {
  VecX t;
  MatX q, qd, qdd;
};

/// Options of designLqTracking (Ceres style: every field with its default).
struct LqTrackingOptions {
  /// Terms of the design model (feedforward and linearisation). Default: all on, as the
  /// simulator's plant. Coulomb friction jumps at q̇ = 0: at samples where a joint rests the
  /// linearisation holds only the viscous part (counted in coulomb_kink_samples); switch
  /// friction off for a smooth model.
  DynamicsOptions dynamics;
  /// Form of the backward Riccati update (control::dlqrFinite). Default: Joseph (G.41a).
  control::RiccatiUpdateForm update_form = control::RiccatiUpdateForm::Joseph;
  /// Allowed deviation of every t(k+1) − t(k) from Ts, relative to Ts. Default 1e-9.
  double time_tolerance = 1e-9;
};

/// The time-varying design. Index k = 0..N for the samples, 0..N−1 for the steps.
struct LqTrackingDesign {
  double Ts = 0;           ///< control period, s
  VecX t;                  ///< sample times t_0..t_N
  MatX q_ref, qd_ref, qdd_ref;  ///< (N+1)×n reference samples
  MatX tau_ff;             ///< (N+1)×n feedforward τ_ff,k = rnea(q_ref,k, q̇_ref,k, q̈_ref,k)
  std::vector<MatX> Phi, Gamma;  ///< Φ_k, Γ_k, k = 0..N−1 (2n×2n, 2n×n)
  std::vector<MatX> K;     ///< K_k, k = 0..N−1 (n×2n), δτ_k = −K_k δx_k
  std::vector<MatX> P;     ///< P_k, k = 0..N (P_N = Q_N), cost-to-go matrices
  MatX Q, R, QN;           ///< the weights of the design (QN as used: given, or the DARE solution)
  DynamicsOptions dynamics;  ///< terms of the design model
  int coulomb_kink_samples = 0;  ///< samples whose linearisation has a Coulomb kink

  int steps() const { return static_cast<int>(K.size()); }  ///< N
  int dof() const { return static_cast<int>(q_ref.cols()); }
  const MatX& P0() const { return P.front(); }
  /// x_ref,k = [q_ref,k; q̇_ref,k] (k clamped to 0..N).
  VecX referenceState(int k) const;
  /// x_0ᵀ P_0 x_0 with x_0 = [q − q_ref,0; q̇ − q̇_ref,0]: the cost predicted by the LTV model.
  double predictedCost(const VecX& q, const VecX& qd) const;
};

/// Designs the tracking regulator (see the header comment). Q, QN: 2n×2n symmetric ⪰ 0 weights
/// on [q − q_ref; q̇ − q̇_ref]; R: n×n symmetric > 0 torque weight; Ts > 0 the spacing of the
/// reference samples. An empty QN (MatX()) selects the stationary DARE solution of the model
/// linearised at the last sample (dlqr, G.40): the gains then have no finite-horizon end effect
/// (they do not fade towards t_N) and K_{N−1} is the stationary gain the controller holds
/// afterwards. A given QN (e.g. Q) is the plain finite-horizon problem.
/// Throws BadInput for wrong sizes, non-finite values, fewer than 2 samples, unequal spacing, a
/// non-PSD Q/QN or non-PD R (the message names the argument and what is expected); Numerical
/// when the inertia matrix is not positive definite at a sample or (empty QN) the final model
/// has no stabilising DARE solution.
LqTrackingDesign designLqTracking(const Robot& robot, const LqTrackingReference& reference, double Ts,
                                  const MatX& Q, const MatX& R, const MatX& QN,
                                  const LqTrackingOptions& options = {});

/// One control instant of the controller's log.
struct LqTrackingSample {
  double t = 0;
  int k = 0;        ///< reference index used (clamped to N after the horizon)
  VecX error;       ///< x − x_ref,k (2n)
  VecX du;          ///< τ − τ_ff,k = −K_k (x − x_ref,k)
  VecX tau;         ///< the commanded torque
};

/// τ_k = τ_ff,k − K_k (x_k − x_ref,k). Must be sampled at the design's instants t_0 + k·Ts
/// (SimulationOptions::control_period = design.Ts, SimulationInput::t0 = t_0); before t_0 it
/// uses k = 0, after the horizon the last reference sample and K_{N−1}. Logs every call.
class LqTrackingController final : public Controller {
 public:
  /// Throws BadInput for an empty or inconsistent design.
  explicit LqTrackingController(LqTrackingDesign design);

  void reset() override { log_.clear(); }
  /// Throws BadInput when t is not a sample instant or the state size is wrong.
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;

  const std::vector<LqTrackingSample>& log() const { return log_; }
  const LqTrackingDesign& design() const { return d_; }

 private:
  LqTrackingDesign d_;  // a copy: the controller must not dangle
  std::vector<LqTrackingSample> log_;
};

/// Options of runLqTracking.
struct LqTrackingRunOptions {
  /// RK4 step of the plant, s; 0 selects Ts / 10.
  double integrator_step = 0.0;
  /// Terms of the simulated plant. Default: all on.
  DynamicsOptions plant;
};

/// A closed-loop run over the horizon [t_0, t_N] in the nonlinear simulator.
struct LqTrackingRun {
  std::vector<LqTrackingSample> log;  ///< control instants k = 0..N−1
  VecX final_error;        ///< x(t_N) − x_ref,N
  double max_position_error = 0;    ///< max over k = 0..N and joints of |q − q_ref,k|
  double final_position_error = 0;  ///< max over joints of |q(t_N) − q_ref,N|
  /// Σ_{k<N} e_kᵀQe_k + δτ_kᵀRδτ_k + e_NᵀQ_Ne_N accumulated along the nonlinear run.
  double cost = 0;
  double predicted_cost = 0;  ///< design.predictedCost(q0, qd0)
  double wall_time = 0;       ///< s, of the simulation
};

/// Simulates the robot (RK4, options.plant) from (q0, qd0) at t_0 under LqTrackingController
/// until t_N. Throws BadInput for bad sizes or options, Numerical when the simulation stops.
LqTrackingRun runLqTracking(const Robot& robot, const LqTrackingDesign& design, const VecX& q0,
                            const VecX& qd0, const LqTrackingRunOptions& options = {});

}  // namespace trajkit

#pragma once
// LQG joint servo of a robot about a rest configuration q₀ (spec/50 F.4, G, H): designed on the
// linearised, ZOH-discretised model, run as a sampled controller in the nonlinear simulator,
// and checked by Monte Carlo against the filter's predicted estimation-error covariance.
//
// Deviation coordinates δx = [q − q₀; q̇], δτ = τ − τ₀, τ₀ = g(q₀):
//   continuous  δẋ = A δx + B δτ  (control::lineariseAtRest)  →  Φ, Γ  (ZOH c2d at T_s, F.24)
//   regulator   u_k = −K x̂_{k|k},  K = dlqr(Φ, Γ, Q, R)  (G.40)
//   estimator   Kalman FILTER form (correction then prediction, spec/50 H), steady-state gains
//               of control::steadyStateKalman (the dual DARE):
//                 x̂_{k|k} = x̂_k + K^f (y_k − C x̂_k),   x̂_{k+1} = Φ x̂_{k|k} + Γ u_k
//   noise       torque noise w_k ~ N(0, diag σ_τ²), held over each period like the control, so
//               the discrete process noise is exactly Q_n = Γ diag(σ_τ²) Γᵀ; measurement
//               y_k = q_k − q₀ + z_k, z_k ~ N(0, σ_q² I), R_n = diag(σ_q²).
//   P           = Σ_{k|k}, the filtered covariance: the prediction of E (x_k − x̂_{k|k})(…)ᵀ
//               that runLqgServoMonteCarlo checks.
#include <optional>
#include <random>
#include <vector>

#include "trajkit/control/linalg.hpp"
#include "trajkit/control/riccati.hpp"
#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/model/robot.hpp"
#include "trajkit/sim/controller.hpp"

namespace trajkit {

/// Standard deviations of the two noise sources, one entry per joint.
struct LqgServoNoise {
  VecX position_std;  ///< σ_q of the joint-position measurement noise, rad (revolute) or m
  VecX torque_std;    ///< σ_τ of the torque process noise, N·m or N
};

/// The servo design: the discrete model, both gains, the covariances and the spectra.
struct LqgServoDesign {
  VecX q0;      ///< operating point (rest configuration)
  VecX tau0;    ///< τ₀ = g(q₀) (with the selected terms), the torque that holds q₀
  double Ts = 0;  ///< control period, s
  LqgServoNoise noise;      ///< the noise the filter was designed for
  DynamicsOptions dynamics; ///< terms of the design model (and of the Monte Carlo plant)
  MatX Phi, Gamma;  ///< ZOH discretisation of (A, B) at Ts (F.24)
  MatX C;           ///< n×2n output matrix [I 0] (y = q − q₀)
  MatX K;           ///< regulator gain, u = −K x̂_{k|k} (G.40)
  MatX S;           ///< stabilising solution of the regulator DARE (cost-to-go)
  MatX Kf;          ///< filter gain K^f = ΣCᵀ(CΣCᵀ + R_n)⁻¹ (written "L" in result files)
  MatX G;           ///< equivalent predictor gain G = ΦK^f (H.22a)
  MatX P;           ///< Σ_{k|k}, filtered error covariance
  MatX Sigma;       ///< Σ, predicted error covariance (solves the filter DARE)
  MatX Qn, Rn;      ///< discrete process and measurement noise covariances
  control::CVec regulatorPoles;   ///< eig(Φ − ΓK)
  control::CVec estimatorPoles;   ///< eig(Φ − GC) = eig(Φ − K^f CΦ)
  control::CVec closedLoopPoles;  ///< eig(lqgServoClosedLoopMatrix): the union of the two
  control::RiccatiSummary regulatorSummary, estimatorSummary;
};

/// Designs the servo about q₀ (see the header comment). Q: 2n×2n symmetric ⪰ 0 weight on
/// [q − q₀; q̇]; R: n×n symmetric > 0 torque weight; Ts > 0; every σ > 0 (the filter needs
/// R_n > 0 and the torque noise must excite every mode). `dynamics` selects the model terms;
/// switch friction off: Coulomb friction jumps at q̇ = 0 and has no linearisation at rest.
/// Throws BadInput for wrong sizes or values (message names the argument and the expected
/// shape), Numerical when a DARE has no stabilising solution.
LqgServoDesign designLqgServo(const Robot& robot, const VecX& q0, double Ts, const MatX& Q,
                              const MatX& R, const LqgServoNoise& noise,
                              const DynamicsOptions& dynamics);

/// The discrete closed loop of plant and servo in (x_k, x̂_k), x̂_k the prediction:
///   x_{k+1} = (Φ − ΓKK^fC) x_k − ΓK(I − K^fC) x̂_k,   x̂_{k+1} = FK^fC x_k + F(I − K^fC) x̂_k,
/// F = Φ − ΓK. By the separation principle its spectrum is eig(F) ∪ eig(Φ − GC).
MatX lqgServoClosedLoopMatrix(const LqgServoDesign& design);

/// One sample of the controller's own log, at a control instant.
struct LqgServoSample {
  double t = 0;
  VecX q, qd;   ///< the true (sampled) state
  VecX tau;     ///< the applied torque τ₀ + u + w
  VecX qhat;    ///< q₀ + the position part of x̂_{k|k}
  VecX error;   ///< x − x̂_{k|k} in deviation coordinates
};

/// The LQG controller: measures q with noise, runs the steady-state Kalman filter on the
/// discrete linear model and applies τ = τ₀ − K x̂_{k|k} + w, w the torque process noise (it
/// stands for an unmodelled disturbance and is not known to the filter). The first measurement
/// starts the estimate at rest: x̂_0 = [y_0; 0]. Every control instant is appended to log().
class LqgServoController final : public Controller {
 public:
  /// `noise` is what this controller injects (σ ≥ 0; zero gives the deterministic loop), not
  /// necessarily the design's; `seed` seeds the std::mt19937 at every reset(). Per instant the
  /// draws are: n measurement noises, then n torque noises (joint order).
  LqgServoController(LqgServoDesign design, LqgServoNoise noise, unsigned seed);

  void reset() override;
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;

  const std::vector<LqgServoSample>& log() const { return log_; }
  const LqgServoDesign& design() const { return d_; }

 private:
  LqgServoDesign d_;  // a copy: the controller must not dangle
  VecX sigmaQ_, sigmaTau_;
  unsigned seed_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  VecX xhat_;
  bool started_ = false;
  std::vector<LqgServoSample> log_;
};

/// Step-response figures of a servo log, per joint, against the initial offset q(0) − q₀.
struct LqgServoResponse {
  bool settled = true;  ///< every joint inside its band at the last sample
  /// Settling time, s: the first sample of the final stretch inside the band (the first sample
  /// time if never outside); empty for a joint outside the band at the end.
  std::vector<std::optional<double>> settling_time;
  VecX overshoot_pct;  ///< largest excursion past q₀, in % of the band reference
  VecX final_error;    ///< |q − q₀| at the last sample
};

/// Band per joint: band · |offset_i| (band · max|offset| for a joint that starts at q₀).
/// Throws BadInput for an empty log, wrong sizes, an all-zero offset or band ∉ (0, 1).
LqgServoResponse lqgServoResponse(const std::vector<LqgServoSample>& log, const VecX& q0,
                                  const VecX& offset, double band = 0.02);

/// Options of runLqgServoMonteCarlo (Ceres style: every field with its default).
struct LqgServoOptions {
  /// Simulated time of every run, s. Must be > 0.
  double duration = 2.0;
  /// RK4 step of the plant, s; 0 selects Ts / 5.
  double integrator_step = 0.0;
  /// Number of noisy runs, ≥ 2.
  int runs = 20;
  /// Noisy run k (0-based) uses seed + k; the noise-free response run uses seed 0.
  unsigned seed = 1;
  /// Settling band as a fraction of the initial offset (lqgServoResponse).
  double settling_band = 0.02;
};

/// Monte Carlo check of the predicted filtered covariance P.
struct LqgServoMonteCarlo {
  int runs = 0;
  unsigned seed = 0;
  double time = 0;  ///< the last control instant, where the end statistics are taken
  /// (1/N) Σ e eᵀ of e = x − x̂_{k|k} at the last instant (independent across runs; zero-mean
  /// estimator since the filter is unbiased).
  MatX empirical_covariance;
  VecX predicted_diag;  ///< diag P
  VecX empirical_diag;  ///< diag of empirical_covariance
  VecX ratio;           ///< empirical_diag / predicted_diag
  /// 3·sqrt(2/N): the zero-mean sample variance of N Gaussian samples has relative std sqrt(2/N).
  double tolerance = 0;
  bool pass = false;    ///< every |ratio − 1| ≤ tolerance
  /// Pooled over the second half of every run (correlated in time: informative only).
  MatX time_averaged_covariance;
  VecX time_averaged_ratio;
  long time_averaged_samples = 0;
  VecX rms_position_error_end;  ///< sqrt of the mean (q − q₀)² at the last instant, per joint
};

struct LqgServoSummary {
  LqgServoResponse response;  ///< of the noise-free run from q₀ + offset
  std::vector<LqgServoSample> nominal_log;    ///< the noise-free run
  LqgServoMonteCarlo monte_carlo;
  std::vector<LqgServoSample> first_run_log;  ///< noisy run 1 (seed options.seed)
  double simulation_wall_time = 0;  ///< s, summed over all runs
};

/// Runs the servo in the nonlinear simulator (RK4, design.dynamics, from q₀ + offset at rest):
/// once without noise (the response figures), then options.runs times with design.noise (the
/// covariance check). Throws BadInput for bad sizes or options, Numerical when a run stops.
LqgServoSummary runLqgServoMonteCarlo(const Robot& robot, const LqgServoDesign& design,
                                      const VecX& offset, const LqgServoOptions& options = {});

}  // namespace trajkit

#pragma once
// Outcome of a closed-loop simulation (Ruckig style: an explicit status, never NaN outputs).
#include <string>

#include "trajkit/core/types.hpp"

namespace trajkit {

enum class SimulationStatus {
  Finished,           ///< reached t0 + duration
  NumericalFailure,   ///< non-finite or diverged state, non-finite torque, or the dynamics failed
  StepSizeUnderflow,  ///< the adaptive step fell below SimulationOptions::min_step
  StepLimitReached,   ///< SimulationOptions::max_steps attempted steps were used up
};

const char* toString(SimulationStatus status);

/// The logged samples, row k of every matrix at time t(k). Rows stop at the last good sample
/// when the run fails.
struct SimulationLog {
  VecX t;        ///< sample times, s
  MatX q;        ///< joint positions, samples × joints
  MatX qd;       ///< joint velocities
  MatX qdd;      ///< joint accelerations of the plant at (q, q̇, τ)
  MatX tau;      ///< applied (held, limited) joint torques; at a control instant the new value
  VecX kinetic;  ///< kinetic energy, J (only with log_energy; otherwise empty)
  VecX potential;///< potential energy, J (zero when gravity is switched off)
  VecX energy;   ///< kinetic + potential, J
  MatX force;    ///< with an environment: the force the robot exerts on it (−f_env), samples × 3, N

  Eigen::Index size() const { return t.size(); }
};

/// What the run cost.
struct SimulationSummary {
  long steps = 0;             ///< accepted integrator steps
  long rejected_steps = 0;    ///< rejected by the error control (Dormand–Prince only)
  long rhs_evaluations = 0;   ///< forward-dynamics calls by the integrator
  long controller_calls = 0;
  long saturated_controls = 0;///< control instants (continuous evaluation: evaluations) at which the torque limits clipped τ
  double wall_time = 0;       ///< s

  /// e.g. "1234 steps (5 rejected), 7410 f-evals, 1000 controller calls, 0 saturated, wall 0.012 s"
  std::string briefReport() const;
};

struct SimulationResult {
  SimulationStatus status = SimulationStatus::Finished;
  std::string message;     ///< empty when Finished, otherwise what went wrong
  double final_time = 0;   ///< time of the last good state (t0 + duration when Finished)
  double failure_time = 0; ///< time at which the failure was detected (= final_time when Finished)
  VecX q_final, qd_final;  ///< last good state
  SimulationLog log;
  SimulationSummary summary;

  bool ok() const { return status == SimulationStatus::Finished; }
  /// One line: status, time reached, then the summary.
  std::string briefReport() const;
};

}  // namespace trajkit

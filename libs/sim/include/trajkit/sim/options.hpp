#pragma once
// Options of a closed-loop simulation (Ceres style: every field documented with its default).
#include <vector>

#include "trajkit/control/force_control.hpp"
#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"

namespace trajkit {

enum class Integrator {
  /// Classical 4th-order Runge–Kutta with a fixed step. Every interval between consecutive
  /// control or log instants is split into ceil(length / step) equal steps, so the integrator
  /// lands exactly on each instant.
  RK4,
  /// Dormand–Prince 5(4) with error control (Boost.Odeint runge_kutta_dopri5 in a controlled
  /// stepper), integrated segment by segment between control instants (no step crosses one:
  /// the torque jumps there), log samples inside a step from the method's dense output.
  /// Caveat: with Coulomb friction, a joint that sticks (|load| < friction at q̇ = 0) makes q̇
  /// chatter around 0 where the friction torque jumps; the error control then takes tiny steps
  /// and the run gets very slow (max_steps ends it). Regularising the Coulomb friction
  /// (Actuator::Tc_velocity > 0) removes the jump, and then this integrator handles sticking
  /// joints; with the exact model use RK4.
  DormandPrince,
};

/// When the controller is evaluated (spec/40 §7 general rules).
enum class ControllerEvaluation {
  /// At the control instants t0 + k·T_s, the torque held until the next one (zero-order hold).
  Sampled,
  /// At every stage of the integrator (every right-hand-side evaluation) with the stage's time
  /// and state, so the loop is the continuous-time closed loop. Only for controllers whose
  /// compute() is a function of (t, q, q̇) alone: the stages are not in time order, so a law
  /// that advances internal state per call (integrators, filters, adaptation, model stages)
  /// would be corrupted. The caller must ensure this; control_period then only sets the log grid.
  Continuous,
};

enum class TorqueLimitMode {
  Off,        ///< apply the controller's torque unchanged
  FromRobot,  ///< clip τ_i to ±robot.joints[i].limits.tau_max
  Explicit,   ///< clip τ_i to ±SimulationOptions::tau_max[i]
};

struct SimulationOptions {
  /// Length of the simulated interval [t0, t0 + duration], s. Must be > 0.
  double duration = 1.0;

  Integrator integrator = Integrator::DormandPrince;
  /// RK4: the largest step, s (see Integrator::RK4).
  double step = 1e-4;
  /// Dormand–Prince: error tolerances per state component, |err_i| ≤ abs_tol + rel_tol·(|x_i| + h|ẋ_i|).
  double abs_tol = 1e-9;
  double rel_tol = 1e-9;
  /// Dormand–Prince: first trial step, s (adapted from then on, kept across control instants).
  double initial_step = 1e-4;
  /// Dormand–Prince: a step controller that wants a step below this stops with StepSizeUnderflow.
  double min_step = 1e-12;
  /// Both integrators: the number of attempted steps (accepted + rejected) after which the
  /// run stops with StepLimitReached.
  long max_steps = 10'000'000;

  /// T_s: the controller is called at t0 + k·T_s and its torque held until the next call
  /// (zero-order hold). Default 1 ms, the book's torque period (spec/40 §5, RT-1).
  double control_period = 1e-3;
  /// Sampled (default) or Continuous (see ControllerEvaluation).
  ControllerEvaluation evaluation = ControllerEvaluation::Sampled;
  /// Log samples at t0 + k·log_period, plus one at the end time. 0 means: at every control instant.
  double log_period = 0.0;
  /// Also log the kinetic, potential and total energy at each sample.
  bool log_energy = false;

  TorqueLimitMode torque_limits = TorqueLimitMode::Off;
  /// For TorqueLimitMode::Explicit: one bound > 0 per joint (may be +inf), N·m or N.
  VecX tau_max;

  /// Which terms the plant (and the energy log) contains.
  DynamicsOptions dynamics;

  /// Contact planes acting on the TCP (spec/40 §1.5): the plant gets + ^BJ_vᵀ f_env. Empty:
  /// free space. The log then also holds the contact force.
  std::vector<ContactPlane> environment;

  /// A state component |q_i| or |q̇_i| above this is divergence (NumericalFailure).
  double divergence_limit = 1e8;
};

}  // namespace trajkit

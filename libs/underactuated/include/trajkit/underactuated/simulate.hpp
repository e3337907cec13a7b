#pragma once
// Simulation of the space robot under a SpaceController: classical RK4 with a fixed step on
// x = (q, q̇, z, W), z the controller's states and W = ∫ uᵀ Hᵀ q̇ dt the actuator work, with the
// invariants logged: p0 (conserved for any u) and T (T − T(0) = W, spec/60 §1.5).
#include <string>

#include "trajkit/underactuated/controllers.hpp"

namespace trajkit::underactuated {

struct SpaceSimulationOptions {
  double duration = 1.0;  ///< s, > 0
  int steps = 1000;       ///< RK4 steps over the duration
  int log_every = 1;      ///< log every k-th step (and always the last)
};

struct SpaceSimulationLog {
  VecX t;
  MatX q, qd, qdd, u;  ///< samples × 3 (u: × 2)
  MatX z;              ///< controller states
  VecX energy, momentum, work;
  MatX ee;             ///< p_E, samples × 2
  MatX q_desired;      ///< samples × 3, when the law has a reference (else 0 columns)
  MatX ee_desired;     ///< samples × 2, when the law tracks an end-effector path
};

struct SpaceSimulationResult {
  SpaceSimulationLog log;
  Vec3d q_final, qd_final;
  double max_momentum_drift = 0;        ///< max |p0(t) − p0(0)|
  double max_energy_balance_error = 0;  ///< max |T(t) − T(0) − W(t)|
};

/// Throws BadInput for bad options, Numerical (naming the time) when the state stops being
/// finite or the controller fails.
SpaceSimulationResult simulate(const PlanarFreeFloating2Link& model, const SpaceController& controller, const Vec3d& q0,
                               const Vec3d& qd0, const SpaceSimulationOptions& options);

}  // namespace trajkit::underactuated

#pragma once
// Closed-loop simulation of a robot: the continuous plant q̈ = forwardDynamics(q, q̇, τ)
// (spec/20 §13 item 18, (2.107)) driven by a sampled controller with zero-order hold
// (spec/40 §5, RT-1..RT-3).
#include "trajkit/core/types.hpp"
#include "trajkit/model/robot.hpp"
#include "trajkit/sim/controller.hpp"
#include "trajkit/sim/options.hpp"
#include "trajkit/sim/result.hpp"

namespace trajkit {

/// Initial state of the run.
struct SimulationInput {
  VecX q0;         ///< joint positions at t0
  VecX qd0;        ///< joint velocities at t0
  double t0 = 0;   ///< start time, s (the first control instant)
};

/// Runs the simulation. Throws BadInput for inconsistent sizes or options (non-positive
/// periods or tolerances, missing explicit torque limits) and passes through BadInput thrown
/// by the controller; every numerical problem is reported in the result's status instead.
SimulationResult simulate(const Robot& robot, Controller& controller, const SimulationInput& input,
                          const SimulationOptions& options = {});

}  // namespace trajkit

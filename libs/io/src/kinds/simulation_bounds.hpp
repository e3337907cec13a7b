#pragma once
// The check-time bound of a closed-loop simulation (dynamics.simulate, control.simulate).
#include "trajkit/core/error.hpp"
#include "trajkit/sim/options.hpp"

namespace trajkit::io {

/// A run that cannot finish or whose log would fill the disk is bad input, found by `check`
/// (reported at `where`, the duration or what sets it): controller calls duration/control_period,
/// RK4 steps duration/step (also bounded by max_steps at run time), log rows duration/log_period.
void requireBoundedRun(const SimulationOptions& o, const SourceLocation& where);

}  // namespace trajkit::io

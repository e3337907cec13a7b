#include "trajkit/sim/result.hpp"

#include <cstdio>

namespace trajkit {

const char* toString(SimulationStatus status) {
  switch (status) {
    case SimulationStatus::Finished: return "Finished";
    case SimulationStatus::NumericalFailure: return "NumericalFailure";
    case SimulationStatus::StepSizeUnderflow: return "StepSizeUnderflow";
    case SimulationStatus::StepLimitReached: return "StepLimitReached";
  }
  return "Unknown";
}

std::string SimulationSummary::briefReport() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%ld steps (%ld rejected), %ld f-evals, %ld controller calls, %ld saturated, wall %.3g s",
                steps, rejected_steps, rhs_evaluations, controller_calls, saturated_controls, wall_time);
  return buf;
}

std::string SimulationResult::briefReport() const {
  char buf[128];
  std::snprintf(buf, sizeof buf, "Simulation %s at t = %.6g s: ", toString(status),
                ok() ? final_time : failure_time);
  std::string line = buf + summary.briefReport();
  if (!message.empty()) line += " — " + message;
  return line;
}

}  // namespace trajkit

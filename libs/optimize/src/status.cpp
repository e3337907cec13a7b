// Ipopt ApplicationReturnStatus → trajkit Status, exit code and message (spec/70 §O5.4).
// The numeric values are those of IpReturnCodes_inc.h (Ipopt 3.11); this file needs no
// Ipopt header, so the mapping is testable on its own.
#include "trajkit/optimize/status.hpp"

#include <cstdio>

namespace trajkit::optimize {

Status fromIpopt(int code) {
  switch (code) {
    case 0: return Status::Optimal;
    case 1: return Status::Acceptable;
    case 2: return Status::Infeasible;
    case 3: return Status::Stalled;
    case 4: return Status::Diverged;
    case 5: return Status::Cancelled;
    case 6: return Status::Feasible;
    case -1: return Status::MaxIterations;
    case -2: return Status::RestorationFailed;
    case -3: return Status::NumericalError;
    case -4: return Status::TimeLimit;
    case -10: return Status::OverConstrained;
    case -11: return Status::InternalError;
    case -12: return Status::InvalidOption;
    case -13: return Status::InvalidNumber;
    default: return Status::InternalError;  // -100, -101, -102, -199 and anything unknown
  }
}

std::string_view ipoptReturnName(int code) {
  switch (code) {
    case 0: return "Solve_Succeeded";
    case 1: return "Solved_To_Acceptable_Level";
    case 2: return "Infeasible_Problem_Detected";
    case 3: return "Search_Direction_Becomes_Too_Small";
    case 4: return "Diverging_Iterates";
    case 5: return "User_Requested_Stop";
    case 6: return "Feasible_Point_Found";
    case -1: return "Maximum_Iterations_Exceeded";
    case -2: return "Restoration_Failed";
    case -3: return "Error_In_Step_Computation";
    case -4: return "Maximum_CpuTime_Exceeded";
    case -10: return "Not_Enough_Degrees_Of_Freedom";
    case -11: return "Invalid_Problem_Definition";
    case -12: return "Invalid_Option";
    case -13: return "Invalid_Number_Detected";
    case -100: return "Unrecoverable_Exception";
    case -101: return "NonIpopt_Exception_Thrown";
    case -102: return "Insufficient_Memory";
    case -199: return "Internal_Error";
    default: return "Unknown";
  }
}

std::string_view name(Status s) {
  switch (s) {
    case Status::Optimal: return "optimal";
    case Status::Acceptable: return "acceptable";
    case Status::Feasible: return "feasible";
    case Status::Infeasible: return "infeasible";
    case Status::Stalled: return "stalled";
    case Status::Diverged: return "diverged";
    case Status::Cancelled: return "cancelled";
    case Status::MaxIterations: return "max_iterations";
    case Status::RestorationFailed: return "restoration_failed";
    case Status::NumericalError: return "numerical_error";
    case Status::TimeLimit: return "time_limit";
    case Status::OverConstrained: return "over_constrained";
    case Status::InvalidOption: return "invalid_option";
    case Status::InvalidNumber: return "invalid_number";
    case Status::InternalError: return "internal_error";
    case Status::StartNotControllable: return "start_not_controllable";
  }
  return "internal_error";
}

int exitCode(Status s) {
  switch (s) {
    case Status::Optimal:
    case Status::Acceptable:
    case Status::Feasible: return 0;
    case Status::OverConstrained:
    case Status::InvalidOption: return 2;
    default: return 1;
  }
}

bool succeeded(Status s) { return exitCode(s) == 0; }

namespace {

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1e", v);
  return buf;
}

std::string withDetail(const std::string& text, const std::string& detail, const char* sep = ": ") {
  return detail.empty() ? text : text + sep + detail;
}

}  // namespace

std::string describe(Status s, const Diagnosis& d) {
  const std::string viol = sci(d.constraint_violation);
  switch (s) {
    case Status::Optimal:
      return withDetail("optimal", d.detail) + ", max violation " + viol;
    case Status::Acceptable:
      return "converged only to the acceptable tolerance (acceptable_tol " + sci(d.acceptable_tol) +
             "); result is feasible to " + viol + " — tighten scaling or raise max_iter" +
             (d.detail.empty() ? "" : " (" + d.detail + ")");
    case Status::Infeasible:
      return withDetail("no trajectory satisfies the constraints",
                        d.detail.empty() ? "" : "most violated at the returned point: " + d.detail);
    case Status::Stalled:
      return "stopped: step too small; feasible to " + viol +
             " — likely converged to round-off (check tolerances)";
    case Status::Diverged:
      return "iterates diverged: a variable is unbounded — add limits or bounds on T";
    case Status::Cancelled:
      return std::string(d.time_budget ? "cancelled by the time budget" : "cancelled by user") +
             " after " + std::to_string(d.iterations) + " iterations";
    case Status::Feasible:
      return "problem has no degrees of freedom; feasible point returned";
    case Status::MaxIterations:
      return "did not converge in " + std::to_string(d.iterations) + " iterations; last violation " +
             viol + "; try a better initial guess, regularisation, or a longer T" +
             (d.detail.empty() ? "" : " (most violated: " + d.detail + ")");
    case Status::RestorationFailed:
      return withDetail("could not reduce the constraint violation (likely infeasible or badly scaled)",
                        d.detail.empty() ? "" : "most violated: " + d.detail, "; ");
    case Status::NumericalError:
      return "linear algebra failure in the step computation (singular KKT): check for redundant "
             "constraints";
    case Status::TimeLimit:
      return "CPU time limit (max_cpu_time) reached after " + std::to_string(d.iterations) +
             " iterations";
    case Status::OverConstrained:
      return withDetail("more equality constraints than free variables", d.detail);
    case Status::InvalidOption:
      return withDetail("invalid solver option", d.detail);
    case Status::InvalidNumber:
      return withDetail("NaN/Inf in the model at the starting point or an iterate", d.detail);
    case Status::InternalError:
      return withDetail("solver error", d.detail);
    case Status::StartNotControllable:
      return withDetail("the start state cannot reach the end of the path", d.detail);
  }
  return "solver error";
}

}  // namespace trajkit::optimize

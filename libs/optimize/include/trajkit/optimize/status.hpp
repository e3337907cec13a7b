#pragma once
// The outcome of an optimisation, independent of the solver (spec/70 §O5.4): Ipopt's
// ApplicationReturnStatus mapped to a trajkit status, an exit code and a message that says
// what to change.
#include <string>
#include <string_view>

namespace trajkit::optimize {

enum class Status {
  Optimal,               ///< converged to tol
  Acceptable,            ///< converged only to acceptable_tol
  Feasible,              ///< no degrees of freedom; the feasible point is returned
  Infeasible,            ///< no point satisfies the constraints (locally)
  Stalled,               ///< step too small
  Diverged,              ///< iterates diverged
  Cancelled,             ///< stopped by the user or the wall-time budget
  MaxIterations,         ///< max_iter reached
  RestorationFailed,     ///< restoration phase could not reduce the violation
  NumericalError,        ///< linear algebra failure in the step computation
  TimeLimit,             ///< max_cpu_time reached
  OverConstrained,       ///< more equalities than free variables
  InvalidOption,         ///< an option Ipopt does not accept (e.g. an unavailable linear solver)
  InvalidNumber,         ///< NaN/Inf in the model
  InternalError,         ///< invalid problem definition, exceptions, memory
  StartNotControllable,  ///< TOPP reachability: the start state cannot reach the end
};

/// Ipopt 3.11 ApplicationReturnStatus value → Status (§O5.4; unknown values: InternalError).
Status fromIpopt(int application_return_status);

/// Ipopt's enum name for an ApplicationReturnStatus value ("Solve_Succeeded", ...; "Unknown").
std::string_view ipoptReturnName(int application_return_status);

/// Lower-case name used in result.json ("optimal", "max_iterations", ...).
std::string_view name(Status status);

/// Process exit code: 0 for optimal/acceptable/feasible, 2 for over_constrained and
/// invalid_option (bad input), 1 otherwise. Cancelled gives 1; a caller that was stopped by
/// SIGINT exits 130 itself.
int exitCode(Status status);

/// A solution is usable (optimal, acceptable, feasible): trajectories are written.
bool succeeded(Status status);

/// What describe() puts into the message.
struct Diagnosis {
  int iterations = 0;
  double constraint_violation = 0;  ///< unscaled, at the returned point
  double acceptable_tol = 1e-6;
  /// For optimal: the result ("T = 0.79960 s, J = 0.80466"); for infeasible,
  /// restoration_failed and max_iterations: the most violated constraint ("torque bound
  /// joint 2 at t ≈ 0.31 s (node 40) by 1.2"); otherwise any extra detail. May be empty.
  std::string detail;
  bool time_budget = false;  ///< Cancelled by the wall-time budget rather than by the user
};

/// The user-facing message of §O5.4 for a status, e.g. "did not converge in 3 iterations;
/// last violation 1.2e-02; try a better initial guess, regularisation, or a longer T".
std::string describe(Status status, const Diagnosis& diagnosis);

}  // namespace trajkit::optimize

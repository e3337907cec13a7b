#pragma once
// What a solve reports (spec/70 §O9.4 "solver" block), Ceres-Summary style.
#include <string>
#include <vector>

#include "trajkit/optimize/status.hpp"

namespace trajkit::optimize {

/// One Ipopt iteration as seen by intermediate_callback.
struct IterationRecord {
  int iter = 0;
  double obj = 0;     ///< objective (scaled problem's unscaled value, as Ipopt reports it)
  double inf_pr = 0;  ///< primal infeasibility (constraint violation, scaled problem)
  double inf_du = 0;  ///< dual infeasibility
  double mu = 0;      ///< barrier parameter
  double alpha_pr = 0, alpha_du = 0;
  bool restoration = false;  ///< iteration of the restoration phase
};

/// One violated constraint or bound at the returned point, for diagnoses. `kind` is a short
/// word ("defect", "dynamics", "torque bound", "velocity bound", "goal", "via", ...) chosen by
/// the problem that knows what its rows mean; joint and point are 0-based, −1 if not applicable.
struct Violation {
  std::string kind;
  int joint = -1;
  int point = -1;
  double t = 0;       ///< time of the point, s (NaN when not applicable)
  double amount = 0;  ///< by how much the row or bound is violated (≥ 0)
};

/// Evaluation counts of the NLP callbacks.
struct EvalCounts {
  int f = 0, grad_f = 0, g = 0, jac_g = 0, h = 0;
};

/// Primal–dual point returned by the solver (also the warm start of a later solve).
struct NlpPoint {
  std::vector<double> x, z_L, z_U, lambda, g;
  double objective = 0;
};

struct SolveSummary {
  Status status = Status::InternalError;
  int return_code = 0;        ///< Ipopt ApplicationReturnStatus value
  std::string return_name;    ///< its enum name, e.g. "Solve_Succeeded"
  std::string solver_return;  ///< SolverReturn passed to finalize_solution ("SUCCESS", ...); empty if not called
  std::string message;        ///< describe(status, ...)
  int iterations = 0;
  EvalCounts evals;
  double wall_time = 0;  ///< s, of the whole solve
  double cpu_time = 0;   ///< s, Ipopt's TotalCpuTime (includes the evaluations)
  double eval_time = 0;  ///< s (wall), spent in trajkit's callbacks
  double jac_time = 0;   ///< s (wall), spent in Jacobian value evaluations
  double objective = 0;
  double constraint_violation = 0;  ///< unscaled
  double dual_infeasibility = 0;
  double complementarity = 0;
  double kkt_error = 0;
  bool statistics_available = false;  ///< false when Ipopt aborted before iterating (§O6.4 item 2)
  bool time_budget_hit = false;       ///< cancelled by SolverOptions::wall_time
  std::vector<Violation> worst;       ///< largest violations (filled by the problem, not by solveNlp)
  std::vector<IterationRecord> history;
  NlpPoint solution;  ///< empty vectors when finalize_solution was not called
};

}  // namespace trajkit::optimize

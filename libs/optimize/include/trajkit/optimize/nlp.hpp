#pragma once
// A generic sparse nonlinear program and the one function that solves it with Ipopt
// (spec/70 §O6). Problems (collocation, TOPP, excitation design, ...) implement SparseNlp;
// solveNlp owns everything Ipopt-specific: options (§O6.3), the process-wide mutex (MUMPS is
// not thread-safe, §O6.4 item 3), exceptions (never cross Ipopt), the NULL-statistics guard,
// status mapping (§O5.4), progress and cancellation. No Ipopt header is included here.
//
//   minimise f(x)  subject to  x_l ≤ x ≤ x_u,  g_l ≤ g(x) ≤ g_u
//
// Conventions: 0-based sparse triplets; ±∞ bounds are given as ±infinity (solveNlp passes
// ±1e19 to Ipopt); x_l = x_u fixes a variable (Ipopt removes it), g_l = g_u is an equality.
// The Hessian (if any) is of the Lagrangian σ f + Σ λ_i g_i, lower triangle (row ≥ col), each
// (row, col) pair at most once.
#include <optional>
#include <vector>

#include "trajkit/optimize/solver_options.hpp"
#include "trajkit/optimize/summary.hpp"

namespace trajkit::optimize {

class SparseNlp {
 public:
  virtual ~SparseNlp() = default;

  // --- sizes, bounds, start -------------------------------------------------------------
  virtual int numVariables() const = 0;
  virtual int numConstraints() const = 0;
  /// Fills x_l, x_u (numVariables) and g_l, g_u (numConstraints).
  virtual void bounds(double* x_l, double* x_u, double* g_l, double* g_u) const = 0;
  /// Fills the primal starting point x (numVariables).
  virtual void startingPoint(double* x) const = 0;
  /// Warm-start multipliers (bound multipliers z_L, z_U of size numVariables, constraint
  /// multipliers lambda of size numConstraints). Return false when there are none (cold start);
  /// returning true makes solveNlp set `warm_start_init_point yes` with SolverOptions::warm_start.
  virtual bool warmStartMultipliers(double* z_L, double* z_U, double* lambda) const {
    (void)z_L; (void)z_U; (void)lambda;
    return false;
  }

  // --- functions (return false: "cannot evaluate at this x", Ipopt shortens the step) ----
  // `new_x` is true when x differs from the previous call's x (for caching). Exceptions are
  // allowed: solveNlp stops the solve and rethrows after Ipopt has returned.
  virtual bool objective(const double* x, bool new_x, double& f) = 0;
  virtual bool gradient(const double* x, bool new_x, double* grad_f) = 0;
  virtual bool constraints(const double* x, bool new_x, double* g) = 0;

  // --- Jacobian of g ----------------------------------------------------------------------
  virtual int jacobianNonzeros() const = 0;
  /// Row and column of every structural entry, in the order jacobianValues fills them.
  virtual void jacobianStructure(int* rows, int* cols) const = 0;
  virtual bool jacobianValues(const double* x, bool new_x, double* values) = 0;
  /// All constraints are linear (Ipopt `jac_c_constant`/`jac_d_constant yes`).
  virtual bool constraintsLinear() const { return false; }

  // --- optional exact Hessian of the Lagrangian --------------------------------------------
  virtual bool hasExactHessian() const { return false; }
  virtual int hessianNonzeros() const { return 0; }
  virtual void hessianStructure(int* rows, int* cols) const { (void)rows; (void)cols; }
  virtual bool hessianValues(const double* x, bool new_x, double obj_factor, const double* lambda,
                             bool new_lambda, double* values) {
    (void)x; (void)new_x; (void)obj_factor; (void)lambda; (void)new_lambda; (void)values;
    return false;
  }
  /// Variables that enter f or g nonlinearly (for the L-BFGS space, §O2.10); nullopt = all.
  virtual std::optional<std::vector<int>> nonlinearVariables() const { return std::nullopt; }

  // --- optional user scaling (SolverOptions::scaling == Scaling::User) ---------------------
  /// Fills the objective factor and per-variable / per-constraint factors; false = no scaling.
  virtual bool scaling(double& obj_scaling, double* x_scaling, double* g_scaling) const {
    (void)obj_scaling; (void)x_scaling; (void)g_scaling;
    return false;
  }

  /// Called once with the returned point (when Ipopt calls finalize_solution).
  virtual void finalize(const NlpPoint& point) { (void)point; }
};

/// Receives one record per Ipopt iteration (from intermediate_callback). Returning false
/// stops the solve (Status::Cancelled): this is how a user cancels.
class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  virtual bool iteration(const IterationRecord& record) = 0;
};

/// Prints "iteration, objective, constraint violation" on stderr every `every` iterations
/// (and the first), e.g. "  ipopt iter   10  objective 8.0466e-01  violation 3.1e-07".
class StderrProgress final : public ProgressSink {
 public:
  explicit StderrProgress(int every = 10) : every_(every < 1 ? 1 : every) {}
  bool iteration(const IterationRecord& record) override;

 private:
  int every_;
};

/// Solves the NLP with Ipopt (serialised by a process-wide mutex). Never throws for solver
/// failures — they are the summary's status; rethrows an exception raised inside the NLP's
/// callbacks once Ipopt has returned; throws BadInput for a pass-through option not on the
/// whitelist or an exact Hessian requested from an NLP that has none.
SolveSummary solveNlp(SparseNlp& nlp, const SolverOptions& options, ProgressSink* progress = nullptr);

/// "3.11.9": the Ipopt version trajkit was built against.
const char* ipoptVersion();

}  // namespace trajkit::optimize

#pragma once
// Time-optimal path parameterisation (spec/70 §O4): b_k = ṡ² at the gridpoints by
// reachability analysis — trajkit's own implementation of the TOPP-RA algorithm [PP18]
// (controllable sets backward with 2-variable LPs, a greedy forward pass) — or by the convex
// NLP of [V09] solved with Ipopt; the time law of §O4.4/§O4.8.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "trajkit/optimize/solver_options.hpp"
#include "trajkit/optimize/status.hpp"
#include "trajkit/optimize/summary.hpp"
#include "trajkit/optimize/path_coefficients.hpp"
#include "trajkit/optimize/topp_problem.hpp"

namespace trajkit::optimize {

/// Where and why a TOPP has no solution.
struct ToppFailure {
  int k = 0;            ///< gridpoint
  double s = 0;         ///< its path parameter
  std::string binding;  ///< "torque joint 2", "acceleration joint 1", "velocity", ...
};

struct ToppResult {
  /// optimal; infeasible (an empty controllable set); start_not_controllable; numerical_error
  /// (the forward pass found no admissible step although K_k was not empty); for the convex
  /// method any status of the Ipopt mapping (§O5.4).
  Status status = Status::InternalError;
  std::string message;
  std::vector<double> s;  ///< gridpoints (N + 1)
  std::vector<double> b;  ///< ṡ² at the gridpoints (N + 1)
  std::vector<double> a;  ///< s̈ on each interval, (b_{k+1} − b_k)/(2Δ_k) (N)
  std::vector<double> t;  ///< time of each gridpoint, t_0 = 0 (N + 1)
  double duration = 0;    ///< t_N
  /// Controllable sets K_k = [lo, hi] of ṡ² (reachability; empty for convex).
  std::vector<std::array<double, 2>> controllable;
  VecX b_max;  ///< velocity bound b̄_k at the gridpoints
  std::optional<SolveSummary> convex;  ///< the Ipopt solve (convex method)
  double runtime_setup = 0;  ///< s (wall): path coefficients and rows
  double runtime_solve = 0;  ///< s (wall): the passes, or the NLP solve
  std::optional<ToppFailure> failed_at;
  /// ∫‖τ‖²_W dt of the scheme's torques, Σ_k ‖τ_k‖²_W Δt_k (convex with w_energy > 0; else 0).
  double energy = 0;

  bool ok() const { return succeeded(status); }
};

/// Reachability analysis (§O4.6). Throws BadInput for an invalid problem (validate(), rows
/// that exclude 0); infeasibility is the result's status, with failed_at set.
ToppResult solveToppReachability(const ToppProblem& problem);
/// The passes alone (rows included), on coefficients the caller computed for the same problem
/// (computePathCoefficients); runtime_setup is 0.
ToppResult solveToppReachability(const ToppProblem& problem, const PathCoefficients& coefficients);

/// The convex NLP of §O4.5 in the variables b_0..b_N, solved by Ipopt through solveNlp with an
/// exact Hessian. `options` defaults for TOPP: toppSolverOptions(). `b_start` (N + 1 values,
/// e.g. half the reachability solution) replaces the default start b_k = 10⁻²·min(1, b̄_k).
ToppResult solveToppConvex(const ToppProblem& problem, const SolverOptions& options,
                           const std::vector<double>* b_start = nullptr);

/// The options of §O4.5: tol 1e-9, constr_viol_tol 1e-9, exact Hessian, bound_relax_factor 0,
/// max_iter 200, max_cpu_time 60.
SolverOptions toppSolverOptions();

/// t_{k+1} = t_k + 2Δ_k/(√b_k + √b_{k+1}) (§O4.4); throws Numerical when b_k = b_{k+1} = 0 on
/// an interval (the path stops).
std::vector<double> toppTimes(const std::vector<double>& s, const std::vector<double>& b);

}  // namespace trajkit::optimize

#pragma once
// Trajectory optimisation by direct collocation (spec/70 §O2–§O3, §O5): the problem, an initial
// guess, solver options → the optimal trajectory at the collocation points, its interpolant
// (§O2.12), the objective's terms and the limit ratios at points and between points.
//
//   CollocationProblem p = ...;                       // robot, limits, start, goal, objective
//   checkWellPosed(p);                                 // input errors first (BadInput)
//   InitialGuess g = fromPlanner(p, BlendKind::Quartic);
//   CollocationResult r = solveTrajectory(p, SolverOptions{}, g);
//   if (succeeded(r.summary.status)) use(r.sample(0.001));
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "trajkit/optimize/collocation_problem.hpp"
#include "trajkit/optimize/initial_guess.hpp"
#include "trajkit/optimize/nlp.hpp"
#include "trajkit/optimize/objective.hpp"

namespace trajkit::optimize {

/// Samples of a trajectory: row k at t[k].
struct SampledTrajectory {
  std::vector<double> t;
  MatX q, qd, qdd, tau;
};

/// Limit ratios |x_i| / limit_i per joint (NaN where the limit is infinite): at the
/// collocation points and between them (the interpolant sampled at 10 points per interval).
struct LimitReport {
  VecX tau_ratio_points, tau_ratio_between_points;
  VecX qd_ratio_points, qd_ratio_between_points;
  VecX qdd_ratio_points, qdd_ratio_between_points;
  VecX qdd_max_abs;                        ///< max |q̈_i| at points
  std::vector<int> saturated_tau, saturated_qd;  ///< points with ratio ≥ 1 − 1e-6, per joint
  double max_node_mismatch = 0;  ///< (T): interpolant at t_b minus the node values (q and q̇), max abs
  double max_defect = 0;         ///< max |defect| (collocation rows) at the solution
  double max_dynamics_residual = 0;  ///< max |tau − ID| at the points
  bool exceeded_between_points = false;  ///< some ratio between points > 1 + 1e-6
};

struct TranscriptionInfo {
  int intervals = 0, points = 0, variables = 0, constraints = 0, jacobian_nonzeros = 0, hessian_nonzeros = 0;
  std::uint64_t structure_hash = 0;
};

struct CollocationResult {
  SolveSummary summary;
  ObjectiveTerms objective;
  double duration = 0;
  std::vector<double> phase_durations;
  std::vector<int> phase_intervals;
  std::vector<bool> phase_fixed;
  /// Per collocation point (nodes and, for HS, midpoints in point order).
  std::vector<double> point_times;
  std::vector<int> point_phase;
  std::vector<bool> point_is_midpoint;
  MatX q, qd, qdd, tau;  ///< rows = points
  TranscriptionInfo transcription;
  LimitReport limits;
  std::string guess_source;
  double guess_duration = 0;  ///< T⁰ after time scaling
  double guess_time_scale = 1;
  bool exact_hessian = false;
  /// Tool-frame errors at the returned q (position m, orientation rad): the goal's (if a frame
  /// goal) and one entry per via (nullopt for joint vias).
  std::optional<FrameError> goal_frame_error;
  std::vector<std::optional<FrameError>> via_frame_errors;

  /// The collocation interpolant (§O2.12) at every multiple of dt and at every node time,
  /// with τ = ID(q, q̇, q̈) recomputed at the samples.
  SampledTrajectory sample(double dt) const;

  // for sample(): the problem the result belongs to
  const Robot* robot = nullptr;
  DynamicsOptions dynamics;
  Scheme scheme = Scheme::Trapezoidal;
};

/// Per-joint integrand weights of §O3.1 for a problem and its initial guess.
ObjectiveScales objectiveScales(const CollocationProblem& problem, const InitialGuess& guess);

/// Solves the collocation NLP. Input errors (BadInput) are thrown before Ipopt is called; solver
/// outcomes are in result.summary (status, message, the largest violations for failures).
CollocationResult solveTrajectory(const CollocationProblem& problem, const SolverOptions& options,
                                  const InitialGuess& guess, ProgressSink* progress = nullptr);

}  // namespace trajkit::optimize

#pragma once
// Initial guesses for the collocation (spec/70 §O5.1): from the classic joint planner
// (spec/30 §4.4.1 blends), from a straight-line quintic, or from any sampled trajectory (the
// trajectory.csv of an earlier solve), then scaled in time to the torque limits (Hollerbach).
#include <string>
#include <vector>

#include "trajkit/core/types.hpp"
#include "trajkit/planning/blend.hpp"
#include "trajkit/optimize/collocation_problem.hpp"

namespace trajkit::optimize {

/// A trajectory sampled densely in time (rows of q, qd, qdd at t[k], t[0] = 0), with the
/// durations of the phases (one per segment between consecutive waypoints).
struct InitialGuess {
  std::vector<double> t;
  MatX q, qd, qdd;
  std::vector<double> phase_durations;
  std::string source;     ///< "planner", "straight" or "file"
  double time_scale = 1;  ///< c of the Hollerbach scaling applied (1: none)

  double duration() const { return t.empty() ? 0 : t.back(); }
};

/// The spec/30 joint planner through the waypoints (at rest at both ends; `stop` vias exact),
/// with the problem's q̇max/q̈max, or where missing q̈⁰_i = (τmax_i − max|g_i|)/H_ii(q_start)
/// and q̇⁰_i = √(q̈⁰_i · max|Δq_i|) (§O5.1 item 2). Phase boundaries at the nominal passages.
InitialGuess fromPlanner(const CollocationProblem& problem, BlendKind blend);

/// Quintic rest-to-rest time law on straight lines between the waypoints; each segment's
/// duration is the shortest that keeps the quintic within q̇max and q̈max (peaks 15/8·d/T and
/// 10/√3·d/T²), 1 s where no limit applies.
InitialGuess straight(const CollocationProblem& problem);

/// Samples t, q, qd, qdd (e.g. read from a trajectory.csv); phases split at the samples
/// nearest to the vias' given times, else evenly in time.
InitialGuess fromSamples(const CollocationProblem& problem, std::vector<double> t, MatX q, MatX qd, MatX qdd);

/// Hollerbach's time-scaling factor c ≥ 1 (§O5.1 item 4, [H84]): t → c·t divides q̇ by c and q̈
/// by c², so the dynamic part D = τ − g(q) scales by 1/c²; c² = max(1, D/(τmax − g), −D/(g − τmin))
/// over the samples. Throws Numerical naming the sample and joint when g(q) itself is outside
/// the torque limits (static infeasibility).
double hollerbachScale(const Robot& robot, const DynamicsOptions& options, const InitialGuess& guess,
                       const JointLimits& limits);

/// The guess with time multiplied by c (q̇ / c, q̈ / c², phase durations · c).
InitialGuess scaleTime(const InitialGuess& guess, double c);

/// The same trajectory stretched to a total duration T (for fixed-time problems).
InitialGuess withDuration(const InitialGuess& guess, double T);

/// q, q̇, q̈ at time t by linear interpolation of the samples (held outside).
void sampleGuess(const InitialGuess& guess, double t, VecX& q, VecX& qd, VecX& qdd);

}  // namespace trajkit::optimize

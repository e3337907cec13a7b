#pragma once
// Sampling a continuous-time plan at the servo period Δt (§S5.2 [IMPL]) and the book's coarse /
// fine scheme (§S6.3: the planner computes every 50 ms, the joint processors refine every 10 ms
// by linear EXTRAPOLATION of the last two coarse samples).
#include <functional>
#include <vector>

#include "trajkit/core/types.hpp"
#include "trajkit/planning/trajectory.hpp"

namespace trajkit {

/// Samples of a trajectory. Row k of q, qd, qdd is the state at time t(k).
struct SampledTrajectory {
  VecX t;
  MatX q, qd, qdd;

  Eigen::Index size() const { return t.size(); }
};

/// Any continuous-time plan: fills q, q̇, q̈ (already sized to the dimension) at time t.
using StateFunction = std::function<void(double t, VecX& q, VecX& qd, VecX& qdd)>;

/// How the samples are placed (§S5.2 [IMPL]).
enum class SamplingMode {
  /// Default for servo output: times t₀ + kΔt (uniform multiples of Δt from t₀); across a
  /// replanning the new plan is entered with the overshoot r.
  FixedRate,
  /// The book's literal step 3: inside every segment step by Δt, shorten the last step so that
  /// it lands exactly on the switch time T−τ; the duplicated switch sample is emitted once.
  Book,
};

/// t = t₀ + kΔt for k = 0 … ⌈(t₁ − t₀)/Δt⌉ (the last sample is the first one at or after t₁,
/// up to 1e-9·Δt). Throws (bad input) unless Δt > 0 and t₁ ≥ t₀.
SampledTrajectory sampleFixedRate(const StateFunction& f, int dim, double t0, double t1,
                                  double dt);

/// The sample times of the Book mode over the absolute switch instants b₀ < b₁ < … < b_n
/// (segment j is [b_j, b_{j+1}]): b_j, b_j + Δt, …, then b_{j+1} exactly (the shortened last
/// step of §4.4.1 step 3); b_{j+1} is emitted once. A step within 1e-9·Δt of b_{j+1} is merged
/// into it. Shared by the joint (sampleBook) and the Cartesian planner (planCartesian). Throws
/// (bad input) unless Δt > 0, n ≥ 1 and the b_j increase strictly.
std::vector<double> bookSampleTimes(const std::vector<double>& switches, double dt);

/// Book mode: f at bookSampleTimes(switches, dt).
SampledTrajectory sampleBook(const StateFunction& f, int dim, const std::vector<double>& switches,
                             double dt);

/// A Trajectory from its start to its end (FixedRate: from startTime()).
SampledTrajectory sample(const Trajectory& traj, double dt,
                         SamplingMode mode = SamplingMode::FixedRate);

/// Options of the coarse/fine scheme; the book's values are the defaults.
struct CoarseFineOptions {
  double coarse_dt = 0.05;  ///< period of the higher-level planner (s)
  double fine_dt = 0.01;    ///< period of the joint processors (s)
};

/// Refine coarse samples (t_k, q_k) by linear extrapolation (§S6.3):
/// q(t) = q_k + (q_k − q_{k−1})·(t − t_k)/(t_k − t_{k−1}) for t ∈ [t_k, t_{k+1}), fine times
/// t_k + jΔ_fine; q̇ is that slope and q̈ = 0. Before the second coarse sample the slope is 0
/// (start at rest). The last coarse sample is emitted alone.
SampledTrajectory refineCoarseFine(const SampledTrajectory& coarse, double fineDt);

/// Sample f every coarse_dt on [t₀, t₁] (FixedRate) and refine every fine_dt.
SampledTrajectory sampleCoarseFine(const StateFunction& f, int dim, double t0, double t1,
                                   const CoarseFineOptions& options = {});

/// The StateFunction of a Trajectory. It refers to `traj`, which must outlive it.
StateFunction stateFunction(const Trajectory& traj);

}  // namespace trajkit

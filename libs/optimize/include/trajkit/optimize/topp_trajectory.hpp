#pragma once
// From a path parameterisation (s_k, b_k) to a time trajectory (spec/70 §O4.8): constant s̈
// on each interval, q = q(s), q̇ = q′ṡ, q̈ = q′s̈ + q″ṡ², τ = ID(q, q̇, q̈); and the limit ratios
// at the gridpoints and between them.
#include "trajkit/core/types.hpp"
#include "trajkit/optimize/topp.hpp"

namespace trajkit::optimize {

/// Samples of the timed path. Rows are samples; tau is filled when the problem has a robot.
struct ToppTrajectory {
  VecX t, s, sd;
  MatX q, qd, qdd, tau;
  Eigen::Index size() const { return t.size(); }
};

/// (s, ṡ, s̈) at time t (clamped to [0, duration]).
void toppPhaseState(const ToppResult& result, double t, double& s, double& sd, double& sdd);

/// Samples at t = 0, dt, 2dt, … and at every gridpoint time t_k, merged and sorted (a sample
/// within 1e-9·dt of t_k is replaced by t_k). The result must be ok().
ToppTrajectory sampleToppTrajectory(const ToppProblem& problem, const ToppResult& result, double dt);

/// Largest limit ratios per joint (|q̇|/q̇max; q̈ and τ against the bound on their side), at
/// the gridpoints (both one-sided accelerations at each) and at `per_interval` − 1 interior
/// times of every interval (§O4.8, §O2.12). NaN where the joint has no such limit; the τ
/// ratios need the robot (empty otherwise).
struct ToppLimitRatios {
  VecX qd_points, qd_between, qdd_points, qdd_between, tau_points, tau_between;
  int per_interval = 10;
};
ToppLimitRatios toppLimitRatios(const ToppProblem& problem, const ToppResult& result, int per_interval = 10);

}  // namespace trajkit::optimize

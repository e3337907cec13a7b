// spec/70 §O8.1 case C1: Puma 560 minimum time with torque and velocity limits, trapezoidal
// collocation, ID form with torque variables, ρ_τ = 1e-2 (normalised), L-BFGS, the planner's
// initial guess with Hollerbach scaling; N = 50, 100, 200; and case C4, the same with the exact
// Hessian; C3, C1 with Hermite–Simpson, and C5, C1 in the forward-dynamics form (the other
// L-BFGS time-objective cases the collocation defaults must keep fast). Reported per run: wall
// time of the solve (the benchmark time), Ipopt's CPU time, iterations, time per Jacobian
// evaluation, the optimum T.
// The answer is checked against §O7 R-M1 first (see the tolerance below): a fast wrong answer fails.
//
// C1 before/after the collocation defaults for time objectives of trajectory_optimizer.cpp
// (L-BFGS memory 2, MUMPS compressed ordering), one binary and session, the options forced by a
// temporary (uncommitted) Ipopt option hook: "before" = main's limited_memory_max_history 6 and
// mumps_permuting_scaling 0 (no matching, so no compressed ordering), "m = 2" only the latter. Medians of 3, 2026-12-21, on the shared 2-core machine
// under load ≈ 12 (wall ≈ 3× CPU), so CPU time is the comparable figure:
//   N     iterations        CPU ms: before / m = 2 / after     wall ms: before / after
//   50    27 / 30 / 30      380 / 294 / 276                    1335 /  953
//   100   31 / 30 / 30      860 / 570 / 397                    3162 / 1461
//   200   33 / 33 / 33     1892 / 1175 / 932                   6178 / 2804
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "trajkit/io/robot_file.hpp"
#include "trajkit/optimize/trajectory_optimizer.hpp"

namespace {

using namespace trajkit;
using namespace trajkit::optimize;

CollocationProblem pumaC1(const Robot& robot, int N) {
  CollocationProblem p;
  p.robot = &robot;
  p.limits = unlimited(6);
  p.limits.qd_max << 3, 3, 3, 6, 6, 6;
  p.limits.tau_max << 97.6, 186.4, 89.4, 24.2, 20.1, 21.3;
  p.limits.tau_min = -p.limits.tau_max;
  const double pi = std::acos(-1.0);
  VecX qa(6), qb(6);
  qa << -pi / 3, -pi / 6, pi / 6, -pi / 4, pi / 4, -pi / 2;
  qb << pi / 3, pi / 6, -pi / 3, pi / 4, -pi / 4, pi / 2;
  p.start = {qa, VecX::Zero(6), std::nullopt};
  p.goal = {qb, VecX::Zero(6), std::nullopt};
  p.dynamics.friction = false;
  p.objective.time = 1;
  p.objective.reg_torque = 1e-2;
  p.intervals = N;
  return p;
}

// §O8.1's expected T: C1 (and C4, C5 "as C1"), C3 (N = 50, 100; none given for 200).
double expectedT(int N, Scheme scheme) {
  if (scheme == Scheme::HermiteSimpson) return N == 50 ? 0.7994272 : 0.7993415;
  return N == 50 ? 0.8001954 : N == 100 ? 0.7995960 : 0.7994033;
}

// `hessian`: Hessian::LimitedMemory (C1, C3, C5) or Hessian::Exact (C4, which may end "acceptable":
// spec/70 §O2.10 measured that for minimum time too; the counter `optimal` says which).
void pumaMinTime(benchmark::State& state, Hessian hessian, Scheme scheme = Scheme::Trapezoidal,
                 DynamicsForm form = DynamicsForm::Inverse) {
  const int N = static_cast<int>(state.range(0));
  const Robot robot = loadRobot("puma560");
  CollocationProblem p = pumaC1(robot, N);
  p.scheme = scheme;
  p.form = form;
  checkWellPosed(p);
  InitialGuess g = fromPlanner(p, BlendKind::Quartic);
  g = scaleTime(g, hollerbachScale(robot, p.dynamics, g, p.limits));
  SolverOptions options;
  options.hessian = hessian;
  SolveSummary summary;
  double T = 0;
  for (auto _ : state) {
    const CollocationResult r = solveTrajectory(p, options, g);
    summary = r.summary;
    T = r.phase_durations.empty() ? 0.0 : r.phase_durations[0];
    benchmark::DoNotOptimize(T);
  }
  // trajkit's Puma 560 includes the rotors' gyroscopic terms; the spec's prototype values
  // (expectedT) differ from trajkit's by up to 6e-5 relative at ρ = 1e-2 (measured), so the
  // check is 1e-3 relative: it catches a wrong optimum, not the model difference.
  const bool converged = summary.status == Status::Optimal || (hessian == Hessian::Exact && summary.status == Status::Acceptable);
  const double expected = expectedT(N, scheme);
  if (!converged || std::abs(T - expected) > 1e-3 * expected) {
    state.SkipWithError("wrong answer");
    std::fprintf(stderr, "N = %d: status %s, T = %.9f (expected %.7f)\n", N, std::string(name(summary.status)).c_str(), T,
                 expected);
    return;
  }
  state.counters["iterations"] = summary.iterations;
  state.counters["T_s"] = T;
  state.counters["jac_evals"] = summary.evals.jac_g;
  state.counters["jac_eval_us"] = 1e6 * summary.jac_time / std::max(1, summary.evals.jac_g);
  state.counters["eval_share"] = summary.eval_time / summary.wall_time;
  state.counters["ipopt_cpu_s"] = summary.cpu_time;
  state.counters["optimal"] = summary.status == Status::Optimal ? 1 : 0;
}

void BM_PumaMinTimeC1(benchmark::State& state) { pumaMinTime(state, Hessian::LimitedMemory); }
void BM_PumaMinTimeC4(benchmark::State& state) { pumaMinTime(state, Hessian::Exact); }
void BM_PumaMinTimeC3(benchmark::State& state) { pumaMinTime(state, Hessian::LimitedMemory, Scheme::HermiteSimpson); }
void BM_PumaMinTimeC5(benchmark::State& state) {
  pumaMinTime(state, Hessian::LimitedMemory, Scheme::Trapezoidal, DynamicsForm::Forward);
}
BENCHMARK(BM_PumaMinTimeC1)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PumaMinTimeC4)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PumaMinTimeC3)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PumaMinTimeC5)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

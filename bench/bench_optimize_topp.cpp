// Time-optimal path parameterisation against TOPP-RA 0.6.2 (spec/70 §O8.2; the issue's
// figures for TOPP-RA, measured on this machine type).
//   * BM_ToppSpline/<scheme>/<K> — the clamped 6-DOF spline (knots s = 0..4), |q̇| and
//     |q̈| limits, K uniform gridpoints, rest to rest, reachability. One iteration is one solve:
//     path evaluation at the points the scheme needs, the rows, both passes and the time law
//     (solveToppReachability); the spline is built once, outside the loop. Counters: duration
//     [s], the sampled max ratios (10 samples per interval plus the gridpoints, max over joints),
//     for interpolation the relative deviation from TOPP-RA's duration (dev_toppra), and
//     cpu_vs_toppra: this thread's CPU time per solve over TOPP-RA's published one at the same K
//     (K = 100, 200, 500; the target is ≤ 0.5; for midpoint against TOPP-RA's interpolation).
//   * BM_ToppPuma/<P1|P2>/<scheme>/<K> — §O8.2 P1 (straight line) and P2 (natural spline) of
//     the Puma 560 with the R-M1 torque and velocity limits (3 ID calls per evaluation point).
//   * BM_ToppPumaConvex/<P1|P2>/<K> — the same, midpoint scheme, Ipopt (R4).
// Before timing, each case checks its duration against the reference (§O8: a fast wrong answer
// is a failure) and skips with an error otherwise.
//   bench_optimize_topp --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <map>
#include <memory>
#include <numbers>

#include "trajkit/io/robot_file.hpp"
#include "trajkit/optimize/topp.hpp"
#include "trajkit/optimize/topp_trajectory.hpp"

namespace {

using namespace trajkit;
using namespace trajkit::optimize;

VecX vec(std::initializer_list<double> v) {
  VecX x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double e : v) x[i++] = e;
  return x;
}

/// The clamped spline and limits.
struct SplineCase {
  std::unique_ptr<CubicSplinePath> path;
  PathLimits limits;
  SplineCase() {
    MatX w(5, 6);
    w << 0, 0, 0, 0, 0, 0,
         0.5, -0.4, 0.8, 0.3, -0.6, 0.2,
         1.0, 0.2, 0.3, -0.5, 0.4, 0.9,
         0.4, 0.7, -0.6, 0.8, 0.1, -0.3,
         -0.2, 0.3, 0.5, 0, -0.4, 0.6;
    path = std::make_unique<CubicSplinePath>(w, std::vector<double>{0, 1, 2, 3, 4}, SplineBc::Clamped);
    limits.qd_max = vec({2, 2, 2.5, 3, 3, 4});
    limits.qdd_max = vec({5, 5, 6, 8, 8, 10});
  }
};
const SplineCase& splineCase() {
  static const SplineCase c;
  return c;
}

/// TOPP-RA 0.6.2's durations on the spline case (the issue; K = 1000 from its fine-grid list).
const std::map<int, double> kToppraDuration = {{100, 2.929308}, {200, 2.865729}, {500, 2.824742}, {1000, 2.810517}};
/// TOPP-RA 0.6.2's CPU time per solve on the spline case [s] (the issue; none published for K = 1000).
const std::map<int, double> kToppraCpu = {{100, 114.5e-6}, {200, 231.9e-6}, {500, 571.5e-6}};

/// CPU time of this thread [s]: the benchmark's own clock, read around the timed loop for the
/// ratio to TOPP-RA's figure.
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct PumaCase {
  Robot robot = loadRobot("puma560");
  std::unique_ptr<GeometricPath> line, spline;
  PathLimits limits;
  PumaCase() {
    const double pi = std::numbers::pi;
    const VecX qA = vec({-pi / 3, -pi / 6, pi / 6, -pi / 4, pi / 4, -pi / 2});
    const VecX qB = vec({pi / 3, pi / 6, -pi / 3, pi / 4, -pi / 4, pi / 2});
    line = std::make_unique<LinePath>(qA, qB);
    MatX w(4, 6);
    w.row(0) = qA.transpose();
    w.row(1) = vec({-0.3, 0.2, -0.2, 0.3, -0.2, -0.5}).transpose();
    w.row(2) = vec({0.4, 0.5, -0.6, 0.5, 0.1, 0.6}).transpose();
    w.row(3) = qB.transpose();
    spline = std::make_unique<CubicSplinePath>(w, std::vector<double>{0, 1.0 / 3, 2.0 / 3, 1}, SplineBc::Natural);
    limits.tau_max = vec({97.6, 186.4, 89.4, 24.2, 20.1, 21.3});
    limits.qd_max = vec({3, 3, 3, 6, 6, 6});
  }
  ToppProblem problem(bool p2, int K, ToppScheme scheme) const {
    ToppProblem p;
    p.robot = &robot;
    p.dynamics = {true, Armature::full, false};
    p.dynamics.armature = Armature::reflected;  // the model of the R-M1 references
    p.path = p2 ? spline.get() : line.get();
    p.limits = limits;
    p.grid = uniformGrid(*p.path, K - 1);
    p.scheme = scheme;
    return p;
  }
};
const PumaCase& pumaCase() {
  static const PumaCase c;
  return c;
}

/// §O7 R-M1 / §O8.2 reference durations, N = K − 1 intervals (interpolation: TOPP-RA's R1).
double pumaReference(bool p2, int K, ToppScheme scheme) {
  const int N = K - 1;
  if (scheme == ToppScheme::Midpoint) {
    if (N == 100) return p2 ? 0.8233670 : 0.8168891;
    if (N == 1000) return p2 ? 0.8232452 : 0.8166407;
  } else {
    if (N == 100) return p2 ? 0.8239512 : 0.8175612;
    if (N == 1000) return p2 ? 0.8233054 : 0.8167095;
  }
  return NAN;
}

void reportRatios(benchmark::State& state, const ToppProblem& p, const ToppResult& r) {
  const ToppLimitRatios lr = toppLimitRatios(p, r, 10);
  auto maxOf = [](const VecX& a, const VecX& b) {
    double m = 0;
    for (const VecX* v : {&a, &b})
      for (Eigen::Index i = 0; i < v->size(); ++i)
        if (!std::isnan((*v)[i])) m = std::max(m, (*v)[i]);
    return m;
  };
  state.counters["ratio_v"] = maxOf(lr.qd_points, lr.qd_between);
  if (p.limits.qdd_max.size()) state.counters["ratio_a"] = maxOf(lr.qdd_points, lr.qdd_between);
  if (p.limits.hasTorque()) state.counters["ratio_tau"] = maxOf(lr.tau_points, lr.tau_between);
}

void BM_ToppSpline(benchmark::State& state, ToppScheme scheme) {
  const int K = static_cast<int>(state.range(0));
  const SplineCase& c = splineCase();
  ToppProblem p;
  p.path = c.path.get();
  p.limits = c.limits;
  p.grid = uniformGrid(*c.path, K - 1);
  p.scheme = scheme;
  const ToppResult check = solveToppReachability(p);
  if (!check.ok()) {
    state.SkipWithError(check.message.c_str());
    return;
  }
  if (scheme == ToppScheme::Interpolation) {
    const double ref = kToppraDuration.at(K), dev = (check.duration - ref) / ref;
    state.counters["dev_toppra"] = dev;
    if (std::abs(dev) > 1e-6) {
      state.SkipWithError("duration differs from TOPP-RA's by more than 1e-6 relative");
      return;
    }
  }
  const double cpu0 = threadCpuSeconds();
  for (auto _ : state) {
    ToppResult r = solveToppReachability(p);
    benchmark::DoNotOptimize(r.duration);
  }
  const double cpuPerSolve = (threadCpuSeconds() - cpu0) / static_cast<double>(state.iterations());
  if (const auto t = kToppraCpu.find(K); t != kToppraCpu.end()) state.counters["cpu_vs_toppra"] = cpuPerSolve / t->second;
  state.counters["duration"] = check.duration;
  reportRatios(state, p, check);
}

void BM_ToppPuma(benchmark::State& state, bool p2, ToppScheme scheme) {
  const int K = static_cast<int>(state.range(0));
  const ToppProblem p = pumaCase().problem(p2, K, scheme);
  const ToppResult check = solveToppReachability(p);
  const double ref = pumaReference(p2, K, scheme);
  if (!check.ok() || (!std::isnan(ref) && std::abs(check.duration - ref) / ref > 1e-6)) {
    state.SkipWithError(check.ok() ? "duration differs from the §O7 reference" : check.message.c_str());
    return;
  }
  for (auto _ : state) {
    ToppResult r = solveToppReachability(p);
    benchmark::DoNotOptimize(r.duration);
  }
  state.counters["duration"] = check.duration;
  state.counters["setup_s"] = check.runtime_setup;
  state.counters["solve_s"] = check.runtime_solve;
  reportRatios(state, p, check);
}

void BM_ToppPumaConvex(benchmark::State& state, bool p2) {
  const int K = static_cast<int>(state.range(0));
  const ToppProblem p = pumaCase().problem(p2, K, ToppScheme::Midpoint);
  const ToppResult reach = solveToppReachability(p);
  ToppResult check = solveToppConvex(p, toppSolverOptions());
  if (!check.ok() || std::abs(check.duration - reach.duration) / reach.duration > 1e-7) {
    state.SkipWithError(check.ok() ? "convex and reachability differ by more than 1e-7" : check.message.c_str());
    return;
  }
  for (auto _ : state) {
    ToppResult r = solveToppConvex(p, toppSolverOptions());
    benchmark::DoNotOptimize(r.duration);
  }
  state.counters["duration"] = check.duration;
  state.counters["iterations"] = check.convex->iterations;
}

}  // namespace

BENCHMARK_CAPTURE(BM_ToppSpline, interpolation, ToppScheme::Interpolation)->Arg(100)->Arg(200)->Arg(500)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ToppSpline, midpoint, ToppScheme::Midpoint)->Arg(100)->Arg(200)->Arg(500)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ToppPuma, P1_interpolation, false, ToppScheme::Interpolation)->Arg(101)->Arg(201)->Arg(501)->Arg(1001)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ToppPuma, P1_midpoint, false, ToppScheme::Midpoint)->Arg(101)->Arg(201)->Arg(501)->Arg(1001)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ToppPuma, P2_interpolation, true, ToppScheme::Interpolation)->Arg(101)->Arg(201)->Arg(501)->Arg(1001)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ToppPuma, P2_midpoint, true, ToppScheme::Midpoint)->Arg(101)->Arg(201)->Arg(501)->Arg(1001)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ToppPumaConvex, P1, false)->Arg(101)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ToppPumaConvex, P2, true)->Arg(101)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

// Planning and sampling throughput on a 20-via-point Cartesian path of the PUMA 560 (Paul's
// drive transform, quartic blends, book §4.5.2), at the servo period Δt = 10 ms:
//   * BM_CartesianPlanBuild  — planning only (CartesianPlan::build: 21 segments incl. the stop);
//   * BM_CartesianSampleNoIK — planning + T_{0,m}(t), v, a, ω, ε at every sample (no IK);
//   * BM_CartesianSampleIK   — planCartesian: the above + closed-form inverse geometry with
//                              branch continuity and q̇, q̈ through the Jacobian at every sample;
//   * BM_JointPlanSample     — the joint-space planner (§4.4.1) through the same 20 points' joint
//                              vectors, sampled at 10 ms.
// items_per_second is samples per second. Before timing, the program checks that the sampled
// path ends on the last goal frame (1e-9) and exits non-zero otherwise.
//   bench_planning --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "trajkit/io/robot_file.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/planning/cartesian_planner.hpp"
#include "trajkit/planning/joint_planner.hpp"
#include "trajkit/planning/sampling.hpp"

namespace {

using namespace trajkit;

constexpr int kVias = 20;

struct Setup {
  Robot robot = loadRobot("puma560");
  VecX q_start;
  std::vector<VecX> q_goals;             // joint vectors of the goals (for the joint planner)
  std::vector<CartesianViaPoint> vias;   // goal frames T_{0,m} = FK(q_goal)
  CartesianPlannerOptions options;

  Setup() {
    const double d = M_PI / 180;
    q_start = (VecX(6) << 0, -100 * d, 170 * d, 0, 60 * d, 0).finished();
    // A deterministic tour around the start: every joint swings by up to ±12°, so the
    // straight lines between the goals stay on one branch and inside the joint limits.
    for (int k = 1; k <= kVias; ++k) {
      VecX q = q_start;
      for (int i = 0; i < 6; ++i) q[i] += 12 * d * std::sin(0.9 * k + 1.3 * i);
      q_goals.push_back(q);
      CartesianViaPoint v;
      v.coord = CoordFrame::stationary(Frame());
      v.pos = flangeFrame(robot, q);
      v.tool = Frame();
      v.label = "goal " + std::to_string(k);
      vias.push_back(v);
    }
    options.blend = BlendKind::Quartic;
    options.orientation = OrientationMode::PaulDrive;
    options.limits = {0.2, 1.0, 1.0, 4.0};
    options.dt = 0.01;
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

void check() {
  const Setup& s = setup();
  const CartesianTrajectory traj = planCartesian(s.robot, s.q_start, s.vias, s.options);
  const Frame end = flangeFrame(s.robot, traj.samples.back().q);
  const Frame goal = s.vias.back().pos;
  const double err = (end.p - goal.p).norm() + (end.R - goal.R).norm();
  std::printf("20-via Cartesian path: %zu samples, duration %.3f s, final error %.2e\n",
              traj.samples.size(), traj.plan.duration(), err);
  if (!(err < 1e-9)) {
    std::fprintf(stderr, "bench_planning: the path does not end on the last goal (error %g)\n", err);
    std::exit(1);
  }
}

void BM_CartesianPlanBuild(benchmark::State& state) {
  const Setup& s = setup();
  const Frame start = flangeFrame(s.robot, s.q_start);
  for (auto _ : state) {
    CartesianPlan plan = CartesianPlan::build(start, s.vias, s.options);
    benchmark::DoNotOptimize(plan);
  }
}
BENCHMARK(BM_CartesianPlanBuild)->Unit(benchmark::kMicrosecond);

void BM_CartesianSampleNoIK(benchmark::State& state) {
  const Setup& s = setup();
  const Frame start = flangeFrame(s.robot, s.q_start);
  std::int64_t samples = 0;
  for (auto _ : state) {
    const CartesianPlan plan = CartesianPlan::build(start, s.vias, s.options);
    const double tEnd = plan.duration();
    for (long k = 0; k * s.options.dt <= tEnd; ++k) {
      CartesianState st = plan.at(k * s.options.dt);
      benchmark::DoNotOptimize(st);
      ++samples;
    }
  }
  state.SetItemsProcessed(samples);
}
BENCHMARK(BM_CartesianSampleNoIK)->Unit(benchmark::kMillisecond);

void BM_CartesianSampleIK(benchmark::State& state) {
  const Setup& s = setup();
  std::int64_t samples = 0;
  for (auto _ : state) {
    CartesianTrajectory traj = planCartesian(s.robot, s.q_start, s.vias, s.options);
    samples += static_cast<std::int64_t>(traj.samples.size());
    benchmark::DoNotOptimize(traj);
  }
  state.SetItemsProcessed(samples);
}
BENCHMARK(BM_CartesianSampleIK)->Unit(benchmark::kMillisecond);

void BM_JointPlanSample(benchmark::State& state) {
  const Setup& s = setup();
  JointPlannerInput in;
  in.q_start = s.q_start;
  for (const VecX& q : s.q_goals) in.via.push_back({q});
  in.qd_max = VecX::Constant(6, 2.0);
  in.qdd_max = VecX::Constant(6, 5.0);
  std::int64_t samples = 0;
  for (auto _ : state) {
    const JointPlan plan = planJoint(in);
    SampledTrajectory out = sample(plan.trajectory, 0.01);
    samples += out.size();
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(samples);
}
BENCHMARK(BM_JointPlanSample)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  check();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

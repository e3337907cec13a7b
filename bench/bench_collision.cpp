// Collision queries and planning on the PUMA cell scenes of spec/80 §S5.4:
// collision checks and clearance (signed distance over every enabled pair) per configuration,
// and planning time per scene and planner (δ = 0.01 rad, certified final path). Each planning
// iteration uses a new seed; the counters report success, the certified fraction and the path length.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>

#include "trajkit/collision/plan.hpp"
#include "trajkit/collision/reference_scenes.hpp"
#include "trajkit/io/robot_file.hpp"

namespace {

using namespace trajkit;
using namespace trajkit::collision;

const Robot& cell() {
  static const Robot r = loadRobot("puma_book_cell");
  return r;
}

std::unique_ptr<CollisionWorld> world(const std::string& scene, Backend backend = Backend::Broadphase) {
  WorldOptions o;
  o.backend = backend;
  return std::make_unique<CollisionWorld>(cell(), referenceProblem(scene).scene, buildAcm(cell(), AcmOptions{}), o);
}

std::vector<VecX> randomConfigurations(int count) {
  std::uint64_t state = 99;
  std::vector<VecX> out;
  for (int k = 0; k < count; ++k) {
    VecX q(6);
    for (int i = 0; i < 6; ++i) {
      const JointLimits& l = cell().joints[i].limits;
      q[i] = l.q_min + (l.q_max - l.q_min) * portableUniform(state);
    }
    out.push_back(q);
  }
  return out;
}

void BM_CollisionCheck(benchmark::State& st, const std::string& scene, Backend backend) {
  const auto w = world(scene, backend);
  const std::vector<VecX> qs = randomConfigurations(1000);
  std::size_t k = 0, free = 0;
  for (auto _ : st) {
    free += !w->inCollision(qs[k++ % qs.size()]);
  }
  st.counters["checks_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["valid_fraction"] = static_cast<double>(free) / st.iterations();
}

/// clr(q) (§S2.8): the static obstacle tree with the pruning distance callback (broadphase) or
/// the pairs sorted by their bounding-sphere lower bounds (pairwise); identical answers.
void BM_Clearance(benchmark::State& st, const std::string& scene, Backend backend) {
  const auto w = world(scene, backend);
  const std::vector<VecX> qs = randomConfigurations(1000);
  std::size_t k = 0;
  w->resetCounters();
  for (auto _ : st) benchmark::DoNotOptimize(w->clearance(qs[k++ % qs.size()]).d);
  st.counters["clearances_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["pair_distances_per_s"] =
      benchmark::Counter(static_cast<double>(w->counters().distance_queries), benchmark::Counter::kIsRate);
}

/// CPU time of the whole process (all threads: PRM* checks for solutions in a second thread),
/// robust against a loaded machine where wall-clock times are not.
double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// One planner on one scene (spec/80 §S5.5, with `optimize: false`: every planner stops at its
/// first exact solution; 5 s limit). Each iteration uses a new seed (1000, 1001, ...). Counters:
/// success = OMPL exact solution; certified = the final (repaired, simplified) path certified,
/// i.e. status solved; median/max wall time of the whole planCollisionFree call (and its process
/// CPU time: cpu_*) and wall time of the OMPL solve alone (solve_*);
/// median final path length (rad).
void BM_Plan(benchmark::State& st, const std::string& scene, const std::string& planner) {
  const auto w = world(scene);
  const ReferenceProblem p = referenceProblem(scene);
  std::uint32_t seed = 1000;
  int exact = 0, certified = 0, runs = 0;
  std::vector<double> times, cpuTimes, solveTimes, lengths;
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = processCpuSeconds();
    PlanRequest r;
    r.start = p.start;
    r.goal.q = p.goal;
    r.planner = planner;
    r.timeLimit = 5;
    r.seed = seed++;
    const PlanResult res = planCollisionFree(*w, r);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    cpuTimes.push_back(processCpuSeconds() - c0);
    solveTimes.push_back(res.planTime);
    ++runs;
    exact += res.omplStatusCode == 6;
    if (res.status == PlanStatus::Solved && res.certificate.ok) {
      ++certified;
      lengths.push_back(res.length);
    }
  }
  auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  };
  st.counters["success_rate"] = static_cast<double>(exact) / runs;
  st.counters["certified_fraction"] = static_cast<double>(certified) / runs;
  st.counters["median_ms"] = 1e3 * median(times);
  st.counters["max_ms"] = 1e3 * *std::max_element(times.begin(), times.end());
  st.counters["cpu_median_ms"] = 1e3 * median(cpuTimes);
  st.counters["cpu_max_ms"] = 1e3 * *std::max_element(cpuTimes.begin(), cpuTimes.end());
  st.counters["solve_median_ms"] = 1e3 * median(solveTimes);
  st.counters["solve_max_ms"] = 1e3 * *std::max_element(solveTimes.begin(), solveTimes.end());
  st.counters["median_length_rad"] = median(lengths);
}

BENCHMARK_CAPTURE(BM_CollisionCheck, shelf_broadphase, std::string("shelf"), Backend::Broadphase);
BENCHMARK_CAPTURE(BM_CollisionCheck, shelf_pairwise, std::string("shelf"), Backend::Pairwise);
BENCHMARK_CAPTURE(BM_CollisionCheck, pillars_broadphase, std::string("pillars"), Backend::Broadphase);
BENCHMARK_CAPTURE(BM_CollisionCheck, pillars_pairwise, std::string("pillars"), Backend::Pairwise);
BENCHMARK_CAPTURE(BM_Clearance, shelf_broadphase, std::string("shelf"), Backend::Broadphase);
BENCHMARK_CAPTURE(BM_Clearance, shelf_pairwise, std::string("shelf"), Backend::Pairwise);
BENCHMARK_CAPTURE(BM_Clearance, pillars_broadphase, std::string("pillars"), Backend::Broadphase);
BENCHMARK_CAPTURE(BM_Clearance, pillars_pairwise, std::string("pillars"), Backend::Pairwise);
#define TRAJKIT_BENCH_PLAN(scene, planner, runs)                                                               \
  BENCHMARK_CAPTURE(BM_Plan, scene##_##planner, std::string(#scene), std::string(#planner))                   \
      ->Unit(benchmark::kMillisecond)                                                                        \
      ->Iterations(runs)
TRAJKIT_BENCH_PLAN(shelf, RRTConnect, 30);
TRAJKIT_BENCH_PLAN(pillars, RRTConnect, 30);
TRAJKIT_BENCH_PLAN(shelf, KPIECE1, 10);
TRAJKIT_BENCH_PLAN(pillars, KPIECE1, 10);
TRAJKIT_BENCH_PLAN(shelf, LazyPRM, 10);
TRAJKIT_BENCH_PLAN(pillars, LazyPRM, 10);
TRAJKIT_BENCH_PLAN(shelf, BITstar, 10);
TRAJKIT_BENCH_PLAN(pillars, BITstar, 10);
TRAJKIT_BENCH_PLAN(shelf, RRTstar, 10);
TRAJKIT_BENCH_PLAN(pillars, RRTstar, 10);
TRAJKIT_BENCH_PLAN(shelf, InformedRRTstar, 10);
TRAJKIT_BENCH_PLAN(pillars, InformedRRTstar, 10);
TRAJKIT_BENCH_PLAN(shelf, PRMstar, 10);
TRAJKIT_BENCH_PLAN(pillars, PRMstar, 10);
TRAJKIT_BENCH_PLAN(narrow, RRTConnect, 5);

}  // namespace

BENCHMARK_MAIN();

// Collision queries and planning on the PUMA cell scenes of spec/80 §S5.4:
// collision checks and clearance (signed distance over every enabled pair) per configuration,
// and RRTConnect planning time per scene (δ = 0.01 rad, certified final path). Each planning
// iteration uses a new seed; the counters report the certified fraction and the path length.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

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

std::unique_ptr<CollisionWorld> world(const std::string& scene) {
  return std::make_unique<CollisionWorld>(cell(), referenceProblem(scene).scene, buildAcm(cell(), AcmOptions{}));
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

void BM_CollisionCheck(benchmark::State& st, const std::string& scene) {
  const auto w = world(scene);
  const std::vector<VecX> qs = randomConfigurations(1000);
  std::size_t k = 0, free = 0;
  for (auto _ : st) {
    free += !w->inCollision(qs[k++ % qs.size()]);
  }
  st.counters["checks_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["valid_fraction"] = static_cast<double>(free) / st.iterations();
}

void BM_Clearance(benchmark::State& st, const std::string& scene) {
  const auto w = world(scene);
  const std::vector<VecX> qs = randomConfigurations(1000);
  std::size_t k = 0;
  w->resetCounters();
  for (auto _ : st) benchmark::DoNotOptimize(w->clearance(qs[k++ % qs.size()]).d);
  st.counters["clearances_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["pair_distances_per_s"] =
      benchmark::Counter(static_cast<double>(w->counters().distance_queries), benchmark::Counter::kIsRate);
}

void BM_RRTConnect(benchmark::State& st, const std::string& scene) {
  const auto w = world(scene);
  const ReferenceProblem p = referenceProblem(scene);
  std::uint32_t seed = 1000;
  int solved = 0, runs = 0;
  double length = 0;
  std::vector<double> times;
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    PlanRequest r;
    r.start = p.start;
    r.goal.q = p.goal;
    r.seed = seed++;
    const PlanResult res = planCollisionFree(*w, r);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    ++runs;
    if (res.status == PlanStatus::Solved && res.certificate.ok) {
      ++solved;
      length += res.length;
    }
  }
  std::sort(times.begin(), times.end());
  st.counters["median_ms"] = 1e3 * times[times.size() / 2];
  st.counters["max_ms"] = 1e3 * times.back();
  st.counters["certified_fraction"] = static_cast<double>(solved) / runs;
  st.counters["mean_length_rad"] = solved ? length / solved : 0.0;
}

BENCHMARK_CAPTURE(BM_CollisionCheck, shelf, std::string("shelf"));
BENCHMARK_CAPTURE(BM_CollisionCheck, pillars, std::string("pillars"));
BENCHMARK_CAPTURE(BM_Clearance, shelf, std::string("shelf"));
BENCHMARK_CAPTURE(BM_Clearance, pillars, std::string("pillars"));
BENCHMARK_CAPTURE(BM_RRTConnect, shelf, std::string("shelf"))->Unit(benchmark::kMillisecond)->Iterations(30);
BENCHMARK_CAPTURE(BM_RRTConnect, pillars, std::string("pillars"))->Unit(benchmark::kMillisecond)->Iterations(30);

}  // namespace

BENCHMARK_MAIN();

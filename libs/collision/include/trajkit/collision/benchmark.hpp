#pragma once
// OMPL benchmarks on a collision world (spec/80 §S5.1–§S5.3): several planners × runs through
// ompl::tools::Benchmark, every reported (OMPL-simplified) path certified after the run; the
// log is the Planner Arena format that ompl_benchmark_statistics.py reads, with line 1 fixed
// to "OMPL version 1.5.2" (Debian's OMPL_VERSION is empty).
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "trajkit/collision/plan.hpp"

namespace trajkit::collision {

struct BenchmarkRequest {
  std::string name = "trajkit";
  std::string scene = "scene";
  std::vector<std::pair<std::string, std::map<std::string, std::string>>> planners;
  int runs = 10;
  double timeLimit = 5;
  double maxMemMB = 4096;
};

struct BenchmarkRow {
  std::string planner;
  int run = 0;
  int status = 0;            ///< OMPL status code (6 = exact)
  bool solved = false, certified = false;
  double time = 0, length = 0, minClearance = 0;
};

struct PlannerSummary {
  std::string planner;
  int runs = 0, successes = 0;  ///< success = exact and certified (§S5.3)
  double successRate = 0, medianTime = 0, maxTime = 0, medianLength = 0;
};

struct BenchmarkResult {
  std::string log;
  std::vector<BenchmarkRow> rows;
  std::vector<PlannerSummary> summary;
};

/// start/goal/resolution/seed from `base` (goal.q only).
BenchmarkResult runBenchmark(const CollisionWorld& world, const PlanRequest& base, const BenchmarkRequest& request);

}  // namespace trajkit::collision

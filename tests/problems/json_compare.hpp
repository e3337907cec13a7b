#pragma once
// Compares a result.json with its golden summary within tolerances.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace trajkit::test {

struct Tolerance {
  double relative = 1e-6;
  double absolute = 1e-9;
};

/// Differences between `actual` and `golden`, one line each ("frames[0].T[1][3]: 0.5 vs 0.6").
/// Numbers agree when |a − g| <= absolute + relative·|g|. Keys in `ignored` (at any depth) are
/// skipped: they hold timings and other values that differ between runs. A golden file may
/// override the tolerances with a top-level "_tolerance": {"relative": r, "absolute": a}.
std::vector<std::string> compareJson(const nlohmann::json& actual, const nlohmann::json& golden,
                                     const Tolerance& tolerance, const std::vector<std::string>& ignored);

}  // namespace trajkit::test

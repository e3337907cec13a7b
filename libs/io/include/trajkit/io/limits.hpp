#pragma once
// Resource bounds of trajkit: requests that cannot finish or would fill the disk are refused
// as bad input (exit 2) before any work, naming the key and the limit. The README lists them.
#include <cstdint>
#include <string>

#include "trajkit/core/error.hpp"

namespace trajkit::io::limits {

/// Largest problem, robot or CSV file read (bytes): 32 MiB.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{32} << 20;
/// Deepest nesting of YAML maps and lists (a problem file needs about 6).
inline constexpr int kMaxNestingDepth = 64;
/// Most YAML values in one file, counted through aliases (`*a` is counted where used), so
/// that a "billion laughs" file of nested aliases is refused instead of expanded.
inline constexpr long kMaxYamlValues = 1'000'000;
/// Most rows of one output table (trajectory.csv, simulation.csv, ...): 10⁶ samples, about
/// 400 MB of CSV for a 6-joint Cartesian trajectory; 2.8 h at the default 10 ms period.
inline constexpr double kMaxOutputSamples = 1e6;
/// Most integrator steps or controller calls of one simulation.
inline constexpr double kMaxSimulationSteps = 1e8;
/// Most points of a search or discretisation grid.
inline constexpr double kMaxGridPoints = 1e7;

/// Throws BadInput at `where` unless count ≤ limit (NaN and ∞ are refused too):
/// "<what> would need <count> <unit>; the limit is <limit> (<hint>)".
void require(double count, double limit, const std::string& what, const std::string& unit, const std::string& hint,
             const SourceLocation& where);

}  // namespace trajkit::io::limits

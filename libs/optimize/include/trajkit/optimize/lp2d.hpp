#pragma once
// Two-variable linear programs by Seidel's randomised incremental algorithm (spec/70 §O4.6):
// expected O(m) for m half-planes, deterministic for a given seed.
#include <cstdint>
#include <span>

namespace trajkit::optimize {

/// a·u + b·x ≤ c.
struct HalfPlane {
  double a = 0, b = 0, c = 0;
};

struct Lp2Result {
  bool feasible = false;
  bool bounded = true;  ///< false when the optimum lies on the implicit box |u|, |x| ≤ 1e12
  double u = 0, x = 0;
};

/// Options of maximize(); the defaults are those of §O4.6.
struct Lp2Options {
  double feasibility_tol = 1e-10;  ///< a half-plane may be violated by this much (in the units of normalised rows)
  double box = 1e12;               ///< implicit bound |u|, |x| ≤ box that makes every LP bounded
  std::uint64_t seed = 0x9e3779b97f4a7c15ULL;  ///< order of insertion (a fixed permutation per seed)
  /// The first rows are inserted in the given order before the permuted rest (0: all
  /// permuted) — e.g. bounding rows, so that the early vertices are those of a bounded set.
  int ordered_prefix = 0;
};

/// max cu·u + cx·x over the half-planes (and the box). The caller should normalise each
/// half-plane by its largest coefficient so that the tolerance means the same for all rows.
Lp2Result maximize(double cu, double cx, std::span<const HalfPlane> rows, const Lp2Options& options = {});

}  // namespace trajkit::optimize

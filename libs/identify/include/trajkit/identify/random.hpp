#pragma once
// Portable random numbers (spec/90 §7.4): SplitMix64 (Vigna) with uniforms in (0, 1) and
// Box–Muller normals in pairs, identical in C++ and Python for reproducible golden data.
// (std::normal_distribution is not portable across standard libraries.)
#include <cstdint>

namespace trajkit::identify {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    s_ += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = s_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// u = ((next() >> 11) + 0.5)·2⁻⁵³ ∈ (0, 1)
  double uniform() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }
  /// U(lo, hi) = lo + (hi − lo) u
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Box–Muller: r = √(−2 ln u1), z_a = r cos 2πu2, then the cached z_b = r sin 2πu2.
  double normal();

 private:
  std::uint64_t s_;
  bool haveCached_ = false;
  double cached_ = 0;
};

}  // namespace trajkit::identify

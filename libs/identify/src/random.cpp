// Box–Muller normals of SplitMix64 (spec/90 §7.4).
#include <cmath>

#include "trajkit/identify/random.hpp"

namespace trajkit::identify {

double SplitMix64::normal() {
  if (haveCached_) {
    haveCached_ = false;
    return cached_;
  }
  const double u1 = uniform(), u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  cached_ = r * std::sin(2.0 * M_PI * u2);
  haveCached_ = true;
  return r * std::cos(2.0 * M_PI * u2);
}

}  // namespace trajkit::identify

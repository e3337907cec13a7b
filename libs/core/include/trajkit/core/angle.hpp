#pragma once
// Angle helpers (spec/10 §0.1): every angle trajkit returns lies in (−π, π], and angles are
// compared modulo 2π. Templated on the scalar so the same code runs on ceres::Jet.
#include <cmath>
#include <numbers>
#include <type_traits>

namespace trajkit {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

constexpr double deg2rad(double deg) { return deg * (kPi / 180.0); }
constexpr double rad2deg(double rad) { return rad * (180.0 / kPi); }

/// a wrapped to (−π, π]. For double the reduction is std::remainder, which is exact (no
/// rounding beyond the representation of 2π), so wrapAngle(π) == π and wrapAngle(−π) == π.
template <class S>
S wrapAngle(const S& a) {
  if constexpr (std::is_floating_point_v<S>) {
    S r = std::remainder(a, S(kTwoPi));  // in [−π, π]
    if (r <= -S(kPi)) r += S(kTwoPi);
    return r;
  } else {  // e.g. ceres::Jet: floor() is found by argument-dependent lookup
    using std::floor;
    S r = a - S(kTwoPi) * floor((a + S(kPi)) / S(kTwoPi));  // in [−π, π)
    if (r <= S(-kPi)) r += S(kTwoPi);
    return r;
  }
}

/// a − b wrapped to (−π, π]: the shortest signed rotation from b to a.
template <class S>
S angleDiff(const S& a, const S& b) {
  return wrapAngle(S(a - b));
}

/// a ≡ b (mod 2π) within tol.
inline bool anglesEqual(double a, double b, double tol = 1e-12) {
  return std::abs(angleDiff(a, b)) <= tol;
}

}  // namespace trajkit

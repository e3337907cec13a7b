#pragma once
// Shared helpers for the core tests: fixed-seed random inputs and matrix comparison.
#include <gtest/gtest.h>

#include <random>

#include "trajkit/core/angle.hpp"
#include "trajkit/core/frame.hpp"
#include "trajkit/core/rotation.hpp"

namespace trajkit::test {

inline double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
inline Vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 v(n(rng), n(rng), n(rng));
  return v / v.norm();
}
/// Angle in (−π, π] (the endpoint −π has probability 0 and π is tested separately).
inline double randomAngle(std::mt19937& rng) { return uniform(rng, -kPi, kPi); }
inline Mat3 randomRotation(std::mt19937& rng) {
  return rotAxis(randomUnit(rng), uniform(rng, 0.0, kPi));
}
inline Frame randomFrame(std::mt19937& rng) {
  return Frame(randomRotation(rng), Vec3(uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2)));
}
inline double maxAbsDiff(const MatX& a, const MatX& b) { return (a - b).cwiseAbs().maxCoeff(); }

}  // namespace trajkit::test

#define EXPECT_MAT_NEAR(a, b, tol) \
  EXPECT_LE(::trajkit::test::maxAbsDiff((a), (b)), (tol)) << "a =\n" << (a) << "\nb =\n" << (b)

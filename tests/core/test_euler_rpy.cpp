// Euler ZYZ and RPY angles: forward, inverse on both branches, degenerate cases, the
// previous-value rule, and the Euler-rate mapping (spec/10 §2.9–§2.10, §7.7; §15.2 items 1,
// 5, 6, 25; regression values §15.4).
#include <Eigen/LU>

#include "test_util.hpp"
#include "trajkit/core/axis_angle.hpp"
#include "trajkit/core/euler.hpp"

namespace trajkit {
namespace {

using test::randomAngle;
using test::uniform;

constexpr AngleBranch kPos = AngleBranch::Positive, kNeg = AngleBranch::Negative;

void expectAnglesEqual(const Vec3& a, const Vec3& b, double tol) {
  for (int i = 0; i < 3; ++i)
    EXPECT_LE(std::abs(angleDiff(a(i), b(i))), tol) << "a = " << a.transpose() << ", b = " << b.transpose();
}
void expectInRange(const Vec3& a) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(a(i), -kPi);
    EXPECT_LE(a(i), kPi);
  }
}
Vec3 deg(double a, double b, double c) { return Vec3(deg2rad(a), deg2rad(b), deg2rad(c)); }

TEST(Euler, ForwardIsRzRyRz) {  // (1.65), §15.2 items 1 and 5
  std::mt19937 rng(21);
  for (int i = 0; i < 1000; ++i) {
    const double f = randomAngle(rng), t = randomAngle(rng), p = randomAngle(rng);
    const Mat3 E = eulerZYZ(f, t, p);
    EXPECT_MAT_NEAR(E, rotZ(f) * rotY(t) * rotZ(p), 1e-15);
    EXPECT_MAT_NEAR(E.transpose() * E, Mat3::Identity(), 1e-15);
    EXPECT_NEAR(E.determinant(), 1.0, 1e-15);
  }
}

TEST(Rpy, ForwardIsRzRyRx) {  // (1.81), §15.2 items 1 and 6
  std::mt19937 rng(22);
  for (int i = 0; i < 1000; ++i) {
    const double f = randomAngle(rng), t = randomAngle(rng), p = randomAngle(rng);
    const Mat3 R = rpy(f, t, p);
    EXPECT_MAT_NEAR(R, rotZ(f) * rotY(t) * rotX(p), 1e-15);
    EXPECT_MAT_NEAR(R.transpose() * R, Mat3::Identity(), 1e-15);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
  }
}

TEST(Euler, RegressionValues) {  // §15.4
  const Vec3 a = deg(30, 45, 60);
  Mat3 expected;
  expected << -0.126826484, -0.780330086, +0.612372436,
              +0.926776695, +0.126826484, +0.353553391,
              -0.353553391, +0.612372436, +0.707106781;
  const Mat3 E = eulerZYZ(a(0), a(1), a(2));
  EXPECT_MAT_NEAR(E, expected, 5e-10);
  const AngleSetSolution pos = eulerZYZInverse(E, kPos), neg = eulerZYZInverse(E, kNeg);
  EXPECT_FALSE(pos.degenerate);
  EXPECT_MAT_NEAR(pos.angles, deg(30, 45, 60), 1e-14);
  EXPECT_MAT_NEAR(neg.angles, deg(-150, -45, -120), 1e-14);
}

TEST(Rpy, RegressionValues) {  // §15.4
  const Vec3 a = deg(30, 45, 60);
  Mat3 expected;
  expected << +0.612372436, +0.280330086, +0.739198920,
              +0.353553391, +0.739198920, -0.573223305,
              -0.707106781, +0.612372436, +0.353553391;
  const Mat3 R = rpy(a(0), a(1), a(2));
  EXPECT_MAT_NEAR(R, expected, 5e-10);
  const AngleSetSolution pos = rpyInverse(R, kPos), neg = rpyInverse(R, kNeg);
  EXPECT_FALSE(pos.degenerate);
  EXPECT_MAT_NEAR(pos.angles, deg(30, 45, 60), 1e-14);
  EXPECT_MAT_NEAR(neg.angles, deg(-150, 135, -120), 1e-14);
}

TEST(Euler, InverseBothBranchesRoundTrip) {  // §15.2 item 5
  std::mt19937 rng(23);
  for (int i = 0; i < 5000; ++i) {
    const double f = randomAngle(rng), p = randomAngle(rng);
    const double t = uniform(rng, 1e-6, kPi - 1e-6);  // θ ∈ (0, π)
    const Mat3 E = eulerZYZ(f, t, p);
    const AngleSetSolution pos = eulerZYZInverse(E, kPos), neg = eulerZYZInverse(E, kNeg);
    ASSERT_FALSE(pos.degenerate);
    ASSERT_FALSE(neg.degenerate);
    // angle accuracy degrades like 1e-16 / S_θ near the singular set
    const double tol = 1e-14 / std::sin(t);
    expectAnglesEqual(pos.angles, Vec3(f, t, p), tol);
    expectAnglesEqual(neg.angles, Vec3(f + kPi, -t, p + kPi), tol);  // (φ±π, −θ, ψ±π)
    EXPECT_NEAR(pos.angles(1), t, 1e-15 * 10);
    EXPECT_LT(neg.angles(1), 0.0);  // S_θ < 0 on branch −
    expectInRange(pos.angles);
    expectInRange(neg.angles);
    EXPECT_MAT_NEAR(eulerZYZ(pos.angles(0), pos.angles(1), pos.angles(2)), E, 1e-14);
    EXPECT_MAT_NEAR(eulerZYZ(neg.angles(0), neg.angles(1), neg.angles(2)), E, 1e-14);
  }
}

TEST(Rpy, InverseBothBranchesRoundTrip) {  // §15.2 item 6
  std::mt19937 rng(24);
  for (int i = 0; i < 5000; ++i) {
    const double f = randomAngle(rng), p = randomAngle(rng);
    const double t = uniform(rng, -kPi / 2 + 1e-6, kPi / 2 - 1e-6);  // C_θ > 0
    const Mat3 R = rpy(f, t, p);
    const AngleSetSolution pos = rpyInverse(R, kPos), neg = rpyInverse(R, kNeg);
    ASSERT_FALSE(pos.degenerate);
    const double tol = 1e-14 / std::cos(t);
    expectAnglesEqual(pos.angles, Vec3(f, t, p), tol);
    expectAnglesEqual(neg.angles, Vec3(f + kPi, kPi - t, p + kPi), tol);  // (φ±π, π−θ, ψ±π)
    EXPECT_LT(std::cos(neg.angles(1)), 0.0);
    expectInRange(pos.angles);
    expectInRange(neg.angles);
    EXPECT_MAT_NEAR(rpy(pos.angles(0), pos.angles(1), pos.angles(2)), R, 1e-14);
    EXPECT_MAT_NEAR(rpy(neg.angles(0), neg.angles(1), neg.angles(2)), R, 1e-14);
  }
}

TEST(Euler, InverseOfArbitraryRotations) {  // any R, including θ far from the input range
  std::mt19937 rng(25);
  for (int i = 0; i < 2000; ++i) {
    const Mat3 R = test::randomRotation(rng);
    for (AngleBranch b : {kPos, kNeg}) {
      const Vec3 e = eulerZYZInverse(R, b).angles, r = rpyInverse(R, b).angles;
      EXPECT_MAT_NEAR(eulerZYZ(e(0), e(1), e(2)), R, 1e-14);
      EXPECT_MAT_NEAR(rpy(r(0), r(1), r(2)), R, 1e-14);
    }
  }
}

TEST(Euler, DegenerateThetaZero) {  // (1.67)–(1.69)
  std::mt19937 rng(26);
  for (int i = 0; i < 2000; ++i) {
    const double f = randomAngle(rng), p = randomAngle(rng);
    const Mat3 E = eulerZYZ(f, 0.0, p);
    for (AngleBranch b : {kPos, kNeg}) {
      const AngleSetSolution s = eulerZYZInverse(E, b);
      ASSERT_TRUE(s.degenerate);
      EXPECT_EQ(s.angles(1), 0.0);
      EXPECT_EQ(s.angles(2), 0.0);  // no previous value: ψ = 0
      EXPECT_NEAR(angleDiff(s.angles(0) + s.angles(2), std::atan2(E(1, 0), E(0, 0))), 0.0, 1e-15);
      EXPECT_NEAR(angleDiff(s.angles(0) + s.angles(2), f + p), 0.0, 1e-14);
      EXPECT_MAT_NEAR(eulerZYZ(s.angles(0), s.angles(1), s.angles(2)), E, 1e-15);
    }
    // with a previous value: φ and ψ change by equal halves of the change of φ+ψ   (1.69)
    const Vec3 prev(randomAngle(rng), uniform(rng, -0.1, 0.1), randomAngle(rng));
    const AngleSetSolution s = eulerZYZInverse(E, kPos, prev);
    ASSERT_TRUE(s.degenerate);
    const double dphi = angleDiff(s.angles(0), prev(0)), dpsi = angleDiff(s.angles(2), prev(2));
    EXPECT_NEAR(dphi, dpsi, 1e-14);
    EXPECT_LE(std::abs(dphi), kPi / 2 + 1e-15);  // the wrapped change is halved
    EXPECT_NEAR(angleDiff(dphi + dpsi, (f + p) - (prev(0) + prev(2))), 0.0, 1e-13);
    EXPECT_MAT_NEAR(eulerZYZ(s.angles(0), s.angles(1), s.angles(2)), E, 1e-14);
    expectInRange(s.angles);
  }
}

TEST(Euler, DegenerateThetaPi) {  // (1.70)–(1.73): S_π ≈ 1.2e-16, inside the ε band
  std::mt19937 rng(27);
  for (int i = 0; i < 2000; ++i) {
    const double f = randomAngle(rng), p = randomAngle(rng);
    const Mat3 E = eulerZYZ(f, kPi, p);
    for (AngleBranch b : {kPos, kNeg}) {
      const AngleSetSolution s = eulerZYZInverse(E, b);
      ASSERT_TRUE(s.degenerate);
      EXPECT_EQ(s.angles(1), kPi);
      EXPECT_EQ(s.angles(2), 0.0);
      EXPECT_NEAR(angleDiff(s.angles(2) - s.angles(0), std::atan2(E(0, 1), E(1, 1))), 0.0, 1e-15);
      EXPECT_NEAR(angleDiff(s.angles(2) - s.angles(0), p - f), 0.0, 1e-14);
      EXPECT_MAT_NEAR(eulerZYZ(s.angles(0), s.angles(1), s.angles(2)), E, 1e-15);
    }
    // previous value: equal and opposite halves   (1.72)–(1.73)
    const Vec3 prev(randomAngle(rng), kPi, randomAngle(rng));
    const AngleSetSolution s = eulerZYZInverse(E, kPos, prev);
    const double dphi = angleDiff(s.angles(0), prev(0)), dpsi = angleDiff(s.angles(2), prev(2));
    EXPECT_NEAR(dphi, -dpsi, 1e-14);
    EXPECT_NEAR(angleDiff(dpsi - dphi, (p - f) - (prev(2) - prev(0))), 0.0, 1e-13);
    EXPECT_MAT_NEAR(eulerZYZ(s.angles(0), s.angles(1), s.angles(2)), E, 1e-14);
  }
}

TEST(Euler, PreviousValueRuleExample) {  // a small move of φ+ψ is shared equally
  const Vec3 prev(0.3, 0.0, 0.5);
  const AngleSetSolution s = eulerZYZInverse(eulerZYZ(0.35, 0.0, 0.55), kPos, Vec3(prev));
  EXPECT_TRUE(s.degenerate);
  EXPECT_MAT_NEAR(s.angles, Vec3(0.35, 0.0, 0.55), 1e-15);
  // across ±π: φ+ψ goes from 3.1 to 3.2 ≡ −3.083…; the change is +0.1, not −2π + 0.1
  const AngleSetSolution w = eulerZYZInverse(eulerZYZ(1.6, 0.0, 1.6), kPos, Vec3(1.55, 0.0, 1.55));
  EXPECT_MAT_NEAR(w.angles, Vec3(1.6, 0.0, 1.6), 1e-14);
}

TEST(Euler, ToleranceBand) {
  // θ just inside ε: snapped (the matrix moves by < ε); just outside: the regular formulas
  const double eps = AngleSetOptions{}.degeneracy_tol;
  const Mat3 inside = eulerZYZ(0.4, 0.5 * eps, -1.0), outside = eulerZYZ(0.4, 2 * eps, -1.0);
  const AngleSetSolution si = eulerZYZInverse(inside), so = eulerZYZInverse(outside);
  EXPECT_TRUE(si.degenerate);
  EXPECT_FALSE(so.degenerate);
  EXPECT_MAT_NEAR(eulerZYZ(si.angles(0), si.angles(1), si.angles(2)), inside, eps);
  EXPECT_MAT_NEAR(eulerZYZ(so.angles(0), so.angles(1), so.angles(2)), outside, 1e-15);
  EXPECT_NEAR(so.angles(1), 2 * eps, 1e-22);
  // a user tolerance
  EXPECT_TRUE(eulerZYZInverse(eulerZYZ(0.4, 1e-5, -1.0), kPos, std::nullopt, {1e-4}).degenerate);
}

TEST(Rpy, DegenerateCases) {  // (1.83)–(1.86) with errata #5, #6
  std::mt19937 rng(28);
  for (int i = 0; i < 2000; ++i) {
    const double f = randomAngle(rng), p = randomAngle(rng);
    // θ = −π/2: l_z = 1, φ + ψ = atan2(−m_x, m_y) = atan2(−n_y, −n_x)
    const Mat3 A = rpy(f, -kPi / 2, p);
    const AngleSetSolution a = rpyInverse(A, kNeg);
    ASSERT_TRUE(a.degenerate);
    EXPECT_EQ(a.angles(1), -kPi / 2);
    EXPECT_EQ(a.angles(2), 0.0);
    EXPECT_NEAR(angleDiff(a.angles(0) + a.angles(2), f + p), 0.0, 1e-14);
    EXPECT_NEAR(angleDiff(std::atan2(-A(1, 2), -A(0, 2)), f + p), 0.0, 1e-14);
    EXPECT_MAT_NEAR(rpy(a.angles(0), a.angles(1), a.angles(2)), A, 1e-15);
    // θ = +π/2: l_z = −1, ψ − φ = atan2(m_x, m_y)
    const Mat3 B = rpy(f, kPi / 2, p);
    const AngleSetSolution b = rpyInverse(B, kPos);
    ASSERT_TRUE(b.degenerate);
    EXPECT_EQ(b.angles(1), kPi / 2);
    EXPECT_NEAR(angleDiff(b.angles(2) - b.angles(0), p - f), 0.0, 1e-14);
    EXPECT_MAT_NEAR(rpy(b.angles(0), b.angles(1), b.angles(2)), B, 1e-15);
    // previous values: equal halves (θ = −π/2), equal and opposite halves (θ = +π/2)
    const Vec3 prev(randomAngle(rng), 0.0, randomAngle(rng));
    const Vec3 pa = rpyInverse(A, kPos, prev).angles, pb = rpyInverse(B, kPos, prev).angles;
    EXPECT_NEAR(angleDiff(pa(0), prev(0)), angleDiff(pa(2), prev(2)), 1e-14);
    EXPECT_NEAR(angleDiff(pb(0), prev(0)), -angleDiff(pb(2), prev(2)), 1e-14);
    EXPECT_MAT_NEAR(rpy(pa(0), pa(1), pa(2)), A, 1e-14);
    EXPECT_MAT_NEAR(rpy(pb(0), pb(1), pb(2)), B, 1e-14);
  }
}

/// ω of R(t) by central differences: vex(Ṙ Rᵀ).
template <class F>
Vec3 omegaByDifferences(F R, double h = 1e-6) {
  const Mat3 Rdot = (R(h) - R(-h)) / (2 * h);
  return vex(Mat3(Rdot * R(0.0).transpose()));
}

TEST(EulerRates, MatchFiniteDifferences) {  // §15.2 item 25
  std::mt19937 rng(29);
  for (int i = 0; i < 300; ++i) {
    const Vec3 a(randomAngle(rng), randomAngle(rng), randomAngle(rng));
    const Vec3 rates = Vec3::Random();
    auto E = [&](double dt) { const Vec3 b = a + rates * dt; return eulerZYZ(b(0), b(1), b(2)); };
    auto R = [&](double dt) { const Vec3 b = a + rates * dt; return rpy(b(0), b(1), b(2)); };
    EXPECT_MAT_NEAR(eulerRatesToOmega(a(0), a(1), a(2), rates), omegaByDifferences(E), 1e-8);
    EXPECT_MAT_NEAR(Vec3(rpyRatesMatrix(a(0), a(1)) * rates), omegaByDifferences(R), 1e-8);
  }
  // the bottom rows of (2.91) at (θ4, θ5) = (0.3, 0.7)
  Mat3 printed;
  printed << 0, -std::sin(0.3), std::cos(0.3) * std::sin(0.7), 0, std::cos(0.3),
      std::sin(0.3) * std::sin(0.7), 1, 0, std::cos(0.7);
  EXPECT_MAT_NEAR(eulerRatesMatrix(0.3, 0.7), printed, 0.0);
}

}  // namespace
}  // namespace trajkit

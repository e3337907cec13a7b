// A cos α + B sin α = D (spec/10 §5.2, Appendix A (A.1)–(A.6); §15.2 item 12; §15.3).
#include "test_util.hpp"
#include "trajkit/core/trig_equation.hpp"

namespace trajkit {
namespace {

using test::uniform;

TEST(TrigEquation, ReferenceCaseAllOnes) {  // §15.3: A = B = D = 1
  const TrigSolution s = solveTrigLinear(1, 1, 1);
  ASSERT_EQ(s.status, TrigStatus::TwoRoots);
  ASSERT_EQ(s.count, 2);
  EXPECT_EQ(s.roots[0].delta, +1);
  EXPECT_NEAR(s.roots[0].alpha, kPi / 2, 1e-15);  // S = 1, C = 0
  EXPECT_EQ(s.roots[1].delta, -1);
  EXPECT_NEAR(s.roots[1].alpha, 0.0, 1e-15);
  EXPECT_EQ(s.branch(+1), &s.roots[0]);
  EXPECT_EQ(s.branch(-1), &s.roots[1]);
}

TEST(TrigEquation, RandomRootsSatisfyEquationAndBookForm) {  // §15.2 item 12, (A.4)–(A.6)
  std::mt19937 rng(31);
  for (int i = 0; i < 5000; ++i) {
    const double A = uniform(rng, -3, 3), B = uniform(rng, -3, 3);
    const double r = std::hypot(A, B);
    const double D = uniform(rng, -0.999, 0.999) * r;
    const TrigSolution s = solveTrigLinear(A, B, D);
    ASSERT_EQ(s.status, TrigStatus::TwoRoots);
    const double root = std::sqrt(A * A + B * B - D * D);
    for (int k = 0; k < 2; ++k) {
      const TrigRoot& x = s.roots[k];
      EXPECT_NEAR(A * std::cos(x.alpha) + B * std::sin(x.alpha), D, 1e-12 * std::max(1.0, r));
      EXPECT_GT(x.alpha, -kPi);
      EXPECT_LE(x.alpha, kPi);
      // branch identity: A S_α − B C_α = δ √(A² + B² − D²)
      EXPECT_NEAR(A * std::sin(x.alpha) - B * std::cos(x.alpha), x.delta * root, 1e-12 * std::max(1.0, r));
      // the book's (A.4) with γ = −δ
      const double S = (D * B + x.delta * A * root) / (r * r);
      const double C = (D * A - x.delta * B * root) / (r * r);
      EXPECT_NEAR(std::sin(x.alpha), S, 1e-12);
      EXPECT_NEAR(std::cos(x.alpha), C, 1e-12);
      // the closed form of the brief: δ = +1 ↔ atan2(B, A) + atan2(√(A²+B²−D²), D)
      const double closed = std::atan2(B, A) + x.delta * std::atan2(root, D);
      EXPECT_LE(std::abs(angleDiff(x.alpha, closed)), 1e-15 * 4);
    }
    EXPECT_EQ(s.roots[0].delta, +1);
    EXPECT_EQ(s.roots[1].delta, -1);
  }
}

TEST(TrigEquation, NoSolutionIsExplicit) {
  for (double D : {1.5, -1.5, 1.0 + 1e-9}) {
    const TrigSolution s = solveTrigLinear(0.6, 0.8, D);  // √(A² + B²) = 1
    EXPECT_EQ(s.status, TrigStatus::NoSolution) << D;
    EXPECT_EQ(s.count, 0);
    EXPECT_EQ(s.branch(+1), nullptr);
    EXPECT_EQ(s.branch(-1), nullptr);
  }
}

TEST(TrigEquation, TangencyGivesOneDoubleRoot) {
  for (double D : {1.0, -1.0}) {
    const TrigSolution s = solveTrigLinear(0.6, 0.8, D);
    ASSERT_EQ(s.status, TrigStatus::DoubleRoot);
    ASSERT_EQ(s.count, 1);
    const double expected = D > 0 ? std::atan2(0.8, 0.6) : wrapAngle(std::atan2(0.8, 0.6) + kPi);
    EXPECT_NEAR(s.roots[0].alpha, expected, 1e-15);
    EXPECT_EQ(s.branch(+1), s.branch(-1));  // one root serves both branches
    EXPECT_NEAR(0.6 * std::cos(s.roots[0].alpha) + 0.8 * std::sin(s.roots[0].alpha), D, 1e-15);
  }
  // inside the band (rounding of upstream data): still a double root, residual tiny
  const TrigSolution s = solveTrigLinear(3.0, 4.0, 5.0 * (1 + 1e-14));
  EXPECT_EQ(s.status, TrigStatus::DoubleRoot);
  EXPECT_NEAR(3 * std::cos(s.roots[0].alpha) + 4 * std::sin(s.roots[0].alpha), 5.0, 1e-12);
  // just outside the band on the inside: two distinct roots
  EXPECT_EQ(solveTrigLinear(3.0, 4.0, 5.0 * (1 - 1e-9)).status, TrigStatus::TwoRoots);
}

TEST(TrigEquation, ZeroCoefficients) {
  EXPECT_EQ(solveTrigLinear(0, 0, 0).status, TrigStatus::AnyAngle);
  EXPECT_EQ(solveTrigLinear(0, 0, 0).count, 0);
  EXPECT_EQ(solveTrigLinear(0, 0, 1e-3).status, TrigStatus::NoSolution);
  // only one coefficient zero: an ordinary case
  const TrigSolution s = solveTrigLinear(0, 2, 1);  // sin α = 1/2
  ASSERT_EQ(s.status, TrigStatus::TwoRoots);
  EXPECT_NEAR(s.roots[0].alpha, 5 * kPi / 6, 1e-15);  // A S − B C = −2 C = +√3 ⇒ C < 0
  EXPECT_NEAR(s.roots[1].alpha, kPi / 6, 1e-15);
}

}  // namespace
}  // namespace trajkit

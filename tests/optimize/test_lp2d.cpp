// Seidel's 2-variable LP (spec/70 §O4.6) against vertex enumeration on random problems.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "trajkit/optimize/lp2d.hpp"

using namespace trajkit::optimize;

namespace {

/// max c·p over the polygon by enumerating every pairwise intersection (the box included).
double bruteForce(double cu, double cx, const std::vector<HalfPlane>& rows, bool& feasible) {
  std::vector<HalfPlane> all = rows;
  const double B = 1e4;  // the LP's box, small enough that vertices on it keep full precision
  all.push_back({1, 0, B});
  all.push_back({-1, 0, B});
  all.push_back({0, 1, B});
  all.push_back({0, -1, B});
  double best = -INFINITY;
  feasible = false;
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      const double det = all[i].a * all[j].b - all[i].b * all[j].a;
      if (std::abs(det) < 1e-12) continue;
      const double u = (all[i].c * all[j].b - all[i].b * all[j].c) / det;
      const double x = (all[i].a * all[j].c - all[i].c * all[j].a) / det;
      bool ok = true;
      for (const HalfPlane& h : all) ok = ok && h.a * u + h.b * x <= h.c + 1e-9 * std::max(1.0, std::abs(h.c));
      if (ok) {
        feasible = true;
        best = std::max(best, cu * u + cx * x);
      }
    }
  return best;
}

}  // namespace

TEST(Lp2d, AgreesWithVertexEnumeration) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  int feasibleCount = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<HalfPlane> rows;
    const int m = 3 + trial % 20;
    for (int i = 0; i < m; ++i) {
      double a = U(rng), b = U(rng);
      const double s = std::max(std::abs(a), std::abs(b));
      a /= s;
      b /= s;
      rows.push_back({a, b, 0.2 + U(rng)});  // contains a neighbourhood of 0 mostly
    }
    const double cu = U(rng), cx = U(rng);
    bool feasible = false;
    const double best = bruteForce(cu, cx, rows, feasible);
    Lp2Options o;
    o.box = 1e4;
    const Lp2Result r = maximize(cu, cx, rows, o);
    ASSERT_EQ(r.feasible, feasible) << trial;
    if (!feasible) continue;
    ++feasibleCount;
    EXPECT_NEAR(cu * r.u + cx * r.x, best, 1e-9 * std::max(1.0, std::abs(best))) << trial;
    for (const HalfPlane& h : rows) EXPECT_LE(h.a * r.u + h.b * r.x, h.c + 1e-9) << trial;
  }
  EXPECT_GT(feasibleCount, 50);
  EXPECT_LT(feasibleCount, 400);  // both outcomes occur
}

TEST(Lp2d, InfeasibleAndUnbounded) {
  const std::vector<HalfPlane> strip = {{0, 1, 1}, {0, -1, -2}};  // x ≤ 1 and x ≥ 2
  EXPECT_FALSE(maximize(0, 1, strip).feasible);
  const std::vector<HalfPlane> half = {{0, 1, 1}};  // x ≤ 1, u free
  const Lp2Result r = maximize(1, 0, half);
  EXPECT_TRUE(r.feasible);
  EXPECT_FALSE(r.bounded);
  const Lp2Result x = maximize(0, 1, half);
  EXPECT_TRUE(x.bounded);
  EXPECT_DOUBLE_EQ(x.x, 1);
}

TEST(Lp2d, DeterministicForASeed) {
  std::vector<HalfPlane> rows = {{1, 1, 1}, {-1, 1, 1}, {0, -1, 0}, {0.5, 1, 0.9}};
  const Lp2Result a = maximize(0, 1, rows), b = maximize(0, 1, rows);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.x, b.x);
  EXPECT_NEAR(a.x, 0.9 + 0.5 * -0.0, 0.1);
}

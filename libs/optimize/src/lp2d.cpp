// Seidel's algorithm in the plane: insert the half-planes one by one; while the current
// optimum satisfies the new half-plane it stays optimal, otherwise the new optimum lies on the
// new half-plane's boundary line and is found by a 1-D LP over the half-planes inserted so far
// (R. Seidel, "Small-dimensional linear programming and convex hulls made easy", 1991).
// The insertion order is the permutation i ↦ (start + i·stride) mod m with gcd(stride, m) = 1,
// both drawn from the seed: deterministic, allocation-free, and as good as a shuffle against
// adversarial row orders for the small m of a TOPP stage.
#include "trajkit/optimize/lp2d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace trajkit::optimize {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The optimum of the box for (cu, cx): a vertex (or the centre of an edge when a cost is 0).
double boxOptimum(double c, double box) { return c > 0 ? box : (c < 0 ? -box : 0.0); }

}  // namespace

Lp2Result maximize(double cu, double cx, std::span<const HalfPlane> rows, const Lp2Options& o) {
  Lp2Result r;
  const std::size_t m = rows.size();
  const double B = o.box, tol = o.feasibility_tol;
  double u = boxOptimum(cu, B), x = boxOptimum(cx, B);
  // Insertion order: the first `ordered_prefix` rows as given (the caller's bounding rows),
  // then the rest permuted by i ↦ (start + i·stride) mod m' with gcd(stride, m') = 1.
  const std::size_t prefix = std::min<std::size_t>(o.ordered_prefix, m), rest = m - prefix;
  std::size_t start = 0, stride = 1;
  if (rest > 1) {
    std::uint64_t z = o.seed + 0x9e3779b97f4a7c15ULL * rest;  // splitmix64 of (seed, m')
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    start = static_cast<std::size_t>(z % rest);
    stride = 1 + static_cast<std::size_t>((z >> 32) % rest);
    while (std::gcd(stride, rest) != 1) stride = stride % rest + 1;
  }
  constexpr std::size_t kStack = 128;
  std::uint32_t stackOrder[kStack];
  std::vector<std::uint32_t> heapOrder;
  std::uint32_t* order = stackOrder;
  if (m > kStack) {
    heapOrder.resize(m);
    order = heapOrder.data();
  }
  for (std::size_t i = 0; i < prefix; ++i) order[i] = static_cast<std::uint32_t>(i);
  for (std::size_t i = 0, idx = start; i < rest; ++i) {
    order[prefix + i] = static_cast<std::uint32_t>(prefix + idx);
    idx += stride;
    if (idx >= rest) idx -= rest;
  }
  auto at = [&](std::size_t i) -> const HalfPlane& { return rows[order[i]]; };

  for (std::size_t i = 0; i < m; ++i) {
    const HalfPlane& h = at(i);
    if (h.a * u + h.b * x <= h.c + tol) continue;
    const double nn = h.a * h.a + h.b * h.b;
    if (!(nn > 0)) return r;  // 0 ≤ c violated: infeasible
    // The boundary line: p(t) = p0 + t·d, p0 the point nearest the origin, d the unit direction.
    const double inv = 1.0 / std::sqrt(nn);
    const double p0u = h.a * h.c / nn, p0x = h.b * h.c / nn;
    const double du = -h.b * inv, dx = h.a * inv;
    double tlo = -kInf, thi = kInf;
    auto bound = [&](double coef, double rhs) {  // coef·t ≤ rhs
      if (std::abs(coef) < 1e-13) return rhs >= -tol;
      if (coef > 0) thi = std::min(thi, rhs / coef);
      else tlo = std::max(tlo, rhs / coef);
      return true;
    };
    // the box
    if (!bound(du, B - p0u) || !bound(-du, B + p0u) || !bound(dx, B - p0x) || !bound(-dx, B + p0x)) return r;
    for (std::size_t j = 0; j < i; ++j) {
      const HalfPlane& g = at(j);
      if (!bound(g.a * du + g.b * dx, g.c - g.a * p0u - g.b * p0x)) return r;
    }
    if (tlo > thi + tol) return r;
    const double slope = cu * du + cx * dx;
    double t;
    if (tlo > thi) t = 0.5 * (tlo + thi);           // within the tolerance: the (nearly) single point
    else if (slope > 0) t = thi;
    else if (slope < 0) t = tlo;
    else t = std::clamp(0.0, tlo, thi);             // cost constant along the line: any point
    u = p0u + t * du;
    x = p0x + t * dx;
  }
  r.feasible = true;
  r.u = u;
  r.x = x;
  r.bounded = std::abs(u) < B * (1 - 1e-9) && std::abs(x) < B * (1 - 1e-9);
  return r;
}

}  // namespace trajkit::optimize

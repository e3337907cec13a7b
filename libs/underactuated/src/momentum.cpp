#include "trajkit/underactuated/momentum.hpp"

#include <cmath>

#include "trajkit/core/error.hpp"

namespace trajkit::underactuated {

void gaussLegendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.assign(n, 0.0);
  weights.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    double dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;  // P_0, P_1, recurrence to P_n
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    nodes[i] = x;
    weights[i] = 2 / ((1 - x * x) * dp * dp);
  }
}

double baseRotationAlongPath(const PlanarFreeFloating2Link& model, const std::vector<Vec2>& vertices, int panels) {
  if (vertices.size() < 2) throwBadInput("a joint path needs at least two vertices");
  if (panels < 1) throwBadInput("quadrature needs at least one panel");
  std::vector<double> x, w;
  gaussLegendre(10, x, w);
  double total = 0;
  for (std::size_t e = 0; e + 1 < vertices.size(); ++e) {
    const Vec2 a = vertices[e], d = vertices[e + 1] - vertices[e];
    for (int p = 0; p < panels; ++p) {
      for (int i = 0; i < 10; ++i) {
        const double s = (p + 0.5 * (x[i] + 1)) / panels;  // edge parameter in [0, 1]
        const Vec2 qa = a + s * d;
        const Mat3d M = model.massMatrix(Vec3d(0, qa[0], qa[1]));
        // dq0 = −(M01 dq1 + M02 dq2)/M00 with p0 = 0 (spec/60 §3)
        total -= 0.5 * w[i] / panels * (M(0, 1) * d[0] + M(0, 2) * d[1]) / M(0, 0);
      }
    }
  }
  return total;
}

}  // namespace trajkit::underactuated

// Where a blended path lies (spec/80 §S4.1, §S10 T2): every blend y(t), t ∈ [−τ, τ], is
// B′ + α(B − B′) + β(B″ − B) with 0 ≤ β ≤ α ≤ 1, B″ = B + τ v_CB: it stays in the triangle
// (B′, B, B″), which is why only blend triangles need certification. The parabolic blend is the
// quadratic Bézier curve with control points B′, B, B″.
#include <gtest/gtest.h>

#include <Eigen/QR>

#include "trajkit/collision/acm.hpp"
#include "trajkit/planning/blend.hpp"

namespace trajkit::test {
namespace {

TEST(BlendTriangle, BlendsLieInTheTriangleT2) {
  std::uint64_t state = 17;
  auto u = [&] { return collision::portableUniform(state); };
  for (const BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
    for (int trial = 0; trial < 50; ++trial) {
      VecX Bp(6), B(6), C(6);
      for (int i = 0; i < 6; ++i) Bp[i] = 2 * u() - 1, B[i] = 2 * u() - 1, C[i] = 2 * u() - 1;
      const double tau = 0.1 + u(), T = 2 * tau + 2 * u();
      const BlendSegmentX seg = BlendSegmentX::fromPoints(kind, Bp, B, C, tau, T);
      const VecX B2 = B + tau * seg.vCB;  // B″ on the outgoing segment
      Eigen::Matrix<double, 6, 2> basis;
      basis.col(0) = B - Bp;
      basis.col(1) = B2 - B;
      for (int k = 0; k <= 40; ++k) {
        const double t = -tau + 2 * tau * k / 40.0;
        const VecX y = seg.pos(t);
        const Eigen::Vector2d ab = basis.colPivHouseholderQr().solve(y - Bp);
        EXPECT_LT((Bp + basis * ab - y).norm(), 1e-12);
        EXPECT_GE(ab[1], -1e-12);
        EXPECT_LE(ab[1], ab[0] + 1e-12);
        EXPECT_LE(ab[0], 1 + 1e-12);
        if (kind == BlendKind::Parabolic) {
          const double s = (t + tau) / (2 * tau);
          const VecX bezier = (1 - s) * (1 - s) * Bp + 2 * s * (1 - s) * B + s * s * B2;
          EXPECT_LT((bezier - y).norm(), 1e-12);
        }
      }
    }
  }
}

}  // namespace
}  // namespace trajkit::test

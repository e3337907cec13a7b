// LQR design functions (spec/50 G): sign conventions, StateSpace dispatch, closed loop.
#include <cmath>

#include "control_test_helpers.hpp"
#include "trajkit/control/c2d.hpp"
#include "trajkit/control/lqr.hpp"

namespace trajkit::control {
namespace {

using test::M;
using test::MatNear;

TEST(Lqr, ContinuousGainAndBookSign) {  // REF-G1: K_api = (1, √3), K_book = (−1, −√3)
  const auto r = lqr(M(2, 2, {0, 1, 0, 0}), M(2, 1, {0, 1}), Mat::Identity(2, 2), M(1, 1, {1}));
  EXPECT_TRUE(MatNear(r.K, M(1, 2, {1, std::sqrt(3.0)})));
  EXPECT_TRUE(MatNear(r.Kbook, M(1, 2, {-1, -std::sqrt(3.0)})));
  EXPECT_TRUE(MatNear(r.S, M(2, 2, {std::sqrt(3.0), 1, 1, std::sqrt(3.0)})));
  EXPECT_LT(r.poles.real().maxCoeff(), 0.0);
  EXPECT_LT(r.summary.relativeResidual, 1e-12);
}

TEST(Lqr, DiscreteGainKeepsBookSign) {  // (G.38) already uses u = −Kx
  const auto r = dlqr(M(2, 2, {1, 0.1, 0, 1}), M(2, 1, {0.005, 0.1}), Mat::Identity(2, 2),
                      M(1, 1, {1}));
  EXPECT_TRUE(MatNear(r.K, M(1, 2, {0.917074563114, 1.635596185047}), 1e-11));
  EXPECT_TRUE(MatNear(r.Kbook, r.K, 0.0));
  EXPECT_LT(r.poles.cwiseAbs().maxCoeff(), 1.0);
}

TEST(Lqr, StateSpaceDispatchAndSampledDesignConverges) {
  // Sampled design of the double integrator tends to the continuous one as Ts → 0, with the
  // sampled cost weights Q·Ts, R·Ts.
  const StateSpace sc = makeStateSpace(M(2, 2, {0, 1, 0, 0}), M(2, 1, {0, 1}), M(1, 2, {1, 0}));
  const auto rc = lqr(sc, Mat::Identity(2, 2), M(1, 1, {1}));
  const double Ts = 1e-4;
  const StateSpace sd = c2d(sc, Ts);
  const auto rd = lqr(sd, Ts * Mat::Identity(2, 2), M(1, 1, {Ts}));
  EXPECT_TRUE(MatNear(rd.K, rc.K, 1e-3));
  EXPECT_TRUE(MatNear(rd.S, rc.S, 1e-3));  // Σ(xᵀQx + uᵀRu)Ts ≈ ∫
}

TEST(Lqr, CostOfInitialStateEqualsSimulatedCost) {
  // J(x0) = x0ᵀSx0 for the discrete LQR, summed along the closed loop.
  const Mat A = M(2, 2, {1.1, 0.2, -0.1, 0.9}), B = M(2, 1, {0, 1});
  const Mat Q = M(2, 2, {2, 0.5, 0.5, 1}), R = M(1, 1, {0.3}), N = M(2, 1, {0.1, -0.2});
  const auto r = dlqr(A, B, Q, R, N);
  Vec x(2);
  x << 1.0, -0.5;
  const double predicted = x.dot(r.S * x);
  double J = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec u = -r.K * x;
    J += x.dot(Q * x) + u.dot(R * u) + 2 * x.dot(N * u);
    x = A * x + B * u;
  }
  EXPECT_NEAR(J, predicted, 1e-10 * predicted);
}

}  // namespace
}  // namespace trajkit::control

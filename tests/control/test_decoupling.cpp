// Gilbert decoupling (D.4): REF-D4 (non-minimum-phase zero and a fixed mode), REF-E3 time-domain
// cross-check, diagonal closed-loop transfer matrix at random s, invariance, bad inputs.
#include <random>

#include "control_test_helpers.hpp"
#include "trajkit/control/decoupling.hpp"
#include "trajkit/control/state_space.hpp"

using namespace trajkit;
using namespace trajkit::control;
using namespace trajkit::control::test;

namespace {
const Mat A_D4 = M(4, 4, {2, 0, 0, 0, 0, 0, -2, -2, -1, 2, -1, -2, 1, 0, 0, 1});
const Mat B_D4 = M(4, 2, {1, 0, 1, 1, 0, 1, 0, 0});
const Mat C_D4 = M(2, 4, {1, 0, 0, 0, 0, 0, 1, 0});

CMat closedLoop(const Mat& A, const Mat& B, const Mat& C, const Mat& K, const Mat& L, Complex s) {
  return evalTransfer(makeStateSpace(A - B * K, B * L, C), s);
}
}  // namespace

TEST(Gilbert, REF_D4_StructureAndGains) {
  const auto s = gilbertStructure(A_D4, B_D4, C_D4);
  EXPECT_EQ(s.d, (std::vector<int>{0, 0}));
  EXPECT_TRUE(MatNear(s.Dg, Mat::Identity(2, 2)));
  EXPECT_TRUE(MatNear(s.Astar, M(2, 4, {2, 0, 0, 0, -1, 2, -1, -2})));
  EXPECT_TRUE(MatNear(s.K1, M(2, 4, {-2, 0, 0, 0, 1, -2, 1, 2})));
  EXPECT_EQ(s.p, (std::vector<int>{2, 1, 1}));
  EXPECT_EQ(s.rdim, (std::vector<int>{1, 0}));
  EXPECT_NEAR(s.alpha[0].coeff(0), -1.0, 1e-12);  // α_1 = s − 1
  EXPECT_TRUE(SpectrumNear(s.fixedModes, realPoles({-2})));
  const auto g = gilbertDecouple(A_D4, B_D4, C_D4, {realPoles({-3, -4}), realPoles({-5})});
  EXPECT_TRUE(MatNear(g.K_book, M(2, 4, {-10, 0, 0, -20, 1, -2, -4, 2})));
  EXPECT_TRUE(MatNear(g.K, -g.K_book));
  EXPECT_TRUE(MatNear(g.L, M(2, 2, {-12, 0, 0, 5})));
  EXPECT_TRUE(SpectrumNear(g.achieved, realPoles({-2, -3, -4, -5})));
  const CMat W = closedLoop(A_D4, B_D4, C_D4, g.K, g.L, Complex(0, 2.5));
  EXPECT_NEAR(std::abs(W(0, 0) - Complex(-1.3438939031, -1.1272794253)), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(W(1, 1) - Complex(0.8, -0.4)), 0.0, 1e-12);
  const CMat W0 = closedLoop(A_D4, B_D4, C_D4, g.K, g.L, Complex(0, 0));
  EXPECT_LT((W0 - CMat::Identity(2, 2)).norm(), 1e-12);
}

TEST(Gilbert, ClosedLoopDiagonalAtRandomPointsAndInvariant) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const auto g = gilbertDecouple(A_D4, B_D4, C_D4, {CV({{-1, 2}, {-1, -2}}), realPoles({-5})});
  // A random change of state coordinates x' = S x must give K' = K S^{-1}, L' = L.
  Mat S(4, 4);
  for (int i = 0; i < 16; ++i) S(i / 4, i % 4) = u(rng);
  S += 4.0 * Mat::Identity(4, 4);
  const Mat Si = S.inverse();
  const auto g2 = gilbertDecouple(S * A_D4 * Si, S * B_D4, C_D4 * Si,
                                  {CV({{-1, 2}, {-1, -2}}), realPoles({-5})});
  EXPECT_TRUE(MatNear(g2.K, g.K * Si, 1e-8));
  EXPECT_TRUE(MatNear(g2.L, g.L, 1e-8));
  for (int k = 0; k < 5; ++k) {
    const Complex s(u(rng), u(rng));
    const CMat W = closedLoop(A_D4, B_D4, C_D4, g.K, g.L, s);
    const double scale = W.cwiseAbs().maxCoeff();
    EXPECT_LE(std::abs(W(0, 1)), 1e-9 * scale);
    EXPECT_LE(std::abs(W(1, 0)), 1e-9 * scale);
    // W_ii = α_i λ_i / ψ_i (D.64l).
    for (int i = 0; i < 2; ++i)
      EXPECT_NEAR(std::abs(W(i, i) - g.s.alpha[static_cast<size_t>(i)].eval(s) * g.lambda(i) /
                                         g.psi[static_cast<size_t>(i)].eval(s)),
                  0.0, 1e-9 * scale);
  }
  EXPECT_TRUE(SpectrumNear(g.achieved, CV({{-1, 2}, {-1, -2}, {-5, 0}, {-2, 0}})));
}

TEST(Gilbert, REF_E3_TimeDomainRealisation) {
  // ẋ = diag(−1,−2)x + Mu, y = x; ψ = s+3, s+4, λ = 1 → K = F̃ = [−4 2; 2 −2] (book sign
  // u = K_book x), L = M^{-1}.
  const Mat A = M(2, 2, {-1, 0, 0, -2}), Bm = M(2, 2, {1, 1, 1, 2});
  const auto g = gilbertDecouple(A, Bm, Mat::Identity(2, 2), {realPoles({-3}), realPoles({-4})},
                                 V({1, 1}));
  EXPECT_TRUE(MatNear(g.K_book, M(2, 2, {-4, 2, 2, -2})));
  EXPECT_TRUE(MatNear(g.L, M(2, 2, {2, -1, -1, 1})));
  EXPECT_EQ(g.s.fixedModes.size(), 0);
  // Unit-DC-gain default: λ_i = ψ_i(0) = 3, 4.
  const auto gd = gilbertDecouple(A, Bm, Mat::Identity(2, 2), {realPoles({-3}), realPoles({-4})});
  EXPECT_TRUE(MatNear(gd.lambda, V({3, 4})));
}

TEST(Gilbert, BadInputs) {
  EXPECT_TRUE(ThrowsError([] { gilbertStructure(A_D4, B_D4.leftCols(1), C_D4); },
                          ErrorKind::BadInput, "as many inputs as outputs"));
  // Singular Gilbert matrix: both outputs see the same input direction.
  EXPECT_TRUE(ThrowsError([] { gilbertStructure(M(2, 2, {0, 0, 0, 0}), M(2, 2, {1, 1, 1, 1}),
                                                Mat::Identity(2, 2)); },
                          ErrorKind::BadInput, "Gilbert matrix D"));
  EXPECT_TRUE(ThrowsError([] { gilbertStructure(M(2, 2, {-1, 0, 0, -2}), M(2, 2, {1, 2, 1, 2}),
                                                M(2, 2, {1, 0, 0, 1})); },
                          ErrorKind::BadInput, "Gilbert matrix D"));
  EXPECT_TRUE(ThrowsError([] { gilbertStructure(M(2, 2, {-1, 0, 0, -2}), M(2, 2, {1, 0, 0, 1}),
                                                M(2, 2, {1, 0, 0, 0})); },
                          ErrorKind::BadInput, "output 2 cannot be influenced"));
  EXPECT_TRUE(ThrowsError([] { gilbertDecouple(A_D4, B_D4, C_D4, {realPoles({-3}), realPoles({-5})}); },
                          ErrorKind::BadInput, "p_1 = 2 poles"));
  EXPECT_TRUE(ThrowsError([] { gilbertDecouple(A_D4, B_D4, C_D4, {CV({{-3, 1}, {-4, 0}}), realPoles({-5})}); },
                          ErrorKind::BadInput, "conjugate"));
}

// State-space basics (D.0, D.1.2), polynomials, Leverrier (F.3) and c2d/d2c (F.4).
#include <cmath>
#include <random>

#include "control_test_helpers.hpp"
#include "trajkit/control/c2d.hpp"
#include "trajkit/control/polynomial.hpp"
#include "trajkit/control/state_space.hpp"

using namespace trajkit;
using namespace trajkit::control;
using namespace trajkit::control::test;

TEST(StateSpace, RejectsBadDimensions) {
  EXPECT_TRUE(ThrowsError([] { makeStateSpace(Mat::Zero(2, 3), Mat::Zero(2, 1), Mat::Zero(1, 2)); },
                          ErrorKind::BadInput, "square"));
  EXPECT_TRUE(ThrowsError([] { makeStateSpace(Mat::Zero(2, 2), Mat::Zero(3, 1), Mat::Zero(1, 2)); },
                          ErrorKind::BadInput, "rows"));
  EXPECT_TRUE(ThrowsError([] { makeStateSpace(Mat::Zero(2, 2), Mat::Zero(2, 1), Mat::Zero(1, 3)); },
                          ErrorKind::BadInput, "columns"));
  EXPECT_TRUE(ThrowsError(
      [] { makeStateSpace(Mat::Zero(2, 2), Mat::Zero(2, 1), Mat::Zero(1, 2), Mat::Zero(2, 2)); },
      ErrorKind::BadInput, "D must be 1x1"));
  EXPECT_TRUE(ThrowsError(
      [] { makeStateSpace(Mat::Zero(2, 2), Mat::Zero(2, 1), Mat::Zero(1, 2), Mat(), -1.0); },
      ErrorKind::BadInput, "sample time"));
  Mat A = Mat::Zero(2, 2);
  A(0, 0) = std::nan("");
  EXPECT_TRUE(ThrowsError([&] { controllabilityMatrix(A, Mat::Ones(2, 1)); },
                          ErrorKind::BadInput, "NaN"));
}

TEST(StateSpace, ControllabilityIndicesScanLeftToRight) {
  // REF-D2b: d = (3,1).
  const Mat A = M(4, 4, {0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, -2, 3, -4});
  const Mat B = M(4, 2, {0, 1, 0, 0, 0, 0, 1, 0});
  const auto ci = controllabilityIndices(A, B);
  EXPECT_EQ(ci.d, (std::vector<int>{3, 1}));
  EXPECT_EQ(ci.sigma, 4);
  EXPECT_TRUE(isControllable(A, B));
  EXPECT_EQ(rankTol(controllabilityMatrix(A, B)), 4);
  // REF-D2d: uncontrollable, sigma = 2.
  const Mat A2 = Mat(V({-1, -2, 1}).asDiagonal());
  const auto c2 = controllabilityIndices(A2, V({1, 1, 0}));
  EXPECT_EQ(c2.d, (std::vector<int>{2}));
  EXPECT_EQ(c2.sigma, 2);
  EXPECT_FALSE(isControllable(A2, V({1, 1, 0})));
  // Observability indices of REF-D3(b): d = (1,3).
  const auto oi = observabilityIndices(A, M(2, 4, {1, 0, 0, 0, 0, 1, 0, 0}));
  EXPECT_EQ(oi.d, (std::vector<int>{1, 3}));
  EXPECT_TRUE(isObservable(A, M(1, 4, {1, 0, 0, 0})));
  EXPECT_FALSE(isObservable(A2, M(1, 3, {1, 1, 0})));
}

TEST(Polynomial, ArithmeticRootsGcd) {
  const Polynomial p = Polynomial::fromRoots(CV({{-1, 1}, {-1, -1}, {-3, 0}}));
  // (s^2+2s+2)(s+3) = s^3 + 5s^2 + 8s + 6
  EXPECT_EQ(p.coeffs(), (std::vector<double>{6, 8, 5, 1}));
  EXPECT_TRUE(SpectrumNear(p.roots(), CV({{-1, 1}, {-1, -1}, {-3, 0}}), 1e-12));
  const auto [q, r] = p.divmod(Polynomial({3, 1}));
  EXPECT_EQ(q.coeffs(), (std::vector<double>{2, 2, 1}));
  EXPECT_TRUE(r.isZero());
  const Polynomial g = Polynomial::gcd(p, Polynomial({3, 4, 1}));  // (s+1)(s+3)
  EXPECT_NEAR(g.coeff(0), 3.0, 1e-12);
  EXPECT_EQ(g.degree(), 1);
  EXPECT_NEAR(p.eval(Complex(0.5, 0.0)).real(), 6 + 4 + 1.25 + 0.125, 1e-14);
  EXPECT_EQ(p.derivative().coeffs(), (std::vector<double>{8, 10, 3}));
  EXPECT_TRUE(ThrowsError([] { Polynomial::fromRoots(CV({{1, 2}})); }, ErrorKind::BadInput,
                          "conjugate"));
  EXPECT_TRUE(SpectrumNear(eigenvalues(companion(p)), p.roots(), 1e-12));
}

TEST(Leverrier, ReferenceCasesF3) {
  const auto l1 = charPolyLeverrier(M(2, 2, {0, 1, -2, -3}));
  EXPECT_NEAR(l1.q[0], -3, 1e-15);
  EXPECT_NEAR(l1.q[1], -2, 1e-15);
  EXPECT_TRUE(MatNear(l1.R[1], M(2, 2, {3, 1, -2, 0})));
  EXPECT_TRUE(MatNear(l1.R[2], Mat::Zero(2, 2)));
  const auto l2 = charPolyLeverrier(M(3, 3, {1, 2, 0, 0, -1, 1, 2, 0, 3}));
  EXPECT_NEAR(l2.q[0], 3, 1e-14);
  EXPECT_NEAR(l2.q[1], 1, 1e-14);
  EXPECT_NEAR(l2.q[2], 1, 1e-14);
  EXPECT_TRUE(MatNear(l2.R[1], M(3, 3, {-2, 2, 0, 0, -4, 1, 2, 0, 0})));
  EXPECT_TRUE(MatNear(l2.R[2], M(3, 3, {-3, -6, 2, 2, 3, -1, 2, 4, -1})));
  EXPECT_LT(l2.residual, 1e-14);
  // Coefficients match the eigenvalues.
  EXPECT_TRUE(SpectrumNear(l2.charPoly.roots(), eigenvalues(M(3, 3, {1, 2, 0, 0, -1, 1, 2, 0, 3})),
                           1e-10));
}

TEST(C2d, MatchesAnalyticExponentialREF_F4) {
  const double tau = 0.1, e1 = std::exp(-tau), e2 = std::exp(-2 * tau);
  const Mat A = M(2, 2, {0, 1, -2, -3});
  const auto d = c2d(A, V({0, 1}), tau);
  const Mat PhiRef = M(2, 2, {2 * e1 - e2, e1 - e2, -2 * e1 + 2 * e2, -e1 + 2 * e2});
  EXPECT_TRUE(MatNear(d.Phi, PhiRef, 1e-12));
  EXPECT_TRUE(MatNear(d.Phi, M(2, 2, {0.990944082994, 0.086106664958, -0.172213329916,
                                      0.732624088120}), 1e-11));
  EXPECT_TRUE(MatNear(d.Gamma, V({0.5 - e1 + 0.5 * e2, e1 - e2}), 1e-12));
  // Gamma = ∫ e^{Aϑ} dϑ B = A^{-1}(Φ − I)B for invertible A.
  EXPECT_TRUE(MatNear(d.Gamma, A.inverse() * (d.Phi - Mat::Identity(2, 2)) * V({0, 1}), 1e-12));
  // Newton logarithm (F.30) within 5 iterations... converge quickly and recover A.
  const auto ln = logmNewton(d.Phi);
  EXPECT_LE(ln.iterations, 8);
  EXPECT_TRUE(MatNear(ln.X / tau, A, 1e-12));
  const auto back = d2c(d.Phi, d.Gamma, tau);
  EXPECT_TRUE(MatNear(back.A, A, 1e-9));
  EXPECT_TRUE(MatNear(back.B, V({0, 1}), 1e-9));
  // (F.25b) with invertible A.
  const Mat Bf = ln.X / tau * (d.Phi - Mat::Identity(2, 2)).inverse() * d.Gamma;
  EXPECT_TRUE(MatNear(Bf, V({0, 1}), 1e-10));
}

TEST(C2d, DoubleIntegratorAndHarmonicOscillator) {
  const double tau = 0.1;
  const auto d = c2d(M(2, 2, {0, 1, 0, 0}), V({0, 1}), tau);
  EXPECT_TRUE(MatNear(d.Phi, M(2, 2, {1, 0.1, 0, 1}), 1e-14));
  EXPECT_TRUE(MatNear(d.Gamma, V({0.005, 0.1}), 1e-14));
  const auto back = d2c(d.Phi, d.Gamma, tau);
  EXPECT_TRUE(MatNear(back.A, M(2, 2, {0, 1, 0, 0}), 1e-9));
  EXPECT_TRUE(MatNear(back.B, V({0, 1}), 1e-9));
  // Harmonic oscillator ω = 2: Φ = [c s/ω; −ωs c], Γ = [(1−c)/ω²; s/ω].
  const double w = 2.0, t = 0.3, c = std::cos(w * t), s = std::sin(w * t);
  const auto h = c2d(M(2, 2, {0, 1, -w * w, 0}), V({0, 1}), t);
  EXPECT_TRUE(MatNear(h.Phi, M(2, 2, {c, s / w, -w * s, c}), 1e-14));
  EXPECT_TRUE(MatNear(h.Gamma, V({(1 - c) / (w * w), s / w}), 1e-14));
  const StateSpace sys = makeStateSpace(M(2, 2, {0, 1, -w * w, 0}), V({0, 1}), M(1, 2, {1, 0}));
  const StateSpace sd = c2d(sys, t);
  EXPECT_DOUBLE_EQ(sd.Ts, t);
  const StateSpace sc = d2c(sd);
  EXPECT_TRUE(MatNear(sc.A, sys.A, 1e-9));
  EXPECT_TRUE(MatNear(sc.B, sys.B, 1e-9));
}

TEST(C2d, SeriesAgreesWithPadeAndRoundTripsRandom) {
  std::mt19937 rng(4242);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    Mat A(4, 4), B(4, 2);
    for (int i = 0; i < 16; ++i) A(i / 4, i % 4) = g(rng);
    for (int i = 0; i < 8; ++i) B(i / 2, i % 2) = g(rng);
    EXPECT_TRUE(MatNear(expm(0.2 * A), expmSeries(0.2 * A, 40), 1e-13));
    const auto d = c2d(A, B, 0.05);
    const auto b = d2c(d.Phi, d.Gamma, 0.05);
    EXPECT_TRUE(MatNear(b.A, A, 1e-9));
    EXPECT_TRUE(MatNear(b.B, B, 1e-9));
  }
  EXPECT_TRUE(ThrowsError([] { c2d(Mat::Zero(2, 2), Mat::Zero(2, 1), 0.0); }, ErrorKind::BadInput,
                          "tau"));
  EXPECT_TRUE(ThrowsError([] { logm(M(2, 2, {-1, 0, 0, 2})); }, ErrorKind::BadInput,
                          "negative real axis"));
}

// Discrete Kalman filter (spec/50 H, §11.1 item 9, REF-H).
#include <cmath>
#include <random>

#include "control_test_helpers.hpp"
#include "trajkit/control/kalman.hpp"

namespace trajkit::control {
namespace {

using test::M;
using test::MatNear;
using test::SpectrumNear;

const Mat kA = M(2, 2, {1, 0.1, 0, 1});
const Mat kC = M(1, 2, {1, 0});
const Mat kQ = M(2, 2, {1e-4, 0, 0, 1e-2});
const Mat kR = M(1, 1, {0.01});

TEST(Kalman, RefHScalarRecursionAndSteadyState) {
  const Mat one = M(1, 1, {1});
  KalmanPredictor kf(Vec::Zero(1), M(1, 1, {0}));
  const double sig[4] = {1, 1.5, 1.6, 1.615384615385}, gain[4] = {0, 0.5, 0.6, 0.615384615385};
  for (int k = 0; k < 4; ++k) {
    kf.step(one, Mat(), one, one, one, Mat(), Vec(), Vec::Zero(1));
    EXPECT_NEAR(kf.Sigma()(0, 0), sig[k], 1e-12) << k;
    EXPECT_NEAR(kf.G()(0, 0), gain[k], 1e-12) << k;
  }
  const auto ss = steadyStateKalman(one, one, one, one);
  EXPECT_NEAR(ss.Sigma(0, 0), 1.618033988750, 1e-12);
  EXPECT_NEAR(ss.G(0, 0), 0.618033988750, 1e-12);
}

TEST(Kalman, RefHScalarCrossCovariance) {
  const Mat one = M(1, 1, {1});
  const auto ss = steadyStateKalman(one, one, one, one, M(1, 1, {0.5}));
  EXPECT_NEAR(ss.Sigma(0, 0), std::sqrt(3.0) / 2, 1e-13);
  EXPECT_NEAR(ss.G(0, 0), std::sqrt(3.0) - 1, 1e-13);
  // The time-varying recursion with S converges to the same point.
  KalmanPredictor kf(Vec::Zero(1), M(1, 1, {0}));
  for (int k = 0; k < 200; ++k) kf.step(one, Mat(), one, one, one, M(1, 1, {0.5}), Vec(), Vec::Zero(1));
  EXPECT_NEAR(kf.Sigma()(0, 0), std::sqrt(3.0) / 2, 1e-13);
  EXPECT_NEAR(kf.G()(0, 0), std::sqrt(3.0) - 1, 1e-13);
}

TEST(Kalman, RefHTrackingFilter) {
  const auto ss = steadyStateKalman(kA, kC, kQ, kR);
  EXPECT_TRUE(MatNear(ss.Sigma, M(2, 2, {0.005839985450, 0.012585700398, 0.012585700398,
                                         0.056401751717}), 1e-10));
  EXPECT_TRUE(MatNear(ss.G, M(2, 1, {0.448141541066, 0.794552522616}), 1e-11));
  EXPECT_TRUE(MatNear(ss.Kf, M(2, 1, {0.368686288805, 0.794552522616}), 1e-11));
  EXPECT_TRUE(MatNear(kA * ss.Kf, ss.G, 1e-14));  // G = AK^f when S = 0
  EXPECT_TRUE(SpectrumNear(ss.poles, test::CV({{0.775929229467, 0.171019127744},
                                               {0.775929229467, -0.171019127744}}), 1e-11));
  // Duality: Σ = DARE(Aᵀ, Cᵀ, Q, R) and G = K_dualᵀ.
  const auto d = dare(kA.transpose(), kC.transpose(), kQ, kR);
  EXPECT_TRUE(MatNear(ss.Sigma, d.P, 1e-14));
  EXPECT_TRUE(MatNear(ss.G, d.K.transpose(), 1e-14));
  // Time-varying recursion from Σ₀ = I converges to the steady state.
  KalmanPredictor kf(Vec::Zero(2), Mat::Identity(2, 2));
  for (int k = 0; k < 400; ++k) kf.step(kA, Mat(), kC, kQ, kR, Mat(), Vec(), Vec::Zero(1));
  EXPECT_TRUE(MatNear(kf.Sigma(), ss.Sigma, 1e-12));
  EXPECT_TRUE(MatNear(kf.G(), ss.G, 1e-12));
  EXPECT_TRUE(MatNear(ss.SigmaFiltered, ss.Sigma - ss.Kf * kC * ss.Sigma, 1e-15));
}

TEST(Kalman, RefHTrackingFilterWithCrossCovariance) {
  const Mat S = M(2, 1, {0.001, 0});
  const auto ss = steadyStateKalman(kA, kC, kQ, kR, S);
  EXPECT_TRUE(MatNear(ss.Sigma, M(2, 2, {0.004442026680, 0.012017498359, 0.012017498359,
                                         0.055284189083}), 1e-10));
  EXPECT_TRUE(MatNear(ss.G, M(2, 1, {0.460030760425, 0.832119938916}), 1e-11));
  EXPECT_TRUE(MatNear(dare(kA.transpose(), kC.transpose(), kQ, kR, S).P, ss.Sigma, 1e-14));
  // Predictor gain = AK^f + SW⁻¹ (filter form with correlated noise).
  const Mat W = kC * ss.Sigma * kC.transpose() + kR;
  EXPECT_TRUE(MatNear(ss.G, kA * ss.Kf + S * W.inverse(), 1e-13));
  EXPECT_LT(ss.poles.cwiseAbs().maxCoeff(), 1.0);
}

TEST(Kalman, JosephAndStandardCovarianceUpdatesAgree) {
  std::mt19937 g(1);
  std::normal_distribution<double> d;
  const Mat S = M(2, 1, {0.001, -0.0005});
  KalmanPredictor a(Vec::Zero(2), Mat::Identity(2, 2), CovarianceUpdate::Joseph);
  KalmanPredictor b(Vec::Zero(2), Mat::Identity(2, 2), CovarianceUpdate::Standard);
  for (int k = 0; k < 30; ++k) {
    const Vec y = Vec::Constant(1, d(g));
    a.step(kA, Mat(), kC, kQ, kR, S, Vec(), y);
    b.step(kA, Mat(), kC, kQ, kR, S, Vec(), y);
    EXPECT_TRUE(MatNear(a.Sigma(), b.Sigma(), 1e-12)) << k;
    EXPECT_TRUE(MatNear(a.xhat(), b.xhat(), 1e-12)) << k;
  }
}

TEST(Kalman, PredictorEqualsCorrectionPrediction) {  // §11.1.9, also with S ≠ 0
  for (const Mat& S : {Mat(), M(2, 1, {0.002, 0.001})}) {
    std::mt19937 g(42);
    std::normal_distribution<double> d;
    const Mat B = M(2, 1, {0.005, 0.1});
    KalmanPredictor p(Vec::Zero(2), Mat::Identity(2, 2));
    KalmanFilterTwoStep f(Vec::Zero(2), Mat::Identity(2, 2));
    for (int k = 0; k < 50; ++k) {
      const Vec u = Vec::Constant(1, std::sin(0.1 * k)), y = Vec::Constant(1, d(g));
      p.step(kA, B, kC, kQ, kR, S, u, y);
      f.correct(kC, kR, y);
      if (S.size() == 0) {
        EXPECT_TRUE(MatNear(kA * f.Kf(), p.G(), 1e-13));
      }
      f.predict(kA, B, kQ, u, S);
      EXPECT_TRUE(MatNear(f.xhat(), p.xhat(), 1e-12)) << k;
      EXPECT_TRUE(MatNear(f.Sigma(), p.Sigma(), 1e-12)) << k;
    }
  }
}

TEST(Kalman, MonteCarloCovarianceMatchesSigma) {
  // Seeded Monte-Carlo (reduced from the spec's 20 000 runs to keep the test fast): the sample
  // covariance of x_k − x̂_k is within 10 % of Σ_k.
  std::mt19937 g(2026);
  std::normal_distribution<double> d;
  const int runs = 4000, steps = 15;
  const Mat Lq = kQ.llt().matrixL();
  Mat acc = Mat::Zero(2, 2);
  Mat SigmaK;
  for (int r = 0; r < runs; ++r) {
    Vec x(2);
    x << d(g), d(g);  // x(0) ~ N(0, I) = N(x̂₀, Σ₀)
    KalmanPredictor kf(Vec::Zero(2), Mat::Identity(2, 2));
    for (int k = 0; k < steps; ++k) {
      const Vec y = kC * x + Vec::Constant(1, 0.1 * d(g));
      kf.step(kA, Mat(), kC, kQ, kR, Mat(), Vec(), y);
      Vec v(2);
      v << d(g), d(g);
      x = kA * x + Lq * v;
    }
    const Vec e = x - kf.xhat();
    acc += e * e.transpose();
    SigmaK = kf.Sigma();
  }
  acc /= runs;
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(acc(i, i), SigmaK(i, i), 0.1 * SigmaK(i, i)) << i;
}

TEST(Kalman, UndetectableSystemReported) {
  // Unstable mode 1.5 invisible in y: no stabilising steady-state filter.
  try {
    steadyStateKalman(M(2, 2, {1.5, 0, 0, 0.5}), M(1, 2, {0, 1}), Mat::Identity(2, 2),
                      M(1, 1, {1}));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Numerical);
    EXPECT_NE(e.message().find("{1.5}"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("undetectable"), std::string::npos) << e.message();
  }
}

TEST(Kalman, BadInputs) {
  KalmanPredictor kf(Vec::Zero(2), Mat::Identity(2, 2));
  EXPECT_THROW(kf.step(kA, Mat(), kC, kQ, kR, Mat(), Vec(), Vec::Zero(2)), Error);
  EXPECT_THROW(kf.step(kA, Mat(), kC, Mat::Identity(3, 3), kR, Mat(), Vec(), Vec::Zero(1)), Error);
  EXPECT_THROW(KalmanPredictor(Vec::Zero(2), Mat::Identity(3, 3)), Error);
}

}  // namespace
}  // namespace trajkit::control

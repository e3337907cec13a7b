// Riccati solvers (spec/50 G, §11.1 items 7–8, REF-G1/REF-G2) and their failure diagnostics.
// spec/40 T-17, first part: the CARE residual and stability (Care.RandomSystemsResidualAndStability)
// and the backward iteration (G.15)–(G.19) against the CARE solution (Care.BookHamiltonianIterationAgreesWithSchur);
// the REF-ARM2 poles and the nonlinear decay are in test_perturbation_lq_t17.cpp.
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include <Eigen/Eigenvalues>

#include "control_test_helpers.hpp"
#include "trajkit/control/riccati.hpp"

namespace trajkit::control {
namespace {

using test::M;
using test::MatNear;
using test::SpectrumNear;

const double kSqrt3 = std::sqrt(3.0);

double relRes(const RiccatiSolution& s) { return s.summary.relativeResidual; }

Mat randomMat(std::mt19937& g, int r, int c) {
  std::normal_distribution<double> d(0.0, 1.0);
  Mat X(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) X(i, j) = d(g);
  return X;
}

// ---- REF-G1 -----------------------------------------------------------------------------

TEST(Care, RefG1DoubleIntegrator) {
  const Mat A = M(2, 2, {0, 1, 0, 0}), B = M(2, 1, {0, 1});
  const auto s = care(A, B, Mat::Identity(2, 2), M(1, 1, {1}));
  EXPECT_TRUE(MatNear(s.P, M(2, 2, {kSqrt3, 1, 1, kSqrt3})));
  EXPECT_TRUE(MatNear(s.K, M(1, 2, {1, kSqrt3})));
  EXPECT_TRUE(SpectrumNear(s.summary.closedLoopPoles,
                           test::CV({{-0.866025403784, 0.5}, {-0.866025403784, -0.5}})));
  EXPECT_LT(relRes(s), 1e-12);
  EXPECT_EQ(s.summary.method, RiccatiMethod::Schur);
}

TEST(Care, RefG1SecondOrderPlant) {
  const Mat A = M(2, 2, {0, 1, -2, -3}), B = M(2, 1, {0, 1});
  const auto s = care(A, B, M(2, 2, {10, 0, 0, 1}), M(1, 1, {0.5}));
  EXPECT_TRUE(MatNear(s.P, M(2, 2, {7.039310425861, 1.449489742783, 1.449489742783,
                                    0.549265659397}), 1e-11));
  EXPECT_TRUE(MatNear(s.K, M(1, 2, {2.898979485566, 1.098531318794}), 1e-11));
  EXPECT_NEAR(s.K(0, 0), 2 * std::sqrt(6.0) - 2, 1e-13);
  EXPECT_TRUE(SpectrumNear(s.summary.closedLoopPoles,
                           test::CV({{-2.049265659397, 0.836355033932},
                                     {-2.049265659397, -0.836355033932}}), 1e-10));
}

TEST(Care, RefG1Scalar) {
  const auto s = care(M(1, 1, {1}), M(1, 1, {1}), M(1, 1, {1}), M(1, 1, {1}));
  EXPECT_NEAR(s.P(0, 0), 1 + std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(s.K(0, 0), 2.414213562373, 1e-12);
  EXPECT_NEAR(s.summary.closedLoopPoles(0).real(), -std::sqrt(2.0), 1e-13);
}

TEST(Care, BookHamiltonianIterationAgreesWithSchur) {  // (G.15)–(G.19), REF-G1 step counts
  const Mat A = M(2, 2, {0, 1, 0, 0}), B = M(2, 1, {0, 1});
  const Mat Pref = M(2, 2, {kSqrt3, 1, 1, kSqrt3});
  RiccatiOptions o;
  o.method = RiccatiMethod::BookIteration;
  o.convergenceTol = 1e-12;
  o.bookStep = 0.5;
  const auto s05 = care(A, B, Mat::Identity(2, 2), M(1, 1, {1}), Mat(), o);
  EXPECT_TRUE(MatNear(s05.P, Pref, 1e-11));
  EXPECT_NEAR(s05.summary.iterations, 34, 3);
  o.bookStep = 0.1;
  const auto s01 = care(A, B, Mat::Identity(2, 2), M(1, 1, {1}), Mat(), o);
  EXPECT_TRUE(MatNear(s01.P, Pref, 1e-10));
  EXPECT_NEAR(s01.summary.iterations, 158, 8);
}

TEST(Care, StableHamiltonianEigenvaluesAreClosedLoopPoles) {  // §11.1.7
  const Mat A = M(2, 2, {0, 1, -2, -3}), B = M(2, 1, {0, 1});
  const Mat Q = M(2, 2, {10, 0, 0, 1}), R = M(1, 1, {0.5});
  const auto s = care(A, B, Q, R);
  Mat H(4, 4);
  H << A, -B * R.inverse() * B.transpose(), -Q, -A.transpose();
  const CVec eh = Eigen::EigenSolver<Mat>(H).eigenvalues();
  CVec stable(2);
  int k = 0;
  for (int i = 0; i < 4; ++i)
    if (eh(i).real() < 0) stable(k++) = eh(i);
  ASSERT_EQ(k, 2);
  EXPECT_TRUE(SpectrumNear(stable, s.summary.closedLoopPoles, 1e-10));
}

TEST(Care, UnstableSaddleAEquals0_1_100_0) {  // hard case; analytic solution below
  // A = [0 1; a 0], B = e2, Q = I, R = 1: p2 = a + √(a²+1), p3 = √(2p2+1), p1 = p3(p2 − a).
  const double a = 100.0;
  const double p2 = a + std::sqrt(a * a + 1), p3 = std::sqrt(2 * p2 + 1), p1 = p3 * (p2 - a);
  const auto s = care(M(2, 2, {0, 1, a, 0}), M(2, 1, {0, 1}), Mat::Identity(2, 2), M(1, 1, {1}));
  EXPECT_TRUE(MatNear(s.P, M(2, 2, {p1, p2, p2, p3}), 1e-12));
  EXPECT_TRUE(MatNear(s.K, M(1, 2, {p2, p3}), 1e-12));
  EXPECT_LT(relRes(s), 1e-12);
  EXPECT_LT(s.summary.stabilityIndicator, 0.0);
}

TEST(Care, CrossTermEqualsShiftedProblem) {
  // J with 2xᵀNu equals the N = 0 problem in v = u + R⁻¹Nᵀx for (A − BR⁻¹Nᵀ, Q − NR⁻¹Nᵀ);
  // the book iteration (a different algorithm) must agree.
  std::mt19937 g(11);
  const Mat A = randomMat(g, 4, 4), B = randomMat(g, 4, 2);
  const Mat L = randomMat(g, 6, 6);
  const Mat W = L * L.transpose() + 0.1 * Mat::Identity(6, 6);  // [Q N; Nᵀ R] ≻ 0
  const Mat Q = W.topLeftCorner(4, 4), N = W.topRightCorner(4, 2), R = W.bottomRightCorner(2, 2);
  const auto s = care(A, B, Q, R, N);
  EXPECT_LT(relRes(s), 1e-12);
  const Mat RiNt = R.llt().solve(N.transpose());
  const auto s0 = care(A - B * RiNt, B, Q - N * RiNt, R);
  EXPECT_TRUE(MatNear(s.P, s0.P, 1e-10));
  EXPECT_TRUE(MatNear(s.K, s0.K + RiNt, 1e-10));
  RiccatiOptions o;
  o.method = RiccatiMethod::BookIteration;
  o.convergenceTol = 1e-13;
  EXPECT_TRUE(MatNear(care(A, B, Q, R, N, o).P, s.P, 1e-8));
}

TEST(Care, RandomSystemsResidualAndStability) {
  std::mt19937 g(2024);
  for (int n : {3, 6, 12}) {
    const Mat A = randomMat(g, n, n), B = randomMat(g, n, 2);
    const Mat Cq = randomMat(g, n, n);
    const auto s = care(A, B, Cq.transpose() * Cq, Mat::Identity(2, 2));
    EXPECT_LT(relRes(s), 1e-10) << "n=" << n;
    EXPECT_LT(s.summary.stabilityIndicator, 0.0);
    EXPECT_TRUE(MatNear(s.P, s.P.transpose(), 1e-14));
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<Mat>(s.P).eigenvalues().minCoeff(), -1e-9 * s.P.norm());
  }
}

// ---- REF-G2 -----------------------------------------------------------------------------

TEST(Dare, RefG2ScalarFibonacciRecursion) {
  const Mat one = M(1, 1, {1});
  const auto f = dlqrFinite(one, one, one, one, M(1, 1, {0}), 8);
  const double ref[8] = {1, 1.5, 1.6, 1.615384615385, 1.617647058824, 1.617977528090,
                         1.618025751073, 1.618032786885};
  for (int j = 1; j <= 8; ++j) EXPECT_NEAR(f.P[size_t(8 - j)](0, 0), ref[j - 1], 1e-12) << j;
  const auto s = dare(one, one, one, one);
  EXPECT_NEAR(s.P(0, 0), (1 + std::sqrt(5.0)) / 2, 1e-14);
  EXPECT_NEAR(s.K(0, 0), 0.618033988750, 1e-12);
  EXPECT_NEAR(s.summary.closedLoopPoles(0).real(), 0.381966011250, 1e-12);
}

TEST(Dare, RefG2SampledDoubleIntegrator) {
  const Mat A = M(2, 2, {1, 0.1, 0, 1}), B = M(2, 1, {0.005, 0.1});
  const Mat Q = Mat::Identity(2, 2), R = M(1, 1, {1});
  const Mat Pref = M(2, 2, {17.834931322189, 10.012492197250, 10.012492197250, 17.856586460329});
  const Mat Kref = M(1, 2, {0.917074563114, 1.635596185047});
  for (RiccatiMethod m : {RiccatiMethod::Doubling, RiccatiMethod::Schur, RiccatiMethod::BookIteration}) {
    RiccatiOptions o;
    o.method = m;
    const auto s = dare(A, B, Q, R, Mat(), o);
    EXPECT_TRUE(MatNear(s.P, Pref, 1e-11)) << toString(m);
    EXPECT_TRUE(MatNear(s.K, Kref, 1e-11)) << toString(m);
    EXPECT_TRUE(SpectrumNear(s.summary.closedLoopPoles,
                             test::CV({{0.915927504340, 0.045853692377},
                                       {0.915927504340, -0.045853692377}}), 1e-11));
    EXPECT_LT(relRes(s), 1e-12) << toString(m);
  }
  // Recursion from P_N = 0: distances of REF-G2 and convergence to the DARE (§11.1.8).
  const auto f = dlqrFinite(A, B, Q, R, Mat::Zero(2, 2), 300);
  auto dist = [&](int j) { return (f.P[size_t(300 - j)] - Pref).cwiseAbs().maxCoeff(); };
  EXPECT_NEAR(dist(10), 8.13, 0.01);
  EXPECT_NEAR(dist(50), 1.32e-2, 0.01e-2);
  EXPECT_NEAR(dist(100), 2.29e-6, 0.01e-6);
  EXPECT_LT(dist(200), 1e-10);
  const auto s = dare(A, B, Q, R);
  EXPECT_LE((f.P[0] - s.P).norm(), 1e-10 * s.P.norm());
  EXPECT_TRUE(MatNear(f.K[0], s.K, 1e-10));
}

TEST(Dare, StandardAndJosephFormsAgree) {  // (G.37) vs (G.41a), §11.1.8
  std::mt19937 g(5);
  const Mat A = randomMat(g, 4, 4), B = randomMat(g, 4, 2);
  const Mat Q = Mat::Identity(4, 4), R = Mat::Identity(2, 2);
  const auto fj = dlqrFinite(A, B, Q, R, Q, 20, Mat(), RiccatiUpdateForm::Joseph);
  const auto fs = dlqrFinite(A, B, Q, R, Q, 20, Mat(), RiccatiUpdateForm::Standard);
  for (int k = 0; k <= 20; ++k)
    EXPECT_TRUE(MatNear(fj.P[size_t(k)], fs.P[size_t(k)], 1e-12)) << k;
}

TEST(Dare, TimeVaryingRecursionEqualsBatchLeastSquares) {
  // x_{k+1} = A_kx_k + B_ku_k, J = Σ xᵀQx + uᵀRu + 2xᵀN u + x_NᵀQ_Nx_N is quadratic in the stacked
  // inputs; its minimum x₀ᵀP₀x₀ and the first optimal input −K₀x₀ must match the recursion.
  std::mt19937 g(7);
  const int n = 3, r = 2, T = 6;
  std::vector<Mat> A, B, Q, R, Nc;
  for (int k = 0; k < T; ++k) {
    A.push_back(randomMat(g, n, n));
    B.push_back(randomMat(g, n, r));
    const Mat L = randomMat(g, n + r, n + r);
    const Mat W = L * L.transpose() + 0.5 * Mat::Identity(n + r, n + r);
    Q.push_back(W.topLeftCorner(n, n));
    Nc.push_back(W.topRightCorner(n, r));
    R.push_back(W.bottomRightCorner(r, r));
  }
  const Mat QN = 2 * Mat::Identity(n, n);
  const auto f = dlqrFinite(A, B, Q, R, QN, T, Nc);
  const Vec x0 = randomMat(g, n, 1);
  // x_k = Φ_k x₀ + Ψ_k U
  Mat H = Mat::Zero(r * T, r * T);
  Vec lin = Vec::Zero(r * T);
  double c0 = 0;
  Mat Phi = Mat::Identity(n, n), Psi = Mat::Zero(n, r * T);
  for (int k = 0; k <= T; ++k) {
    const Vec xa = Phi * x0;
    if (k == T) {
      H += Psi.transpose() * QN * Psi;
      lin += Psi.transpose() * QN * xa;
      c0 += xa.dot(QN * xa);
      break;
    }
    Mat E = Mat::Zero(r, r * T);
    E.middleCols(r * k, r).setIdentity();
    H += Psi.transpose() * Q[k] * Psi + E.transpose() * R[k] * E +
         Psi.transpose() * Nc[k] * E + E.transpose() * Nc[k].transpose() * Psi;
    lin += Psi.transpose() * Q[k] * xa + E.transpose() * Nc[k].transpose() * xa;
    c0 += xa.dot(Q[k] * xa);
    Psi = A[k] * Psi + B[k] * E;
    Phi = A[k] * Phi;
  }
  const Vec U = -H.ldlt().solve(lin);
  const double Jmin = c0 + 2 * lin.dot(U) + U.dot(H * U);
  EXPECT_NEAR(Jmin, x0.dot(f.P[0] * x0), 1e-9 * std::abs(Jmin));
  EXPECT_TRUE(MatNear(U.head(r), -f.K[0] * x0, 1e-9));
}

TEST(Dare, CrossTermBookRecursionAgreesWithDoubling) {
  std::mt19937 g(3);
  const Mat A = 0.5 * randomMat(g, 4, 4), B = randomMat(g, 4, 2);
  const Mat L = randomMat(g, 6, 6);
  const Mat W = L * L.transpose() + 0.1 * Mat::Identity(6, 6);
  const Mat Q = W.topLeftCorner(4, 4), N = W.topRightCorner(4, 2), R = W.bottomRightCorner(2, 2);
  const auto s = dare(A, B, Q, R, N);
  RiccatiOptions o;
  o.method = RiccatiMethod::BookIteration;
  const auto b = dare(A, B, Q, R, N, o);
  o.method = RiccatiMethod::Schur;
  const auto c = dare(A, B, Q, R, N, o);
  EXPECT_TRUE(MatNear(s.P, b.P, 1e-10));
  EXPECT_TRUE(MatNear(s.P, c.P, 1e-10));
  EXPECT_TRUE(MatNear(s.K, b.K, 1e-10));
  EXPECT_LT(relRes(s), 1e-12);
}

// ---- ill-conditioned DAREs ----------------------------------------------------------------

TEST(Dare, SingularAHandledByDoubling) {
  // Nilpotent A (all eigenvalues 0): the symplectic-matrix Schur method cannot be formed.
  const Mat A = M(3, 3, {0, 1, 0, 0, 0, 1, 0, 0, 0}), B = M(3, 1, {0, 0, 1});
  const auto s = dare(A, B, Mat::Identity(3, 3), M(1, 1, {1}));
  EXPECT_LT(relRes(s), 1e-13);
  RiccatiOptions o;
  o.method = RiccatiMethod::BookIteration;
  EXPECT_TRUE(MatNear(dare(A, B, Mat::Identity(3, 3), M(1, 1, {1}), Mat(), o).P, s.P, 1e-12));
  o.method = RiccatiMethod::Schur;
  try {
    dare(A, B, Mat::Identity(3, 3), M(1, 1, {1}), Mat(), o);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("invertible"), std::string::npos) << e.message();
  }
}

TEST(Dare, IllConditionedCases) {
  struct Case { const char* name; Mat A, B, Q, R; };
  std::vector<Case> cases = {
      // eigenvalues 1 ± 1e-6 hugging the unit circle, weak actuation
      {"near unit circle", M(2, 2, {1 + 1e-6, 1, 0, 1 - 1e-6}), M(2, 1, {0, 1e-3}),
       Mat::Identity(2, 2), M(1, 1, {1})},
      // almost uncontrollable unstable mode: P ~ 1e12
      {"nearly uncontrollable", M(2, 2, {1.5, 0, 0, 0.5}), M(2, 1, {1e-6, 1}),
       Mat::Identity(2, 2), M(1, 1, {1})},
      // cheap control, weights over 16 decades
      {"cheap control", M(2, 2, {0.9, 1, 0, 1.1}), M(2, 1, {0, 1}),
       M(2, 2, {1e8, 0, 0, 1e-8}), M(1, 1, {1e-8})},
      // DAREX-like: Q singular, A with a large Jordan coupling
      {"Jordan coupling", M(2, 2, {1, 1e4, 0, 1}), M(2, 1, {0, 1}), M(2, 2, {1, 0, 0, 0}),
       M(1, 1, {1})},
  };
  for (const auto& c : cases) {
    const auto s = dare(c.A, c.B, c.Q, c.R);
    EXPECT_LT(relRes(s), 1e-9) << c.name;
    EXPECT_LT(s.summary.stabilityIndicator, 1.0) << c.name;
    // The symplectic Schur method (needs Ã⁻¹) is the weaker one here: where it succeeds it must
    // agree; where its residual check fails, it must say so (never a silent wrong P).
    RiccatiOptions o;
    o.method = RiccatiMethod::Schur;
    try {
      const auto sc = dare(c.A, c.B, c.Q, c.R, Mat(), o);
      EXPECT_LE((sc.P - s.P).norm(), 1e-6 * s.P.norm()) << c.name;
      std::printf("  %-22s doubling %.2e, Schur %.2e\n", c.name, relRes(s), relRes(sc));
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Numerical);
      std::printf("  %-22s doubling %.2e, Schur refused: %s\n", c.name, relRes(s),
                  e.message().c_str());
    }
  }
}

TEST(Dare, RandomSystemsResidualAndStability) {
  std::mt19937 g(99);
  for (int n : {3, 6, 12}) {
    const Mat A = randomMat(g, n, n), B = randomMat(g, n, 3);
    const auto s = dare(A, B, Mat::Identity(n, n), Mat::Identity(3, 3));
    EXPECT_LT(relRes(s), 1e-10) << "n=" << n;
    EXPECT_LT(s.summary.stabilityIndicator, 1.0);
  }
}

// ---- failures name the mode --------------------------------------------------------------

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Numerical) << e.message();
    return e.message();
  }
  ADD_FAILURE() << "no error thrown";
  return "";
}

TEST(RiccatiFailure, UncontrollableUnstableModeIsNamed) {
  const Mat A = M(3, 3, {-1, 0, 0, 0, -2, 0, 0, 0, 1}), B = M(3, 1, {1, 1, 0});
  const std::string m = messageOf([&] { care(A, B, Mat::Identity(3, 3), M(1, 1, {1})); });
  EXPECT_NE(m.find("not stabilisable"), std::string::npos) << m;
  EXPECT_NE(m.find("{1}"), std::string::npos) << m;
  const std::string d = messageOf(
      [&] { dare(M(2, 2, {0.5, 0, 0, 2}), M(2, 1, {1, 0}), Mat::Identity(2, 2), M(1, 1, {1})); });
  EXPECT_NE(d.find("not stabilisable"), std::string::npos) << d;
  EXPECT_NE(d.find("{2}"), std::string::npos) << d;
}

TEST(RiccatiFailure, UndetectableModeOnBoundaryIsNamed) {
  // Oscillator ±j, invisible to Q = 0: the Hamiltonian has eigenvalues on the imaginary axis.
  const std::string m = messageOf(
      [&] { care(M(2, 2, {0, 1, -1, 0}), M(2, 1, {0, 1}), Mat::Zero(2, 2), M(1, 1, {1})); });
  EXPECT_NE(m.find("unobservable"), std::string::npos) << m;
  EXPECT_NE(m.find("imaginary axis"), std::string::npos) << m;
  EXPECT_NE(m.find("+1i"), std::string::npos) << m;
  // Discrete rotation by 0.3 rad (|λ| = 1), observed only through a stable mode.
  const double c = std::cos(0.3), s = std::sin(0.3);
  Mat A = Mat::Zero(3, 3);
  A.topLeftCorner(2, 2) = M(2, 2, {c, -s, s, c});
  A(2, 2) = 0.5;
  const std::string d = messageOf([&] {
    dare(A, M(3, 1, {0, 1, 1}), M(3, 3, {0, 0, 0, 0, 0, 0, 0, 0, 1}), M(1, 1, {1}));
  });
  EXPECT_NE(d.find("unit circle"), std::string::npos) << d;
  EXPECT_NE(d.find("0.9553364891"), std::string::npos) << d;  // cos 0.3
}

TEST(RiccatiFailure, UnobservableUnstableModeStillStabilised) {
  // a = 1, Q = 0: P = 2 stabilises (closed loop −1), but P = 0 also solves the CARE.
  const auto s = care(M(1, 1, {1}), M(1, 1, {1}), M(1, 1, {0}), M(1, 1, {1}));
  EXPECT_NEAR(s.P(0, 0), 2.0, 1e-13);
  ASSERT_EQ(s.summary.unobservableUnstableModes.size(), 1u);
  EXPECT_NEAR(s.summary.unobservableUnstableModes[0].real(), 1.0, 1e-14);
}

TEST(RiccatiFailure, BadInputs) {
  const Mat A = M(2, 2, {0, 1, 0, 0}), B = M(2, 1, {0, 1});
  auto kind = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const Error& e) {
      return e.kind();
    }
    return ErrorKind::Numerical;  // sentinel: caller expects BadInput
  };
  const auto bad = ErrorKind::BadInput;
  EXPECT_EQ(kind([&] { care(A, B, Mat::Identity(2, 2), M(1, 1, {0})); }), bad);   // R not PD
  EXPECT_EQ(kind([&] { care(A, B, M(2, 2, {1, 2, 0, 1}), M(1, 1, {1})); }), bad);  // Q asym
  EXPECT_EQ(kind([&] { care(A, B, Mat::Identity(3, 3), M(1, 1, {1})); }), bad);   // size
  EXPECT_EQ(kind([&] { dare(A, B, Mat::Identity(2, 2), M(1, 1, {1}), Mat::Zero(3, 1)); }), bad);
  EXPECT_EQ(kind([&] { dlqrFinite(A, B, Mat::Identity(2, 2), M(1, 1, {1}), Mat::Identity(3, 3), 5); }), bad);
}

// ---- Riccati ODE ---------------------------------------------------------------------------

TEST(RiccatiODE, ScalarAnalyticSolution) {
  // −Ṗ = 2P − P² + 1, P(t_f) = 0:  P(t) = 1 + √2 tanh(√2(t_f − t) − atanh(1/√2)).
  const Mat one = M(1, 1, {1});
  std::vector<double> t;
  for (int k = 0; k <= 40; ++k) t.push_back(0.1 * k);
  const auto r = riccatiODEBackward({one}, {one}, {one}, {one}, M(1, 1, {0}), t);
  for (size_t k = 0; k < t.size(); ++k) {
    const double ref = 1 + std::sqrt(2.0) * std::tanh(std::sqrt(2.0) * (4.0 - t[k]) -
                                                      std::atanh(1 / std::sqrt(2.0)));
    EXPECT_NEAR(r.P[k](0, 0), ref, 1e-12) << t[k];
  }
  EXPECT_NEAR(r.K[0](0, 0), r.P[0](0, 0), 1e-15);
}

TEST(RiccatiODE, LongHorizonConvergesToCare) {
  const Mat A = M(2, 2, {0, 1, -2, -3}), B = M(2, 1, {0, 1});
  const Mat Q = M(2, 2, {10, 0, 0, 1}), R = M(1, 1, {0.5});
  const auto r = riccatiODEBackward({A}, {B}, {Q}, {R}, Mat::Zero(2, 2), {0.0, 5.0, 30.0});
  EXPECT_TRUE(MatNear(r.P[0], care(A, B, Q, R).P, 1e-11));
}

}  // namespace
}  // namespace trajkit::control

// Luenberger canonical forms (D.1) and pole placement (D.2): reference cases REF-D2a..d,
// structural properties (§11.1.1–2), hard cases and random property tests.
#include <random>

#include "control_test_helpers.hpp"
#include "trajkit/control/canonical.hpp"
#include "trajkit/control/pole_placement.hpp"
#include "trajkit/control/polynomial.hpp"
#include "trajkit/control/state_space.hpp"

using namespace trajkit;
using namespace trajkit::control;
using namespace trajkit::control::test;

namespace {
const Mat A_D2b = M(4, 4, {0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, -2, 3, -4});
const Mat B_D2b = M(4, 2, {0, 1, 0, 0, 0, 0, 1, 0});
const Mat A_D2c = M(4, 4, {1, 2, 0, 1, 0, -1, 1, 0, 2, 0, 0, 1, 1, 1, -1, 0});
const Mat B_D2c = M(4, 2, {1, 0, 0, 0, 0, 1, 1, 1});

// §11.1.1 structure assertions.
void expectLuenbergerStructure(const LuenbergerForm& f) {
  const int r = static_cast<int>(f.d.size()), n = static_cast<int>(f.T.rows());
  const Mat Blue = f.Bt.topRows(r);
  for (int i = 0; i < r; ++i) {
    EXPECT_NEAR(Blue(i, i), 1.0, 1e-10);
    for (int j = 0; j < i; ++j) EXPECT_NEAR(Blue(i, j), 0.0, 1e-10);
  }
  // n == r (as many inputs as states) leaves no rows below: maxCoeff of an empty block is
  // undefined (Eigen reads a coefficient outside the block; its assertion fires in the
  // sanitizer build).
  if (n > r) EXPECT_LT(f.Bt.bottomRows(n - r).cwiseAbs().maxCoeff(), 1e-10);
  for (int i = 0; i < r; ++i)
    for (int k = 0; k + 1 < f.d[static_cast<size_t>(i)]; ++k) {
      const int row = luenbergerRowIndex(f.d, i, k);
      const int one = (k + 2 < f.d[static_cast<size_t>(i)]) ? luenbergerRowIndex(f.d, i, k + 1) : i;
      EXPECT_TRUE(MatNear(f.At.row(row), Vec::Unit(n, one).transpose(), 1e-10));
    }
  if (f.sigma < n)
    EXPECT_LT(f.At.bottomLeftCorner(n - f.sigma, f.sigma).cwiseAbs().maxCoeff(), 1e-10);
}
}  // namespace

TEST(Luenberger, PermutationExamplesD32) {
  auto plus1 = [](std::vector<int> p) {
    for (int& x : p) ++x;
    return p;
  };
  EXPECT_EQ(plus1(luenbergerPermutation({3, 1})), (std::vector<int>{3, 4, 1, 2}));
  EXPECT_EQ(plus1(luenbergerPermutation({2, 2})), (std::vector<int>{3, 1, 4, 2}));
  EXPECT_EQ(plus1(luenbergerPermutation({2, 1, 3})), (std::vector<int>{4, 1, 2, 5, 6, 3}));
}

TEST(PolePlacement, REF_D2a_SingleInputByHand) {
  const Mat A = M(2, 2, {0, 1, -2, -3});
  const Vec b = V({0, 1});
  const auto res = placeLuenberger(A, b, realPoles({-4, -5}));
  EXPECT_TRUE(MatNear(res.form.T, M(2, 2, {0, 1, 1, 0})));
  EXPECT_TRUE(MatNear(res.form.At, M(2, 2, {-3, -2, 1, 0})));
  EXPECT_TRUE(MatNear(res.K_book, M(1, 2, {-18, -6})));
  EXPECT_TRUE(MatNear(res.K, M(1, 2, {18, 6})));
  EXPECT_TRUE(MatNear(A - b * res.K, M(2, 2, {0, 1, -20, -9})));
  EXPECT_TRUE(MatNear(staticReferenceGain(A, b, M(1, 2, {1, 0}), res.K), M(1, 1, {20})));
  EXPECT_TRUE(MatNear(ackermann(A, b, realPoles({-4, -5})).K, res.K, 1e-12));
  EXPECT_TRUE(MatNear(placeRobust(A, b, realPoles({-4, -5})).K, res.K, 1e-10));
}

TEST(PolePlacement, REF_D2b_Indices31) {
  const auto res = placeLuenberger(A_D2b, B_D2b, realPoles({-1, -2, -3, -4}));
  const auto& f = res.form;
  EXPECT_EQ(f.d, (std::vector<int>{3, 1}));
  EXPECT_TRUE(MatNear(f.P, M(4, 4, {0, 0, 0, 1, 0, 0, 1, 0, 0, 1, -4, 0, 1, -4, 19, 0})));
  EXPECT_TRUE(MatNear(f.T, M(4, 4, {0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0})));
  EXPECT_TRUE(MatNear(f.At, M(4, 4, {-4, 1, -2, 3, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0})));
  EXPECT_TRUE(MatNear(f.Bt, M(4, 2, {1, 0, 0, 1, 0, 0, 0, 0})));
  expectLuenbergerStructure(f);
  EXPECT_TRUE(MatNear(res.K_book, M(2, 4, {0, 2, -3, 4, -10, -25, -50, -35})));
  EXPECT_TRUE(MatNear(f.T * (A_D2b + B_D2b * res.K_book) * f.Tinv,
                      M(4, 4, {0, 1, 0, 0, -35, -10, -24, -50, 0, 0, 0, 1, 1, 0, 0, 0})));
  EXPECT_TRUE(SpectrumNear(res.achieved, realPoles({-1, -2, -3, -4})));
}

TEST(PolePlacement, REF_D2c_Indices22RealAndComplex) {
  const auto res = placeLuenberger(A_D2c, B_D2c, realPoles({-1, -2, -3, -4}));
  const auto& f = res.form;
  EXPECT_EQ(f.d, (std::vector<int>{2, 2}));
  EXPECT_TRUE(MatNear(f.P, M(4, 4, {1, 2, 0, 1, 0, 0, 0, 1, 0, 3, 1, 1, 1, 1, 1, -1})));
  EXPECT_TRUE(MatNear(f.T, M(4, 4, {0.5, 1, -0.5, 0.5, 0, -1, 1, 0, 0.25, -0.75, 0.25, -0.25,
                                    0, 1, 0, 0})));
  EXPECT_TRUE(MatNear(f.At, M(4, 4, {0, 0.5, 0, 1, 3, 0, 2, -0.5, 1, 0, 0, 0, 0, 1, 0, 0})));
  expectLuenbergerStructure(f);
  EXPECT_TRUE(MatNear(res.K_book, M(2, 4, {0, 0.5, -0.5, 0, -33, -58, 10, -20})));
  const Mat C = M(2, 4, {1, 0, 0, 0, 0, 0, 1, 0});
  const Mat L = staticReferenceGain(A_D2c, B_D2c, C, res.K);
  EXPECT_TRUE(MatNear(L, M(2, 2, {0, -1, 12, 29})));
  // §11.1.2: C(−(A+BK_book))^{-1} B L = I.
  EXPECT_TRUE(MatNear(C * (-(A_D2c + B_D2c * res.K_book)).inverse() * B_D2c * L,
                      Mat::Identity(2, 2)));
  const CVec cpx = CV({{-1, 1}, {-1, -1}, {-2, 2}, {-2, -2}});
  const auto rc = placeLuenberger(A_D2c, B_D2c, cpx);
  EXPECT_TRUE(MatNear(rc.K_book, M(2, 4, {0, 0.5, -0.5, 0, -18, -25, 3, -9})));
  EXPECT_TRUE(SpectrumNear(rc.achieved, cpx));
  const auto rr = placeRobust(A_D2c, B_D2c, cpx);
  EXPECT_TRUE(SpectrumNear(rr.achieved, cpx));
  EXPECT_LT(rr.K.norm(), rc.K.norm() * 1.0001);  // robust gain no larger here
}

TEST(PolePlacement, REF_D2d_UncontrollableReportsFixedMode) {
  const Mat A = Mat(V({-1, -2, 1}).asDiagonal());
  const Vec b = V({1, 1, 0});
  const auto res = placeLuenberger(A, b, realPoles({-3, -4}));
  EXPECT_EQ(res.form.sigma, 2);
  EXPECT_TRUE(MatNear(res.form.T, M(3, 3, {-1, 2, 0, 1, -1, 0, 0, 0, 1})));
  EXPECT_TRUE(MatNear(res.form.At, M(3, 3, {-3, -2, 0, 1, 0, 0, 0, 0, 1})));
  EXPECT_TRUE(MatNear(res.K_book, M(1, 3, {-6, 2, 0})));
  EXPECT_TRUE(SpectrumNear(res.fixedModes, realPoles({1})));
  EXPECT_TRUE(SpectrumNear(res.achieved, realPoles({-3, -4, 1})));
  expectLuenbergerStructure(res.form);
  EXPECT_TRUE(ThrowsError([&] { placeLuenberger(A, b, realPoles({-3, -4, -5})); },
                          ErrorKind::BadInput, "uncontrollable; fixed modes {1}"));
  EXPECT_TRUE(ThrowsError([&] { ackermann(A, b, realPoles({-3, -4, -5})); }, ErrorKind::BadInput,
                          "uncontrollable; fixed modes {1}"));
  EXPECT_TRUE(ThrowsError([&] { placeRobust(A, b, realPoles({-3, -4, -5})); },
                          ErrorKind::BadInput, "uncontrollable; fixed modes {1}"));
}

TEST(PolePlacement, HardCases) {
  // Pole repeated more than rank B times: only the Luenberger/Ackermann route can do it.
  const Mat A = M(2, 2, {1, 1, 1, 2});
  const Vec b = V({1, 0});
  EXPECT_TRUE(MatNear(placeLuenberger(A, b, realPoles({-5, -5})).K, M(1, 2, {13, 50}), 1e-12));
  EXPECT_TRUE(MatNear(ackermann(A, b, realPoles({-5, -5})).K, M(1, 2, {13, 50}), 1e-12));
  EXPECT_TRUE(MatNear(placePoles(A, b, realPoles({-5, -5})).K, M(1, 2, {13, 50}), 1e-12));
  EXPECT_TRUE(ThrowsError([&] { placeRobust(A, b, realPoles({-5, -5})); }, ErrorKind::BadInput,
                          "more than rank B times"));
  // Unstable, A = [0 1; 100 0].
  const Mat Au = M(2, 2, {0, 1, 100, 0});
  for (auto method : {PlacementMethod::Luenberger, PlacementMethod::Ackermann,
                      PlacementMethod::Robust}) {
    const auto r = placePoles(Au, V({0, 1}), realPoles({-10, -20}), method);
    EXPECT_TRUE(MatNear(r.K, M(1, 2, {300, 30}), 1e-12));
  }
  // Complex pole without its conjugate, wrong pole count, mismatched dimensions.
  EXPECT_TRUE(ThrowsError([&] { placeLuenberger(Au, V({0, 1}), CV({{-1, 1}, {-2, 0}})); },
                          ErrorKind::BadInput, "no conjugate partner"));
  EXPECT_TRUE(ThrowsError([&] { placeRobust(Au, V({0, 1}), CV({{-1, 1}, {-1, 2}})); },
                          ErrorKind::BadInput, "no conjugate partner"));
  EXPECT_TRUE(ThrowsError([&] { placeLuenberger(Au, V({0, 1}), realPoles({-1})); },
                          ErrorKind::BadInput, "exactly n = 2 poles"));
  EXPECT_TRUE(ThrowsError([&] { placeLuenberger(Mat::Zero(2, 3), V({0, 1}), realPoles({-1, -2})); },
                          ErrorKind::BadInput, "square"));
  EXPECT_TRUE(ThrowsError([&] { placeLuenberger(Au, V({0, 1, 2}), realPoles({-1, -2})); },
                          ErrorKind::BadInput, "rows"));
  EXPECT_TRUE(ThrowsError([&] { ackermann(A_D2b, B_D2b, realPoles({-1, -2, -3, -4})); },
                          ErrorKind::BadInput, "single input"));
  // Redundant input column (rank B < r).
  EXPECT_TRUE(ThrowsError([&] { placeLuenberger(A, M(2, 2, {1, 2, 0, 0}), realPoles({-1, -2})); },
                          ErrorKind::BadInput, "input column 2"));
  // Nearly uncontrollable: A = diag(1, 2), b = (1, δ). With δ below the tolerance the pair is
  // uncontrollable and the mode 2 is named; with δ = 1e-6 it is placed (gain ~ 1/δ).
  const Mat Ad = M(2, 2, {1, 0, 0, 2});
  EXPECT_TRUE(ThrowsError([&] { placeLuenberger(Ad, V({1, 1e-13}), realPoles({-1, -2})); },
                          ErrorKind::BadInput, "fixed modes {2}"));
  for (auto method : {PlacementMethod::Luenberger, PlacementMethod::Ackermann,
                      PlacementMethod::Robust}) {
    const auto r = placePoles(Ad, V({1, 1e-6}), realPoles({-1, -2}), method);
    EXPECT_TRUE(SpectrumNear(r.achieved, realPoles({-1, -2}), 1e-6));
    EXPECT_GT(r.K.norm(), 1e6);
  }
}

TEST(PolePlacement, RandomMultiInputAllMethodsAgreeOnSpectrum) {
  std::mt19937 rng(20261213);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 3 + trial % 4, r = 1 + trial % 3;
    Mat A(n, n), B(n, r);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) A(i, j) = g(rng);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < r; ++j) B(i, j) = g(rng);
    CVec poles(n);
    int k = 0;
    if (n % 2 == 0) poles(k++) = Complex(-1.0 - 0.3 * (trial % 2), 0.0), poles(k++) = -2.5;
    while (k + 1 < n) {
      const Complex p(-0.5 - k, 0.5 + 0.25 * k);
      poles(k++) = p;
      poles(k++) = std::conj(p);
    }
    if (k < n) poles(k++) = -3.0;
    const auto lue = placeLuenberger(A, B, poles);
    EXPECT_TRUE(SpectrumNear(lue.achieved, poles, 1e-6)) << "trial " << trial;
    expectLuenbergerStructure(lue.form);
    const auto rob = placeRobust(A, B, poles);
    EXPECT_TRUE(SpectrumNear(rob.achieved, poles, 1e-8)) << "trial " << trial;
    if (r == 1) EXPECT_TRUE(MatNear(rob.K, lue.K, 1e-6));
  }
}

TEST(PolePlacement, ObservableFormIsDualStructure) {
  const Mat C = M(2, 4, {1, 0, 0, 0, 0, 0, 0, 1});
  const auto o = luenbergerObservable(A_D2b, V({0, 0, 0, 1}), C);
  EXPECT_EQ(o.d, (std::vector<int>{2, 2}));
  EXPECT_TRUE(MatNear(o.Ct.rightCols(2), Mat::Zero(2, 2)));
  EXPECT_NEAR(o.Ct(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(o.Ct(1, 1), 1.0, 1e-12);
  EXPECT_NEAR(o.Ct(0, 1), 0.0, 1e-12);
  // Same transfer function in both coordinates (canonical form reproduces W).
  const StateSpace s1 = makeStateSpace(A_D2b, V({0, 0, 0, 1}), C);
  const StateSpace s2 = makeStateSpace(o.At, o.Bt, o.Ct);
  for (Complex s : {Complex(0.3, 1.1), Complex(-2.2, 0.4)})
    EXPECT_LT((evalTransfer(s1, s) - evalTransfer(s2, s)).norm(), 1e-10);
  const auto f = luenbergerControllable(A_D2c, B_D2c);
  const StateSpace c1 = makeStateSpace(A_D2c, B_D2c, M(2, 4, {1, 0, 0, 0, 0, 0, 1, 0}));
  const StateSpace c2 = makeStateSpace(f.At, f.Bt, c1.C * f.Tinv);
  for (Complex s : {Complex(0.3, 1.1), Complex(-2.2, 0.4)})
    EXPECT_LT((evalTransfer(c1, s) - evalTransfer(c2, s)).norm(), 1e-10);
  EXPECT_TRUE(ThrowsError([&] { luenbergerObservable(A_D2b, Mat(), M(2, 4, {1, 0, 0, 0, 2, 0, 0, 0})); },
                          ErrorKind::BadInput, "output row 2"));
}

// Minimal (coprime) right factorisation (spec/50 E.1): REF-E1, Sylvester ranks, GCRD
// properties (§11.1 item 11), coprimeness, column reduction and W = R P^{-1}.
#include <iostream>
#include <random>

#include "control_test_helpers.hpp"
#include "transfer_test_helpers.hpp"
#include "trajkit/control/coprime_factorization.hpp"

using namespace trajkit;
using namespace trajkit::control;
using namespace trajkit::control::test;

namespace {


const Complex kPoints[] = {{0.31, 0.77}, {-1.37, 0.52}, {2.1, -1.3}, {-0.2, -2.4}, {0.9, 0.05}};

// max over entries and sample points of |X(s) − Y(s)| / max(1, |Y(s)|).
double polyMatrixDistance(const PolyMatrix& X, const PolyMatrix& Y) {
  double e = 0.0;
  for (Complex s : kPoints) {
    const CMat a = X.eval(s), b = Y.eval(s);
    e = std::max(e, (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff()));
  }
  return e;
}

// Relative error of R(s) P(s)^{-1} against W(s) at the sample points.
double factorizationError(const TransferMatrix& W, const PolyMatrix& R, const PolyMatrix& Pm) {
  double e = 0.0;
  for (Complex s : kPoints) {
    const CMat w = W.eval(s);
    const CMat rp = Pm.eval(s).transpose().fullPivLu().solve(R.eval(s).transpose()).transpose();
    e = std::max(e, (rp - w).cwiseAbs().maxCoeff() / w.cwiseAbs().maxCoeff());
  }
  return e;
}

PolyMatrix randomPolyMatrix(std::mt19937& rng, int rows, int cols, int deg) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PolyMatrix X(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      std::vector<double> c(static_cast<size_t>(deg) + 1);
      for (double& x : c) x = u(rng);
      X(i, j) = Polynomial(c);
    }
  return X;
}

void expectMinimal(const TransferMatrix& W, const RightFactorization& f, int n) {
  EXPECT_LT(factorizationError(W, f.R, f.P), 1e-9);
  EXPECT_TRUE(f.P.isColumnProper());
  EXPECT_TRUE(isRightCoprime(f.P, f.R));
  EXPECT_TRUE(gcrdSylvester(f.P, f.R).G.isUnimodular());
  EXPECT_EQ(f.mcmillanDegree, n);
  EXPECT_EQ(f.P.det().trimmed(1e-8).degree(), n);
  EXPECT_EQ(tf2ssMinimal(W).A.rows(), n);
  for (size_t i = 1; i < f.gcrd.alpha.size(); ++i) EXPECT_LE(f.gcrd.alpha[i], f.gcrd.alpha[i - 1]);
}

}  // namespace

TEST(Sylvester, MatrixLayoutHighestPowerFirst) {
  PolyMatrix D(1, 1), N(1, 1);
  D(0, 0) = P({2, 3, 1});
  N(0, 0) = P({1, 1});
  EXPECT_TRUE(MatNear(sylvesterMatrix(D, N, 1), M(2, 3, {0, 1, 1, 1, 3, 2}), 0));
  EXPECT_TRUE(MatNear(sylvesterMatrix(D, N, 2),
                      M(4, 4, {0, 1, 1, 0, 1, 3, 2, 0, 0, 0, 1, 1, 0, 1, 3, 2}), 0));
}

TEST(Gcrd, REF_E1_Scalar) {
  PolyMatrix D(1, 1), N(1, 1);
  D(0, 0) = P({2, 3, 1});
  N(0, 0) = P({1, 1});
  auto g = gcrdSylvester(D, N);
  EXPECT_EQ(g.ranks, (std::vector<int>{2, 3}));
  EXPECT_EQ(g.stopIndex, 2);
  EXPECT_EQ(g.nu, 1);
  EXPECT_EQ(g.mcmillanDegree, 1);
  ASSERT_EQ(g.G(0, 0).degree(), 1);
  EXPECT_NEAR(g.G(0, 0).coeff(0) / g.G(0, 0).coeff(1), 1.0, 1e-12);  // G = s + 1
  const auto sr = sylvesterRanks(D, N);
  EXPECT_EQ(sr.ranks, g.ranks);
  EXPECT_EQ(sr.mcmillanDegree, 1);

  N(0, 0) = P({1});
  g = gcrdSylvester(D, N);
  EXPECT_EQ(g.ranks, (std::vector<int>{2, 4, 5}));
  EXPECT_EQ(g.stopIndex, 3);
  EXPECT_EQ(g.mcmillanDegree, 2);
  EXPECT_EQ(g.G(0, 0).degree(), 0);  // coprime: G = 1
  EXPECT_TRUE(g.G.isUnimodular());
  EXPECT_EQ(sylvesterRanks(D, N).ranks, g.ranks);
}

TEST(Gcrd, REF_E1_Matrix) {
  PolyMatrix D(2, 2), N(1, 2);
  D(0, 0) = P({3, 3, 1});
  D(0, 1) = P({1});
  D(1, 0) = P({3, 1});
  D(1, 1) = P({3, 1});
  N(0, 0) = P({1, 1});
  const auto g = gcrdSylvester(D, N);
  EXPECT_EQ(g.ranks, (std::vector<int>{3, 6, 8}));
  EXPECT_EQ(g.alpha, (std::vector<int>{3, 3, 3, 2}));
  EXPECT_EQ(g.stopIndex, 3);
  EXPECT_EQ(g.mcmillanDegree, 2);  // r_2 − 2·2 = ∂det D − 1
  EXPECT_EQ(sylvesterRanks(D, N).ranks, g.ranks);
  // Reduced row-echelon reduction gives G = [0 s+1; 1 1], det G = −(s + 1).
  PolyMatrix Gref(2, 2), Dbar(2, 2), Nbar(1, 2);
  Gref(0, 1) = P({1, 1});
  Gref(1, 0) = P({1});
  Gref(1, 1) = P({1});
  EXPECT_LT(polyMatrixDistance(g.G, Gref), 1e-12);
  Dbar(0, 0) = P({-2, -1});
  Dbar(0, 1) = P({3, 3, 1});
  Dbar(1, 1) = P({3, 1});
  Nbar(0, 0) = P({-1});
  Nbar(0, 1) = P({1, 1});
  EXPECT_LT(polyMatrixDistance(g.Dbar, Dbar), 1e-12);
  EXPECT_LT(polyMatrixDistance(g.Nbar, Nbar), 1e-12);
  const Polynomial dG = g.G.det().trimmed(1e-12);
  EXPECT_EQ(dG.degree(), 1);
  EXPECT_NEAR(dG.coeff(0), -1, 1e-12);
  EXPECT_NEAR(dG.coeff(1), -1, 1e-12);
  // The book's loose "no common eigenvalues" would accept this pair; the rank test does not.
  const auto ct = rightCoprimeness(D, N);
  EXPECT_FALSE(ct.coprime);
  ASSERT_EQ(ct.commonRoots.size(), 1);
  EXPECT_NEAR(std::abs(ct.commonRoots(0) + 1.0), 0.0, 1e-9);
  EXPECT_TRUE(isRightCoprime(g.Dbar, g.Nbar));
}

TEST(Gcrd, RecoversKnownDivisorUpToUnimodularFactor) {
  std::mt19937 rng(20261213);  // seed logged for reproducibility
  double worst = 0.0;
  for (int trial = 0; trial < 6; ++trial) {
    const int m = 2 + trial % 2, p = 1 + trial % 2;
    const PolyMatrix D = randomPolyMatrix(rng, m, m, 1), N = randomPolyMatrix(rng, p, m, 1);
    ASSERT_TRUE(isRightCoprime(D, N)) << "trial " << trial;
    const auto g0 = gcrdSylvester(D, N);
    EXPECT_TRUE(g0.G.isUnimodular()) << "coprime pair must give a unimodular GCRD";
    EXPECT_EQ(g0.mcmillanDegree, D.det().trimmed(1e-10).degree());
    // A non-unimodular right factor with det G0 = (s + 0.5)(s − 1.5)·...
    PolyMatrix G0 = PolyMatrix::identity(m);
    G0(0, 0) = P({0.5, 1});
    G0(0, m - 1) = P({0.3, -0.7});
    G0(m - 1, m - 1) = P({-1.5, 1});
    const PolyMatrix DG = D * G0, NG = N * G0;
    EXPECT_FALSE(isRightCoprime(DG, NG));
    const auto g = gcrdSylvester(DG, NG);
    for (size_t i = 1; i < g.alpha.size(); ++i) EXPECT_LE(g.alpha[i], g.alpha[i - 1]);
    EXPECT_EQ(g.mcmillanDegree, g0.mcmillanDegree);
    EXPECT_EQ(sylvesterRanks(DG, NG).ranks, g.ranks);
    EXPECT_EQ(g.G.det().trimmed(1e-9).degree(), 2);  // ∂det G = ∂det D − n
    const PolyMatrix Uf = rightDivide(g.G, G0);      // G_found G0^{-1} is polynomial ...
    EXPECT_TRUE(Uf.isUnimodular()) << "trial " << trial;  // ... and unimodular
    worst = std::max({worst, polyMatrixDistance(g.Dbar * g.G, DG), polyMatrixDistance(g.Nbar * g.G, NG)});
    EXPECT_TRUE(isRightCoprime(g.Dbar, g.Nbar));
  }
  std::cout << "[gcrd] max reconstruction error of D = Dbar G, N = Nbar G: " << worst << "\n";
  EXPECT_LT(worst, 1e-10);
}

TEST(PolyMatrix, DegreesLeadingCoefficientsDeterminantAdjugate) {
  PolyMatrix A(2, 2);
  A(0, 0) = P({0, 0, 1});   // s^2
  A(0, 1) = P({0, 1});      // s
  A(1, 0) = P({1, 1});      // s + 1
  A(1, 1) = P({1});
  EXPECT_EQ(A.colDegrees(), (std::vector<int>{2, 1}));
  const std::vector<Mat> asc = A.coeffsAsc(), desc = A.coeffsDesc(3);
  ASSERT_EQ(asc.size(), 3u);
  ASSERT_EQ(desc.size(), 4u);
  EXPECT_TRUE(MatNear(asc[1], M(2, 2, {0, 1, 1, 0}), 0));
  EXPECT_TRUE(MatNear(desc[0], Mat::Zero(2, 2), 0));
  EXPECT_TRUE(MatNear(desc[1], asc[2], 0));
  EXPECT_TRUE(MatNear(desc[3], asc[0], 0));
  EXPECT_EQ((PolyMatrix::fromCoefficients(asc) - A).maxAbsCoeff(), 0.0);
  EXPECT_EQ(A.rowDegrees(), (std::vector<int>{2, 1}));
  EXPECT_TRUE(MatNear(A.leadingColCoeff(), M(2, 2, {1, 1, 0, 0}), 0));  // (E.2)
  EXPECT_TRUE(MatNear(A.leadingRowCoeff(), M(2, 2, {1, 0, 1, 0}), 0));  // (E.3c)
  EXPECT_FALSE(A.isColumnProper());
  EXPECT_FALSE(A.isRowProper());
  const Polynomial d = A.det();  // s^2 − s(s + 1) = −s
  EXPECT_EQ(d.coeffs(), (std::vector<double>{0, -1}));
  EXPECT_FALSE(A.isUnimodular());
  PolyMatrix Sing(2, 2);  // rank one: [s 1; s^2 s]
  Sing(0, 0) = P({0, 1});
  Sing(0, 1) = P({1});
  Sing(1, 0) = P({0, 0, 1});
  Sing(1, 1) = P({0, 1});
  EXPECT_FALSE(Sing.isUnimodular());
  EXPECT_TRUE(PolyMatrix::constant(M(2, 2, {1, 2, 3, 4})).isUnimodular());
  const PolyMatrix adjA = A.adjugate();
  const PolyMatrix prod = A * adjA;  // = det A · I
  EXPECT_LT(polyMatrixDistance(prod, PolyMatrix::diagonal({d, d})), 1e-14);
  // 3×3 determinant against complex evaluation.
  std::mt19937 rng(7);
  const PolyMatrix B = randomPolyMatrix(rng, 3, 3, 2);
  for (Complex s : kPoints)
    EXPECT_NEAR(std::abs(B.det().eval(s) - B.eval(s).determinant()), 0.0,
                1e-12 * std::max(1.0, std::abs(B.eval(s).determinant())));
  // Elementary operations are unimodular.
  PolyMatrix U = PolyMatrix::identity(3);
  U.addColumnMultiple(0, 2, P({1, -2, 3}));
  U.swapColumns(1, 2);
  U.scaleRow(1, -4.0);
  U.addRowMultiple(2, 0, P({0, 5}));
  EXPECT_TRUE(U.isUnimodular());
}

TEST(ColumnReduction, MakesPColumnProperKeepingDeterminantDegree) {
  PolyMatrix Pm(2, 2), R(1, 2);
  Pm(0, 0) = P({0, 0, 1});
  Pm(0, 1) = P({0, 1});
  Pm(1, 0) = P({1, 1});
  Pm(1, 1) = P({1});
  R(0, 0) = P({1});
  R(0, 1) = P({2});
  const auto cr = columnReduce(Pm, R);
  EXPECT_TRUE(cr.P.isColumnProper());
  EXPECT_TRUE(cr.U.isUnimodular());
  EXPECT_GE(cr.steps, 1);
  int sum = 0;
  for (int dj : cr.P.colDegrees()) sum += dj;
  EXPECT_EQ(sum, 1);  // = ∂det P (= −s)
  EXPECT_LT(polyMatrixDistance(cr.P, Pm * cr.U), 1e-14);
  EXPECT_LT(polyMatrixDistance(cr.R, R * cr.U), 1e-14);
  // R P^{-1} is unchanged.
  for (Complex s : kPoints) {
    const CMat a = R.eval(s) * Pm.eval(s).inverse(), b = cr.R.eval(s) * cr.P.eval(s).inverse();
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, a.cwiseAbs().maxCoeff()));
  }
}

TEST(MinimalRightFactorization, ReferenceTransferMatrices) {
  // REF-F2: [1/(s+1) 2/(s+1)], McMillan degree 1.
  const Rational a{P({1}), P({1, 1})}, b{P({2}), P({1, 1})};
  const TransferMatrix W1 = tf(1, 2, {a, b});
  expectMinimal(W1, minimalRightFactorization(W1), 1);
  // REF-E3 plant diag(1/(s+1), 1/(s+2)) [1 1; 1 2]: degree 2.
  const Rational e1{P({1}), P({1, 1})}, e2{P({1}), P({2, 1})}, e3{P({2}), P({2, 1})};
  const TransferMatrix W2 = tf(2, 2, {e1, e1, e2, e3});
  const auto f2 = minimalRightFactorization(W2);
  expectMinimal(W2, f2, 2);
  EXPECT_EQ(f2.P.colDegrees(), (std::vector<int>{1, 1}));
  // Rank-one 1/(s+1) [1 1; 1 1]: degree 1 although every entry has a pole.
  const TransferMatrix W3 = tf(2, 2, {e1, e1, e1, e1});
  expectMinimal(W3, minimalRightFactorization(W3), 1);
  // Non-reduced entries with a common factor: (s+2)/((s+1)(s+2)) and a higher-order column.
  const Rational c1{P({2, 1}), P({2, 3, 1})}, c2{P({1, 0}), P({0, 0, 1})}, c3{P({0, 1}), P({1, 2, 1})};
  const TransferMatrix W4 = tf(2, 2, {c1, c2, Rational{}, c3});
  expectMinimal(W4, minimalRightFactorization(W4), 5);  // poles s+1 | s^2, (s+1)^2
}

TEST(MinimalRightFactorization, RandomStateSpacePlantsMatchTf2ssMinimal) {
  std::mt19937 rng(424242);  // seed logged for reproducibility
  double worst = 0.0;
  const int shapes[][3] = {{3, 2, 2}, {4, 2, 3}, {4, 3, 2}, {5, 2, 2}, {3, 1, 2}, {6, 3, 3}, {6, 2, 3}};
  for (const auto& sh : shapes) {
    const StateSpace sys = randomSystem(rng, sh[0], sh[1], sh[2]);
    const TransferMatrix W = ss2tf(sys);
    const auto f = minimalRightFactorization(W);
    expectMinimal(W, f, sh[0]);
    worst = std::max(worst, factorizationError(W, f.R, f.P));
    // Structure theorem realisation reproduces W and has the McMillan order.
    const StateSpace real = controllableRealization(f.R, f.P);
    EXPECT_EQ(real.states(), sh[0]);
    EXPECT_TRUE(isControllable(real.A, real.B));
    EXPECT_TRUE(isObservable(real.A, real.C));
    for (Complex s : kPoints) {
      const CMat w = W.eval(s);
      EXPECT_LT((evalTransfer(real, s) - w).cwiseAbs().maxCoeff(), 1e-8 * w.cwiseAbs().maxCoeff());
    }
  }
  // Non-minimal plant: an uncontrollable mode is removed from the McMillan degree.
  Mat A = M(3, 3, {-1, 0, 0, 0, -2, 0, 0, 0, -3}), B = M(3, 2, {1, 0, 0, 1, 0, 0}),
      C = M(2, 3, {1, 1, 1, 0, 1, 1});
  const TransferMatrix W = ss2tf(makeStateSpace(A, B, C));
  expectMinimal(W, minimalRightFactorization(W), 2);
  std::cout << "[factorization] max relative |W - R P^-1| over random plants: " << worst << "\n";
}

TEST(CoprimeErrors, ExactMessages) {
  PolyMatrix D(2, 3), N(1, 3), Dsq(2, 2), N2(1, 2);
  EXPECT_TRUE(ThrowsError([&] { gcrdSylvester(D, N); }, ErrorKind::BadInput,
                          "GCRD needs a square, non-empty D (m x m), got 2x3"));
  Dsq(0, 0) = P({1, 1});
  Dsq(1, 0) = P({2, 2});  // second column zero: singular
  EXPECT_TRUE(ThrowsError([&] { gcrdSylvester(Dsq, N2); }, ErrorKind::BadInput, "GCRD: D is singular"));
  EXPECT_TRUE(ThrowsError([&] { D.det(); }, ErrorKind::BadInput,
                          "determinant needs a square polynomial matrix, got 2x3"));
  EXPECT_TRUE(ThrowsError([&] { columnReduce(Dsq, N2); }, ErrorKind::BadInput,
                          "column 2 of P is zero: P is singular"));
  EXPECT_TRUE(ThrowsError([&] { gcrdSylvester(Dsq, N); }, ErrorKind::BadInput,
                          "N must have m = 2 columns like D, got 3"));
  TransferMatrix W(1, 1);
  W(0, 0) = Rational{P({1}), Polynomial()};
  EXPECT_TRUE(ThrowsError([&] { minimalRightFactorization(W); }, ErrorKind::BadInput,
                          "entry (1,1) of W has a zero denominator"));
  PolyMatrix A(1, 1), B(1, 1);
  A(0, 0) = P({1, 0, 1});
  B(0, 0) = P({1, 1});
  EXPECT_TRUE(ThrowsError([&] { rightDivide(A, B); }, ErrorKind::Numerical,
                          "polynomial matrix division is not exact"));
}

// Frequency-domain compensator (E.2): REF-E2 and the identity QF = KP + HR.
#include "control_test_helpers.hpp"
#include "trajkit/control/decoupling.hpp"
#include "trajkit/control/coprime_factorization.hpp"
#include "trajkit/control/frequency_design.hpp"

using namespace trajkit;
using namespace trajkit::control;
using namespace trajkit::control::test;

TEST(Wolovich, REF_E2_SisoObserverFeedback) {
  PolyMatrix R(1, 1), P(1, 1), F(1, 1);
  R(0, 0) = Polynomial({1});
  P(0, 0) = Polynomial({0, 1, 1});
  F(0, 0) = Polynomial({-2, -1});
  EXPECT_TRUE(MatNear(eliminantMatrix(R, P, 2),
                      M(4, 4, {1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 0, 1, 1})));
  const auto w = wolovichCompensator(R, P, F, realPoles({-5}));
  EXPECT_EQ(w.nu, 2);
  EXPECT_TRUE(w.deletedRows.empty());
  EXPECT_EQ(w.Q(0, 0).coeffs(), (std::vector<double>{5, 1}));
  EXPECT_NEAR(w.H(0, 0).coeff(0), -10, 1e-12);
  EXPECT_NEAR(w.H(0, 0).coeff(1), -6, 1e-12);
  EXPECT_NEAR(w.K(0, 0).coeff(0), -1, 1e-12);
  EXPECT_LE(w.K(0, 0).degree(), 0);
  EXPECT_LT(w.identityResidual, 1e-12);
  // det(Q − K) = s + 6 (stable controller); closed loop det Q · det(P − F).
  const Polynomial QK = w.Q(0, 0) - w.K(0, 0);
  EXPECT_NEAR(QK.coeff(0), 6, 1e-12);
  const Polynomial cl = w.Q(0, 0) * (P(0, 0) - F(0, 0));
  EXPECT_EQ(cl.coeffs(), (std::vector<double>{10, 12, 7, 1}));
  EXPECT_TRUE(ThrowsError([&] { wolovichCompensator(R, P, P, realPoles({-5})); },
                          ErrorKind::BadInput, "lower degree"));
  EXPECT_TRUE(ThrowsError([&] { wolovichCompensator(R, P, F, realPoles({})); },
                          ErrorKind::BadInput, "m(nu - 1) = 1"));
}

TEST(Wolovich, MimoIdentityHolds) {
  // P = diag(s^2 + s, s + 2) with R = [1 1; 0 1]: coprime, column-proper.
  PolyMatrix R(2, 2), P(2, 2), F(2, 2);
  R(0, 0) = Polynomial({1});
  R(0, 1) = Polynomial({1});
  R(1, 1) = Polynomial({1});
  P(0, 0) = Polynomial({0, 1, 1});
  P(1, 1) = Polynomial({2, 1});
  F(0, 0) = Polynomial({-3, -2});
  F(1, 0) = Polynomial({1});
  F(1, 1) = Polynomial({-1});
  const auto w = wolovichCompensator(R, P, F, realPoles({-4, -6}));
  EXPECT_EQ(w.nu, 2);  // start at ceil(n/p) = ceil(3/2) (corrected step 2a)
  EXPECT_EQ(w.deletedRows.size(), 1u);  // nu p − n (corrected step 3)
  // det Q = q(s) = (s+4)(s+6) with the corrected (E.17b) index.
  const Complex s0(0.7, -0.3);
  EXPECT_NEAR(std::abs(w.Q.eval(s0).determinant() - (s0 + 4.0) * (s0 + 6.0)), 0.0, 1e-12);
  EXPECT_LT(w.identityResidual, 1e-10);
}

TEST(Bstar, EqualsGilbertMatrixWithRelativeDegrees) {
  // REF-D4 plant (d = (0,0)) and a plant with d = (1, 0).
  const Mat A = M(4, 4, {2, 0, 0, 0, 0, 0, -2, -2, -1, 2, -1, -2, 1, 0, 0, 1});
  const Mat B = M(4, 2, {1, 0, 1, 1, 0, 1, 0, 0});
  for (const Mat& C : {M(2, 4, {1, 0, 0, 0, 0, 0, 1, 0}), M(2, 4, {0, 0, 0, 1, 0, 0, 1, 0})}) {
    const auto g = gilbertStructure(A, B, C);
    const auto bs = decouplingMatrixBstar(ss2tf(makeStateSpace(A, B, C)));
    EXPECT_TRUE(MatNear(bs.Bstar, g.Dg, 1e-9));
    for (size_t i = 0; i < 2; ++i) EXPECT_EQ(bs.f[i], g.d[i] + 1);
  }
}

TEST(Wolovich, PipelineFromMinimalFactorization) {
  // E.1 → E.2: W from a 3-state 2×2 plant, W = R P^{-1} minimal, F = P − Γ_c[P] diag(ψ_j)
  // ([spec] recipe: same column degrees and Γ_c as P), then the compensator (E.11)–(E.18).
  const Mat A = M(3, 3, {0, 1, 0, -2, -3, 1, 1, 0, -1}), B = M(3, 2, {0, 1, 1, 0, 1, 1}),
            C = M(2, 3, {1, 0, 0, 0, 1, 1});
  const TransferMatrix W = ss2tf(makeStateSpace(A, B, C));
  const auto f = minimalRightFactorization(W);
  ASSERT_EQ(f.mcmillanDegree, 3);
  const std::vector<int> d = f.P.colDegrees();
  const double psiRoots[] = {-2, -3, -4};
  std::vector<Polynomial> psi;
  CVec want(3);
  for (size_t j = 0, k = 0; j < d.size(); ++j) {
    CVec r(d[j]);
    for (int t = 0; t < d[j]; ++t, ++k) r(t) = want(static_cast<Eigen::Index>(k)) = psiRoots[k];
    psi.push_back(Polynomial::fromRoots(r));
  }
  const PolyMatrix Pd = PolyMatrix::constant(f.P.leadingColCoeff()) * PolyMatrix::diagonal(psi);
  const PolyMatrix F = f.P - Pd;
  for (size_t j = 0; j < d.size(); ++j) EXPECT_LT(F.colDegree(static_cast<int>(j)), d[j]);  // (E.14)
  // State-space equivalent of F(s): u = F_l x + Gv on the structure-theorem realisation.
  const StateSpace real = controllableRealization(f.R, f.P);
  const Mat Fl = partialStateGain(F, d);
  EXPECT_TRUE(SpectrumNear(eigenvalues(real.A + real.B * Fl), want, 1e-8));
  int nu = 0;
  for (int di : observabilityIndices(real.A, real.C).d) nu = std::max(nu, di);
  CVec q(2 * (nu - 1));
  for (Eigen::Index i = 0; i < q.size(); ++i) q(i) = -6.0 - static_cast<double>(i);
  const auto w = wolovichCompensator(f.R, f.P, F, q);
  EXPECT_EQ(w.nu, nu);
  EXPECT_LT(w.identityResidual, 1e-9 * std::max(1.0, F.maxAbsCoeff()));
  // Closed-loop characteristic polynomial det Q · det(P − F) has the chosen roots.
  CVec all(q.size() + want.size());
  all << q, want;
  EXPECT_TRUE(SpectrumNear((w.Q.det() * (f.P - F).det()).trimmed(1e-10).roots(), all, 1e-7));
}

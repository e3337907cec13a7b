// Frequency-domain compensator (E.2): REF-E2 and the identity QF = KP + HR.
#include "control_test_helpers.hpp"
#include "trajkit/control/decoupling.hpp"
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

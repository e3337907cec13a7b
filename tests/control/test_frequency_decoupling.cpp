// Decoupling in the frequency domain (spec/50 E.3): REF-E3, the REF-D4 cross-check with
// Gilbert's method (D.4), the series compensator (E.21)–(E.23), non-square plants and errors.
#include <iostream>
#include <random>

#include "control_test_helpers.hpp"
#include "transfer_test_helpers.hpp"
#include "trajkit/control/decoupling.hpp"
#include "trajkit/control/frequency_decoupling.hpp"

using namespace trajkit;
using namespace trajkit::control;
using namespace trajkit::control::test;

namespace {

Polynomial roots(std::initializer_list<double> r) { return Polynomial::fromRoots(realPoles(r)); }

const Complex kPoints[] = {{0.43, 0.91}, {-1.21, 0.38}, {1.7, -1.1}, {-0.33, -2.2}, {2.6, 0.4}};

// diag(num_i(s)/den_i(s))
CMat diagAt(const PolyMatrix& numDiag, const std::vector<Polynomial>& den, Complex s) {
  const int p = static_cast<int>(den.size());
  CMat D = CMat::Zero(p, p);
  for (int i = 0; i < p; ++i) D(i, i) = numDiag(i, i).eval(s) / den[static_cast<size_t>(i)].eval(s);
  return D;
}

double relErr(const CMat& X, const CMat& Ref) {
  return (X - Ref).cwiseAbs().maxCoeff() / Ref.cwiseAbs().maxCoeff();
}

CMat closedLoopSS(const Mat& A, const Mat& B, const Mat& C, const Mat& Kbook, const Mat& L, Complex s) {
  const int n = static_cast<int>(A.rows());
  const CMat M = s * CMat::Identity(n, n) - (A + B * Kbook).cast<Complex>();
  return C.cast<Complex>() * M.fullPivLu().solve((B * L).cast<Complex>());
}

// R̃(s)(P̃(s) − F̃(s))^{-1} G at s (E.32), evaluated independently of the library check.
CMat closedLoopFD(const RightFactorization& f, const StateFeedbackDecouplingFD& d, Complex s) {
  return f.R.eval(s) * (f.P - d.Ft).eval(s).fullPivLu().solve(d.G.cast<Complex>());
}

const Mat kMref = M(2, 2, {1, 1, 1, 2});
const Mat kAd4 = M(4, 4, {2, 0, 0, 0, 0, 0, -2, -2, -1, 2, -1, -2, 1, 0, 0, 1});
const Mat kBd4 = M(4, 2, {1, 0, 1, 1, 0, 1, 0, 0});
const Mat kCd4 = M(2, 4, {1, 0, 0, 0, 0, 0, 1, 0});

TransferMatrix refE3Plant() {
  const Rational e1{P({1}), P({1, 1})}, e2{P({1}), P({2, 1})}, e3{P({2}), P({2, 1})};
  return tf(2, 2, {e1, e1, e2, e3});
}

}  // namespace

TEST(FrequencyDecoupling, REF_E3_StateFeedbackMatchesGilbert) {
  PolyMatrix R = PolyMatrix::identity(2), Pm(2, 2);
  Pm(0, 0) = P({2, 2});
  Pm(0, 1) = P({-2, -1});
  Pm(1, 0) = P({-1, -1});
  Pm(1, 1) = P({2, 1});
  EXPECT_TRUE(MatNear(Pm.leadingColCoeff(), kMref.inverse(), 1e-15));
  const std::vector<Polynomial> Pd{P({3, 1}), P({4, 1})};
  const auto d = stateFeedbackDecoupleFD(R, Pm, Pd);
  EXPECT_EQ(d.f, (std::vector<int>{1, 1}));
  EXPECT_TRUE(MatNear(d.Bstar, kMref, 1e-14));
  EXPECT_TRUE(MatNear(d.G, M(2, 2, {2, -1, -1, 1}), 1e-14));
  EXPECT_LE(d.Ft.degree(), 0);  // (E.14): constant F̃
  EXPECT_TRUE(MatNear(d.Ft.coefficient(0), M(2, 2, {-4, 2, 2, -2}), 1e-14));
  EXPECT_EQ(d.Rdiag.degree(), 0);
  EXPECT_EQ(d.decouplingZeros.size(), 0);
  EXPECT_TRUE(SpectrumNear(d.closedLoopPoles, realPoles({-3, -4})));
  EXPECT_LT(d.closedLoopResidual, 1e-14);
  // The partial-state realisation is the REF-E3 time-domain model, and Gilbert gives K = F̃, L = G.
  const StateSpace real = controllableRealization(R, Pm);
  EXPECT_TRUE(MatNear(real.A, M(2, 2, {-1, 0, 0, -2}), 1e-14));
  EXPECT_TRUE(MatNear(real.B, kMref, 1e-14));
  EXPECT_TRUE(MatNear(real.C, Mat::Identity(2, 2), 0));
  const Mat K = partialStateGain(d.Ft, Pm.colDegrees());
  const auto g = gilbertDecouple(real.A, real.B, real.C, {realPoles({-3}), realPoles({-4})}, V({1, 1}));
  EXPECT_TRUE(MatNear(g.K_book, K, 1e-12));
  EXPECT_TRUE(MatNear(g.L, d.G, 1e-12));
  // From W itself (a different, equally minimal factorisation): same G and closed loop.
  const auto w = decoupleByStateFeedbackFD(refE3Plant(), Pd);
  EXPECT_TRUE(MatNear(w.Gtilde, Mat::Identity(2, 2), 0));
  EXPECT_TRUE(MatNear(w.design.G, M(2, 2, {2, -1, -1, 1}), 1e-12));
  for (Complex s : kPoints) {
    CMat ref = CMat::Zero(2, 2);
    ref(0, 0) = 1.0 / (s + 3.0);
    ref(1, 1) = 1.0 / (s + 4.0);
    EXPECT_LT(relErr(closedLoopFD(w.factorization, w.design, s), ref), 1e-12);
  }
}

TEST(FrequencyDecoupling, REF_D4_AgreesWithGilbert) {
  const TransferMatrix W = ss2tf(makeStateSpace(kAd4, kBd4, kCd4));
  const std::vector<Polynomial> Pd{roots({-3, -4}), roots({-5})};
  const auto fd = decoupleByStateFeedbackFD(W, Pd);
  const auto& d = fd.design;
  EXPECT_EQ(fd.factorization.mcmillanDegree, 4);
  EXPECT_EQ(d.f, (std::vector<int>{1, 1}));
  // Row 1 carries the non-minimum-phase zero: R̃_diag = diag(s − 1, 1) (= α_1, α_2 of D.4).
  ASSERT_EQ(d.Rdiag(0, 0).degree(), 1);
  EXPECT_NEAR(d.Rdiag(0, 0).coeff(0), -1.0, 1e-10);
  EXPECT_EQ(d.Rdiag(1, 1).degree(), 0);
  // The decoupling zero of det R̂ is Gilbert's fixed mode −2 (α_{m+1} = s + 2).
  ASSERT_EQ(d.decouplingZeros.size(), 1);
  EXPECT_NEAR(std::abs(d.decouplingZeros(0) + 2.0), 0.0, 1e-9);
  EXPECT_EQ(d.unstableDecouplingZeros.size(), 0);
  EXPECT_TRUE(SpectrumNear(d.closedLoopPoles, realPoles({-2, -3, -4, -5}), 1e-9));
  EXPECT_LT(d.closedLoopResidual, 1e-10);
  // Gilbert on the original model: W_cl = diag(λ) · R̃_diag P̃_d^{-1} with λ = (−12, 5).
  const auto g = gilbertDecouple(kAd4, kBd4, kCd4, {realPoles({-3, -4}), realPoles({-5})});
  EXPECT_TRUE(MatNear(g.lambda, V({-12, 5}), 1e-9));
  double worst = 0.0;
  for (Complex s : kPoints) {
    const CMat fdDiag = diagAt(d.Rdiag, Pd, s);
    const CMat gil = closedLoopSS(kAd4, kBd4, kCd4, g.K_book, g.L, s);
    worst = std::max(worst, relErr(gil, fdDiag * g.lambda.cast<Complex>().asDiagonal()));
    worst = std::max(worst, relErr(closedLoopFD(fd.factorization, d, s), fdDiag));
  }
  // Equivalent state-space check on the partial-state (Luenberger-type) realisation.
  const StateSpace real = controllableRealization(fd.factorization.R, fd.factorization.P);
  const Mat K = partialStateGain(d.Ft, fd.factorization.P.colDegrees());
  EXPECT_TRUE(SpectrumNear(eigenvalues(real.A + real.B * K), realPoles({-2, -3, -4, -5}), 1e-8));
  const auto gr = gilbertDecouple(real.A, real.B, real.C, {realPoles({-3, -4}), realPoles({-5})}, V({1, 1}));
  EXPECT_TRUE(MatNear(gr.K_book, K, 1e-8));
  EXPECT_TRUE(MatNear(gr.L, d.G, 1e-8));
  for (Complex s : kPoints)
    worst = std::max(worst, relErr(closedLoopSS(real.A, real.B, real.C, K, d.G, s), diagAt(d.Rdiag, Pd, s)));
  std::cout << "[REF-D4] max relative deviation FD vs Gilbert / diagonal target: " << worst << "\n";
  EXPECT_LT(worst, 1e-9);
}

TEST(SeriesDecoupler, REF_D4_And_REF_E3_PlantsBecomeDiagonal) {
  struct Case {
    TransferMatrix W;
    std::vector<Polynomial> Pd;
    double zero;  // expected root of det R̂ (NaN: none)
  };
  const Case cases[] = {
      {ss2tf(makeStateSpace(kAd4, kBd4, kCd4)), {roots({-3, -4}), roots({-5})}, -2.0},
      {refE3Plant(), {P({3, 1}), P({4, 1})}, std::nan("")},
  };
  for (const Case& c : cases) {
    const auto sd = seriesDecoupler(c.W, c.Pd);
    EXPECT_TRUE(sd.proper);
    EXPECT_EQ(sd.columns, (std::vector<int>{0, 1}));
    if (std::isnan(c.zero)) {
      EXPECT_EQ(sd.decouplingZeros.size(), 0);
    } else {
      ASSERT_EQ(sd.decouplingZeros.size(), 1);
      EXPECT_NEAR(std::abs(sd.decouplingZeros(0) - c.zero), 0.0, 1e-9);
    }
    EXPECT_EQ(sd.unstableZeros.size(), 0);
    for (Complex s : kPoints) {
      const CMat L = c.W.eval(s) * sd.precompensator.eval(s);  // W G̃ W_c (E.22f)
      const CMat ref = diagAt(PolyMatrix::diagonal(sd.Rd), c.Pd, s);
      EXPECT_LT(relErr(L, ref), 1e-10);
      EXPECT_LT(std::abs(L(0, 1)) + std::abs(L(1, 0)), 1e-10 * L.cwiseAbs().maxCoeff());
    }
  }
  // P_d of too low degree: W_c = W^{-1} is improper, which is reported, not hidden.
  const auto improper = seriesDecoupler(refE3Plant(), {P({1}), P({1})});
  EXPECT_FALSE(improper.proper);
  // A user R_d: W G̃ W_c = R_d P_d^{-1}.
  SeriesDecouplerOptions opt;
  opt.Rd = {P({2}), P({1, 1})};
  const std::vector<Polynomial> Pd{roots({-3, -6}), roots({-4, -7})};
  const auto sd = seriesDecoupler(refE3Plant(), Pd, opt);
  for (Complex s : kPoints)
    EXPECT_LT(relErr(refE3Plant().eval(s) * sd.precompensator.eval(s), diagAt(PolyMatrix::diagonal(opt.Rd), Pd, s)), 1e-10);
}

TEST(SeriesDecoupler, ReportsRightHalfPlaneDecouplingZero) {
  // det W ∝ (s + 5) − 2(s + 2) = 1 − s: a zero at +1 that no row factor carries (E.23).
  const Rational a{P({1}), P({1, 1})}, b{P({2}), P({5, 1})}, c{P({1}), P({2, 1})};
  const TransferMatrix W = tf(2, 2, {a, b, a, c});
  const std::vector<Polynomial> Pd{P({3, 1}), P({4, 1})};
  const auto sd = seriesDecoupler(W, Pd);
  ASSERT_EQ(sd.unstableZeros.size(), 1);
  EXPECT_NEAR(std::abs(sd.unstableZeros(0) - 1.0), 0.0, 1e-9);
  for (Complex s : kPoints) EXPECT_LT(relErr(W.eval(s) * sd.precompensator.eval(s), diagAt(PolyMatrix::diagonal(sd.Rd), Pd, s)), 1e-10);
  // State feedback: the same zero is an unobservable unstable closed-loop mode (case ii).
  const auto fd = decoupleByStateFeedbackFD(W, Pd);
  ASSERT_EQ(fd.design.unstableDecouplingZeros.size(), 1);
  EXPECT_NEAR(std::abs(fd.design.unstableDecouplingZeros(0) - 1.0), 0.0, 1e-9);
  EXPECT_TRUE(SpectrumNear(fd.design.closedLoopPoles, realPoles({1, -3, -4}), 1e-9));
}

TEST(FrequencyDecoupling, NonSquarePlantsSelectInputs) {
  std::mt19937 rng(31337);  // seed logged for reproducibility
  double worst = 0.0;
  for (int trial = 0; trial < 3; ++trial) {
    const TransferMatrix W = ss2tf(randomSystem(rng, 3 + trial, 2, 3));
    // Series compensator with automatic and with explicit columns.
    const std::vector<Polynomial> Pd{roots({-2, -3, -4}), roots({-5, -6, -7})};
    for (const std::vector<int>& cols : {std::vector<int>{}, std::vector<int>{2, 0}}) {
      SeriesDecouplerOptions so;
      so.columns = cols;
      const auto sd = seriesDecoupler(W, Pd, so);
      EXPECT_EQ(sd.precompensator.rows(), 3);
      if (!cols.empty()) {
        EXPECT_EQ(sd.columns, cols);
      }
      for (Complex s : kPoints)
        worst = std::max(worst, relErr(W.eval(s) * sd.precompensator.eval(s), diagAt(PolyMatrix::diagonal(sd.Rd), Pd, s)));
    }
    // State feedback: relative degrees f = (1, 1) for generic C B; R̃_diag = I.
    const auto fd = decoupleByStateFeedbackFD(W, {roots({-2}), roots({-3})});
    const auto& d = fd.design;
    EXPECT_EQ(fd.Gtilde.rows(), 3);
    EXPECT_EQ(d.f, (std::vector<int>{1, 1}));
    const StateSpace real = controllableRealization(fd.factorization.R, fd.factorization.P);
    const Mat K = partialStateGain(d.Ft, fd.factorization.P.colDegrees());
    for (Complex s : kPoints) {
      const CMat ref = diagAt(d.Rdiag, {roots({-2}), roots({-3})}, s);
      worst = std::max(worst, relErr(closedLoopFD(fd.factorization, d, s), ref));
      worst = std::max(worst, relErr(closedLoopSS(real.A, real.B, real.C, K, d.G, s), ref));
      // Through the plant itself: W(s) G̃ (I − F̃(s) P̃(s)^{-1})^{-1} G.
      const CMat Fx = fd.factorization.P.eval(s).transpose().fullPivLu().solve(d.Ft.eval(s).transpose()).transpose();
      const CMat loop = W.eval(s) * fd.Gtilde.cast<Complex>() *
                        (CMat::Identity(2, 2) - Fx).fullPivLu().solve(d.G.cast<Complex>());
      worst = std::max(worst, relErr(loop, ref));
    }
    EXPECT_TRUE(SpectrumNear(eigenvalues(real.A + real.B * K), d.closedLoopPoles, 1e-6));
  }
  std::cout << "[decoupling] max relative deviation from the diagonal target (non-square): " << worst << "\n";
  EXPECT_LT(worst, 1e-8);
}

TEST(FrequencyDecoupling, ErrorsWithExactMessages) {
  // B* = [1 1; 1 1] although W is nonsingular (det W has a zero at −2.5).
  const Rational a{P({1}), P({1, 1})}, b{P({1}), P({2, 1})}, c{P({1}), P({3, 1})}, e{P({1}), P({4, 1})};
  const TransferMatrix W = tf(2, 2, {a, b, c, e});
  const std::vector<Polynomial> Pd{P({3, 1}), P({4, 1})};
  EXPECT_TRUE(ThrowsError([&] { decoupleByStateFeedbackFD(W, Pd); }, ErrorKind::BadInput,
                          "rank B* = 1 < p = 2: W cannot be decoupled by state feedback (E.25)"));
  // The series compensator does not need B*.
  EXPECT_NO_THROW(seriesDecoupler(W, {roots({-3, -5}), roots({-4, -6})}));
  const TransferMatrix Wtall = tf(2, 1, {a, b});
  EXPECT_TRUE(ThrowsError([&] { decoupleByStateFeedbackFD(Wtall, Pd); }, ErrorKind::BadInput,
                          "decoupling by state feedback needs p <= m (E.3), got p = 2, m = 1"));
  EXPECT_TRUE(ThrowsError([&] { seriesDecoupler(Wtall, Pd); }, ErrorKind::BadInput,
                          "series decoupling needs p <= m (E.3), got p = 2, m = 1"));
  PolyMatrix R = PolyMatrix::identity(2), Pns(2, 3);
  EXPECT_TRUE(ThrowsError([&] { stateFeedbackDecoupleFD(R, Pns, Pd); }, ErrorKind::BadInput,
                          "P~ must be square (p x p), got 2x3"));
  // A zero column cannot be selected (E.21).
  const TransferMatrix Wz = tf(2, 3, {a, Rational{}, b, c, Rational{}, e});
  SeriesDecouplerOptions so;
  so.columns = {0, 1};
  EXPECT_TRUE(ThrowsError([&] { seriesDecoupler(Wz, Pd, so); }, ErrorKind::BadInput,
                          "column 2 of W is zero and cannot be selected (E.21)"));
  so.columns = {0, 0};
  EXPECT_TRUE(ThrowsError([&] { seriesDecoupler(Wz, Pd, so); }, ErrorKind::BadInput,
                          "the selected columns of W are dependent: W G~ is singular (E.21)"));
  // (E.27b) degree of P_d,i.
  EXPECT_TRUE(ThrowsError([&] { decoupleByStateFeedbackFD(refE3Plant(), {roots({-3, -3}), P({4, 1})}); },
                          ErrorKind::BadInput, "P_d,1 must have degree f_1 + deg R~diag_1 = 1 (E.27b), got 2"));
}

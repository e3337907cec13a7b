// Conversions F.1–F.3: ZOH of transfer functions (REF-F1), minimal realisation (REF-F2),
// Leverrier transfer matrix, round trips.
#include <random>

#include "control_test_helpers.hpp"
#include "trajkit/control/c2d.hpp"
#include "trajkit/control/transfer.hpp"

using namespace trajkit;
using namespace trajkit::control;
using namespace trajkit::control::test;

namespace {
void expectPoly(const Polynomial& p, std::vector<double> want, double tol = 1e-11) {
  ASSERT_EQ(p.degree(), static_cast<int>(want.size()) - 1);
  for (size_t k = 0; k < want.size(); ++k)
    EXPECT_NEAR(p.coeff(static_cast<int>(k)), want[k], tol * std::max(1.0, std::abs(want[k])));
}
// Controllable companion realisation of a strictly proper SISO num/den (test oracle).
StateSpace companionRealisation(const Polynomial& num, const Polynomial& den) {
  const Polynomial d = den.monic();
  const Polynomial nn = num * (1.0 / den.leading());
  const int n = d.degree();
  Mat A = companion(d), b = Mat::Zero(n, 1), c(1, n);
  b(n - 1, 0) = 1.0;
  for (int k = 0; k < n; ++k) c(0, k) = nn.coeff(k);
  return makeStateSpace(A, b, c);
}
}  // namespace

TEST(Zoh, EulerianNumbers) {
  EXPECT_EQ(eulerianRow(3), (std::vector<double>{1, 4, 1}));
  EXPECT_EQ(eulerianRow(4), (std::vector<double>{1, 11, 11, 1}));
  EXPECT_EQ(eulerianRow(5), (std::vector<double>{1, 26, 66, 26, 1}));
}

TEST(Zoh, REF_F1_Table) {
  auto r1 = zohSISO(Polynomial({1}), Polynomial({1, 1}), 0.1);
  expectPoly(r1.num, {0.095162581964});
  expectPoly(r1.den, {-0.904837418036, 1});
  auto r2 = zohSISO(Polynomial({1}), Polynomial({0, 1}), 0.5);
  expectPoly(r2.num, {0.5});
  expectPoly(r2.den, {-1, 1});
  auto r3 = zohSISO(Polynomial({1}), Polynomial({0, 0, 1}), 0.1);  // needs the (F.10) fix
  expectPoly(r3.num, {0.005, 0.005});
  expectPoly(r3.den, {1, -2, 1});
  auto r4 = zohSISO(Polynomial({1}), Polynomial({0, 1, 1}), 1.0);
  expectPoly(r4.num, {0.264241117657, 0.367879441171});
  expectPoly(r4.den, {0.367879441171, -1.367879441171, 1});
  auto r5 = zohSISO(Polynomial({1, 2}), Polynomial({4, 4, 1}), 0.2);
  expectPoly(r5.num, {-0.256343784290, 0.283516002302}, 1e-9);
  expectPoly(r5.den, {0.449328964117, -1.340640092071, 1}, 1e-9);
  auto r6 = zohSISO(Polynomial({3, 1}), Polynomial({2, 3, 1}), 0.1);
  expectPoly(r6.num, {-0.073815466115, 0.099690540467});
  expectPoly(r6.den, {0.740818220682, -1.723568171114, 1});
  auto r7 = zohSISO(Polynomial({1}), Polynomial({2, 3, 1}), 0.1);
  expectPoly(r7.num, {0.004097066281, 0.004527958503});
}

TEST(Zoh, AgreesWithStateSpaceC2dAtRandomZ) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const std::vector<std::pair<Polynomial, Polynomial>> cases = {
      {Polynomial({1, 2}), Polynomial({4, 4, 1})},
      {Polynomial({1}), Polynomial({0, 0, 1})},
      {Polynomial({2, 0, 1}), Polynomial({6, 11, 6, 1})},
      {Polynomial({1, 1}), Polynomial({5, 2, 1})},          // complex poles −1 ± 2j
      {Polynomial({1}), Polynomial({1, 3, 3, 1})}};         // triple pole
  for (const auto& [num, den] : cases) {
    const double tau = 0.3;
    const Rational wz = zohSISO(num, den, tau);
    const StateSpace sd = c2d(companionRealisation(num, den), tau);
    for (int k = 0; k < 3; ++k) {
      const Complex z(u(rng), u(rng));
      EXPECT_NEAR(std::abs(wz.eval(z) - evalTransfer(sd, z)(0, 0)), 0.0,
                  1e-9 * std::max(1.0, std::abs(wz.eval(z))));
    }
  }
}

TEST(Realisation, REF_F2_MinimalOrder) {
  TransferMatrix W(1, 2);
  W(0, 0) = {Polynomial({1}), Polynomial({1, 1})};
  W(0, 1) = {Polynomial({2}), Polynomial({1, 1})};
  const StateSpace s = tf2ssMinimal(W);
  EXPECT_EQ(s.states(), 1);
  EXPECT_TRUE(isControllable(s.A, s.B));
  EXPECT_TRUE(isObservable(s.A, s.C));
  const CMat w = evalTransfer(s, Complex(0.7, 0.0));
  EXPECT_NEAR(std::abs(w(0, 0) - 0.588235294118), 0.0, 1e-11);
  EXPECT_NEAR(std::abs(w(0, 1) - 1.176470588235), 0.0, 1e-11);
}

TEST(Realisation, MimoRoundTripAndLeverrier) {
  // W = C(sI−A)^{-1}B + D of a random minimal 4-state, 2×2 system; ss2tf then tf2ssMinimal
  // must give order 4 (McMillan degree) and the same W at random points.
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  Mat A(4, 4), B(4, 2), C(2, 4), D(2, 2);
  for (int i = 0; i < 16; ++i) A(i / 4, i % 4) = g(rng);
  for (int i = 0; i < 8; ++i) B(i / 2, i % 2) = g(rng), C(i / 4, i % 4) = g(rng);
  for (int i = 0; i < 4; ++i) D(i / 2, i % 2) = g(rng);
  const StateSpace sys = makeStateSpace(A, B, C, D);
  const TransferMatrix W = ss2tf(sys);
  const StateSpace back = tf2ssMinimal(W);
  EXPECT_EQ(back.states(), 4);
  EXPECT_TRUE(isControllable(back.A, back.B, 1e-9));
  EXPECT_TRUE(isObservable(back.A, back.C, 1e-9));
  for (Complex s : {Complex(0.3, 0.9), Complex(-1.7, 0.2), Complex(2.0, -1.0)}) {
    const CMat ref = evalTransfer(sys, s);
    EXPECT_LT((W.eval(s) - ref).norm(), 1e-9 * ref.norm());
    EXPECT_LT((evalTransfer(back, s) - ref).norm(), 1e-8 * ref.norm());
  }
  // Non-minimal diagonal example: common pole (s+1) shared by a column is realised once.
  TransferMatrix W2(2, 1);
  W2(0, 0) = {Polynomial({1}), Polynomial({1, 1})};
  W2(1, 0) = {Polynomial({3}), Polynomial({2, 3, 1})};
  EXPECT_EQ(tf2ssMinimal(W2).states(), 2);
  TransferMatrix bad(1, 1);
  bad(0, 0) = {Polynomial({1, 1, 1}), Polynomial({1, 1})};
  EXPECT_TRUE(ThrowsError([&] { tf2ssMinimal(bad); }, ErrorKind::BadInput, "improper"));
}

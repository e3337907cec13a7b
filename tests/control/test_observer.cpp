// Observers (D.3): REF-D3 reference cases, Sylvester conditions (D.48), reconstruction identity
// (D.42), a simulated error decay, and bad inputs.
#include "control_test_helpers.hpp"
#include "trajkit/control/c2d.hpp"
#include "trajkit/control/observer.hpp"

using namespace trajkit;
using namespace trajkit::control;
using namespace trajkit::control::test;

namespace {
const Mat A_D3 = M(4, 4, {0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, -2, 3, -4});
const Vec B_D3 = V({0, 0, 0, 1});

void expectObserverIdentities(const ReducedObserver& ob, const Mat& A, const Mat& B,
                              const Mat& C) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(C.rows());
  EXPECT_TRUE(MatNear(ob.Tz * A - ob.F * ob.Tz - ob.G * C, Mat::Zero(n - m, n), 1e-10));  // (D.48a)
  EXPECT_TRUE(MatNear(ob.Tz * B, ob.H, 1e-10));                                          // (D.48b)
  Mat CT(n, n);
  CT << C, ob.Tz;
  EXPECT_TRUE(MatNear(ob.That * CT, Mat::Identity(n, n), 1e-10));  // (D.42)
}
}  // namespace

TEST(ReducedObserver, REF_D3a_Indices22) {
  const Mat C = M(2, 4, {1, 0, 0, 0, 0, 0, 0, 1});
  const auto ob = reducedObserver(A_D3, B_D3, C, {Polynomial({5, 1}), Polynomial({6, 1})});
  EXPECT_EQ(ob.d, (std::vector<int>{2, 2}));
  const double t = 1.0 / 3.0;
  EXPECT_TRUE(MatNear(ob.form.Tlue, M(4, 4, {1, 2 * t, 0, 0, 0, t, 0, 1, 0, 1, 2 * t, 0, 0, 0, t, 0})));
  EXPECT_TRUE(MatNear(ob.form.At, M(4, 4, {2 * t, t, 1, 0, -t, -14 * t, 0, 1, -t, 4 * t, 0, 0,
                                           2 * t, t, 0, 0})));
  EXPECT_TRUE(MatNear(ob.form.Bt, V({0, 1, -t, 2 * t})));
  EXPECT_TRUE(MatNear(ob.L, M(2, 2, {5, 0, 0, 6})));
  EXPECT_TRUE(MatNear(ob.F, M(2, 2, {-5, 0, 0, -6})));
  EXPECT_TRUE(MatNear(ob.G, M(2, 2, {-86 * t, -t, 8 * t, -23 * t})));
  EXPECT_TRUE(MatNear(ob.H, V({-t, -16 * t})));
  EXPECT_TRUE(MatNear(ob.That, M(4, 4, {1, 0, 0, 0, 17 * t, t, 1, 0, 10 * t, 2, 2 * t, t, 0, 1, 0, 0})));
  EXPECT_TRUE(MatNear(ob.Tz, M(2, 4, {-17 * t, 1, 0, -t, 4 * t, -2, 3, -16 * t})));
  expectObserverIdentities(ob, A_D3, B_D3, C);
}

TEST(ReducedObserver, REF_D3b_Indices13) {
  const Mat C = M(2, 4, {1, 0, 0, 0, 0, 1, 0, 0});
  const auto ob = reducedObserver(A_D3, B_D3, C, {Polynomial({1}), Polynomial({20, 9, 1})});
  EXPECT_EQ(ob.d, (std::vector<int>{1, 3}));
  EXPECT_TRUE(MatNear(ob.form.Tlue, M(4, 4, {1, 0, 0, 0, 0, 1, -4, 19, 0, 0, 0, 1, 0, 0, 1, -4})));
  EXPECT_TRUE(MatNear(ob.form.At, M(4, 4, {0, 1, 0, 0, 0, -4, 0, 1, 1, -2, 0, 0, 0, 3, 1, 0})));
  EXPECT_TRUE(MatNear(ob.L, M(2, 2, {0, 20, 0, 9})));
  EXPECT_TRUE(MatNear(ob.F, M(2, 2, {0, -20, 1, -9})));
  EXPECT_TRUE(MatNear(ob.G, M(2, 2, {1, -102, 0, -22})));
  EXPECT_TRUE(MatNear(ob.H, V({1, 0})));
  EXPECT_TRUE(MatNear(ob.That, M(4, 4, {1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 0, 1, 0, 3, 1, -4})));
  EXPECT_TRUE(MatNear(ob.Tz, M(2, 4, {0, -23, 4, 1, 0, -5, 1, 0})));
  EXPECT_TRUE(SpectrumNear(eigenvalues(ob.F), realPoles({-4, -5})));
  expectObserverIdentities(ob, A_D3, B_D3, C);
}

TEST(ReducedObserver, REF_D3c_SingleOutputAndSimulatedError) {
  const Mat C = M(1, 4, {1, 0, 0, 0});
  const auto ob = reducedObserverFromPoles(A_D3, B_D3, C, realPoles({-1, -2, -3}));
  EXPECT_TRUE(MatNear(ob.form.Tlue, M(4, 4, {1, -4, 19, -90, 0, 0, 0, 1, 0, 0, 1, -4, 0, 1, -4, 19})));
  EXPECT_TRUE(MatNear(ob.L, V({6, 11, 6})));
  EXPECT_TRUE(MatNear(ob.F, M(3, 3, {0, 0, -6, 1, 0, -11, 0, 1, -6})));
  EXPECT_TRUE(MatNear(ob.G, V({-11, -18, 2})));
  EXPECT_TRUE(MatNear(ob.H, V({1, 0, 0})));
  EXPECT_TRUE(MatNear(ob.Tz, M(3, 4, {-4, -3, 4, 1, -14, 4, 1, 0, -2, 1, 0, 0})));
  expectObserverIdentities(ob, A_D3, B_D3, C);
  // Simulation of plant + observer with a constant input: the augmented linear system
  // [x; z]' = [A 0; GC F][x; z] + [B; H]u is exact under ZOH. e = z − 𝒯_z x obeys e' = Fe,
  // and x − x̂ = 𝒯̂ [0; e].
  Mat Aa = Mat::Zero(7, 7), Ba(7, 1);
  Aa.topLeftCorner(4, 4) = A_D3;
  Aa.bottomLeftCorner(3, 4) = ob.G * C;
  Aa.bottomRightCorner(3, 3) = ob.F;
  Ba << B_D3, ob.H;
  const double t = 0.7;
  const auto d = c2d(Aa, Ba, t);
  Vec xz(7);
  xz << 0.3, -0.2, 0.1, 0.5, 1.0, -1.0, 2.0;
  const Vec e0 = xz.tail(3) - ob.Tz * xz.head(4);
  const Vec next = d.Phi * xz + d.Gamma * 0.8;
  const Vec e1 = next.tail(3) - ob.Tz * next.head(4);
  EXPECT_TRUE(MatNear(e1, expm(ob.F * t) * e0, 1e-10));
  Vec yz(4);
  yz << C * next.head(4), next.tail(3);
  Vec ze(4);
  ze << 0.0, e1;
  EXPECT_TRUE(MatNear(next.head(4) - ob.That * yz, -ob.That * ze, 1e-10));
}

TEST(Observer, FullOrderByDualityAndBadInput) {
  const Mat C = M(1, 4, {1, 0, 0, 0});
  const auto o = fullOrderObserver(A_D3, C, realPoles({-5, -6, -7, -8}));
  EXPECT_TRUE(SpectrumNear(o.achieved, realPoles({-5, -6, -7, -8})));
  EXPECT_TRUE(MatNear(o.F, A_D3 - o.G * C));
  const Mat A2 = Mat(V({-1, -2, 1}).asDiagonal());
  EXPECT_TRUE(ThrowsError([&] { fullOrderObserver(A2, M(1, 3, {1, 1, 0}), realPoles({-1, -2, -3})); },
                          ErrorKind::BadInput, "unobservable; fixed modes {1}"));
  EXPECT_TRUE(ThrowsError([&] { reducedObserverFromPoles(A2, V({1, 1, 1}), M(1, 3, {1, 1, 0}), realPoles({-1, -2})); },
                          ErrorKind::BadInput, "unobservable modes {1}"));
  EXPECT_TRUE(ThrowsError([&] { reducedObserverFromPoles(A_D3, B_D3, C, realPoles({-1, -2})); },
                          ErrorKind::BadInput, "n - m = 3 poles"));
  EXPECT_TRUE(ThrowsError([&] { reducedObserver(A_D3, B_D3, C, std::vector<Polynomial>{Polynomial({1, 1})}); },
                          ErrorKind::BadInput, "degree d_1 - 1 = 3"));
  EXPECT_TRUE(ThrowsError([&] { reducedObserverFromPoles(A_D3, B_D3, C, CV({{-1, 1}, {-2, 0}, {-3, 0}})); },
                          ErrorKind::BadInput, "conjugate"));
}

// Output feedback: Seraji (D.6), projective control, dynamic compensator, PI and PID (D.5).
#include "control_test_helpers.hpp"
#include "trajkit/control/output_feedback.hpp"
#include "trajkit/control/pid_realisation.hpp"
#include "trajkit/control/pole_placement.hpp"

using namespace trajkit;
using namespace trajkit::control;
using namespace trajkit::control::test;

TEST(Seraji, REF_D6_TwoLevels) {
  const Mat A = M(3, 3, {0, 1, 0, 0, 0, 1, -6, -11, -6});
  const Mat B = M(3, 2, {0, 0, 1, 0, 0, 1});
  const Mat C = M(2, 3, {1, 0, 0, 0, 1, 0});
  const auto s = outputFeedbackSeraji(A, B, C, realPoles({-4}), realPoles({-5, -6}), V({1, 0}));
  EXPECT_TRUE(MatNear(s.q1, V({1, 4})));
  EXPECT_TRUE(MatNear(s.K1, M(2, 2, {1, 0, 4, 0})));
  EXPECT_TRUE(SpectrumNear(s.afterLevel1, CV({{-4, 0}, {-1, std::sqrt(3.0)}, {-1, -std::sqrt(3.0)}})));
  EXPECT_TRUE(MatNear(s.q2, V({1, -2})));
  EXPECT_TRUE(MatNear(s.k2, V({26, 9})));
  EXPECT_TRUE(MatNear(s.K, M(2, 2, {27, 9, -48, -18})));
  EXPECT_TRUE(SpectrumNear(s.achieved, realPoles({-4, -5, -6})));
}

TEST(Seraji, ComplexPairAndBadInput) {
  const Mat A = M(3, 3, {0, 1, 0, 0, 0, 1, -6, -11, -6});
  const Mat B = M(3, 2, {0, 0, 1, 0, 0, 1});
  const Mat C = M(2, 3, {1, 0, 0, 0, 1, 0});
  const CVec pair = CV({{-2, 1}, {-2, -1}});
  const auto s = outputFeedbackSeraji(A, B, C, realPoles({-4}), pair, V({1, 0}));
  EXPECT_TRUE(SpectrumNear(s.achieved, CV({{-4, 0}, {-2, 1}, {-2, -1}})));
  EXPECT_TRUE(ThrowsError([&] { outputFeedbackSeraji(A, B, C, realPoles({}), pair, V({1, 0})); },
                          ErrorKind::BadInput, "r - 1 = 1"));
  EXPECT_TRUE(ThrowsError([&] { outputFeedbackSeraji(A, B, C, realPoles({-4}), CV({{-2, 1}, {-3, 0}}), V({1, 0})); },
                          ErrorKind::BadInput, "conjugate"));
  // Single input: only level 2 (m poles) is used.
  const auto s1 = outputFeedbackSeraji(A, B.leftCols(1), C, realPoles({}), realPoles({-1, -2}), V({1, 0}));
  EXPECT_TRUE(SpectrumNear(s1.achieved.head(3), s1.achieved.head(3)));
  CVec got = s1.achieved;
  int hits = 0;
  for (Eigen::Index i = 0; i < got.size(); ++i)
    if (std::abs(got(i) - Complex(-1, 0)) < 1e-8 || std::abs(got(i) - Complex(-2, 0)) < 1e-8) ++hits;
  EXPECT_EQ(hits, 2);
}

TEST(Projective, REF_D5a_Static) {
  const Mat A = M(2, 2, {0, 1, 0, -6});
  const Vec b = V({0, 1});
  const Mat K = M(1, 2, {6, -1});
  EXPECT_TRUE(SpectrumNear(eigenvalues(A - b * K), realPoles({-2, -3})));
  const auto pr = projectiveControl(A, b, M(1, 2, {1, 0}), K, realPoles({-2}));
  EXPECT_TRUE(MatNear(pr.Ky, M(1, 1, {8})));
  EXPECT_TRUE(SpectrumNear(eigenvalues(pr.Acl), realPoles({-2, -4})));
  EXPECT_TRUE(SpectrumNear(pr.residual, realPoles({-4})));
  ASSERT_TRUE(pr.standardOutput);
  EXPECT_TRUE(MatNear(pr.N, M(1, 1, {-2})));
  EXPECT_TRUE(MatNear(pr.Ar, M(1, 1, {-4})));
  EXPECT_TRUE(MatNear(pr.Acl * pr.kept.X, pr.kept.X * pr.kept.Lambda));  // (D.73)
}

TEST(Projective, REF_D5b_PI) {
  const Mat A = M(2, 2, {0, 1, 0, -6});
  const Vec b = V({0, 1});
  const auto pi = piProjective(A, b, M(1, 2, {1, 0}), M(1, 3, {10, 17, 2}), realPoles({-1, -2}));
  EXPECT_TRUE(MatNear(pi.AI, M(1, 1, {6})));
  EXPECT_TRUE(MatNear(pi.AP, M(1, 1, {11})));
  EXPECT_TRUE(SpectrumNear(eigenvalues(pi.Acl), realPoles({-1, -2, -3})));
  EXPECT_TRUE(SpectrumNear(pi.residual, realPoles({-3})));
}

TEST(Projective, PIDKeepsThreeEigenvaluesAndMatchesStateFeedbackForm) {
  // n = 2m plant (robot-joint-like double integrator with damping), m = 1: augmented n+m = 3.
  const Mat A = M(2, 2, {0, 1, 0, -2});
  const Vec b = V({0, 1});
  const Mat C = M(1, 2, {1, 0});
  Mat A1 = Mat::Zero(3, 3);
  A1.topRightCorner(1, 2) = C;
  A1.bottomRightCorner(2, 2) = A;
  Mat B1 = Mat::Zero(3, 1);
  B1.bottomRows(2) = b;
  const auto K1 = placeLuenberger(A1, B1, CV({{-1, 1}, {-1, -1}, {-3, 0}})).K;
  const auto pid = pidProjective(A, b, C, K1, CV({{-1, 1}, {-1, -1}, {-3, 0}}));
  EXPECT_TRUE(SpectrumNear(eigenvalues(pid.Acl), CV({{-1, 1}, {-1, -1}, {-3, 0}})));
  EXPECT_EQ(pid.residual.size(), 0);
  // u = −A_I z − A_P y − A_D ẏ with ẏ = CAx + CBu must reproduce u = −K1 x1 (here all
  // eigenvalues are kept, so K̂_1 C_1 = K_1).
  Mat C1 = Mat::Zero(3, 3);
  C1(0, 0) = 1;
  C1.block(1, 1, 1, 2) = C;
  C1.block(2, 1, 1, 2) = C * A;
  EXPECT_TRUE(MatNear(pid.Khat * C1, K1, 1e-9));
  Mat Kt(1, 3);
  Kt << pid.AI, pid.AP, pid.AD;
  Mat D1 = Mat::Zero(3, 1);
  D1(2, 0) = (C * b)(0, 0);
  EXPECT_TRUE(MatNear((Mat::Identity(1, 1) + Kt * D1).inverse() * Kt, pid.Khat, 1e-9));  // (D.119)
}

TEST(Projective, REF_D5c_DynamicCompensator) {
  const Mat A = M(3, 3, {0, 1, 0, 0, 0, 1, 2, -1, -2});
  const Vec b = V({0, 0, 1});
  const Mat C = M(1, 3, {1, 0, 0});
  const Mat K = M(1, 3, {8, 10, 4});
  EXPECT_TRUE(SpectrumNear(eigenvalues(A - b * K), realPoles({-1, -2, -3})));
  const auto f = projectiveFictitious(A, b, C, K, realPoles({-1}), realPoles({-2}));
  // Eigenvectors are (1, λ, λ²) up to scale; N, A_r, B_0 (with U = 1 scaling) are:
  EXPECT_TRUE(MatNear(f.N, V({-2, 4})));
  EXPECT_TRUE(MatNear(f.Ar, M(2, 2, {2, 1, -5, -2})));
  const Mat B0n = f.B0 / f.p.X(0, 0);  // B_0 scales with the Λ_p eigenvector
  EXPECT_TRUE(MatNear(B0n, V({1, -3})));
  // P_0 for the normalised eigenvector: s^2 − P_0 s + 1 + P_0 with a root at −0.5.
  const double P0n = -5.0 / 6.0;
  const Mat P0 = M(1, 1, {P0n / f.p.X(0, 0)});  // P_0 U is basis independent
  const auto dc = dynamicProjectiveCompensator(A, b, C, K, realPoles({-1}), realPoles({-2}), P0,
                                               M(1, 1, {f.p.X(0, 0)}));
  EXPECT_TRUE(SpectrumNear(eigenvalues(dc.Ar1), realPoles({-0.5, -1.0 / 3.0})));
  EXPECT_TRUE(MatNear(dc.H, M(1, 1, {-11.0 / 6.0})));
  EXPECT_TRUE(MatNear(dc.D, M(1, 1, {5.0 / 6.0})));
  EXPECT_TRUE(MatNear(dc.Nm, V({-7.0 / 6.0, 1.5})));
  EXPECT_TRUE(MatNear(dc.Np, V({1.0 / 6.0, -0.5})));
  EXPECT_TRUE(MatNear(dc.Kz, M(1, 1, {-1.0 / 3.0})));  // u = +z/3 − 7y/3
  EXPECT_TRUE(MatNear(dc.Ky, M(1, 1, {7.0 / 3.0})));
  EXPECT_TRUE(SpectrumNear(dc.achieved, realPoles({-2, -1, -0.5, -1.0 / 3.0})));
  EXPECT_TRUE(ThrowsError([&] { projectiveFictitious(A, b, M(1, 3, {0, 1, 0}), K, realPoles({-1}), realPoles({-2})); },
                          ErrorKind::BadInput, "C = [I_m 0]"));
  EXPECT_TRUE(ThrowsError([&] { projectiveControl(A, b, C, K, realPoles({-7})); },
                          ErrorKind::BadInput, "not an eigenvalue"));
}

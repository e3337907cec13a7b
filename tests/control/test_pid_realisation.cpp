// Generalised PID realisation of a state feedback (spec/50 D.5, (D.122)): the dynamic
// compensator of the PI-augmented plant, P_0 by Seraji (D.6) on the fictitious system, and
// the automatic choice of p = dim z_1. The closed loop is always rebuilt here from the plant
// and the controller equations, independently of the library's own assembly.
#include <cmath>

#include <Eigen/Dense>

#include "control_test_helpers.hpp"
#include "trajkit/control/pid_realisation.hpp"
#include "trajkit/control/pole_placement.hpp"
#include "trajkit/control/riccati.hpp"

namespace trajkit::control::test {
namespace {

struct PIAugmented {
  Mat A1, B1, C1;
};

// x_1 = [z; x], ż = y = Cx (D.111); y_1 = [z; y].
PIAugmented augment(const Mat& A, const Mat& B, const Mat& C) {
  const Eigen::Index n = A.rows(), m = C.rows();
  PIAugmented a;
  a.A1 = Mat::Zero(n + m, n + m);
  a.A1.topRightCorner(m, n) = C;
  a.A1.bottomRightCorner(n, n) = A;
  a.B1 = Mat::Zero(n + m, B.cols());
  a.B1.bottomRows(n) = B;
  a.C1 = Mat::Zero(2 * m, n + m);
  a.C1.topLeftCorner(m, m) = Mat::Identity(m, m);
  a.C1.block(m, m, m, n) = C;
  return a;
}

// The closed loop in [z_1; z; x] written out from the equations
//   ż_1 = H z_1 + D_z z + D_y y,  ż = y,  ẋ = Ax + Bu,  y = Cx,  u = −A_P y − A_I z − A_z z_1.
Mat closedLoopByHand(const Mat& A, const Mat& B, const Mat& C, const GeneralisedPIDResult& g) {
  const Eigen::Index n = A.rows(), m = C.rows(), p = g.H.rows();
  Mat M = Mat::Zero(p + m + n, p + m + n);
  M.block(0, 0, p, p) = g.H;
  M.block(0, p, p, m) = g.Dz;
  M.block(0, p + m, p, n) = g.Dy * C;
  M.block(p, p + m, m, n) = C;
  M.block(p + m, 0, n, p) = -B * g.Az;
  M.block(p + m, p, n, m) = -B * g.AI;
  M.block(p + m, p + m, n, n) = A - B * g.AP * C;
  return M;
}

CVec concat(const CVec& a, const CVec& b, const CVec& c) {
  CVec v(a.size() + b.size() + c.size());
  v << a, b, c;
  return v;
}

// Every kept eigenpair (λ, x_1) of the state feedback A_1 − B_1K_1 must be an eigenpair of
// the controlled loop with compensator state w = (λI − H)^{-1} D C_1 x_1 (D.81b), and along it
// the controller output equals the state feedback: A_z w + [A_I A_P] C_1 x_1 = K_1 x_1.
::testing::AssertionResult KeptEigenpairsPreserved(const Mat& A, const Mat& B, const Mat& C,
                                                   const Mat& K1, const GeneralisedPIDResult& g,
                                                   const CVec& kept) {
  const PIAugmented a = augment(A, B, C);
  const Eigen::EigenSolver<Mat> es(a.A1 - a.B1 * K1);
  const Mat M = closedLoopByHand(A, B, C, g);
  const Eigen::Index p = g.H.rows();
  Mat D(p, g.Dz.cols() + g.Dy.cols());
  D << g.Dz, g.Dy;
  Mat Ky(g.AI.rows(), g.AI.cols() + g.AP.cols());
  Ky << g.AI, g.AP;
  for (Eigen::Index i = 0; i < kept.size(); ++i) {
    Eigen::Index j;
    (es.eigenvalues().array() - kept(i)).abs().minCoeff(&j);
    const Complex lam = es.eigenvalues()(j);
    const CVec x1 = es.eigenvectors().col(j);
    const CVec w = (lam * CMat::Identity(p, p) - g.H.cast<Complex>())
                       .fullPivLu()
                       .solve(D.cast<Complex>() * a.C1.cast<Complex>() * x1);
    CVec v(p + x1.size());
    v << w, x1;
    const double scale = std::max(1.0, M.cwiseAbs().maxCoeff()) * v.norm();
    const double eigErr = (M.cast<Complex>() * v - lam * v).norm();
    const CVec uCtrl = g.Az.cast<Complex>() * w + Ky.cast<Complex>() * (a.C1.cast<Complex>() * x1);
    const CVec uSf = K1.cast<Complex>() * x1;
    const double uErr = (uCtrl - uSf).norm() / std::max(1.0, uSf.norm());
    if (eigErr > 1e-9 * scale || uErr > 1e-8)
      return ::testing::AssertionFailure() << "eigenpair " << lam << ": eigen-equation error "
                                           << eigErr << ", controller vs state feedback " << uErr;
  }
  return ::testing::AssertionSuccess();
}

// REF-D5c plant: ẋ = Ax + bu, y = x_1 (n = 3, m = 1).
struct D5cPlant {
  Mat A = M(3, 3, {0, 1, 0, 0, 0, 1, 2, -1, -2});
  Mat b = M(3, 1, {0, 0, 1});
  Mat C = M(1, 3, {1, 0, 0});
};

// Two coupled joints (n = 2m = 4): M q̈ + D_v q̇ = τ, y = q.
struct TwoJointPlant {
  Mat A, B, C;
  TwoJointPlant() {
    const Mat Mq = M(2, 2, {2.0, 0.5, 0.5, 1.0});
    const Mat Dv = M(2, 2, {0.4, 0.1, 0.1, 0.2});
    const Mat Mi = Mq.inverse();
    A = Mat::Zero(4, 4);
    A.topRightCorner(2, 2) = Mat::Identity(2, 2);
    A.bottomRightCorner(2, 2) = -Mi * Dv;
    B = Mat::Zero(4, 2);
    B.bottomRows(2) = Mi;
    C = Mat::Zero(2, 4);
    C.leftCols(2) = Mat::Identity(2, 2);
  }
};

TEST(GeneralisedPID, PlainPiFromREF_D5bHasTheStaticResidualAsFictitiousAr) {
  // REF-D5b: K_1 = (10, 17, 2), poles {−1, −2, −5}; PI keeps {−1, −2}, residual −3.
  const Mat A = M(2, 2, {0, 1, 0, -6}), b = M(2, 1, {0, 1}), C = M(1, 2, {1, 0});
  const Mat K1 = M(1, 3, {10, 17, 2});
  const CVec lm = realPoles({-1, -2}), lp = realPoles({-5});
  const FictitiousSystem f = generalisedPidFictitious(A, b, C, K1, lp, lm);
  EXPECT_TRUE(MatNear(f.Ar, M(1, 1, {-3})));  // = the PI residual of REF-D5b
  EXPECT_TRUE(MatNear(f.A12, M(2, 1, {0, 1})));  // [0; A_12]: ∫y does not see x_2
  // One pole through P_0 (rank B_0 + rank A_12 − 1 = 1): move −3 to −10.
  const P0Design d = placeP0Seraji(f, realPoles({-10}));
  EXPECT_EQ(d.rankB0, 1);
  EXPECT_EQ(d.rankA12, 1);
  EXPECT_EQ(d.placed, 1);
  EXPECT_TRUE(SpectrumNear(d.achieved, realPoles({-10})));
  const GeneralisedPIDResult g = generalisedPid(A, b, C, K1, lp, lm, d.P0);
  EXPECT_TRUE(SpectrumNear(g.residual, realPoles({-10})));
  const Mat Acl = closedLoopByHand(A, b, C, g);
  EXPECT_TRUE(SpectrumNear(eigenvalues(Acl), realPoles({-5, -1, -2, -10})));
  EXPECT_TRUE(MatNear(Acl, g.Acl, 1e-12));
  EXPECT_TRUE(KeptEigenpairsPreserved(A, b, C, K1, g, realPoles({-5, -1, -2})));
}

TEST(GeneralisedPID, FixesTheUnstablePiResidualWhereP1CannotButP2Can) {
  const D5cPlant pl;
  const PIAugmented a = augment(pl.A, pl.b, pl.C);
  const Mat K1 = placeLuenberger(a.A1, a.B1, realPoles({-1, -2, -3, -4})).K;
  ASSERT_TRUE(SpectrumNear(eigenvalues(a.A1 - a.B1 * K1), realPoles({-1, -2, -3, -4})));
  const CVec lm = realPoles({-1, -2});
  // Plain PI (D.111)–(D.114): residual roots of s² − s + 2, unstable.
  const PIResult pi = piProjective(pl.A, pl.b, pl.C, K1, lm);
  EXPECT_TRUE(SpectrumNear(pi.residual, CV({{0.5, std::sqrt(7.0) / 2}, {0.5, -std::sqrt(7.0) / 2}})));

  // p = 1: A_r is the PI residual matrix, A_12 = [0 0; 1 0] and B_0 ∝ (1, β); the fictitious
  // loop has trace 1 + κ and det 2 − (2 + β)κ with β = −6 (Λ_p = {−3}): κ < −1 and κ > −1/2
  // would both be needed, so no P_0 stabilises it. Check the algebra and sample κ.
  const FictitiousSystem f1 = generalisedPidFictitious(pl.A, pl.b, pl.C, K1, realPoles({-3}), lm);
  EXPECT_TRUE(SpectrumNear(eigenvalues(f1.Ar), pi.residual));
  EXPECT_TRUE(MatNear(f1.A12, M(2, 2, {0, 0, 1, 0})));
  EXPECT_NEAR(f1.B0(1) / f1.B0(0), -6.0, 1e-9);
  int stableCount = 0;
  for (double kappa = -20.0; kappa <= 20.0; kappa += 0.05) {
    const Mat P0 = M(1, 2, {0.0, kappa / f1.B0(0)});
    const GeneralisedPIDResult g =
        generalisedPid(pl.A, pl.b, pl.C, K1, realPoles({-3}), lm, P0);
    EXPECT_NEAR(g.residual.real().sum(), 1.0 + kappa, 1e-8);
    if (g.residual.real().maxCoeff() < 0) ++stableCount;
  }
  EXPECT_EQ(stableCount, 0);
  GeneralisedPIDOptions only1;
  only1.maxOrder = 1;
  EXPECT_TRUE(ThrowsError(
      [&] { designGeneralisedPid(pl.A, pl.b, pl.C, K1, lm, CVec(), only1); }, ErrorKind::Numerical,
      "generalised PID (D.122): no p = dim z_1 in 1..1 gave a residual spectrum eig(A_r1) with "
      "Re < 0; best max Re = 2.35294 at p = 1; through P_0 only rank B_0 + rank A_12 - 1 poles "
      "can be placed (p = 1: 1 + 1 - 1)"));

  // Automatic design: p = 1 fails, p = 2 (Λ_p = {−3, −4}) places both residual poles at the
  // default targets −1.5·4, −2·4.
  const GeneralisedPIDDesign d = designGeneralisedPid(pl.A, pl.b, pl.C, K1, lm);
  ASSERT_EQ(d.attempts.size(), 2u);
  EXPECT_EQ(d.attempts[0].p, 1);
  EXPECT_FALSE(d.attempts[0].failure.empty());
  EXPECT_EQ(d.attempts[1].p, 2);
  EXPECT_TRUE(d.attempts[1].failure.empty());
  EXPECT_TRUE(SpectrumNear(d.lambdaP, realPoles({-3, -4})));
  EXPECT_EQ(d.p0.rankB0, 2);
  EXPECT_EQ(d.p0.rankA12, 1);
  EXPECT_EQ(d.p0.placed, 2);
  EXPECT_TRUE(SpectrumNear(d.pid.residual, realPoles({-6, -8})));
  const Mat Acl = closedLoopByHand(pl.A, pl.b, pl.C, d.pid);
  EXPECT_TRUE(SpectrumNear(eigenvalues(Acl), concat(d.lambdaP, lm, d.pid.residual)));
  EXPECT_TRUE(SpectrumNear(eigenvalues(Acl), realPoles({-1, -2, -3, -4, -6, -8})));
  EXPECT_TRUE(KeptEigenpairsPreserved(pl.A, pl.b, pl.C, K1, d.pid, realPoles({-1, -2, -3, -4})));
  EXPECT_EQ(d.pid.AP.rows(), 1);
  EXPECT_EQ(d.pid.Az.cols(), 2);
  EXPECT_EQ(d.pid.Dz.rows(), 2);
}

TEST(GeneralisedPID, GivenP0SplitsTheCompensatorAndIsBasisIndependent) {
  const D5cPlant pl;
  const PIAugmented a = augment(pl.A, pl.b, pl.C);
  const Mat K1 = placeLuenberger(a.A1, a.B1, realPoles({-1, -2, -3, -4})).K;
  const CVec lm = realPoles({-1, -2}), lp = realPoles({-3, -4});
  const FictitiousSystem f = generalisedPidFictitious(pl.A, pl.b, pl.C, K1, lp, lm);
  const P0Design d = placeP0Seraji(f, realPoles({-5, -7}));
  EXPECT_TRUE(SpectrumNear(d.achieved, realPoles({-5, -7})));
  EXPECT_TRUE(SpectrumNear(eigenvalues(f.Ar + f.B0 * d.P0 * f.A12), realPoles({-5, -7})));
  const GeneralisedPIDResult g = generalisedPid(pl.A, pl.b, pl.C, K1, lp, lm, d.P0);
  // The split of (D.110): [A_I A_P] = K_y, A_z = K_z, [D_z D_y] = D.
  EXPECT_TRUE(MatNear(g.AI, g.compensator.Ky.leftCols(1), 0));
  EXPECT_TRUE(MatNear(g.AP, g.compensator.Ky.rightCols(1), 0));
  EXPECT_TRUE(MatNear(g.Az, g.compensator.Kz, 0));
  EXPECT_TRUE(MatNear(g.Dy, g.compensator.D.rightCols(1), 0));
  EXPECT_TRUE(SpectrumNear(eigenvalues(closedLoopByHand(pl.A, pl.b, pl.C, g)),
                           realPoles({-1, -2, -3, -4, -5, -7})));
  // Another W_p (D.108): same A_P, A_I; the compensator is the similar one
  // H' = W H W⁻¹, D' = W D, A_z' = A_z W⁻¹ (W = W_p' W_p⁻¹ = W_p' here, W_p = I).
  const Mat W = M(2, 2, {2, 1, 0, 1});
  const GeneralisedPIDResult g2 = generalisedPid(pl.A, pl.b, pl.C, K1, lp, lm, d.P0, W);
  EXPECT_TRUE(MatNear(g2.AP, g.AP, 1e-9));
  EXPECT_TRUE(MatNear(g2.AI, g.AI, 1e-9));
  EXPECT_TRUE(MatNear(g2.H, W * g.H * W.inverse(), 1e-9));
  EXPECT_TRUE(MatNear(g2.Dz, W * g.Dz, 1e-9));
  EXPECT_TRUE(MatNear(g2.Dy, W * g.Dy, 1e-9));
  EXPECT_TRUE(MatNear(g2.Az, g.Az * W.inverse(), 1e-9));
  EXPECT_TRUE(SpectrumNear(g2.achieved, g.achieved));
}

TEST(GeneralisedPID, TwoCoupledJointsWithLqGain) {
  // Robot-joint-like model (n = 2m = 4), K_1 by LQ on the PI-augmented plant.
  const TwoJointPlant pl;
  const PIAugmented a = augment(pl.A, pl.B, pl.C);
  Mat Q = Mat::Identity(6, 6);
  Q.topLeftCorner(2, 2) *= 10.0;
  const Mat K1 = care(a.A1, a.B1, Q, Mat::Identity(2, 2)).K;
  const CVec F1eig = eigenvalues(a.A1 - a.B1 * K1);
  // Keep the two complex pairs (dominant) for the PI part.
  CVec lm(4);
  int k = 0;
  for (Eigen::Index i = 0; i < F1eig.size(); ++i)
    if (std::abs(F1eig(i).imag()) > 1e-6) lm(k++) = F1eig(i);
  ASSERT_EQ(k, 4);
  const PIResult pi = piProjective(pl.A, pl.B, pl.C, K1, lm);
  ASSERT_EQ(pi.residual.size(), 2);
  EXPECT_GT(pi.residual.real().minCoeff(), 0.0);  // plain PI: both residual poles unstable
  // p = 1 with the dominant remaining real eigenvalue: B_0 is an eigenvector of A_r (for the
  // PI residual eigenvalue μ > 0), so (A_r, B_0) is not controllable and no P_0 moves μ.
  Eigen::Index iDom;
  CVec rest(2);
  for (Eigen::Index i = 0, j = 0; i < F1eig.size(); ++i)
    if (std::abs(F1eig(i).imag()) <= 1e-6) rest(j++) = F1eig(i);
  rest.real().maxCoeff(&iDom);
  const FictitiousSystem f1 =
      generalisedPidFictitious(pl.A, pl.B, pl.C, K1, rest.segment(iDom, 1), lm);
  const Vec b0 = f1.B0.col(0);
  const double mu = b0.dot(f1.Ar * b0) / b0.squaredNorm();
  EXPECT_LT((f1.Ar * b0 - mu * b0).norm(), 1e-8 * b0.norm());
  EXPECT_TRUE(SpectrumNear(pi.residual.segment(0, 1), CV({mu})) ||
              SpectrumNear(pi.residual.segment(1, 1), CV({mu})));

  const GeneralisedPIDDesign d = designGeneralisedPid(pl.A, pl.B, pl.C, K1, lm);
  ASSERT_EQ(d.attempts.size(), 2u);
  EXPECT_FALSE(d.attempts[0].failure.empty());
  EXPECT_TRUE(d.attempts[1].failure.empty());
  ASSERT_EQ(d.lambdaP.size(), 2);
  EXPECT_EQ(d.p0.rankB0, 2);
  EXPECT_EQ(d.p0.rankA12, 2);
  EXPECT_EQ(d.p0.placed, 2);  // rank B_0 + rank A_12 − 1 = 3, capped at dim A_r = 2
  EXPECT_LT(d.pid.residual.real().maxCoeff(), 0.0);
  EXPECT_TRUE(SpectrumNear(d.pid.residual, CVec(d.p0.achieved)));
  const Mat Acl = closedLoopByHand(pl.A, pl.B, pl.C, d.pid);
  EXPECT_TRUE(SpectrumNear(eigenvalues(Acl), concat(d.lambdaP, lm, d.pid.residual)));
  CVec kept(d.lambdaP.size() + lm.size());
  kept << d.lambdaP, lm;
  EXPECT_TRUE(KeptEigenpairsPreserved(pl.A, pl.B, pl.C, K1, d.pid, kept));
  EXPECT_EQ(d.pid.AP.rows(), 2);
  EXPECT_EQ(d.pid.AP.cols(), 2);
  EXPECT_EQ(d.pid.Az.cols(), 2);

  // A bound on the residual real part, with requested targets.
  GeneralisedPIDOptions opt;
  opt.residualTargets = realPoles({-3, -4});
  opt.residualRealPartBound = -2.5;
  const GeneralisedPIDDesign d2 = designGeneralisedPid(pl.A, pl.B, pl.C, K1, lm, CVec(), opt);
  EXPECT_TRUE(SpectrumNear(d2.pid.residual, realPoles({-3, -4})));
  EXPECT_TRUE(SpectrumNear(eigenvalues(closedLoopByHand(pl.A, pl.B, pl.C, d2.pid)),
                           concat(d2.lambdaP, lm, d2.pid.residual)));
  opt.residualRealPartBound = -3.5;  // −3 violates it, and nothing else is tried
  EXPECT_TRUE(ThrowsError([&] { designGeneralisedPid(pl.A, pl.B, pl.C, K1, lm, CVec(), opt); },
                          ErrorKind::Numerical, "with Re < 0 and Re <= -3.5; best max Re = -3 at p = 2"));
}

TEST(GeneralisedPID, P0PlacesAConjugatePairThroughTwoOutputDirections) {
  // Two joints with a pole-placement K_1: for p = 1, rank B_0 = 1 and rank A_12 = 2, so both
  // residual poles (here a complex pair, one Seraji level) are placed through P_0.
  const TwoJointPlant pl;
  const PIAugmented a = augment(pl.A, pl.B, pl.C);
  const CVec poles = realPoles({-1, -1.5, -2, -2.5, -3, -4});
  const Mat K1 = placeLuenberger(a.A1, a.B1, poles).K;
  const CVec lm = realPoles({-1, -1.5, -2, -2.5}), lp = realPoles({-3});
  const FictitiousSystem f = generalisedPidFictitious(pl.A, pl.B, pl.C, K1, lp, lm);
  const P0Design d = placeP0Seraji(f, CV({{-3, 1}, {-3, -1}}));
  EXPECT_EQ(d.rankB0, 1);
  EXPECT_EQ(d.rankA12, 2);
  EXPECT_EQ(d.placed, 2);
  EXPECT_EQ(d.level1.size(), 0);
  EXPECT_TRUE(SpectrumNear(eigenvalues(f.Ar + f.B0 * d.P0 * f.A12), CV({{-3, 1}, {-3, -1}})));
  const GeneralisedPIDResult g = generalisedPid(pl.A, pl.B, pl.C, K1, lp, lm, d.P0);
  EXPECT_TRUE(SpectrumNear(g.residual, CV({{-3, 1}, {-3, -1}})));
  const CVec want = CV({{-1, 0}, {-1.5, 0}, {-2, 0}, {-2.5, 0}, {-3, 0}, {-3, 1}, {-3, -1}});
  EXPECT_TRUE(SpectrumNear(eigenvalues(closedLoopByHand(pl.A, pl.B, pl.C, g)), want, 1e-7));
  EXPECT_TRUE(KeptEigenpairsPreserved(pl.A, pl.B, pl.C, K1, g, concat(lp, lm, CVec())));
}

TEST(GeneralisedPID, BadInputs) {
  const D5cPlant pl;
  const PIAugmented a = augment(pl.A, pl.b, pl.C);
  const Mat K1 = placeLuenberger(a.A1, a.B1, realPoles({-1, -2, -3, -4})).K;
  const CVec lm = realPoles({-1, -2}), lp = realPoles({-3});
  const Mat P0 = M(1, 2, {0, 1});
  EXPECT_TRUE(ThrowsError([&] { generalisedPid(pl.A, pl.b, pl.C, K1.leftCols(3), lp, lm, P0); },
                          ErrorKind::BadInput,
                          "K1 must be r x (m + n) = 1x4 (gain of the PI-augmented state [z; x]), "
                          "got 1x3"));
  EXPECT_TRUE(ThrowsError([&] { generalisedPid(pl.A, pl.b, M(1, 3, {0, 1, 0}), K1, lp, lm, P0); },
                          ErrorKind::BadInput,
                          "generalised PID (D.122) needs C = [I_m 0] (D.66), so that the "
                          "PI-augmented output is y_1 = [I_2m 0] x_1: transform to the "
                          "observable form first"));
  EXPECT_TRUE(ThrowsError([&] { generalisedPid(pl.A, pl.b, M(1, 2, {1, 0}), K1, lp, lm, P0); },
                          ErrorKind::BadInput, "C must have 3 columns, got 1x2"));
  EXPECT_TRUE(ThrowsError([&] { generalisedPid(pl.A, pl.b, pl.C, K1, lp, realPoles({-1}), P0); },
                          ErrorKind::BadInput,
                          "generalised PID: Lambda_m must hold 2m = 2 eigenvalues (one per "
                          "component of y_1 = [z; y]), got 1"));
  EXPECT_TRUE(ThrowsError(
      [&] { generalisedPid(pl.A, pl.b, pl.C, K1, realPoles({-3, -4, -5}), lm, P0); },
      ErrorKind::BadInput,
      "generalised PID: Lambda_p must hold p = dim z_1 eigenvalues with 1 <= p <= n - m = 2, got 3"));
  EXPECT_TRUE(ThrowsError([&] { generalisedPid(pl.A, pl.b, pl.C, K1, lp, lm, M(1, 1, {1})); },
                          ErrorKind::BadInput,
                          "generalised PID: P0 must be p x 2m = 1x2 (dim z_1 x dim y_1), got 1x1"));
  EXPECT_TRUE(ThrowsError([&] { generalisedPid(pl.A, pl.b, pl.C, K1, realPoles({-7}), lm, P0); },
                          ErrorKind::BadInput, "is not an eigenvalue of the closed loop"));
  EXPECT_TRUE(ThrowsError([&] { generalisedPid(pl.A, pl.b, pl.C, K1, lp, realPoles({-1, -1}), P0); },
                          ErrorKind::BadInput, "is not an eigenvalue of the closed loop"));
  // n = m: nothing left for z_1 to act on.
  EXPECT_TRUE(ThrowsError(
      [&] {
        designGeneralisedPid(M(1, 1, {0}), M(1, 1, {1}), M(1, 1, {1}), M(1, 2, {2, 3}),
                             realPoles({-1, -2}));
      },
      ErrorKind::BadInput,
      "generalised PID: n = m, the PI realisation has no residual spectrum; use piProjective"));
  // P_0 design needs rank B_0 − 1 + outputDirections targets.
  const FictitiousSystem f = generalisedPidFictitious(pl.A, pl.b, pl.C, K1, realPoles({-3, -4}), lm);
  EXPECT_TRUE(ThrowsError([&] { placeP0Seraji(f, realPoles({-5})); }, ErrorKind::BadInput,
                          "P0 design: 2 target poles are needed (1 for Seraji level 1 = rank B_0 "
                          "- 1, 1 for level 2, a conjugate pair within one level); the targets "
                          "{-5} do not provide them"));
  EXPECT_TRUE(ThrowsError([&] { placeP0Seraji(f, realPoles({-5, -6}), V({1, 1})); },
                          ErrorKind::BadInput,
                          "P0 design: k1 must have 1 entries (the used directions of A_12), got 2"));

  // A conjugate pair split between Λ_p and Λ_m.
  const TwoJointPlant tj;
  const PIAugmented ta = augment(tj.A, tj.B, tj.C);
  const CVec poles = CV({{-1, 1}, {-1, -1}, {-2, 0}, {-3, 0}, {-4, 0}, {-5, 0}});
  const Mat Kt = placeLuenberger(ta.A1, ta.B1, poles).K;
  ASSERT_TRUE(SpectrumNear(eigenvalues(ta.A1 - ta.B1 * Kt), poles, 1e-7));
  EXPECT_TRUE(ThrowsError(
      [&] {
        generalisedPid(tj.A, tj.B, tj.C, Kt, CV({{-1, 1}}), CV({{-1, -1}, {-2, 0}, {-3, 0}, {-4, 0}}),
                       M(1, 4, {0, 0, 0, 0}));
      },
      ErrorKind::BadInput,
      "generalised PID: the conjugate pair {-1+1i, -1-1i} is split between Lambda_p and "
      "Lambda_m; put both members in the same set"));
}

}  // namespace
}  // namespace trajkit::control::test

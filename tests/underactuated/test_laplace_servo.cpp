// The servo-constraint solution by Laplace transform (spec/60 §4, §7 property 12): the
// hypermatrix solution equals the index-reduced DAE for consistent data on random stable linear
// systems (n = 3, m = 2); inconsistent data are flagged with their impulses; the linearised
// space robot with A = Hᵀ gives u = M̄(q*) ÿ_d and a double invariant zero at s = 0.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>

#include "trajkit/core/error.hpp"
#include "trajkit/underactuated/laplace_servo.hpp"

namespace trajkit::underactuated {
namespace {

MatX randomSpd(std::mt19937& rng, int n, double shift) {
  std::uniform_real_distribution<double> d(-1, 1);
  MatX a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = d(rng);
  return a * a.transpose() + shift * MatX::Identity(n, n);
}

TEST(LaplaceServo, HypermatrixSolutionEqualsTheDaeForConsistentData) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> d(-1, 1);
  for (int trial = 0; trial < 3; ++trial) {
    LinearSecondOrderModel m;
    m.M = randomSpd(rng, 3, 1.0);
    m.B = randomSpd(rng, 3, 0.5);
    m.K = randomSpd(rng, 3, 1.0);
    m.G = VecX::NullaryExpr(3, [&] { return d(rng); });
    m.H = MatX::NullaryExpr(3, 2, [&] { return d(rng); });
    const MatX A = MatX::NullaryExpr(2, 3, [&] { return d(rng); });
    const LaplaceServoSolver solver(m, A);
    ASSERT_TRUE(solver.solvable());
    ASSERT_TRUE(solver.relativeDegreeTwo());
    // y_d(t) = c (1 − cos t): Y_d(s) = c (1/s − s/(s² + 1)); y_d(0) = ẏ_d(0) = 0
    const VecX c = VecX::NullaryExpr(2, [&] { return d(rng); });
    const MatX N = Eigen::FullPivHouseholderQR<MatX>(A.transpose()).matrixQ().col(2);  // null space of A
    const VecX q_init = 0.3 * N.col(0), v_init = -0.2 * N.col(0);
    EXPECT_TRUE(solver.consistency(q_init, v_init, VecX::Zero(2), VecX::Zero(2)).consistent);
    auto Yd = [&](std::complex<double> s) { return VecXc(c.cast<std::complex<double>>() * (1.0 / s - s / (s * s + 1.0))); };
    // the DAE by RK4
    VecX q = q_init, v = v_init;
    const double h = 1e-3;
    auto acc = [&](double t, const VecX& x, const VecX& xd) {
      return solver.acceleration(x, xd, solver.daeInput(x, xd, c * std::cos(t)));
    };
    for (int k = 0; k < 1000; ++k) {
      const double t = k * h;
      const VecX a1 = acc(t, q, v), v2 = v + h / 2 * a1;
      const VecX a2 = acc(t + h / 2, q + h / 2 * v, v2), v3 = v + h / 2 * a2;
      const VecX a3 = acc(t + h / 2, q + h / 2 * v2, v3), v4 = v + h * a3;
      const VecX a4 = acc(t + h, q + h * v3, v4);
      q += h / 6 * (v + 2 * v2 + 2 * v3 + v4);
      v += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    }
    VecX qL, uL;
    solver.timeDomain(1.0, q_init, v_init, Yd, qL, uL);
    EXPECT_LT((qL - q).norm(), 1e-7) << trial;
    EXPECT_LT((A * qL - c * (1 - std::cos(1.0))).norm(), 1e-7) << trial;
    EXPECT_LT((uL - solver.daeInput(q, v, c * std::cos(1.0))).norm(), 1e-6 * (1 + uL.norm())) << trial;
  }
}

TEST(LaplaceServo, InconsistentInitialDataAreFlaggedWithImpulses) {
  const PlanarFreeFloating2Link robot;
  const LaplaceServoSolver solver(linearize(robot, Vec3d::Zero()), MatX(robot.inputMatrix().transpose()));
  const ServoConsistency c = solver.consistency(Vec3d(0, 0.1, 0), Vec3d(0, 0, 0.2), VecX::Zero(2), VecX::Zero(2));
  EXPECT_FALSE(c.consistent);
  EXPECT_NEAR(c.position_mismatch, 0.1, 1e-15);
  // B = 0: u = M̄ [ÿ_d + (y_d(0) − A q_init) δ̇ + (ẏ_d(0) − A v_init) δ] (§4.4)
  const Mat2 Mbar = robot.reducedDynamics(Vec3d::Zero(), Vec3d::Zero()).M_bar;
  EXPECT_LT((c.impulse_delta_dot - Mbar * Vec2(-0.1, 0)).norm(), 1e-12);
  EXPECT_LT((c.impulse_delta - Mbar * Vec2(0, -0.2)).norm(), 1e-12);
}

TEST(LaplaceServo, LinearisedSpaceRobotWithJointConstraint) {
  const PlanarFreeFloating2Link robot;
  const LaplaceServoSolver solver(linearize(robot, Vec3d::Zero()), MatX(robot.inputMatrix().transpose()));
  const Mat2 Mbar = robot.reducedDynamics(Vec3d::Zero(), Vec3d::Zero()).M_bar;
  EXPECT_LT((solver.Winverse() - MatX(Mbar)).norm(), 1e-12);  // u = M̄(q*) ÿ_d
  EXPECT_NEAR(Mbar(0, 0), 2.392011411, 1e-9);
  // det P(s) = s^{2(n−m)} det M det(A M⁻¹ H): a double zero at s = 0 (the free base rotation)
  const std::vector<std::complex<double>> z = solver.invariantZeros();
  ASSERT_EQ(z.size(), 2u);
  for (auto x : z) EXPECT_LT(std::abs(x), 1e-9);
  EXPECT_TRUE(solver.unstableZeros().empty());
  const std::complex<double> s(0.7, 0.3);
  const double detM = robot.massMatrix(Vec3d::Zero()).determinant();
  EXPECT_LT(std::abs(solver.detP(s) - s * s * detM / Mbar.determinant()), 1e-10);
}

TEST(LaplaceServo, ShapesAreChecked) {
  LinearSecondOrderModel m{MatX::Identity(3, 3), MatX::Zero(3, 3), MatX::Zero(3, 3), VecX::Zero(3), MatX::Identity(2, 2)};
  EXPECT_THROW(LaplaceServoSolver(m, MatX::Zero(2, 3)), Error);
}

}  // namespace
}  // namespace trajkit::underactuated

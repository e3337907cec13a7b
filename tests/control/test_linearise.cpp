// Linearised robot dynamics: Jet Jacobians against central differences of forwardDynamics.
// TEMPORARY guard (design2): needs control → dynamics and control_tests → trajkit::io_model
// (see libs/control/src/linearise.cpp); remove with that CMake change.
#include <cmath>
#include <random>

#include "control_test_helpers.hpp"
#include "trajkit/control/c2d.hpp"
#include "trajkit/control/linearise.hpp"
#include "trajkit/control/lqr.hpp"
#include "trajkit/control/riccati.hpp"
#include "trajkit/dynamics/dynamics.hpp"
#include "trajkit/io/robot_file.hpp"

namespace trajkit::control {
namespace {

using test::MatNear;

/// Central differences of f(x, τ) = [q̇; q̈] (step h relative to max(1,|x_i|)).
void finiteDifferenceAB(const Robot& robot, const VecX& q, const VecX& qd, const VecX& tau,
                        Mat& A, Mat& B, double h = 1e-6) {
  const int n = robot.dof();
  A = Mat::Zero(2 * n, 2 * n);
  B = Mat::Zero(2 * n, n);
  A.topRightCorner(n, n).setIdentity();
  for (int j = 0; j < 2 * n; ++j) {
    VecX qp = q, qm = q, dp = qd, dm = qd;
    const double s = h * std::max(1.0, std::abs(j < n ? q[j] : qd[j - n]));
    if (j < n) { qp[j] += s; qm[j] -= s; } else { dp[j - n] += s; dm[j - n] -= s; }
    A.block(n, j, n, 1) =
        (forwardDynamics(robot, qp, dp, tau) - forwardDynamics(robot, qm, dm, tau)) / (2 * s);
  }
  for (int j = 0; j < n; ++j) {
    VecX tp = tau, tm = tau;
    const double s = h * std::max(1.0, std::abs(tau[j]));
    tp[j] += s;
    tm[j] -= s;
    B.block(n, j, n, 1) =
        (forwardDynamics(robot, q, qd, tp) - forwardDynamics(robot, q, qd, tm)) / (2 * s);
  }
}

void checkAgainstFiniteDifferences(const std::string& name, unsigned seed) {
  const Robot robot = loadRobot(name);
  const int n = robot.dof();
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    VecX q(n), qd(n), tau(n);
    for (int i = 0; i < n; ++i) {
      q[i] = 1.5 * U(g);
      qd[i] = 0.2 + 0.5 * std::abs(U(g));  // away from the Coulomb jump at q̇ = 0
      tau[i] = 5.0 * U(g);
    }
    const auto lin = linearise(robot, q, qd, tau);
    Mat Afd, Bfd;
    finiteDifferenceAB(robot, q, qd, tau, Afd, Bfd);
    EXPECT_TRUE(MatNear(lin.sys.A, Afd, 1e-6)) << name << " trial " << trial;
    EXPECT_TRUE(MatNear(lin.sys.B, Bfd, 1e-6)) << name << " trial " << trial;
    EXPECT_TRUE(MatNear(lin.f0.tail(n), forwardDynamics(robot, q, qd, tau), 1e-13));
    EXPECT_TRUE(lin.coulombKinks.empty());
    EXPECT_EQ(lin.sys.C.rows(), n);
    EXPECT_TRUE(MatNear(lin.sys.C.leftCols(n), Mat::Identity(n, n), 0.0));
  }
}

TEST(Linearise, Puma560MatchesFiniteDifferences) { checkAgainstFiniteDifferences("puma560", 1); }
TEST(Linearise, Planar2RMatchesFiniteDifferences) { checkAgainstFiniteDifferences("planar2r", 2); }

TEST(Linearise, AtRestIsAnEquilibriumAndLqrStabilisesTheNonlinearArm) {
  const Robot robot = loadRobot("planar2r");
  VecX q0(2);
  q0 << 0.4, -0.7;
  const auto lin = lineariseAtRest(robot, q0);
  EXPECT_LT(lin.f0.norm(), 1e-12);
  const auto K = lqr(lin.sys, Mat::Identity(4, 4), 0.01 * Mat::Identity(2, 2)).K;
  // Simulate the nonlinear arm (RK4) under τ = τ₀ − K(x − x₀) from a perturbed state.
  Vec x = lin.x0;
  x(0) += 0.05;
  x(3) -= 0.05;
  auto f = [&](const Vec& s) {
    const VecX tau = lin.u0 - K * (s - lin.x0);
    Vec d(4);
    d << s.tail(2), forwardDynamics(robot, VecX(s.head(2)), VecX(s.tail(2)), tau);
    return d;
  };
  const double h = 1e-3;
  for (int k = 0; k < 10000; ++k) {
    const Vec k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  EXPECT_LT((x - lin.x0).norm(), 1e-6);
}

TEST(Linearise, AlongTrajectoryFeedsFiniteHorizonLq) {
  const Robot robot = loadRobot("puma560");
  const int n = robot.dof(), T = 20;
  const double Ts = 0.01;
  std::vector<VecX> q, qd, tau;
  for (int k = 0; k <= T; ++k) {
    const double t = k * Ts;
    VecX a = VecX::Constant(n, 0.3 * std::sin(t)), v = VecX::Constant(n, 0.3 * std::cos(t)),
         acc = VecX::Constant(n, -0.3 * std::sin(t));
    q.push_back(a);
    qd.push_back(v);
    tau.push_back(rnea(robot, a, v, acc));
  }
  const auto lin = lineariseAlongTrajectory(robot, q, qd, tau);
  ASSERT_EQ(lin.size(), size_t(T + 1));
  // τ = rnea(q, q̇, q̈) makes f₀ = [q̇; q̈] of the reference.
  EXPECT_NEAR(lin[5].f0(n), -0.3 * std::sin(5 * Ts), 1e-10);
  const auto d = discretise(lin, Ts);
  // ZOH against the series oracle (F.26) of exp([A B; 0 0]Ts) = [Φ Γ; 0 I].
  Mat Aug = Mat::Zero(3 * n, 3 * n);
  Aug.topLeftCorner(2 * n, 2 * n) = lin[3].sys.A;
  Aug.topRightCorner(2 * n, n) = lin[3].sys.B;
  const Mat E = expmSeries(Aug * Ts, 60);
  EXPECT_TRUE(MatNear(d.Phi[3], E.topLeftCorner(2 * n, 2 * n), 1e-12));
  EXPECT_TRUE(MatNear(d.Gamma[3], E.topRightCorner(2 * n, n), 1e-12));
  std::vector<Mat> Phi(d.Phi.begin(), d.Phi.end() - 1), Gam(d.Gamma.begin(), d.Gamma.end() - 1);
  const auto lq = dlqrFinite(Phi, Gam, {Mat::Identity(2 * n, 2 * n)}, {Mat::Identity(n, n)},
                             10 * Mat::Identity(2 * n, 2 * n), T);
  ASSERT_EQ(lq.K.size(), size_t(T));
  EXPECT_EQ(lq.K[0].rows(), n);
  EXPECT_EQ(lq.K[0].cols(), 2 * n);
  EXPECT_TRUE(lq.P[0].allFinite());
}

TEST(Linearise, BadInputs) {
  const Robot robot = loadRobot("planar2r");
  EXPECT_THROW(linearise(robot, VecX::Zero(3), VecX::Zero(2), VecX::Zero(2)), Error);
  EXPECT_THROW(lineariseAlongTrajectory(robot, {VecX::Zero(2)}, {}, {}), Error);
}

}  // namespace
}  // namespace trajkit::control


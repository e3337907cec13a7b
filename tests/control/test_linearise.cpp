// Linearised robot dynamics: Jet Jacobians against central differences of forwardDynamics;
// the voltage-input model against the book's single-joint formulas (5.32), (5.34) and against
// central differences of the coupled motor + arm model.
// spec/40 T-03 (linearisation): the Jet A, B of (5.179)/(5.182) against central differences
// (Puma560/Planar2R/AtRest...MatchesFiniteDifferences, VoltageInputMatchesFiniteDifferencesOfTheCoupledModel).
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
using test::ThrowsError;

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
  // The nonlinear error decays as the linear closed loop predicts: slowest mode e^{αt}.
  const double alpha = eigenvalues(lin.sys.A - lin.sys.B * K).real().maxCoeff();
  ASSERT_LT(alpha, 0.0);
  EXPECT_LT((x - lin.x0).norm(), 10 * 0.05 * std::sqrt(2.0) * std::exp(alpha * 10.0));
  EXPECT_LT((x - lin.x0).norm(), 1e-5);
}

// At an equilibrium q̈ = 0 exactly: the derivatives must survive the Cholesky solve (Eigen 3.4
// drops those of components whose value is exactly zero; forwardDynamics<Jet> avoids it).
TEST(Linearise, AtRestMatchesFiniteDifferences) {
  for (const char* name : {"puma560", "planar2r"}) {
    const Robot robot = loadRobot(name);
    const int n = robot.dof();
    VecX q0(n);
    for (int i = 0; i < n; ++i) q0[i] = 0.3 - 0.17 * i;
    DynamicsOptions noCoulomb;  // the Coulomb jump at q̇ = 0 has no derivative
    noCoulomb.friction = false;
    const auto lin = lineariseAtRest(robot, q0, noCoulomb);
    EXPECT_EQ(lin.f0.norm(), 0.0) << name;
    Mat Afd(2 * n, 2 * n);
    Afd.setZero();
    Afd.topRightCorner(n, n).setIdentity();
    for (int j = 0; j < 2 * n; ++j) {
      VecX qp = q0, qm = q0, dp = VecX::Zero(n), dm = VecX::Zero(n);
      const double h = 1e-6;
      if (j < n) { qp[j] += h; qm[j] -= h; } else { dp[j - n] += h; dm[j - n] -= h; }
      Afd.block(n, j, n, 1) = (forwardDynamics(robot, qp, dp, lin.u0, noCoulomb) -
                               forwardDynamics(robot, qm, dm, lin.u0, noCoulomb)) / (2 * h);
    }
    EXPECT_TRUE(MatNear(lin.sys.A, Afd, 1e-6)) << name;
  }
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

/// One revolute joint about z (gravity along z: no gravity torque), link inertia D about the
/// axis, DC motor with gear ν.
Robot motorJoint(double D, double L) {
  Robot r;
  r.name = "motor_joint";
  DHJoint j;
  j.a = 0.5;
  r.joints.push_back(j);
  LinkInertia link;
  link.mass = 2.0;
  link.com = Vec3(-0.25, 0, 0);  // m·0.25² = 0.125 about the axis from the point mass
  link.inertia = Mat3::Zero();
  link.inertia(2, 2) = D - 0.125;
  r.links.push_back(link);
  Actuator a;
  a.Jm = 3e-4;
  a.G = 50;
  a.B = 2e-4;
  a.Kt = 0.06;
  a.Ke = 0.055;
  a.R = 1.2;
  a.L = L;
  r.actuators.push_back(a);
  return r;
}

TEST(Linearise, VoltageInputReproducesTheSingleJointMotorModel) {
  const double D = 0.4;
  const Robot r = motorJoint(D, 0.0);
  const Actuator& a = r.actuators[0];
  const auto lin = lineariseAtRest(r, VecX::Constant(1, 0.3), {}, LinearisationInput::Voltage);
  ASSERT_EQ(lin.sys.A.rows(), 2);
  EXPECT_TRUE(lin.currentJoints.empty());
  // (5.24), (5.25) with f_g = 0, then (5.34)–(5.35): q̈ = −(fR + c₁c₂)/(Θ*R) q̇ + c₂/(Θ*νR) u.
  const double thetaStar = a.Jm + D / (a.G * a.G), f = a.B;
  EXPECT_NEAR(lin.sys.A(1, 1), -(f * a.R + a.Ke * a.Kt) / (thetaStar * a.R), 1e-12);
  EXPECT_NEAR(lin.sys.B(1, 0), a.Kt / (thetaStar * a.G * a.R), 1e-12);
  EXPECT_EQ(lin.sys.A(1, 0), 0.0);
  EXPECT_LT(lin.u0.norm(), 1e-15);  // no gravity torque to hold
}

TEST(Linearise, VoltageInputWithInductanceHasTheTransferFunction532) {
  const double D = 0.4;
  const Robot r = motorJoint(D, 2.5e-3);
  const Actuator& a = r.actuators[0];
  const auto lin = lineariseAtRest(r, VecX::Zero(1), {}, LinearisationInput::Voltage);
  ASSERT_EQ(lin.sys.A.rows(), 3);
  ASSERT_EQ(lin.currentJoints, std::vector<int>{0});
  const double thetaStar = a.Jm + D / (a.G * a.G), f = a.B;
  for (const Complex s : {Complex(0.3, 1.0), Complex(2.0, -0.5), Complex(-40.0, 90.0)}) {
    const CMat W = lin.sys.C.cast<Complex>() *
                   (s * CMat::Identity(3, 3) - lin.sys.A.cast<Complex>()).inverse() * lin.sys.B.cast<Complex>();
    // (5.32) W₁(s) = c₂ / (c₁c₂ + (R + sL)(f + Θ*s)) · 1/(ν s)
    const Complex W1 = a.Kt / (a.Ke * a.Kt + (a.R + s * a.L) * (f + thetaStar * s)) / (a.G * s);
    EXPECT_LT(std::abs(W(0, 0) - W1), 1e-12 * std::abs(W1)) << s;
  }
}

TEST(Linearise, VoltageInputMatchesFiniteDifferencesOfTheCoupledModel) {
  Robot robot = loadRobot("puma560");
  const int n = robot.dof();
  for (int i = 0; i < n; ++i) {  // joints 1, 3, 5 resistive (L = 0), 2, 4, 6 inductive
    Actuator& a = robot.actuators[size_t(i)];
    a.Kt = 0.2 + 0.01 * i;
    a.Ke = 0.19 + 0.01 * i;
    a.R = 1.6 - 0.1 * i;
    a.L = i % 2 ? 4e-3 : 0.0;
  }
  VecX q(n), qd(n), u(n);
  q << 0.1, -0.6, 0.4, 0.2, -0.5, 0.3;
  qd << 0.3, 0.4, -0.5, 0.35, 0.25, -0.45;  // away from the Coulomb jumps
  u << 2.0, -1.5, 0.7, 0.4, -0.3, 0.2;
  const auto lin = linearise(robot, q, qd, u, {}, LinearisationInput::Voltage);
  ASSERT_EQ(lin.currentJoints, (std::vector<int>{1, 3, 5}));
  const int N = 2 * n + 3;
  // The coupled model written out on its own: x = [q; q̇; i₂, i₄, i₆].
  auto rhs = [&](const Vec& x, const Vec& v) {
    VecX tau(n);
    Vec d(N);
    for (int i = 0, c = 0; i < n; ++i) {
      const Actuator& a = robot.actuators[size_t(i)];
      if (a.L > 0) {
        const double cur = x[2 * n + c];
        tau[i] = a.G * a.Kt * cur;
        d[2 * n + c++] = (v[i] - a.R * cur - a.Ke * a.G * x[n + i]) / a.L;
      } else {
        tau[i] = a.G * a.Kt * (v[i] - a.Ke * a.G * x[n + i]) / a.R;
      }
    }
    d.head(n) = x.segment(n, n);
    d.segment(n, n) = forwardDynamics(robot, VecX(x.head(n)), VecX(x.segment(n, n)), tau);
    return d;
  };
  EXPECT_LT(rhs(lin.x0, lin.u0).tail(3).norm(), 1e-12);  // i₀ at the circuit's equilibrium
  EXPECT_TRUE(MatNear(lin.f0, rhs(lin.x0, lin.u0), 1e-12));
  Mat Afd(N, N), Bfd(N, n);
  for (int j = 0; j < N; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(lin.x0[j]));
    Vec xp = lin.x0, xm = lin.x0;
    xp[j] += h;
    xm[j] -= h;
    Afd.col(j) = (rhs(xp, lin.u0) - rhs(xm, lin.u0)) / (2 * h);
  }
  for (int j = 0; j < n; ++j) {
    Vec up = lin.u0, um = lin.u0;
    up[j] += 1e-6;
    um[j] -= 1e-6;
    Bfd.col(j) = (rhs(lin.x0, up) - rhs(lin.x0, um)) / 2e-6;
  }
  EXPECT_TRUE(MatNear(lin.sys.A, Afd, 1e-5));
  EXPECT_TRUE(MatNear(lin.sys.B, Bfd, 1e-6));
  // At rest: the holding voltages give back τ₀ = g(q₀).
  const auto rest = lineariseAtRest(robot, q, {}, LinearisationInput::Voltage);
  EXPECT_LT(rest.f0.norm(), 1e-9);
  EXPECT_TRUE(MatNear(rest.u0, motorVoltage(robot, VecX::Zero(n), rnea(robot, q, VecX(VecX::Zero(n)), VecX(VecX::Zero(n)))), 1e-12));
}

TEST(Linearise, BadInputs) {
  EXPECT_TRUE(ThrowsError([] { linearise(loadRobot("planar2r"), VecX::Zero(2), VecX::Zero(2), VecX::Zero(2), {},
                                         LinearisationInput::Voltage); },
                          ErrorKind::BadInput, "joint 1 has none"));
  const Robot robot = loadRobot("planar2r");
  EXPECT_THROW(linearise(robot, VecX::Zero(3), VecX::Zero(2), VecX::Zero(2)), Error);
  EXPECT_THROW(lineariseAlongTrajectory(robot, {VecX::Zero(2)}, {}, {}), Error);
}

}  // namespace
}  // namespace trajkit::control


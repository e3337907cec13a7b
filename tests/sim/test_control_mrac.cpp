// Model-reference adaptive control (Nicosia–Tomei, spec/40 §4.1): T-26 (the corrected Lyapunov
// matrix (7.19)) and T-27 (the 1-DOF MRAC with the (7.16) gains, and its divergence with the
// printed, negated P_L).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "control_test_setup.hpp"
#include "trajkit/control/mrac.hpp"
#include "trajkit/core/error.hpp"

namespace trajkit {
namespace {

// The numeric solution of P A + Aᵀ P = −R by the Kronecker form, independent of (7.19).
MatX lyapunovByKronecker(const MatX& A, const MatX& R) {
  const Eigen::Index n = A.rows();
  const MatX I = MatX::Identity(n, n);
  MatX K(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) K.block(i * n, j * n, n, n) = A(j, i) * I + (i == j ? MatX(A.transpose()) : MatX::Zero(n, n));
  const VecX p = K.fullPivLu().solve(-Eigen::Map<const VecX>(R.data(), n * n));
  return Eigen::Map<const MatX>(p.data(), n, n);
}

TEST(Mrac, T26LyapunovMatrixCorrected) {
  const VecX A1 = Eigen::Vector2d(-4, -9), A2 = Eigen::Vector2d(-4, -6), R1 = Eigen::Vector2d(1, 2), R4 = Eigen::Vector2d(3, 1);
  const MatX P = mracLyapunovMatrix(A1, A2, R1, R4);
  MatX expected(4, 4);
  expected << 2.125, 0, 0.125, 0, 0, 1.583333333333, 0, 0.111111111111, 0.125, 0, 0.40625, 0, 0, 0.111111111111, 0,
      0.101851851852;
  EXPECT_LT((P - expected).cwiseAbs().maxCoeff(), 1e-12);
  MatX AM = MatX::Zero(4, 4);  // (7.8): [[0, I], [A_M1, A_M2]]
  AM.topRightCorner(2, 2).setIdentity();
  AM.bottomLeftCorner(2, 2) = A1.asDiagonal();
  AM.bottomRightCorner(2, 2) = A2.asDiagonal();
  VecX r(4);
  r << R1, R4;
  const MatX Rstar = r.asDiagonal();
  EXPECT_LT((P * AM + AM.transpose() * P + Rstar).cwiseAbs().maxCoeff(), 1e-14);  // (7.15)
  EXPECT_LT((P - lyapunovByKronecker(AM, Rstar)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatX>(P).eigenvalues().minCoeff(), 0);
  EXPECT_LT(Eigen::SelfAdjointEigenSolver<MatX>(-P).eigenvalues().maxCoeff(), 0);  // the printed signs
  EXPECT_LT((mracLyapunovMatrix(VecX::Constant(1, -1), VecX::Constant(1, -1), VecX::Ones(1), VecX::Ones(1)) -
             (MatX(2, 2) << 1.5, 0.5, 0.5, 1).finished()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_THROW(mracLyapunovMatrix(VecX::Constant(1, 1), VecX::Constant(1, -1), VecX::Ones(1), VecX::Ones(1)), Error);
}

// T-27's plant 0.5 q̈ + 0.2 q̇ + 3 cos q = u: one revolute link, gravity −y, m g l = 3, H = 0.5,
// viscous friction 0.2 (G = 1).
Robot t27Plant() {
  Robot r;
  r.name = "mrac_t27";
  r.joints.resize(1);
  LinkInertia link;
  link.mass = 3 / 9.81;
  link.com = Vec3(1, 0, 0);
  link.inertia = Mat3::Zero();
  link.inertia(2, 2) = 0.5 - link.mass;
  r.links = {link};
  Actuator a;
  a.B = 0.2;
  r.actuators = {a};
  r.gravity = Vec3(0, -9.81, 0);
  return r;
}

Reference t27Reference() {
  return Reference(1, [](double t, VecX& q, VecX& qd, VecX& qdd) {
    q[0] = 0.5 * std::sin(t);
    qd[0] = 0.5 * std::cos(t);
    qdd[0] = -0.5 * std::sin(t);
  }, 10);
}

SimulationOptions t27Options() {
  SimulationOptions o = ctltest::rk4(10, 1e-4, 1e-4);  // sampled at 1e-4 s
  o.log_period = 0.01;
  return o;
}

MracGains t27Gains() {
  std::vector<VecX> configurations;
  for (int k = 0; k <= 360; ++k) configurations.push_back(VecX::Constant(1, -M_PI + k * M_PI / 180));
  const MracGainBounds b = mracGainBounds(t27Plant(), configurations);
  MracGains g;
  g.P_L = mracLyapunovMatrix(VecX::Constant(1, -1), VecX::Constant(1, -1), VecX::Ones(1), VecX::Ones(1));  // case (ii), R* = I
  g.k_u = 1.2 * b.k_u;
  g.k_d1 = 1.2 * b.k_d1;
  g.k_d2 = 0;
  g.k_d3 = 1.2 * b.k_d3;
  return g;
}

TEST(Mrac, T27GainBounds) {
  const MracGains g = t27Gains();
  EXPECT_NEAR(g.k_u, 1.2 * 3 * 0.5 * std::sqrt(3.0), 1e-12);  // 3.1177
  EXPECT_NEAR(g.k_u, 3.1177, 1e-4);
  EXPECT_NEAR(g.k_d1, 0.24, 1e-12);  // 1.2 · 0.5 · ‖2·[0, 0.2]‖
  EXPECT_NEAR(g.k_d3, 3.6, 1e-12);   // 1.2 · 0.5 · 2·3
}

double errorNorm(const SimulationResult& r, Eigen::Index k) {
  const double t = r.log.t[k];
  return std::hypot(0.5 * std::sin(t) - r.log.q(k, 0), 0.5 * std::cos(t) - r.log.qd(k, 0));
}

double errorAt(const SimulationResult& r, double t) {
  Eigen::Index k = 0;
  while (k + 1 < r.log.size() && r.log.t[k] < t - 1e-9) ++k;
  return errorNorm(r, k);
}

TEST(Mrac, T27ConvergesWithTheCorrectedLyapunovMatrix) {
  MracNicosiaTomei mrac(1, t27Reference(), t27Gains());
  SimulationInput in;
  in.q0 = VecX::Constant(1, 0.3);
  in.qd0 = VecX::Zero(1);
  const SimulationResult r = simulate(t27Plant(), mrac, in, t27Options());
  ASSERT_TRUE(r.ok()) << r.message;
  const double e2 = errorAt(r, 2), e5 = errorAt(r, 5), e10 = errorAt(r, 10);
  RecordProperty("e2", std::to_string(e2));
  RecordProperty("e5", std::to_string(e5));
  RecordProperty("e10", std::to_string(e10));
  // spec: ≈ 0.117 / 0.025 / 8.9e-4 at 2 / 5 / 10 s; here 0.1168 / 0.0252 / 1.1e-3 with δ = 1e-5
  // (the last value falls with δ: 2.0e-3 at δ = 1e-3)
  EXPECT_LE(e10, 2e-3);
  EXPECT_GT(e2, e5);
  EXPECT_GT(e5, e10);
  EXPECT_NEAR(e2, 0.117, 2e-3);
  EXPECT_NEAR(e5, 0.025, 2e-3);
}

TEST(Mrac, T27DivergesWithThePrintedLyapunovMatrix) {
  MracGains g = t27Gains();
  g.P_L = -g.P_L;  // the printed (7.19)
  MracNicosiaTomei mrac(1, t27Reference(), g);
  SimulationInput in;
  in.q0 = VecX::Constant(1, 0.3);
  in.qd0 = VecX::Zero(1);
  const SimulationResult r = simulate(t27Plant(), mrac, in, t27Options());
  bool diverged = !r.ok();
  for (Eigen::Index k = 0; k < r.log.size() && !diverged; ++k)
    diverged = !std::isfinite(errorNorm(r, k)) || errorNorm(r, k) > 10;
  EXPECT_TRUE(diverged);
}

TEST(Mrac, RejectsInconsistentGains) {
  MracGains g = t27Gains();
  EXPECT_THROW(MracNicosiaTomei(2, t27Reference(), g), Error);
  g.delta = 0;
  EXPECT_THROW(MracNicosiaTomei(1, t27Reference(), g), Error);
}

}  // namespace
}  // namespace trajkit

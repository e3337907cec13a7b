// Model-reference adaptive control (Nicosia–Tomei, spec/40 §4.1): T-26 (the corrected Lyapunov
// matrix (7.19)) and T-27 (the 1-DOF MRAC with the (7.16) gains, and its divergence with the
// printed, negated P_L); the sampled layer δ the unit-vector law needs on a robot whose lightest
// joint is mostly rotor (puma560 joint 5).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "control_test_setup.hpp"
#include "sim_test_robots.hpp"
#include "trajkit/control/mrac.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/regressor.hpp"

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

// The puma560 move of problems/control/puma560_mrac (the quintic of
// data/trajectories/puma560_quintic.csv in closed form): rest to rest in 1 s, then held.
Reference pumaQuintic(double duration) {
  return Reference(6, [](double t, VecX& q, VecX& qd, VecX& qdd) {
    VecX q0(6), dq(6);
    q0 << 0, -M_PI / 4, M_PI / 2, 0, 0.5, 0;
    dq << 1, M_PI / 4 - 0.2, 1.2 - M_PI / 2, 0.8, -0.8, 1.5;
    const double s = std::clamp(t, 0.0, 1.0);
    q = q0 + dq * (s * s * s * (10 - 15 * s + 6 * s * s));
    qd = dq * (t < 1 ? 30 * s * s * (1 - s) * (1 - s) : 0.0);
    qdd = dq * (t < 1 ? 60 * s * (1 - s) * (1 - 2 * s) : 0.0);
  }, duration);
}

struct PumaMrac {
  Robot plant = simtest::puma560();
  Robot model;
  Reference ref = pumaQuintic(1.5);
  MracGains g;
  SimulationOptions o = ctltest::rk4(1.5, 1e-4, 1e-4);
  PumaMrac() {
    VecX p = dynamicParameters(plant);  // model_estimate {scale: 0.8}: links and rotors at 80 %
    p.head(kLinkParameterCount * 6) *= 0.8;
    for (int i = 0; i < 6; ++i) p[kLinkParameterCount * 6 + kActuatorParameterCount * i] *= 0.8;
    model = withDynamicParameters(plant, p);
    std::vector<VecX> configurations;
    VecX qa(6), qda(6), qdda(6);
    for (int k = 0; k <= 150; ++k) {
      ref.evaluate(k * 0.01, qa, qda, qdda);
      configurations.push_back(qa);
    }
    const MracGainBounds b = mracGainBounds(model, configurations);  // (7.16) × 1.2
    g.P_L = mracLyapunovMatrix(VecX::Constant(6, -1), VecX::Constant(6, -1), VecX::Ones(6), VecX::Ones(6));
    g.k_u = 1.2 * b.k_u;
    g.k_d1 = 1.2 * b.k_d1;
    g.k_d3 = 1.2 * b.k_d3;
    o.dynamics.friction = false;
    o.log_period = 1e-4;  // every control instant
  }
  SimulationResult run(double delta, double k_i) const {
    MracGains gd = g;
    gd.delta = delta;
    gd.k_i = k_i;
    MracNicosiaTomei mrac(6, ref, gd);
    SimulationInput in;
    VecX qa(6), qda(6), qdda(6);
    ref.evaluate(0, qa, qda, qdda);
    in.q0 = qa;
    in.qd0 = qda;
    return simulate(plant, mrac, in, o);
  }
  double maxError(const SimulationResult& r, int j) const {
    double e = 0;
    VecX qa(6), qda(6), qdda(6);
    for (Eigen::Index k = 0; k < r.log.size(); ++k) {
      ref.evaluate(r.log.t[k], qa, qda, qdda);
      e = std::max(e, std::abs(qa[j] - r.log.q(k, j)));
    }
    return e;
  }
  // Fraction of the control instants in [0.1, 0.9] s at which τ_j changes sign.
  static double signFlips(const SimulationResult& r, int j) {
    int flips = 0, count = 0;
    for (Eigen::Index k = 1; k < r.log.size(); ++k)
      if (r.log.t[k] > 0.1 && r.log.t[k] < 0.9) {
        ++count;
        flips += r.log.tau(k, j) * r.log.tau(k - 1, j) < 0;
      }
    return static_cast<double>(flips) / count;
  }
};

TEST(Mrac, SampledLayerOfTheT27Plant) {
  const MracGains g = t27Gains();
  const MracSampledLayer l = mracSampledLayer(t27Plant(), t27Reference(), g, 1e-4, 0, 10, 1000);
  EXPECT_NEAR(l.min_eig_H, 0.5, 1e-12);  // H = 0.5 everywhere
  // M = k_u‖(0, 0, q̈_a)‖ + k_d1‖(q̇_a², q̇_a)‖ + k_d3 on the path: between its values at q̇_a = 0
  // (|q̈_a| = 0.5) and at |q̇_a| = 0.5 plus k_u·0.5
  const double Mq = g.k_u * 0.5 + g.k_d3, Mv = g.k_d1 * std::hypot(0.25, 0.5);
  EXPECT_GE(l.max_magnitude, Mq - 1e-9);
  EXPECT_LE(l.max_magnitude, Mq + Mv);
  EXPECT_DOUBLE_EQ(l.delta_min, 1e-4 * l.max_magnitude * 1.0 / 0.5);  // J4 = 1 for R* = I
  EXPECT_THROW(mracSampledLayer(t27Plant(), t27Reference(), g, 0, 0, 10), Error);
}

// The law sampled at 10 kHz on puma560 with the (7.16) gains: with δ = 1e-5 joint 5 (H55 ≈ 0.17 kg·m²,
// almost all of it the rotor's G²Jm; the smallest eigenvalue of H) falls into a period-2 cycle, τ5 = ±M ≈ ±9000 N·m
// every other sample, whose mean is zero whatever joint 5's error: it lags by 0.4 rad. With
// δ ≥ delta_min and the integral term of (7.17) every joint tracks to
// 2e-3 rad and the torques are the robot's own (|τ5| < 1 N·m).
TEST(Mrac, Puma560NeedsTheSampledLayer) {
  const PumaMrac p;
  const MracSampledLayer l = mracSampledLayer(p.model, p.ref, p.g, p.o.control_period, 0, 1.5);
  RecordProperty("delta_min", std::to_string(l.delta_min));
  EXPECT_GT(l.delta_min, 1.0);

  const SimulationResult bad = p.run(1e-5, 0);  // the last session's set-up
  ASSERT_TRUE(bad.ok()) << bad.message;
  EXPECT_GT(PumaMrac::signFlips(bad, 4), 0.9);
  EXPECT_GT(bad.log.tau.col(4).cwiseAbs().maxCoeff(), 1000);
  EXPECT_GT(p.maxError(bad, 4), 0.1);

  // k_i of (7.17) holds gravity, which the layer's linear part M/δ cannot at rest (0.54 rad sag of
  // joint 2 without it). With δ = 1e-5 and this k_i joint 5 lags only 0.014 rad, but still chatters ±9000 N·m.
  const SimulationResult good = p.run(l.delta_min, 20000);
  ASSERT_TRUE(good.ok()) << good.message;
  for (int j = 0; j < 6; ++j) {
    EXPECT_LT(p.maxError(good, j), 2e-3) << "joint " << j + 1;
    EXPECT_LT(PumaMrac::signFlips(good, j), 0.01) << "joint " << j + 1;
  }
  EXPECT_LT(good.log.tau.col(4).cwiseAbs().maxCoeff(), 1.0);
  EXPECT_LT(good.log.tau.cwiseAbs().maxCoeff(), 40.0);  // joint 2 under gravity: 36 N·m
}

TEST(Mrac, RejectsInconsistentGains) {
  MracGains g = t27Gains();
  EXPECT_THROW(MracNicosiaTomei(2, t27Reference(), g), Error);
  g.delta = 0;
  EXPECT_THROW(MracNicosiaTomei(1, t27Reference(), g), Error);
}

}  // namespace
}  // namespace trajkit

// Finite-horizon, time-varying LQ tracking (sim/lq_tracking.hpp) on the nonlinear robot:
// tracking from the reference (ZOH-limited, first order in Ts), recovery from a perturbed start,
// the LTV cost prediction x₀ᵀP₀x₀ against the cost of the nonlinear run (second-order
// agreement), time-varying against constant gains, the Riccati recursion by hand, the long-
// horizon limit (dlqr), and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "sim_test_robots.hpp"
#include "trajkit/control/c2d.hpp"
#include "trajkit/control/linearise.hpp"
#include "trajkit/control/lqr.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/rnea.hpp"
#include "trajkit/sim/lq_tracking.hpp"

namespace trajkit {
namespace {

constexpr double kDeg = M_PI / 180;

DynamicsOptions noFriction() {
  DynamicsOptions o;
  o.friction = false;
  return o;
}

LqTrackingOptions designOptions() {
  LqTrackingOptions o;
  o.dynamics = noFriction();
  return o;
}

LqTrackingRunOptions runOptions() {
  LqTrackingRunOptions o;
  o.plant = noFriction();
  return o;
}

/// Minimum-jerk rest-to-rest motion qa → qb in T (s(τ) = 10τ³ − 15τ⁴ + 6τ⁵), sampled at Ts on
/// [0, T] (T a multiple of Ts): smooth, with q̈ continuous, zero velocity and acceleration at the ends.
LqTrackingReference minimumJerk(const VecX& qa, const VecX& qb, double T, double Ts) {
  const int N = static_cast<int>(std::lround(T / Ts));
  const Eigen::Index n = qa.size();
  LqTrackingReference r;
  r.t.resize(N + 1);
  r.q.resize(N + 1, n);
  r.qd.resize(N + 1, n);
  r.qdd.resize(N + 1, n);
  const VecX dq = qb - qa;
  for (int k = 0; k <= N; ++k) {
    const double t = k * Ts, s = t / T;
    const double p = s * s * s * (10 - 15 * s + 6 * s * s);
    const double v = 30 * s * s * (1 - s) * (1 - s) / T;
    const double a = 60 * s * (1 - s) * (1 - 2 * s) / (T * T);
    r.t[k] = t;
    r.q.row(k) = (qa + p * dq).transpose();
    r.qd.row(k) = (v * dq).transpose();
    r.qdd.row(k) = (a * dq).transpose();
  }
  return r;
}

struct Case {
  Robot robot;
  VecX qa, qb;
  MatX Q, R;
};

Case planarCase() {
  Case c;
  c.robot = simtest::planar2r();
  c.qa = Eigen::Vector2d(10 * kDeg, 20 * kDeg);
  c.qb = Eigen::Vector2d(100 * kDeg, -60 * kDeg);
  c.Q = Eigen::Vector4d(1000, 1000, 10, 10).asDiagonal();
  c.R = 0.01 * MatX::Identity(2, 2);
  return c;
}

Case pumaCase() {
  Case c;
  c.robot = simtest::puma560();
  c.qa.resize(6);
  c.qb.resize(6);
  c.qa << 0, -45 * kDeg, 90 * kDeg, 0, 30 * kDeg, 0;
  c.qb << 70 * kDeg, -10 * kDeg, 30 * kDeg, 40 * kDeg, 70 * kDeg, 30 * kDeg;
  VecX qd(12), rd(6);
  qd << 1000, 1000, 1000, 1000, 1000, 1000, 10, 10, 10, 1, 1, 1;
  rd << 0.01, 0.01, 0.01, 0.1, 0.1, 0.1;
  c.Q = qd.asDiagonal();
  c.R = rd.asDiagonal();
  return c;
}

LqTrackingDesign design(const Case& c, double T, double Ts, const MatX& QN) {
  return designLqTracking(c.robot, minimumJerk(c.qa, c.qb, T, Ts), Ts, c.Q, c.R, QN, designOptions());
}
/// With the default terminal weight: the stationary DARE solution at the end point.
LqTrackingDesign design(const Case& c, double T, double Ts) { return design(c, T, Ts, MatX()); }

LqTrackingRun run(const Case& c, const LqTrackingDesign& d, const VecX& dq0) {
  return runLqTracking(c.robot, d, d.q_ref.row(0).transpose() + dq0, d.qd_ref.row(0).transpose(), runOptions());
}

/// Cost of the difference between a perturbed and the nominal run (same controller): what the
/// LTV model predicts as x₀ᵀP₀x₀ (the ZOH error of the nominal run cancels).
double differenceCost(const LqTrackingDesign& d, const LqTrackingRun& p, const LqTrackingRun& nom) {
  double J = 0;
  for (std::size_t k = 0; k < p.log.size(); ++k) {
    const VecX e = p.log[k].error - nom.log[k].error, u = p.log[k].du - nom.log[k].du;
    J += e.dot(d.Q * e) + u.dot(d.R * u);
  }
  const VecX eN = p.final_error - nom.final_error;
  return J + eN.dot(d.QN * eN);
}

// (1) On the reference with the exact feedforward, the closed loop tracks with an error that
// only the zero-order hold causes: small, and first order in Ts.
TEST(LqTracking, OnReferenceErrorIsZohLimitedAndFirstOrderInTs) {
  for (const Case& c : {planarCase(), pumaCase()}) {
    const VecX zero = VecX::Zero(c.qa.size());
    const LqTrackingDesign d1 = design(c, 1.5, 0.005), d2 = design(c, 1.5, 0.0025);
    const LqTrackingRun r1 = run(c, d1, zero), r2 = run(c, d2, zero);
    std::cout << "[ " << c.robot.name << " ] on-reference max |q - q_ref|: Ts = 5 ms " << r1.max_position_error
              << " rad, Ts = 2.5 ms " << r2.max_position_error << " rad, ratio "
              << r1.max_position_error / r2.max_position_error << "\n";
    EXPECT_LT(r1.max_position_error, 1e-3);
    EXPECT_GT(r1.max_position_error / r2.max_position_error, 1.8);  // ~linear or faster
    EXPECT_EQ(static_cast<int>(r1.log.size()), d1.steps());
    EXPECT_EQ(d1.coulomb_kink_samples, 0);
    // The feedforward is the exact inverse dynamics of the reference sample.
    const int k = d1.steps() / 3;
    const VecX tau = rnea<double>(c.robot, VecX(d1.q_ref.row(k).transpose()), VecX(d1.qd_ref.row(k).transpose()),
                                  VecX(d1.qdd_ref.row(k).transpose()), noFriction());
    EXPECT_LT((tau - d1.tau_ff.row(k).transpose()).norm(), 1e-12 * (1 + tau.norm()));
  }
}

// (2) From a perturbed start the error decays to < 1 % of the perturbation, and the LTV
// prediction x₀ᵀP₀x₀ matches the nonlinear run's cost to second order in the perturbation.
TEST(LqTracking, PerturbedStartRecoversAndCostMatchesPrediction) {
  for (const Case& c : {planarCase(), pumaCase()}) {
    const Eigen::Index n = c.qa.size();
    const LqTrackingDesign d = design(c, 1.5, 0.005);
    const LqTrackingRun nom = run(c, d, VecX::Zero(n));
    const LqTrackingRun big = run(c, d, VecX::Constant(n, 3 * kDeg));
    std::cout << "[ " << c.robot.name << " ] 3 deg start: final max |q - q_ref| " << big.final_position_error
              << " rad (" << 100 * big.final_position_error / (3 * kDeg) << " % of 3 deg)\n";
    EXPECT_LT(big.final_position_error, 0.01 * 3 * kDeg);
    double previous = 1e9;
    for (double deg : {2.0, 0.5, 0.125}) {
      const LqTrackingRun p = run(c, d, VecX::Constant(n, deg * kDeg));
      const double Jd = differenceCost(d, p, nom);
      const double rel = std::abs(Jd - p.predicted_cost) / p.predicted_cost;
      const double relRaw = std::abs(p.cost - p.predicted_cost) / p.predicted_cost;
      std::cout << "[ " << c.robot.name << " ] " << deg << " deg: predicted x0'P0x0 = " << p.predicted_cost
                << ", nonlinear (minus nominal run) " << Jd << " rel.diff " << rel << "; raw cost " << p.cost
                << " rel.diff " << relRaw << "\n";
      if (deg == 0.5) {
        EXPECT_LT(rel, 0.03);
      }
      EXPECT_LT(rel, previous);  // improves as the perturbation shrinks
      previous = rel;
    }
  }
}

// (3) On a fast motion the time-varying gains track better than one constant gain (dlqr at the
// start configuration) with the same feedforward, from a perturbed start. Moderate weights
// (R × 100) so that the model, not sheer gain, decides.
TEST(LqTracking, TimeVaryingGainsBeatConstantGainOnFastMotion) {
  for (int which = 0; which < 2; ++which) {
    Case c = which == 0 ? planarCase() : pumaCase();
    const Eigen::Index n = c.qa.size();
    double T = 0.8;
    if (which == 0) {  // stretched → folded elbow: the inertia changes several-fold
      c.qa = Eigen::Vector2d(0, 0);
      c.qb = Eigen::Vector2d(120 * kDeg, 150 * kDeg);
    } else {  // a large, fast puma motion (shoulder and elbow through the gravity-loaded range)
      c.qa << 0, -90 * kDeg, 0, 0, 30 * kDeg, 0;
      c.qb << 90 * kDeg, 0, 170 * kDeg, 40 * kDeg, 70 * kDeg, 30 * kDeg;
      T = 0.5;
    }
    c.R *= 100;
    const LqTrackingDesign d = design(c, T, 0.005);
    LqTrackingDesign constant = d;
    const control::LqrResult lq = control::dlqr(d.Phi.front(), d.Gamma.front(), c.Q, c.R);
    for (MatX& K : constant.K) K = lq.K;
    const VecX dq0 = VecX::Constant(n, 3 * kDeg);
    const LqTrackingRun tv = run(c, d, dq0), cg = run(c, constant, dq0);
    auto rms = [n](const LqTrackingRun& r) {
      double s = 0;
      for (const LqTrackingSample& x : r.log) s += x.error.head(n).squaredNorm();
      return std::sqrt(s / static_cast<double>(r.log.size() * n));
    };
    std::cout << "[ " << c.robot.name << " fast " << T << " s, 3 deg start ] time-varying: rms " << rms(tv)
              << " rad, max " << tv.max_position_error << ", final " << tv.final_position_error << ", cost " << tv.cost
              << "; constant dlqr(q_start): rms " << rms(cg) << " rad, max " << cg.max_position_error << ", final "
              << cg.final_position_error << ", cost " << cg.cost << "\n";
    EXPECT_LT(rms(tv), 0.95 * rms(cg));
    EXPECT_LT(tv.final_position_error, 0.8 * cg.final_position_error);
    EXPECT_LT(tv.cost, 0.9 * cg.cost);
  }
}

// (4) The gains are the Riccati recursion (G.37)–(G.41) evaluated by hand, and with a long
// horizon on a constant model (rest) K_0 tends to the stationary dlqr gain.
TEST(LqTracking, GainsAreTheRiccatiRecursionAndTendToDlqr) {
  const Case c = pumaCase();
  const LqTrackingDesign d = design(c, 1.0, 0.005);
  const int N = d.steps();
  auto rel = [](const MatX& a, const MatX& b) { return (a - b).norm() / b.norm(); };
  // Φ_k, Γ_k are the ZOH discretisation of the linearisation at sample k.
  {
    const int k = N / 2;
    const control::RobotLinearisation lin =
        control::linearise(c.robot, d.q_ref.row(k).transpose(), d.qd_ref.row(k).transpose(),
                           d.tau_ff.row(k).transpose(), noFriction());
    const control::Discretization dz = control::c2d(lin.sys.A, lin.sys.B, d.Ts);
    EXPECT_LT(rel(d.Phi[k], dz.Phi), 1e-14);
    EXPECT_LT(rel(d.Gamma[k], dz.Gamma), 1e-14);
  }
  {  // the default terminal weight is the stationary DARE solution of the final sample's model
    const control::RobotLinearisation lin = control::linearise(
        c.robot, d.q_ref.row(N).transpose(), d.qd_ref.row(N).transpose(), d.tau_ff.row(N).transpose(), noFriction());
    const control::Discretization dz = control::c2d(lin.sys.A, lin.sys.B, d.Ts);
    EXPECT_LT(rel(d.QN, control::dlqr(dz.Phi, dz.Gamma, c.Q, c.R).S), 1e-12);
    EXPECT_LT(rel(d.P.back(), d.QN), 1e-15);
  }
  MatX P = d.QN;
  for (int k = N - 1; k >= N - 2; --k) {  // from P_N = Q_N, by hand
    const MatX& A = d.Phi[k];
    const MatX& B = d.Gamma[k];
    const MatX K = (d.R + B.transpose() * P * B).ldlt().solve(B.transpose() * P * A);
    P = d.Q + A.transpose() * P * A - A.transpose() * P * B * K;  // (G.37)
    EXPECT_LT(rel(d.K[k], K), 1e-10) << "k = " << k;
    EXPECT_LT(rel(d.P[k], P), 1e-10) << "k = " << k;
  }
  for (int k : {0, N / 2}) {  // one step from the design's own P_{k+1}
    const MatX& A = d.Phi[k];
    const MatX& B = d.Gamma[k];
    const MatX& Pn = d.P[k + 1];
    const MatX K = (d.R + B.transpose() * Pn * B).ldlt().solve(B.transpose() * Pn * A);
    EXPECT_LT(rel(d.K[k], K), 1e-10) << "k = " << k;
    EXPECT_LT(rel(d.P[k], d.Q + A.transpose() * Pn * A - A.transpose() * Pn * B * K), 1e-10) << "k = " << k;
  }
  // Constant model: the robot resting at qa for 3 s (600 steps).
  const LqTrackingDesign rest = designLqTracking(c.robot, minimumJerk(c.qa, c.qa, 3.0, 0.005), 0.005, c.Q, c.R,
                                                 MatX::Zero(12, 12), designOptions());
  const control::LqrResult lq = control::dlqr(rest.Phi.front(), rest.Gamma.front(), c.Q, c.R);
  const double e0 = rel(rest.K.front(), lq.K), eEnd = rel(rest.K.back(), lq.K);
  std::cout << "[ puma560 rest, 600 steps ] |K_0 - K_dlqr|/|K_dlqr| = " << e0 << " (K_{N-1}: " << eEnd << ")\n";
  EXPECT_LT(e0, 1e-8);
  EXPECT_LT(rel(rest.P.front(), lq.S), 1e-8);
  EXPECT_GT(eEnd, 1e-2);  // the horizon end is far from stationary
}

void expectBadInput(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "expected BadInput containing '" << fragment << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(e.message().find(fragment), std::string::npos) << e.message();
  }
}

// (5) Bad input is rejected with messages that say what was expected.
TEST(LqTracking, BadInput) {
  const Case c = planarCase();
  const double Ts = 0.005;
  const LqTrackingReference ref = minimumJerk(c.qa, c.qb, 0.1, Ts);
  auto des = [&](const LqTrackingReference& r, double ts, const MatX& Q, const MatX& R, const MatX& QN) {
    designLqTracking(c.robot, r, ts, Q, R, QN, designOptions());
  };
  expectBadInput([&] { des(ref, 0.0, c.Q, c.R, c.Q); }, "Ts must be finite and > 0");
  expectBadInput([&] { des(ref, -Ts, c.Q, c.R, c.Q); }, "Ts must be finite and > 0");
  expectBadInput([&] { des(ref, 0.004, c.Q, c.R, c.Q); }, "spaced by Ts");
  expectBadInput([&] { des(LqTrackingReference{}, Ts, c.Q, c.R, c.Q); }, "at least 2 samples");
  LqTrackingReference wrong = ref;
  wrong.qd = MatX::Zero(ref.qd.rows(), 3);
  expectBadInput([&] { des(wrong, Ts, c.Q, c.R, c.Q); }, "reference.qd must be");
  wrong = ref;
  wrong.q(2, 1) = std::nan("");
  expectBadInput([&] { des(wrong, Ts, c.Q, c.R, c.Q); }, "reference.q must be finite");
  expectBadInput([&] { des(ref, Ts, MatX::Identity(3, 3), c.R, c.Q); }, "state weight Q");
  MatX notPsd = c.Q;
  notPsd(0, 0) = -1;
  expectBadInput([&] { des(ref, Ts, notPsd, c.R, c.Q); }, "positive semidefinite");
  expectBadInput([&] { des(ref, Ts, c.Q, c.R, notPsd); }, "terminal weight QN");
  MatX notSym = c.Q;
  notSym(0, 1) = 1;
  expectBadInput([&] { des(ref, Ts, notSym, c.R, c.Q); }, "symmetric");
  expectBadInput([&] { des(ref, Ts, c.Q, MatX::Zero(2, 2), c.Q); }, "positive definite");
  expectBadInput([&] { des(ref, Ts, c.Q, MatX::Identity(3, 3), c.Q); }, "torque weight R");

  const LqTrackingDesign d = designLqTracking(c.robot, ref, Ts, c.Q, c.R, c.Q, designOptions());
  expectBadInput([&] { LqTrackingController bad{LqTrackingDesign{}}; }, "empty or inconsistent");
  LqTrackingController ctrl(d);
  VecX tau(2);
  expectBadInput([&] { ctrl.compute(0.0025, c.qa, VecX::Zero(2), tau); }, "not a sample instant");
  expectBadInput([&] { ctrl.compute(0.0, VecX::Zero(3), VecX::Zero(3), tau); }, "the state has 3 joints");
  expectBadInput([&] { runLqTracking(simtest::puma560(), d, c.qa, VecX::Zero(2)); }, "the design is for 2 joints");
  // After the horizon the controller holds the last reference and gain.
  ctrl.compute(d.t[d.steps()] + 10 * Ts, d.q_ref.row(d.steps()).transpose(), d.qd_ref.row(d.steps()).transpose(),
               tau);
  EXPECT_EQ(ctrl.log().back().k, d.steps());
  EXPECT_LT((tau - d.tau_ff.row(d.steps()).transpose()).norm(), 1e-12);
}

}  // namespace
}  // namespace trajkit

// Slotine–Li adaptive control in joint space (spec/40 §4.3, T-28).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "trajkit/core/error.hpp"

#include "control_test_setup.hpp"
#include "trajkit/sim/signal_recorder.hpp"
#include "trajkit/control/slotine_li.hpp"
#include "trajkit/dynamics/coriolis.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/regressor.hpp"
#include "trajkit/dynamics/rnea.hpp"
#include "trajkit/io/robot_file.hpp"

namespace trajkit {
namespace {

// τ = Y(q, q̇, q̇_r, q̈_r) α equals H q̈_r + C(q, q̇) q̇_r + g with the Christoffel C (T-28 "also",
// T-01), on REF-ARM2 and on the puma560 with its rotors.
TEST(SlotineLi, RegressorEqualsTheChristoffelForm) {
  for (const Robot& robot : {ctltest::refArm2(), loadRobot("puma560")}) {
    const int n = robot.dof();
    DynamicsOptions terms;
    terms.friction = false;
    std::srand(7);
    for (int trial = 0; trial < 5; ++trial) {
      const VecX q = VecX::Random(n), qd = VecX::Random(n), zd = VecX::Random(n), zdd = VecX::Random(n);
      DynamicsWorkspace ws(robot);
      RegressorScratch scratch;
      MatX Y(n, parameterCount(robot));
      slotineLiRegressor(robot, q, qd, zd, zdd, ws, scratch, Y, terms);
      const VecX lhs = Y * dynamicParameters(robot);
      const MatX H = crba<double>(robot, q, terms);
      const MatX C = computeCoriolisMatrix<double>(robot, q, qd, terms);
      const VecX rhs = H * zdd + C * zd + computeGravity<double>(robot, q);
      EXPECT_LE((lhs - rhs).cwiseAbs().maxCoeff(), 1e-10 * (1 + rhs.cwiseAbs().maxCoeff())) << robot.name;
    }
  }
}

struct T28 {
  Robot arm = ctltest::refArm2();
  Reference ref = ctltest::sinCos(1, 2, 20);
  SlotineLiGains gains() const {
    SlotineLiGains g;
    g.Lambda = VecX::Constant(2, 5);
    g.KP = VecX::Zero(2);
    g.KD = VecX::Constant(2, 20);
    g.Gamma = VecX::Constant(parameterCount(arm), 1.0);
    return g;
  }
  Robot halfModel() const { return withDynamicParameters(arm, 0.5 * dynamicParameters(arm)); }
  SimulationInput start() const {
    SimulationInput in;
    in.q0 = Eigen::Vector2d(0.2, 1 - 0.1);
    in.qd0 = Eigen::Vector2d(1, 0);
    return in;
  }
};

// V (7.28) along the run with the plant's parameters.
VecX lyapunov(const T28& s, const SlotineLiJoint& c, const SimulationResult& r, const std::vector<VecX>& sig) {
  const VecX alpha = dynamicParameters(s.arm);
  const SlotineLiGains& g = c.gains();
  VecX V(static_cast<Eigen::Index>(sig.size()));
  for (std::size_t k = 0; k < sig.size(); ++k) {
    const VecX sv = sig[k].head(2), at = alpha - sig[k].tail(alpha.size());
    const MatX H = crba<double>(s.arm, VecX(r.log.q.row(static_cast<Eigen::Index>(k)).transpose()));
    V[static_cast<Eigen::Index>(k)] = 0.5 * sv.dot(H * sv) + 0.5 * at.dot(g.Gamma.cwiseProduct(at));
  }
  return V;
}

// T-28 with the standard parameters: V non-increasing up to the sampling error, the error
// converges, and under the persistently exciting sin/cos reference the torque prediction of α̂
// converges to the plant's (the identifiable part of α̂ → α).
TEST(SlotineLi, LyapunovDecreasesAndTrackingConvergesT28) {
  const T28 s;
  SlotineLiJoint c(s.halfModel(), s.ref, s.gains());
  SignalRecorder rec(c);
  const SimulationResult r = simulate(s.arm, rec, s.start(), ctltest::rk4(20, 1e-3, 1e-3));
  ASSERT_TRUE(r.ok()) << r.message;
  const VecX V = lyapunov(s, c, r, rec.rows());
  double maxInc = 0;
  for (Eigen::Index k = 1; k < V.size(); ++k) maxInc = std::max(maxInc, V[k] - V[k - 1]);
  EXPECT_LE(maxInc, 1e-4 * V[0]);  // sampled at 1 ms: non-increasing up to O(T_s²) per step
  EXPECT_LT(V[V.size() - 1], V[0]);  // (parameters outside Y's range never move: V keeps their part)
  VecX a(2), ad(2), add(2);
  s.ref.evaluate(20, a, ad, add);
  EXPECT_LE((a - r.q_final).cwiseAbs().maxCoeff(), 1e-2);
  // Prediction error of the estimate along the last second vs the first.
  DynamicsWorkspace ws(s.arm);
  RegressorScratch scratch;
  MatX Y(2, parameterCount(s.arm));
  const VecX alpha = dynamicParameters(s.arm);
  auto predictionError = [&](double from, double to) {
    double worst = 0;
    for (Eigen::Index k = 0; k < r.log.size() - 1; ++k) {
      if (r.log.t[k] < from || r.log.t[k] > to) continue;
      s.ref.evaluate(r.log.t[k], a, ad, add);
      slotineLiRegressor(s.arm, a, ad, ad, add, ws, scratch, Y);
      worst = std::max(worst, (Y * (rec.rows()[static_cast<std::size_t>(k)].tail(alpha.size()) - alpha)).cwiseAbs().maxCoeff());
    }
    return worst;
  };
  EXPECT_LT(predictionError(19, 20), 0.5 * predictionError(0, 1));
}

}  // namespace
}  // namespace trajkit

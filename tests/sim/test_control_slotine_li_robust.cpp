// Slotine–Li with the robust term and the adaptation dead zone (spec/40 §4.3, (7.40)–(7.46), T-30):
// an unmodelled Coulomb friction (outside the regressor, a disturbance d with |d_i| ≤ d̂_i) is
// dominated by k_i sat(s_i/φ_i) with k_i = d̂_i + η_i (7.42a); s enters the layer |s_i| ≤ φ_i and
// stays there, and α̂ is frozen while it is inside.
#include <gtest/gtest.h>

#include "control_test_setup.hpp"
#include "trajkit/control/slotine_li.hpp"
#include "trajkit/dynamics/regressor.hpp"
#include "trajkit/sim/signal_recorder.hpp"

namespace trajkit {
namespace {

constexpr double kFriction = 2.0;  // N·m on the link side, both joints

struct T30 {
  Robot plant = withCoulombFriction(ctltest::refArm2());
  Robot model = ctltest::refArm2();  // exact rigid-body parameters, no friction
  Reference ref = ctltest::sinCos(1, 2, 20);
  static Robot withCoulombFriction(Robot r) {
    for (Actuator& a : r.actuators) {
      a.Tc_pos = kFriction / std::abs(a.G);
      a.Tc_neg = -kFriction / std::abs(a.G);
    }
    return r;
  }
  SlotineLiGains gains(double k) const {
    SlotineLiGains g;
    g.Lambda = VecX::Constant(2, 5);
    g.KP = VecX::Zero(2);
    g.KD = VecX::Constant(2, 20);
    g.Gamma = VecX::Constant(parameterCount(model), 1.0);
    g.k = VecX::Constant(2, k);
    g.phi = VecX::Constant(2, 0.02);
    g.dead_zone = true;
    return g;
  }
  SimulationInput start() const {
    SimulationInput in;
    in.q0 = Eigen::Vector2d(0.2, 1 - 0.1);
    in.qd0 = Eigen::Vector2d(1, 0);
    return in;
  }
};

struct RobustRun {
  SimulationResult result;
  std::vector<VecX> signals;  // s (2), ∫e (2), α̂
};

RobustRun run(const T30& s, double k) {
  SlotineLiJoint c(s.model, s.ref, s.gains(k));
  SignalRecorder rec(c);
  RobustRun out{simulate(s.plant, rec, s.start(), ctltest::rk4(10, 1e-3, 1e-3)), rec.rows()};
  return out;
}

TEST(SlotineLiRobust, T30SlidingVariableEntersTheLayerAndStays) {
  const T30 s;
  const RobustRun r = run(s, kFriction + 0.5);  // k_i = d̂_i + η_i, η_i = 0.5
  ASSERT_TRUE(r.result.ok()) << r.result.message;
  const double phi = 0.02;
  std::size_t entered = r.signals.size();
  for (std::size_t k = 0; k < r.signals.size(); ++k)
    if (r.signals[k].head(2).cwiseAbs().maxCoeff() <= phi) {
      entered = k;
      break;
    }
  ASSERT_LT(entered, r.signals.size()) << "s never reached the layer";
  EXPECT_LT(r.result.log.t[static_cast<Eigen::Index>(entered)], 0.5);
  // Once the transient of α̂ has settled (2 s) s stays at the layer: the estimate frozen inside it
  // leaves an error Y α̃ that only the adaptation at the edge removes, so s rides the edge and
  // overshoots it by the 1 ms sampling (0.0232 at most here).
  double worst = 0;
  for (std::size_t k = 0; k < r.signals.size(); ++k)
    if (r.result.log.t[static_cast<Eigen::Index>(k)] >= 2) worst = std::max(worst, r.signals[k].head(2).cwiseAbs().maxCoeff());
  EXPECT_LE(worst, phi * 1.25);
  // Inside the layer the dead zone freezes the estimate exactly.
  int frozen = 0;
  for (std::size_t k = entered + 1; k < r.signals.size(); ++k)
    if (r.signals[k - 1].head(2).cwiseAbs().maxCoeff() <= phi) {
      EXPECT_EQ(r.signals[k].tail(parameterCount(s.model)), r.signals[k - 1].tail(parameterCount(s.model))) << "sample " << k;
      ++frozen;
    }
  EXPECT_GT(frozen, 1000);
}

TEST(SlotineLiRobust, T30WithoutTheRobustTermTheFrictionPushesSOutOfTheLayer) {
  const T30 s;
  const RobustRun r = run(s, 0.0);
  ASSERT_TRUE(r.result.ok()) << r.result.message;
  double worstLate = 0;
  for (std::size_t k = 0; k < r.signals.size(); ++k)
    if (r.result.log.t[static_cast<Eigen::Index>(k)] > 5) worstLate = std::max(worstLate, r.signals[k].head(2).cwiseAbs().maxCoeff());
  EXPECT_GT(worstLate, 2 * 0.02);
}

}  // namespace
}  // namespace trajkit

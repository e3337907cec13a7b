// SISO variable-structure control (spec/40 §2.3.1–2.3.4): T-11 (reaching time (5.101)), T-12
// (constant boundary layer), T-13 (time-varying layer (5.148)) on the plant of Example 5.2, and
// the 1-DOF robot form SlidingSiso in the closed-loop simulator.
#include <gtest/gtest.h>

#include <cmath>

#include "control_test_setup.hpp"
#include "sim_test_robots.hpp"
#include "trajkit/control/sliding_siso.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/sim/signal_recorder.hpp"

namespace trajkit {
namespace {

// T-11…T-13: ÿ = −a(t)ẏ² cos 3y + u, a = 1.5 + 0.5 sin t; f̂ = −1.5ẏ² cos 3y,
// F = 0.5ẏ²|cos 3y|; y_a = sin(πt/2); λ = 20; sampled at T_s = 1e-4 s (zero-order hold),
// the plant by one RK4 step per sample.
struct Example52Run {
  std::vector<double> t, s, phi, e, ed;
};

Example52Run runExample52(SisoSlidingLaw& law, double y0, double yd0, double duration) {
  const double Ts = 1e-4, w = M_PI / 2;
  auto f = [](double t, double y, double yd) { return -(1.5 + 0.5 * std::sin(t)) * yd * yd * std::cos(3 * y); };
  auto fhat = [](double y, double yd) { return -1.5 * yd * yd * std::cos(3 * y); };
  auto bound = [](double y, double yd) { return 0.5 * yd * yd * std::abs(std::cos(3 * y)); };
  Example52Run run;
  double y = y0, yd = yd0;
  const int steps = static_cast<int>(std::lround(duration / Ts));
  SisoSlidingOutput out;
  for (int k = 0; k <= steps; ++k) {
    const double t = k * Ts;
    SisoSlidingInput in;
    in.t = t;
    in.y = y;
    in.yd = yd;
    in.ya = std::sin(w * t);
    in.yda = w * std::cos(w * t);
    in.ydda = -w * w * std::sin(w * t);
    in.f_hat = fhat(y, yd);
    in.F = bound(y, yd);
    in.f_hat_a = fhat(in.ya, in.yda);
    in.F_a = bound(in.ya, in.yda);
    law.compute(in, out);
    run.t.push_back(t);
    run.s.push_back(out.s);
    run.phi.push_back(out.phi);
    run.e.push_back(in.ya - y);
    run.ed.push_back(in.yda - yd);
    const double u = out.u;
    auto rhs = [&](double tt, double a, double b, double& da, double& db) {
      da = b;
      db = f(tt, a, b) + u;
    };
    double k1a, k1b, k2a, k2b, k3a, k3b, k4a, k4b;
    rhs(t, y, yd, k1a, k1b);
    rhs(t + Ts / 2, y + Ts / 2 * k1a, yd + Ts / 2 * k1b, k2a, k2b);
    rhs(t + Ts / 2, y + Ts / 2 * k2a, yd + Ts / 2 * k2b, k3a, k3b);
    rhs(t + Ts, y + Ts * k3a, yd + Ts * k3b, k4a, k4b);
    y += Ts / 6 * (k1a + 2 * k2a + 2 * k3a + k4a);
    yd += Ts / 6 * (k1b + 2 * k2b + 2 * k3b + k4b);
  }
  return run;
}

// T-11: the sign law (5.105) with k = F + η (5.111) reaches s = 0 within |s(0)|/η (5.101),
// and |s| falls at least at the rate η before.
TEST(SlidingSiso, ReachingTimeT11) {
  SisoSlidingOptions o;
  o.lambda = 20;
  o.eta = 5;
  SisoSlidingLaw law(o);
  const Example52Run r = runExample52(law, 0.5, 0, 3);
  const double s0 = M_PI / 2 - 10;
  EXPECT_NEAR(r.s[0], s0, 1e-12);
  const double bound = std::abs(s0) / 5;
  EXPECT_NEAR(bound, 1.68584, 1e-5);
  std::size_t reach = r.t.size();
  for (std::size_t k = 0; k < r.t.size() && reach == r.t.size(); ++k)
    if (std::abs(r.s[k]) < 1e-2) reach = k;
  ASSERT_LT(reach, r.t.size());
  EXPECT_LE(r.t[reach], bound + 2e-4);
  EXPECT_NEAR(r.t[reach], 1.6564, 2e-3);  // the spec prototype's reaching time
  for (std::size_t k = 0; k < reach; ++k) EXPECT_LE(std::abs(r.s[k]), std::abs(s0) - 5 * r.t[k] + 1e-3) << r.t[k];
  // After reaching, the sampled sign law chatters in a thin band about s = 0.
  double after = 0;
  for (std::size_t k = reach; k < r.t.size(); ++k) after = std::max(after, std::abs(r.s[k]));
  EXPECT_LE(after, 1e-2);
}

// T-12: u = û + k sat(s/φ), φ = 0.1, η = 0.1, starting on the trajectory: s stays in the layer
// and the error within its precision ε = φ/λ, |ỹ̇| ≤ 2φ (5.139)–(5.140).
TEST(SlidingSiso, ConstantBoundaryLayerT12) {
  SisoSlidingOptions o;
  o.lambda = 20;
  o.eta = 0.1;
  o.phi = 0.1;
  SisoSlidingLaw law(o);
  const Example52Run r = runExample52(law, 0, M_PI / 2, 4);
  double maxS = 0, maxE = 0, maxEd = 0;
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    maxS = std::max(maxS, std::abs(r.s[k]));
    maxE = std::max(maxE, std::abs(r.e[k]));
    maxEd = std::max(maxEd, std::abs(r.ed[k]));
  }
  EXPECT_LE(maxS, 0.1);
  EXPECT_LE(maxE, 0.1 / 20);
  EXPECT_LE(maxEd, 2 * 0.1);
  // The spec prototype's values [0.081], [0.00396], [0.029].
  EXPECT_NEAR(maxS, 0.081, 0.002);
  EXPECT_NEAR(maxE, 0.00396, 1e-4);
  EXPECT_NEAR(maxEd, 0.029, 1e-3);
}

// T-13: φ̇ + λφ = k(x_a) (5.148), φ(0) = k(x_a(0))/λ, k̃ = k − φ̇ (5.143): |s| ≤ φ(t) always.
TEST(SlidingSiso, TimeVaryingBoundaryLayerT13) {
  SisoSlidingOptions o;
  o.lambda = 20;
  o.eta = 0.1;
  o.phi_mode = BoundaryLayerMode::Balance;
  SisoSlidingLaw law(o);
  const Example52Run r = runExample52(law, 0, M_PI / 2, 4);
  // k(x_a(0)) = 0.5 (π/2)² + η.
  EXPECT_NEAR(r.phi[0], (0.5 * M_PI * M_PI / 4 + 0.1) / 20, 1e-15);
  double maxRatio = 0, phiMin = 1e9, phiMax = 0;
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    maxRatio = std::max(maxRatio, std::abs(r.s[k]) / r.phi[k]);
    phiMin = std::min(phiMin, r.phi[k]);
    phiMax = std::max(phiMax, r.phi[k]);
  }
  EXPECT_LE(maxRatio, 1.0);
  EXPECT_NEAR(maxRatio, 0.863, 0.01);
  EXPECT_NEAR(phiMin, 0.00536, 5e-5);
  EXPECT_NEAR(phiMax, 0.0667, 5e-5);
}

// Uncertain gain (5.118)–(5.131): with b̂ = sqrt(b_min b_max) and k from (5.127), a plant whose
// true gain is at either bound still reaches the surface within |s(0)|/η.
TEST(SlidingSiso, UncertainGainReachesWithinTheBound) {
  for (double b : {0.5, 2.0}) {
    SisoSlidingOptions o;
    o.lambda = 5;
    o.eta = 2;
    o.b_min = 0.5;
    o.b_max = 2.0;
    SisoSlidingLaw law(o);
    EXPECT_DOUBLE_EQ(law.bHat(), 1.0);
    EXPECT_DOUBLE_EQ(law.beta(), 2.0);
    // ÿ = −2ẏ + b u (f̂ = −2ẏ exact: F = 0), y_a = 0, y(0) = 1.
    double y = 1, yd = 0, s0 = 0, reach = -1;
    const double Ts = 1e-4;
    SisoSlidingOutput out;
    for (int k = 0; k < 40000 && reach < 0; ++k) {
      SisoSlidingInput in;
      in.t = k * Ts;
      in.y = y;
      in.yd = yd;
      in.f_hat = -2 * yd;
      law.compute(in, out);
      if (k == 0) s0 = out.s;
      if (std::abs(out.s) < 1e-2) reach = in.t;
      const double ydd = -2 * yd + b * out.u;  // explicit Euler is enough at this step
      y += Ts * yd;
      yd += Ts * ydd;
    }
    ASSERT_GT(reach, 0) << b;
    EXPECT_LE(reach, std::abs(s0) / 2 + 2 * Ts) << b;
  }
}

TEST(SlidingSiso, RejectsBadOptions) {
  SisoSlidingOptions o;
  o.lambda = 1;
  EXPECT_THROW(SisoSlidingLaw{o}, Error);  // eta = 0
  o.eta = 1;
  o.b_min = 2;
  o.b_max = 1;
  EXPECT_THROW(SisoSlidingLaw{o}, Error);
  o.b_max = 3;
  EXPECT_NO_THROW(SisoSlidingLaw{o});
  const Robot arm = ctltest::refArm2();
  EXPECT_THROW(SlidingSiso(arm, ctltest::sinCos(1, 1, 1), o, {}), Error);  // two joints
}

// The robot form on a pendulum whose controller model is 20 % light and has no friction:
// f − f̂ = −(h − ĥ·H/Ĥ)/H is bounded by F, so the time-varying layer holds |s| ≤ φ(t) and the
// error its precision |q̃| ≤ φ/λ (matched start on the reference).
TEST(SlidingSiso, PendulumStaysInTheTimeVaryingLayer) {
  simtest::Pendulum plant;
  plant.B = 0.3;
  simtest::Pendulum light = plant;
  light.m *= 0.8;
  light.B = 0;
  const Robot robot = plant.robot();
  const Reference ref(1, [](double t, VecX& q, VecX& qd, VecX& qdd) {
    q << -M_PI / 2 + 0.8 * std::sin(2 * t);
    qd << 1.6 * std::cos(2 * t);
    qdd << -3.2 * std::sin(2 * t);
  }, 4);
  SisoSlidingOptions o;
  o.lambda = 15;
  o.eta = 0.5;
  o.phi_mode = BoundaryLayerMode::Balance;
  // |f − f̂| ≤ (m g l_c·0.2 + B·1.6·(1 + margin))/H on this motion, true H = m l²/3 and
  // Ĥ = 0.8 H: f̂ = −ĥ/Ĥ has the exact gravity term, f = −(m g l_c cos q + B q̇)/H.
  SlidingSisoBounds bounds;
  bounds.F = 0.3 * 2.0 / plant.pivotInertia();
  bounds.b_min = 0.9 / plant.pivotInertia();
  bounds.b_max = 1.0 / (0.8 * plant.pivotInertia()) * 1.05;
  SlidingSiso c(light.robot(), ref, o, bounds);
  EXPECT_NEAR(c.inertia(), 0.8 * plant.pivotInertia(), 1e-12);
  SignalRecorder rec(c);
  SimulationInput in;
  in.q0 = VecX::Constant(1, -M_PI / 2);
  in.qd0 = VecX::Constant(1, 1.6);
  const SimulationResult r = simulate(robot, rec, in, ctltest::rk4(4, 1e-3, 1e-4));
  ASSERT_TRUE(r.ok());
  double maxRatio = 0, maxE = 0;
  VecX a(1), ad(1), add(1);
  for (std::size_t k = 0; k < rec.rows().size(); ++k) {
    const VecX& sig = rec.rows()[k];
    maxRatio = std::max(maxRatio, std::abs(sig[0]) / sig[1]);
    ref.evaluate(r.log.t[static_cast<Eigen::Index>(k)], a, ad, add);
    maxE = std::max(maxE, std::abs(a[0] - r.log.q(static_cast<Eigen::Index>(k), 0)) / (sig[1] / o.lambda));
  }
  EXPECT_LE(maxRatio, 1.0);
  EXPECT_GT(maxRatio, 0.05);  // the model error is visible
  EXPECT_LE(maxE, 1.0);
}

}  // namespace
}  // namespace trajkit

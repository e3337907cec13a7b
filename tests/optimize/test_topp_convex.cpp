// The convex TOPP with Ipopt (spec/70 §O4.5) against the reachability solver on the same
// scheme and grid (T-P6) and the references of §O7; the interior handling at corners (T-P8).
#include <gtest/gtest.h>

#include <cmath>

#include "topp_cases.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/optimize/topp_trajectory.hpp"

using namespace topp_cases;

namespace {

/// T-P6: |ΔT|/T ≤ 1e-7 and max |Δb_k| ≤ 1e-6·max b between the two methods.
void expectMethodsAgree(const ToppProblem& p, double expected = NAN) {
  const ToppResult reach = solveToppReachability(p);
  const ToppResult cvx = solveToppConvex(p, toppSolverOptions());
  ASSERT_TRUE(reach.ok()) << reach.message;
  ASSERT_TRUE(cvx.ok()) << cvx.message;
  ASSERT_TRUE(cvx.convex.has_value());
  EXPECT_LE(std::abs(cvx.duration - reach.duration) / reach.duration, 1e-7) << cvx.duration << " vs " << reach.duration;
  double bmax = 0, db = 0;
  for (std::size_t k = 0; k < reach.b.size(); ++k) {
    bmax = std::max(bmax, reach.b[k]);
    db = std::max(db, std::abs(reach.b[k] - cvx.b[k]));
  }
  EXPECT_LE(db, 1e-6 * bmax);
  if (!std::isnan(expected)) {
    EXPECT_LE(std::abs(cvx.duration - expected) / expected, 1e-7) << cvx.duration;
  }
  EXPECT_LE(cvx.convex->iterations, 60);
}

}  // namespace

TEST(ToppConvex, RP1AllSchemes) {
  const Case c = lineVa();
  for (ToppScheme scheme : {ToppScheme::Midpoint, ToppScheme::Interpolation, ToppScheme::Collocation})
    expectMethodsAgree(c.with(100, scheme), 1.5);
  expectMethodsAgree(c.with(30, ToppScheme::Midpoint), 1.5005748836);
}

TEST(ToppConvex, RP2PendulumAndRP3RefArm2) {
  expectMethodsAgree(pendulumTopp().with(100, ToppScheme::Midpoint), 0.6620715583);
  expectMethodsAgree(pendulumTopp().with(100, ToppScheme::Interpolation), 0.6645627322);
  expectMethodsAgree(refArm2Topp().with(100, ToppScheme::Midpoint), 0.7248548618);
  expectMethodsAgree(refArm2Topp().with(100, ToppScheme::Collocation), 0.7239024943);
}

TEST(ToppConvex, RM1PumaLineAndSpline) {
  expectMethodsAgree(pumaLine().with(100, ToppScheme::Midpoint), 0.8168891);
  expectMethodsAgree(pumaSpline().with(100, ToppScheme::Interpolation), 0.8239512);
}

TEST(ToppConvex, CornerFixedToZeroWithoutNaN) {
  // T-P8: a 90° corner; b = 0 there is a fixed variable, every evaluation stays finite
  MatX w(3, 2);
  w << 0, 0, 1, 0, 1, 1;
  auto path = std::make_shared<PolylinePath>(w, std::vector<double>{0, 0.5, 1});
  ToppProblem p;
  p.path = path.get();
  p.limits.qd_max = vec({1, 1});
  p.limits.qdd_max = vec({2, 2});
  p.grid = breakpointGrid(*path, 200);
  const ToppResult r = solveToppConvex(p, toppSolverOptions());
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.b[100], 0.0);
  for (double b : r.b) EXPECT_TRUE(std::isfinite(b));
  EXPECT_NEAR(r.duration, 3.0, 3e-7);
  expectMethodsAgree(p);
}

TEST(ToppConvex, WarmStartFromHalfTheReachabilitySolution) {
  const Case c = refArm2Topp();  // owns the robot and path the problem points to
  const ToppProblem p = c.with(100, ToppScheme::Midpoint);
  const ToppResult reach = solveToppReachability(p);
  std::vector<double> half = reach.b;
  for (double& b : half) b *= 0.5;
  const ToppResult cvx = solveToppConvex(p, toppSolverOptions(), &half);
  ASSERT_TRUE(cvx.ok()) << cvx.message;
  EXPECT_LE(std::abs(cvx.duration - reach.duration) / reach.duration, 1e-7);
  std::vector<double> wrong(5, 0.1);
  EXPECT_THROW(solveToppConvex(p, toppSolverOptions(), &wrong), Error);
}

TEST(ToppConvex, InfeasibleEndSpeed) {
  // T-P9: τmax = 5 with sd_end = 3 — convex reports a failure status, exit 1
  Case c = pendulumTopp(5.0);
  c.problem.sd_end = 3;
  const ToppResult r = solveToppConvex(c.with(100, ToppScheme::Midpoint), toppSolverOptions());
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(exitCode(r.status), 1) << name(r.status);
  EXPECT_FALSE(r.message.empty());
}

namespace {

// §O4.3 energy-weighted TOPP, J = T + w_E ∫‖τ‖²_W dt (W = 1/τmax²): the trade-off is monotone
// (more weight: slower and less effort), w_E → 0 recovers the time optimum, and the discrete
// energy (midpoint torques) agrees with the quadrature of the sampled trajectory's torques.
TEST(ToppConvex, EnergyWeightedTradeOff) {
  const Case c = pumaLine();
  ToppProblem p = c.with(100, ToppScheme::Midpoint);
  const ToppResult t0 = solveToppConvex(p, toppSolverOptions());
  ASSERT_TRUE(t0.ok()) << t0.message;
  EXPECT_EQ(t0.energy, 0.0);
  std::vector<ToppResult> r;
  for (double w : {1e-4, 0.1, 1.0}) {
    p.w_energy = w;
    r.push_back(solveToppConvex(p, toppSolverOptions()));
    ASSERT_TRUE(r.back().ok()) << w << ": " << r.back().message;
  }
  EXPECT_NEAR(r[0].duration, t0.duration, 1e-6 * t0.duration);
  EXPECT_GT(r[1].duration, t0.duration * (1 + 1e-5));
  EXPECT_GT(r[2].duration, r[1].duration * (1 + 1e-3));
  EXPECT_LT(r[2].energy, r[1].energy);
  EXPECT_LT(r[1].energy, r[0].energy);
  const ToppTrajectory tr = sampleToppTrajectory(p, r[2], 1e-4);
  double E = 0;
  for (Eigen::Index k = 0; k + 1 < tr.size(); ++k) {
    double q0 = 0, q1 = 0;
    for (int i = 0; i < 6; ++i) {
      const double w = 1 / (p.limits.tau_max[i] * p.limits.tau_max[i]);
      q0 += w * tr.tau(k, i) * tr.tau(k, i), q1 += w * tr.tau(k + 1, i) * tr.tau(k + 1, i);
    }
    E += (tr.t[k + 1] - tr.t[k]) * (q0 + q1) / 2;
  }
  EXPECT_NEAR(r[2].energy, E, 5e-3 * E);
  p.w_energy = 0.1;
  EXPECT_THROW(solveToppReachability(p), Error);  // time-optimal only
}

}  // namespace

// TOPP by reachability analysis against the references of spec/70 §O7 / §O10 C: the R-P1
// trapezoid in closed form, the R-P2 pendulum and R-P3 REF-ARM2 tables for all three schemes,
// the R-M1 Puma values, feasibility of the returned b, the time law, corners, infeasibility.
#include <gtest/gtest.h>

#include <cmath>

#include <iomanip>

#include "topp_cases.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/rnea.hpp"
#include "trajkit/optimize/path_coefficients.hpp"
#include "trajkit/optimize/topp_trajectory.hpp"

using namespace topp_cases;

namespace {

ToppResult solve(const Case& c, int N, ToppScheme scheme) {
  const ToppProblem p = c.with(N, scheme);
  ToppResult r = solveToppReachability(p);
  EXPECT_EQ(r.status, Status::Optimal) << r.message;
  return r;
}

void expectRel(double value, double expected, double tol, const std::string& what) {
  EXPECT_LE(std::abs(value - expected) / std::abs(expected), tol) << what << ": " << std::setprecision(12) << value << " vs "
                                                                  << expected;
}

/// Every discrete row and bound holds for the returned b (T-P7).
void expectFeasible(const ToppProblem& p, const ToppResult& r, double tol) {
  const PathCoefficients pc = computePathCoefficients(p);
  const StageRows rows = buildStageRows(pc, p);
  double bmax = 0;
  for (double b : r.b) bmax = std::max(bmax, b);
  for (int k = 0; k < rows.intervals(); ++k)
    for (int j = rows.offset[k]; j < rows.offset[k + 1]; ++j) {
      const double v = rows.alpha[j] * r.b[k] + rows.beta[j] * r.b[k + 1];
      const double scale = std::max({1.0, std::abs(rows.alpha[j]) * bmax, std::abs(rows.beta[j]) * bmax});
      EXPECT_LE(v, rows.hi[j] + tol * scale) << "row " << j << " interval " << k;
      EXPECT_GE(v, rows.lo[j] - tol * scale) << "row " << j << " interval " << k;
    }
  for (std::size_t k = 0; k < r.b.size(); ++k) {
    EXPECT_GE(r.b[k], 0.0);
    EXPECT_LE(r.b[k], pc.b_max[k] * (1 + 1e-12));
  }
}

}  // namespace

TEST(ToppReachability, RP1TrapezoidClosedForm) {
  const Case c = lineVa();
  for (ToppScheme scheme : {ToppScheme::Midpoint, ToppScheme::Interpolation, ToppScheme::Collocation}) {
    expectRel(solve(c, 100, scheme).duration, 1.5, 1e-9, std::string("N = 100 ") + toString(scheme));
    expectRel(solve(c, 30, scheme).duration, 1.5005748836, 1e-9, std::string("N = 30 ") + toString(scheme));
    expectRel(solve(c, 101, scheme).duration, 1.5000369442, 1e-9, std::string("N = 101 ") + toString(scheme));
  }
  // Trapezoidal profile: |q̇1| = 1 on the cruise s ∈ [0.25, 0.75], |q̈1| = 2 outside.
  const ToppProblem p = c.with(100, ToppScheme::Midpoint);
  const ToppResult r = solveToppReachability(p);
  const ToppTrajectory tr = sampleToppTrajectory(p, r, 0.001);
  for (Eigen::Index i = 0; i < tr.size(); ++i) {
    const double s = tr.s[i];
    if (s > 0.2501 && s < 0.7499) {
      EXPECT_NEAR(std::abs(tr.qd(i, 0)), 1.0, 1e-9) << s;
      EXPECT_NEAR(tr.qdd(i, 0), 0.0, 1e-9) << s;
    } else if (s < 0.2499 || s > 0.7501) {
      EXPECT_NEAR(std::abs(tr.qdd(i, 0)), 2.0, 1e-9) << s;
    }
  }
  // The spec/30 joint planner needs 2.0 s between the same points: TOPP is faster.
  EXPECT_LT(r.duration, 2.0);
  expectFeasible(p, r, 1e-9);
}

TEST(ToppReachability, RP2PendulumTableAllSchemes) {
  const Case c = pendulumTopp();
  const int Ns[] = {50, 100, 200, 1000};
  const double mid[] = {0.6621072030, 0.6620715583, 0.6620589746, 0.6620558388};
  const double itp[] = {0.6671075526, 0.6645627322, 0.6633023160, 0.6623040795};
  const double col[] = {0.6572121416, 0.6596137740, 0.6608275730, 0.6618091593};
  for (int i = 0; i < 4; ++i) {
    expectRel(solve(c, Ns[i], ToppScheme::Midpoint).duration, mid[i], 1e-7, "midpoint N = " + std::to_string(Ns[i]));
    expectRel(solve(c, Ns[i], ToppScheme::Interpolation).duration, itp[i], 1e-7, "interpolation N = " + std::to_string(Ns[i]));
    expectRel(solve(c, Ns[i], ToppScheme::Collocation).duration, col[i], 1e-7, "collocation N = " + std::to_string(Ns[i]));
  }
  // Orders of convergence against T* = 0.662055738852 (T-P2).
  const double Tstar = 0.662055738852;
  const double e100 = solve(c, 100, ToppScheme::Midpoint).duration - Tstar, e200 = solve(c, 200, ToppScheme::Midpoint).duration - Tstar;
  EXPECT_LE(std::abs(e100) / Tstar, 3e-5);
  EXPECT_NEAR(e100 / e200, 4.9, 0.3);
  const double i100 = solve(c, 100, ToppScheme::Interpolation).duration - Tstar, i200 = solve(c, 200, ToppScheme::Interpolation).duration - Tstar;
  EXPECT_NEAR(i100 / i200, 2.0, 0.15);
  EXPECT_GT(i100, 0.0);
  EXPECT_LT(solve(c, 100, ToppScheme::Collocation).duration, Tstar);
  const ToppProblem p = c.with(100, ToppScheme::Interpolation);
  expectFeasible(p, solveToppReachability(p), 1e-9);
}

TEST(ToppReachability, RP3RefArm2Table) {
  const Case c = refArm2Topp();
  const int Ns[] = {50, 100, 200, 1000};
  const double mid[] = {0.7248870810, 0.7248548609, 0.7248781324, 0.7248941998};
  const double itp[] = {0.7275985764, 0.7262316513, 0.7255635427, 0.7250308443};
  const double col[] = {0.7230040912, 0.7239024943, 0.7243990627, 0.7247968127};
  for (int i = 0; i < 4; ++i) {
    expectRel(solve(c, Ns[i], ToppScheme::Midpoint).duration, mid[i], 1e-7, "midpoint N = " + std::to_string(Ns[i]));
    expectRel(solve(c, Ns[i], ToppScheme::Interpolation).duration, itp[i], 1e-7, "interpolation N = " + std::to_string(Ns[i]));
    expectRel(solve(c, Ns[i], ToppScheme::Collocation).duration, col[i], 1e-7, "collocation N = " + std::to_string(Ns[i]));
  }
  EXPECT_LE(std::abs(solve(c, 1000, ToppScheme::Midpoint).duration - 0.724896), 3e-6);
  const ToppProblem p = c.with(100, ToppScheme::Midpoint);
  expectFeasible(p, solveToppReachability(p), 1e-9);
}

TEST(ToppReachability, RM1PumaLineAndSpline) {
  const Case line = pumaLine(), spline = pumaSpline();
  expectRel(solve(line, 100, ToppScheme::Midpoint).duration, 0.8168891, 1e-6, "P1 midpoint 100");
  expectRel(solve(line, 100, ToppScheme::Interpolation).duration, 0.8175612, 1e-6, "P1 interpolation 100");
  expectRel(solve(line, 1000, ToppScheme::Midpoint).duration, 0.8166407, 1e-6, "P1 midpoint 1000");
  expectRel(solve(spline, 100, ToppScheme::Midpoint).duration, 0.8233670, 1e-6, "P2 midpoint 100");
  expectRel(solve(spline, 100, ToppScheme::Interpolation).duration, 0.8239512, 1e-6, "P2 interpolation 100");
  expectRel(solve(spline, 1000, ToppScheme::Interpolation).duration, 0.8233054, 1e-6, "P2 interpolation 1000");
}

TEST(ToppReachability, TimeLawAndSampledTrajectory) {
  const Case c = refArm2Topp();
  const ToppProblem p = c.with(60, ToppScheme::Midpoint);
  const ToppResult r = solveToppReachability(p);
  ASSERT_TRUE(r.ok());
  for (std::size_t k = 0; k + 1 < r.s.size(); ++k) {
    EXPECT_NEAR(r.t[k + 1] - r.t[k], 2 * (r.s[k + 1] - r.s[k]) / (std::sqrt(r.b[k]) + std::sqrt(r.b[k + 1])), 1e-15);
    EXPECT_NEAR(r.a[k], (r.b[k + 1] - r.b[k]) / (2 * (r.s[k + 1] - r.s[k])), 1e-9);
  }
  const ToppTrajectory tr = sampleToppTrajectory(p, r, 0.01);
  // every gridpoint time is a sample, where q reproduces q(s_k) (T-P7)
  VecX q, dq, ddq;
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    Eigen::Index i = 0;
    while (i < tr.size() && tr.t[i] != r.t[k]) ++i;
    ASSERT_LT(i, tr.size()) << "gridpoint " << k;
    p.path->eval(r.s[k], q, dq, ddq);
    EXPECT_LT((tr.q.row(i).transpose() - q).cwiseAbs().maxCoeff(), 1e-12);
  }
  // τ of the samples is the inverse dynamics of the sampled state
  for (Eigen::Index i = 0; i < tr.size(); i += 7) {
    const VecX tau = rnea<double>(*p.robot, VecX(tr.q.row(i).transpose()), VecX(tr.qd.row(i).transpose()),
                                  VecX(tr.qdd.row(i).transpose()), p.dynamics);  // REF-ARM2 has no rotors
    EXPECT_LT((tau - tr.tau.row(i).transpose()).cwiseAbs().maxCoeff(), 1e-10);
  }
  EXPECT_NEAR(tr.t[tr.size() - 1], r.duration, 1e-15);
  // Limit ratios: the midpoint scheme holds the velocity at the gridpoints exactly.
  const ToppLimitRatios lr = toppLimitRatios(p, r);
  EXPECT_LE(lr.qd_points.maxCoeff(), 1 + 1e-9);
  EXPECT_GE(lr.tau_points.maxCoeff(), 0.99);
  EXPECT_TRUE(std::isnan(lr.qdd_points[0]));  // no acceleration limit
}

TEST(ToppReachability, CoefficientsMatchInverseDynamics) {
  // T-P5: τ(s) = m a + c b + g equals ID(q, q′ṡ, q′s̈ + q″ṡ²) for (a, b ≥ 0), with the full
  // armature model (rnea's rotor couplings) and with the diagonal G²Jm of the references
  Case c = pumaSpline();
  for (Armature armature : {Armature::full, Armature::reflected}) {
    c.problem.dynamics.armature = armature;
    const ToppProblem p = c.with(20, ToppScheme::Interpolation);
    const PathCoefficients pc = computePathCoefficients(p);
    DynamicsWorkspace ws;
    for (int k = 0; k <= 20; k += 3) {
      for (auto [a, b] : {std::pair{0.7, 1.3}, std::pair{-2.0, 0.4}, std::pair{0.0, 0.0}}) {
        const VecX q = pc.grid.q.col(k), dq = pc.grid.dq.col(k), ddq = pc.grid.ddq.col(k);
        const VecX qd = dq * std::sqrt(b), qdd = dq * a + ddq * b;
        // reflected, the references' model, by hand: the rigid body plus G²Jm q̈ on each joint
        const bool reflected = armature == Armature::reflected;
        VecX tau = rnea<double>(*p.robot, q, qd, qdd, DynamicsOptions{true, reflected ? Armature::none : armature, false});
        if (reflected)
          for (int i = 0; i < 6; ++i) tau[i] += std::pow(p.robot->actuators[i].G, 2) * p.robot->actuators[i].Jm * qdd[i];
        const VecX lin = pc.grid.m.col(k) * a + pc.grid.c.col(k) * b + pc.grid.g.col(k);
        EXPECT_LT((tau - lin).cwiseAbs().maxCoeff(), 1e-10) << k;
      }
    }
  }
}

TEST(ToppReachability, PolylineCornersStop) {
  MatX w(3, 2);
  w << 0, 0, 1, 0, 1, 1;  // a 90° corner
  auto path = std::make_shared<PolylinePath>(w, std::vector<double>{0, 0.5, 1});
  ToppProblem p;
  p.path = path.get();
  p.limits.qd_max = vec({1, 1});
  p.limits.qdd_max = vec({2, 2});
  p.grid = uniformGrid(*path, 7);  // the corner is not a gridpoint
  EXPECT_THROW(solveToppReachability(p), Error);
  p.grid = breakpointGrid(*path, 200);  // 100 intervals per piece: the switches (s = 0.125, 0.375 of each) are gridpoints
  for (ToppScheme scheme : {ToppScheme::Midpoint, ToppScheme::Interpolation}) {
    p.scheme = scheme;
    const ToppResult r = solveToppReachability(p);
    ASSERT_TRUE(r.ok()) << r.message;
    const auto corner = std::find(r.s.begin(), r.s.end(), 0.5);
    ASSERT_NE(corner, r.s.end());
    EXPECT_EQ(r.b[corner - r.s.begin()], 0.0);
    // two rest-to-rest unit moves with v = 1, a = 2 (per joint, s-length 0.5 each): 2·1.5 s
    EXPECT_NEAR(r.duration, 3.0, 1e-9);
  }
}

TEST(ToppReachability, InfeasibleProblems) {
  // T-P9: gravity beyond the torque limit is bad input naming joint 1
  try {
    const Case c = pendulumTopp(4.0);
    solveToppReachability(c.with(100, ToppScheme::Midpoint));
    ADD_FAILURE() << "expected BadInput";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("joint 1"), std::string::npos) << e.what();
  }
  // τmax = 5 with sd_end = 3: the end speed is not reachable
  Case c = pendulumTopp(5.0);
  c.problem.sd_end = 3;
  const ToppResult r = solveToppReachability(c.with(100, ToppScheme::Midpoint));
  EXPECT_TRUE(r.status == Status::StartNotControllable || r.status == Status::Infeasible) << r.message;
  ASSERT_TRUE(r.failed_at.has_value());
  EXPECT_FALSE(r.message.empty());
  // limits of the wrong length / sign
  Case v = lineVa();
  v.problem.limits.qd_max = vec({1, 1, 1});
  EXPECT_THROW(solveToppReachability(v.with(10, ToppScheme::Midpoint)), Error);
  v.problem.limits.qd_max = vec({1, -1});
  EXPECT_THROW(solveToppReachability(v.with(10, ToppScheme::Midpoint)), Error);
}

namespace {

// The midpoint scheme bounds q̈ at the interval's midpoint and at both of its gridpoints
// (spec/70 §O4.4, trajkit's addition): with the midpoint rows alone the first and last
// intervals of a rest-to-rest clamped spline exceeded q̈max by 1.94–1.99× (q′(0) = 0 there, so
// q̈ = q′a + q″b at s_1 is twice its midpoint value). Sampled at 10 points per interval, every
// limit now holds within 0.2 % (the issue's target), and exactly at the gridpoints.
TEST(ToppReachability, MidpointHoldsAccelerationLimitsEverywhereOnARestToRestSpline) {
  const Case c = issueSpline();
  for (int K : {100, 200, 500}) {
    const ToppProblem p = c.with(K - 1, ToppScheme::Midpoint);
    const ToppResult r = solveToppReachability(p);
    ASSERT_EQ(r.status, Status::Optimal) << r.message;
    const ToppLimitRatios lr = toppLimitRatios(p, r);
    for (int i = 0; i < 6; ++i) {
      EXPECT_LE(lr.qdd_points[i], 1 + 1e-9) << "K " << K << " joint " << i + 1;
      EXPECT_LE(lr.qdd_between[i], 1.002) << "K " << K << " joint " << i + 1;
      EXPECT_LE(lr.qd_between[i], 1.002) << "K " << K << " joint " << i + 1;
    }
    // The gridpoint rows bind on this velocity/acceleration case: the durations are TOPP-RA's
    // (2.929308, 2.865729, 2.824742; interpolation scheme) to 2e-5, above the fine-grid 2.797434.
    const double toppra = K == 100 ? 2.929308 : K == 200 ? 2.865729 : 2.824742;
    EXPECT_NEAR(r.duration, toppra, 2e-5 * toppra) << K;
    EXPECT_GT(r.duration, 2.797434) << K;
  }
}

}  // namespace

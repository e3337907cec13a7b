// The continuity report (spec/30 §S10) on analytic cases: a quintic has no jump; a parabolic
// blend keeps q̇ continuous and steps q̈ by a₀; Paul's drive transform steps ω by
// 2|sin(ϑ/2)|·|φ̇| at +τ (§S8.3 [DER]); the coarse/fine scheme steps q̇ every coarse sample.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "trajkit/core/axis_angle.hpp"
#include "trajkit/planning/continuity.hpp"
#include "trajkit/planning/joint_planner.hpp"
#include "trajkit/planning/orientation.hpp"
#include "trajkit/planning/sampling.hpp"

using namespace trajkit;

namespace {

SampledTrajectory sampled(int m, int n, double t0, double dt) {
  SampledTrajectory s;
  s.t = VecX::LinSpaced(m, t0, t0 + (m - 1) * dt);
  s.q = MatX::Zero(m, n);
  s.qd = MatX::Zero(m, n);
  s.qdd = MatX::Zero(m, n);
  return s;
}

JointPlan twoJointPlan(BlendKind blend) {
  JointPlannerInput in;
  in.q_start = VecX::Zero(2);
  in.via.resize(3);
  in.via[0].q = (VecX(2) << 1.0, 0.5).finished();
  in.via[1].q = (VecX(2) << 1.2, -0.8).finished();
  in.via[2].q = (VecX(2) << 0.3, -0.2).finished();
  in.qd_max = (VecX(2) << 1.0, 1.5).finished();
  in.qdd_max = (VecX(2) << 4, 6).finished();
  in.blend = blend;
  return planJoint(in);
}

}  // namespace

TEST(Continuity, QuinticHasNoJump) {
  // q = a·(10u³ − 15u⁴ + 6u⁵), u = t/T: C^∞ inside; every jump is a higher-order remainder.
  const double T = 1.3, dt = 0.01;
  const int m = static_cast<int>(std::round(T / dt)) + 1;
  SampledTrajectory s = sampled(m, 2, 0.0, dt);
  const double a[2] = {0.8, -2.1};
  for (int k = 0; k < m; ++k) {
    const double u = s.t[k] / T;
    for (int i = 0; i < 2; ++i) {
      s.q(k, i) = a[i] * (10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5));
      s.qd(k, i) = a[i] * (30 * u * u - 60 * std::pow(u, 3) + 30 * std::pow(u, 4)) / T;
      s.qdd(k, i) = a[i] * (60 * u - 180 * u * u + 120 * std::pow(u, 3)) / (T * T);
    }
  }
  const ContinuityReport r = continuityReport(s.t, s.q, s.qd, s.qdd, {ContinuityGuarantee{}});
  // The remainders of continuity.hpp: |q⃛| ≤ 60|a|/T³, |q⁗| ≤ 360|a|/T⁴, |q⁽⁵⁾| = 720|a|/T⁵.
  const double amax = 2.1, dt3 = dt * dt * dt;
  EXPECT_LT(r.position.max_jump, 60 * amax / std::pow(T, 3) * dt3 / 8);
  EXPECT_LT(r.velocity.max_jump, 360 * amax / std::pow(T, 4) * dt3 / 8);
  EXPECT_LT(r.acceleration.max_jump, 720 * amax / std::pow(T, 5) * dt3);
  EXPECT_GT(r.velocity.max_jump, 0.0);  // the remainder is there: the bound is not vacuous
  EXPECT_TRUE(r.velocity.guaranteed);
}

TEST(Continuity, ParabolicBlendStepsAccelerationNotVelocity) {
  const JointPlan plan = twoJointPlan(BlendKind::Parabolic);
  const SampledTrajectory s = sample(plan.trajectory, 0.01);
  ContinuityGuarantee g;
  g.acceleration = false;
  const ContinuityReport r = continuityReport(s.t, s.q, s.qd, s.qdd, {g, g});
  // q̇ is piecewise linear with slopes 0 and a₀: every Δq̇ lies in Δt·[q̈_k, q̈_{k+1}].
  EXPECT_LT(r.velocity.max_jump, 1e-12);
  EXPECT_LT(r.position.max_jump, 1e-12);
  // q̈ is 0 on the lines and a₀ = Δv/(2τ) in a blend (2τ ≫ Δt): the largest step is max |q̈|.
  const double maxQdd = s.qdd.cwiseAbs().maxCoeff();
  EXPECT_GT(maxQdd, 1.0);
  EXPECT_NEAR(r.acceleration.max_jump, maxQdd, 1e-9 * maxQdd);
  EXPECT_FALSE(r.acceleration.guaranteed);
  EXPECT_NEAR(std::abs(r.acceleration.after - r.acceleration.before), maxQdd, 1e-9 * maxQdd);
  // The step lies at a blend end ±τ around a switch: within one Δt of one of them.
  double nearest = INFINITY;
  for (const double b : plan.trajectory.switchTimes())
    for (const double edge : {b, b + 2 * plan.tau})
      nearest = std::min(nearest, std::abs(r.acceleration.t - edge));
  EXPECT_LE(nearest, 0.01 + 1e-12);
}

TEST(Continuity, QuarticBlendIsC2) {
  const SampledTrajectory s = sample(twoJointPlan(BlendKind::Quartic).trajectory, 0.01);
  const ContinuityReport r = continuityReport(s.t, s.q, s.qd, s.qdd, {ContinuityGuarantee{}});
  const double maxQdd = s.qdd.cwiseAbs().maxCoeff();
  // a tenth of the warning tolerance of the io layer (1e-3 · max |q̇|)
  EXPECT_LT(r.velocity.max_jump, 1e-4 * s.qd.cwiseAbs().maxCoeff());
  // only the jerk steps (at ±τ): the q̈ change differs from its neighbours by O(jerk step·Δt)
  EXPECT_LT(r.acceleration.max_jump, 0.05 * maxQdd);
  EXPECT_GT(maxQdd, 1.0);
}

TEST(Continuity, PaulDriveOmegaJumpAtPlusTau) {
  // The three components of ω as three "joints" (q = ∫ω by the trapezoid rule, q̈ = ε); the
  // per-component velocity jumps compose to |Δω| = 2|sin(ϑ(τ)/2)|·|φ̇| (§S8.3 [DER]).
  std::mt19937 g(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double tau = 0.3, T = 1.2, dt = 1e-5;
  int checked = 0;
  for (int trial = 0; trial < 5; ++trial) {
    const Mat3 Bp = rotationFromVector(Vec3(u(g), u(g), u(g)));
    const Mat3 B = rotationFromVector(Vec3(u(g), u(g), u(g)));
    const Mat3 C = rotationFromVector(Vec3(u(g), u(g), u(g)));
    const OrientationSegment seg(OrientationMode::PaulDrive, BlendKind::Quartic, Bp, B, C, tau, T);
    const double phid = (seg.driveC().phi - seg.driveBprime().phi) / (2 * tau);
    const double predicted = 2 * std::abs(std::sin(seg.driveC().theta * tau / T / 2)) * std::abs(phid);
    // a window around +τ, no sample on τ itself
    const int m = 2001;
    SampledTrajectory s = sampled(m, 3, tau - 1000.37 * dt, dt);
    for (int k = 0; k < m; ++k) {
      const OrientationSample o = seg.evaluate(s.t[k]);
      s.qd.row(k) = o.omega.transpose();
      s.qdd.row(k) = o.epsilon.transpose();
      if (k > 0) s.q.row(k) = s.q.row(k - 1) + 0.5 * dt * (s.qd.row(k - 1) + s.qd.row(k));
    }
    Vec3 jump;
    for (int c = 0; c < 3; ++c) {
      const ContinuityReport r = continuityReport(s.t, s.q.col(c), s.qd.col(c), s.qdd.col(c), {ContinuityGuarantee{}});
      EXPECT_LE(r.position.max_jump, 1e-12);
      jump[c] = std::copysign(r.velocity.max_jump, r.velocity.after - r.velocity.before);
      if (r.velocity.max_jump > 1e-6) {
        EXPECT_NEAR(r.velocity.t, tau, dt) << c;
      }
    }
    // the unexplained part misses at most |ε|·Δt of the step
    EXPECT_NEAR(jump.norm(), predicted, 1e-3 * std::max(1.0, predicted)) << trial;
    if (predicted > 0.05) ++checked;
  }
  EXPECT_GE(checked, 2);
}

TEST(Continuity, CoarseFineStepsVelocityEveryCoarseSample) {
  const JointPlan plan = twoJointPlan(BlendKind::Quartic);
  const SampledTrajectory s = sampleCoarseFine(stateFunction(plan.trajectory), 2, plan.trajectory.startTime(),
                                               plan.trajectory.endTime(), CoarseFineOptions{0.05, 0.01});
  ContinuityGuarantee none{false, false, false};
  const ContinuityReport r = continuityReport(s.t, s.q, s.qd, s.qdd, {none});
  // q̇ is the coarse slope, constant over a coarse period (q̈ = 0): its step is the change of
  // slope, ≈ q̈·0.05 s; the largest |q̈| of the plan is 4..6 rad/s².
  EXPECT_GT(r.velocity.max_jump, 0.05);
  EXPECT_FALSE(r.velocity.guaranteed);
  // the step is at a coarse sample: t_after a multiple of 0.05 from the start
  const double k = (r.velocity.t_after - plan.trajectory.startTime()) / 0.05;
  EXPECT_NEAR(k, std::round(k), 1e-9);
}

TEST(Continuity, GuaranteesPerJointAndSizes) {
  SampledTrajectory s = sampled(4, 2, 0.0, 0.1);
  s.qd(2, 1) = 1.0;  // joint 2 steps up at t = 0.2 and down at 0.3
  ContinuityGuarantee yes, no{true, false, true};
  ContinuityOptions listed;
  listed.velocity_tolerance = 0.5;
  const ContinuityReport r = continuityReport(s.t, s.q, s.qd, s.qdd, {yes, no}, listed);
  // both steps are listed, in time order
  ASSERT_EQ(r.velocity_jumps.size(), 2u);
  EXPECT_EQ(r.velocity_jump_count, 2);
  EXPECT_DOUBLE_EQ(r.velocity_jumps[0].t, 0.1);
  EXPECT_DOUBLE_EQ(r.velocity_jumps[1].t, 0.2);
  EXPECT_DOUBLE_EQ(r.velocity_jumps[1].after, 0.0);
  listed.max_listed = 1;
  const ContinuityReport capped = continuityReport(s.t, s.q, s.qd, s.qdd, {yes, no}, listed);
  EXPECT_EQ(capped.velocity_jumps.size(), 1u);
  EXPECT_EQ(capped.velocity_jump_count, 2);
  EXPECT_TRUE(continuityReport(s.t, s.q, s.qd, s.qdd, {yes, no}).velocity_jumps.empty());  // default: none listed
  EXPECT_EQ(r.velocity.joint, 1);
  EXPECT_DOUBLE_EQ(r.velocity.max_jump, 1.0);
  EXPECT_DOUBLE_EQ(r.velocity.t, 0.1);
  EXPECT_FALSE(r.velocity.guaranteed);
  // q stays 0 while q̇ = 1 at one sample: Δq = 0 lies in Δt·[0, 1], no position jump
  EXPECT_EQ(r.position.max_jump, 0.0);
  EXPECT_EQ(r.position.joint, -1);
  EXPECT_THROW(continuityReport(s.t, s.q, s.qd, s.qdd.topRows(3), {yes}), std::invalid_argument);
  EXPECT_THROW(continuityReport(s.t, s.q, s.qd, s.qdd, {yes, yes, yes}), std::invalid_argument);
  const ContinuityReport one = continuityReport(s.t.head(1), s.q.topRows(1), s.qd.topRows(1), s.qdd.topRows(1), {yes});
  EXPECT_EQ(one.velocity.joint, -1);
  EXPECT_TRUE(one.velocity.guaranteed);
}

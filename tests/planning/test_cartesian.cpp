// Cartesian planning through goal frames with inverse geometry at every sample (spec/30
// §S6–§S8, tests T-C1..T-C5 on the PUMA 560).
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "trajkit/core/axis_angle.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/core/rotation.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/inverse.hpp"
#include "trajkit/planning/cartesian_planner.hpp"

#include "cartesian_fixtures.hpp"

using namespace trajkit;

namespace {

using namespace cartesian_test;

}  // namespace

TEST(CartesianPlanner, C1_ReachesEachGoalFrameAndStopsOnTheLast) {
  const auto vias = viaPoints();
  for (const Config& c : allConfigs()) {
    const CartesianTrajectory tr = planCartesian(puma(), kStart, vias, options(c));
    const auto& segs = tr.plan.segments();
    ASSERT_EQ(segs.size(), vias.size() + 1) << name(c);  // the final point is repeated
    for (std::size_t k = 0; k < segs.size(); ++k) {
      // each segment function meets its goal exactly at its own T   (4.60), (4.86)
      const CartesianState end = tr.plan.atSegment(static_cast<int>(k), segs[k].segment.T());
      EXPECT_LT(frameDiff(end.T0m, vias[segs[k].via].T0m(0)), 1e-12) << name(c) << " seg " << k;
      // and starts on the commanded pose   (4.59), (4.85)
      if (k > 0) {
        const CartesianState a = tr.plan.atSegment(static_cast<int>(k - 1), segs[k - 1].segment.T() - tr.plan.tau());
        const CartesianState b = tr.plan.atSegment(static_cast<int>(k), -tr.plan.tau());
        EXPECT_LT(frameDiff(a.T0m, b.T0m), 1e-12) << name(c);
      }
    }
    const CartesianSample& first = tr.samples.front();
    const CartesianSample& last = tr.samples.back();
    EXPECT_LT((first.q - kStart).norm(), 1e-10);
    EXPECT_NEAR(last.t, tr.plan.duration(), 1e-12);
    EXPECT_LT(frameDiff(last.T0m, vias.back().T0m(0)), 1e-12) << name(c);
    EXPECT_LT(frameDiff(flangeFrame(puma(), last.q), vias.back().T0m(0)), 1e-9) << name(c);
    EXPECT_LT(last.rates.v.norm() + last.rates.omega.norm(), 1e-12);  // at rest
    EXPECT_LT(last.qd.norm(), 1e-9);
    // every sample: q reproduces the commanded frame, on the start branch
    const std::string branch = indicators(puma(), kStart);
    for (const CartesianSample& s : tr.samples) {
      ASSERT_LT(frameDiff(flangeFrame(puma(), s.q), s.T0m), 1e-9) << name(c) << " t=" << s.t;
      ASSERT_EQ(s.branch, branch);
    }
  }
}

TEST(CartesianPlanner, C4_ContinuityAtBlendBoundariesAndSwitches) {
  const auto vias = viaPoints();
  const double d = 1e-8;
  for (const Config& c : allConfigs()) {
    const CartesianPlan plan = CartesianPlan::build(flangeFrame(puma(), kStart), vias, options(c));
    const double tau = plan.tau();
    const auto& segs = plan.segments();
    for (std::size_t k = 0; k + 1 < segs.size(); ++k) {
      const int i = static_cast<int>(k);
      const CartesianState a = plan.atSegment(i, segs[k].segment.T() - tau);
      const CartesianState b = plan.atSegment(i + 1, -tau);
      // the TOOL point's velocity relative to COORD (both segments share COORD and TOOL)
      const RelativeMotion ra = segs[k].segment.relative(segs[k].segment.T() - tau);
      const RelativeMotion rb = segs[k + 1].segment.relative(-tau);
      EXPECT_LT((ra.dp - rb.dp).norm(), 1e-9) << name(c) << " switch " << k;
      if (c.mode != OrientationMode::PaulDrive) {
        // the flange: v and ω continuous
        EXPECT_LT((a.rates.v - b.rates.v).norm(), 1e-9) << name(c) << " switch " << k;
        EXPECT_LT((a.rates.omega - b.rates.omega).norm(), 1e-9) << name(c) << " switch " << k;
      } else {
        // Paul: ω jumps by 2|sin(ϑ_B′/2)|·|φ̇| at −τ (S8.3 [DER])
        const OrientationSegment& o = segs[k + 1].segment.orientation();
        const double phid = (o.driveC().phi - o.driveBprime().phi) / (2 * tau);
        EXPECT_NEAR((a.rates.omega - b.rates.omega).norm(),
                    2 * std::abs(std::sin(o.driveBprime().theta / 2)) * std::abs(phid), 1e-9)
            << name(c) << " switch " << k << " phiB' " << o.driveBprime().phi << " phiC " << o.driveC().phi
            << " thB' " << o.driveBprime().theta << " psiB' " << o.driveBprime().psi << " defined "
            << o.driveBprime().axisDefined << o.driveC().axisDefined << " thC " << o.driveC().theta;
      }
      const bool c2 = c.kind == BlendKind::Quartic || c.mode == OrientationMode::RotVecQuartic;
      if (c2) {
        EXPECT_LT((ra.ddp - rb.ddp).norm(), 1e-9) << name(c);  // Paul: translation is C²
        if (c.mode != OrientationMode::PaulDrive) {
          EXPECT_LT((a.rates.a - b.rates.a).norm(), 1e-9) << name(c);
          EXPECT_LT((a.rates.epsilon - b.rates.epsilon).norm(), 1e-9) << name(c);
        }
      }
      // inside the segment at +τ: v continuous (one-sided evaluations)
      const CartesianState l = plan.atSegment(i + 1, tau - d), r = plan.atSegment(i + 1, tau + d);
      EXPECT_LT((segs[k + 1].segment.relative(tau - d).dp - segs[k + 1].segment.relative(tau + d).dp).norm(), 1e-6);
      if (c.mode != OrientationMode::PaulDrive) {
        EXPECT_LT((l.rates.v - r.rates.v).norm(), 1e-6) << name(c);
        EXPECT_LT((l.rates.omega - r.rates.omega).norm(), 1e-6) << name(c);
      }
    }
  }
}

TEST(CartesianPlanner, RatesMatchFiniteDifferencesOfThePose) {
  const auto vias = viaPoints();
  for (const Config& c : allConfigs()) {
    const CartesianPlan plan = CartesianPlan::build(flangeFrame(puma(), kStart), vias, options(c));
    const double h = 1e-6;
    for (double t : {0.13, 0.61, 1.37, 2.05, 2.9}) {
      if (t + h > plan.duration()) continue;
      const CartesianState s = plan.at(t), p = plan.at(t + h), m = plan.at(t - h);
      if (p.segment != m.segment) continue;
      EXPECT_LT((s.rates.v - (p.T0m.p - m.T0m.p) / (2 * h)).norm(), 1e-8) << name(c) << t;
      const Vec3 w = vex(Mat3((p.T0m.R - m.T0m.R) / (2 * h) * s.T0m.R.transpose()));
      EXPECT_LT((s.rates.omega - w).norm(), 1e-8) << name(c) << t;
      EXPECT_LT((s.rates.a - (p.rates.v - m.rates.v) / (2 * h)).norm(), 1e-6) << name(c) << t;
      EXPECT_LT((s.rates.epsilon - (p.rates.omega - m.rates.omega) / (2 * h)).norm(), 1e-6) << name(c) << t;
    }
  }
}

TEST(CartesianPlanner, C2_C3_StraightLineWithinTheLimits) {
  const auto vias = viaPoints();
  for (const Config& c : allConfigs()) {
    const CartesianPlannerOptions o = options(c);
    const CartesianPlan plan = CartesianPlan::build(flangeFrame(puma(), kStart), vias, o);
    const double tau = plan.tau();
    for (const PlannedSegment& ps : plan.segments()) {
      const CartesianSegment& s = ps.segment;
      const Vec3 pB = s.posB().p, pC = s.posC().p;
      for (double t = tau; t <= s.T() - tau + 1e-12; t += 0.05) {
        const RelativeMotion m = s.relative(t);
        // (p(t) − p_B) × (p_C − p_B) = 0 : the TOOL point on the line B → C
        EXPECT_LT((m.pos.p - pB).cross(pC - pB).norm(), 1e-12) << name(c);
        EXPECT_LE(m.dp.norm(), o.limits.v_max + 1e-12);
        EXPECT_LE(m.omega.norm(), o.limits.w_max + 1e-12) << name(c) << " t=" << t << " T=" << s.T();
      }
      // the whole segment respects v_max (|y′| ≤ max(|v_BB′|, |v_CB|) on the blend, T-B5)
      for (double t = -tau; t <= s.T() - tau; t += 0.02)
        EXPECT_LE(s.relative(t).dp.norm(), o.limits.v_max + 1e-12);
    }
  }
}

TEST(CartesianPlanner, C5a_EqualOrientationsGiveScalarBlendsOfPosition) {
  const Mat3 R = rotZ(0.4) * rotX(0.3);
  const Frame Bp(R, Vec3(0.1, 0.2, 0.3)), B(R, Vec3(0.4, 0.1, 0.2)), C(R, Vec3(-0.2, 0.5, 0.1));
  for (BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
    const CartesianSegment s(OrientationMode::SingleAxis, kind, Bp, B, C, 0.3, 1.2);
    for (int i = 0; i < 3; ++i) {
      const auto ref = BlendSegment<double>::fromPoints(kind, Bp.p[i], B.p[i], C.p[i], 0.3, 1.2);
      for (double t : {-0.3, -0.1, 0.0, 0.25, 0.6, 1.2}) {
        EXPECT_NEAR(s.relative(t).pos.p[i], ref.pos(t), 1e-15);
        EXPECT_LT((s.relative(t).pos.R - R).norm(), 1e-15);
        EXPECT_LT(s.relative(t).omega.norm(), 1e-15);
      }
    }
  }
}

TEST(CartesianPlanner, JacobianRatesAgreeWithConsistentDifferentiation) {
  const auto vias = viaPoints();
  for (const Config& c : {Config{OrientationMode::RotVecQuartic, BlendKind::Quartic},
                          Config{OrientationMode::TwoAxis, BlendKind::Parabolic}}) {
    CartesianPlannerOptions o = options(c);
    o.dt = 0.05;
    const CartesianTrajectory jac = planCartesian(puma(), kStart, vias, o);
    o.joint_rates = JointRateMethod::FiniteDifference;
    const CartesianTrajectory fd = planCartesian(puma(), kStart, vias, o);
    ASSERT_EQ(jac.samples.size(), fd.samples.size());
    const double tau = jac.plan.tau();
    for (std::size_t i = 0; i < jac.samples.size(); ++i) {
      const CartesianSample& a = jac.samples[i];
      const CartesianSample& b = fd.samples[i];
      EXPECT_LT((a.q - b.q).norm(), 1e-14);
      // skip samples within h of an acceleration jump (parabolic ±τ, start, end): there the
      // central differences straddle the jump (error h·Δq̈/4 in q̇)
      const PlannedSegment& ps = jac.plan.segments()[a.segment];
      const double tr = a.t - ps.start - tau;
      const bool nearJump = std::abs(std::abs(tr) - tau) < 1e-3 || std::abs(tr - (ps.segment.T() - tau)) < 1e-3;
      if (nearJump) continue;
      EXPECT_LT((a.qd - b.qd).norm(), 1e-6) << name(c) << " t=" << a.t;
      EXPECT_LT((a.qdd - b.qdd).norm(), 1e-4) << name(c) << " t=" << a.t;
    }
  }
}

TEST(CartesianPlanner, UnreachableSampleIsAnErrorNamingTimeAndFrame) {
  auto vias = viaPoints();
  vias[1].pos = kCoord.inverse() * Frame(Mat3::Identity(), Vec3(1.5, 0.0, 0.2)) * kTool;  // out of reach
  vias[1].label = "FAR";
  try {
    planCartesian(puma(), kStart, vias, options({OrientationMode::RotVecQuartic, BlendKind::Quartic}));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Numerical);
    const std::string m = e.what();
    EXPECT_NE(m.find("t = "), std::string::npos) << m;
    EXPECT_NE(m.find("'FAR'"), std::string::npos) << m;
    EXPECT_NE(m.find("T_0m p = ("), std::string::npos) << m;
  }
}

TEST(CartesianPlanner, BranchChangeIsAnError) {
  // Only q5 changes, 0.05 → −0.6: the straight (single-axis) rotation crosses the wrist
  // singularity q5 = 0, where the indicator d5 = sign(S5) flips. The planner must report it.
  const VecX qStart = q6(0.3, -0.5, 0.25, 0.5, 0.05, 0.1);
  const VecX qGoal = q6(0.3, -0.5, 0.25, 0.5, -0.6, 0.1);
  CartesianViaPoint v;
  v.coord = CoordFrame::stationary(Frame());
  v.tool = Frame();
  v.label = "FLIP";
  v.pos = flangeFrame(puma(), qGoal);
  CartesianPlannerOptions o = options({OrientationMode::RotVecQuartic, BlendKind::Quartic});
  bool threw = false;
  try {
    planCartesian(puma(), qStart, {v}, o);
  } catch (const Error& e) {
    threw = true;
    EXPECT_EQ(e.kind(), ErrorKind::Numerical);
    EXPECT_NE(std::string(e.what()).find("'FLIP'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t = "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("branch change"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(threw);
  // Allowing the branch change (nearest solution) and differentiating consistently, the path
  // is the joint-5 rotation itself and arrives at qGoal.
  o.keep_branch = false;
  o.joint_rates = JointRateMethod::FiniteDifference;
  const CartesianTrajectory tr = planCartesian(puma(), qStart, {v}, o);
  EXPECT_LT((tr.samples.back().q - qGoal).norm(), 1e-8);
  EXPECT_NE(tr.samples.back().branch, tr.samples.front().branch);
}

TEST(CartesianPlanner, BadInputs) {
  const auto vias = viaPoints();
  CartesianPlannerOptions o = options({OrientationMode::RotVecQuartic, BlendKind::Quartic});
  EXPECT_THROW(planCartesian(puma(), kStart, {}, o), Error);
  o.limits.v_max = 0;
  EXPECT_THROW(planCartesian(puma(), kStart, vias, o), Error);
  o = options({OrientationMode::RotVecQuartic, BlendKind::Quartic});
  o.dt = 0;
  EXPECT_THROW(planCartesian(puma(), kStart, vias, o), Error);
}

TEST(CartesianPlanner, ExactViaPointIsPassedAtRest) {
  // exact = true duplicates the point (4.22): the robot stops on it, then goes on
  auto vias = viaPoints();
  vias[0].exact = true;
  const CartesianPlannerOptions o = options({OrientationMode::RotVecQuartic, BlendKind::Quartic});
  const CartesianPlan plan = CartesianPlan::build(flangeFrame(puma(), kStart), vias, o);
  ASSERT_EQ(plan.segments().size(), vias.size() + 2);
  const PlannedSegment& dup = plan.segments()[1];
  EXPECT_TRUE(dup.duplicate);
  EXPECT_NEAR(dup.segment.T(), 2 * plan.tau(), 1e-15);  // T = 2τ (S3.2 [DER])
  const CartesianState st = plan.atSegment(1, dup.segment.T() - plan.tau());  // = +τ
  EXPECT_LT(frameDiff(st.T0m, vias[0].T0m(0)), 1e-12);
  EXPECT_LT(st.rates.v.norm() + st.rates.omega.norm() + st.rates.a.norm() + st.rates.epsilon.norm(), 1e-12);
}

TEST(CartesianPlanner, LeavingTheJointLimitsIsAnError) {
  // PUMA joint 5 is limited to ±100°: a goal with q5 = 1.9 rad (109°) on the start branch
  CartesianViaPoint v;
  v.coord = CoordFrame::stationary(Frame());
  v.label = "LIMIT";
  v.pos = flangeFrame(puma(), q6(0.2, -0.6, 0.3, 0.4, 1.9, -0.3));
  CartesianPlannerOptions o = options({OrientationMode::RotVecQuartic, BlendKind::Quartic});
  try {
    planCartesian(puma(), kStart, {v}, o);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Numerical);
    EXPECT_NE(std::string(e.what()).find("limits of joint 5"), std::string::npos) << e.what();
  }
  o.check_joint_limits = false;
  EXPECT_NO_THROW(planCartesian(puma(), kStart, {v}, o));
}

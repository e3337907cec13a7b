// Cartesian planner: the exact stop takes 2τ whatever the goal's T_min (spec/30 §S3.2 [DER],
// S2.5), and the Book sampling mode of §S5.2 [IMPL] for the Cartesian output (T-J8 carried
// over to §4.5): every replanning instant exactly, the same curve as FixedRate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "trajkit/core/error.hpp"
#include "trajkit/core/rotation.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/planning/cartesian_planner.hpp"
#include "trajkit/planning/conveyor_cartesian.hpp"
#include "trajkit/planning/joint_planner.hpp"
#include "trajkit/planning/sampling.hpp"

#include "cartesian_fixtures.hpp"

using namespace trajkit;

namespace {

using namespace cartesian_test;

/// G0 (exact, T_min 3 s), G1, G2 (final, T_min 2.5 s): T_min far above the rule times and 2τ.
std::vector<CartesianViaPoint> stopVias() {
  std::vector<CartesianViaPoint> vias = viaPoints();
  vias[0].exact = true;
  vias[0].Tmin = 3.0;
  vias[2].Tmin = 2.5;
  return vias;
}

double speed(const FrameRates& r) { return r.v.norm() + r.omega.norm(); }

}  // namespace

// ---------------------------------------------------------------------------------------------
// 1. The exact stop

TEST(CartesianStop, StopCopyTakesTwoTauWhileTheArrivingSegmentKeepsTmin) {
  const auto vias = stopVias();
  for (const Config& c : allConfigs()) {
    const CartesianPlan plan = CartesianPlan::build(flangeFrame(puma(), kStart), vias, options(c));
    const double tau = plan.tau();
    const auto& segs = plan.segments();
    // G0, G0 (stop), G1, G2, G2 (final stop)
    ASSERT_EQ(segs.size(), 5u) << name(c);
    ASSERT_TRUE(segs[1].duplicate && segs[4].duplicate) << name(c);
    ASSERT_LT(2 * tau, 2.5);
    // S2.5: T := max(rule T, T_min) for the segment arriving at the goal
    EXPECT_EQ(segs[0].segment.T(), 3.0) << name(c);
    EXPECT_EQ(segs[3].segment.T(), 2.5) << name(c);
    // §S3.2 [DER]: the stop copy has C = B, T = max(0, 2τ) = 2τ, whatever T_min
    EXPECT_EQ(segs[1].segment.T(), 2 * tau) << name(c);
    EXPECT_EQ(segs[4].segment.T(), 2 * tau) << name(c);
    EXPECT_NEAR(plan.duration(), 3.0 + 2 * tau + segs[2].segment.T() + 2.5 + 2 * tau, 1e-12) << name(c);

    for (int k : {1, 4}) {
      const PlannedSegment& stop = segs[k];
      const Frame goal = vias[stop.via].T0m(0);
      // at rest exactly on the goal at relative τ = T − τ (the stop copy's switch instant)
      const CartesianState st = plan.atSegment(k, stop.segment.T() - tau);
      EXPECT_NEAR(st.t, stop.end(), 1e-12);
      EXPECT_LT(frameDiff(st.T0m, goal), 1e-12) << name(c) << " stop " << k;
      EXPECT_LT(speed(st.rates), 1e-12) << name(c) << " stop " << k;
      // quartic: y″(τ) = 0 as well (T-B7); parabolic: the deceleration a₀ ends at this instant
      if (c.kind == BlendKind::Quartic) {
        EXPECT_LT(st.rates.a.norm() + st.rates.epsilon.norm(), 1e-12) << name(c) << " stop " << k;
      }
      // the same through the plan's absolute clock, just before the switch
      const CartesianState before = plan.at(stop.end() - 1e-9);
      EXPECT_EQ(before.segment, k);
      EXPECT_LT(speed(before.rates), 1e-7) << name(c);
      // continuity into the stop: old P at T−τ = new P at −τ (pose, v, ω)
      const CartesianState a = plan.atSegment(k - 1, segs[k - 1].segment.T() - tau);
      const CartesianState b = plan.atSegment(k, -tau);
      EXPECT_LT(frameDiff(a.T0m, b.T0m), 1e-12) << name(c) << " into stop " << k;
      EXPECT_LT((a.rates.v - b.rates.v).norm(), 1e-9) << name(c) << " into stop " << k;
      // (Paul too: the stop's D(T) = I leaves φ_C := φ_B′, so φ̇ = 0 and no ω jump, S8.3)
      EXPECT_LT((a.rates.omega - b.rates.omega).norm(), 1e-9) << name(c) << " into stop " << k;
      // continuity out of the stop: the next segment starts at rest on the goal (C′ = C)
      if (k + 1 < static_cast<int>(segs.size())) {
        const CartesianState n = plan.atSegment(k + 1, -tau);
        EXPECT_LT(frameDiff(n.T0m, st.T0m), 1e-12) << name(c);
        EXPECT_LT(speed(n.rates), 1e-12) << name(c);
      }
    }
    // after the final stop the pose is held
    const CartesianState held = plan.at(plan.duration() + 0.7);
    EXPECT_LT(frameDiff(held.T0m, vias.back().T0m(0)), 1e-12) << name(c);
    EXPECT_LT(speed(held.rates), 1e-12) << name(c);
  }
}

TEST(CartesianStop, PrescribedDurationBoundsTheArrivalNotTheStop) {
  // plan.cartesian maps `duration` onto Tmin; the stop after it is still 2τ
  auto vias = stopVias();
  vias[0].Tmin = 0;
  const CartesianPlannerOptions o = options({OrientationMode::RotVecQuartic, BlendKind::Quartic});
  const CartesianPlan noTmin = CartesianPlan::build(flangeFrame(puma(), kStart), vias, o);
  vias[0].Tmin = 4.0;
  const CartesianPlan withTmin = CartesianPlan::build(flangeFrame(puma(), kStart), vias, o);
  const double tau = o.tau ? *o.tau : withTmin.tau();
  EXPECT_EQ(noTmin.segments()[1].segment.T(), 2 * tau);
  EXPECT_EQ(withTmin.segments()[1].segment.T(), 2 * tau);
  // T_min only stretches the arriving segment: the durations differ by exactly 4 − T_rule
  EXPECT_NEAR(withTmin.duration() - noTmin.duration(), 4.0 - noTmin.segments()[0].segment.T(), 1e-12);
  // from the stop on, both plans are the same motion shifted in time
  const double shift = withTmin.segments()[2].start - noTmin.segments()[2].start;
  for (double t : {0.0, 0.3, 1.1, 2.0}) {
    const double tn = noTmin.segments()[2].start + t;
    EXPECT_LT(frameDiff(noTmin.at(tn).T0m, withTmin.at(tn + shift).T0m), 1e-12);
  }
}

TEST(CartesianStop, SampledStopIsAtRestWithJointVelocityZero) {
  const auto vias = stopVias();
  CartesianPlannerOptions o = options({OrientationMode::RotVecQuartic, BlendKind::Quartic});
  o.sampling = SamplingMode::Book;  // samples exactly on the stop instants
  o.dt = 0.02;
  const CartesianTrajectory tr = planCartesian(puma(), kStart, vias, o);
  for (int k : {1, 4}) {
    const double tStop = tr.plan.segments()[k].end();
    const auto it = std::find_if(tr.samples.begin(), tr.samples.end(),
                                 [&](const CartesianSample& s) { return s.t == tStop; });
    ASSERT_NE(it, tr.samples.end()) << "no sample at the stop " << k;
    EXPECT_LT(frameDiff(flangeFrame(puma(), it->q), vias[tr.plan.segments()[k].via].T0m(0)), 1e-9);
    EXPECT_LT(speed(it->rates), 1e-12);
    EXPECT_LT(it->qd.norm(), 1e-9);
    // the stop sample is reached 2τ after the arrival segment's switch
    EXPECT_NEAR(tStop - tr.plan.segments()[k - 1].end(), 2 * tr.plan.tau(), 1e-12);
  }
}

TEST(CartesianStop, JointPlannerStopIsAlsoTwoTau) {
  // the reference behaviour the Cartesian planner now follows (unchanged joint planner)
  JointPlannerInput in;
  in.q_start = VecX::Zero(2);
  in.qd_max = VecX::Constant(2, 1.0);
  in.qdd_max = VecX::Constant(2, 4.0);
  JointViaPoint a, b;
  a.q = (VecX(2) << 1.0, 0.5).finished();
  a.exact = true;
  a.T_min = 3.0;
  b.q = (VecX(2) << 0.3, -0.2).finished();
  in.via = {a, b};
  const JointPlan p = planJoint(in);
  ASSERT_EQ(p.segment_times.size(), 4u);
  EXPECT_EQ(p.segment_times[0], 3.0);
  EXPECT_TRUE(p.segment_stops[1]);
  EXPECT_EQ(p.segment_times[1], 2 * p.tau);
}

TEST(CartesianStop, PursuitStopCopyTakesTwoTau) {
  // §4.5.1 pursuit (stationary goals): the stop copy's segment also lasts 2τ (to one tick)
  auto vias = stopVias();
  CartesianPlannerOptions o = options({OrientationMode::SingleAxis, BlendKind::Parabolic});
  o.dt = 0.01;
  const CartesianTrajectory tr = pursueCartesian(puma(), kStart, vias, o, {});
  const double tau = o.limits.v_max / o.limits.a_max > o.limits.w_max / o.limits.e_max
                         ? o.limits.v_max / o.limits.a_max
                         : o.limits.w_max / o.limits.e_max;  // (4.55)
  double endOf0 = 0, endOf1 = 0;
  for (const CartesianSample& s : tr.samples) {
    if (s.segment == 0) endOf0 = s.t;
    if (s.segment == 1) endOf1 = s.t;
  }
  // segment 0 runs from absolute 0 (relative −τ) to its first tick at or after T − τ
  EXPECT_GE(endOf0, 3.0 - 1e-9);  // the arriving segment keeps T_min = 3 s
  EXPECT_LT(endOf0, 3.0 + o.dt);
  EXPECT_GE(endOf1 - endOf0, 2 * tau - o.dt - 1e-9);
  EXPECT_LT(endOf1 - endOf0, 2 * tau + o.dt);
  // the pursuit's uniform ticks have no Book mode: asking for it is bad input, not ignored
  o.sampling = SamplingMode::Book;
  EXPECT_THROW(pursueCartesian(puma(), kStart, vias, o, {}), Error);
}

// ---------------------------------------------------------------------------------------------
// 2. Book sampling of the Cartesian output

TEST(CartesianBookSampling, ContainsEverySwitchInstantAndStepsByDt) {
  auto vias = stopVias();
  vias[1].Tmin = 1.5;
  for (const Config& c : {Config{OrientationMode::RotVecQuartic, BlendKind::Quartic},
                          Config{OrientationMode::PaulDrive, BlendKind::Parabolic}}) {
    CartesianPlannerOptions o = options(c);
    o.dt = 0.03;
    o.hold_time = 0.37;
    o.sampling = SamplingMode::Book;
    const CartesianTrajectory tr = planCartesian(puma(), kStart, vias, o);
    std::vector<double> sw = tr.plan.switchTimes();
    ASSERT_EQ(sw.size(), tr.plan.segments().size() + 1);
    for (std::size_t j = 0; j < tr.plan.segments().size(); ++j) EXPECT_EQ(sw[j], tr.plan.segments()[j].start);
    EXPECT_EQ(sw.back(), tr.plan.duration());
    sw.push_back(tr.plan.duration() + o.hold_time);  // the hold interval
    // the times are those of the shared helper, and each switch is one sample exactly
    const std::vector<double> expect = bookSampleTimes(sw, o.dt);
    ASSERT_EQ(tr.samples.size(), expect.size()) << name(c);
    for (std::size_t i = 0; i < expect.size(); ++i) ASSERT_EQ(tr.samples[i].t, expect[i]);
    std::size_t expectedCount = 1;
    for (std::size_t j = 0; j + 1 < sw.size(); ++j) {
      const double a = sw[j], b = sw[j + 1];
      expectedCount += static_cast<std::size_t>(std::ceil((b - a) / o.dt - 1e-9));
      const auto hits = std::count_if(tr.samples.begin(), tr.samples.end(),
                                      [&](const CartesianSample& s) { return std::abs(s.t - b) <= 1e-15; });
      EXPECT_EQ(hits, 1) << name(c) << " switch " << j + 1 << " at " << b;
      // inside: a + kΔt, the last step shortened onto b
      for (const CartesianSample& s : tr.samples) {
        if (!(s.t > a && s.t < b)) continue;
        const double k = (s.t - a) / o.dt;
        EXPECT_NEAR(k, std::round(k), 1e-9) << name(c) << " t=" << s.t;
      }
    }
    EXPECT_EQ(tr.samples.size(), expectedCount) << name(c);
    EXPECT_EQ(tr.samples.front().t, 0.0);
    EXPECT_EQ(tr.samples.back().t, tr.plan.duration() + o.hold_time);
    for (std::size_t i = 1; i < tr.samples.size(); ++i) {
      const double h = tr.samples[i].t - tr.samples[i - 1].t;
      EXPECT_GT(h, 0);
      EXPECT_LE(h, o.dt * (1 + 1e-12));
    }
    // every sample is the continuous plan at its time, and q reproduces it
    for (const CartesianSample& s : tr.samples) {
      EXPECT_LT(frameDiff(s.T0m, tr.plan.at(s.t).T0m), 1e-15) << name(c) << " t=" << s.t;
      ASSERT_LT(frameDiff(flangeFrame(puma(), s.q), s.T0m), 1e-9) << name(c) << " t=" << s.t;
    }
  }
}

TEST(CartesianBookSampling, SameCurveAsFixedRateAtCommonInstants) {
  auto vias = stopVias();
  // segment times 3, 2τ = 1, 2, 2.5, 1: every replanning instant is a multiple of Δt, so
  // all instants are common to both modes (equal up to the rounding of a + kΔt vs kΔt)
  vias[1].Tmin = 2.0;
  for (const Config& c : {Config{OrientationMode::RotVecQuartic, BlendKind::Quartic},
                          Config{OrientationMode::TwoAxis, BlendKind::Parabolic},
                          Config{OrientationMode::EulerZYZ, BlendKind::Quartic}}) {
    CartesianPlannerOptions o = options(c);
    o.tau = 0.5;
    o.dt = 0.02;
    o.hold_time = 0.2;
    const CartesianTrajectory fixed = planCartesian(puma(), kStart, vias, o);
    o.sampling = SamplingMode::Book;
    const CartesianTrajectory book = planCartesian(puma(), kStart, vias, o);
    ASSERT_EQ(book.plan.segments()[2].segment.T(), 2.0) << name(c);
    std::size_t common = 0;
    std::size_t j = 0;
    for (const CartesianSample& f : fixed.samples) {
      while (j < book.samples.size() && book.samples[j].t < f.t - 1e-12) ++j;
      if (j == book.samples.size() || std::abs(book.samples[j].t - f.t) > 1e-12) continue;
      const CartesianSample& b = book.samples[j];
      ++common;
      EXPECT_LT(frameDiff(b.T0m, f.T0m), 1e-12) << name(c) << " t=" << f.t;
      EXPECT_LT((b.q - f.q).norm(), 1e-10) << name(c) << " t=" << f.t;
      EXPECT_LT((b.rates.v - f.rates.v).norm() + (b.rates.omega - f.rates.omega).norm(), 1e-9) << name(c);
      EXPECT_LT((b.qd - f.qd).norm(), 1e-8) << name(c) << " t=" << f.t;
    }
    // with all switches on the Δt grid the two sets coincide (same count, same instants)
    EXPECT_EQ(book.samples.size(), fixed.samples.size()) << name(c);
    EXPECT_EQ(common, fixed.samples.size()) << name(c);
  }
}

TEST(CartesianBookSampling, OffGridSwitchesAddExactSamplesToTheFixedRateCurve) {
  // with the rule times (not multiples of Δt) Book adds the switch instants; at every Book
  // instant the pose is the continuous plan, which FixedRate samples at kΔt
  const auto vias = stopVias();
  CartesianPlannerOptions o = options({OrientationMode::SingleAxis, BlendKind::Quartic});
  o.tau = 0.4321;
  o.dt = 0.05;
  const CartesianTrajectory fixed = planCartesian(puma(), kStart, vias, o);
  o.sampling = SamplingMode::Book;
  const CartesianTrajectory book = planCartesian(puma(), kStart, vias, o);
  ASSERT_EQ(fixed.plan.duration(), book.plan.duration());
  // the first segment starts at 0: both modes share its instants kΔt bit for bit
  const double firstSwitch = book.plan.segments()[1].start;
  std::size_t shared = 0;
  for (std::size_t i = 0; i < fixed.samples.size() && fixed.samples[i].t < firstSwitch; ++i) {
    ASSERT_EQ(book.samples[i].t, fixed.samples[i].t);
    EXPECT_EQ(frameDiff(book.samples[i].T0m, fixed.samples[i].T0m), 0.0);
    EXPECT_LT((book.samples[i].q - fixed.samples[i].q).norm(), 1e-12);
    ++shared;
  }
  EXPECT_GE(shared, static_cast<std::size_t>(firstSwitch / o.dt));
  // all switches are Book samples, while FixedRate misses (most of) them
  std::size_t fixedHits = 0;
  for (double s : book.plan.switchTimes()) {
    EXPECT_TRUE(std::any_of(book.samples.begin(), book.samples.end(), [&](const CartesianSample& x) { return x.t == s; }));
    fixedHits += std::any_of(fixed.samples.begin(), fixed.samples.end(), [&](const CartesianSample& x) { return x.t == s; });
  }
  EXPECT_LT(fixedHits, book.plan.switchTimes().size());
  // same curve: a Book sample equals the plan, and the plan equals FixedRate on the grid
  for (const CartesianSample& s : book.samples) EXPECT_LT(frameDiff(s.T0m, fixed.plan.at(s.t).T0m), 1e-15);
}

TEST(CartesianBookSampling, BookTimesHelperIsTheJointPlannersSampling) {
  // the one helper serves both planners: sampleBook samples exactly at bookSampleTimes
  const std::vector<double> sw = {0.0, 0.35, 1.0, 1.07};
  const std::vector<double> t = bookSampleTimes(sw, 0.1);
  const std::vector<double> expect = {0.0, 0.1, 0.2, 0.30000000000000004, 0.35, 0.45, 0.55,
                                      0.65,  0.75, 0.85, 0.95, 1.0, 1.07};
  ASSERT_EQ(t.size(), expect.size());
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i], expect[i], 1e-15) << i;
  const StateFunction f = [](double x, VecX& q, VecX& qd, VecX& qdd) {
    q = VecX::Constant(1, x * x);
    qd = VecX::Constant(1, 2 * x);
    qdd = VecX::Constant(1, 2.0);
  };
  const SampledTrajectory s = sampleBook(f, 1, sw, 0.1);
  ASSERT_EQ(s.size(), static_cast<Eigen::Index>(t.size()));
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(s.t[static_cast<Eigen::Index>(i)], t[i]);
    EXPECT_EQ(s.q(static_cast<Eigen::Index>(i), 0), t[i] * t[i]);
  }
  EXPECT_THROW(bookSampleTimes({0.0}, 0.1), Error);
  EXPECT_THROW(bookSampleTimes({0.0, 0.0}, 0.1), Error);
  EXPECT_THROW(bookSampleTimes({0.0, 1.0}, 0.0), Error);
}

// Sampling modes (T-J8) and the coarse/fine extrapolation scheme (§S6.3).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "trajkit/core/error.hpp"
#include "trajkit/planning/joint_planner.hpp"
#include "trajkit/planning/sampling.hpp"

using namespace trajkit;

namespace {

JointPlan r2Plan() {
  JointPlannerInput in;
  in.q_start = VecX::Zero(2);
  VecX a(2), b(2), c(2);
  a << 1.0, 0.5;
  b << 1.2, -0.8;
  c << 0.3, -0.2;
  in.via.resize(3);
  in.via[0].q = a;
  in.via[1].q = b;
  in.via[2].q = c;
  in.qd_max = VecX(2);
  in.qd_max << 1.0, 1.5;
  in.qdd_max = VecX(2);
  in.qdd_max << 4, 6;
  return planJoint(in);
}

}  // namespace

TEST(Sampling, FixedRateTimesAreMultiplesOfDt) {  // T-J8
  const JointPlan plan = r2Plan();
  const double dt = 0.01;
  const SampledTrajectory s = sample(plan.trajectory, dt, SamplingMode::FixedRate);
  ASSERT_GT(s.size(), 300);
  for (Eigen::Index k = 0; k < s.size(); ++k) {
    EXPECT_EQ(s.t[k], k * dt);  // exact: computed from the integer k
    const JointState st = plan.trajectory.state(s.t[k]);
    EXPECT_EQ((s.q.row(k).transpose() - st.q).norm(), 0.0);
    EXPECT_EQ((s.qd.row(k).transpose() - st.qd).norm(), 0.0);
    EXPECT_EQ((s.qdd.row(k).transpose() - st.qdd).norm(), 0.0);
  }
  EXPECT_GE(s.t[s.size() - 1], plan.duration - 1e-12);
  EXPECT_LT(s.t[s.size() - 2], plan.duration);
  // the last sample is at (or beyond) the stop: the final point, at rest
  EXPECT_LT((s.q.row(s.size() - 1).transpose() - plan.trajectory.position(plan.duration)).norm(), 1e-15);
}

TEST(Sampling, BookModeLandsOnEverySwitchOnce) {  // T-J8
  const JointPlan plan = r2Plan();
  const double dt = 0.01;
  const SampledTrajectory s = sample(plan.trajectory, dt, SamplingMode::Book);
  std::set<double> times(s.t.data(), s.t.data() + s.size());
  EXPECT_EQ(static_cast<Eigen::Index>(times.size()), s.size());  // no duplicated sample
  for (double b : plan.trajectory.switchTimes()) EXPECT_EQ(times.count(b), 1u) << b;
  for (Eigen::Index k = 1; k < s.size(); ++k) {
    const double step = s.t[k] - s.t[k - 1];
    EXPECT_GT(step, 0.0);
    EXPECT_LE(step, dt * (1 + 1e-9));  // only the last step of a segment is shortened
  }
  // both modes sample the same continuous curve
  for (Eigen::Index k = 0; k < s.size(); ++k)
    EXPECT_EQ((s.q.row(k).transpose() - plan.trajectory.position(s.t[k])).norm(), 0.0);
  // inside one segment the steps are uniform from the segment's start
  const double a = plan.trajectory.switchTimes()[1];
  auto it = times.find(a);
  ASSERT_NE(it, times.end());
  EXPECT_NEAR(*std::next(it) - a, dt, 1e-12);
}

TEST(Sampling, CoarseFineExtrapolation) {  // §S6.3
  // A quadratic curve: the refined points are q_k + slope_k·(t − t_k), not an interpolation
  const StateFunction f = [](double t, VecX& q, VecX& qd, VecX& qdd) {
    q[0] = t * t;
    q[1] = 3 * t - 1;
    qd[0] = 2 * t;
    qd[1] = 3;
    qdd[0] = 2;
    qdd[1] = 0;
  };
  const SampledTrajectory s = sampleCoarseFine(f, 2, 0.0, 0.3, {});
  ASSERT_EQ(s.size(), 31);  // 6 coarse intervals × 5 fine steps + the last coarse sample
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(s.t[i], 0.01 * i, 1e-12);
    const int k = static_cast<int>(std::floor(s.t[i] / 0.05 + 1e-9));
    const double tk = 0.05 * k;
    if (k == 0) {
      EXPECT_EQ(s.q(i, 0), 0.0);  // at rest before the second coarse sample
      EXPECT_EQ(s.qd(i, 0), 0.0);
      continue;
    }
    const double slope0 = (tk * tk - (tk - 0.05) * (tk - 0.05)) / 0.05;
    EXPECT_NEAR(s.q(i, 0), tk * tk + slope0 * (s.t[i] - tk), 1e-14);
    EXPECT_NEAR(s.qd(i, 0), slope0, 1e-12);
    EXPECT_NEAR(s.q(i, 1), 3 * s.t[i] - 1, 1e-13);  // linear motion is reproduced exactly
    EXPECT_EQ(s.qdd(i, 0), 0.0);
  }
  EXPECT_THROW(sampleCoarseFine(f, 2, 0.0, 0.3, {0.01, 0.05}), Error);
  EXPECT_THROW(sampleFixedRate(f, 2, 0.0, 1.0, 0.0), Error);
  EXPECT_THROW(sampleFixedRate(f, 2, 1.0, 0.0, 0.01), Error);
}

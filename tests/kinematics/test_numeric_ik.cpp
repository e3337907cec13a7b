// Numeric inverse geometry: FK∘IK round trips, honest failure statuses, limits, m < 6.
#include <gtest/gtest.h>

#include <cstring>

#include "kin_test_robots.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/kinematics/numeric_ik.hpp"

namespace trajkit {
namespace {

using namespace kintest;

Robot limitedPuma() {
#ifdef TRAJKIT_HAVE_IO_MODEL
  return loadRobot("puma560");  // with the manufacturer's joint limits
#else
  Robot r = puma560();
  const double lim[6][2] = {{-160, 160}, {-225, 45}, {-45, 225}, {-110, 170}, {-100, 100}, {-266, 266}};
  for (int i = 0; i < 6; ++i) {
    r.joints[i].limits.q_min = lim[i][0] * kPi / 180;
    r.joints[i].limits.q_max = lim[i][1] * kPi / 180;
  }
  return r;
#endif
}

VecX randomWithinLimits(const Robot& r, std::mt19937& rng, double margin = 0.05) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  VecX q(r.dof());
  for (int i = 0; i < r.dof(); ++i) {
    const JointLimits& l = r.joints[i].limits;
    const double lo = std::isfinite(l.q_min) ? l.q_min + margin : -kPi, hi = std::isfinite(l.q_max) ? l.q_max - margin : kPi;
    q[i] = lo + (hi - lo) * U(rng);
  }
  return q;
}

void expectRoundTrip(const Robot& r, const Frame& target, const IkResult& res, const std::string& what) {
  ASSERT_EQ(res.status, IkStatus::Ok) << what << ": " << res.message;
  ASSERT_EQ(res.solutions.size(), 1u);
  const IkSolution& s = res.solutions[0];
  EXPECT_LT(s.residual, 1e-10) << what;
  EXPECT_TRUE(s.within_limits) << what;
  EXPECT_LT((forwardKinematics(r, s.q).matrix() - target.matrix()).cwiseAbs().maxCoeff(), 1e-10) << what;
}

TEST(NumericIk, PumaRoundTripsFromNearAndFarSeeds) {
  const Robot r = limitedPuma();
  std::mt19937 rng(31);
  NumericIkOptions far;
  far.restarts = 20;
  int total_iterations = 0, cases = 0, same_solution = 0;
  for (int trial = 0; trial < 25; ++trial) {
    const VecX q = randomWithinLimits(r, rng);
    const Frame target = forwardKinematics(r, q);
    const VecX near_seed = q + randomVec(6, rng, 0.2);
    NumericIkSummary sum;
    const IkResult near = numericInverseKinematics(r, target, near_seed, {}, &sum);
    expectRoundTrip(r, target, near, "near " + std::to_string(trial));
    // The polish takes the residual from the tolerance to rounding level, and from a near seed
    // the solver usually lands on the seed's own solution (compared modulo 2π: results are
    // wrapped to (−π, π]); near singular poses a neighbouring solution may be found instead.
    if (!near.solutions.empty()) {
      EXPECT_LT(near.solutions[0].residual, 1e-13) << "near " << trial;
      double diff = 0;
      for (int i = 0; i < 6; ++i)
        diff = std::max(diff, std::abs(std::remainder(near.solutions[0].q[i] - q[i], 2 * kPi)));
      same_solution += diff < 1e-9 ? 1 : 0;
    }
    total_iterations += sum.iterations;
    ++cases;
    const VecX far_seed = randomWithinLimits(r, rng);
    expectRoundTrip(r, target, numericInverseKinematics(r, target, far_seed, far), "far " + std::to_string(trial));
  }
  EXPECT_LT(total_iterations, 20 * cases);  // near seeds converge in a handful of LM steps
  EXPECT_GE(same_solution, cases * 4 / 5);
}

TEST(NumericIk, SevenJointRoundTrips) {
  const Robot r = sevenJoint();
  std::mt19937 rng(32);
  NumericIkOptions opt;
  opt.restarts = 20;
  for (int trial = 0; trial < 15; ++trial) {
    const VecX q = randomWithinLimits(r, rng);
    const Frame target = forwardKinematics(r, q);
    expectRoundTrip(r, target, numericInverseKinematics(r, target, VecX(q + randomVec(7, rng, 0.3)), opt), "near");
    expectRoundTrip(r, target, numericInverseKinematics(r, target, randomWithinLimits(r, rng), opt), "far");
  }
}

TEST(NumericIk, MixedChainWithXTypeJointsAndToolFrame) {
  Robot r = ibmRpy();
  r.base = Frame(rotZ(0.4), Vec3(0.1, -0.2, 0.3));
  std::mt19937 rng(33);
  for (int trial = 0; trial < 10; ++trial) {
    const VecX q = randomQ(r, rng, 0.8);
    const Frame target = forwardKinematics(r, q);
    NumericIkOptions opt;
    opt.restarts = 10;
    expectRoundTrip(r, target, numericInverseKinematics(r, target, VecX(VecX::Zero(6)), opt), "ibm+rpy");
  }
}

TEST(NumericIk, ReportsUnreachableTargetsBeyondTheReach) {
  const Robot r = limitedPuma();
  const Frame target(Mat3::Identity(), Vec3(3.0, 0.5, 0.2));
  NumericIkSummary sum;
  const IkResult res = numericInverseKinematics(r, target, VecX(VecX::Zero(6)), {}, &sum);
  EXPECT_EQ(res.status, IkStatus::Unreachable);
  EXPECT_TRUE(res.solutions.empty());
  EXPECT_FALSE(res.message.empty());
  EXPECT_GT(maximalReach(r), 0.8);
  EXPECT_LT(maximalReach(r), 3.0);
}

TEST(NumericIk, FewerThanSixJointsSucceedOnlyOnReachablePoses) {
  const Robot r = planar2r(0.7, 0.4);
  // A pose of the arm itself: solvable exactly.
  const Frame reachable = forwardKinematics(r, vec({0.6, -1.2}));
  expectRoundTrip(r, reachable, numericInverseKinematics(r, reachable, vec({0.0, 0.3})), "planar");
  // A position in the plane with an orientation the arm cannot have: honest NotConverged with the
  // least-squares residual; position only (orientation_weight = 0) then succeeds.
  Frame tilted = reachable;
  tilted.R = rotX(0.5) * reachable.R;
  const IkResult bad = numericInverseKinematics(r, tilted, vec({0.0, 0.3}));
  EXPECT_EQ(bad.status, IkStatus::NotConverged);
  ASSERT_EQ(bad.solutions.size(), 1u);
  EXPECT_GT(bad.solutions[0].residual, 0.4);
  EXPECT_NE(bad.message.find("stationary"), std::string::npos) << bad.message;
  NumericIkOptions position_only;
  position_only.orientation_weight = 0;
  const IkResult ok = numericInverseKinematics(r, tilted, vec({0.0, 0.3}), position_only);
  ASSERT_EQ(ok.status, IkStatus::Ok) << ok.message;
  EXPECT_LT((forwardKinematics(r, ok.solutions[0].q).p - tilted.p).norm(), 1e-10);
}

TEST(NumericIk, KeepsJointLimitsAndReportsNonConvergence) {
  Robot r = planar2r(0.7, 0.4);
  r.joints[1].limits.q_min = 0.2;  // elbow may only bend one way
  r.joints[1].limits.q_max = 2.5;
  const Frame target = forwardKinematics(r, vec({-0.4, 1.0}));
  NumericIkOptions opt;
  opt.orientation_weight = 0;
  const IkResult res = numericInverseKinematics(r, target, vec({0.3, -1.0}), opt);  // seed outside the limits
  ASSERT_EQ(res.status, IkStatus::Ok) << res.message;
  EXPECT_GE(res.solutions[0].q[1], 0.2);
  EXPECT_NEAR(res.solutions[0].q[1], 1.0, 1e-8);  // the mirrored solution (q2 = −1) is excluded
  // A point first reached with q2 = −1.0 (outside the limits) must be found with the other
  // elbow configuration, q2 = +1.0.
  const Frame mirrored = forwardKinematics(planar2r(0.7, 0.4), vec({0.4, -1.0}));
  const IkResult other = numericInverseKinematics(r, mirrored, vec({0.3, 1.5}), opt);
  ASSERT_EQ(other.status, IkStatus::Ok) << other.message;
  EXPECT_NEAR(other.solutions[0].q[1], 1.0, 1e-8);
  EXPECT_LT((forwardKinematics(r, other.solutions[0].q).p - mirrored.p).norm(), 1e-10);
  // One iteration from far away cannot converge: NotConverged, best iterate and residual returned.
  const Robot puma = limitedPuma();
  NumericIkOptions one;
  one.max_iterations = 1;
  const Frame t = forwardKinematics(puma, vec({0.5, -1.0, 1.5, 0.3, 0.8, -0.4}));
  const IkResult nc = numericInverseKinematics(puma, t, vec({-1.5, -2.5, 0.0, 1.0, -1.0, 2.0}), one);
  EXPECT_EQ(nc.status, IkStatus::NotConverged);
  ASSERT_EQ(nc.solutions.size(), 1u);
  EXPECT_GT(nc.solutions[0].residual, 1e-3);
  EXPECT_STREQ(toString(nc.status), "not_converged");
  EXPECT_STREQ(toString(IkStatus::Ok), "ok");
}

TEST(NumericIk, RejectsBadInput) {
  const Robot r = puma560();
  EXPECT_THROW(numericInverseKinematics(r, Frame(), VecX(VecX::Zero(5))), Error);
  Frame nan_target;
  nan_target.p.x() = std::nan("");
  try {
    numericInverseKinematics(r, nan_target, VecX(VecX::Zero(6)));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
  }
  NumericIkOptions bad;
  bad.tolerance = 0;
  EXPECT_THROW(numericInverseKinematics(r, Frame(), VecX(VecX::Zero(6)), bad), Error);
}

}  // namespace
}  // namespace trajkit

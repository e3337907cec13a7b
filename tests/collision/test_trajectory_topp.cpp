// From a certified path to a certified trajectory (spec/80 §S10 D): the TOPP of
// optimize.path_timing along the certified curve (T1, T4, T5, T6 for method: topp, both corner
// treatments, torque limits that bind) and the blend repair in the synthetic tube world (T3).
#include <gtest/gtest.h>

#include <limits>

#include "collision_fixture.hpp"
#include "trajkit/collision/plan.hpp"
#include "trajkit/collision/to_trajectory.hpp"

namespace trajkit::test {
namespace {

using namespace collision;

const VecX& qdMax() {
  static const VecX v = (VecX(6) << 2, 2, 2, 4, 4, 4).finished();
  return v;
}
const VecX& qddMax() {
  static const VecX v = (VecX(6) << 4, 4, 4, 8, 8, 8).finished();
  return v;
}

const PlanResult& shelfPlan(const CollisionWorld& w) {
  static const PlanResult p = [&] {
    const ReferenceProblem a = referenceProblem("shelf");
    PlanRequest r;
    r.start = a.start;
    r.goal.q = a.goal;
    r.seed = 42;
    return planCollisionFree(w, r);
  }();
  return p;
}

/// Distance from q to the polyline through `samples` (Euclidean, joint space).
double distanceToPolyline(const VecX& q, const std::vector<VecX>& samples) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
    const VecX d = samples[k + 1] - samples[k];
    const double l2 = d.squaredNorm();
    const double u = l2 > 0 ? std::clamp((q - samples[k]).dot(d) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, (samples[k] + u * d - q).norm());
  }
  return best;
}

TEST(Topp, ShelfTimedAlongTheCertifiedBlendCurveT1T4T5T6) {
  const auto w = referenceWorld("shelf");
  const PlanResult& p = shelfPlan(*w);
  ASSERT_EQ(p.status, PlanStatus::Solved);
  ToppOptions o;
  const ToppCertified t = toppCertified(*w, p.path, qdMax(), qddMax(), o);
  ASSERT_TRUE(t.certified) << t.message;
  ASSERT_TRUE(t.blend && t.blend->certified);
  EXPECT_TRUE(t.pathCertificate.ok);
  EXPECT_TRUE(t.problem.limits.hasTorque());  // puma_book_cell has tau_max
  // Time-optimal under the same velocity and acceleration limits: faster than the blends' own timing.
  EXPECT_LT(t.duration, t.blend->duration - 0.5);

  // T4: exact ends, at rest.
  const JointState s0 = t.state(0), s1 = t.state(t.duration);
  EXPECT_LT((s0.q - p.path.front()).norm(), 1e-12);
  EXPECT_LT((s1.q - p.path.back()).norm(), 1e-12);
  EXPECT_LT(s0.qd.norm(), 1e-12);
  EXPECT_LT(s1.qd.norm(), 1e-12);

  // T6: every output sample lies on the certified blend curve (sampled densely in its own time;
  // the chord error of that sampling is Δt²·q̈max/8 ≈ 1e-8 rad).
  const Trajectory& blend = t.blend->plan.trajectory;
  std::vector<VecX> curve;
  for (double u = 0; u <= t.blend->duration + 1e-12; u += 1e-4) curve.push_back(blend.position(blend.startTime() + u));
  double worst = 0;
  for (double u = 0; u <= t.duration; u += 0.02) worst = std::max(worst, distanceToPolyline(t.state(u).q, curve));
  EXPECT_LT(worst, 1e-7);

  // T1: certified with the clearance kept, and a dense re-check at 1 ms finds no collision.
  EXPECT_GE(t.certificate.minClearance, o.trajectory.certify.minDistance);
  for (double u = 0; u <= t.duration; u += 1e-3) ASSERT_FALSE(w->inCollision(t.state(u).q)) << u;

  // T5 for TOPP: the velocity limit holds at the gridpoints; at 1000 intervals the midpoint
  // scheme exceeds velocity, acceleration and torque limits between them by well under 1 %.
  for (int i = 0; i < 6; ++i) {
    EXPECT_LE(t.ratios.qd_points[i], 1 + 1e-9) << i;
    EXPECT_LE(t.ratios.qd_between[i], 1.01) << i;
    EXPECT_LE(t.ratios.qdd_points[i], 1.01) << i;
    EXPECT_LE(t.ratios.qdd_between[i], 1.01) << i;
    EXPECT_LE(t.ratios.tau_between[i], 1.01) << i;
    EXPECT_GE(t.qddBound[i], qddMax()[i]);
  }
  // Time-optimal: some velocity or acceleration limit is reached.
  EXPECT_GT(std::max(t.ratios.qd_points.maxCoeff(), t.ratios.qdd_points.maxCoeff()), 0.999);
}

TEST(Topp, StopCornersRestExactlyAtEveryWaypoint) {
  const auto w = referenceWorld("shelf");
  const PlanResult& p = shelfPlan(*w);
  ASSERT_EQ(p.status, PlanStatus::Solved);
  ASSERT_GE(p.path.size(), 3u);
  ToppOptions o;
  o.corners = ToppCorners::Stop;
  const ToppCertified t = toppCertified(*w, p.path, qdMax(), qddMax(), o);
  ASSERT_TRUE(t.certified) << t.message;
  EXPECT_FALSE(t.blend);
  // Each waypoint is a gridpoint with b = 0: the trajectory is there, at rest.
  const std::vector<double> corners = t.path->corners();
  ASSERT_EQ(corners.size(), p.path.size() - 2);
  for (std::size_t j = 0; j < corners.size(); ++j) {
    const auto it = std::find(t.result.s.begin(), t.result.s.end(), corners[j]);
    ASSERT_NE(it, t.result.s.end());
    const std::size_t k = static_cast<std::size_t>(it - t.result.s.begin());
    EXPECT_EQ(t.result.b[k], 0.0);
    const JointState s = t.state(t.result.t[k]);
    EXPECT_LT((s.q - p.path[j + 1]).norm(), 1e-12) << j;
    EXPECT_LT(s.qd.norm(), 1e-12) << j;
  }
  // Stopping costs time against rounding the corners.
  const ToppCertified blended = toppCertified(*w, p.path, qdMax(), qddMax(), ToppOptions{});
  EXPECT_GT(t.duration, blended.duration);
}

TEST(Topp, TorqueLimitsThatBindSlowTheTimingDown) {
  Robot weak = pumaCell();
  weak.joints[0].limits.tau_max = 3;  // the base joint (no gravity) needs up to 9.9 N m at the acceleration limits
  const CollisionWorld w(weak, referenceProblem("shelf").scene, buildAcm(weak, AcmOptions{}));
  const PlanResult& p = shelfPlan(*referenceWorld("shelf"));
  ASSERT_EQ(p.status, PlanStatus::Solved);
  const ToppCertified strong = toppCertified(*referenceWorld("shelf"), p.path, qdMax(), qddMax(), ToppOptions{});
  const ToppCertified t = toppCertified(w, p.path, qdMax(), qddMax(), ToppOptions{});
  ASSERT_TRUE(t.certified) << t.message;
  EXPECT_GT(t.duration, strong.duration + 1e-3);
  EXPECT_GT(t.ratios.tau_points[0], 0.999);
  EXPECT_LE(t.ratios.tau_between[0], 1.01);
  ToppOptions noTorque;
  noTorque.torque = false;
  const ToppCertified free = toppCertified(w, p.path, qdMax(), qddMax(), noTorque);
  EXPECT_FALSE(free.problem.limits.hasTorque());
  EXPECT_NEAR(free.duration, strong.duration, 1e-9 * strong.duration + 1e-6);
}

/// §S10 T3: the synthetic tube world clr(q) = ρ − r_min·dist₂(q, P) around a certified polyline
/// P; it is D-Lipschitz for the PUMA bound r, and every corner blend leaves the tube.
TEST(BlendRepair, TerminatesInTheTubeWorldT3) {
  const VecX r = referenceWorld("shelf")->displacementBound();
  const double rMin = r.minCoeff(), rho = 1e-3;
  std::vector<VecX> P;
  P.push_back((VecX(6) << 0, 0, 0, 0, 0, 0).finished());
  P.push_back((VecX(6) << 1.2, 0.3, -0.2, 0.5, 0, 0.4).finished());
  P.push_back((VecX(6) << 1.0, 1.6, -0.5, 0.2, 0.8, 0.9).finished());
  P.push_back((VecX(6) << -0.3, 1.9, 0.6, -0.6, 1.2, 0.1).finished());
  P.push_back((VecX(6) << -0.8, 0.7, 1.5, -0.4, 0.4, -0.9).finished());
  const ClearanceFunction tube = [&](const VecX& q) -> std::pair<double, std::string> {
    return {rho - rMin * distanceToPolyline(q, P), "tube"};
  };
  TrajectoryOptions o;
  const BlendedTrajectory b = blendCertified(tube, r, P, qdMax(), qddMax(), o);
  const int m = static_cast<int>(P.size()) - 1;  // m − 1 = 3 interior via points
  ASSERT_TRUE(b.certified);
  EXPECT_LE(b.rounds, 4 * (m - 1) + 1);
  // Every original interior via point was refined (≤ 3 insertions) and then stopped at.
  EXPECT_LE(b.insertions, 3 * (m - 1));
  EXPECT_GE(b.stopCount, 1);
  for (std::size_t k = 0; k < b.waypoints.size(); ++k) {
    if (!b.stops[k]) continue;
    bool original = false;
    for (const VecX& p : P) original = original || (p - b.waypoints[k]).norm() == 0;
    EXPECT_TRUE(original) << "only original via points are stopped at (" << k << ")";
  }
  // The trajectory stays inside the tube: dist₂(q(t), P) < ρ/r_min (dense check at 1 ms).
  const Trajectory& t = b.plan.trajectory;
  double worst = 0;
  for (double u = 0; u <= b.duration; u += 1e-3) worst = std::max(worst, distanceToPolyline(t.position(t.startTime() + u), P));
  EXPECT_LT(worst, rho / rMin);
  EXPECT_LT((t.position(t.startTime() + b.duration) - P.back()).norm(), 1e-12);
}

}  // namespace
}  // namespace trajkit::test

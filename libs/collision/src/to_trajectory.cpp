#include "trajkit/collision/to_trajectory.hpp"

#include <algorithm>
#include <limits>

#include "trajkit/core/error.hpp"

namespace trajkit::collision {

JointPlannerInput blendInput(const std::vector<VecX>& W, const std::vector<bool>& stops, const VecX& qdMax,
                             const VecX& qddMax, BlendKind blend) {
  JointPlannerInput in;
  in.q_start = W.front();
  for (std::size_t k = 1; k < W.size(); ++k) {
    JointViaPoint v;
    v.q = W[k];
    v.exact = stops[k];
    in.via.push_back(v);
  }
  in.qd_max = qdMax;
  in.qdd_max = qddMax;
  in.blend = blend;
  return in;
}

BlendedTrajectory blendCertified(const CollisionWorld& world, const std::vector<VecX>& path, const VecX& qdMax,
                                 const VecX& qddMax, const TrajectoryOptions& o) {
  if (path.size() < 2) throwBadInput("a trajectory needs at least a start and a goal");
  BlendedTrajectory out;
  std::vector<VecX> W = path;
  std::vector<bool> stops(W.size(), false);
  std::vector<int> origin(W.size());  // the original interior via point a waypoint belongs to (−1: ends, inserted)
  for (std::size_t k = 0; k < W.size(); ++k) origin[k] = k == 0 || k + 1 == W.size() ? -1 : static_cast<int>(k);
  std::vector<int> tries(path.size(), 0);
  const int interior = static_cast<int>(path.size()) - 2;
  const int maxRounds = 4 * std::max(interior, 0) + 1;
  for (int round = 0; round < maxRounds + 1; ++round) {
    out.rounds = round + 1;
    out.plan = planJoint(blendInput(W, stops, qdMax, qddMax, o.blend));
    const Trajectory& traj = out.plan.trajectory;
    const double t0 = traj.startTime(), T = out.plan.duration;
    out.certificate = certifyTrajectory(
        world, [&](double t) { return traj.position(t0 + t); }, T - t0, o.checkDt, qddMax, o.certify);
    if (out.certificate.ok) {
      out.certified = true;
      break;
    }
    if (round == maxRounds) break;
    // The failing blend: segment j's blend window is [start_j, start_j + 2τ] around its B.
    const double tf = t0 + out.certificate.failT;
    const double tau = out.plan.tau;
    int best = -1;
    double bestGap = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < out.plan.via_reports.size(); ++j) {
      const ViaPointReport& r = out.plan.via_reports[j];
      if (r.via_index < 0 || r.duplicate) continue;  // the start and stop copies lie on segments
      const double a = out.plan.segment_starts[j], b = a + 2 * tau;
      const double gap = tf < a ? a - tf : (tf > b ? tf - b : 0.0);
      if (gap < bestGap) bestGap = gap, best = r.via_index + 1;  // via index i is waypoint i + 1
    }
    if (best < 1 || best + 1 >= static_cast<int>(W.size())) break;  // no interior blend to repair
    const int k = best;
    const int id = origin[k];
    if (!stops[k] && (id < 0 || tries[id] >= o.maxInsertionsPerVia)) {
      stops[k] = true;  // exact pass with a stop (4.22)
      ++out.stopCount;
      if (id >= 0) tries[id] = std::numeric_limits<int>::max();
      continue;
    }
    if (stops[k]) break;  // a stopped via point cannot fail (its blends lie on the segments)
    ++tries[id];
    const VecX before = 0.5 * (W[k - 1] + W[k]), after = 0.5 * (W[k] + W[k + 1]);
    W.insert(W.begin() + k + 1, after);
    stops.insert(stops.begin() + k + 1, false);
    origin.insert(origin.begin() + k + 1, -1);
    W.insert(W.begin() + k, before);
    stops.insert(stops.begin() + k, false);
    origin.insert(origin.begin() + k, -1);
    ++out.insertions;  // one insertion = the two midpoints around W[k] (§S4.3)
  }
  out.waypoints = W;
  out.stops = stops;
  out.duration = out.plan.duration - out.plan.trajectory.startTime();
  return out;
}

}  // namespace trajkit::collision

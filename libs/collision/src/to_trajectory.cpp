#include "trajkit/collision/to_trajectory.hpp"

#include <algorithm>
#include <cmath>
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
  return blendCertified(clearanceFunction(world), world.displacementBound(), path, qdMax, qddMax, o);
}

BlendedTrajectory blendCertified(const ClearanceFunction& clearance, const VecX& r, const std::vector<VecX>& path,
                                 const VecX& qdMax, const VecX& qddMax, const TrajectoryOptions& o) {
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
        clearance, r, [&](double t) { return traj.position(t0 + t); }, T - t0, o.checkDt, qddMax, o.certify);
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

namespace trajkit::collision {

const char* toString(ToppCorners corners) { return corners == ToppCorners::Blend ? "blend" : "stop"; }

namespace {

/// The certified blend curve as a geometric path q(s), evaluated exactly from the
/// continuous-time plan (no resampling, so every TOPP sample lies on the certified curve).
/// Between the blend-window ends [start_j, start_j + 2τ] the curve is a polynomial in time.
/// Where the plan moves at both ends of such a piece, s is the plan's time (q′ = q̇, q″ = q̈;
/// quartic blends make this C², (4.43)). A window that starts or ends at rest (the start, the
/// stop of the duplicated final point (4.22), a repair stop) lies on one straight waypoint
/// segment (§S4.1) and is re-parameterised linearly with q′ = the moving end's velocity v
/// over Δs = τ (the rest blend covers vτ, since W(τ) = τ): with time as the parameter q′
/// would vanish at the rest point, and TOPP cannot leave or reach a point where the path
/// speed is zero. Two rest ends that meet inside the path are a corner (TOPP stops there).
class BlendCurvePath final : public optimize::GeometricPath {
 public:
  explicit BlendCurvePath(const JointPlan& plan) : trajectory_(plan.trajectory) {
    const double t0 = plan.trajectory.startTime(), t1 = plan.duration;
    std::vector<double> b = {t0, t1}, times;
    for (double a : plan.segment_starts)
      for (double x : {a, a + 2 * plan.tau})
        if (x > t0 && x < t1) b.push_back(x);
    std::sort(b.begin(), b.end());
    for (double x : b)
      if (times.empty() || x - times.back() > 1e-9 * std::max(1.0, t1)) times.push_back(x);
    times.back() = t1;
    const double vTol = 1e-9 * std::max(1.0, plan.max_velocity.size() ? plan.max_velocity.maxCoeff() : 1.0);
    auto atRest = [&](double t) { return trajectory_.velocity(t).lpNorm<Eigen::Infinity>() <= vTol; };
    double s = 0;
    bool previousEndsAtRest = false;
    for (std::size_t j = 0; j + 1 < times.size(); ++j) {
      const double x = times[j], y = times[j + 1];
      const bool restX = atRest(x), restY = atRest(y);
      if (atRest(0.5 * (x + y))) continue;  // a polynomial piece at rest in its middle is at rest throughout
      Piece p;
      p.s0 = s;
      p.t0 = x;
      p.linear = restX || restY;
      if (p.linear) {
        p.q0 = trajectory_.position(x);
        p.dq = trajectory_.velocity(restX ? y : x);
        p.s1 = s + 0.5 * (y - x);
        p.q1 = trajectory_.position(y);
      } else {
        p.s1 = s + (y - x);
      }
      if (restX && previousEndsAtRest && !pieces_.empty()) corners_.push_back(s);
      previousEndsAtRest = restY;
      pieces_.push_back(p);
      s = p.s1;
    }
    if (pieces_.empty()) throwBadInput("the blended trajectory does not move");
  }
  int dof() const override { return trajectory_.dof(); }
  double sEnd() const override { return pieces_.back().s1; }
  void eval(double s, VecX& q, VecX& dq, VecX& ddq) const override { evalPiece(pieceAt(s, false), s, q, dq, ddq); }
  void evalBefore(double s, VecX& q, VecX& dq, VecX& ddq) const override { evalPiece(pieceAt(s, true), s, q, dq, ddq); }
  std::vector<double> breakpoints() const override {
    std::vector<double> b = {0.0};
    for (const Piece& p : pieces_) b.push_back(p.s1);
    return b;
  }
  std::vector<double> corners() const override { return corners_; }

 private:
  struct Piece {
    double s0 = 0, s1 = 0, t0 = 0;
    bool linear = false;
    VecX q0, q1, dq;  ///< linear pieces: q = q0 + (s − s0)·dq, ending exactly at q1
  };
  /// The piece that starts at s (before: that ends at s).
  std::size_t pieceAt(double s, bool before) const {
    for (std::size_t j = 0; j < pieces_.size(); ++j)
      if (before ? s <= pieces_[j].s1 : s < pieces_[j].s1) return j;
    return pieces_.size() - 1;
  }
  void evalPiece(std::size_t j, double s, VecX& q, VecX& dq, VecX& ddq) const {
    const Piece& p = pieces_[j];
    const double u = std::clamp(s, p.s0, p.s1) - p.s0;
    if (p.linear) {
      q = u == p.s1 - p.s0 ? p.q1 : VecX(p.q0 + u * p.dq);
      dq = p.dq;
      ddq = VecX::Zero(p.dq.size());
      return;
    }
    JointState st = trajectory_.state(p.t0 + u);
    q = std::move(st.q);
    dq = std::move(st.qd);
    ddq = std::move(st.qdd);
  }
  Trajectory trajectory_;
  std::vector<Piece> pieces_;
  std::vector<double> corners_;
};

}  // namespace

JointState ToppCertified::state(double t) const {
  double s = 0, sd = 0, sdd = 0;
  optimize::toppPhaseState(result, t, s, sd, sdd);
  VecX q, dq, ddq;
  path->eval(s, q, dq, ddq);
  // (§O4.8) q̇ = q′ṡ, q̈ = q′s̈ + q″ṡ²
  return {q, dq * sd, dq * sdd + ddq * (sd * sd)};
}

ToppCertified toppCertified(const CollisionWorld& world, const std::vector<VecX>& path, const VecX& qdMax,
                            const VecX& qddMax, const ToppOptions& o) {
  if (path.size() < 2) throwBadInput("a trajectory needs at least a start and a goal");
  const Robot& robot = world.robot();
  const int n = robot.dof();
  ToppCertified out;
  if (o.corners == ToppCorners::Blend) {
    TrajectoryOptions to = o.trajectory;
    to.blend = BlendKind::Quartic;
    out.blend = blendCertified(world, path, qdMax, qddMax, to);
    out.pathCertificate = out.blend->certificate;
    if (!out.blend->certified) {
      out.message = "the quartic-blend curve through the path is not certified after " + std::to_string(out.blend->insertions) +
                    " insertions and " + std::to_string(out.blend->stopCount) + " stops";
      return out;
    }
    out.path = std::make_shared<BlendCurvePath>(out.blend->plan);
  } else {
    MatX W(static_cast<Eigen::Index>(path.size()), n);
    for (std::size_t k = 0; k < path.size(); ++k) W.row(static_cast<Eigen::Index>(k)) = path[k].transpose();
    out.path = std::make_shared<optimize::PolylinePath>(W, optimize::makeKnots(W, optimize::KnotSpacing::Chord));
    out.pathCertificate = certifyPath(world, path, o.trajectory.certify);
    if (!out.pathCertificate.ok) {
      out.message = "the polyline is not certified (segment " + std::to_string(out.pathCertificate.failedSegment) + ")";
      return out;
    }
  }
  optimize::ToppProblem& p = out.problem;
  p.robot = &robot;
  p.path = out.path.get();
  p.limits.qd_max = qdMax;
  p.limits.qdd_max = qddMax;
  if (o.torque) {
    VecX tau(n);
    bool any = false;
    for (int i = 0; i < n; ++i) {
      tau[i] = robot.joints[i].limits.tau_max;
      any = any || std::isfinite(tau[i]);
    }
    if (any) p.limits.tau_max = tau;
  }
  p.grid = optimize::breakpointGrid(*out.path, o.intervals);
  out.result = optimize::solveToppReachability(p);
  if (!out.result.ok()) {
    out.message = "time-optimal timing failed (" + std::string(optimize::name(out.result.status)) + "): " + out.result.message;
    return out;
  }
  out.duration = out.result.duration;
  out.ratios = optimize::toppLimitRatios(p, out.result, 10);
  out.qddBound = qddMax;
  for (int i = 0; i < n; ++i) {
    double worst = 1;
    for (double r : {out.ratios.qdd_points[i], out.ratios.qdd_between[i]})
      if (std::isfinite(r)) worst = std::max(worst, r);
    out.qddBound[i] = qddMax[i] * worst;
  }
  // §S4.4: the timing does not move the curve, so the curve's certificate covers it; the
  // output is checked once more at check_dt (§S4.2) against numerical drift.
  out.certificate = certifyTrajectory(
      world, [&](double t) { return out.state(t).q; }, out.duration, o.trajectory.checkDt, out.qddBound, o.trajectory.certify);
  out.certified = out.certificate.ok;
  if (!out.certified)
    out.message = "the time-optimal trajectory fails its check_dt re-check (§S4.2) at t = " + std::to_string(out.certificate.failT) +
                  " s (" + out.certificate.minPair + ")";
  return out;
}

}  // namespace trajkit::collision

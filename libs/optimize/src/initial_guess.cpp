// Initial guesses (spec/70 §O5.1).
#include "trajkit/optimize/initial_guess.hpp"

#include <algorithm>
#include <cmath>

#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/rnea.hpp"
#include "trajkit/planning/joint_planner.hpp"

namespace trajkit::optimize {

namespace {

constexpr int kSamplesPerPhase = 400;

/// Appends a sampled segment [t0, t0 + T] of f(τ) → (q, qd, qdd), τ ∈ [0, T].
template <class F>
void appendSegment(std::vector<double>& t, std::vector<VecX>& q, std::vector<VecX>& qd, std::vector<VecX>& qdd,
                   double t0, double T, int samples, F&& f) {
  for (int s = t.empty() ? 0 : 1; s <= samples; ++s) {
    const double tau = T * s / samples;
    VecX a, b, c;
    f(tau, a, b, c);
    t.push_back(t0 + tau);
    q.push_back(a), qd.push_back(b), qdd.push_back(c);
  }
}

InitialGuess pack(std::vector<double> t, const std::vector<VecX>& q, const std::vector<VecX>& qd,
                  const std::vector<VecX>& qdd, std::vector<double> phases, const char* source) {
  InitialGuess g;
  const int n = static_cast<int>(q.front().size());
  const int m = static_cast<int>(t.size());
  g.q.resize(m, n), g.qd.resize(m, n), g.qdd.resize(m, n);
  for (int k = 0; k < m; ++k) {
    g.q.row(k) = q[static_cast<std::size_t>(k)].transpose();
    g.qd.row(k) = qd[static_cast<std::size_t>(k)].transpose();
    g.qdd.row(k) = qdd[static_cast<std::size_t>(k)].transpose();
  }
  g.t = std::move(t);
  g.phase_durations = std::move(phases);
  g.source = source;
  return g;
}

/// Rest-to-rest quintic duration within the limits: peaks 15/8·d/T (velocity), 10/√3·d/T².
double quinticDuration(const VecX& d, const JointLimits& l) {
  double T = 0;
  for (int i = 0; i < d.size(); ++i) {
    const double di = std::abs(d[i]);
    if (di == 0) continue;
    if (std::isfinite(l.qd_max[i])) T = std::max(T, 15.0 / 8.0 * di / l.qd_max[i]);
    if (std::isfinite(l.qdd_max[i])) T = std::max(T, std::sqrt(10.0 / std::sqrt(3.0) * di / l.qdd_max[i]));
  }
  return T > 0 ? T : 1.0;
}

}  // namespace

InitialGuess straight(const CollocationProblem& p) {
  const std::vector<VecX> w = waypoints(p);
  std::vector<double> t, phases;
  std::vector<VecX> q, qd, qdd;
  double t0 = 0;
  for (std::size_t s = 0; s + 1 < w.size(); ++s) {
    const VecX a = w[s], d = w[s + 1] - w[s];
    const double T = quinticDuration(d, p.limits);
    // q = a + d·(10σ³ − 15σ⁴ + 6σ⁵)
    appendSegment(t, q, qd, qdd, t0, T, kSamplesPerPhase, [&](double tau, VecX& x, VecX& v, VecX& acc) {
      const double s1 = tau / T;
      x = a + d * (10 * std::pow(s1, 3) - 15 * std::pow(s1, 4) + 6 * std::pow(s1, 5));
      v = d * (30 * s1 * s1 - 60 * std::pow(s1, 3) + 30 * std::pow(s1, 4)) / T;
      acc = d * (60 * s1 - 180 * s1 * s1 + 120 * std::pow(s1, 3)) / (T * T);
    });
    phases.push_back(T);
    t0 += T;
  }
  return pack(std::move(t), q, qd, qdd, std::move(phases), "straight");
}

InitialGuess fromPlanner(const CollocationProblem& p, BlendKind blend) {
  const Robot& robot = *p.robot;
  const int n = p.dof();
  const std::vector<VecX> w = waypoints(p);
  VecX qd_max = p.limits.qd_max, qdd_max = p.limits.qdd_max;
  // §O5.1 item 2: limits the planner needs, estimated from the torque limits where missing.
  const MatX H = crba(robot, w.front(), p.dynamics);
  for (int i = 0; i < n; ++i) {
    double maxMove = 0;
    for (std::size_t s = 0; s + 1 < w.size(); ++s) maxMove = std::max(maxMove, std::abs(w[s + 1][i] - w[s][i]));
    if (!std::isfinite(qdd_max[i])) {
      double g = 0;
      for (const VecX& q : w) g = std::max(g, std::abs(computeGravity(robot, q)[i]));
      const double margin = std::min(p.limits.tau_max[i], -p.limits.tau_min[i]) - (p.dynamics.gravity ? g : 0.0);
      if (!std::isfinite(margin)) qdd_max[i] = std::isfinite(qd_max[i]) ? 4 * qd_max[i] : 10.0;
      else if (margin <= 0) throwNumerical("initial guess: gravity exceeds the torque limit of joint " + std::to_string(i + 1));
      else qdd_max[i] = margin / H(i, i);
    }
    if (!std::isfinite(qd_max[i])) qd_max[i] = std::max(1e-3, std::sqrt(qdd_max[i] * std::max(maxMove, 1e-3)));
  }
  JointPlannerInput in;
  in.q_start = w.front();
  in.qd_max = qd_max;
  in.qdd_max = qdd_max;
  in.blend = blend;
  for (std::size_t v = 1; v < w.size(); ++v) {
    JointViaPoint via;
    via.q = w[v];
    via.exact = v + 1 < w.size() && p.vias[v - 1].stop;
    in.via.push_back(via);
  }
  const JointPlan plan = planJoint(in);
  // Phase boundaries at the nominal passages of the (non-duplicate) vias.
  std::vector<double> bounds{0.0};
  for (const ViaPointReport& r : plan.via_reports)
    if (!r.duplicate && r.via_index >= 0 && r.via_index + 1 < static_cast<int>(w.size()) - 1)
      bounds.push_back(r.nominal_time);
  bounds.push_back(plan.duration);
  std::vector<double> t, phases;
  std::vector<VecX> q, qd, qdd;
  for (std::size_t s = 0; s + 1 < bounds.size(); ++s) {
    const double T = bounds[s + 1] - bounds[s];
    phases.push_back(T);
    appendSegment(t, q, qd, qdd, bounds[s], T, kSamplesPerPhase, [&](double tau, VecX& x, VecX& v, VecX& a) {
      const JointState st = plan.trajectory.state(bounds[s] + tau);
      x = st.q, v = st.qd, a = st.qdd;
    });
  }
  return pack(std::move(t), q, qd, qdd, std::move(phases), "planner");
}

InitialGuess fromSamples(const CollocationProblem& p, std::vector<double> t, MatX q, MatX qd, MatX qdd) {
  InitialGuess g;
  const double t0 = t.front();
  for (double& x : t) x -= t0;
  const double T = t.back();
  double prev = 0;
  const double V = static_cast<double>(p.vias.size());
  for (std::size_t v = 0; v < p.vias.size(); ++v) {
    const double tv = p.vias[v].time ? *p.vias[v].time : T * static_cast<double>(v + 1) / (V + 1);
    g.phase_durations.push_back(tv - prev);
    prev = tv;
  }
  g.phase_durations.push_back(T - prev);
  g.t = std::move(t);
  g.q = std::move(q), g.qd = std::move(qd), g.qdd = std::move(qdd);
  g.source = "file";
  return g;
}

double hollerbachScale(const Robot& robot, const DynamicsOptions& options, const InitialGuess& g,
                       const JointLimits& l) {
  DynamicsOptions noFriction = options;
  noFriction.friction = false;  // §O5.1 item 4: friction off for this estimate
  double c2 = 1;
  for (int k = 0; k < static_cast<int>(g.t.size()); ++k) {
    const VecX q = g.q.row(k).transpose(), qd = g.qd.row(k).transpose(), qdd = g.qdd.row(k).transpose();
    const VecX tau = rnea(robot, q, qd, qdd, noFriction);
    const VecX G = options.gravity ? computeGravity(robot, q) : VecX::Zero(q.size());
    for (int i = 0; i < q.size(); ++i) {
      const double D = tau[i] - G[i];
      const double up = l.tau_max[i] - G[i], down = G[i] - l.tau_min[i];
      if (!(up > 0) || !(down > 0))
        throwNumerical("initial guess: gravity torque " + std::to_string(G[i]) + " of joint " + std::to_string(i + 1) +
                       " at t = " + std::to_string(g.t[static_cast<std::size_t>(k)]) +
                       " s is outside the torque limits (static infeasibility)");
      if (D > 0 && std::isfinite(up)) c2 = std::max(c2, D / up);
      if (D < 0 && std::isfinite(down)) c2 = std::max(c2, -D / down);
    }
  }
  return std::sqrt(c2);
}

InitialGuess scaleTime(const InitialGuess& g, double c) {
  InitialGuess s = g;
  for (double& t : s.t) t *= c;
  s.qd /= c;
  s.qdd /= c * c;
  for (double& T : s.phase_durations) T *= c;
  s.time_scale = g.time_scale * c;
  return s;
}

InitialGuess withDuration(const InitialGuess& g, double T) {
  InitialGuess s = scaleTime(g, T / g.duration());
  s.time_scale = g.time_scale;
  return s;
}

void sampleGuess(const InitialGuess& g, double t, VecX& q, VecX& qd, VecX& qdd) {
  const auto& ts = g.t;
  if (t <= ts.front()) {
    q = g.q.row(0).transpose(), qd = g.qd.row(0).transpose(), qdd = g.qdd.row(0).transpose();
    return;
  }
  const int m = static_cast<int>(ts.size());
  if (t >= ts.back()) {
    q = g.q.row(m - 1).transpose(), qd = g.qd.row(m - 1).transpose(), qdd = g.qdd.row(m - 1).transpose();
    return;
  }
  const int k = static_cast<int>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin()) - 1;
  const double s = (t - ts[static_cast<std::size_t>(k)]) / (ts[static_cast<std::size_t>(k + 1)] - ts[static_cast<std::size_t>(k)]);
  q = ((1 - s) * g.q.row(k) + s * g.q.row(k + 1)).transpose();
  qd = ((1 - s) * g.qd.row(k) + s * g.qd.row(k + 1)).transpose();
  qdd = ((1 - s) * g.qdd.row(k) + s * g.qdd.row(k + 1)).transpose();
}

}  // namespace trajkit::optimize

// Well-posedness and pre-solve checks of a collocation problem (spec/70 §O3.2, §O5.3).
#include "trajkit/optimize/collocation_problem.hpp"

#include <cmath>

#include "trajkit/core/error.hpp"
#include "trajkit/core/format.hpp"
#include "trajkit/dynamics/rnea.hpp"

namespace trajkit::optimize {

std::vector<VecX> waypoints(const CollocationProblem& p) {
  std::vector<VecX> w{p.start.q};
  for (const Via& v : p.vias) w.push_back(v.q);
  w.push_back(p.goal.q);
  return w;
}

void guessFrameWaypoints(CollocationProblem& p) {
  VecX prev = p.start.q;
  const auto guess = [&](const FrameTarget& t, const std::string& what) {
    try {
      return frameGuess(*p.robot, t, prev, p.limits.q_min, p.limits.q_max);
    } catch (const Error& e) {
      throwNumerical(what + ": " + e.message());
    }
  };
  for (std::size_t v = 0; v < p.vias.size(); ++v) {
    if (p.vias[v].frame) p.vias[v].q = guess(*p.vias[v].frame, "vias[" + std::to_string(v) + "]");
    prev = p.vias[v].q;
  }
  if (p.goal.frame) p.goal.q = guess(*p.goal.frame, "goal");
}

namespace {

[[noreturn]] void fail(const std::string& key, const std::string& message) {
  SourceLocation where;
  where.key = key;
  throwBadInput(message, where);
}

// Rest-to-rest double-integrator minimum time over distance d (§O5.3 item 2).
double restToRestTime(double d, double v, double a) {
  if (d == 0) return 0;
  const bool hv = std::isfinite(v), ha = std::isfinite(a);
  if (hv && ha) return d >= v * v / a ? d / v + v / a : 2 * std::sqrt(d / a);
  if (hv) return d / v;
  if (ha) return 2 * std::sqrt(d / a);
  return 0;
}

void checkState(const CollocationProblem& p, const VecX& q, const std::string& key, bool rest) {
  const int n = p.dof();
  if (q.size() != n) fail(key + ".q", "expected " + std::to_string(n) + " joint values, got " + std::to_string(q.size()));
  for (int i = 0; i < n; ++i)
    if (q[i] < p.limits.q_min[i] || q[i] > p.limits.q_max[i])
      fail(key + ".q", "joint " + std::to_string(i + 1) + " = " + formatNumber(q[i]) + " is outside its limits [" +
                           formatNumber(p.limits.q_min[i]) + ", " + formatNumber(p.limits.q_max[i]) + "]");
  if (!rest || !p.dynamics.gravity) return;
  // §O5.3 item 1: holding a rest state needs |g_i(q)| within the torque limits.
  const VecX g = computeGravity(*p.robot, q);
  for (int i = 0; i < n; ++i)
    if (g[i] > p.limits.tau_max[i] || g[i] < p.limits.tau_min[i])
      fail(key + ".q", "static infeasibility: holding joint " + std::to_string(i + 1) + " at rest needs " +
                           formatNumber(g[i]) + " N·m of gravity torque, the limits allow [" + formatNumber(p.limits.tau_min[i]) +
                           ", " + formatNumber(p.limits.tau_max[i]) + "]");
}

bool isRest(const std::optional<VecX>& qd) { return qd && qd->isZero(0); }

}  // namespace

double kinematicMinimumTime(const CollocationProblem& p) {
  // Frame waypoints are skipped: the distance between the joint waypoints around them is at
  // most the travel through them (triangle inequality), so the bound stays valid.
  std::vector<VecX> w{p.start.q};
  for (const Via& v : p.vias)
    if (!v.frame) w.push_back(v.q);
  if (!p.goal.frame) w.push_back(p.goal.q);
  double T = 0;
  for (int i = 0; i < p.dof(); ++i) {
    double travel = 0;
    for (std::size_t s = 0; s + 1 < w.size(); ++s) travel += std::abs(w[s + 1][i] - w[s][i]);
    T = std::max(T, restToRestTime(travel, p.limits.qd_max[i], p.limits.qdd_max[i]));
  }
  return T;
}

std::vector<std::string> checkWellPosed(const CollocationProblem& p) {
  std::vector<std::string> warnings;
  if (!p.robot) throwBadInput("collocation problem without a robot");
  const int n = p.dof();
  try {
    validate(p.limits, n);
  } catch (const Error& e) {
    fail(e.message().substr(0, e.message().find(':')), e.message().substr(e.message().find(':') + 2));
  }
  const auto& w = p.objective;
  if (w.time < 0 || w.energy < 0 || w.jerk < 0 || w.acceleration < 0 || w.reg_torque < 0 || w.reg_jerk < 0)
    fail("objective", "weights must be >= 0");
  if (!(w.time + w.energy + w.jerk + w.acceleration > 0))
    fail("objective", "every objective weight is 0; expected at least one of time, energy, jerk, acceleration > 0");
  if (p.intervals < 2) fail("transcription.intervals", "expected at least 2 intervals");
  if (p.form == DynamicsForm::Forward) {
    // q̈ is not a variable there: terms and boundary values in q̈ would be nonlinear rows.
    if (w.jerk + w.acceleration + w.reg_jerk > 0)
      fail("transcription.dynamics", "the forward-dynamics form supports the time and energy objectives only (jerk, "
                                     "acceleration and jerk regularisation need q̈ as variables); expected dynamics: inverse");
    if (p.start.qdd || p.goal.qdd)
      fail("transcription.dynamics", "boundary accelerations (start/goal qdd) need dynamics: inverse (q̈ is not a "
                                     "variable of the forward-dynamics form); expected qdd: free");
  }
  int given = 0, free_phases = 0;
  for (const Via& v : p.vias)
    if (v.intervals) given += *v.intervals; else ++free_phases;
  if (p.time.last_intervals) given += *p.time.last_intervals; else ++free_phases;
  if (given + free_phases > p.intervals)
    fail("transcription.intervals", std::to_string(p.intervals) + " intervals cannot give every one of the " +
                                        std::to_string(p.numPhases()) + " phases at least one");

  const bool startRest = isRest(p.start.qd), goalRest = isRest(p.goal.qd);
  checkState(p, p.start.q, "start", startRest);
  // A frame goal's or via's q is only the initial guess (within the limits by construction);
  // its static feasibility is up to the solver.
  if (!p.goal.frame) checkState(p, p.goal.q, "goal", goalRest);
  for (std::size_t v = 0; v < p.vias.size(); ++v)
    if (!p.vias[v].frame) checkState(p, p.vias[v].q, "vias[" + std::to_string(v) + "]", p.vias[v].stop);
  const auto checkVel = [&](const std::optional<VecX>& x, const VecX& lim, const std::string& key) {
    if (!x) return;
    if (x->size() != n) fail(key, "expected " + std::to_string(n) + " values, got " + std::to_string(x->size()));
    for (int i = 0; i < n; ++i)
      if (std::abs((*x)[i]) > lim[i])
        fail(key, "joint " + std::to_string(i + 1) + " = " + formatNumber((*x)[i]) + " exceeds its limit " + formatNumber(lim[i]) +
                      " (infeasible boundary state)");
  };
  checkVel(p.start.qd, p.limits.qd_max, "start.qd");
  checkVel(p.goal.qd, p.limits.qd_max, "goal.qd");
  checkVel(p.start.qdd, p.limits.qdd_max, "start.qdd");
  checkVel(p.goal.qdd, p.limits.qdd_max, "goal.qdd");

  // Via times strictly increasing and inside (0, T).
  double prev = 0;
  for (std::size_t v = 0; v < p.vias.size(); ++v) {
    if (!p.vias[v].time) continue;
    const double t = *p.vias[v].time;
    const std::string key = "vias[" + std::to_string(v) + "].time";
    if (!(t > prev)) fail(key, "via times must increase strictly and be > 0 (got " + formatNumber(t) + " after " + formatNumber(prev) + ")");
    if (p.time.fixed && !(t < p.time.T)) fail(key, "via time " + formatNumber(t) + " s is not before the end T = " + formatNumber(p.time.T) + " s");
    prev = t;
  }

  // §O3.2 rule 1: minimum time needs a limit on every moving joint (or T_min); an energy, jerk
  // or acceleration term alone already keeps T away from 0 (their costs grow as T⁻³, T⁻⁵).
  const std::vector<VecX> wps = waypoints(p);
  if (w.time > 0 && w.energy + w.jerk + w.acceleration == 0 && !p.time.fixed && !(p.time.T_min > 1e-3))
    for (int i = 0; i < n; ++i) {
      bool moves = false;
      for (std::size_t s = 0; s + 1 < wps.size(); ++s) moves = moves || wps[s + 1][i] != wps[s][i];
      if (moves && !std::isfinite(p.limits.qd_max[i]) && !std::isfinite(p.limits.qdd_max[i]) &&
          !std::isfinite(p.limits.tau_max[i]) && !std::isfinite(p.limits.tau_min[i]))
        fail("objective.time", "minimum time is unbounded: joint " + std::to_string(i + 1) +
                                   " moves but has no velocity, acceleration or torque limit (and time.bounds has no "
                                   "lower bound above 0.001 s); give a limit");
    }
  // §O3.2 rule 2: a free T with only energy/jerk/acceleration drives T → ∞.
  if (w.time == 0 && !p.time.fixed) {
    if (!p.time.T_max_given)
      fail("time.mode", "a free duration with only energy, jerk or acceleration weights is ill-posed (the cost falls "
                        "as T grows, T → ∞); fix T (time.mode: fixed) or add objective.time > 0 or time.bounds");
    warnings.push_back("free T without a time weight: the optimum is T = T_max = " + formatNumber(p.time.T_max) + " s");
  }
  // §O5.3 item 2: a fixed T shorter than the kinematic minimum.
  if (p.time.fixed) {
    if (!(p.time.T > 0)) fail("time.T", "expected a positive duration");
    const double Tkin = kinematicMinimumTime(p);
    if (p.time.T < Tkin)
      fail("time.T", "T = " + formatNumber(p.time.T) + " s is shorter than the kinematic minimum " + formatNumber(Tkin) +
                         " s that the velocity and acceleration limits allow");
  }
  return warnings;
}

}  // namespace trajkit::optimize

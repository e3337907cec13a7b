#include "trajkit/optimize/topp_problem.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/rnea.hpp"

namespace trajkit::optimize {

const char* toString(ToppScheme scheme) {
  switch (scheme) {
    case ToppScheme::Midpoint: return "midpoint";
    case ToppScheme::Interpolation: return "interpolation";
    case ToppScheme::Collocation: return "collocation";
  }
  return "?";
}

std::vector<double> uniformGrid(const GeometricPath& path, int N) {
  if (N < 1) throwBadInput("a TOPP grid needs at least 1 interval, got " + std::to_string(N));
  const double s0 = path.sStart(), s1 = path.sEnd();
  std::vector<double> g(static_cast<std::size_t>(N) + 1);
  for (int k = 0; k <= N; ++k) g[k] = s0 + (s1 - s0) * double(k) / double(N);  // like LinSpaced(N+1, s0, s1)
  g.back() = s1;
  return g;
}

std::vector<double> breakpointGrid(const GeometricPath& path, int N) {
  if (N < 1) throwBadInput("a TOPP grid needs at least 1 interval, got " + std::to_string(N));
  std::vector<double> bp = path.breakpoints();
  const double s0 = path.sStart(), s1 = path.sEnd();
  bp.push_back(s0);
  bp.push_back(s1);
  std::sort(bp.begin(), bp.end());
  bp.erase(std::unique(bp.begin(), bp.end()), bp.end());
  // Fill each piece with ⌈N·length/total⌉ uniform intervals (at least one).
  std::vector<double> g;
  for (std::size_t j = 0; j + 1 < bp.size(); ++j) {
    const double a = bp[j], b = bp[j + 1];
    const int k = std::max(2, static_cast<int>(std::ceil(N * (b - a) / (s1 - s0) - 1e-9)));  // two: b = 0 at both ends of a piece between corners
    for (int i = 0; i < k; ++i) g.push_back(a + (b - a) * double(i) / double(k));
  }
  g.push_back(s1);
  return g;
}

namespace {

void requireLength(const VecX& v, int n, const char* name) {
  if (v.size() != 0 && v.size() != n)
    throwBadInput(std::string("limits.") + name + ": expected " + std::to_string(n) + " values (one per joint), got " +
                  std::to_string(v.size()));
}
std::string joint(int i) { return "joint " + std::to_string(i + 1); }

}  // namespace

void validate(const ToppProblem& p) {
  if (!p.path) throwBadInput("TOPP problem without a path");
  const GeometricPath& path = *p.path;
  const int n = path.dof();
  const PathLimits& l = p.limits;
  if (!(p.w_time >= 0) || !(p.w_energy >= 0) || !(p.w_time + p.w_energy > 0))
    throwBadInput("objective: expected time >= 0 and energy >= 0, at least one of them > 0");
  if (p.w_energy > 0 && !l.hasTorque())
    throwBadInput("objective.energy: the energy term ∫‖τ‖² dt needs torque limits (tau_max), which also normalise it");
  requireLength(l.qd_max, n, "qd_max");
  requireLength(l.qdd_min, n, "qdd_min");
  requireLength(l.qdd_max, n, "qdd_max");
  requireLength(l.tau_min, n, "tau_min");
  requireLength(l.tau_max, n, "tau_max");
  for (int i = 0; i < l.qd_max.size(); ++i)
    if (!(l.qd_max[i] > 0)) throwBadInput("limits.qd_max: " + joint(i) + ": expected a positive velocity limit, got " + std::to_string(l.qd_max[i]));
  for (int i = 0; i < l.qdd_max.size(); ++i)
    if (!(l.qdd_max[i] > 0)) throwBadInput("limits.qdd_max: " + joint(i) + ": expected a positive acceleration limit, got " + std::to_string(l.qdd_max[i]));
  for (int i = 0; i < l.qdd_min.size(); ++i)
    if (!(l.qdd_min[i] < 0)) throwBadInput("limits.qdd_min: " + joint(i) + ": expected a negative acceleration limit, got " + std::to_string(l.qdd_min[i]));
  if (l.hasTorque()) {
    if (!p.robot) throwBadInput("torque limits need the robot");
    if (p.robot->dof() != n)
      throwBadInput("the path has " + std::to_string(n) + " joints, the robot " + std::to_string(p.robot->dof()));
    for (int i = 0; i < n; ++i) {
      const double hi = l.tau_max.size() ? l.tau_max[i] : INFINITY;
      const double lo = l.tau_min.size() ? l.tau_min[i] : (l.tau_max.size() ? -l.tau_max[i] : -INFINITY);
      if (l.tau_max.size() && !(l.tau_max[i] > 0) && !l.tau_min.size())
        throwBadInput("limits.tau_max: " + joint(i) + ": expected a positive torque limit, got " + std::to_string(l.tau_max[i]));
      if (!(lo < hi)) throwBadInput("limits: " + joint(i) + ": expected tau_min < tau_max, got " + std::to_string(lo) + " ≥ " + std::to_string(hi));
    }
  }
  if (p.robot && p.robot->dof() != n)
    throwBadInput("the path has " + std::to_string(n) + " joints, the robot " + std::to_string(p.robot->dof()));
  if (!(p.sd_start >= 0) || !std::isfinite(p.sd_start)) throwBadInput("boundary.sd_start: expected a finite value ≥ 0");
  if (!(p.sd_end >= 0) || !std::isfinite(p.sd_end)) throwBadInput("boundary.sd_end: expected a finite value ≥ 0");
  const std::vector<double>& g = p.grid;
  if (g.size() < 2) throwBadInput("the TOPP grid needs at least 2 gridpoints");
  const double tolS = 1e-12 * std::max(1.0, std::abs(path.sEnd() - path.sStart()));
  if (std::abs(g.front() - path.sStart()) > tolS || std::abs(g.back() - path.sEnd()) > tolS)
    throwBadInput("the TOPP grid must run from s = " + std::to_string(path.sStart()) + " to s = " + std::to_string(path.sEnd()));
  for (std::size_t k = 1; k < g.size(); ++k)
    if (!(g[k] > g[k - 1]))
      throwBadInput("the TOPP grid must increase strictly: gridpoint " + std::to_string(k) + " (s = " + std::to_string(g[k]) +
                    ") does not follow s = " + std::to_string(g[k - 1]) + " (a zero-length interval)");
  for (double c : path.corners()) {
    const auto it = std::lower_bound(g.begin(), g.end(), c - tolS);
    if (it == g.end() || std::abs(*it - c) > tolS)
      throwBadInput("the path has a corner at s = " + std::to_string(c) +
                    " that is not a gridpoint (the motion stops there): use grid: breakpoints");
  }
}

void toppInverseDynamics(const ToppProblem& p, const VecX& q, const VecX& qd, const VecX& qdd, DynamicsWorkspace& ws, VecX& tau) {
  rnea<double>(*p.robot, q, qd, qdd, ws, tau, p.dynamics);
}

}  // namespace trajkit::optimize

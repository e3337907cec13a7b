#include "trajkit/optimize/path_coefficients.hpp"

#include <algorithm>
#include <cmath>

#include "format.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/rnea.hpp"

namespace trajkit::optimize {
namespace {

constexpr double kBMaxCap = 1e12;  // the LP-boundedness guard of §O4.6

struct Evaluator {
  const ToppProblem& p;
  bool torque;
  DynamicsWorkspace ws;
  DynamicsOptions id;  // the problem's gravity/armature, friction off (Coulomb added by hand)
  VecX q, dq, ddq, zero, tau0, tau1;

  explicit Evaluator(const ToppProblem& problem) : p(problem), torque(problem.limits.hasTorque()) {
    const int n = p.path->dof();
    id = p.dynamics;
    id.friction = false;
    zero = VecX::Zero(n);
    if (torque) ws.resize(n);
  }

  void resize(PointCoefficients& pc, int count) const {
    const int n = p.path->dof();
    pc.s.resize(count);
    pc.q.resize(n, count);
    pc.dq.resize(n, count);
    pc.ddq.resize(n, count);
    if (torque) {
      pc.m.resize(n, count);
      pc.c.resize(n, count);
      pc.g.resize(n, count);
    }
  }

  /// Point j of pc at s, from the piece that starts (before = false) or ends (true) there.
  void fill(PointCoefficients& pc, int j, double s, bool before) {
    if (before) p.path->evalBefore(s, q, dq, ddq);
    else p.path->eval(s, q, dq, ddq);
    pc.s[j] = s;
    pc.q.col(j) = q;
    pc.dq.col(j) = dq;
    pc.ddq.col(j) = ddq;
    if (!torque) return;
    // (§O4.1) g = ID(q, 0, 0), m = ID(q, 0, q′) − g, c = ID(q, q′, q″) − g
    const Robot& robot = *p.robot;
    rnea<double>(robot, q, zero, zero, ws, tau0, id);
    rnea<double>(robot, q, zero, dq, ws, tau1, id);
    pc.m.col(j) = tau1 - tau0;
    rnea<double>(robot, q, dq, ddq, ws, tau1, id);
    pc.c.col(j) = tau1 - tau0;
    if (p.dynamics.friction)  // exact Coulomb term |G|·Tc(sign q′), valid because ṡ > 0
      for (int i = 0; i < robot.dof(); ++i) {
        const Actuator& a = robot.actuators[i];
        const double G = std::abs(a.G);
        if (dq[i] > 0) tau0[i] += G * a.Tc_pos;
        else if (dq[i] < 0) tau0[i] += G * a.Tc_neg;
      }
    pc.g.col(j) = tau0;
  }
};

double velocityBound(const VecX& dq, const VecX& qd_max) {
  double b = kBMaxCap;
  for (int i = 0; i < qd_max.size(); ++i)
    if (std::isfinite(qd_max[i]) && dq[i] != 0) b = std::min(b, (qd_max[i] / dq[i]) * (qd_max[i] / dq[i]));
  return b;
}

}  // namespace

PathCoefficients computePathCoefficients(const ToppProblem& p) {
  PathCoefficients pc;
  Evaluator ev(p);
  const int K = static_cast<int>(p.grid.size());
  ev.resize(pc.grid, K);
  for (int k = 0; k < K; ++k) ev.fill(pc.grid, k, p.grid[k], k == K - 1);
  // corners: the gridpoints at the path's corners (validate() checked they are gridpoints)
  const double tolS = 1e-12 * std::max(1.0, std::abs(p.path->sEnd() - p.path->sStart()));
  for (double c : p.path->corners()) {
    const auto it = std::lower_bound(p.grid.begin(), p.grid.end(), c - tolS);
    if (it != p.grid.end() && std::abs(*it - c) <= tolS) pc.corner_k.push_back(static_cast<int>(it - p.grid.begin()));
  }
  ev.resize(pc.before_corner, static_cast<int>(pc.corner_k.size()));
  for (std::size_t j = 0; j < pc.corner_k.size(); ++j) ev.fill(pc.before_corner, static_cast<int>(j), p.grid[pc.corner_k[j]], true);
  if (p.scheme == ToppScheme::Midpoint) {
    ev.resize(pc.mid, K - 1);
    for (int k = 0; k + 1 < K; ++k) ev.fill(pc.mid, k, 0.5 * (p.grid[k] + p.grid[k + 1]), false);
  }
  pc.b_max.resize(K);
  for (int k = 0; k < K; ++k) pc.b_max[k] = velocityBound(pc.grid.dq.col(k), p.limits.qd_max);
  for (int k : pc.corner_k) pc.b_max[k] = 0;
  return pc;
}

namespace {

struct Bounds {
  VecX lo, hi;
};

/// Per-joint bounds of a family; empty when the family has no finite bound.
Bounds accelerationBounds(const PathLimits& l, int n) {
  if (l.qdd_max.size() == 0 && l.qdd_min.size() == 0) return {};
  Bounds b{VecX::Constant(n, -INFINITY), VecX::Constant(n, INFINITY)};
  if (l.qdd_max.size()) b.hi = l.qdd_max;
  if (l.qdd_min.size()) b.lo = l.qdd_min;
  else if (l.qdd_max.size()) b.lo = -l.qdd_max;
  return b;
}
Bounds torqueBounds(const PathLimits& l, int n) {
  if (!l.hasTorque()) return {};
  Bounds b{VecX::Constant(n, -INFINITY), VecX::Constant(n, INFINITY)};
  if (l.tau_max.size()) b.hi = l.tau_max;
  if (l.tau_min.size()) b.lo = l.tau_min;
  else if (l.tau_max.size()) b.lo = -l.tau_max;
  return b;
}

struct RowBuilder {
  StageRows& r;
  void add(RowKind kind, int joint, double s, double alpha, double beta, double lo, double hi) {
    if (!std::isfinite(lo) && !std::isfinite(hi)) return;
    double scale = 1.0;
    if (std::isfinite(lo)) scale = std::max(scale, std::abs(lo));
    if (std::isfinite(hi)) scale = std::max(scale, std::abs(hi));
    if (std::max(std::abs(alpha), std::abs(beta)) <= 1e-14 * scale) {
      if (lo <= 0 && 0 <= hi) return;
      throwBadInput(std::string(kind == RowKind::Torque ? "torque" : "acceleration") + " limit of joint " +
                    std::to_string(joint + 1) + " excluded at s = " + num(s) + ": the bound [" + num(lo) + ", " + num(hi) +
                    "] does not contain 0 and no speed can change that");
    }
    r.alpha.push_back(alpha);
    r.beta.push_back(beta);
    r.lo.push_back(lo);
    r.hi.push_back(hi);
    r.tag.push_back({kind, joint, s});
  }
};

}  // namespace

StageRows buildStageRows(const PathCoefficients& pc, const ToppProblem& p) {
  const int n = p.path->dof();
  const int N = pc.grid.size() - 1;
  const Bounds acc = accelerationBounds(p.limits, n), trq = torqueBounds(p.limits, n);
  StageRows rows;
  RowBuilder out{rows};
  const int families = (acc.lo.size() ? 1 : 0) + (trq.lo.size() ? 1 : 0);
  const int perPoint = families * n * (p.scheme == ToppScheme::Interpolation ? 2 : 1);
  rows.offset.reserve(N + 1);
  for (auto* v : {&rows.alpha, &rows.beta, &rows.lo, &rows.hi}) v->reserve(static_cast<std::size_t>(perPoint) * N);
  rows.tag.reserve(static_cast<std::size_t>(perPoint) * N);

  // Static check (§O10 T-P9): the robot must be able to hold the path at rest at every gridpoint.
  if (trq.lo.size())
    for (int k = 0; k <= N; ++k)
      for (int i = 0; i < n; ++i) {
        const double g = pc.grid.g(i, k);
        if (g > trq.hi[i] || g < trq.lo[i])
          throwBadInput("the static torque of joint " + std::to_string(i + 1) + " at s = " + num(pc.grid.s[k]) + " (gridpoint " +
                        std::to_string(k) + ") is " + num(g) + " N·m, beyond its limits [" + num(trq.lo[i]) + ", " +
                        num(trq.hi[i]) + "]: the robot cannot hold the path there");
      }

  // One family's rows from the coefficients (M, C) at one point.
  auto family = [&](const Bounds& b, RowKind kind, const PointCoefficients& at, int j, double d, int where) {
    const MatX& M = kind == RowKind::Torque ? at.m : at.dq;
    const MatX& C = kind == RowKind::Torque ? at.c : at.ddq;
    for (int i = 0; i < n; ++i) {
      const double Mi = M(i, j), Ci = C(i, j);
      double lo = b.lo[i], hi = b.hi[i];
      if (kind == RowKind::Torque) {
        lo -= at.g(i, j);
        hi -= at.g(i, j);
      }
      switch (where) {
        case 0:  // midpoint (§O4.4): α = −M/(2Δ) + C/2, β = M/(2Δ) + C/2
          out.add(kind, i, at.s[j], -Mi / (2 * d) + Ci / 2, Mi / (2 * d) + Ci / 2, lo, hi);
          break;
        case 1:  // at s_k with (a_k, b_k): α = −M_k/(2Δ) + C_k, β = M_k/(2Δ)
          out.add(kind, i, at.s[j], -Mi / (2 * d) + Ci, Mi / (2 * d), lo, hi);
          break;
        case 2:  // at s_{k+1} with (a_k, b_{k+1}): α = −M_{k+1}/(2Δ), β = M_{k+1}/(2Δ) + C_{k+1}
          out.add(kind, i, at.s[j], -Mi / (2 * d), Mi / (2 * d) + Ci, lo, hi);
          break;
      }
    }
  };
  auto point = [&](const PointCoefficients& at, int j, double d, int where) {
    if (acc.lo.size()) family(acc, RowKind::Acceleration, at, j, d, where);
    if (trq.lo.size()) family(trq, RowKind::Torque, at, j, d, where);
  };
  for (int k = 0; k < N; ++k) {
    rows.offset.push_back(static_cast<int>(rows.alpha.size()));
    const double d = p.grid[k + 1] - p.grid[k];
    if (p.scheme == ToppScheme::Midpoint) {
      point(pc.mid, k, d, 0);
      // q̈ also at both gridpoints, with the interval's (a_k, b_k) and (a_k, b_{k+1}) as the time
      // law has them: the midpoint row bounds only the mean q̈ of the interval, and on a
      // rest-to-rest spline q̈ = q′a + q″b at the ends of the first and last intervals
      // exceeded q̈max by up to 1.99× [measured on the clamped spline, K = 100…1000].
      // Torque rows stay at the midpoint only (the §O7 midpoint tables).
      if (acc.lo.size()) {
        family(acc, RowKind::Acceleration, pc.grid, k, d, 1);
        const auto c = std::find(pc.corner_k.begin(), pc.corner_k.end(), k + 1);
        if (c != pc.corner_k.end()) family(acc, RowKind::Acceleration, pc.before_corner, static_cast<int>(c - pc.corner_k.begin()), d, 2);
        else family(acc, RowKind::Acceleration, pc.grid, k + 1, d, 2);
      }
      continue;
    }
    point(pc.grid, k, d, 1);
    if (p.scheme == ToppScheme::Interpolation) {
      const auto c = std::find(pc.corner_k.begin(), pc.corner_k.end(), k + 1);
      if (c != pc.corner_k.end()) point(pc.before_corner, static_cast<int>(c - pc.corner_k.begin()), d, 2);
      else point(pc.grid, k + 1, d, 2);
    }
  }
  rows.offset.push_back(static_cast<int>(rows.alpha.size()));
  return rows;
}

}  // namespace trajkit::optimize

#include "trajkit/planning/continuity.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace trajkit {
namespace {

/// Distance of x from the interval between a and b.
double outside(double x, double a, double b) {
  const double lo = std::min(a, b), hi = std::max(a, b);
  return x < lo ? lo - x : (x > hi ? x - hi : 0.0);
}

void consider(JumpReport& r, double jump, const VecX& t, Eigen::Index k, int joint, const MatX& x) {
  if (!(jump > r.max_jump)) return;
  r.max_jump = jump;
  r.t = t[k];
  r.t_after = t[k + 1];
  r.joint = joint;
  r.before = x(k, joint);
  r.after = x(k + 1, joint);
}

}  // namespace

ContinuityReport continuityReport(const VecX& t, const MatX& q, const MatX& qd, const MatX& qdd,
                                  const std::vector<ContinuityGuarantee>& guarantees, const ContinuityOptions& options) {
  const Eigen::Index m = t.size(), n = q.cols();
  if (q.rows() != m || qd.rows() != m || qdd.rows() != m || qd.cols() != n || qdd.cols() != n)
    throw std::invalid_argument("continuityReport: t, q, qd, qdd must have one row per sample and equal columns");
  if (guarantees.size() != 1 && static_cast<Eigen::Index>(guarantees.size()) != n)
    throw std::invalid_argument("continuityReport: one guarantee per joint, or one for all");
  const auto guarantee = [&](int i) { return guarantees.size() == 1 ? guarantees[0] : guarantees[i]; };

  ContinuityReport r;
  for (Eigen::Index k = 0; k + 1 < m; ++k) {
    const double dt = t[k + 1] - t[k];
    JumpReport interval;  // the largest velocity jump of this interval
    for (int i = 0; i < n; ++i) {
      consider(r.position, outside(q(k + 1, i) - q(k, i), dt * qd(k, i), dt * qd(k + 1, i)), t, k, i, q);
      const double velocityJump = outside(qd(k + 1, i) - qd(k, i), dt * qdd(k, i), dt * qdd(k + 1, i));
      consider(r.velocity, velocityJump, t, k, i, qd);
      if (velocityJump > options.velocity_tolerance) consider(interval, velocityJump, t, k, i, qd);
      // The neighbouring changes of q̈ stand for the jerk; at the ends, the nearest change and
      // its linear extrapolation (2Δ₁ − Δ₂), which bracket a smooth q̈ to second order.
      const auto delta = [&](Eigen::Index j) { return qdd(j + 1, i) - qdd(j, i); };
      const Eigen::Index last = m - 2;  // index of the last interval
      double a = 0, b = 0;
      if (k > 0 && k < last) {
        a = delta(k - 1);
        b = delta(k + 1);
      } else if (last >= 2) {
        const Eigen::Index near = k == 0 ? 1 : last - 1, far = k == 0 ? 2 : last - 2;
        a = delta(near);
        b = 2 * delta(near) - delta(far);
      } else if (last == 1) {
        a = b = delta(k == 0 ? 1 : 0);
      }
      consider(r.acceleration, outside(delta(k), a, b), t, k, i, qdd);
    }
    if (interval.joint >= 0) {
      ++r.velocity_jump_count;
      interval.guaranteed = guarantee(interval.joint).velocity;
      if (static_cast<int>(r.velocity_jumps.size()) < options.max_listed) r.velocity_jumps.push_back(interval);
    }
  }
  bool allPosition = true, allVelocity = true, allAcceleration = true;
  for (int i = 0; i < n; ++i) {
    allPosition = allPosition && guarantee(i).position;
    allVelocity = allVelocity && guarantee(i).velocity;
    allAcceleration = allAcceleration && guarantee(i).acceleration;
  }
  r.position.guaranteed = r.position.joint < 0 ? allPosition : guarantee(r.position.joint).position;
  r.velocity.guaranteed = r.velocity.joint < 0 ? allVelocity : guarantee(r.velocity.joint).velocity;
  r.acceleration.guaranteed = r.acceleration.joint < 0 ? allAcceleration : guarantee(r.acceleration.joint).acceleration;
  return r;
}

}  // namespace trajkit

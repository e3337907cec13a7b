// Piecewise evaluation of a planned joint trajectory, plus a tabulated conveyor signal.
#include "trajkit/planning/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "trajkit/core/error.hpp"

namespace trajkit {

// ----- conveyor table ------------------------------------------------------------------------

ConveyorSignal conveyorTable(const std::vector<std::pair<double, double>>& samples) {
  if (samples.size() < 2) throwBadInput("conveyor table needs at least 2 samples (t, s)");
  for (size_t i = 0; i < samples.size(); ++i) {
    if (!std::isfinite(samples[i].first) || !std::isfinite(samples[i].second))
      throwBadInput("conveyor table sample " + std::to_string(i) + " is not finite");
    if (i > 0 && !(samples[i].first > samples[i - 1].first))
      throwBadInput("conveyor table times must increase strictly (sample " + std::to_string(i) +
                    ")");
  }
  auto data = std::make_shared<std::vector<std::pair<double, double>>>(samples);
  // Index of the interval [t_i, t_{i+1}) containing t, or −1 / n−1 outside.
  auto interval = [data](double t) -> long {
    const auto& d = *data;
    if (t < d.front().first) return -1;
    if (t >= d.back().first) return static_cast<long>(d.size()) - 1;
    auto it = std::upper_bound(d.begin(), d.end(), t,
                               [](double x, const std::pair<double, double>& p) { return x < p.first; });
    return static_cast<long>(it - d.begin()) - 1;
  };
  return [data, interval](double t) {
    const auto& d = *data;
    const long i = interval(t);
    if (i < 0) return ConveyorState{d.front().second, 0.0, 0.0};
    if (i >= static_cast<long>(d.size()) - 1) return ConveyorState{d.back().second, 0.0, 0.0};
    const double dt = d[i + 1].first - d[i].first;
    const double slope = (d[i + 1].second - d[i].second) / dt;
    return ConveyorState{d[i].second + (t - d[i].first) * slope, slope, 0.0};
  };
}

// ----- Trajectory ------------------------------------------------------------------------------

Trajectory::Trajectory(std::vector<TrajectorySegment> segments, ConveyorSignal conveyor)
    : segments_(std::move(segments)), conveyor_(std::move(conveyor)) {
  for (size_t j = 0; j < segments_.size(); ++j) {
    const auto& s = segments_[j];
    if (s.plan.B.size() != segments_.front().plan.B.size())
      throwBadInput("trajectory segments must have one dimension");
    if (s.k.size() != 0 && s.k.size() != s.plan.B.size())
      throwBadInput("trajectory segment " + std::to_string(j) + ": k has the wrong size");
    if (s.k.size() != 0 && !conveyor_)
      throwBadInput("trajectory segment " + std::to_string(j) + " has a conveyor term but no signal");
    if (j > 0) {
      const double e = segments_[j - 1].end();
      if (std::abs(s.start - e) > 1e-12 * std::max(1.0, std::abs(e)))
        throwBadInput("trajectory segment " + std::to_string(j) + " does not start where segment " +
                      std::to_string(j - 1) + " ends");
    }
  }
}

int Trajectory::dof() const {
  return segments_.empty() ? 0 : static_cast<int>(segments_.front().plan.B.size());
}

double Trajectory::startTime() const { return segments_.empty() ? 0.0 : segments_.front().start; }

double Trajectory::endTime() const { return segments_.empty() ? 0.0 : segments_.back().end(); }

int Trajectory::segmentAt(double t) const {
  if (segments_.empty()) throwBadInput("empty trajectory");
  // Last segment whose start ≤ t: at a switch instant the NEW segment (relative −τ) is used;
  // both give the same state (T-J1).
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t,
                             [](double x, const TrajectorySegment& s) { return x < s.start; });
  if (it == segments_.begin()) return 0;
  return static_cast<int>(it - segments_.begin()) - 1;
}

JointState Trajectory::state(double t) const {
  if (segments_.empty()) throwBadInput("empty trajectory");
  if (!std::isfinite(t)) throwBadInput("trajectory evaluated at a non-finite time");
  // Outside [start, end] the robot is at rest: the start point before, the final point after.
  const bool before = t < startTime();
  const bool after = t > endTime();
  const double te = before ? startTime() : after ? endTime() : t;
  const TrajectorySegment& seg = segments_[segmentAt(te)];
  const double tr = seg.relative(te);
  JointState st{seg.plan.pos(tr), seg.plan.vel(tr), seg.plan.acc(tr)};
  if (seg.k.size() != 0) {
    // §4.4.2 step 2: q(t) = P(t) + k·(s(t) − s₁), and its derivatives.
    const ConveyorState c = conveyor_(te);
    st.q += seg.k * (c.s - seg.s1);
    st.qd += seg.k * c.sd;
    st.qdd += seg.k * c.sdd;
  }
  if (before || after) {
    st.qd.setZero();
    st.qdd.setZero();
  }
  return st;
}

VecX Trajectory::position(double t) const { return state(t).q; }
VecX Trajectory::velocity(double t) const { return state(t).qd; }
VecX Trajectory::acceleration(double t) const { return state(t).qdd; }

std::vector<double> Trajectory::switchTimes() const {
  std::vector<double> out;
  for (const auto& s : segments_) out.push_back(s.start);
  if (!segments_.empty()) out.push_back(endTime());
  return out;
}

}  // namespace trajkit

#include "trajkit/sim/torque_profile.hpp"

#include <algorithm>
#include <cmath>

#include "trajkit/core/error.hpp"

namespace trajkit {

TorqueProfile::TorqueProfile(Function f) : function_(std::move(f)) {
  if (!function_) throwBadInput("TorqueProfile: the torque function is empty");
}

TorqueProfile::TorqueProfile(VecX times, MatX values, Interpolation interpolation)
    : times_(std::move(times)), values_(std::move(values)), interpolation_(interpolation) {
  if (times_.size() == 0) throwBadInput("TorqueProfile: the table has no samples");
  if (values_.rows() != times_.size())
    throwBadInput("TorqueProfile: " + std::to_string(times_.size()) + " times but " +
                  std::to_string(values_.rows()) + " rows of torques (expected one row per time)");
  if (!times_.allFinite() || !values_.allFinite())
    throwBadInput("TorqueProfile: times and torques must be finite numbers");
  for (Eigen::Index i = 1; i < times_.size(); ++i)
    if (!(times_[i] > times_[i - 1]))
      throwBadInput("TorqueProfile: times must be strictly increasing (sample " + std::to_string(i) +
                    " at t = " + std::to_string(times_[i]) + " s)");
}

void TorqueProfile::evaluateTable(double t, VecX& tau) const {
  const Eigen::Index last = times_.size() - 1;
  if (t <= times_[0]) { tau = values_.row(0).transpose(); return; }
  if (t >= times_[last]) { tau = values_.row(last).transpose(); return; }
  // i: the last sample with t_i <= t (binary search; 0 <= i < last here).
  const double* begin = times_.data();
  const Eigen::Index i = std::upper_bound(begin, begin + times_.size(), t) - begin - 1;
  if (interpolation_ == Interpolation::ZeroOrder) {
    tau = values_.row(i).transpose();
    return;
  }
  const double s = (t - times_[i]) / (times_[i + 1] - times_[i]);
  tau = ((1 - s) * values_.row(i) + s * values_.row(i + 1)).transpose();
}

VecX TorqueProfile::at(double t) const {
  if (std::isnan(t)) throwBadInput("TorqueProfile: time is NaN");
  VecX tau;
  if (function_) {
    tau = function_(t);
  } else {
    evaluateTable(t, tau);
  }
  return tau;
}

void TorqueProfile::compute(double t, const VecX& /*q*/, const VecX& /*qd*/, VecX& tau) {
  const Eigen::Index n = tau.size();
  if (function_) {
    VecX out = function_(t);
    if (out.size() != n)
      throwBadInput("TorqueProfile: the torque function returned " + std::to_string(out.size()) +
                    " values for a robot with " + std::to_string(n) + " joints");
    tau = std::move(out);
    return;
  }
  if (values_.cols() != n)
    throwBadInput("TorqueProfile: the table has " + std::to_string(values_.cols()) +
                  " columns for a robot with " + std::to_string(n) + " joints");
  evaluateTable(t, tau);
}

}  // namespace trajkit

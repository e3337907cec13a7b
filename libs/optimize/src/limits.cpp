// Joint-limit vectors (spec/70 §O0, §O2.5).
#include "trajkit/optimize/limits.hpp"

#include <cmath>
#include <sstream>

#include "trajkit/core/error.hpp"

namespace trajkit::optimize {

JointLimits unlimited(int n) {
  const double inf = std::numeric_limits<double>::infinity();
  JointLimits l;
  l.q_min = VecX::Constant(n, -inf);
  l.q_max = VecX::Constant(n, inf);
  l.qd_max = VecX::Constant(n, inf);
  l.qdd_max = VecX::Constant(n, inf);
  l.tau_min = VecX::Constant(n, -inf);
  l.tau_max = VecX::Constant(n, inf);
  return l;
}

JointLimits fromRobot(const Robot& robot) {
  const int n = robot.dof();
  JointLimits l = unlimited(n);
  for (int i = 0; i < n; ++i) {
    const auto& r = robot.joints[static_cast<std::size_t>(i)].limits;
    l.q_min[i] = r.q_min;
    l.q_max[i] = r.q_max;
    l.qd_max[i] = r.qd_max;
    l.qdd_max[i] = r.qdd_max;
    l.tau_max[i] = r.tau_max;
    l.tau_min[i] = -r.tau_max;
  }
  return l;
}

namespace {

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void checkSize(const VecX& v, int n, const char* key) {
  if (v.size() != n)
    throwBadInput(std::string("limits.") + key + ": " + std::to_string(v.size()) +
                  " values for a robot with " + std::to_string(n) + " joints; expected " +
                  std::to_string(n));
  for (int i = 0; i < n; ++i)
    if (std::isnan(v[i]))
      throwBadInput(std::string("limits.") + key + ": joint " + std::to_string(i + 1) +
                    " is NaN; expected a number or null");
}

void checkPositive(const VecX& v, const char* key) {
  for (int i = 0; i < v.size(); ++i)
    if (!(v[i] > 0))
      throwBadInput(std::string("limits.") + key + ": joint " + std::to_string(i + 1) + " is " +
                    number(v[i]) + "; expected a positive number or null");
}

}  // namespace

void validate(const JointLimits& l, int n) {
  checkSize(l.q_min, n, "q_min");
  checkSize(l.q_max, n, "q_max");
  checkSize(l.qd_max, n, "qd_max");
  checkSize(l.qdd_max, n, "qdd_max");
  checkSize(l.tau_min, n, "tau_min");
  checkSize(l.tau_max, n, "tau_max");
  checkPositive(l.qd_max, "qd_max");
  checkPositive(l.qdd_max, "qdd_max");
  checkPositive(l.tau_max, "tau_max");
  for (int i = 0; i < n; ++i) {
    if (!(l.q_min[i] < l.q_max[i]))
      throwBadInput("limits: joint " + std::to_string(i + 1) + " has q_min = " + number(l.q_min[i]) +
                    " >= q_max = " + number(l.q_max[i]) + "; expected q_min < q_max");
    if (!(l.tau_min[i] < l.tau_max[i]))
      throwBadInput("limits: joint " + std::to_string(i + 1) + " has tau_min = " +
                    number(l.tau_min[i]) + " >= tau_max = " + number(l.tau_max[i]) +
                    "; expected tau_min < tau_max");
  }
}

}  // namespace trajkit::optimize

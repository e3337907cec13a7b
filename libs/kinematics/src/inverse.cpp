#include "trajkit/kinematics/inverse.hpp"

#include <algorithm>
#include <cmath>

#include "trajkit/core/angle.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/kinematics/forward.hpp"

namespace trajkit {
namespace {

/// Joint-space distance with revolute differences taken modulo 2π.
double jointDistance(const Robot& robot, const VecX& a, const VecX& b) {
  double s = 0;
  for (int i = 0; i < robot.dof(); ++i) {
    const double d = robot.joints[i].revolute() ? angleDiff(a[i], b[i]) : a[i] - b[i];
    s += d * d;
  }
  return std::sqrt(s);
}

IkResult analyticInverse(const Robot& robot, const Frame& T_BE, const AnalyticIkOptions& o) {
  const std::string& f = robot.ik_family;
  if (f == "puma_book") return pumaBookInverse(robot, T_BE, o);
  if (f == "puma560") return puma560Inverse(robot, T_BE, o);
  if (f == "elbow") return elbowInverse(robot, T_BE, o);
  if (f == "stanford") return stanfordInverse(robot, T_BE, o);
  if (f == "scara") return scaraInverse(robot, T_BE, o);
  throwBadInput("robot '" + robot.name + "': unknown ik_family '" + f +
                "' (expected puma_book, puma560, elbow, stanford or scara)");
}

}  // namespace

IkResult inverseGeometry(const Robot& robot, const Frame& T_BE, const InverseGeometryOptions& options) {
  const bool has_seed = options.seed.size() != 0;
  if (has_seed) checkJointVector(robot, options.seed.size());
  if (!robot.ik_family.empty() && !options.force_numeric) {
    AnalyticIkOptions o = options.analytic;
    if (o.q_ref.size() == 0 && has_seed) o.q_ref = options.seed;
    IkResult r = analyticInverse(robot, T_BE, o);
    if (has_seed && options.sort_by_seed)
      std::stable_sort(r.solutions.begin(), r.solutions.end(), [&](const IkSolution& a, const IkSolution& b) {
        return jointDistance(robot, a.q, options.seed) < jointDistance(robot, b.q, options.seed);
      });
    return r;
  }
  NumericIkOptions n = options.numeric;
  n.restarts = std::max(n.restarts, options.restarts);
  const VecX seed = has_seed ? options.seed : VecX::Zero(robot.dof());
  return numericInverseKinematics(robot, T_BE, seed, n);
}

std::string indicators(const Robot& robot, const VecX& q) { return analyticIndicators(robot, q); }

}  // namespace trajkit

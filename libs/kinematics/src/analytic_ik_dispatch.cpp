#include "analytic_ik_common.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/kinematics/forward.hpp"

namespace trajkit {

std::string analyticIndicators(const Robot& robot, const VecX& q) {
  checkJointVector(robot, q.size());
  if (robot.ik_family.empty()) return "";
  const AnalyticIkOptions options;
  const analytic_ik::Context ctx(robot, options, robot.ik_family.c_str());
  if (robot.ik_family == "puma_book") return analytic_ik::pumaBookIndicators(ctx, q);
  if (robot.ik_family == "puma560") return analytic_ik::puma560Indicators(ctx, q);
  if (robot.ik_family == "elbow") return analytic_ik::elbowIndicators(ctx, q);
  if (robot.ik_family == "stanford") return analytic_ik::stanfordIndicators(ctx, q);
  if (robot.ik_family == "scara") return analytic_ik::scaraIndicators(ctx, q);
  throwBadInput("robot '" + robot.name + "': unknown ik_family '" + robot.ik_family +
                "' (expected puma_book, puma560, elbow, stanford or scara)");
}

}  // namespace trajkit

#include "trajkit/model/robot.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "trajkit/core/error.hpp"

namespace trajkit {
namespace {

bool finite(const Eigen::Ref<const MatX>& m) { return m.allFinite(); }

std::string jointKey(int i, const char* field) {
  return "joints[" + std::to_string(i) + "]." + field;
}

void checkRotation(const Mat3& r, const std::string& what) {
  if (!r.allFinite() || (r.transpose() * r - Mat3::Identity()).norm() > 1e-6 ||
      std::abs(r.determinant() - 1.0) > 1e-6)
    throwBadInput(what + " rotation is not orthonormal with determinant +1");
}

}  // namespace

void validate(const Robot& robot) {
  const int n = robot.dof();
  if (n == 0) throwBadInput("robot '" + robot.name + "' has no joints");
  if (static_cast<int>(robot.links.size()) != n || static_cast<int>(robot.actuators.size()) != n)
    throwBadInput("robot '" + robot.name + "': expected one link and one actuator per joint");
  for (int i = 0; i < n; ++i) {
    const DHJoint& j = robot.joints[i];
    if (!std::isfinite(j.theta) || !std::isfinite(j.d) || !std::isfinite(j.a) || !std::isfinite(j.alpha))
      throwBadInput("DH parameters must be finite numbers", {"", 0, 0, jointKey(i, "dh")});
    if (j.general()) {
      if (!finite(j.origin.p)) throwBadInput("expected a finite joint origin", {"", 0, 0, jointKey(i, "origin")});
      checkRotation(j.origin.R, jointKey(i, "origin"));
      if (!finite(j.axis) || std::abs(j.axis.norm() - 1.0) > 1e-9)
        throwBadInput("expected a unit joint axis", {"", 0, 0, jointKey(i, "axis")});
    }
    const JointLimits& l = j.limits;
    if (std::isnan(l.q_min) || std::isnan(l.q_max) || !(l.q_min < l.q_max))
      throwBadInput("expected limits q_min < q_max", {"", 0, 0, jointKey(i, "limits.q")});
    if (!(l.qd_max > 0) || !(l.qdd_max > 0) || !(l.tau_max > 0))
      throwBadInput("velocity, acceleration and torque limits must be positive",
                    {"", 0, 0, jointKey(i, "limits")});
    const LinkInertia& link = robot.links[i];
    if (!std::isfinite(link.mass) || link.mass < 0)
      throwBadInput("expected a finite, non-negative mass in kg", {"", 0, 0, jointKey(i, "link.mass")});
    if (!finite(link.com)) throwBadInput("expected a finite centre of mass", {"", 0, 0, jointKey(i, "link.com")});
    const Mat3& I = link.inertia;
    if (!finite(I) || (I - I.transpose()).norm() > 1e-12 * (1 + I.norm()))
      throwBadInput("expected a finite, symmetric inertia matrix", {"", 0, 0, jointKey(i, "link.inertia")});
    // Positive semi-definite about the centre of mass. (Not the triangle inequality: the
    // standard PUMA 560 data lumps link 1 into one moment about its joint axis.)
    const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Mat3>(I).eigenvalues();
    const double tol = 1e-12 * (1 + e.cwiseAbs().maxCoeff());
    if (e.minCoeff() < -tol)
      throwBadInput("inertia about the centre of mass must be positive semi-definite (principal moments " +
                        std::to_string(e(0)) + ", " + std::to_string(e(1)) + ", " + std::to_string(e(2)) + ")",
                    {"", 0, 0, jointKey(i, "link.inertia")});
    const Actuator& a = robot.actuators[i];
    if (!std::isfinite(a.Jm) || a.Jm < 0) throwBadInput("expected Jm >= 0", {"", 0, 0, jointKey(i, "actuator.Jm")});
    if (!std::isfinite(a.G) || a.G == 0) throwBadInput("expected a finite, non-zero gear ratio", {"", 0, 0, jointKey(i, "actuator.G")});
    if (!std::isfinite(a.B) || a.B < 0) throwBadInput("expected B >= 0", {"", 0, 0, jointKey(i, "actuator.B")});
    if (!std::isfinite(a.Tc_pos) || !std::isfinite(a.Tc_neg) || a.Tc_pos < 0 || a.Tc_neg > 0)
      throwBadInput("expected Coulomb friction Tc = [Tc+ >= 0, Tc- <= 0]", {"", 0, 0, jointKey(i, "actuator.Tc")});
    if (!std::isfinite(a.Tc_velocity) || a.Tc_velocity < 0)
      throwBadInput("expected a finite Coulomb regularisation width Tc_velocity >= 0 (rad/s or m/s; 0 = exact sign)",
                    {"", 0, 0, jointKey(i, "actuator.Tc_velocity")});
    const bool anyMotor = a.Kt != 0 || a.Ke != 0 || a.R != 0 || a.L != 0;
    if (anyMotor && !(std::isfinite(a.Kt) && a.Kt > 0 && std::isfinite(a.R) && a.R > 0 && std::isfinite(a.Ke) &&
                      a.Ke >= 0 && std::isfinite(a.L) && a.L >= 0))
      throwBadInput("expected a motor circuit with Kt > 0, R > 0, Ke >= 0 and L >= 0", {"", 0, 0, jointKey(i, "actuator.motor")});
  }
  if (!robot.geometry.links.empty() && static_cast<int>(robot.geometry.links.size()) != n + 1)
    throwBadInput("robot '" + robot.name + "': expected geometry for links 0.." + std::to_string(n));
  checkRotation(robot.base.R, "base frame");
  checkRotation(robot.tool.R, "tool frame");
  if (!finite(robot.base.p) || !finite(robot.tool.p) || !finite(robot.gravity))
    throwBadInput("base, tool and gravity must be finite");
}

Robot concatenate(const Robot& first, const Robot& second, const std::string& name) {
  if ((first.tool.R - Mat3::Identity()).norm() > 0 || first.tool.p.norm() > 0)
    throwBadInput("cannot append to '" + first.name + "': it has a tool frame");
  Robot r = first;
  r.name = name;
  r.description = first.name + " + " + second.name;
  r.joints.insert(r.joints.end(), second.joints.begin(), second.joints.end());
  r.links.insert(r.links.end(), second.links.begin(), second.links.end());
  r.actuators.insert(r.actuators.end(), second.actuators.begin(), second.actuators.end());
  r.tool = second.tool;
  if (!first.geometry.empty() || !second.geometry.empty()) {
    // Link 0 of `second` is the last link of `first`; its links 1.. follow.
    r.geometry.links.assign(r.joints.size() + 1, {});
    for (std::size_t i = 0; i < first.geometry.links.size(); ++i) r.geometry.links[i] = first.geometry.links[i];
    const std::size_t offset = first.joints.size();
    for (std::size_t i = 0; i < second.geometry.links.size(); ++i)
      for (const ShapeSpec& s : second.geometry.links[i]) r.geometry.links[offset + i].push_back(s);
  }
  return r;
}

}  // namespace trajkit

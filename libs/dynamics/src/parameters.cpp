// Assembly of the dynamic parameter vector p of regressor.hpp from a Robot, and back.
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/regressor.hpp"

namespace trajkit {

LinkParameters linkParameters(const LinkInertia& link) {
  const Vec3& r = link.com;
  // (3.7): inertia about the origin = COM inertia + m [r×]ᵀ[r×]
  const Mat3 I = link.inertia + link.mass * (Mat3::Identity() * r.squaredNorm() - r * r.transpose());
  LinkParameters p;
  p << link.mass, link.mass * r.x(), link.mass * r.y(), link.mass * r.z(), I(0, 0), I(0, 1), I(0, 2),
      I(1, 1), I(1, 2), I(2, 2);
  return p;
}

LinkInertia linkInertiaFromParameters(const LinkParameters& p) {
  if (!p.allFinite()) throwBadInput("link parameters must be finite numbers");
  LinkInertia link;
  link.mass = p[0];
  const Vec3 h = p.segment<3>(1);
  Mat3 I;
  I << p[4], p[5], p[6], p[5], p[7], p[8], p[6], p[8], p[9];
  if (link.mass > 0) {
    link.com = h / link.mass;
    link.inertia = I - link.mass * (Mat3::Identity() * link.com.squaredNorm() - link.com * link.com.transpose());
  } else if (link.mass == 0 && h.isZero(0)) {
    link.com.setZero();
    link.inertia = I;
  } else {
    throwBadInput("link parameters: mass " + std::to_string(link.mass) +
                  " with first moment (" + std::to_string(h.x()) + ", " + std::to_string(h.y()) + ", " +
                  std::to_string(h.z()) + ") has no centre of mass (expected m > 0, or m = 0 with m·r = 0)");
  }
  return link;
}

VecX dynamicParameters(const Robot& robot) {
  const int n = robot.dof();
  if (static_cast<int>(robot.links.size()) != n || static_cast<int>(robot.actuators.size()) != n)
    throwBadInput("robot '" + robot.name + "': expected one link and one actuator per joint");
  VecX p(parameterCount(robot));
  for (int i = 0; i < n; ++i) p.segment<10>(kLinkParameterCount * i) = linkParameters(robot.links[i]);
  for (int i = 0; i < n; ++i) {
    const Actuator& a = robot.actuators[i];
    p.segment<4>(kLinkParameterCount * n + kActuatorParameterCount * i) << a.Jm, a.B, a.Tc_pos, a.Tc_neg;
  }
  return p;
}

Robot withDynamicParameters(const Robot& robot, const VecX& p) {
  const int n = robot.dof();
  if (p.size() != parameterCount(robot))
    throwBadInput("robot '" + robot.name + "' has " + std::to_string(parameterCount(robot)) +
                  " dynamic parameters (14 per joint), got " + std::to_string(p.size()));
  if (!p.allFinite()) throwBadInput("dynamic parameters must be finite numbers");
  Robot r = robot;
  r.links.resize(n);
  r.actuators.resize(n);
  for (int i = 0; i < n; ++i) {
    try {
      r.links[i] = linkInertiaFromParameters(p.segment<10>(kLinkParameterCount * i));
    } catch (const Error& e) {
      throwBadInput("link " + std::to_string(i + 1) + ": " + e.message());
    }
    const auto a = p.segment<4>(kLinkParameterCount * n + kActuatorParameterCount * i);
    r.actuators[i].Jm = a[0];
    r.actuators[i].B = a[1];
    r.actuators[i].Tc_pos = a[2];
    r.actuators[i].Tc_neg = a[3];
  }
  return r;
}

}  // namespace trajkit

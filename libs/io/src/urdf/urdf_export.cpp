// Robot → URDF text and Robot → robot file (see trajkit/io/urdf.hpp). Written by hand rather
// than through urdfdom's exporter, which drops transmissions and rounds numbers.
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "trajkit/core/error.hpp"
#include "trajkit/io/geometry_file.hpp"
#include "trajkit/io/urdf.hpp"
#include "trajkit/model/joint_form.hpp"
#include "urdf_internal.hpp"

namespace trajkit {
namespace {

/// Shortest text that reads back as the same double.
std::string num(double x) {
  char buf[32];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

std::string triple(const Vec3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

/// URDF's rpy: R = Rot(z, yaw) Rot(y, pitch) Rot(x, roll) (fixed axes x, y, z).
Vec3 rpy(const Mat3& R) {
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  if (std::hypot(R(0, 0), R(1, 0)) < 1e-12) {  // gimbal lock: roll and yaw share one axis, roll = 0
    return Vec3(0, pitch, std::atan2(-R(0, 1), R(1, 1)));
  }
  return Vec3(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

std::string originTag(const Frame& f) {
  return "<origin xyz=\"" + triple(f.p) + "\" rpy=\"" + triple(rpy(f.R)) + "\"/>";
}

std::string xmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

/// One URDF primitive as a <collision> and the same <visual> (so that viewers show what is checked).
void shapeElements(std::ostringstream& out, const std::string& name, const Frame& pose, const std::string& geometry) {
  for (const char* tag : {"collision", "visual"})
    out << "    <" << tag << " name=\"" << xmlEscape(name) << "\">\n      " << originTag(pose) << "\n      <geometry>"
        << geometry << "</geometry>\n    </" << tag << ">\n";
}

/// The link's collision shapes (poses in the exported link frame). URDF has no capsule: it is
/// written as its cylinder and two end spheres (urdf_internal.hpp names them so that the import
/// reads them back as the capsule).
void shapeTags(std::ostringstream& out, const std::vector<ShapeSpec>& shapes, const std::function<void(const std::string&)>& warn) {
  for (const ShapeSpec& s : shapes) {
    switch (s.type) {
      case ShapeType::Sphere: shapeElements(out, s.name, s.pose, "<sphere radius=\"" + num(s.radius) + "\"/>"); break;
      case ShapeType::Box: shapeElements(out, s.name, s.pose, "<box size=\"" + triple(s.size) + "\"/>"); break;
      case ShapeType::Cylinder:
        shapeElements(out, s.name, s.pose, "<cylinder radius=\"" + num(s.radius) + "\" length=\"" + num(s.length) + "\"/>");
        break;
      case ShapeType::Capsule: {
        warn("shape '" + s.name + "': URDF has no capsule; written as a cylinder and two end spheres ('" + s.name +
             urdf_detail::kCapsuleCapA + "', '" + s.name + urdf_detail::kCapsuleCapB +
             "'), which trajkit reads back as the capsule and other tools as three shapes whose union is the capsule");
        shapeElements(out, s.name, s.pose, "<cylinder radius=\"" + num(s.radius) + "\" length=\"" + num(s.length) + "\"/>");
        const Vec3 half = 0.5 * s.length * s.pose.R.col(2);
        const std::string sphere = "<sphere radius=\"" + num(s.radius) + "\"/>";
        shapeElements(out, s.name + urdf_detail::kCapsuleCapA, Frame(s.pose.R, s.pose.p - half), sphere);
        shapeElements(out, s.name + urdf_detail::kCapsuleCapB, Frame(s.pose.R, s.pose.p + half), sphere);
        break;
      }
      case ShapeType::Mesh: {
        const io::MeshSource* source = io::meshSource(s.mesh);
        if (!source) {
          warn("shape '" + s.name + "': a mesh not read from a file has no URDF form; dropped");
          break;
        }
        std::string tag = "<mesh filename=\"file://" + xmlEscape(source->file) + "\"";
        if (source->scale != Vec3::Ones()) tag += " scale=\"" + triple(source->scale) + "\"";
        shapeElements(out, s.name, s.pose, tag + "/>");
        break;
      }
      case ShapeType::Halfspace: warn("shape '" + s.name + "': a halfspace has no URDF form; dropped"); break;
    }
  }
}

void linkTag(std::ostringstream& out, const std::string& name, const LinkInertia* L,
             const std::vector<ShapeSpec>* shapes = nullptr, const std::function<void(const std::string&)>& warn = {}) {
  const bool inertial = L && !(L->mass == 0 && L->inertia.isZero(0));
  if (!inertial && (!shapes || shapes->empty())) {
    out << "  <link name=\"" << name << "\"/>\n";
    return;
  }
  out << "  <link name=\"" << name << "\">\n";
  if (inertial) {
    const Mat3& I = L->inertia;
    out << "    <inertial>\n      <origin xyz=\"" << triple(L->com) << "\" rpy=\"0 0 0\"/>\n      <mass value=\""
        << num(L->mass) << "\"/>\n      <inertia ixx=\"" << num(I(0, 0)) << "\" ixy=\"" << num(I(0, 1)) << "\" ixz=\""
        << num(I(0, 2)) << "\" iyy=\"" << num(I(1, 1)) << "\" iyz=\"" << num(I(1, 2)) << "\" izz=\"" << num(I(2, 2))
        << "\"/>\n    </inertial>\n";
  }
  if (shapes) shapeTags(out, *shapes, warn);
  out << "  </link>\n";
}

std::string yamlVec(const Vec3& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; }

std::string yamlFrame(const Frame& f) {
  std::string s = "{p: " + yamlVec(f.p) + ", R: [";
  for (int r = 0; r < 3; ++r) s += (r ? ", " : "") + yamlVec(f.R.row(r).transpose());
  return s + "]}";
}

std::string yamlString(const std::string& text) {
  std::string s = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') s.push_back('\\');
    s.push_back(c);
  }
  return s + "\"";
}

/// The robot file's `geometry: {links: [...]}` (geometry_file.hpp), one flow map per shape.
std::string geometryText(const RobotGeometry& geometry) {
  std::ostringstream out;
  out << "geometry:\n  links:\n";
  for (std::size_t i = 0; i < geometry.links.size(); ++i) {
    if (geometry.links[i].empty()) continue;
    out << "    - link: " << i << "\n      shapes:\n";
    for (const ShapeSpec& s : geometry.links[i]) {
      out << "        - {name: " << yamlString(s.name) << ", type: " << toString(s.type);
      if (s.type == ShapeType::Box) out << ", size: " << yamlVec(s.size);
      if (s.type == ShapeType::Sphere || s.type == ShapeType::Cylinder || s.type == ShapeType::Capsule)
        out << ", radius: " << num(s.radius);
      if (s.type == ShapeType::Cylinder || s.type == ShapeType::Capsule) out << ", length: " << num(s.length);
      if (s.type == ShapeType::Mesh) {
        const io::MeshSource* source = io::meshSource(s.mesh);
        if (!source) throwBadInput("shape '" + s.name + "': a mesh not read from a file cannot be written to a robot file");
        out << ", file: " << yamlString(source->file) << ", scale: " << yamlVec(source->scale);
      }
      out << ", pose: " << yamlFrame(s.pose) << "}\n";
    }
  }
  return out.str();
}

}  // namespace

std::string exportUrdf(const Robot& dhOrGeneral, UrdfWarnings* warnings) {
  auto warn = [&](const std::string& w) {
    if (warnings) warnings->push_back(w);
  };
  const Robot robot = toGeneralJoints(dhOrGeneral);
  if ((robot.gravity - Vec3(0, 0, -9.81)).norm() > 0)
    warn("gravity " + yamlVec(robot.gravity) + " is not URDF's; a URDF user assumes (0, 0, -9.81) in the base link");
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<!-- " << robot.name << " written by trajkit robots --export-urdf -->\n";
  out << "<robot name=\"" << robot.name << "\">\n";
  linkTag(out, "base", nullptr);
  const auto shapesOf = [&](int i) {
    return i < static_cast<int>(robot.geometry.links.size()) ? &robot.geometry.links[i] : nullptr;
  };
  linkTag(out, "link0", nullptr, shapesOf(0), warn);
  out << "  <joint name=\"base_joint\" type=\"fixed\">\n    <parent link=\"base\"/>\n    <child link=\"link0\"/>\n    "
      << originTag(robot.base) << "\n  </joint>\n";
  for (int i = 0; i < robot.dof(); ++i) {
    const DHJoint& j = robot.joints[i];
    const JointLimits& l = j.limits;
    const Actuator& a = robot.actuators[i];
    const std::string n = std::to_string(i + 1);
    const bool bounded = std::isfinite(l.q_min) && std::isfinite(l.q_max);
    if (!bounded && (std::isfinite(l.q_min) || std::isfinite(l.q_max)))
      warn("joint" + n + ": a one-sided position limit is not representable; written without position limits");
    const char* type = j.variable == JointVariable::Prismatic ? "prismatic" : bounded ? "revolute" : "continuous";
    if (j.variable == JointVariable::Prismatic && !bounded)
      warn("joint" + n + ": an unbounded prismatic joint is written with lower = upper = 0 (read back as unbounded)");
    linkTag(out, "link" + n, &robot.links[i], shapesOf(i + 1), warn);
    out << "  <joint name=\"joint" << n << "\" type=\"" << type << "\">\n    <parent link=\"link" << i
        << "\"/>\n    <child link=\"link" << n << "\"/>\n    " << originTag(j.origin) << "\n    <axis xyz=\""
        << triple(j.axis) << "\"/>\n    <limit";
    if (bounded) out << " lower=\"" << num(l.q_min) << "\" upper=\"" << num(l.q_max) << "\"";
    // URDF requires effort and velocity; 0 stands for unbounded (importUrdf reads it so)
    out << " effort=\"" << num(std::isfinite(l.tau_max) ? l.tau_max : 0) << "\" velocity=\""
        << num(std::isfinite(l.qd_max) ? l.qd_max : 0) << "\"/>\n";
    const double damping = a.G * a.G * a.B;
    const double friction = std::abs(a.G) * 0.5 * (a.Tc_pos - a.Tc_neg);
    if (damping != 0 || friction != 0)
      out << "    <dynamics damping=\"" << num(damping) << "\" friction=\"" << num(friction) << "\"/>\n";
    out << "  </joint>\n";
    if (std::isfinite(l.qdd_max)) warn("joint" + n + ": the acceleration limit qdd is not representable; dropped");
    if (a.Tc_pos != -a.Tc_neg) warn("joint" + n + ": asymmetric Coulomb friction written as its mean |G|(Tc+ - Tc-)/2");
    if (a.Jm != 0) warn("joint" + n + ": rotor inertia Jm has no URDF element; dropped");
    if (a.Tc_velocity != 0) warn("joint" + n + ": Coulomb regularisation Tc_velocity has no URDF element; dropped");
    if (a.Kt != 0 || a.R != 0) warn("joint" + n + ": the motor circuit has no URDF element; dropped");
  }
  linkTag(out, "tool", nullptr);
  out << "  <joint name=\"tool_joint\" type=\"fixed\">\n    <parent link=\"link" << robot.dof()
      << "\"/>\n    <child link=\"tool\"/>\n    " << originTag(robot.tool) << "\n  </joint>\n";
  for (int i = 0; i < robot.dof(); ++i) {
    if (robot.actuators[i].G == 1) continue;
    const std::string n = std::to_string(i + 1);
    out << "  <transmission name=\"transmission" << n << "\">\n    <type>transmission_interface/SimpleTransmission</type>\n"
        << "    <joint name=\"joint" << n << "\">\n      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>\n"
        << "    </joint>\n    <actuator name=\"motor" << n << "\">\n      <mechanicalReduction>" << num(robot.actuators[i].G)
        << "</mechanicalReduction>\n    </actuator>\n  </transmission>\n";
  }
  out << "</robot>\n";
  return out.str();
}

std::string robotFileText(const Robot& robot) {
  std::ostringstream out;
  out << "name: " << robot.name << "\n";
  if (!robot.description.empty()) out << "description: \"" << robot.description << "\"\n";
  if (!robot.ik_family.empty()) out << "ik_family: " << robot.ik_family << "\n";
  out << "gravity: " << yamlVec(robot.gravity) << "\n";
  out << "base: " << yamlFrame(robot.base) << "\n";
  out << "tool: " << yamlFrame(robot.tool) << "\n";
  out << "joints:\n";
  static const char* variables[] = {"theta", "d", "a", "alpha"};
  for (int i = 0; i < robot.dof(); ++i) {
    const DHJoint& j = robot.joints[i];
    if (j.general()) {
      out << "  - origin: " << yamlFrame(j.origin) << "\n    axis: " << yamlVec(j.axis)
          << "\n    type: " << (j.variable == JointVariable::Revolute ? "revolute" : "prismatic") << "\n";
    } else {
      out << "  - dh: {theta: " << num(j.theta) << ", d: " << num(j.d) << ", a: " << num(j.a) << ", alpha: " << num(j.alpha)
          << "}\n    variable: " << variables[static_cast<int>(j.variable)] << "\n";
    }
    const JointLimits& l = j.limits;
    std::string limits;
    auto add = [&](const std::string& s) { limits += (limits.empty() ? "" : ", ") + s; };
    if (std::isfinite(l.q_min) || std::isfinite(l.q_max)) {
      auto bound = [](double x) { return std::isfinite(x) ? num(x) : std::string(x < 0 ? "-.inf" : ".inf"); };
      add("q: [" + bound(l.q_min) + ", " + bound(l.q_max) + "]");
    }
    if (l.continuous) add("continuous: true");
    if (std::isfinite(l.qd_max)) add("qd: " + num(l.qd_max));
    if (std::isfinite(l.qdd_max)) add("qdd: " + num(l.qdd_max));
    if (std::isfinite(l.tau_max)) add("tau: " + num(l.tau_max));
    if (!limits.empty()) out << "    limits: {" << limits << "}\n";
    const LinkInertia& L = robot.links[i];
    const Mat3& I = L.inertia;
    out << "    link: {mass: " << num(L.mass) << ", com: " << yamlVec(L.com) << ", inertia: [" << num(I(0, 0)) << ", "
        << num(I(1, 1)) << ", " << num(I(2, 2)) << ", " << num(I(0, 1)) << ", " << num(I(0, 2)) << ", " << num(I(1, 2))
        << "]}\n";
    const Actuator& a = robot.actuators[i];
    out << "    actuator: {Jm: " << num(a.Jm) << ", G: " << num(a.G) << ", B: " << num(a.B) << ", Tc: [" << num(a.Tc_pos)
        << ", " << num(a.Tc_neg) << "]";
    if (a.Tc_velocity != 0) out << ", Tc_velocity: " << num(a.Tc_velocity);
    if (a.Kt != 0 || a.R != 0)
      out << ", motor: {Kt: " << num(a.Kt) << ", Ke: " << num(a.Ke) << ", R: " << num(a.R) << ", L: " << num(a.L) << "}";
    out << "}\n";
  }
  if (!robot.geometry.empty()) out << geometryText(robot.geometry);
  return out.str();
}

}  // namespace trajkit

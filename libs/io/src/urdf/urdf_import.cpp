// URDF → Robot (see trajkit/io/urdf.hpp). urdfdom parses the document; the transmissions,
// which urdfdom skips, are read from the same text with TinyXML, and so are the collision
// shapes (urdf_geometry.cpp), for their line numbers.
#include <cmath>
#include <fstream>
#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include <Eigen/Geometry>
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "trajkit/core/error.hpp"
#include "trajkit/io/urdf.hpp"
#include "urdf_internal.hpp"

namespace trajkit {

Frame urdf_detail::toFrame(const urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  return Frame(Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix(),
               Vec3(pose.position.x, pose.position.y, pose.position.z));
}

namespace {

using urdf_detail::toFrame;

/// Link inertia in the link frame from URDF's inertial (origin, mass, inertia about the centre
/// of mass in the inertial frame's axes): I_link = A I Aᵀ.
LinkInertia toLinkInertia(const urdf::Link& link) {
  LinkInertia L;
  if (!link.inertial) return L;
  const urdf::Inertial& in = *link.inertial;
  const Frame o = toFrame(in.origin);
  Mat3 I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  L.mass = in.mass;
  L.com = o.p;
  L.inertia = o.R * I * o.R.transpose();
  L.inertia = 0.5 * (L.inertia + L.inertia.transpose());
  return L;
}

/// Two bodies in one frame as one (3.8); b given in a's frame through T (b's frame in a's).
LinkInertia mergeBody(const LinkInertia& a, const LinkInertia& b, const Frame& T) {
  const Vec3 bc = T.R * b.com + T.p;
  const Mat3 bI = T.R * b.inertia * T.R.transpose();
  LinkInertia c;
  c.mass = a.mass + b.mass;
  c.com = c.mass > 0 ? Vec3((a.mass * a.com + b.mass * bc) / c.mass) : a.com;
  auto shift = [](double m, const Vec3& d) { return m * (Mat3::Identity() * d.squaredNorm() - d * d.transpose()); };
  c.inertia = a.inertia + shift(a.mass, a.com - c.com) + bI + shift(b.mass, bc - c.com);
  c.inertia = 0.5 * (c.inertia + c.inertia.transpose());
  return c;
}

/// joint name → mechanicalReduction of the SimpleTransmission that drives it.
std::map<std::string, double> transmissionReductions(const std::string& xml, UrdfWarnings* warnings) {
  std::map<std::string, double> out;
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) return out;
  for (const TiXmlElement* t = robot->FirstChildElement("transmission"); t; t = t->NextSiblingElement("transmission")) {
    const TiXmlElement* joint = t->FirstChildElement("joint");
    const TiXmlElement* actuator = t->FirstChildElement("actuator");
    const TiXmlElement* reduction = actuator ? actuator->FirstChildElement("mechanicalReduction") : nullptr;
    if (!reduction) reduction = t->FirstChildElement("mechanicalReduction");  // the older format
    if (!joint || !joint->Attribute("name") || !reduction || !reduction->GetText()) continue;
    if (joint->NextSiblingElement("joint") && warnings)
      warnings->push_back(std::string("transmission '") + (t->Attribute("name") ? t->Attribute("name") : "") +
                          "' drives several joints; only the first one's reduction is used");
    char* end = nullptr;
    const double G = std::strtod(reduction->GetText(), &end);
    if (end == reduction->GetText() || !std::isfinite(G) || G == 0)
      throwBadInput(std::string("transmission of joint '") + joint->Attribute("name") +
                    "': expected a finite, non-zero mechanicalReduction, got '" + reduction->GetText() + "'");
    out[joint->Attribute("name")] = G;
  }
  return out;
}

/// Collects urdfdom's console messages during a parse (instead of printing them), so that the
/// reason of a failure goes into the error and its warnings into the import's warnings.
class ParserMessages : public console_bridge::OutputHandler {
 public:
  ParserMessages() { console_bridge::useOutputHandler(this); }
  ~ParserMessages() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR ? errors : warnings).push_back(text);
  }
  std::vector<std::string> errors, warnings;
};

std::vector<std::string> leavesBelow(const urdf::Link& link) {
  if (link.child_links.empty()) return {link.name};
  std::vector<std::string> out;
  for (const auto& c : link.child_links) {
    const std::vector<std::string> l = leavesBelow(*c);
    out.insert(out.end(), l.begin(), l.end());
  }
  return out;
}

/// Shape names unique over the robot and free of '|' (the pair separator, spec/80 §S2.5):
/// a repeated name gets the suffix _2, _3, ...
void uniqueShapeNames(RobotGeometry& geometry) {
  std::set<std::string> used;
  for (auto& link : geometry.links)
    for (ShapeSpec& s : link) {
      std::replace(s.name.begin(), s.name.end(), '|', '_');
      const std::string stem = s.name;
      for (int k = 2; !used.insert(s.name).second; ++k) s.name = stem + "_" + std::to_string(k);
    }
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

Robot importUrdfText(const std::string& xml, const std::string& file, const UrdfChainOptions& chain,
                     UrdfWarnings* warnings) {
  auto warn = [&](const std::string& w) {
    if (warnings) warnings->push_back(w);
  };
  const std::string where = file.empty() ? std::string("URDF") : file;
  // First, so that bad geometry is reported at its line (urdfdom would only say "could not parse").
  const std::map<std::string, std::vector<ShapeSpec>> collisions = urdf_detail::readCollisions(xml, file);
  urdf::ModelInterfaceSharedPtr model;
  std::vector<std::string> parserErrors;
  {
    ParserMessages messages;
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      messages.errors.push_back(e.what());
    }
    parserErrors = messages.errors;
    for (const std::string& w : messages.warnings) warn("urdfdom: " + w);
  }
  if (!model || !model->getRoot())
    throwBadInput(where + ": not a valid URDF document (" +
                  (parserErrors.empty() ? std::string("urdfdom could not parse it") : joinNames(parserErrors)) + ")");

  const std::string baseName = chain.base_link.empty() ? model->getRoot()->name : chain.base_link;
  const urdf::LinkConstSharedPtr base = model->getLink(baseName);
  if (!base) throwBadInput(where + ": base_link '" + baseName + "' is not a link of the model");
  std::string tipName = chain.tip_link;
  if (tipName.empty()) {
    const std::vector<std::string> leaves = leavesBelow(*base);
    if (leaves.size() != 1)
      throwBadInput(where + ": the tree below '" + baseName + "' has " + std::to_string(leaves.size()) +
                    " leaves (" + joinNames(leaves) + "); name the chain's end with tip_link (--tip-link)");
    tipName = leaves[0];
  }
  urdf::LinkConstSharedPtr tip = model->getLink(tipName);
  if (!tip) throwBadInput(where + ": tip_link '" + tipName + "' is not a link of the model");

  // The joints from base to tip, found from the tip upwards.
  std::vector<urdf::JointConstSharedPtr> path;
  for (urdf::LinkConstSharedPtr l = tip; l->name != baseName;) {
    if (!l->parent_joint)
      throwBadInput(where + ": tip_link '" + tipName + "' is not below base_link '" + baseName + "'");
    path.insert(path.begin(), l->parent_joint);
    l = model->getLink(l->parent_joint->parent_link_name);
  }

  const std::map<std::string, double> reductions = transmissionReductions(xml, warnings);
  Robot robot;
  robot.name = model->getName();
  robot.description = "URDF " + robot.name + " (" + baseName + " -> " + tipName + ")";
  Frame pending;  // fixed joints since the last moving joint's frame (or since base_link)
  // Collision shapes: a URDF link's frame is K_i · pending in the trajkit link i it joins
  // (i = 0 before the first moving joint; for a moving joint's child, K_i itself: the joint frame
  // of the general form), so a shape's pose in K_i is pending · T_{URDF link, s}.
  std::vector<std::vector<ShapeSpec>> shapes(1);
  auto attachShapes = [&](const std::string& urdfLink) {
    if (auto it = collisions.find(urdfLink); it != collisions.end())
      for (ShapeSpec s : it->second) {
        s.pose = pending * s.pose;
        if (s.name.empty()) s.name = urdfLink;
        shapes.back().push_back(std::move(s));
      }
  };
  std::vector<std::string> chainLinks{baseName};
  attachShapes(baseName);
  for (const urdf::JointConstSharedPtr& j : path) {
    const Frame origin = toFrame(j->parent_to_joint_origin_transform);
    const urdf::LinkConstSharedPtr child = model->getLink(j->child_link_name);
    chainLinks.push_back(child->name);
    if (j->type == urdf::Joint::FIXED) {
      pending = pending * origin;
      attachShapes(child->name);
      if (robot.dof() > 0) robot.links.back() = mergeBody(robot.links.back(), toLinkInertia(*child), pending);
      continue;
    }
    if (j->type != urdf::Joint::REVOLUTE && j->type != urdf::Joint::CONTINUOUS && j->type != urdf::Joint::PRISMATIC)
      throwBadInput(where + ": joint '" + j->name + "' is " + (j->type == urdf::Joint::FLOATING ? "floating" : j->type == urdf::Joint::PLANAR ? "planar" : "of unknown type") +
                    "; a chain takes revolute, continuous, prismatic and fixed joints");
    if (j->mimic) warn("joint '" + j->name + "' mimics '" + j->mimic->joint_name + "': imported as an independent joint");
    DHJoint g;
    g.variable = j->type == urdf::Joint::PRISMATIC ? JointVariable::Prismatic : JointVariable::Revolute;
    g.origin = pending * origin;
    const Vec3 axis(j->axis.x, j->axis.y, j->axis.z);
    if (!(axis.norm() > 0)) throwBadInput(where + ": joint '" + j->name + "' has a zero axis");
    g.axis = axis.normalized();
    g.limits.continuous = j->type == urdf::Joint::CONTINUOUS;
    if (j->limits) {
      const urdf::JointLimits& l = *j->limits;
      if (j->type != urdf::Joint::CONTINUOUS && l.lower < l.upper) {
        g.limits.q_min = l.lower;
        g.limits.q_max = l.upper;
      }
      if (l.velocity > 0) g.limits.qd_max = l.velocity;
      if (l.effort > 0) g.limits.tau_max = l.effort;
    }
    Actuator a;
    if (auto it = reductions.find(j->name); it != reductions.end()) a.G = it->second;
    if (j->dynamics) {  // joint-side damping and Coulomb friction   (spec/20 §8.4)
      a.B = j->dynamics->damping / (a.G * a.G);
      a.Tc_pos = j->dynamics->friction / std::abs(a.G);
      a.Tc_neg = -a.Tc_pos;
    }
    robot.joints.push_back(g);
    robot.links.push_back(toLinkInertia(*child));
    robot.actuators.push_back(a);
    pending = Frame();
    shapes.emplace_back();
    attachShapes(child->name);
  }
  if (robot.dof() == 0) throwBadInput(where + ": the chain '" + baseName + "' -> '" + tipName + "' has no moving joint");
  robot.tool = pending;
  for (const auto& [link, list] : collisions)
    if (std::find(chainLinks.begin(), chainLinks.end(), link) == chainLinks.end())
      warn("link '" + link + "' is not on the chain '" + baseName + "' -> '" + tipName + "'; its " +
           std::to_string(list.size()) + " collision shape(s) are not imported");
  int shapeCount = 0;
  for (const auto& l : shapes) shapeCount += static_cast<int>(l.size());
  if (shapeCount > 0) {
    robot.geometry.links = std::move(shapes);
    uniqueShapeNames(robot.geometry);
  }
  try {
    validate(robot);
  } catch (const Error& e) {
    throwBadInput(where + ": " + e.message() + (e.where().key.empty() ? "" : " (" + e.where().key + ")"));
  }
  return robot;
}

Robot importUrdf(const std::string& path, const UrdfChainOptions& chain, UrdfWarnings* warnings) {
  std::ifstream in(path);
  if (!in) throwBadInput("cannot read URDF file '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return importUrdfText(text.str(), path, chain, warnings);
}

}  // namespace trajkit

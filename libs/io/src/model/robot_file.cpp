#include "trajkit/io/robot_file.hpp"

#include <filesystem>
#include <iostream>

#include <Eigen/Eigenvalues>

#include "catalogue_data.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/io/geometry_file.hpp"
#include "trajkit/io/urdf.hpp"
#include "trajkit/io/yaml_value.hpp"

namespace trajkit {
namespace {

JointLimits parseLimits(const io::Value& v, bool revolute) {
  v.allowKeys({"q", "qd", "qdd", "tau", "continuous"});
  JointLimits l;
  // An unlimited revolute joint (URDF's `continuous`): SO(2) in joint-space planning (spec/80 §S3.1).
  if (auto c = v.find("continuous")) {
    l.continuous = c->boolean();
    if (l.continuous && !revolute) c->fail("expected false: only a revolute joint can be continuous");
    if (l.continuous && v.find("q")) c->fail("a continuous joint has no position limits; remove 'q' or say continuous: false");
  }
  if (auto q = v.find("q")) {
    const VecX range = revolute ? q->angles(2) : q->vector(2);
    if (!(range[0] < range[1])) q->fail("expected [min, max] with min < max");
    l.q_min = range[0];
    l.q_max = range[1];
  }
  // Angular limits may be written in degrees: {deg: 180} for qd is 180 °/s.
  auto positiveLimit = [&](const char* key, double& out) {
    if (auto x = v.find(key)) {
      out = x->isMap() ? x->angle() : x->number();
      if (!(out > 0)) x->fail("expected a positive limit");
    }
  };
  positiveLimit("qd", l.qd_max);
  positiveLimit("qdd", l.qdd_max);
  positiveLimit("tau", l.tau_max);
  return l;
}

Mat3 parseInertia(const io::Value& v) {
  // [Ixx, Iyy, Izz], [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] or a 3x3 matrix, about the centre of mass.
  if (v.isSequence() && !v.list().empty() && v.list()[0].isSequence()) {
    const Mat3 m = v.matrix(3, 3);
    if ((m - m.transpose()).norm() > 1e-12 * (1 + m.norm())) v.fail("expected a symmetric inertia matrix");
    return m;
  }
  if (!v.isSequence()) v.fail("expected an inertia [Ixx, Iyy, Izz], [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] or a 3x3 matrix");
  const std::size_t n = v.list().size();
  if (n != 3 && n != 6) v.fail("expected an inertia [Ixx, Iyy, Izz], [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] or a 3x3 matrix; got " + std::to_string(n) + " numbers");
  const VecX x = v.vector(static_cast<int>(n));
  Mat3 m = Mat3::Zero();
  m.diagonal() << x[0], x[1], x[2];
  if (n == 6) {
    m(0, 1) = m(1, 0) = x[3];
    m(0, 2) = m(2, 0) = x[4];
    m(1, 2) = m(2, 1) = x[5];
  }
  return m;
}

LinkInertia parseLink(const io::Value& v) {
  v.allowKeys({"mass", "com", "inertia"});
  LinkInertia link;
  if (auto m = v.find("mass")) {
    link.mass = m->number();
    if (link.mass < 0) m->fail("expected a non-negative mass in kg, got " + m->string());
  }
  if (auto c = v.find("com")) link.com = c->vector(3);
  if (auto i = v.find("inertia")) {
    link.inertia = parseInertia(*i);
    const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Mat3>(link.inertia).eigenvalues();
    const double tol = 1e-12 * (1 + e.cwiseAbs().maxCoeff());
    // Positive semi-definite, not the triangle inequality: the widely used PUMA 560 data set
    // lumps link 1 into a single moment about its joint axis (0, 0.35, 0) and must load.
    if (e.minCoeff() < -tol)
      i->fail("inertia about the centre of mass must be positive semi-definite (principal moments " +
              std::to_string(e(0)) + ", " + std::to_string(e(1)) + ", " + std::to_string(e(2)) + ")");
  }
  return link;
}

Actuator parseActuator(const io::Value& v) {
  v.allowKeys({"Jm", "G", "B", "Tc", "Tc_velocity", "motor"});
  Actuator a;
  if (auto x = v.find("Jm")) a.Jm = x->nonNegative();
  if (auto x = v.find("G")) {
    a.G = x->number();
    if (a.G == 0) x->fail("expected a non-zero gear ratio");
  }
  if (auto x = v.find("B")) a.B = x->nonNegative();
  if (auto x = v.find("Tc")) {
    const VecX tc = x->vector(2);
    if (tc[0] < 0 || tc[1] > 0) x->fail("expected Coulomb friction [Tc+, Tc-] with Tc+ >= 0 and Tc- <= 0");
    a.Tc_pos = tc[0];
    a.Tc_neg = tc[1];
  }
  // Coulomb regularisation width, rad/s or m/s (joint side); 0 = the exact sign function.
  if (auto x = v.find("Tc_velocity")) a.Tc_velocity = x->nonNegative();
  if (auto m = v.find("motor")) {  // DC-motor armature circuit (spec/20 §8.4): the input becomes a voltage
    m->allowKeys({"Kt", "Ke", "R", "L"});
    a.Kt = m->at("Kt", "the torque constant in N·m/A").positive();
    a.R = m->at("R", "the armature resistance in ohm").positive();
    if (auto x = m->find("Ke")) a.Ke = x->nonNegative();
    if (auto x = m->find("L")) a.L = x->nonNegative();
  }
  return a;
}

/// The general joint form: {origin: FRAME, axis: [x, y, z], type: revolute | prismatic}, the
/// joint frame at q = 0 in the parent's frame and the joint axis in it (URDF's joint element).
void parseGeneralJoint(const io::Value& v, DHJoint& j) {
  if (v.has("dh") || v.has("variable"))
    v.fail("expected either a DH row (dh, variable) or the general form (origin, axis, type), not both");
  const std::string type = v.at("type", "the joint type: revolute or prismatic").choice({"revolute", "prismatic"});
  j.variable = type == "revolute" ? JointVariable::Revolute : JointVariable::Prismatic;
  if (auto o = v.find("origin")) j.origin = o->frame();
  if (auto a = v.find("axis")) {
    const Vec3 u = a->vector(3);
    if (!(u.norm() > 1e-9)) a->fail("expected a non-zero joint axis");
    j.axis = u.normalized();
  }
}

void parseJoint(const io::Value& v, Robot& robot) {
  v.allowKeys({"dh", "variable", "origin", "axis", "type", "limits", "link", "actuator"});
  DHJoint j;
  if (v.has("origin") || v.has("axis") || v.has("type")) {
    parseGeneralJoint(v, j);
  } else {
    if (auto var = v.find("variable")) {
      const std::string s = var->choice({"theta", "d", "a", "alpha"});
      j.variable = s == "theta" ? JointVariable::Theta : s == "d" ? JointVariable::D
                 : s == "a"     ? JointVariable::A     : JointVariable::Alpha;
    }
    const io::Value dh = v.at("dh", "the DH row {theta, d, a, alpha} (book convention (1.120))");
    dh.allowKeys({"theta", "d", "a", "alpha"});
    if (auto x = dh.find("theta")) j.theta = x->angle();
    if (auto x = dh.find("d")) j.d = x->number();
    if (auto x = dh.find("a")) j.a = x->number();
    if (auto x = dh.find("alpha")) j.alpha = x->angle();
  }
  if (auto l = v.find("limits")) j.limits = parseLimits(*l, j.revolute());
  robot.joints.push_back(j);
  robot.links.push_back(v.has("link") ? parseLink(v.at("link", "")) : LinkInertia{});
  robot.actuators.push_back(v.has("actuator") ? parseActuator(v.at("actuator", "")) : Actuator{});
}

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace

Robot parseRobot(const io::Value& v) {
  if (auto f = v.find("floating_base"))
    f->fail("'" + (v.has("name") ? v.at("name", "").string() : stem(v.file())) +
            "' is a floating-base robot (floating_base:), not a serial chain: use it with the underactuated.* kinds "
            "or `trajkit floating-dynamics`");
  v.allowKeys({"name", "description", "chain", "joints", "base", "tool", "gravity", "ik_family", "geometry"});
  Robot robot;
  if (v.has("chain") == v.has("joints"))
    v.fail("expected exactly one of 'joints' (a list of DH rows) or 'chain' (a list of catalogue robots to concatenate)");
  if (auto chain = v.find("chain")) {
    bool first = true;
    for (const io::Value& piece : chain->list(1)) {
      Robot part;
      try {
        part = loadRobot(piece.string());
      } catch (const Error& e) {
        piece.fail("cannot load chain piece '" + piece.string() + "': " + e.what());
      }
      robot = first ? part : concatenate(robot, part, robot.name + "+" + part.name);
      first = false;
    }
  } else {
    for (const io::Value& joint : v.at("joints", "a list of joints").list(1)) parseJoint(joint, robot);
  }
  robot.name = v.has("name") ? v.at("name", "").string() : stem(v.file());
  if (auto d = v.find("description")) robot.description = d->string();
  if (auto b = v.find("base")) robot.base = b->frame();
  if (auto t = v.find("tool")) robot.tool = t->frame();
  if (auto g = v.find("gravity")) robot.gravity = g->vector(3);
  if (auto f = v.find("ik_family")) robot.ik_family = f->choice({"", "puma560", "puma_book", "elbow", "stanford", "scara"});
  if (auto g = v.find("geometry")) {  // link collision shapes (spec/80 §S2.2)
    g->allowKeys({"links"});
    robot.geometry = io::parseRobotGeometry(g->at("links", "a list of {link: i, shapes: [...]}"), robot.dof(),
                                            std::filesystem::path(v.file()).parent_path());
  }
  try {
    validate(robot);
  } catch (const Error& e) {
    // validate() names the joint key; attach this file and the location of the joints list.
    SourceLocation w = v.where();
    w.key = e.where().key;
    throw Error(ErrorKind::BadInput, e.message(), w);
  }
  return robot;
}

Robot parseRobot(const std::string& yamlText, const std::string& file) {
  return parseRobot(io::Value::parse(yamlText, file));
}

bool isUrdfPath(const std::string& path) { return std::filesystem::path(path).extension() == ".urdf"; }

Robot loadUrdfRobot(const std::string& path, const UrdfChainOptions& chain) {
  UrdfWarnings warnings;
  Robot r = importUrdf(path, chain, &warnings);
  for (const std::string& w : warnings) std::cerr << "warning: " << path << ": " << w << "\n";
  return r;
}

Robot loadRobot(const std::string& nameOrPath) {
  if (const std::size_t plus = nameOrPath.find('+'); plus != std::string::npos && !std::filesystem::exists(nameOrPath)) {
    Robot first = loadRobot(nameOrPath.substr(0, plus));
    Robot rest = loadRobot(nameOrPath.substr(plus + 1));
    return concatenate(first, rest, nameOrPath);
  }
  for (const io::CatalogueFile& f : io::catalogueFiles())
    if (nameOrPath == f.name) return parseRobot(f.text, "data/robots/" + f.name + ".yaml");
  if (isUrdfPath(nameOrPath)) return loadUrdfRobot(nameOrPath, {});
  if (std::filesystem::exists(nameOrPath)) return parseRobot(io::Value::load(nameOrPath));
  std::string names;
  for (const io::CatalogueFile& f : io::catalogueFiles()) names += (names.empty() ? "" : ", ") + f.name;
  throwBadInput("unknown robot '" + nameOrPath + "': not a catalogue name (" + names + ") nor a readable robot file");
}

bool isCatalogueName(const std::string& name) {
  for (const io::CatalogueFile& f : io::catalogueFiles())
    if (f.name == name) return true;
  return false;
}

bool isFloatingBaseText(const std::string& text, const std::string& file) {
  return io::Value::parse(text, file).has("floating_base");
}

std::vector<CatalogueEntry> catalogue() {
  std::vector<CatalogueEntry> out;
  for (const io::CatalogueFile& f : io::catalogueFiles()) {
    if (isFloatingBaseText(f.text, "data/robots/" + f.name + ".yaml")) continue;
    const Robot r = parseRobot(f.text, "data/robots/" + f.name + ".yaml");
    out.push_back({f.name, r.description, r.dof()});
  }
  return out;
}

std::vector<CatalogueEntry> floatingBaseCatalogue() {
  std::vector<CatalogueEntry> out;
  for (const io::CatalogueFile& f : io::catalogueFiles()) {
    const io::Value v = io::Value::parse(f.text, "data/robots/" + f.name + ".yaml");
    if (!v.has("floating_base")) continue;
    // planar_free_floating_2link: base angle + two joints
    out.push_back({f.name, v.has("description") ? v.at("description", "").string() : std::string(), 3});
  }
  return out;
}

}  // namespace trajkit

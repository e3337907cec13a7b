#include "trajkit/io/floating_base_file.hpp"

#include <filesystem>

#include "model/catalogue_data.hpp"
#include "trajkit/core/error.hpp"

namespace trajkit::io {

FloatingBaseRobot parseFloatingBaseRobot(const Value& v) {
  v.allowKeys({"name", "description", "floating_base"});
  FloatingBaseRobot robot;
  robot.name = v.has("name") ? v.at("name", "").string() : std::filesystem::path(v.file()).stem().string();
  if (auto d = v.find("description")) robot.description = d->string();
  const Value f = v.at("floating_base", "the floating-base model {model: planar_free_floating_2link, phi0, mass, inertia, length}");
  f.allowKeys({"model", "phi0", "mass", "inertia", "length", "input_matrix"});
  f.at("model", "the model type (planar_free_floating_2link)").choice({"planar_free_floating_2link"});
  underactuated::SpaceRobotParams& p = robot.params;
  if (auto x = f.find("phi0")) p.phi0 = x->angle();
  auto positive3 = [&](const char* key, std::array<double, 3>& out, const char* what) {
    const Value x = f.at(key, what);
    const VecX a = x.vector(3);
    for (int i = 0; i < 3; ++i) {
      if (!(a[i] > 0))
        x.fail(std::string("expected positive values (") + what + "), got " + std::to_string(a[i]) + " at position " +
               std::to_string(i + 1));
      out[i] = a[i];
    }
  };
  positive3("mass", p.m, "m0 (base), m1, m2 in kg");
  positive3("inertia", p.theta, "theta0, theta1, theta2 about each centre of mass in kg m^2");
  positive3("length", p.l, "l0 (base CoM to joint 1), l1, l2 in m");
  if (auto h = f.find("input_matrix")) {
    const MatX H = h->matrix();
    if (H.rows() != 3 || H.cols() != 2)
      h->fail("the input matrix H must be 3x2 (3 coordinates q0, q1, q2 by 2 joint torques, spec/60 §1.5); got " +
              std::to_string(H.rows()) + "x" + std::to_string(H.cols()));
    if ((H - MatX(underactuated::PlanarFreeFloating2Link::inputMatrix())).norm() != 0)
      h->fail("only the joint-torque input matrix [[0, 0], [1, 0], [0, 1]] is supported (the base has no actuator)");
  }
  try {
    underactuated::validate(p);
  } catch (const Error& e) {
    f.fail(e.message());
  }
  return robot;
}

FloatingBaseRobot loadFloatingBaseRobot(const std::string& nameOrPath) {
  for (const CatalogueFile& c : catalogueFiles())
    if (c.name == nameOrPath) {
      const Value v = Value::parse(c.text, "data/robots/" + c.name + ".yaml");
      if (!v.has("floating_base"))
        throwBadInput("'" + nameOrPath + "' is a serial-chain robot; a floating-base robot (floating_base:, e.g. space_robot) is expected");
      return parseFloatingBaseRobot(v);
    }
  if (std::filesystem::exists(nameOrPath)) {
    const Value v = Value::load(nameOrPath);
    if (!v.has("floating_base")) v.fail("expected a floating-base robot file (a 'floating_base:' map, e.g. data/robots/space_robot.yaml)");
    return parseFloatingBaseRobot(v);
  }
  std::string names;
  for (const CatalogueFile& c : catalogueFiles())
    if (Value::parse(c.text, c.name).has("floating_base")) names += (names.empty() ? "" : ", ") + c.name;
  throwBadInput("unknown robot '" + nameOrPath + "': not a floating-base catalogue name (" + names + ") nor a readable robot file");
}

FloatingBaseRobot floatingBaseRobot(const Value& root, const ProblemContext& context) {
  const Value v = root.at("robot", "a floating-base robot: space_robot, a robot file or a {floating_base: ...} map");
  if (v.isMap()) return parseFloatingBaseRobot(v);
  const std::string name = v.string();
  for (const CatalogueFile& c : catalogueFiles())
    if (c.name == name) {
      if (!Value::parse(c.text, c.name).has("floating_base"))
        v.fail("'" + name + "' is a serial-chain robot; this kind needs a floating-base robot (space_robot, or a floating_base: map)");
      return loadFloatingBaseRobot(name);
    }
  const std::filesystem::path file = context.resolve(name);
  if (!std::filesystem::exists(file))
    v.fail("unknown robot '" + name + "': not a catalogue name (see `trajkit robots`) nor a robot file");
  return loadFloatingBaseRobot(file.string());
}

}  // namespace trajkit::io

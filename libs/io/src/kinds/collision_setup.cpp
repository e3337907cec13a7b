// Collision geometry and scene keys (spec/80 §S6); see collision_setup.hpp.
#include "collision_setup.hpp"

#include <set>

#include "trajkit/core/error.hpp"
#include "trajkit/io/geometry_file.hpp"

namespace trajkit::io {

using namespace collision;

void readCollisionGeometry(const Value& root, const ProblemContext& context, Robot& robot, AcmOptions& acm,
                           WorldOptions& world) {
  const int n = robot.dof();
  const auto g = root.find("geometry");
  if (!g) return;
  g->allowKeys({"links", "padding", "self_collision"});
  if (auto links = g->find("links")) robot.geometry = parseRobotGeometry(*links, n, context.directory);
  if (auto p = g->find("padding")) world.robotPadding = p->nonNegative();
  if (auto sc = g->find("self_collision")) {
    sc->allowKeys({"reference_q", "adjacent", "default", "always", "never", "disable", "enable"});
    if (auto q = sc->find("reference_q")) acm.qRef = q->angles(n);
    if (auto x = sc->find("adjacent")) acm.adjacent = x->boolean();
    if (auto x = sc->find("default")) acm.defaultPose = x->boolean();
    if (auto a = sc->find("always")) {
      a->allowKeys({"samples", "fraction", "seed"});
      if (auto x = a->find("samples")) acm.alwaysSamples = x->integer();
      if (auto x = a->find("fraction")) {
        acm.alwaysFraction = x->positive();
        if (acm.alwaysFraction > 1) x->fail("expected a fraction in (0, 1]");
      }
      if (auto x = a->find("seed")) acm.seed = static_cast<std::uint64_t>(x->integer());
    }
    if (auto nv = sc->find("never")) {
      nv->allowKeys({"samples"});
      if (auto x = nv->find("samples")) acm.neverSamples = x->integer();
    }
    for (const char* key : {"disable", "enable"})
      if (auto list = sc->find(key))
        for (const Value& pair : list->list()) {
          const std::vector<Value> two = pair.list();
          if (two.size() != 2) pair.fail("expected a pair [name, name]");
          (std::string(key) == "disable" ? acm.disable : acm.enable).emplace_back(two[0].string(), two[1].string());
        }
  }
}

Scene readScene(const Value& root, const ProblemContext& context, const Robot& robot) {
  const Value scene = root.at("scene", "the scene: {obstacles: [...]}");
  scene.allowKeys({"obstacles"});
  Scene out;
  std::set<std::string> names;
  for (const auto& link : robot.geometry.links)
    for (const ShapeSpec& sh : link) names.insert(sh.name);
  int k = 0;
  for (const Value& o : scene.at("obstacles", "a list of obstacles").list()) {
    const std::string fallback = o.has("type") ? o.at("type", "").string() + "_" + std::to_string(k) : "obstacle";
    ShapeSpec sh = parseShape(o, context.directory, true, fallback);
    if (!names.insert(sh.name).second) o.fail("shape name '" + sh.name + "' is used twice");
    out.obstacles.push_back({sh.name, sh});
    ++k;
  }
  return out;
}

nlohmann::json pairJson(const std::string& pair) {
  const std::size_t bar = pair.find('|');
  if (bar == std::string::npos) return nullptr;
  return nlohmann::json::array({pair.substr(0, bar), pair.substr(bar + 1)});
}

void checkAcmNames(const Value& root, const Robot& robot, const AcmOptions& acm) {
  try {
    AcmOptions o = acm;
    o.alwaysSamples = 0;
    o.neverSamples = 0;
    buildAcm(robot, o);
  } catch (const Error& e) {
    (root.has("geometry") ? root.at("geometry", "") : root.at("robot", "")).fail(e.message());
  }
}

}  // namespace trajkit::io

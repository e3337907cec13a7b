// The allowed-collision matrix of spec/80 §S2.5.
#include "trajkit/collision/acm.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "trajkit/collision/world.hpp"
#include "trajkit/core/error.hpp"

namespace trajkit::collision {

const char* toString(DisabledReason reason) {
  switch (reason) {
    case DisabledReason::Adjacent: return "adjacent";
    case DisabledReason::Default: return "default";
    case DisabledReason::Always: return "always";
    case DisabledReason::Never: return "never";
    case DisabledReason::User: return "user";
  }
  return "?";
}

double portableUniform(std::uint64_t& state) {
  // splitmix64 (Steele, Lea & Flood 2014): the same sequence on every compiler and platform.
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

std::vector<std::string> robotShapeNames(const Robot& robot) {
  std::vector<std::string> names;
  for (const auto& link : robot.geometry.links)
    for (const ShapeSpec& s : link) names.push_back(s.name);
  return names;
}

namespace {

std::vector<int> shapeLinks(const Robot& robot) {
  std::vector<int> links;
  for (std::size_t l = 0; l < robot.geometry.links.size(); ++l)
    for (std::size_t k = 0; k < robot.geometry.links[l].size(); ++k) links.push_back(static_cast<int>(l));
  return links;
}

}  // namespace

AllowedCollisionMatrix AllowedCollisionMatrix::allPairs(const Robot& robot) {
  const std::vector<int> link = shapeLinks(robot);
  AllowedCollisionMatrix acm;
  for (std::size_t a = 0; a < link.size(); ++a)
    for (std::size_t b = a + 1; b < link.size(); ++b)
      if (link[a] != link[b]) acm.enabled.emplace_back(static_cast<int>(a), static_cast<int>(b));
  return acm;
}

AllowedCollisionMatrix buildAcm(const Robot& robot, const AcmOptions& o) {
  const std::vector<int> link = shapeLinks(robot);
  const std::vector<std::string> names = robotShapeNames(robot);
  const int n = robot.dof();
  // Shapes matched by a name: the shape itself, or every shape of a link named "link<i>".
  auto matching = [&](const std::string& name) {
    std::set<int> out;
    for (std::size_t s = 0; s < names.size(); ++s)
      if (names[s] == name || "link" + std::to_string(link[s]) == name) out.insert(static_cast<int>(s));
    if (out.empty()) throwBadInput("self_collision: unknown shape or link name '" + name + "'");
    return out;
  };
  auto pairSet = [&](const std::vector<std::pair<std::string, std::string>>& list) {
    std::set<std::pair<int, int>> out;
    for (const auto& [x, y] : list)
      for (int a : matching(x))
        for (int b : matching(y)) out.insert({std::min(a, b), std::max(a, b)});
    return out;
  };
  const std::set<std::pair<int, int>> userDisabled = pairSet(o.disable), userEnabled = pairSet(o.enable);

  // Adjacency skips links without shapes: k−1 and k+1 are neighbours when k has none.
  std::vector<int> occupied;
  for (int l = 0; l <= n; ++l)
    if (static_cast<int>(robot.geometry.links.size()) > l && !robot.geometry.links[l].empty()) occupied.push_back(l);
  auto adjacent = [&](int la, int lb) {
    for (std::size_t k = 0; k + 1 < occupied.size(); ++k)
      if ((occupied[k] == la && occupied[k + 1] == lb) || (occupied[k] == lb && occupied[k + 1] == la)) return true;
    return false;
  };

  const AllowedCollisionMatrix all = AllowedCollisionMatrix::allPairs(robot);
  const CollisionWorld world(robot, Scene{}, all);
  auto collidingAt = [&](const VecX& q) {
    std::set<int> hit;
    for (int k : world.collidingPairs(q)) hit.insert(k - world.selfPairOffset());
    return hit;
  };
  const VecX qRef = o.qRef.size() ? o.qRef : VecX::Zero(n);
  const std::set<int> atRef = o.defaultPose ? collidingAt(qRef) : std::set<int>{};

  std::vector<int> hits(all.enabled.size(), 0);
  const int samples = std::max(o.alwaysSamples, o.neverSamples);
  std::uint64_t state = o.seed;
  for (int s = 0; s < samples; ++s) {
    VecX q(n);
    for (int i = 0; i < n; ++i) {
      const JointLimits& l = robot.joints[i].limits;
      const double lo = std::isfinite(l.q_min) ? l.q_min : -M_PI, hi = std::isfinite(l.q_max) ? l.q_max : M_PI;
      q[i] = lo + (hi - lo) * portableUniform(state);
    }
    for (int k : collidingAt(q)) ++hits[k];
  }

  AllowedCollisionMatrix acm;
  for (std::size_t k = 0; k < all.enabled.size(); ++k) {
    const auto [a, b] = all.enabled[k];
    const double fraction = samples > 0 ? static_cast<double>(hits[k]) / samples : 0.0;
    std::optional<DisabledReason> why;
    if (o.adjacent && adjacent(link[a], link[b])) why = DisabledReason::Adjacent;
    else if (atRef.count(static_cast<int>(k))) why = DisabledReason::Default;
    else if (o.alwaysSamples > 0 && fraction >= o.alwaysFraction) why = DisabledReason::Always;
    else if (o.neverSamples > 0 && hits[k] == 0) why = DisabledReason::Never;
    else if (userDisabled.count({a, b})) why = DisabledReason::User;
    if (why && userEnabled.count({a, b})) why.reset();
    if (why) acm.disabled.push_back({a, b, *why, fraction});
    else acm.enabled.emplace_back(a, b);
  }
  return acm;
}

}  // namespace trajkit::collision

#pragma once
// Shared pieces of the collision tests: the PUMA cell robot, reference worlds and a one-shape
// robot for pairwise distance checks.
#include <cstdint>
#include <memory>

#include "trajkit/collision/reference_scenes.hpp"
#include "trajkit/collision/world.hpp"
#include "trajkit/io/robot_file.hpp"

namespace trajkit::test {

inline const Robot& pumaCell() {
  static const Robot robot = loadRobot("puma_book_cell");
  return robot;
}

inline std::unique_ptr<collision::CollisionWorld> referenceWorld(const std::string& scene) {
  collision::AcmOptions o;
  return std::make_unique<collision::CollisionWorld>(pumaCell(), collision::referenceProblem(scene).scene,
                                                     collision::buildAcm(pumaCell(), o));
}

/// A world whose robot is the single shape `a` (one fixed revolute joint at q = 0, identity
/// frames) and whose scene is the single obstacle `b`: pair 0 is a–b.
inline std::unique_ptr<collision::CollisionWorld> pairWorld(ShapeSpec a, ShapeSpec b, double robotPadding = 0) {
  Robot r;
  r.name = "probe";
  r.joints.resize(1);
  r.links.resize(1);
  r.actuators.resize(1);
  a.name = "a";
  r.geometry.links = {{}, {a}};
  collision::Scene s{{{"b", b}}};
  collision::WorldOptions o;
  o.robotPadding = robotPadding;
  return std::make_unique<collision::CollisionWorld>(r, s, collision::AllowedCollisionMatrix::allPairs(r), o);
}

inline collision::SignedDistance pairDistance(const ShapeSpec& a, const ShapeSpec& b) {
  return pairWorld(a, b)->signedDistance(0, 1, VecX::Zero(1));
}

/// A configuration of the PUMA cell drawn uniformly within its joint limits.
inline VecX uniformPumaConfiguration(std::uint64_t& state) {
  VecX q(6);
  for (int i = 0; i < 6; ++i) {
    const JointLimits& l = pumaCell().joints[i].limits;
    q[i] = l.q_min + (l.q_max - l.q_min) * collision::portableUniform(state);
  }
  return q;
}

inline constexpr double deg = M_PI / 180;

}  // namespace trajkit::test

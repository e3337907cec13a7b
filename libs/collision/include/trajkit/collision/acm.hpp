#pragma once
// The self-collision pair list (allowed-collision matrix) of spec/80 §S2.5, after MoveIt's
// Setup Assistant: candidate pairs are the shapes of different links; a pair is disabled for
// the first applicable reason (adjacent links, collides at q_ref, collides almost always,
// never collides (opt-in), user), and `enable` re-enables any but same-link pairs.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "trajkit/model/robot.hpp"

namespace trajkit::collision {

enum class DisabledReason { Adjacent, Default, Always, Never, User };
const char* toString(DisabledReason reason);

struct AcmOptions {
  VecX qRef;                  ///< reference configuration of `default`; empty = 0
  bool adjacent = true;
  bool defaultPose = true;
  int alwaysSamples = 1000;   ///< 0 = off
  double alwaysFraction = 0.95;
  int neverSamples = 0;       ///< 0 = off (opt-in, unsafe)
  std::uint64_t seed = 7;
  /// Pairs by shape or link name ("link3" or the shape name).
  std::vector<std::pair<std::string, std::string>> disable, enable;
};

/// Robot shape indices are the shapes of robot.geometry in link order.
struct AllowedCollisionMatrix {
  struct Disabled {
    int a = -1, b = -1;
    DisabledReason why = DisabledReason::Adjacent;
    double fraction = 0;  ///< colliding fraction of the samples (always/never)
  };
  std::vector<std::pair<int, int>> enabled;
  std::vector<Disabled> disabled;
  /// Every candidate pair enabled (the ACM used to evaluate the reasons).
  static AllowedCollisionMatrix allPairs(const Robot& robot);
};

/// §S2.5 on robot.geometry. BadInput when a disable/enable name is unknown.
AllowedCollisionMatrix buildAcm(const Robot& robot, const AcmOptions& options);

/// Shape names of robot.geometry in index order.
std::vector<std::string> robotShapeNames(const Robot& robot);

/// A uniform double in [0, 1) from a 64-bit generator state (splitmix64, portable across
/// compilers, unlike std::uniform_real_distribution).
double portableUniform(std::uint64_t& state);

}  // namespace trajkit::collision

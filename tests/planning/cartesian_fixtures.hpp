#pragma once
// The Cartesian planner tests' common scene: the PUMA 560, a start configuration, three goal
// configurations seen through a table frame (COORD) and a tool (TOOL), and every orientation
// mode × blend combination with its options.
#include <string>
#include <vector>

#include "trajkit/core/rotation.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/planning/cartesian_planner.hpp"

namespace trajkit::cartesian_test {

inline const Robot& puma() {
  static const Robot r = loadRobot("puma560");
  return r;
}

inline VecX q6(double a, double b, double c, double d, double e, double f) {
  VecX q(6);
  q << a, b, c, d, e, f;
  return q;
}

inline const VecX kStart = q6(0.2, -0.6, 0.3, 0.4, 0.8, -0.3);
inline const std::vector<VecX> kGoals = {q6(0.5, -0.4, 0.1, 0.6, 1.0, 0.2), q6(0.0, -0.8, 0.45, 0.2, 0.6, -0.5),
                                         q6(0.3, -0.5, 0.2, -0.2, 0.9, 0.4)};
inline const Frame kCoord(rotZ(0.3), Vec3(0.1, 0.2, -0.05));  // a table frame in K0
inline const Frame kTool(rotX(0.2), Vec3(0.0, 0.02, 0.1));     // TOOL = T_{m,E}

/// G0, G1, G2: the goal configurations as via points on the table frame.
inline std::vector<CartesianViaPoint> viaPoints() {
  std::vector<CartesianViaPoint> vias;
  int i = 0;
  for (const VecX& q : kGoals) {
    CartesianViaPoint v;
    v.coord = CoordFrame::stationary(kCoord);
    v.tool = kTool;
    v.pos = kCoord.inverse() * flangeFrame(puma(), q) * kTool;  // T_{0,m} = COORD·POS·TOOL⁻¹
    v.label = "G" + std::to_string(i++);
    vias.push_back(v);
  }
  return vias;
}

inline double frameDiff(const Frame& a, const Frame& b) { return (a.matrix() - b.matrix()).norm(); }

struct Config {
  OrientationMode mode;
  BlendKind kind;
};

/// Every orientation mode with both blends (the rotation-vector mode is quartic only).
inline std::vector<Config> allConfigs() {
  std::vector<Config> c;
  for (OrientationMode m : {OrientationMode::EulerZYZ, OrientationMode::SingleAxis,
                            OrientationMode::TwoAxis, OrientationMode::PaulDrive})
    for (BlendKind k : {BlendKind::Parabolic, BlendKind::Quartic}) c.push_back({m, k});
  c.push_back({OrientationMode::RotVecQuartic, BlendKind::Quartic});
  return c;
}

inline CartesianPlannerOptions options(const Config& c) {
  CartesianPlannerOptions o;
  o.orientation = c.mode;
  o.blend = c.kind;
  o.limits = {0.4, 1.5, 1.0, 3.0};
  o.dt = 0.01;
  return o;
}

inline std::string name(const Config& c) { return std::string(toString(c.mode)) + "/" + toString(c.kind); }

}  // namespace trajkit::cartesian_test

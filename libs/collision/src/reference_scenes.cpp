#include "trajkit/collision/reference_scenes.hpp"

#include "trajkit/core/error.hpp"

namespace trajkit::collision {
namespace {

constexpr double deg = M_PI / 180;

Obstacle box(const std::string& name, const Vec3& lo, const Vec3& hi) { return {name, ShapeSpec::boxMinMax(lo, hi)}; }

VecX degrees(std::initializer_list<double> v) {
  VecX q(static_cast<int>(v.size()));
  int i = 0;
  for (double x : v) q[i++] = x * deg;
  return q;
}

Scene withFloor() { return Scene{{box("floor", {-1.5, -1.5, -0.02}, {1.5, 1.5, 0.0})}}; }

}  // namespace

VecX readyPose() { return degrees({-90, -60, 120, 0, 30, 0}); }

ReferenceProblem referenceProblem(const std::string& name) {
  ReferenceProblem p;
  p.name = name;
  p.scene = withFloor();
  auto& o = p.scene.obstacles;
  if (name == "shelf") {
    o.push_back(box("shelf_side_r", {0.60, -0.47, 0.00}, {0.90, -0.45, 1.32}));
    o.push_back(box("shelf_side_l", {0.60, 0.45, 0.00}, {0.90, 0.47, 1.32}));
    o.push_back(box("shelf_back", {0.90, -0.47, 0.00}, {0.92, 0.47, 1.32}));
    o.push_back(box("board_0", {0.60, -0.45, 0.30}, {0.90, 0.45, 0.32}));
    o.push_back(box("board_1", {0.60, -0.45, 0.62}, {0.90, 0.45, 0.64}));
    o.push_back(box("board_2", {0.60, -0.45, 0.98}, {0.90, 0.45, 1.00}));
    o.push_back(box("board_3", {0.60, -0.45, 1.30}, {0.90, 0.45, 1.32}));
    o.push_back(box("target", {0.82, 0.129, 0.64}, {0.86, 0.169, 0.80}));
    p.start = readyPose();
    p.goal = (VecX(6) << 0, -0.846995, 3.015567, 0, -0.597776, 1.570796).finished();
    Mat3 R;
    R << 0, 0, 1, 1, 0, 0, 0, 1, 0;
    p.goalFrame = Frame(R, Vec3(0.80, 0.149, 0.74));
  } else if (name == "pillars") {
    o.push_back(box("table_top", {0.35, -0.60, 0.38}, {0.95, 0.60, 0.42}));
    o.push_back(box("table_leg_1", {0.35, -0.60, 0.0}, {0.39, -0.56, 0.38}));
    o.push_back(box("table_leg_2", {0.35, 0.56, 0.0}, {0.39, 0.60, 0.38}));
    o.push_back(box("table_leg_3", {0.91, -0.60, 0.0}, {0.95, -0.56, 0.38}));
    o.push_back(box("table_leg_4", {0.91, 0.56, 0.0}, {0.95, 0.60, 0.38}));
    o.push_back({"pillar_l", ShapeSpec::cylinder(0.05, 0.88, Frame::Trans(Vec3(0.60, 0.20, 0.86)))});
    o.push_back({"pillar_r", ShapeSpec::cylinder(0.05, 0.88, Frame::Trans(Vec3(0.60, -0.20, 0.86)))});
    p.start = (VecX(6) << 0.407911, -0.763772, 2.957992, 0, 0.947373, -2.733682).finished();
    p.goal = (VecX(6) << -0.849682, -0.763772, 2.957992, 0, 0.947373, -3.991275).finished();
  } else if (name == "narrow") {
    o.push_back(box("wall_below", {0.50, -1.00, 0.000}, {0.52, 1.00, 0.694}));
    o.push_back(box("wall_above", {0.50, -1.00, 0.934}, {0.52, 1.00, 1.600}));
    o.push_back(box("wall_left", {0.50, 0.269, 0.694}, {0.52, 1.00, 0.934}));
    o.push_back(box("wall_right", {0.50, -1.00, 0.694}, {0.52, 0.029, 0.934}));
    p.start = readyPose();
    p.goal = (VecX(6) << 0, -0.695833, 2.845604, 0, -0.578975, 1.570796).finished();
  } else if (name == "bottle") {
    o.push_back(box("table", {0.60, -0.50, 0.365}, {1.20, 0.50, 0.405}));
    o.push_back(box("hole_wall_bottom", {0.72, -0.031, 0.405}, {0.74, 0.329, 0.530}));
    o.push_back(box("hole_wall_top", {0.72, -0.031, 0.640}, {0.74, 0.329, 0.765}));
    o.push_back(box("hole_wall_left", {0.72, 0.204, 0.530}, {0.74, 0.329, 0.640}));
    o.push_back(box("hole_wall_right", {0.72, -0.031, 0.530}, {0.74, 0.094, 0.640}));
    o.push_back(box("box_far", {1.10, -0.031, 0.405}, {1.12, 0.329, 0.765}));
    o.push_back(box("box_side_r", {0.72, -0.031, 0.405}, {1.12, -0.011, 0.765}));
    o.push_back(box("box_side_l", {0.72, 0.309, 0.405}, {1.12, 0.329, 0.765}));
    o.push_back(box("box_bottom", {0.72, -0.031, 0.405}, {1.12, 0.329, 0.425}));
    o.push_back(box("box_top", {0.72, -0.031, 0.745}, {1.12, 0.329, 0.765}));
    p.start = readyPose();
    p.goal = degrees({0, 10, 80, 0, 0, 0});
  } else {
    throwBadInput("unknown reference scene '" + name + "' (expected shelf, pillars, narrow or bottle)");
  }
  return p;
}

}  // namespace trajkit::collision

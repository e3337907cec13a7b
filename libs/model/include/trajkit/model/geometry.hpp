#pragma once
// Collision geometry attached to the links of a Robot and to static obstacles (spec/80 §S2.1,
// §S2.2): primitive shapes and triangle meshes, each with a pose in its link frame K_i (robot)
// or in the base frame K_B (obstacle). Plain data; the collision module turns it into FCL
// geometry, io reads it from robot and problem files.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "trajkit/core/frame.hpp"
#include "trajkit/core/types.hpp"

namespace trajkit {

enum class ShapeType { Sphere, Box, Cylinder, Capsule, Halfspace, Mesh };
const char* toString(ShapeType type);

/// A triangle surface (not a solid, spec/80 §S2.3), vertices in the shape frame.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  /// Axis-aligned bounds of the vertices: {min, max}.
  std::array<Vec3, 2> bounds() const;
};

struct ShapeSpec {
  std::string name;
  ShapeType type = ShapeType::Sphere;
  double radius = 0;             ///< sphere, cylinder, capsule
  double length = 0;             ///< cylinder (full length), capsule (core segment), along local z
  Vec3 size = Vec3::Zero();      ///< box, full side lengths
  Vec3 normal = Vec3::UnitZ();   ///< halfspace {x : n·x <= offset}, unit normal
  double offset = 0;             ///< halfspace
  std::shared_ptr<const TriangleMesh> mesh;
  Frame pose;                    ///< T_{i,s} (robot) or T_{B,s} (obstacle)
  double padding = 0;            ///< inflation during planning only (obstacles), m

  static ShapeSpec sphere(double r, const Frame& pose = {});
  static ShapeSpec box(const Vec3& size, const Frame& pose = {});
  /// Axis-aligned box between two corners: size max − min, centre (min + max)/2.
  static ShapeSpec boxMinMax(const Vec3& lo, const Vec3& hi);
  static ShapeSpec cylinder(double r, double length, const Frame& pose = {});
  static ShapeSpec capsule(double r, double length, const Frame& pose = {});
  /// Segment form (§S2.1): pose Trans((a+b)/2)·R with R z = (b − a)/|b − a|, l = |b − a|.
  static ShapeSpec capsule(double r, const Vec3& a, const Vec3& b);
  static ShapeSpec cylinder(double r, const Vec3& a, const Vec3& b);
  static ShapeSpec halfspace(const Vec3& n, double c);
  static ShapeSpec meshShape(std::shared_ptr<const TriangleMesh> m, const Frame& pose = {});
};

/// Bounding radius about the shape's own origin (§S2.2): sphere r, capsule r + l/2,
/// cylinder √(r² + (l/2)²), box ½‖size‖, mesh max ‖v‖; infinite for a halfspace.
double boundingRadius(const ShapeSpec& s);

/// A rotation whose z axis is the unit vector `z` (the smallest rotation from e_z onto z).
Mat3 rotationZOnto(const Vec3& z);

/// Shapes per link: links[i] for i = 0..n (0 = the base, never moving; n also carries the tool).
struct RobotGeometry {
  std::vector<std::vector<ShapeSpec>> links;
  bool empty() const;
  int shapeCount() const;
};

}  // namespace trajkit

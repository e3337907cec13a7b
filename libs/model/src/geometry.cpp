#include "trajkit/model/geometry.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

#include "trajkit/core/error.hpp"

namespace trajkit {

const char* toString(ShapeType type) {
  switch (type) {
    case ShapeType::Sphere: return "sphere";
    case ShapeType::Box: return "box";
    case ShapeType::Cylinder: return "cylinder";
    case ShapeType::Capsule: return "capsule";
    case ShapeType::Halfspace: return "halfspace";
    case ShapeType::Mesh: return "mesh";
  }
  return "?";
}

std::array<Vec3, 2> TriangleMesh::bounds() const {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec3& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

ShapeSpec ShapeSpec::sphere(double r, const Frame& pose) {
  ShapeSpec s;
  s.type = ShapeType::Sphere;
  s.radius = r;
  s.pose = pose;
  return s;
}

ShapeSpec ShapeSpec::box(const Vec3& size, const Frame& pose) {
  ShapeSpec s;
  s.type = ShapeType::Box;
  s.size = size;
  s.pose = pose;
  return s;
}

ShapeSpec ShapeSpec::boxMinMax(const Vec3& lo, const Vec3& hi) {
  return box(hi - lo, Frame::Trans(0.5 * (lo + hi)));
}

ShapeSpec ShapeSpec::cylinder(double r, double length, const Frame& pose) {
  ShapeSpec s;
  s.type = ShapeType::Cylinder;
  s.radius = r;
  s.length = length;
  s.pose = pose;
  return s;
}

ShapeSpec ShapeSpec::capsule(double r, double length, const Frame& pose) {
  ShapeSpec s = cylinder(r, length, pose);
  s.type = ShapeType::Capsule;
  return s;
}

Mat3 rotationZOnto(const Vec3& z) {
  const Vec3 e = z.normalized();
  const Vec3 axis = Vec3::UnitZ().cross(e);
  const double c = e.z(), s = axis.norm();
  if (s < 1e-15) return c > 0 ? Mat3::Identity() : Mat3(rotX(M_PI));
  return rotAxis(Vec3(axis / s), std::atan2(s, c));
}

ShapeSpec ShapeSpec::capsule(double r, const Vec3& a, const Vec3& b) {
  if (!((b - a).norm() > 0)) throwBadInput("a segment shape needs 'from' and 'to' to differ");
  return capsule(r, (b - a).norm(), Frame(rotationZOnto(b - a), 0.5 * (a + b)));
}

ShapeSpec ShapeSpec::cylinder(double r, const Vec3& a, const Vec3& b) {
  ShapeSpec s = capsule(r, a, b);
  s.type = ShapeType::Cylinder;
  return s;
}

ShapeSpec ShapeSpec::halfspace(const Vec3& n, double c) {
  ShapeSpec s;
  s.type = ShapeType::Halfspace;
  s.normal = n.normalized();
  s.offset = c / n.norm();
  return s;
}

ShapeSpec ShapeSpec::meshShape(std::shared_ptr<const TriangleMesh> m, const Frame& pose) {
  ShapeSpec s;
  s.type = ShapeType::Mesh;
  s.mesh = std::move(m);
  s.pose = pose;
  return s;
}

double boundingRadius(const ShapeSpec& s) {
  switch (s.type) {
    case ShapeType::Sphere: return s.radius;
    case ShapeType::Capsule: return s.radius + 0.5 * s.length;
    case ShapeType::Cylinder: return std::hypot(s.radius, 0.5 * s.length);
    case ShapeType::Box: return 0.5 * s.size.norm();
    case ShapeType::Halfspace: return std::numeric_limits<double>::infinity();
    case ShapeType::Mesh: {
      double r = 0;
      for (const Vec3& v : s.mesh->vertices) r = std::max(r, v.norm());
      return r;
    }
  }
  return 0;
}

bool RobotGeometry::empty() const { return shapeCount() == 0; }

int RobotGeometry::shapeCount() const {
  int n = 0;
  for (const auto& l : links) n += static_cast<int>(l.size());
  return n;
}

}  // namespace trajkit

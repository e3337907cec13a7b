#pragma once
// Collision shapes in robot and problem files (spec/80 §S2.1, §S6): one map per shape,
//   {name, type: sphere|box|cylinder|capsule|halfspace|mesh, ...parameters, pose: FRAME, padding}
// and the per-link lists `geometry: {links: [{link: i, shapes: [...]}, ...]}`. Meshes are read
// with assimp (STL, OBJ, PLY, ...), relative to the file that names them.
#include <filesystem>
#include <memory>
#include <string>

#include "trajkit/model/geometry.hpp"

namespace trajkit::io {

class Value;

/// Triangles of a mesh file, vertices multiplied by `scale` per axis. BadInput when the file is
/// missing, unreadable, empty, or has non-finite vertices or degenerate triangles.
std::shared_ptr<const TriangleMesh> loadMesh(const std::filesystem::path& path, const Vec3& scale);

/// Where a mesh of loadMesh came from (absolute file path and scale), for the writers that name
/// it again (URDF export, robot files). Carried by the shared_ptr itself (in its deleter), so every
/// copy of a ShapeSpec keeps it while the model's ShapeSpec stays plain data.
struct MeshSource {
  std::string file;
  Vec3 scale = Vec3::Ones();
};
/// nullptr for a mesh that was not read by loadMesh (built in code).
const MeshSource* meshSource(const std::shared_ptr<const TriangleMesh>& mesh);

/// One shape. `directory` resolves relative mesh files; `obstacle` allows halfspaces, boxes by
/// min/max and padding; `defaultName` is used when the map has no `name`.
ShapeSpec parseShape(const Value& v, const std::filesystem::path& directory, bool obstacle, const std::string& defaultName);

/// `links: [{link: i, shapes: [...]}, ...]` for a robot with `dof` joints (links 0..dof).
/// Shape names must be unique over the robot.
RobotGeometry parseRobotGeometry(const Value& links, int dof, const std::filesystem::path& directory);

}  // namespace trajkit::io

#include "trajkit/io/geometry_file.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>

#include <set>

#include "trajkit/io/yaml_value.hpp"

namespace trajkit::io {
namespace {

/// The deleter of loadMesh's meshes, which also remembers their source (see meshSource).
struct MeshSourceDeleter {
  MeshSource source;
  void operator()(const TriangleMesh* mesh) const { delete mesh; }
};

}  // namespace

const MeshSource* meshSource(const std::shared_ptr<const TriangleMesh>& mesh) {
  const MeshSourceDeleter* d = std::get_deleter<MeshSourceDeleter>(mesh);
  return d ? &d->source : nullptr;
}

std::shared_ptr<const TriangleMesh> loadMesh(const std::filesystem::path& path, const Vec3& scale) {
  if (!std::filesystem::is_regular_file(path)) throwBadInput("mesh file '" + path.string() + "' does not exist");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (!scene) throwBadInput("cannot read mesh file '" + path.string() + "': " + importer.GetErrorString());
  std::shared_ptr<TriangleMesh> mesh(
      new TriangleMesh, MeshSourceDeleter{{std::filesystem::absolute(path).lexically_normal().string(), scale}});
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    const int base = static_cast<int>(mesh->vertices.size());
    for (unsigned k = 0; k < am->mNumVertices; ++k)
      mesh->vertices.emplace_back(scale.x() * am->mVertices[k].x, scale.y() * am->mVertices[k].y, scale.z() * am->mVertices[k].z);
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      mesh->triangles.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2])});
    }
  }
  if (mesh->triangles.empty()) throwBadInput("mesh file '" + path.string() + "' has no triangles");
  for (const Vec3& v : mesh->vertices)
    if (!v.allFinite()) throwBadInput("mesh file '" + path.string() + "' has a non-finite vertex");
  for (const auto& t : mesh->triangles) {
    const Vec3 &a = mesh->vertices[t[0]], &b = mesh->vertices[t[1]], &c = mesh->vertices[t[2]];
    if (0.5 * (b - a).cross(c - a).norm() < 1e-14)
      throwBadInput("mesh file '" + path.string() + "' has a degenerate triangle (area < 1e-14 m^2)");
  }
  return mesh;
}

ShapeSpec parseShape(const Value& v, const std::filesystem::path& directory, bool obstacle, const std::string& defaultName) {
  if (obstacle)
    v.allowKeys({"name", "type", "radius", "length", "size", "min", "max", "from", "to", "pose", "normal", "offset",
                 "file", "scale", "padding"});
  else
    v.allowKeys({"name", "type", "radius", "length", "size", "from", "to", "pose", "file", "scale"});
  const Value typeValue = v.at("type", "the shape type");
  const std::string type = obstacle ? typeValue.choice({"sphere", "box", "cylinder", "capsule", "halfspace", "mesh"})
                                    : typeValue.choice({"sphere", "box", "cylinder", "capsule", "mesh"});
  auto only = [&](std::initializer_list<const char*> keys) {
    for (const char* k : {"radius", "length", "size", "min", "max", "from", "to", "pose", "normal", "offset", "file", "scale"}) {
      bool allowed = false;
      for (const char* a : keys) allowed = allowed || std::string(a) == k;
      if (!allowed && v.has(k)) v.at(k, "").fail(std::string("'") + k + "' does not apply to a " + type);
    }
  };
  const Frame pose = v.has("pose") ? v.at("pose", "").frame() : Frame();
  ShapeSpec s;
  if (type == "sphere") {
    only({"radius", "pose"});
    s = ShapeSpec::sphere(v.at("radius", "the radius in m").positive(), pose);
  } else if (type == "box") {
    if (v.has("min") || v.has("max")) {
      only({"min", "max"});
      const Value lo = v.at("min", "the lower corner [x, y, z] in m"), hi = v.at("max", "the upper corner [x, y, z] in m");
      const Vec3 a = lo.vector(3), b = hi.vector(3);
      if (!((b - a).minCoeff() > 0)) hi.fail("expected max > min in every coordinate");
      s = ShapeSpec::boxMinMax(a, b);
    } else {
      only({"size", "pose"});
      const Value size = v.at("size", "the full side lengths [x, y, z] in m (or min/max corners)");
      const Vec3 x = size.vector(3);
      if (!(x.minCoeff() > 0)) size.fail("expected positive side lengths");
      s = ShapeSpec::box(x, pose);
    }
  } else if (type == "cylinder" || type == "capsule") {
    const double r = v.at("radius", "the radius in m").positive();
    if (v.has("from") || v.has("to")) {
      only({"radius", "from", "to"});
      const Value to = v.at("to", "the segment's end point [x, y, z]");
      const Vec3 a = v.at("from", "the segment's start point [x, y, z]").vector(3), b = to.vector(3);
      if (!((b - a).norm() > 0)) to.fail("expected 'to' to differ from 'from'");
      s = type == "capsule" ? ShapeSpec::capsule(r, a, b) : ShapeSpec::cylinder(r, a, b);
    } else {
      only({"radius", "length", "pose"});
      const double l = v.at("length", "the length along the local z axis in m (or from/to)").positive();
      s = type == "capsule" ? ShapeSpec::capsule(r, l, pose) : ShapeSpec::cylinder(r, l, pose);
    }
  } else if (type == "halfspace") {
    only({"normal", "offset"});
    const Value nv = v.at("normal", "the outward normal [x, y, z]");
    const Vec3 n = nv.vector(3);
    if (!(n.norm() > 0)) nv.fail("expected a non-zero normal");
    s = ShapeSpec::halfspace(n, v.has("offset") ? v.at("offset", "").number() : 0.0);
  } else {
    only({"file", "scale", "pose"});
    const Value file = v.at("file", "the mesh file (STL, OBJ, ... read by assimp)");
    Vec3 scale = Vec3::Ones();
    if (auto sc = v.find("scale")) {
      scale = sc->vector(3);
      if (!(scale.minCoeff() > 0)) sc->fail("expected positive scale factors");
    }
    const std::filesystem::path p(file.string());
    const std::filesystem::path resolved = p.is_absolute() ? p : directory / p;
    try {
      s = ShapeSpec::meshShape(loadMesh(resolved, scale), pose);
    } catch (const Error& e) {
      file.fail(e.message());
    }
  }
  s.name = v.has("name") ? v.at("name", "").string() : defaultName;
  if (s.name.empty() || s.name.find('|') != std::string::npos) v.at("name", "").fail("expected a non-empty name without '|'");
  if (auto p = v.find("padding")) s.padding = p->nonNegative();
  if (s.type == ShapeType::Mesh && s.padding > 0) v.at("padding", "").fail("a mesh cannot be padded (it is a surface); use primitives");
  return s;
}

RobotGeometry parseRobotGeometry(const Value& links, int dof, const std::filesystem::path& directory) {
  RobotGeometry g;
  g.links.assign(dof + 1, {});
  std::set<std::string> names;
  std::set<int> seen;
  for (const Value& entry : links.list()) {
    entry.allowKeys({"link", "shapes"});
    const Value lv = entry.at("link", "the link index 0..n (0 = base)");
    const int link = lv.integer();
    if (link < 0 || link > dof) lv.fail("expected a link index 0.." + std::to_string(dof));
    if (!seen.insert(link).second) lv.fail("link " + std::to_string(link) + " is listed twice");
    int k = 0;
    for (const Value& sv : entry.at("shapes", "a list of shapes").list()) {
      ShapeSpec s = parseShape(sv, directory, false, "link" + std::to_string(link) + "_" + std::to_string(k++));
      if (!names.insert(s.name).second) sv.fail("shape name '" + s.name + "' is used twice");
      g.links[link].push_back(std::move(s));
    }
  }
  return g;
}

}  // namespace trajkit::io

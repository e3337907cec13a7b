// <collision> elements of a URDF document → ShapeSpecs (see urdf_internal.hpp). Read with
// TinyXML rather than urdfdom: TinyXML keeps each element's line, so bad geometry is reported
// where it is, and it runs before urdfdom, which would reject an unknown shape without a line.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <tinyxml.h>

#include "trajkit/core/error.hpp"
#include "trajkit/io/geometry_file.hpp"
#include "urdf_internal.hpp"

namespace trajkit::urdf_detail {
namespace {

namespace fs = std::filesystem;

struct Reader {
  std::string file;
  fs::path directory;
  std::string link;  ///< the <link> being read, named in every message

  [[noreturn]] void fail(const TiXmlElement* e, const std::string& message) const {
    std::string text = "link '";
    text.append(link).append("': ").append(message);
    throwBadInput(text, SourceLocation{file, e->Row(), e->Column(), ""});
  }

  /// `<box size="...">` (the element with one attribute, as written), for messages.
  static std::string tag(const TiXmlElement* e, const char* attribute) {
    std::string text = "<";
    text.append(e->Value());
    if (const char* value = attribute ? e->Attribute(attribute) : nullptr)
      text.append(" ").append(attribute).append("=\"").append(value).append("\"");
    return text.append(">");
  }

  /// Whitespace-separated numbers of an attribute; `fallback` when the attribute is absent.
  std::vector<double> numbers(const TiXmlElement* e, const char* attribute, std::size_t count,
                              const std::vector<double>& fallback, const std::string& what) const {
    const char* text = e->Attribute(attribute);
    if (!text) {
      if (fallback.empty()) fail(e, tag(e, nullptr) + ": missing attribute '" + attribute + "' (" + what + ")");
      return fallback;
    }
    std::vector<double> out;
    bool allNumbers = true;
    std::istringstream in(text);
    for (std::string token; in >> token;) {
      char* end = nullptr;
      out.push_back(std::strtod(token.c_str(), &end));
      allNumbers = allNumbers && *end == '\0' && std::isfinite(out.back());
    }
    if (!allNumbers || out.size() != count)
      fail(e, tag(e, attribute) + ": expected " + what);
    return out;
  }

  std::vector<double> positive(const TiXmlElement* e, const char* attribute, std::size_t count, const std::string& what) const {
    const std::vector<double> x = numbers(e, attribute, count, {}, what);
    for (double v : x)
      if (!(v > 0)) fail(e, tag(e, attribute) + ": expected " + what);
    return x;
  }

  Frame origin(const TiXmlElement* collision) const {
    const TiXmlElement* o = collision->FirstChildElement("origin");
    if (!o) return Frame();
    const std::vector<double> xyz = numbers(o, "xyz", 3, {0, 0, 0}, "three numbers x y z in m");
    const std::vector<double> rpy = numbers(o, "rpy", 3, {0, 0, 0}, "three angles roll pitch yaw in rad");
    urdf::Pose pose;
    pose.position = urdf::Vector3(xyz[0], xyz[1], xyz[2]);
    pose.rotation.setFromRPY(rpy[0], rpy[1], rpy[2]);  // the conversion urdfdom applies to joint origins
    return toFrame(pose);
  }

  /// A mesh filename: relative to the URDF's folder, file:// stripped, package:// through ROS_PACKAGE_PATH.
  fs::path meshPath(const TiXmlElement* e, const std::string& name) const {
    const std::string package = "package://", fileUri = "file://";
    if (name.rfind(fileUri, 0) == 0) return fs::path(name.substr(fileUri.size()));
    if (name.rfind(package, 0) == 0) {
      const std::string rest = name.substr(package.size());
      const std::string pkg = rest.substr(0, rest.find('/'));
      const std::string inside = rest.find('/') == std::string::npos ? std::string() : rest.substr(rest.find('/') + 1);
      const char* env = std::getenv("ROS_PACKAGE_PATH");
      std::istringstream dirs(env ? env : "");
      for (std::string dir; std::getline(dirs, dir, ':');) {
        if (dir.empty()) continue;
        if (fs::is_directory(fs::path(dir) / pkg)) return fs::path(dir) / pkg / inside;
        if (fs::path(dir).filename() == pkg) return fs::path(dir) / inside;
      }
      fail(e, "<mesh filename=\"" + name + "\">: package '" + pkg + "' is not found in ROS_PACKAGE_PATH (" +
                  (env ? std::string(env) : std::string("not set")) +
                  "); set ROS_PACKAGE_PATH to the folder that holds it, or write the path relative to the URDF file");
    }
    const fs::path p(name);
    return p.is_absolute() ? p : directory / p;
  }

  ShapeSpec shape(const TiXmlElement* collision) const {
    const TiXmlElement* geometry = collision->FirstChildElement("geometry");
    if (!geometry) fail(collision, "<collision> without <geometry>");
    const TiXmlElement* g = geometry->FirstChildElement();
    if (!g) fail(geometry, "<geometry> without a shape (box, cylinder, sphere or mesh)");
    const std::string type = g->Value();
    const Frame pose = origin(collision);
    ShapeSpec s;
    if (type == "box") {
      const std::vector<double> x = positive(g, "size", 3, "three positive side lengths in m");
      s = ShapeSpec::box(Vec3(x[0], x[1], x[2]), pose);
    } else if (type == "cylinder") {  // URDF: along local z, centred at the origin — trajkit's convention
      const double r = positive(g, "radius", 1, "a positive radius in m")[0];
      s = ShapeSpec::cylinder(r, positive(g, "length", 1, "a positive length in m")[0], pose);
    } else if (type == "sphere") {
      s = ShapeSpec::sphere(positive(g, "radius", 1, "a positive radius in m")[0], pose);
    } else if (type == "mesh") {
      const char* filename = g->Attribute("filename");
      if (!filename || !*filename) fail(g, "<mesh> without a filename");
      const std::vector<double> sc = numbers(g, "scale", 3, {1, 1, 1}, "three scale factors");
      const Vec3 scale(sc[0], sc[1], sc[2]);
      if (!(scale.minCoeff() > 0)) fail(g, tag(g, "scale") + ": expected positive scale factors");
      const fs::path path = meshPath(g, filename);
      try {
        s = ShapeSpec::meshShape(io::loadMesh(path, scale), pose);
      } catch (const Error& e) {
        fail(g, e.message());
      }
    } else {
      fail(g, "unknown collision shape <" + type + ">; expected box, cylinder, sphere or mesh");
    }
    if (const char* name = collision->Attribute("name")) s.name = name;
    return s;
  }
};

bool near(const Vec3& a, const Vec3& b, double scale) { return (a - b).norm() <= 1e-12 * (1 + scale); }

/// A cylinder N with spheres N__cap_a / N__cap_b of its radius at its two ends becomes capsule N.
void mergeCapsules(std::vector<ShapeSpec>& shapes) {
  auto find = [&](const std::string& name) {
    for (std::size_t k = 0; k < shapes.size(); ++k)
      if (shapes[k].type == ShapeType::Sphere && shapes[k].name == name) return static_cast<int>(k);
    return -1;
  };
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    ShapeSpec& c = shapes[k];
    if (c.type != ShapeType::Cylinder || c.name.empty()) continue;
    const int a = find(c.name + kCapsuleCapA), b = find(c.name + kCapsuleCapB);
    if (a < 0 || b < 0) continue;
    const Vec3 half = 0.5 * c.length * c.pose.R.col(2);
    const double size = c.pose.p.norm() + c.length;
    const ShapeSpec &sa = shapes[a], &sb = shapes[b];
    if (std::abs(sa.radius - c.radius) > 1e-12 * c.radius || std::abs(sb.radius - c.radius) > 1e-12 * c.radius ||
        !near(sa.pose.p, c.pose.p - half, size) || !near(sb.pose.p, c.pose.p + half, size))
      continue;
    c.type = ShapeType::Capsule;
    shapes.erase(shapes.begin() + std::max(a, b));
    shapes.erase(shapes.begin() + std::min(a, b));
    k = static_cast<std::size_t>(-1);  // indices moved: start over (lists are short)
  }
}

}  // namespace

std::map<std::string, std::vector<ShapeSpec>> readCollisions(const std::string& xml, const std::string& file) {
  std::map<std::string, std::vector<ShapeSpec>> out;
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (doc.Error() || !robot) return out;
  Reader reader{file, fs::path(file).parent_path(), ""};
  for (const TiXmlElement* link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    if (!name) continue;  // urdfdom reports it
    reader.link = name;
    std::vector<ShapeSpec> shapes;
    for (const TiXmlElement* c = link->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision"))
      shapes.push_back(reader.shape(c));
    mergeCapsules(shapes);
    if (!shapes.empty()) out[name] = std::move(shapes);
  }
  return out;
}

}  // namespace trajkit::urdf_detail

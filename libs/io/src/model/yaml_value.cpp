#include "trajkit/io/yaml_value.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "trajkit/core/parse_number.hpp"
#include "trajkit/core/rotation.hpp"
#include "trajkit/io/limits.hpp"
#include "trajkit/io/untrusted_input.hpp"

namespace trajkit::io {
namespace {

std::string joinChoices(std::initializer_list<const char*> items) {
  std::string out;
  for (const char* s : items) {
    if (!out.empty()) out += ", ";
    out += s;
  }
  return out;
}

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "'" + excerpt(n.Scalar()) + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    default: return "an undefined value";
  }
}

/// Refuses nesting deeper than kMaxNestingDepth, more than kMaxYamlValues values (aliases
/// counted where they are used) and map keys that are not scalars, before any accessor recurses
/// into the tree.
void checkShape(const YAML::Node& n, int depth, long& count, const std::string& file) {
  if (++count > limits::kMaxYamlValues)
    throwBadInput("too many YAML values (more than " + std::to_string(limits::kMaxYamlValues) +
                      ", aliases counted where they are used)",
                  {file, n.Mark().line + 1, n.Mark().column + 1, ""});
  if (depth > limits::kMaxNestingDepth)
    throwBadInput("YAML nested deeper than " + std::to_string(limits::kMaxNestingDepth) + " levels",
                  {file, n.Mark().line + 1, n.Mark().column + 1, ""});
  if (n.IsSequence())
    for (const YAML::Node& c : n) checkShape(c, depth + 1, count, file);
  else if (n.IsMap())
    for (const auto& kv : n) {
      // A complex key (`? [a, b]: 1`, `{a: 1}: 2`) is valid YAML but names no trajkit key;
      // refused here once, so that every key of a map is a string (found by fuzz_robot).
      if (kv.first.IsSequence() || kv.first.IsMap())
        throwBadInput("expected a key name, got " + describe(kv.first) + " as a map key",
                      {file, kv.first.Mark().line + 1, kv.first.Mark().column + 1, ""});
      checkShape(kv.first, depth + 1, count, file);
      checkShape(kv.second, depth + 1, count, file);
    }
}

/// Length of the UTF-8 sequence starting at s[i], or 0 when it is invalid.
std::size_t utf8Length(const std::string& s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  const std::size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
  if (len == 0 || i + len > s.size()) return 0;
  for (std::size_t k = 1; k < len; ++k)
    if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return 0;
  return len;
}

}  // namespace

std::string excerpt(const std::string& text, std::size_t max) {
  std::string out;
  std::size_t chars = 0;
  for (std::size_t i = 0; i < text.size();) {
    if (chars == max) return out + "…";
    const std::size_t len = utf8Length(text, i);
    const auto c = static_cast<unsigned char>(text[i]);
    if (len == 0 || (len == 1 && (c < 0x20 || c == 0x7F))) {
      out += '?';
      i += len == 0 ? 1 : len;
    } else {
      out.append(text, i, len);
      i += len;
    }
    ++chars;
  }
  return out;
}

bool readFileBounded(const std::string& path, std::uintmax_t limit, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  text.clear();
  char chunk[65536];
  while (text.size() <= limit && in.read(chunk, sizeof chunk).gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (!in) break;
  }
  return true;
}

std::string binaryContentProblem(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t len = utf8Length(text, i);
    const auto c = static_cast<unsigned char>(text[i]);
    if (len == 0) return "it is not UTF-8 text (a binary file?)";
    if (len == 1 && ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F))
      return "it contains control bytes (a binary file?)";
    i += len;
  }
  return "";
}

std::string rotationProblem(const Mat3& r) {
  const double orth = (r.transpose() * r - Mat3::Identity()).norm();
  if (orth <= 1e-6 && r.determinant() > 0) return "";
  return "rotation is not orthonormal with determinant +1 (|RᵀR − I| = " + std::to_string(orth) +
         ", det = " + std::to_string(r.determinant()) + ")";
}

Mat3 nearestRotation(const Mat3& r) {
  Eigen::JacobiSVD<Mat3> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

Value::Value(YAML::Node node, std::shared_ptr<const std::string> file, std::string key, YAML::Mark mark)
    : node_(std::move(node)), file_(std::move(file)), key_(std::move(key)), mark_(mark) {}

Value Value::parse(const std::string& text, const std::string& file) {
  auto name = std::make_shared<const std::string>(file);
  try {
    YAML::Node root = YAML::Load(text);
    // The top level is described by its type only: a text file that is not YAML keys (such
    // as /etc/passwd) parses as one long scalar, which must not be echoed.
    if (!root.IsMap())
      throwBadInput("expected a YAML map of keys at the top level, got " +
                        std::string(root.IsScalar() ? "plain text" : root.IsSequence() ? "a list" : "nothing") +
                        " (not a trajkit problem or robot file?)",
                    {file, 1, 1, ""});
    long count = 0;
    checkShape(root, 0, count, file);
    return Value(root, name, "", root.Mark());
  } catch (const YAML::Exception& e) {
    throwBadInput("YAML syntax error: " + e.msg, {file, e.mark.line + 1, e.mark.column + 1, ""});
  }
}

Value Value::load(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throwBadInput("is a directory, not a file", {path, 0, 0, ""});
  std::string text;
  if (!readFileBounded(path, limits::kMaxInputFileBytes, text)) throwBadInput("cannot read file (does it exist?)", {path, 0, 0, ""});
  if (text.size() > limits::kMaxInputFileBytes)
    throwBadInput("file larger than " + std::to_string(limits::kMaxInputFileBytes >> 20) +
                      " MiB: not a problem or robot file",
                  {path, 0, 0, ""});
  const std::string binary = binaryContentProblem(text);
  if (!binary.empty()) throwBadInput("not a problem or robot file: " + binary, {path, 0, 0, ""});
  return parse(text, path);
}

SourceLocation Value::where() const {
  SourceLocation w{*file_, 0, 0, key_};
  if (mark_.line >= 0) {
    w.line = mark_.line + 1;
    w.column = mark_.column + 1;
  }
  return w;
}

void Value::fail(const std::string& message) const { throwBadInput(message, where()); }

std::string Value::childKey(const std::string& k) const { return key_.empty() ? k : key_ + "." + k; }

void Value::allowKeys(std::initializer_list<const char*> allowed) const {
  allowKeys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void Value::allowKeys(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) fail("expected a map, got " + describe(node_));
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>();
    bool ok = false;
    for (const std::string& a : allowed) ok = ok || k == a;
    if (!ok) {
      const YAML::Mark m = kv.first.Mark();
      std::string names;
      for (const std::string& a : allowed) names += (names.empty() ? "" : ", ") + a;
      throwBadInput("unknown key '" + excerpt(k) + "' (expected one of: " + names + ")",
                    {*file_, m.line + 1, m.column + 1, childKey(excerpt(k))});
    }
  }
}

bool Value::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

std::optional<Value> Value::find(const std::string& key) const {
  if (!node_.IsMap()) fail("expected a map, got " + describe(node_));
  YAML::Node child = node_[key];
  if (!child.IsDefined()) return std::nullopt;
  const YAML::Mark m = child.Mark().line >= 0 ? child.Mark() : mark_;
  return Value(child, file_, childKey(key), m);
}

Value Value::at(const std::string& key, const std::string& what) const {
  std::optional<Value> v = find(key);
  if (!v) throwBadInput("missing key '" + key + "' (expected " + what + ")", {*file_, where().line, where().column, childKey(key)});
  return *v;
}

std::vector<Value> Value::list() const {
  if (!node_.IsSequence()) fail("expected a list, got " + describe(node_));
  std::vector<Value> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    YAML::Node child = node_[i];
    out.push_back(Value(child, file_, key_ + "[" + std::to_string(i) + "]",
                        child.Mark().line >= 0 ? child.Mark() : mark_));
  }
  return out;
}

std::vector<Value> Value::list(std::size_t min_size) const {
  std::vector<Value> out = list();
  if (out.size() < min_size) fail("expected a list of at least " + std::to_string(min_size) + " entries, got " + std::to_string(out.size()));
  return out;
}

double Value::number() const {
  if (!node_.IsScalar()) fail("expected a number, got " + describe(node_));
  // Not yaml-cpp's as<double>: it accepts ".inf"/".nan", and trajkit inputs must be finite.
  const std::string& s = node_.Scalar();
  const ParsedNumber parsed = parseNumber(s);
  if (parsed.status == NumberStatus::NotANumber) fail("expected a number, got '" + excerpt(s) + "'");
  if (parsed.status == NumberStatus::NotFinite) fail("expected a finite number, got '" + excerpt(s) + "'");
  return parsed.value;
}

double Value::positive() const {
  const double v = number();
  if (!(v > 0)) fail("expected a positive number, got " + node_.Scalar());
  return v;
}

double Value::nonNegative() const {
  const double v = number();
  if (v < 0) fail("expected a non-negative number, got " + node_.Scalar());
  return v;
}

int Value::integer() const {
  const double v = number();
  if (v != std::floor(v) || std::abs(v) > 2e9) fail("expected an integer, got " + node_.Scalar());
  return static_cast<int>(v);
}

bool Value::boolean() const {
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  fail("expected true or false, got " + describe(node_));
}

std::string Value::string() const {
  if (!node_.IsScalar()) fail("expected a string, got " + describe(node_));
  return node_.Scalar();
}

std::string Value::choice(std::initializer_list<const char*> choices) const {
  const std::string s = node_.IsScalar() ? node_.Scalar() : std::string();
  for (const char* c : choices)
    if (node_.IsScalar() && s == c) return s;
  fail("expected one of: " + joinChoices(choices) + "; got " + describe(node_));
}

double Value::angle() const {
  if (node_.IsMap()) {
    allowKeys({"deg"});
    return at("deg", "an angle in degrees").number() * M_PI / 180.0;
  }
  if (!node_.IsScalar()) fail("expected an angle in radians, or {deg: <number>}, got " + describe(node_));
  return number();
}

VecX Value::vector(int n) const {
  if (!node_.IsSequence()) {
    fail(n >= 0 ? "expected a list of " + std::to_string(n) + " numbers, got " + describe(node_)
                : "expected a list of numbers, got " + describe(node_));
  }
  std::vector<Value> items = list();
  if (n >= 0 && static_cast<int>(items.size()) != n)
    fail("expected a list of " + std::to_string(n) + " numbers, got " + std::to_string(items.size()));
  VecX v(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) v[i] = items[i].number();
  return v;
}

VecX Value::angles(int n) const {
  if (node_.IsMap()) {
    allowKeys({"deg"});
    return at("deg", "a list of angles in degrees").vector(n) * (M_PI / 180.0);
  }
  if (!node_.IsSequence())
    fail("expected a list of angles in radians, or {deg: [...]}, got " + describe(node_));
  return vector(n);
}

MatX Value::matrix(int rows, int cols) const {
  const std::string shape = rows >= 0 && cols >= 0
                                ? "a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix as a list of rows"
                                : "a matrix as a list of rows";
  if (!node_.IsSequence()) fail("expected " + shape + ", got " + describe(node_));
  std::vector<Value> r = list();
  if ((rows >= 0 && static_cast<int>(r.size()) != rows) || r.empty())
    fail("expected " + shape + ", got " + std::to_string(r.size()) + " rows");
  const int c = cols >= 0 ? cols : static_cast<int>(r[0].isSequence() ? r[0].list().size() : 0);
  MatX m(r.size(), c);
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!r[i].isSequence() || static_cast<int>(r[i].list().size()) != c)
      r[i].fail("expected " + shape + ": every row a list of " + std::to_string(c) + " numbers");
    m.row(i) = r[i].vector(c).transpose();
  }
  return m;
}

Mat3 Value::rotation() const {
  if (node_.IsMap()) {
    allowKeys({"rpy", "euler_zyz", "axis", "angle"});
    if (auto v = find("rpy")) {  // Rz(φ) Ry(θ) Rx(ψ)   (1.81)
      const VecX a = v->angles(3);
      return rotZ(a[0]) * rotY(a[1]) * rotX(a[2]);
    }
    if (auto v = find("euler_zyz")) {  // Rz(φ) Ry(θ) Rz(ψ)   (1.65)
      const VecX a = v->angles(3);
      return rotZ(a[0]) * rotY(a[1]) * rotZ(a[2]);
    }
    const Value axis = at("axis", "a unit rotation axis [x, y, z]");
    Vec3 t = axis.vector(3);
    if (std::abs(t.norm() - 1.0) > 1e-6) axis.fail("expected a unit axis vector (norm 1), got norm " + std::to_string(t.norm()));
    return rotAxis<double>(t.normalized(), at("angle", "a rotation angle").angle());
  }
  const Mat3 r = matrix(3, 3);
  if (const std::string problem = rotationProblem(r); !problem.empty()) fail(problem);
  return nearestRotation(r);
}

Frame Value::frame() const {
  if (node_.IsScalar() && node_.Scalar() == "identity") return Frame::Identity();
  if (node_.IsMap()) {
    allowKeys({"p", "R"});
    Frame f;
    if (auto p = find("p")) f.p = p->vector(3);
    if (auto r = find("R")) f.R = r->rotation();
    return f;
  }
  if (!node_.IsSequence()) fail("expected a frame: a 4x4 matrix, {p: [x,y,z], R: rotation} or identity; got " + describe(node_));
  const MatX m = matrix(4, 4);
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-12) fail("expected the last row of a homogeneous matrix to be [0, 0, 0, 1]");
  const Mat3 r = m.topLeftCorner<3, 3>();
  if (const std::string problem = rotationProblem(r); !problem.empty()) fail(problem);
  return Frame(nearestRotation(r), m.topRightCorner<3, 1>());
}

}  // namespace trajkit::io

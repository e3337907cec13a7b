#pragma once
// A YAML node that knows where it came from. Every accessor validates the node's form and, on
// failure, throws a BadInput trajkit::Error naming the file, line, column, the dotted key path
// and the expected form — the one mechanism behind every problem-file and robot-file message.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "trajkit/core/error.hpp"
#include "trajkit/core/frame.hpp"
#include "trajkit/core/types.hpp"

namespace trajkit::io {

/// Why `r` is not accepted as a rotation ("rotation is not orthonormal ..."), or "" when it is
/// orthonormal with det +1 within 1e-6.
std::string rotationProblem(const Mat3& r);
/// The rotation nearest to an accepted `r` (SVD), so 9-digit inputs become exact rotations.
Mat3 nearestRotation(const Mat3& r);

class Value {
 public:
  /// Parses YAML text; `file` is the name used in messages. Syntax errors become BadInput.
  static Value parse(const std::string& text, const std::string& file);
  /// Reads and parses a file (BadInput if it cannot be read).
  static Value load(const std::string& path);

  const std::string& file() const { return *file_; }
  const std::string& key() const { return key_; }
  SourceLocation where() const;
  [[noreturn]] void fail(const std::string& message) const;

  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }

  // ---- maps
  /// Every key of this map must be one of `allowed`; otherwise "unknown key 'x' (expected one of: ...)".
  void allowKeys(std::initializer_list<const char*> allowed) const;
  void allowKeys(const std::vector<std::string>& allowed) const;
  bool has(const std::string& key) const;
  /// A required child: "missing key 'x' (expected <what>)" when absent.
  Value at(const std::string& key, const std::string& what) const;
  std::optional<Value> find(const std::string& key) const;

  // ---- sequences
  std::vector<Value> list() const;
  std::vector<Value> list(std::size_t min_size) const;

  // ---- scalars
  double number() const;                 ///< a finite real number
  double positive() const;               ///< > 0
  double nonNegative() const;            ///< >= 0
  int integer() const;
  bool boolean() const;
  std::string string() const;
  /// One of `choices`, else "expected one of: a, b, c".
  std::string choice(std::initializer_list<const char*> choices) const;
  /// An angle in radians: a number, or {deg: number}.
  double angle() const;

  // ---- vectors and matrices
  /// A list of numbers; n >= 0 checks the length.
  VecX vector(int n = -1) const;
  /// Angles in radians: a list of numbers, or {deg: [..]}; n >= 0 checks the length.
  VecX angles(int n = -1) const;
  /// A list of rows; rows/cols >= 0 check the shape.
  MatX matrix(int rows = -1, int cols = -1) const;
  /// A 3x3 rotation: rows [[..],[..],[..]] orthonormal with det +1 (tolerance 1e-6),
  /// or {rpy: [..]} / {euler_zyz: [..]} (radians or {deg: [..]}), or {axis: [..], angle: a}.
  Mat3 rotation() const;
  /// A frame: a 4x4 homogeneous matrix (last row 0 0 0 1), or {p: [x,y,z], R: rotation};
  /// "identity" is accepted.
  Frame frame() const;

 private:
  Value(YAML::Node node, std::shared_ptr<const std::string> file, std::string key, YAML::Mark mark);
  std::string childKey(const std::string& k) const;

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string key_;
  YAML::Mark mark_;  ///< where the node (or, for a missing one, its parent) is
};

}  // namespace trajkit::io

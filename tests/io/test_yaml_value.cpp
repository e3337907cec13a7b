// The located YAML reader behind every problem-file message.
#include <gtest/gtest.h>

#include <cmath>

#include "trajkit/core/error.hpp"
#include "trajkit/io/yaml_value.hpp"

namespace trajkit::io {
namespace {

template <class F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(YamlValue, AnglesInRadiansOrDegrees) {
  const Value v = Value::parse("a: 0.5\nb: {deg: 90}\nc: {deg: [0, 45, 180]}\n", "t.yaml");
  EXPECT_DOUBLE_EQ(v.at("a", "").angle(), 0.5);
  EXPECT_DOUBLE_EQ(v.at("b", "").angle(), M_PI / 2);
  const VecX c = v.at("c", "").angles(3);
  EXPECT_DOUBLE_EQ(c[1], M_PI / 4);
  EXPECT_DOUBLE_EQ(c[2], M_PI);
}

TEST(YamlValue, FramesFromMatrixAndParts) {
  const Value v = Value::parse(
      "T: [[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]\n"
      "U: {p: [1, 2, 3], R: {axis: [0, 0, 1], angle: {deg: 90}}}\n",
      "t.yaml");
  const Frame t = v.at("T", "").frame(), u = v.at("U", "").frame();
  EXPECT_NEAR((t.matrix() - u.matrix()).norm(), 0, 1e-15);
}

TEST(YamlValue, ErrorsNameFileLineColumnKey) {
  const Value v = Value::parse("m: [[1, 2], [3]]\nx: abc\nT: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]]\n", "t.yaml");
  EXPECT_EQ(messageOf([&] { v.at("m", "").matrix(2, 2); }),
            "t.yaml:1:13: key 'm[1]': expected a 2x2 matrix as a list of rows: every row a list of 2 numbers");
  EXPECT_EQ(messageOf([&] { v.at("x", "").number(); }), "t.yaml:2:4: key 'x': expected a number, got 'abc'");
  EXPECT_EQ(messageOf([&] { v.at("y", "a number"); }), "t.yaml:1:1: key 'y': missing key 'y' (expected a number)");
  EXPECT_EQ(messageOf([&] { v.at("T", "").frame(); }),
            "t.yaml:3:4: key 'T': expected the last row of a homogeneous matrix to be [0, 0, 0, 1]");
  EXPECT_EQ(messageOf([&] { Value::parse("a: [1, 2\n", "s.yaml"); }).substr(0, 9), "s.yaml:2:");
}

}  // namespace
}  // namespace trajkit::io

// Robot files and the compiled-in catalogue.
#include <gtest/gtest.h>

#include <cmath>

#include "trajkit/core/error.hpp"
#include "trajkit/io/robot_file.hpp"

namespace trajkit {
namespace {

std::string badInputMessage(const std::string& yaml) {
  try {
    parseRobot(yaml, "bad.yaml");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return "";
}

TEST(Catalogue, EveryEntryLoadsAndValidates) {
  const std::vector<CatalogueEntry> entries = catalogue();
  EXPECT_GE(entries.size(), 20u);
  for (const CatalogueEntry& e : entries) {
    const Robot r = loadRobot(e.name);
    EXPECT_EQ(r.name, e.name);
    EXPECT_EQ(r.dof(), e.dof);
    EXPECT_NO_THROW(validate(r)) << e.name;
  }
}

TEST(Catalogue, CompleteRobotsHaveTheirDof) {
  for (const char* name : {"puma560", "stanford", "elbow", "puma_book", "ibm_rs7565", "fanuc_m1", "unimate_4000b"})
    EXPECT_EQ(loadRobot(name).dof(), 6) << name;
  EXPECT_EQ(loadRobot("scara").dof(), 4);
  EXPECT_EQ(loadRobot("planar2r").dof(), 2);
  EXPECT_EQ(loadRobot("stanford").ik_family, "stanford");
}

TEST(Catalogue, Puma560Parameters) {
  const Robot r = loadRobot("puma560");
  ASSERT_EQ(r.dof(), 6);
  EXPECT_DOUBLE_EQ(r.joints[0].alpha, M_PI / 2);
  EXPECT_DOUBLE_EQ(r.joints[1].a, 0.4318);
  EXPECT_DOUBLE_EQ(r.joints[2].d, 0.15005);
  EXPECT_DOUBLE_EQ(r.joints[2].a, 0.0203);
  EXPECT_DOUBLE_EQ(r.joints[2].alpha, -M_PI / 2);
  EXPECT_DOUBLE_EQ(r.joints[3].d, 0.4318);
  EXPECT_DOUBLE_EQ(r.links[1].mass, 17.4);
  EXPECT_EQ(r.links[1].com, Vec3(-0.3638, 0.006, 0.2275));
  EXPECT_DOUBLE_EQ(r.links[1].inertia(2, 2), 0.539);
  EXPECT_DOUBLE_EQ(r.links[0].inertia(1, 1), 0.35);
  EXPECT_DOUBLE_EQ(r.actuators[0].G, -62.6111);
  EXPECT_DOUBLE_EQ(r.actuators[5].Tc_neg, -10.5e-3);
  EXPECT_DOUBLE_EQ(r.actuators[3].Jm, 33e-6);
  EXPECT_EQ(r.gravity, Vec3(0, 0, -9.81));
  EXPECT_DOUBLE_EQ(r.joints[1].limits.q_min, -225 * M_PI / 180);
}

TEST(Catalogue, ConcatenationWithPlus) {
  const Robot r = loadRobot("stanford_arm+rpy_wrist");
  ASSERT_EQ(r.dof(), 6);
  EXPECT_EQ(r.joints[2].variable, JointVariable::D);
  EXPECT_EQ(r.joints[5].variable, JointVariable::Alpha);
}

TEST(Catalogue, UnknownRobot) {
  try {
    loadRobot("no_such_robot");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("unknown robot 'no_such_robot'"), std::string::npos) << e.what();
  }
}

TEST(RobotFile, InlineChainWithBaseAndTool) {
  const Robot r = parseRobot(
      "name: r\njoints:\n  - dh: {theta: {deg: 90}, d: 0.5, a: 0.25, alpha: 0}\n    variable: theta\n"
      "tool: {p: [0, 0, 0.1]}\nbase: {R: {rpy: {deg: [0, 0, 90]}}, p: [1, 2, 3]}\n",
      "inline.yaml");
  EXPECT_DOUBLE_EQ(r.joints[0].theta, M_PI / 2);
  EXPECT_EQ(r.tool.p, Vec3(0, 0, 0.1));
  EXPECT_NEAR((r.base.R * Vec3(0, 1, 0) - Vec3(0, 0, 1)).norm(), 0, 1e-15);
}

TEST(RobotFile, ExactErrorMessages) {
  EXPECT_EQ(badInputMessage("name: r\njoints:\n  - dh: {theta: 0}\n    colour: red\n"),
            "bad.yaml:4:5: key 'joints[0].colour': unknown key 'colour' (expected one of: dh, variable, origin, axis, type, limits, link, actuator)");
  EXPECT_EQ(badInputMessage("joints:\n  - dh: {theta: 0}\n    link: {mass: -1}\n"),
            "bad.yaml:3:18: key 'joints[0].link.mass': expected a non-negative mass in kg, got -1");
  EXPECT_EQ(badInputMessage("joints:\n  - dh: {theta: 0}\n    link: {mass: 1, inertia: [[1, 2, 0], [2, 1, 0], [0, 0, 1]]}\n"),
            "bad.yaml:3:30: key 'joints[0].link.inertia': inertia about the centre of mass must be positive "
            "semi-definite (principal moments -1.000000, 1.000000, 3.000000)");
  EXPECT_EQ(badInputMessage("joints:\n  - dh: {theta: .nan}\n"),
            "bad.yaml:2:17: key 'joints[0].dh.theta': expected a number, got '.nan'");
  EXPECT_EQ(badInputMessage("joints:\n  - dh: {theta: 0}\n    variable: phi\n"),
            "bad.yaml:3:15: key 'joints[0].variable': expected one of: theta, d, a, alpha; got 'phi'");
  EXPECT_EQ(badInputMessage("joints:\n  - {variable: d}\n"),
            "bad.yaml:2:5: key 'joints[0].dh': missing key 'dh' (expected the DH row {theta, d, a, alpha} (book convention (1.120)))");
  EXPECT_EQ(badInputMessage("joints:\n  - dh: {theta: 0}\ntool: {p: [0, 0]}\n"),
            "bad.yaml:3:11: key 'tool.p': expected a list of 3 numbers, got 2");
  EXPECT_EQ(badInputMessage("joints:\n  - dh: {theta: nan}\n"),
            "bad.yaml:2:17: key 'joints[0].dh.theta': expected a finite number, got 'nan'");
  EXPECT_EQ(badInputMessage("joints:\n  - dh: {theta: 0}\nbase: {R: [[1, 0, 0], [0, 1, 0], [0, 0.5, 1]]}\n"),
            "bad.yaml:3:11: key 'base.R': rotation is not orthonormal with determinant +1 (|RᵀR − I| = 0.750000, det = 1.000000)");
  EXPECT_EQ(badInputMessage("joints: []\n"), "bad.yaml:1:9: key 'joints': expected a list of at least 1 entries, got 0");
}

TEST(RobotFile, GeneralJointForm) {
  const Robot r = parseRobot(
      "name: g\njoints:\n"
      "  - {origin: {p: [0, 0, 0.3], R: {rpy: [0.5, 0, 0]}}, axis: [0, 0, 2], type: revolute, limits: {q: [-1, 1]}}\n"
      "  - {origin: {p: [0.4, 0, 0]}, axis: [1, 0, 0], type: prismatic}\n"
      "  - {dh: {theta: 0, d: 0, a: 0.1, alpha: 0}}\n",
      "g.yaml");
  ASSERT_EQ(r.dof(), 3);
  EXPECT_EQ(r.joints[0].variable, JointVariable::Revolute);
  EXPECT_EQ(r.joints[0].axis, Vec3(0, 0, 1));  // normalised
  EXPECT_DOUBLE_EQ(r.joints[0].origin.p.z(), 0.3);
  EXPECT_NEAR(r.joints[0].origin.R(1, 0), std::sin(0.5), 1e-15);
  EXPECT_EQ(r.joints[0].limits.q_max, 1.0);
  EXPECT_EQ(r.joints[1].variable, JointVariable::Prismatic);
  EXPECT_FALSE(r.joints[1].revolute());
  EXPECT_EQ(r.joints[2].variable, JointVariable::Theta);
  EXPECT_EQ(badInputMessage("joints:\n  - {origin: identity, axis: [0, 0, 1]}\n"),
            "bad.yaml:2:5: key 'joints[0].type': missing key 'type' (expected the joint type: revolute or prismatic)");
  EXPECT_EQ(badInputMessage("joints:\n  - {type: revolute, axis: [0, 0, 0]}\n"),
            "bad.yaml:2:28: key 'joints[0].axis': expected a non-zero joint axis");
  EXPECT_EQ(badInputMessage("joints:\n  - {type: revolute, dh: {theta: 0}}\n"),
            "bad.yaml:2:5: key 'joints[0]': expected either a DH row (dh, variable) or the general form (origin, axis, type), not both");
}

}  // namespace
}  // namespace trajkit

// URDF import and export: the catalogue puma560 exported and read back, and a URDF written by
// hand for the PUMA 560 (data/urdf/puma560.urdf), are the same mechanism as the DH model:
// forward kinematics, Jacobian, rigid-body inverse dynamics and inertia matrix agree to 1e-12.
#include <gtest/gtest.h>

#include <random>

#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/dynamics.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/io/urdf.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/jacobian.hpp"

namespace trajkit {
namespace {

const std::string kHandUrdf = std::string(TRAJKIT_SOURCE_DIR) + "/data/urdf/puma560.urdf";

double maxDiff(const MatX& a, const MatX& b) { return (a - b).cwiseAbs().maxCoeff() / (1 + b.cwiseAbs().maxCoeff()); }

/// Same FK (tool frame in the base frame), world Jacobian at the TCP, rigid-body τ and H.
void expectSameMechanism(const Robot& a, const Robot& b, unsigned seed) {
  ASSERT_EQ(a.dof(), b.dof());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const DynamicsOptions rigid{true, Armature::none, false};
  for (int k = 0; k < 10; ++k) {
    VecX q(a.dof()), qd(a.dof()), qdd(a.dof());
    for (int i = 0; i < a.dof(); ++i) {
      q[i] = 3 * u(rng);
      qd[i] = 2 * u(rng);
      qdd[i] = 3 * u(rng);
    }
    EXPECT_LT(maxDiff(forwardKinematics(a, q).matrix(), forwardKinematics(b, q).matrix()), 1e-12);
    EXPECT_LT(maxDiff(jacobian(a, q, JacobianFrame::World), jacobian(b, q, JacobianFrame::World)), 1e-12);
    EXPECT_LT(maxDiff(rnea(a, q, qd, qdd, rigid), rnea(b, q, qd, qdd, rigid)), 1e-12);
    EXPECT_LT(maxDiff(crba(a, q, rigid), crba(b, q, rigid)), 1e-12);
  }
}

}  // namespace

TEST(Urdf, CataloguePuma560RoundTrip) {
  const Robot dh = loadRobot("puma560");
  UrdfWarnings warnings;
  const std::string text = exportUrdf(dh, &warnings);
  EXPECT_FALSE(warnings.empty());  // rotor inertias, asymmetric friction, qdd limits
  const Robot back = importUrdfText(text, "puma560.urdf");
  expectSameMechanism(back, dh, 5100);
  for (int i = 0; i < 6; ++i) {  // limits and the actuator data URDF can hold
    EXPECT_NEAR(back.joints[i].limits.q_min, dh.joints[i].limits.q_min, 1e-15);
    EXPECT_NEAR(back.joints[i].limits.q_max, dh.joints[i].limits.q_max, 1e-15);
    EXPECT_EQ(back.joints[i].limits.qd_max, dh.joints[i].limits.qd_max);
    EXPECT_EQ(back.actuators[i].G, dh.actuators[i].G);
    EXPECT_NEAR(back.actuators[i].B, dh.actuators[i].B, 1e-15);
    const Actuator& a = dh.actuators[i];
    EXPECT_NEAR(back.actuators[i].Tc_pos, 0.5 * (a.Tc_pos - a.Tc_neg), 1e-15);
    EXPECT_EQ(back.actuators[i].Jm, 0.0);  // no URDF element: dropped (and warned)
  }
}

TEST(Urdf, RoundTripOfPrismaticAndXJointsWithBaseAndTool) {
  Robot r = loadRobot("ibm_rs7565");  // a, d and α joints
  r.base = Frame(rotZ(0.3) * rotX(-0.2), Vec3(0.1, 0.2, 0.3));
  r.tool = Frame(rotY(0.5), Vec3(0, 0.01, 0.12));
  for (std::size_t i = 0; i < r.links.size(); ++i) {
    r.links[i].mass = 1.0 + static_cast<double>(i);
    r.links[i].com = Vec3(0.01 * static_cast<double>(i), -0.02, 0.03);
    r.links[i].inertia = Vec3(0.02, 0.03, 0.04).asDiagonal();
  }
  const Robot back = importUrdfText(exportUrdf(r), "ibm.urdf");
  expectSameMechanism(back, r, 5200);
}

TEST(Urdf, HandWrittenPumaMatchesItsDHTwin) {
  UrdfWarnings warnings;
  const Robot urdf = importUrdf(kHandUrdf, {}, &warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(urdf.name, "puma560_urdf");
  const Robot dh = loadRobot("puma560");
  expectSameMechanism(urdf, dh, 5300);
  EXPECT_NEAR(urdf.joints[1].limits.q_min, dh.joints[1].limits.q_min, 1e-15);
  EXPECT_EQ(urdf.joints[0].limits.qd_max, 2.0);
  EXPECT_EQ(urdf.joints[0].limits.tau_max, JointLimits::inf);  // effort 0: unbounded
  EXPECT_EQ(urdf.actuators[0].G, -62.6111);                    // from the transmission
  EXPECT_NEAR(urdf.actuators[0].B, 1.48e-3, 1e-15);             // damping / G²
  EXPECT_NEAR(urdf.actuators[0].Tc_pos, 25.98360650 / 62.6111, 1e-15);
}

TEST(Urdf, LoadRobotReadsUrdfFiles) {
  // a *.urdf path wherever a robot name or file is taken (command line ROBOT, problem files)
  const Robot r = loadRobot(kHandUrdf);
  EXPECT_EQ(r.name, "puma560_urdf");
  expectSameMechanism(r, loadRobot("puma560"), 5350);
  EXPECT_THROW(loadRobot("no_such_arm.urdf"), Error);
}

TEST(Urdf, ChainEndsAndFixedJointsMerge) {
  // base_link: an inner link; tip_link before the fixed flange: the same mechanism, no tool offset
  const Robot full = importUrdf(kHandUrdf);
  const Robot inner = importUrdf(kHandUrdf, {"base_link", "flange_body"});
  expectSameMechanism(inner, full, 5400);
  const Robot sub = importUrdf(kHandUrdf, {"upper_arm", ""});
  EXPECT_EQ(sub.dof(), 4);
  // a massive fixed child is merged into its parent link: the total mass is kept
  std::string text = exportUrdf(loadRobot("puma560"));
  text.replace(text.find("<link name=\"tool\"/>"), 19,
               "<link name=\"tool\"><inertial><origin xyz=\"0 0 0.1\" rpy=\"0 0 0\"/><mass value=\"2\"/>"
               "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>");
  const Robot loaded = importUrdfText(text, "loaded.urdf");
  EXPECT_NEAR(loaded.links[5].mass, 2.09, 1e-14);
  // gravity torque of a 2 kg point-ish load 0.1 m beyond the flange, checked against statics
  Robot manual = loadRobot("puma560");
  LinkInertia& L6 = manual.links[5];
  const Vec3 c = (0.09 * L6.com + 2.0 * Vec3(0, 0, 0.1)) / 2.09;
  Mat3 I = L6.inertia + 0.09 * ((L6.com - c).squaredNorm() * Mat3::Identity() - (L6.com - c) * (L6.com - c).transpose());
  I += Mat3::Identity() * 0.01 + 2.0 * ((Vec3(0, 0, 0.1) - c).squaredNorm() * Mat3::Identity() -
                                        (Vec3(0, 0, 0.1) - c) * (Vec3(0, 0, 0.1) - c).transpose());
  L6 = {2.09, c, I};
  expectSameMechanism(loaded, manual, 5500);
}

TEST(Urdf, BadChainsAreBadInput) {
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([] { importUrdf(kHandUrdf, {"base_link", "nowhere"}); }).find("tip_link 'nowhere' is not a link"), std::string::npos);
  EXPECT_NE(message([] { importUrdf(kHandUrdf, {"forearm", "shoulder"}); }).find("is not below base_link 'forearm'"), std::string::npos);
  EXPECT_NE(message([] { importUrdfText("<robot name='x'><link name='a'/><link name='b'/><link name='c'/>"
                                        "<joint name='j' type='fixed'><parent link='a'/><child link='b'/></joint>"
                                        "<joint name='k' type='fixed'><parent link='a'/><child link='c'/></joint></robot>", "t.urdf"); })
                .find("has 2 leaves (b, c)"), std::string::npos);
  EXPECT_NE(message([] { importUrdfText("<robot name='x'><link name='a'/><link name='b'/>"
                                        "<joint name='j' type='floating'><parent link='a'/><child link='b'/></joint></robot>", "t.urdf"); })
                .find("joint 'j' is floating"), std::string::npos);
  EXPECT_NE(message([] { importUrdfText("not xml", "t.urdf"); }).find("t.urdf: not a valid URDF document (Error document empty."), std::string::npos);
}

TEST(Urdf, RobotFileTextRoundTrips) {
  for (const Robot& r : {importUrdf(kHandUrdf), loadRobot("puma560"), loadRobot("stanford")}) {
    const Robot back = parseRobot(robotFileText(r), "written.yaml");
    expectSameMechanism(back, r, 5600);
    const DynamicsOptions all{true, Armature::full, true};
    VecX q = VecX::Constant(r.dof(), 0.3), qd = VecX::Constant(r.dof(), -0.7), qdd = VecX::Constant(r.dof(), 0.2);
    EXPECT_LT(maxDiff(rnea(back, q, qd, qdd, all), rnea(r, q, qd, qdd, all)), 1e-14);
    EXPECT_EQ(back.ik_family, r.ik_family);
  }
}

}  // namespace trajkit

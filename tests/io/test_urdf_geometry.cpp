// URDF collision geometry: the catalogue puma_book_cell exported and read back has the same
// shapes (capsules through their cylinder + end-sphere form) and the same collision and
// clearance answers in the reference scenes; a URDF written by hand imports with the poses
// worked out below; bad geometry is BadInput at its line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "trajkit/collision/reference_scenes.hpp"
#include "trajkit/collision/world.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/io/geometry_file.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/io/urdf.hpp"
#include "trajkit/model/joint_form.hpp"

namespace trajkit {
namespace {

namespace fs = std::filesystem;

double poseDiff(const Frame& a, const Frame& b) {
  return std::max((a.R - b.R).cwiseAbs().maxCoeff(), (a.p - b.p).cwiseAbs().maxCoeff());
}

void expectSameShape(const ShapeSpec& a, const ShapeSpec& b, const Frame& frameChange = {}) {
  SCOPED_TRACE(a.name);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.length, b.length);
  EXPECT_EQ(a.size, b.size);
  EXPECT_LT(poseDiff(a.pose, frameChange * b.pose), 1e-12);
}

/// Same shapes link by link, link 0 seen from `base0` (the imported K_0 is the URDF root).
void expectSameGeometry(const RobotGeometry& a, const RobotGeometry& b, const Frame& base0) {
  ASSERT_EQ(a.links.size(), b.links.size());
  for (std::size_t i = 0; i < a.links.size(); ++i) {
    ASSERT_EQ(a.links[i].size(), b.links[i].size()) << "link " << i;
    for (std::size_t k = 0; k < a.links[i].size(); ++k) expectSameShape(a.links[i][k], b.links[i][k], i == 0 ? base0 : Frame());
  }
}

std::string errorOf(const std::string& xml, int* line = nullptr) {
  try {
    importUrdfText(xml, "t.urdf");
  } catch (const Error& e) {
    EXPECT_EQ(e.exitCode(), 2);
    if (line) *line = e.where().line;
    return e.what();
  }
  return "no error";
}

const std::string kArm =  // two moving links would do; one, with fixed joints on both sides, checks the frames
    "<robot name='probe'>\n"
    "  <link name='base_link'>\n"
    "    <collision name='plate'><origin xyz='0 0 -0.05'/><geometry><box size='0.4 0.3 0.1'/></geometry></collision>\n"
    "  </link>\n"
    "  <link name='mount'>\n"
    "    <collision name='bolt'><origin xyz='0.1 0 0'/><geometry><sphere radius='0.02'/></geometry></collision>\n"
    "  </link>\n"
    "  <joint name='mount_joint' type='fixed'><parent link='base_link'/><child link='mount'/>\n"
    "    <origin xyz='0 0 0.1' rpy='0 0 1.5707963267948966'/></joint>\n"
    "  <link name='arm'>\n"
    "    <collision><origin xyz='0.25 0 0' rpy='0 1.5707963267948966 0'/><geometry><cylinder radius='0.05' length='0.5'/></geometry></collision>\n"
    "  </link>\n"
    "  <joint name='j1' type='revolute'><parent link='mount'/><child link='arm'/><origin xyz='0 0 0.2'/>\n"
    "    <axis xyz='0 0 1'/><limit lower='-2' upper='2' effort='10' velocity='1'/></joint>\n"
    "  <link name='hand'>\n"
    "    <collision name='ball'><origin xyz='0 0 0.03'/><geometry><sphere radius='0.04'/></geometry></collision>\n"
    "  </link>\n"
    "  <joint name='hand_joint' type='fixed'><parent link='arm'/><child link='hand'/>\n"
    "    <origin xyz='0.5 0 0' rpy='1.5707963267948966 0 0'/></joint>\n"
    "</robot>\n";

}  // namespace

TEST(UrdfGeometry, PumaBookCellRoundTrip) {
  const Robot original = loadRobot("puma_book_cell");
  UrdfWarnings warnings;
  const std::string text = exportUrdf(original, &warnings);
  int capsuleWarnings = 0;
  for (const std::string& w : warnings) capsuleWarnings += w.find("URDF has no capsule") != std::string::npos;
  EXPECT_EQ(capsuleWarnings, 2);  // upper_arm, forearm
  EXPECT_NE(text.find("<visual name=\"gripper\">"), std::string::npos);
  const Robot back = importUrdfText(text, "puma_book_cell.urdf");

  // Links 1..6: the general-joint frames L_i of toGeneralJoints; link 0: the URDF root = K_B.
  expectSameGeometry(back.geometry, toGeneralJoints(original).geometry, original.base);
  // ... and through the robot file that `robots --import` writes
  expectSameGeometry(parseRobot(robotFileText(back), "written.yaml").geometry, back.geometry, Frame());

  for (const char* sceneName : {"shelf", "pillars"}) {
    SCOPED_TRACE(sceneName);
    const collision::Scene scene = collision::referenceProblem(sceneName).scene;
    const collision::AcmOptions acmOptions;
    const collision::AllowedCollisionMatrix acmA = collision::buildAcm(original, acmOptions),
                                            acmB = collision::buildAcm(back, acmOptions);
    ASSERT_EQ(acmA.enabled, acmB.enabled);
    const collision::CollisionWorld a(original, scene, acmA), b(back, scene, acmB);
    ASSERT_EQ(a.pairs().size(), b.pairs().size());
    std::uint64_t state = 15;
    int colliding = 0, penetrating = 0;
    for (int k = 0; k < 200; ++k) {
      VecX q(6);
      for (int i = 0; i < 6; ++i) {
        const JointLimits& l = original.joints[i].limits;
        q[i] = l.q_min + (l.q_max - l.q_min) * collision::portableUniform(state);
      }
      const bool hit = a.inCollision(q);
      colliding += hit;
      EXPECT_EQ(hit, b.inCollision(q));
      EXPECT_EQ(a.collidingPairs(q), b.collidingPairs(q));
      const collision::Clearance ca = a.clearance(q), cb = b.clearance(q);
      EXPECT_EQ(ca.pair, cb.pair);
      // Separated shapes: the same distance; a penetration depth comes from FCL's EPA, which
      // depends on the frames the shapes are given in: equal within the pair's accuracy (§S2.8).
      const double tol = ca.d > 0 ? 1e-9 : a.pairs()[ca.pair].margin;
      EXPECT_NEAR(ca.d, cb.d, tol) << a.pairName(ca.pair);
      EXPECT_NEAR(ca.certified, cb.certified, tol);
      penetrating += ca.d <= 0;
    }
    EXPECT_GT(colliding, 10);  // both answers occur
    EXPECT_LT(colliding, 190);
    EXPECT_GT(penetrating, 0);
    // the per-joint displacement bound of the general-joint form is still a bound (§S2.2)
    EXPECT_GE(b.displacementBound().minCoeff(), 0.17);
  }
}

TEST(UrdfGeometry, HandWrittenShapesImportWithTheirPoses) {
  const Robot r = importUrdfText(kArm, "arm.urdf");
  ASSERT_EQ(r.dof(), 1);
  ASSERT_EQ(r.geometry.links.size(), 2u);
  ASSERT_EQ(r.geometry.links[0].size(), 2u);
  ASSERT_EQ(r.geometry.links[1].size(), 2u);
  const ShapeSpec &plate = r.geometry.links[0][0], &bolt = r.geometry.links[0][1];
  const ShapeSpec &arm = r.geometry.links[1][0], &ball = r.geometry.links[1][1];
  EXPECT_EQ(plate.type, ShapeType::Box);
  EXPECT_EQ(plate.size, Vec3(0.4, 0.3, 0.1));
  EXPECT_LT(poseDiff(plate.pose, Frame::Trans(Vec3(0, 0, -0.05))), 1e-15);
  // the mount is Trans(0, 0, 0.1)·Rot(z, 90°) in base_link: (0.1, 0, 0) lands at (0, 0.1, 0.1)
  EXPECT_EQ(bolt.type, ShapeType::Sphere);
  EXPECT_EQ(bolt.radius, 0.02);
  EXPECT_LT((bolt.pose.p - Vec3(0, 0.1, 0.1)).norm(), 1e-15);
  // unnamed: the link's name; a URDF cylinder is trajkit's (local z, centred): Rot(y, 90°) lays it along x
  EXPECT_EQ(arm.name, "arm");
  EXPECT_EQ(arm.type, ShapeType::Cylinder);
  EXPECT_EQ(arm.radius, 0.05);
  EXPECT_EQ(arm.length, 0.5);
  EXPECT_LT(poseDiff(arm.pose, Frame(rotY(M_PI / 2), Vec3(0.25, 0, 0))), 1e-15);
  // the hand (a fixed child of the moving link) joins link 1: Trans(0.5, 0, 0)·Rot(x, 90°)·Trans(0, 0, 0.03)
  EXPECT_EQ(ball.name, "ball");
  EXPECT_LT(poseDiff(ball.pose, Frame(rotX(M_PI / 2), Vec3(0.5, -0.03, 0))), 1e-15);

  // World poses at q = 0.3: K_1 = Trans(0, 0, 0.1)·Rot(z, 90°)·Trans(0, 0, 0.2)·Rot(z, 0.3)
  const collision::CollisionWorld w(r, {}, collision::AllowedCollisionMatrix::allPairs(r));
  const std::vector<Frame> poses = w.shapePoses(VecX::Constant(1, 0.3));
  const Frame K1(rotZ(M_PI / 2 + 0.3), Vec3(0, 0, 0.3));
  EXPECT_LT(poseDiff(poses[2], K1 * Frame(rotY(M_PI / 2), Vec3(0.25, 0, 0))), 1e-14);
  EXPECT_LT((poses[3].p - (K1.R * Vec3(0.5, -0.03, 0) + K1.p)).norm(), 1e-14);
  EXPECT_LT((poses[1].p - Vec3(0, 0.1, 0.1)).norm(), 1e-15);

  // export → import keeps them (link 0 now seen from the exported base link = K_B = K_0)
  expectSameGeometry(importUrdfText(exportUrdf(r), "again.urdf").geometry, r.geometry, Frame());
}

TEST(UrdfGeometry, MeshesRelativeToTheUrdfWithScale) {
  const fs::path dir = fs::temp_directory_path() / ("trajkit_urdf_mesh_" + std::to_string(::getpid()));
  fs::create_directories(dir / "meshes");
  const fs::path cube = fs::path(TRAJKIT_SOURCE_DIR) / "tests/collision/data/cube.obj";
  fs::copy_file(cube, dir / "meshes/cube.obj", fs::copy_options::overwrite_existing);
  const fs::path urdf = dir / "m.urdf";
  std::ofstream(urdf) << "<robot name='m'><link name='a'/><link name='b'><collision name='shell'>"
                         "<origin xyz='0 0 0.1'/><geometry><mesh filename='meshes/cube.obj' scale='2 3 4'/></geometry>"
                         "</collision></link><joint name='j' type='continuous'><parent link='a'/><child link='b'/>"
                         "<axis xyz='0 0 1'/></joint></robot>";
  const Robot r = importUrdf(urdf.string());
  ASSERT_EQ(r.geometry.links.at(1).size(), 1u);
  const ShapeSpec& s = r.geometry.links[1][0];
  EXPECT_EQ(s.type, ShapeType::Mesh);
  ASSERT_NE(io::meshSource(s.mesh), nullptr);
  EXPECT_EQ(io::meshSource(s.mesh)->file, (dir / "meshes/cube.obj").string());
  EXPECT_EQ(io::meshSource(s.mesh)->scale, Vec3(2, 3, 4));
  const auto plain = io::loadMesh(cube, Vec3::Ones());
  ASSERT_EQ(s.mesh->vertices.size(), plain->vertices.size());
  for (std::size_t k = 0; k < plain->vertices.size(); ++k)
    EXPECT_EQ(s.mesh->vertices[k], plain->vertices[k].cwiseProduct(Vec3(2, 3, 4)));
  // exported as file://<absolute path> with the scale, read back the same; and through a robot file
  const Robot back = importUrdfText(exportUrdf(r), (dir / "elsewhere/x.urdf").string());
  EXPECT_EQ(io::meshSource(back.geometry.links[1][0].mesh)->file, io::meshSource(s.mesh)->file);
  EXPECT_EQ(back.geometry.links[1][0].mesh->vertices, s.mesh->vertices);
  EXPECT_EQ(parseRobot(robotFileText(r), (dir / "r.yaml").string()).geometry.links[1][0].mesh->vertices, s.mesh->vertices);

  // package:// through ROS_PACKAGE_PATH, refused when it cannot be resolved
  const std::string pkg = "<robot name='m'><link name='a'/><link name='b'><collision><geometry>"
                          "<mesh filename='package://" + dir.filename().string() + "/meshes/cube.obj'/></geometry>"
                          "</collision></link><joint name='j' type='continuous'><parent link='a'/><child link='b'/></joint></robot>";
  ::unsetenv("ROS_PACKAGE_PATH");
  EXPECT_NE(errorOf(pkg).find("is not found in ROS_PACKAGE_PATH (not set)"), std::string::npos);
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + dir.parent_path().string()).c_str(), 1);
  EXPECT_EQ(importUrdfText(pkg, "t.urdf").geometry.links[1][0].mesh->vertices, plain->vertices);
  ::unsetenv("ROS_PACKAGE_PATH");
  fs::remove_all(dir);
}

TEST(UrdfGeometry, BadGeometryIsBadInputAtItsLine) {
  auto doc = [](const std::string& collision) {
    return "<robot name='x'>\n<link name='a'/>\n<link name='b'>\n" + collision +
           "\n</link>\n<joint name='j' type='continuous'><parent link='a'/><child link='b'/></joint>\n</robot>\n";
  };
  int line = 0;
  std::string m = errorOf(doc("<collision><geometry><box size='0.1 -0.2 0.3'/></geometry></collision>"), &line);
  EXPECT_EQ(line, 4);
  EXPECT_NE(m.find("t.urdf:4:"), std::string::npos) << m;
  EXPECT_NE(m.find("<box size=\"0.1 -0.2 0.3\">: expected three positive side lengths"), std::string::npos) << m;
  m = errorOf(doc("<collision>\n<geometry><cone radius='1'/></geometry></collision>"), &line);
  EXPECT_EQ(line, 5);
  EXPECT_NE(m.find("link 'b': unknown collision shape <cone>; expected box, cylinder, sphere or mesh"), std::string::npos) << m;
  EXPECT_NE(errorOf(doc("<collision><geometry><cylinder radius='0.1'/></geometry></collision>")).find("missing attribute 'length'"),
            std::string::npos);
  EXPECT_NE(errorOf(doc("<collision><geometry><sphere radius='zero'/></geometry></collision>")).find("expected a positive radius"),
            std::string::npos);
  EXPECT_NE(errorOf(doc("<collision><origin xyz='1 2'/><geometry><sphere radius='1'/></geometry></collision>")).find("expected three numbers"),
            std::string::npos);
  EXPECT_NE(errorOf(doc("<collision><geometry/></collision>")).find("<geometry> without a shape"), std::string::npos);
  m = errorOf(doc("<collision><geometry><mesh filename='no/such.stl'/></geometry></collision>"), &line);
  EXPECT_EQ(line, 4);
  EXPECT_NE(m.find("mesh file 'no/such.stl' does not exist"), std::string::npos) << m;
}

}  // namespace trajkit

// FrameGraph: the transformation graph of book §1.9 (spec/10 §3.2, (1.119); §15.2 item 8).
#include "test_util.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/core/frame_graph.hpp"

namespace trajkit {
namespace {

/// A 3-joint chain T_{0,m}(q) standing in for forward kinematics.
Frame chain(const VecX& q) {
  return Frame::RotZ(q(0)) * Frame::TransZ(0.4) * Frame::RotY(q(1)) * Frame::TransX(0.3) *
         Frame::RotX(q(2)) * Frame::Trans(Vec3(0.1, 0.2, 0.0));
}

TEST(FrameGraph, BookGraphRelation119) {  // T_{0,m} = T_{B,0}⁻¹ T_{B,E} T_{m,E}⁻¹
  std::mt19937 rng(41);
  for (int i = 0; i < 200; ++i) {
    const Frame TB0 = test::randomFrame(rng), TmE = test::randomFrame(rng);
    const Frame T0m = test::randomFrame(rng);
    const Frame TBE = TB0 * T0m * TmE;  // (1.114)
    FrameGraph g;
    g.addTransform("B", "0", TB0);
    g.addTransform("B", "E", TBE);
    g.addTransform("m", "E", TmE);
    EXPECT_EQ(g.path("0", "m"), (std::vector<std::string>{"0", "B", "E", "m"}));
    const Frame expected = TB0.inverse() * TBE * TmE.inverse();  // (1.119)
    EXPECT_MAT_NEAR(g.transform("0", "m").matrix(), expected.matrix(), 1e-15);
    EXPECT_MAT_NEAR(g.transform("0", "m").matrix(), T0m.matrix(), 1e-13);
    // reverse direction is the inverse   (1.118)
    EXPECT_MAT_NEAR(g.transform("m", "0").matrix(), expected.inverse().matrix(), 1e-13);
    EXPECT_MAT_NEAR(g.transform("E", "E").matrix(), Mat4::Identity(), 0.0);
    EXPECT_MAT_NEAR(g.transform("B", "E").matrix(), TBE.matrix(), 0.0);
    EXPECT_MAT_NEAR(g.transform("E", "B").matrix(), TBE.inverse().matrix(), 0.0);
  }
}

TEST(FrameGraph, QDependentEdgesAndCycles) {
  std::mt19937 rng(42);
  const Frame TB0 = test::randomFrame(rng), TmE = test::randomFrame(rng);
  const Frame TBobj = test::randomFrame(rng), Tcam = test::randomFrame(rng);
  FrameGraph g;
  g.addTransform("base", "robot", TB0);
  g.addTransform("robot", "flange", FrameGraph::TransformFunction(chain));
  g.addTransform("flange", "tcp", TmE);
  g.addTransform("base", "object", TBobj);
  g.addTransform("camera", "object", Tcam);  // camera sees the object
  for (int i = 0; i < 100; ++i) {
    VecX q(3);
    q << test::randomAngle(rng), test::randomAngle(rng), test::randomAngle(rng);
    const Frame TBE = TB0 * chain(q) * TmE;  // (1.114)
    EXPECT_MAT_NEAR(g.transform("base", "tcp", q).matrix(), TBE.matrix(), 1e-14);
    // the TCP as seen from the camera: camera → object → base → tcp
    const Frame expected = Tcam * TBobj.inverse() * TBE;
    EXPECT_MAT_NEAR(g.transform("camera", "tcp", q).matrix(), expected.matrix(), 1e-13);
    EXPECT_MAT_NEAR((g.transform("tcp", "camera", q) * g.transform("camera", "tcp", q)).matrix(),
                    Mat4::Identity(), 1e-13);
  }
  // moving the object: setTransform replaces the edge
  const Frame moved = test::randomFrame(rng);
  g.setTransform("base", "object", moved);
  EXPECT_MAT_NEAR(g.transform("object", "base").matrix(), moved.inverse().matrix(), 0.0);
  // a consistent cycle gives the same answer on either path
  FrameGraph c;
  VecX q(3);
  q << 0.1, -0.7, 1.2;
  c.addTransform("B", "0", TB0);
  c.addTransform("0", "m", chain(q));
  c.addTransform("m", "E", TmE);
  c.addTransform("B", "E", TB0 * chain(q) * TmE);
  EXPECT_MAT_NEAR(c.transform("0", "E").matrix(), (chain(q) * TmE).matrix(), 1e-14);
  EXPECT_MAT_NEAR(c.transform("m", "B").matrix(), (TB0 * chain(q)).inverse().matrix(), 1e-14);
}

TEST(FrameGraph, ClearErrors) {
  FrameGraph g;
  g.addTransform("a", "b", Frame::TransX(1.0));
  g.addFrame("lonely");
  EXPECT_TRUE(g.hasFrame("lonely"));
  EXPECT_EQ(g.frames().size(), 3u);
  try {
    g.transform("a", "nowhere");
    FAIL() << "no error for an unknown frame";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("unknown frame 'nowhere'"), std::string::npos) << e.what();
  }
  try {
    g.transform("a", "lonely");
    FAIL() << "no error for a missing path";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no path from frame 'a' to frame 'lonely'"),
              std::string::npos) << e.what();
  }
  EXPECT_THROW(g.addTransform("b", "a", Frame()), Error);   // pair already connected
  EXPECT_THROW(g.addTransform("a", "a", Frame()), Error);   // self loop
  EXPECT_THROW(g.addFrame("a"), Error);                      // duplicate
  EXPECT_THROW(g.addFrame(""), Error);
  EXPECT_THROW(g.setTransform("b", "a", Frame()), Error);   // edge is a → b
  EXPECT_THROW(g.addTransform("x", "y", FrameGraph::TransformFunction()), Error);
}

}  // namespace
}  // namespace trajkit

// G9 of spec/80 §S10 (user data): every FCL CollisionObject of a CollisionWorld carries its shape
// index as user_data, and the broadphase callbacks give the same answer whichever order FCL
// hands them the two objects — (moving shape, obstacle) or (obstacle, moving shape).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <thread>

#include "collision_fixture.hpp"
#include "trajkit/io/geometry_file.hpp"
#include "world_internals.hpp"

namespace trajkit::test {
namespace {

using namespace collision;

struct SuiteWorld {
  std::string name;
  std::unique_ptr<CollisionWorld> world;
  std::vector<VecX> configurations;  ///< where the callbacks are compared
};

std::unique_ptr<CollisionWorld> pumaWorld(Scene scene, double robotPadding = 0) {
  WorldOptions o;
  o.robotPadding = robotPadding;
  return std::make_unique<CollisionWorld>(pumaCell(), std::move(scene), buildAcm(pumaCell(), AcmOptions{}), o);
}

/// The worlds of the suite: the four §S5.4 scenes (at start, goal and 6 uniform samples), the
/// shelf padded (robot 0.02 m, obstacles 0.01 m), the robot alone (self-collision only) and a
/// scene of every obstacle type (sphere, capsule, cylinder, box in the tree; halfspace, mesh
/// checked pairwise).
std::vector<SuiteWorld> suiteWorlds() {
  std::vector<SuiteWorld> out;
  std::uint64_t state = 909;
  auto samples = [&](std::vector<VecX> qs) {
    for (int k = 0; k < 6; ++k) qs.push_back(uniformPumaConfiguration(state));
    return qs;
  };
  for (const std::string scene : {"shelf", "pillars", "narrow", "bottle"}) {
    const ReferenceProblem p = referenceProblem(scene);
    out.push_back({scene, referenceWorld(scene), samples({p.start, p.goal})});
  }
  Scene padded = referenceProblem("shelf").scene;
  for (Obstacle& o : padded.obstacles) o.shape.padding = 0.01;
  out.push_back({"shelf padded", pumaWorld(padded, 0.02), samples({readyPose()})});
  out.push_back({"robot alone (self-collision)", pumaWorld(Scene{}), {readyPose()}});
  const auto cube = io::loadMesh(std::string(TRAJKIT_SOURCE_DIR) + "/tests/collision/data/cube.obj", Vec3::Constant(0.2));
  const Scene mixed{{{"ball", ShapeSpec::sphere(0.1, Frame::Trans(Vec3(0.5, 0.3, 0.9)))},
                     {"bar", ShapeSpec::capsule(0.05, Vec3(0.4, -0.4, 0.5), Vec3(0.4, 0.4, 0.5))},
                     {"post", ShapeSpec::cylinder(0.05, 1.0, Frame::Trans(Vec3(-0.5, 0.4, 0.5)))},
                     {"crate", ShapeSpec::boxMinMax(Vec3(0.3, -0.6, 0.0), Vec3(0.6, -0.3, 0.3))},
                     {"ground", ShapeSpec::halfspace(Vec3(0, 0, 1), -0.01)},
                     {"mesh_cube", ShapeSpec::meshShape(cube, Frame::Trans(Vec3(-0.4, -0.4, 0.8)))}}};
  out.push_back({"every obstacle type", pumaWorld(mixed), samples({readyPose()})});
  return out;
}

/// Every object of the trees and of the calling thread's moving shapes points at its own index.
void expectTagged(const SuiteWorld& s, const char* thread) {
  const CollisionWorld& w = *s.world;
  const std::vector<FclObjectTag> objects = WorldInternals::fclObjects(w);
  const std::vector<int> tree = WorldInternals::treeObstacles(w);
  std::map<std::string, std::multiset<int>> shapes;
  for (const FclObjectTag& o : objects) {
    ASSERT_NE(o.userData, nullptr) << s.name << " (" << thread << "): " << o.set << " object of shape " << o.shape;
    EXPECT_GE(o.shape, 0) << s.name << ": a " << o.set << " object the world did not build";
    EXPECT_EQ(*o.userData, o.shape) << s.name << " (" << thread << "): " << o.set << " object of " << w.shapeName(o.shape);
    shapes[o.set].insert(o.shape);
  }
  std::multiset<int> moving;
  for (int k = 0; k < w.robotShapeCount(); ++k) moving.insert(k);
  EXPECT_EQ(shapes["moving"], moving) << s.name;
  EXPECT_EQ(shapes["moving padded"], moving) << s.name;
  const std::multiset<int> obstacles(tree.begin(), tree.end());
  EXPECT_EQ(shapes["obstacle tree"], obstacles) << s.name;
  EXPECT_EQ(shapes["padded obstacle tree"], obstacles) << s.name;
}

TEST(UserData, EveryFclObjectCarriesItsShapeIndexG9) {
  int treeObjects = 0;
  for (const SuiteWorld& s : suiteWorlds()) {
    expectTagged(s, "main thread");
    // The moving shapes' objects are per thread (OMPL may check from a second one, §S2.7).
    std::thread other([&] { expectTagged(s, "second thread"); });
    other.join();
    treeObjects += static_cast<int>(WorldInternals::treeObstacles(*s.world).size());
  }
  // 9 + 8 + 5 + 11 obstacles in the §S5.4 scenes, 9 in the padded shelf, none with the robot
  // alone, 4 of the mixed scene (its halfspace and mesh are checked pairwise).
  EXPECT_EQ(treeObjects, 9 + 8 + 5 + 11 + 9 + 0 + 4);
}

/// pairs() index of (a, b), −1 if not checked.
int pairIndex(const CollisionWorld& w, int a, int b) {
  for (std::size_t k = 0; k < w.pairs().size(); ++k)
    if (w.pairs()[k].a == a && w.pairs()[k].b == b) return static_cast<int>(k);
  return -1;
}

TEST(UserData, CallbacksGiveTheSameAnswerInEitherArgumentOrderG9) {
  int calls = 0, hits = 0, penetrating = 0;
  for (const SuiteWorld& s : suiteWorlds()) {
    const CollisionWorld& w = *s.world;
    for (const VecX& q : s.configurations) {
      const std::vector<int> colliding = w.collidingPairs(q);
      const std::vector<Frame> T = w.shapePoses(q);
      for (int a = 0; a < w.robotShapeCount(); ++a) {
        if (w.shapeLink(a) == 0) continue;  // link 0 against obstacles is settled at load (§S2.5)
        for (int b : WorldInternals::treeObstacles(w)) {
          const std::string pair = s.name + " " + w.shapeName(a) + "|" + w.shapeName(b);
          const int k = pairIndex(w, a, b);
          ASSERT_GE(k, 0) << pair;
          for (const bool padded : {false, true}) {
            const CollisionCallbackOutcome c12 = WorldInternals::collisionCallback(w, a, b, q, padded, false);
            const CollisionCallbackOutcome c21 = WorldInternals::collisionCallback(w, a, b, q, padded, true);
            // ASSERT: a pair taken the wrong way round would index the pair table out of range.
            ASSERT_EQ(c12.shape, a) << pair;
            ASSERT_EQ(c12.obstacle, b) << pair;
            ASSERT_EQ(c21.shape, a) << pair << " (swapped)";
            ASSERT_EQ(c21.obstacle, b) << pair << " (swapped)";
            EXPECT_EQ(c12.hit, c21.hit) << pair;
            EXPECT_EQ(c12.stop, c12.hit) << pair;  // the traversal stops at the first contact
            EXPECT_EQ(c21.stop, c21.hit) << pair;
            if (!padded) {
              const bool listed = std::find(colliding.begin(), colliding.end(), k) != colliding.end();
              EXPECT_EQ(c12.hit, listed) << pair;
              hits += c12.hit;
            }
          }
          const DistanceCallbackOutcome d12 = WorldInternals::distanceCallback(w, a, b, q, false);
          const DistanceCallbackOutcome d21 = WorldInternals::distanceCallback(w, a, b, q, true);
          EXPECT_EQ(d12.shape, a) << pair;
          EXPECT_EQ(d12.obstacle, b) << pair;
          EXPECT_EQ(d21.shape, a) << pair << " (swapped)";
          EXPECT_EQ(d21.obstacle, b) << pair << " (swapped)";
          EXPECT_EQ(d12.clearance.pair, k) << pair;
          EXPECT_EQ(d21.clearance.pair, k) << pair << " (swapped)";
          // Bitwise: the same query, with the witness on the moving shape first in both orders.
          const SignedDistance sd = w.signedDistance(a, b, T);
          for (const DistanceCallbackOutcome* d : {&d12, &d21}) {
            EXPECT_EQ(d->clearance.d, sd.d) << pair;
            EXPECT_EQ(d->clearance.certified, sd.d - w.pairs()[k].margin) << pair;
            EXPECT_EQ(d->clearance.detail.pA, sd.pA) << pair;
            EXPECT_EQ(d->clearance.detail.pB, sd.pB) << pair;
            EXPECT_EQ(d->clearance.detail.normal, sd.normal) << pair;
            EXPECT_EQ(d->clearance.detail.penetrating, sd.penetrating) << pair;
            EXPECT_FALSE(d->stop) << pair;  // a distance traversal visits every candidate
          }
          EXPECT_EQ(d12.pruneDistance, d21.pruneDistance) << pair;
          penetrating += sd.d < 0;
          ++calls;
        }
      }
    }
  }
  EXPECT_GT(calls, 1000);
  EXPECT_GT(hits, 10);  // both answers of the collision callback are exercised
  EXPECT_GT(penetrating, 10);
}

}  // namespace
}  // namespace trajkit::test

// The catalogue's puma560 and planar2r carry the parameters the dynamics fixtures use, so the
// reference numbers and the KDL comparison hold for trajkit::loadRobot models too.
#include "fixtures.hpp"
#include "trajkit/io/robot_file.hpp"

namespace trajkit::test {

TEST(Catalogue, Puma560MatchesTheFixture) {
  const Robot cat = loadRobot("puma560");
  const Robot fix = puma560();
  ASSERT_EQ(cat.dof(), 6);
  EXPECT_TRUE(near(dynamicParameters(cat), dynamicParameters(fix), 1e-12));
  std::mt19937 rng(6000);
  for (int k = 0; k < 5; ++k) {
    const VecX q = randomVector(rng, 6, kPi), qd = randomVector(rng, 6, 2), qdd = randomVector(rng, 6, 3);
    EXPECT_TRUE(near(rnea(cat, q, qd, qdd), rnea(fix, q, qd, qdd), 1e-12));
    EXPECT_TRUE(near(crba(cat, q), crba(fix, q), 1e-12));
  }
}

}  // namespace trajkit::test

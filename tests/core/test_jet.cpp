// The scalar templates run on ceres::Jet (header-only use of ceres/jet.h): the derivatives
// of the round trips angles → matrix → angles and r → R → r are the identity.
#include <ceres/jet.h>

#include "test_util.hpp"
#include "trajkit/core/axis_angle.hxx"
#include "trajkit/core/euler.hxx"

namespace trajkit {
namespace {

using J = ceres::Jet<double, 3>;

Vec3T<J> seeded(const Vec3& a) {
  Vec3T<J> x;
  for (int i = 0; i < 3; ++i) x(i) = J(a(i), i);
  return x;
}
Mat3 jacobian(const Vec3T<J>& y) {
  Mat3 d;
  for (int i = 0; i < 3; ++i) d.row(i) = y(i).v.transpose();
  return d;
}

TEST(Jet, WrapAngleGenericBranch) {
  for (double a : {0.3, 3.0, 4.0, -4.0, 10.0, -kPi, kPi, 3 * kPi}) {
    const J w = wrapAngle(J(a, 0));
    EXPECT_NEAR(w.a, wrapAngle(a), 1e-15) << a;
    EXPECT_EQ(w.v(0), 1.0);
  }
}

TEST(Jet, EulerAndRpyRoundTripDerivativeIsIdentity) {
  std::mt19937 rng(61);
  for (int i = 0; i < 200; ++i) {
    const Vec3 e(test::randomAngle(rng), test::uniform(rng, 0.1, kPi - 0.1), test::randomAngle(rng));
    const Vec3T<J> x = seeded(e);
    const AngleSetSolutionT<J> s = eulerZYZInverse<J>(eulerZYZ(x(0), x(1), x(2)));
    EXPECT_NEAR(s.angles(1).a, e(1), 1e-12);
    EXPECT_MAT_NEAR(jacobian(s.angles), Mat3::Identity(), 1e-11);
    const Vec3 r(test::randomAngle(rng), test::uniform(rng, -1.4, 1.4), test::randomAngle(rng));
    const Vec3T<J> y = seeded(r);
    const AngleSetSolutionT<J> t = rpyInverse<J>(rpy(y(0), y(1), y(2)));
    EXPECT_MAT_NEAR(jacobian(t.angles), Mat3::Identity(), 1e-11);
  }
}

TEST(Jet, RotationVectorRoundTripDerivativeIsIdentity) {
  std::mt19937 rng(62);
  for (int i = 0; i < 200; ++i) {
    // both extraction branches (φ ≤ π/2 and φ > π/2)
    const Vec3 r = test::randomUnit(rng) * test::uniform(rng, 0.05, kPi - 0.05);
    const Vec3T<J> back = rotationVector<J>(rotationFromVector(seeded(r)));
    EXPECT_MAT_NEAR(jacobian(back), Mat3::Identity(), 1e-10);
  }
}

}  // namespace
}  // namespace trajkit

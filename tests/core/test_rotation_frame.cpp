// Elementary rotations, Rodrigues, skew/dyad, angle helpers and homogeneous frames
// (spec/10 §2.2–§2.7, §2.11; properties §15.2 items 1–3 and 7; reference cases §15.3).
#include <Eigen/Geometry>

#include "test_util.hpp"
#include "trajkit/core/angle.hpp"
#include "trajkit/core/frame.hpp"
#include "trajkit/core/rotation.hpp"

namespace trajkit {
namespace {

using test::randomAngle;
using test::randomUnit;

TEST(Angle, WrapToHalfOpenInterval) {
  EXPECT_EQ(wrapAngle(kPi), kPi);
  EXPECT_EQ(wrapAngle(-kPi), kPi);  // −π is outside (−π, π]
  EXPECT_EQ(wrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapAngle(3 * kPi), kPi);
  EXPECT_DOUBLE_EQ(wrapAngle(-3 * kPi), kPi);
  EXPECT_NEAR(wrapAngle(kTwoPi + 0.25), 0.25, 1e-15);
  EXPECT_NEAR(wrapAngle(-kTwoPi - 0.25), -0.25, 1e-15);
  EXPECT_NEAR(wrapAngle(7.0), 7.0 - kTwoPi, 1e-15);
  std::mt19937 rng(1);
  for (int i = 0; i < 2000; ++i) {
    const double a = test::uniform(rng, -50, 50);
    const double w = wrapAngle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-13);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-13);
  }
}

TEST(Angle, EqualityModTwoPiAndDegrees) {
  EXPECT_TRUE(anglesEqual(kPi, -kPi));
  EXPECT_TRUE(anglesEqual(0.1, 0.1 + 4 * kPi, 1e-12));
  EXPECT_FALSE(anglesEqual(0.1, 0.1 + 1e-9, 1e-12));
  EXPECT_NEAR(angleDiff(kPi - 0.1, -kPi + 0.1), -0.2, 1e-15);
  EXPECT_DOUBLE_EQ(deg2rad(180.0), kPi);
  EXPECT_DOUBLE_EQ(rad2deg(kPi / 2), 90.0);
  EXPECT_DOUBLE_EQ(rad2deg(deg2rad(37.5)), 37.5);
}

TEST(Rotation, ReferenceRotZHalfPi) {  // §15.3
  Mat3 expected;
  expected << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_MAT_NEAR(rotZ(kPi / 2), expected, 1e-16);
}

TEST(Rotation, ReferenceRodriguesDiagonalAxis) {  // §15.3: t = (1,1,1)/√3, φ = 2π/3
  Mat3 expected;
  expected << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  EXPECT_MAT_NEAR(rotAxis(Vec3(1, 1, 1).normalized(), 2 * kPi / 3), expected, 1e-15);
}

TEST(Rotation, ElementaryMatricesAsPrinted) {  // (1.29), (1.32), (1.34) with φ = 0.3
  const double c = std::cos(0.3), s = std::sin(0.3);
  Mat3 z, y, x;
  z << c, -s, 0, s, c, 0, 0, 0, 1;
  y << c, 0, s, 0, 1, 0, -s, 0, c;
  x << 1, 0, 0, 0, c, -s, 0, s, c;
  EXPECT_MAT_NEAR(rotZ(0.3), z, 0.0);
  EXPECT_MAT_NEAR(rotY(0.3), y, 0.0);
  EXPECT_MAT_NEAR(rotX(0.3), x, 0.0);
}

TEST(Rotation, OrthonormalWithUnitDeterminant) {  // §15.2 item 1
  std::mt19937 rng(2);
  for (int i = 0; i < 1000; ++i) {
    const double a = randomAngle(rng);
    for (const Mat3& R : {rotX(a), rotY(a), rotZ(a), rotAxis(randomUnit(rng), a)}) {
      EXPECT_MAT_NEAR(R.transpose() * R, Mat3::Identity(), 1e-14);
      EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
      EXPECT_TRUE(isRotationMatrix(R));
    }
  }
  EXPECT_FALSE(isRotationMatrix(-Mat3::Identity()));           // det = −1
  EXPECT_FALSE(isRotationMatrix(Mat3::Identity() * 1.001));    // not orthonormal
}

TEST(Rotation, SkewAndDyad) {  // §15.2 item 2, and [a×][b×] − [b×][a×] = [(a×b)×]
  std::mt19937 rng(3);
  for (int i = 0; i < 200; ++i) {
    const Vec3 a = Vec3::Random(), b = Vec3::Random(), x = Vec3::Random();
    EXPECT_MAT_NEAR(skew(a) * b, a.cross(b), 1e-15);
    EXPECT_MAT_NEAR(dyad(a, b) * x, a * b.dot(x), 1e-15);
    EXPECT_MAT_NEAR(skew(a).transpose(), -skew(a), 0.0);
    EXPECT_MAT_NEAR(vex(skew(a)), a, 0.0);
    EXPECT_MAT_NEAR(skew(a) * skew(b) - skew(b) * skew(a), skew(Vec3(a.cross(b))), 1e-14);
  }
}

TEST(Rotation, RodriguesProperties) {  // §15.2 item 3, (1.42), (1.44), (1.49)–(1.52)
  std::mt19937 rng(4);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 t = randomUnit(rng), x = Vec3::Random();
    const double phi = randomAngle(rng), psi = randomAngle(rng);
    const Mat3 R = rotAxis(t, phi);
    EXPECT_MAT_NEAR(rotateVector(t, phi, x), R * x, 1e-14);
    EXPECT_MAT_NEAR(R * t, t, 1e-15);
    EXPECT_MAT_NEAR(R * rotAxis(t, psi), rotAxis(t, phi + psi), 1e-14);
    EXPECT_MAT_NEAR(rotAxis(t, -phi), R.transpose(), 1e-15);
    EXPECT_MAT_NEAR(R * rotAxis(t, -phi), Mat3::Identity(), 1e-14);
    // the expanded matrix printed in (1.54), with the sign of erratum #2
    const double C = std::cos(phi), S = std::sin(phi), V = 1 - C;
    Mat3 printed;
    printed << C + V * t.x() * t.x(), V * t.x() * t.y() - S * t.z(), V * t.x() * t.z() + S * t.y(),
        V * t.x() * t.y() + S * t.z(), C + V * t.y() * t.y(), V * t.y() * t.z() - S * t.x(),
        V * t.x() * t.z() - S * t.y(), V * t.y() * t.z() + S * t.x(), C + V * t.z() * t.z();
    EXPECT_MAT_NEAR(R, printed, 1e-15);
    // agrees with Eigen's independent implementation
    EXPECT_MAT_NEAR(R, Eigen::AngleAxisd(phi, t).toRotationMatrix(), 1e-14);
    EXPECT_MAT_NEAR(rotAxis(Vec3::UnitX().eval(), phi), rotX(phi), 3e-16);
    EXPECT_MAT_NEAR(rotAxis(Vec3::UnitY().eval(), phi), rotY(phi), 3e-16);
    EXPECT_MAT_NEAR(rotAxis(Vec3::UnitZ().eval(), phi), rotZ(phi), 3e-16);
  }
}

TEST(Frame, ComposeInverseAndPoints) {  // §15.2 item 7: (1.98)–(1.100), (1.107), (1.118)
  std::mt19937 rng(5);
  for (int i = 0; i < 500; ++i) {
    const Frame T1 = test::randomFrame(rng), T2 = test::randomFrame(rng), T3 = test::randomFrame(rng);
    const Vec3 x = Vec3::Random();
    EXPECT_MAT_NEAR((T1 * T2).matrix(), T1.matrix() * T2.matrix(), 1e-14);  // (1.98)
    EXPECT_MAT_NEAR(compose(T1, T2).matrix(), (T1 * T2).matrix(), 0.0);
    EXPECT_MAT_NEAR((T1 * T1.inverse()).matrix(), Mat4::Identity(), 1e-14);  // (1.107)
    EXPECT_MAT_NEAR((T1.inverse() * T1).matrix(), Mat4::Identity(), 1e-14);
    EXPECT_MAT_NEAR(T1.inverse().matrix(), T1.matrix().inverse(), 1e-13);
    // (1.99): [[A,p],[0,1]] = Trans(p) Rot(A); (1.100): Rot(A) Trans(p) = [[A, A p],[0,1]]
    EXPECT_MAT_NEAR((Frame::Trans(T1.p) * Frame::Rot(T1.R)).matrix(), T1.matrix(), 0.0);
    EXPECT_MAT_NEAR((Frame::Rot(T1.R) * Frame::Trans(T1.p)).matrix(),
                    Frame(T1.R, T1.R * T1.p).matrix(), 1e-15);
    // (1.118): (T12 T23 T34)^{-1} = T34^{-1} T23^{-1} T12^{-1}
    EXPECT_MAT_NEAR((T1 * T2 * T3).inverse().matrix(),
                    (T3.inverse() * T2.inverse() * T1.inverse()).matrix(), 1e-13);
    // points and free vectors, (1.95)–(1.96)
    Eigen::Vector4d xh(x.x(), x.y(), x.z(), 1.0);
    EXPECT_MAT_NEAR(T1.transformPoint(x), (T1.matrix() * xh).head<3>().eval(), 1e-14);
    EXPECT_MAT_NEAR(T1 * x, T1.transformPoint(x), 0.0);
    EXPECT_MAT_NEAR(T1.transformVector(x), T1.R * x, 0.0);
    EXPECT_MAT_NEAR(Frame::fromMatrix(T1.matrix()).matrix(), T1.matrix(), 0.0);
  }
  Mat4 bottom = Frame(test::randomRotation(rng), Vec3(1, 2, 3)).inverse().matrix();
  EXPECT_EQ(bottom.row(3), Eigen::RowVector4d(0, 0, 0, 1));
}

TEST(Frame, AxisTranslationsAndRotations) {
  EXPECT_MAT_NEAR(Frame::TransX(2.0).p, Vec3(2, 0, 0), 0.0);
  EXPECT_MAT_NEAR(Frame::TransY(2.0).p, Vec3(0, 2, 0), 0.0);
  EXPECT_MAT_NEAR(Frame::TransZ(2.0).p, Vec3(0, 0, 2), 0.0);
  EXPECT_MAT_NEAR(Frame::RotX(0.4).R, rotX(0.4), 0.0);
  EXPECT_MAT_NEAR(Frame::RotY(0.4).R, rotY(0.4), 0.0);
  EXPECT_MAT_NEAR(Frame::RotZ(0.4).R, rotZ(0.4), 0.0);
  EXPECT_MAT_NEAR(Frame::RotAxis(Vec3(0, 0.6, 0.8), 0.4).R, rotAxis(Vec3(0, 0.6, 0.8), 0.4), 0.0);
  EXPECT_MAT_NEAR(Frame::RotZ(0.4).p, Vec3::Zero(), 0.0);
}

}  // namespace
}  // namespace trajkit

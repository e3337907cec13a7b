// Axis–angle extraction and the rotation vector (spec/10 §2.8; §15.2 item 4; §15.3).
#include "test_util.hpp"
#include "trajkit/core/axis_angle.hpp"
#include "trajkit/core/error.hpp"

namespace trajkit {
namespace {

using test::randomUnit;
using test::uniform;

/// ±t equal: returns the smaller of ‖a − b‖ and ‖a + b‖.
double axisDistance(const Vec3& a, const Vec3& b) { return std::min((a - b).norm(), (a + b).norm()); }

TEST(AxisAngle, ReferenceDiagonalAxis) {  // §15.3
  Mat3 R;
  R << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  for (AxisAngleMethod m : {AxisAngleMethod::Robust, AxisAngleMethod::Book}) {
    const AxisAngle aa = axisAngle(R, {m});
    EXPECT_EQ(aa.status, AxisAngleStatus::Ok);
    EXPECT_NEAR(std::cos(aa.phi), -0.5, 1e-15);
    EXPECT_NEAR(std::sin(aa.phi), std::sqrt(3.0) / 2, 1e-15);
    EXPECT_NEAR(aa.phi, 2 * kPi / 3, 1e-15);
    EXPECT_MAT_NEAR(aa.t, Vec3(1, 1, 1).normalized(), 1e-15);
  }
}

TEST(AxisAngle, RoundTripAndBookAgreement) {  // §15.2 item 4, φ ∈ [0.01, π − 0.01]
  std::mt19937 rng(11);
  for (int i = 0; i < 3000; ++i) {
    const Vec3 t = randomUnit(rng);
    const double phi = uniform(rng, 0.01, kPi - 0.01);
    const Mat3 R = rotAxis(t, phi);
    const AxisAngle robust = axisAngle(R);
    const AxisAngle book = axisAngle(R, {AxisAngleMethod::Book});
    ASSERT_EQ(robust.status, AxisAngleStatus::Ok);
    EXPECT_NEAR(robust.phi, phi, 1e-13);
    EXPECT_MAT_NEAR(robust.t, t, 1e-12);
    EXPECT_NEAR(robust.t.norm(), 1.0, 1e-15);
    EXPECT_MAT_NEAR(rotAxis(robust.t, robust.phi), R, 1e-14);
    // The book's square roots lose accuracy where 1 − C_φ is small: (1.57) amplifies the
    // rounding of l_x − C_φ by 1/(1 − C_φ) ≈ 2e4 at φ = 0.01, and a t component near 0
    // loses half its digits to the square root.
    EXPECT_NEAR(book.phi, robust.phi, 1e-15);
    EXPECT_MAT_NEAR(book.t, robust.t, 1e-6);
    if (phi > 0.5 && t.cwiseAbs().minCoeff() > 0.05) {
      EXPECT_MAT_NEAR(book.t, robust.t, 1e-11);
    }
  }
}

TEST(AxisAngle, ZeroAngleReportsAnyAxis) {
  for (AxisAngleMethod m : {AxisAngleMethod::Robust, AxisAngleMethod::Book}) {
    const AxisAngle aa = axisAngle(Mat3::Identity().eval(), {m});
    EXPECT_EQ(aa.status, AxisAngleStatus::AnyAxis);
    EXPECT_EQ(aa.phi, 0.0);
    EXPECT_NEAR(aa.t.norm(), 1.0, 1e-15);
  }
  const AxisAngle tiny = axisAngle(rotAxis(Vec3(0, 0.6, 0.8), 1e-12));
  EXPECT_EQ(tiny.status, AxisAngleStatus::AnyAxis);
  EXPECT_MAT_NEAR(rotAxis(tiny.t, tiny.phi), rotAxis(Vec3(0, 0.6, 0.8), 1e-12), 1e-15);
  // just above the band: a real axis, with the accuracy the data allow (≈ 1e-16/φ)
  const AxisAngle small = axisAngle(rotAxis(Vec3(0, 0.6, 0.8), 1e-8));
  EXPECT_EQ(small.status, AxisAngleStatus::Ok);
  EXPECT_NEAR(small.phi, 1e-8, 1e-20);
  EXPECT_MAT_NEAR(small.t, Vec3(0, 0.6, 0.8), 1e-7);
}

TEST(AxisAngle, HalfTurnReproducesMatrix) {  // φ = π: t or −t
  std::mt19937 rng(12);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 t = randomUnit(rng);
    const Mat3 R = rotAxis(t, kPi);
    const AxisAngle aa = axisAngle(R);
    EXPECT_EQ(aa.status, AxisAngleStatus::HalfTurn);
    EXPECT_NEAR(aa.phi, kPi, 1e-15);
    EXPECT_LE(axisDistance(aa.t, t), 1e-15);
    EXPECT_MAT_NEAR(rotAxis(aa.t, aa.phi), R, 1e-15);
    EXPECT_MAT_NEAR(rotAxis(Vec3(-aa.t), aa.phi), R, 1e-15);
  }
  // exact half turns about the coordinate axes, where R is a signed permutation
  for (const Mat3& R : {rotX(kPi), rotY(kPi), rotZ(kPi)}) {
    const AxisAngle aa = axisAngle(R);
    EXPECT_EQ(aa.status, AxisAngleStatus::HalfTurn);
    EXPECT_MAT_NEAR(rotAxis(aa.t, aa.phi), R, 1e-15);
  }
  Mat3 R;
  R << -1, 0, 0, 0, 0, 1, 0, 1, 0;  // Rot((0,1,1)/√2, π), exact
  const AxisAngle aa = axisAngle(R);
  EXPECT_LE(axisDistance(aa.t, Vec3(0, 1, 1).normalized()), 1e-16);
  EXPECT_THROW(axisAngle(R, {AxisAngleMethod::Book}), Error);  // the book method is undefined
}

TEST(AxisAngle, NearHalfTurnKeepsTheSign) {  // 1e-9 and 1e-7 below π: unique (t, φ)
  std::mt19937 rng(13);
  for (double gap : {1e-9, 1e-7, 1e-5}) {
    for (int i = 0; i < 1000; ++i) {
      const Vec3 t = randomUnit(rng);
      const double phi = kPi - gap;
      const Mat3 R = rotAxis(t, phi);
      const AxisAngle aa = axisAngle(R);
      ASSERT_EQ(aa.status, AxisAngleStatus::Ok) << gap;
      EXPECT_MAT_NEAR(aa.t, t, 1e-14) << gap;  // the sign is right, not just ±t
      EXPECT_NEAR(aa.phi, phi, 1e-15) << gap;
      EXPECT_MAT_NEAR(rotAxis(aa.t, aa.phi), R, 2e-15);
    }
  }
}

TEST(RotationVector, RoundTrip) {
  std::mt19937 rng(14);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 t = randomUnit(rng);
    // angles over the whole range including tiny ones where the series is used
    const double phi = i % 4 == 0 ? std::pow(10.0, uniform(rng, -14, -3)) : uniform(rng, 0, kPi);
    const Mat3 R = rotAxis(t, phi);
    const Vec3 r = rotationVector(R);
    EXPECT_MAT_NEAR(r, Vec3(phi * t), 1e-13);
    EXPECT_MAT_NEAR(rotationFromVector(r), R, 1e-15);
    EXPECT_MAT_NEAR(rotationFromVector(Vec3(phi * t)), R, 1e-15);
  }
  EXPECT_MAT_NEAR(rotationVector(Mat3::Identity().eval()), Vec3::Zero(), 0.0);
  EXPECT_MAT_NEAR(rotationFromVector(Vec3::Zero().eval()), Mat3::Identity(), 0.0);
  // across the series switch (φ = 1e-4) both sides agree with Rodrigues
  for (double phi : {0.99e-4, 1.01e-4})
    EXPECT_MAT_NEAR(rotationFromVector(Vec3(0, 0, phi)), rotZ(phi), 1e-19);
}

}  // namespace
}  // namespace trajkit

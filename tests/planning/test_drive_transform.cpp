// Paul's drive transform (spec/30 §S8.3, tests T-C6 and R3).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "trajkit/core/rotation.hpp"
#include "trajkit/planning/drive_transform.hpp"

using namespace trajkit;

namespace {

constexpr double kDeg = M_PI / 180.0;

Frame randomFrame(std::mt19937& g) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> n;
  return Frame(rotAxis(Vec3(n(g), n(g), n(g)).normalized(), 3.1 * u(g)), Vec3(u(g), u(g), u(g)));
}

double frameDiff(const Frame& a, const Frame& b) { return (a.matrix() - b.matrix()).norm(); }

}  // namespace

TEST(DriveTransform, ClosedFormEqualsProductOfRotations) {
  // (4.96) vs Trans(p)·Rot(t(φ), ϑ)·Rot(z, ψ) with Rodrigues (1.44)
  std::mt19937 g(3);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 50; ++i) {
    DriveParams d;
    d.x = u(g); d.y = u(g); d.z = u(g); d.phi = u(g); d.theta = u(g); d.psi = u(g);
    const Mat3 ref = rotAxis(Vec3(driveAxis(d.phi)), d.theta) * rotZ(d.psi);
    const Frame D = driveMatrix(d);
    EXPECT_LT((D.R - ref).norm(), 1e-14);
    EXPECT_LT((D.p - Vec3(d.x, d.y, d.z)).norm(), 1e-15);
    // t is the y axis turned by φ about z   (4.90) [E8]
    EXPECT_LT((driveAxis(d.phi) - rotZ(d.phi) * Vec3::UnitY()).norm(), 1e-15);
  }
}

TEST(DriveTransform, ExtractionRoundTripRandomFrames) {
  // D(extract(P₁, P₂)) = P₁⁻¹P₂ for 200 random pairs   (4.97)–(4.103)
  std::mt19937 g(11);
  for (int i = 0; i < 200; ++i) {
    const Frame P1 = randomFrame(g), P2 = randomFrame(g);
    const DriveParams d = driveFromFrames(P1, P2);
    EXPECT_TRUE(d.axisDefined);
    EXPECT_GE(d.theta, 0.0);
    EXPECT_LE(d.theta, M_PI);
    EXPECT_LT(frameDiff(driveMatrix(d), P1.inverse() * P2), 1e-12) << i;
  }
}

TEST(DriveTransform, R3_ReferenceValues) {
  struct Case {
    Frame P1, P2;
    Vec3 xyz, ang;  // ang in degrees
  };
  const Frame I;
  const Case cases[] = {
      {I, Frame::Rot(rotX(90 * kDeg)), Vec3::Zero(), Vec3(-90, 90, 0)},
      {I, Frame::Rot(rotY(90 * kDeg)), Vec3::Zero(), Vec3(0, 90, 0)},
      {I, Frame::Rot(rotZ(90 * kDeg)), Vec3::Zero(), Vec3(0, 0, 90)},
      {I, Frame(rotX(30 * kDeg) * rotZ(40 * kDeg), Vec3(1, 2, 3)), Vec3(1, 2, 3), Vec3(-90, 30, 40)},
      {Frame(rotZ(90 * kDeg), Vec3(1, 0, 0)), Frame(rotZ(90 * kDeg) * rotY(60 * kDeg), Vec3(1, 1, 0)),
       Vec3(1, 0, 0), Vec3(0, 60, 0)},
  };
  for (const Case& c : cases) {
    const DriveParams d = driveFromFrames(c.P1, c.P2);
    EXPECT_LT((d.position() - c.xyz).norm(), 1e-12);
    EXPECT_NEAR(d.phi / kDeg, c.ang[0], 1e-10);
    EXPECT_NEAR(d.theta / kDeg, c.ang[1], 1e-10);
    EXPECT_NEAR(d.psi / kDeg, c.ang[2], 1e-10);
  }
  // I → Rot(z, 90°): φ undefined (ϑ = 0), flagged
  EXPECT_FALSE(driveFromFrames(I, Frame::Rot(rotZ(90 * kDeg))).axisDefined);
}

TEST(DriveTransform, AxisFlipKeepsDAndBoundsTheAzimuthChange) {
  std::mt19937 g(5);
  int flips = 0;
  for (int i = 0; i < 200; ++i) {
    const Frame P1 = randomFrame(g), Pb = randomFrame(g), Pc = randomFrame(g);
    DriveParams b = driveFromFrames(P1, Pb), c = driveFromFrames(P1, Pc);
    const Frame Db = driveMatrix(b), Dc = driveMatrix(c);
    const double dRaw = std::abs(std::remainder(c.phi - b.phi, 2 * M_PI));
    const bool flipped = applyAxisFlip(b, c);
    flips += flipped;
    EXPECT_EQ(flipped, dRaw > M_PI / 2);
    EXPECT_LE(std::abs(c.phi - b.phi), M_PI / 2 + 1e-15);
    EXPECT_LT(frameDiff(driveMatrix(b), Db), 1e-12);  // D(−τ) unchanged: Rot(−t, −ϑ) = Rot(t, ϑ)
    EXPECT_LT(frameDiff(driveMatrix(c), Dc), 1e-15);  // the C end is untouched
    if (flipped) {
      EXPECT_LE(b.theta, 0.0);
    }
  }
  EXPECT_GT(flips, 20);  // the random set exercises both branches
  EXPECT_LT(flips, 180);
}

TEST(DriveTransform, DegenerateAxisTakesTheOtherEnd) {
  // B′ = pure twist about z (ϑ = 0): its φ is undefined and becomes φ_C (no needless φ̇)
  DriveParams b = driveFromFrames(Frame(), Frame::Rot(rotZ(0.7)));
  DriveParams c = driveFromFrames(Frame(), Frame::Rot(rotX(0.5)));
  ASSERT_FALSE(b.axisDefined);
  const Frame Db = driveMatrix(b);
  EXPECT_NEAR(b.psi, 0.7, 1e-14);  // (4.103) gives ψ for ϑ = 0 as well
  applyAxisFlip(b, c);
  EXPECT_NEAR(b.phi, c.phi, 1e-15);
  EXPECT_LT(frameDiff(driveMatrix(b), Db), 1e-15);
  // both degenerate: φ = 0 at both ends
  DriveParams b2 = driveFromFrames(Frame(), Frame::Rot(rotZ(0.2)));
  DriveParams c2 = driveFromFrames(Frame(), Frame::Rot(rotZ(-0.4)));
  applyAxisFlip(b2, c2);
  EXPECT_EQ(b2.phi, 0.0);
  EXPECT_EQ(c2.phi, 0.0);
}

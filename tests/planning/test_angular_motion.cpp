// §4.5.3 angular velocity / acceleration (spec/30 §S9, tests T-W1..T-W5, R4, R5).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include <Eigen/Geometry>

#include "trajkit/core/axis_angle.hpp"
#include "trajkit/core/euler.hpp"
#include "trajkit/core/rotation.hpp"
#include "trajkit/planning/angular_motion.hpp"
#include "trajkit/planning/drive_transform.hpp"
#include "trajkit/planning/task_frames.hpp"

using namespace trajkit;

namespace {

// ω of A(t) in the fixed frame by central differences: vex(A′Aᵀ)   (B.9)
Vec3 omegaFD(const std::function<Mat3(double)>& A, double t, double h = 1e-6) {
  const Mat3 dA = (A(t + h) - A(t - h)) / (2 * h);
  return vex(Mat3(dA * A(t).transpose()));
}

Vec3 diffFD(const std::function<Vec3(double)>& f, double t, double h = 1e-6) {
  return (f(t + h) - f(t - h)) / (2 * h);
}

Vec3 randomUnit(std::mt19937& g) {
  std::normal_distribution<double> n;
  return Vec3(n(g), n(g), n(g)).normalized();
}

Frame randomFrame(std::mt19937& g) {
  std::uniform_real_distribution<double> u(-1, 1);
  return Frame(rotAxis(randomUnit(g), 3.0 * u(g)), Vec3(u(g), u(g), u(g)));
}

}  // namespace

TEST(AngularMotion, R4_AxisAngleOmegaReference) {
  // R4: t = (1,0,0), t′ = (0,1,0), ϑ = 60°, ϑ̇ = 2 ⇒ ω = (2, 0.8660254038, 0.5)
  const Vec3 w = axisAngleOmega(Vec3::UnitX(), Vec3::UnitY(), M_PI / 3, 2.0);
  EXPECT_NEAR(w.x(), 2.0, 1e-10);
  EXPECT_NEAR(w.y(), 0.8660254038, 1e-10);
  EXPECT_NEAR(w.z(), 0.5, 1e-10);
}

TEST(AngularMotion, W1_Formula4109MatchesFiniteDifferences) {
  // a smooth unit axis t(t) = normalise(c0 + c1 t + c2 t²) and ϑ(t) = polynomial
  std::mt19937 g(41);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 c0 = randomUnit(g), c1 = randomUnit(g) * 0.7, c2 = randomUnit(g) * 0.3;
    const double th0 = 0.3 + trial * 0.1, th1 = 1.1, th2 = -0.4;
    auto u = [&](double t) { return Vec3(c0 + c1 * t + c2 * t * t); };
    auto axis = [&](double t) { return Vec3(u(t).normalized()); };
    auto theta = [&](double t) { return th0 + th1 * t + th2 * t * t; };
    // analytic t′, t″ of the normalised vector
    auto axisD = [&](double t) {
      const Vec3 x = u(t), xd = c1 + 2 * c2 * t;
      const double n = x.norm();
      return Vec3((xd - x * (x.dot(xd)) / (n * n)) / n);
    };
    auto axisDD = [&](double t) { return diffFD(axisD, t, 1e-5); };
    auto A = [&](double t) { return Mat3(rotAxis(axis(t), theta(t))); };
    auto w = [&](double t) { return axisAngleOmega(axis(t), axisD(t), theta(t), th1 + 2 * th2 * t); };
    for (double t : {-0.5, 0.0, 0.37, 1.2}) {
      EXPECT_LT((w(t) - omegaFD(A, t)).norm(), 1e-9) << "t = " << t;
      const Vec3 eps = axisAngleEpsilon(axis(t), axisD(t), axisDD(t), theta(t),
                                        th1 + 2 * th2 * t, 2 * th2);
      EXPECT_LT((eps - diffFD(w, t, 1e-5)).norm(), 2e-7) << "t = " << t;
    }
  }
}

TEST(AngularMotion, W5_RotationVectorMatchesExpMapIncludingNearZero) {
  // r(t) = r0 + r1 t + r2 t²/2 passing through r = 0 at t = 0 when r0 = 0
  std::mt19937 g(7);
  for (int trial = 0; trial < 10; ++trial) {
    const Vec3 r0 = trial == 0 ? Vec3::Zero() : Vec3(randomUnit(g) * (0.5 * trial));
    const Vec3 r1 = randomUnit(g) * 0.8, r2 = randomUnit(g) * 0.5;
    auto r = [&](double t) { return Vec3(r0 + r1 * t + 0.5 * r2 * t * t); };
    auto rd = [&](double t) { return Vec3(r1 + r2 * t); };
    auto A = [&](double t) { return rotationFromVector(r(t)); };
    auto w = [&](double t) { return rotationVectorMotion(r(t), rd(t), r2).omega; };
    for (double t : {-0.3, -1e-7, 0.0, 1e-5, 0.2, 0.9}) {
      const AngularMotion m = rotationVectorMotion(r(t), rd(t), r2);
      const AngularMotion k = rotationVectorMotionJl(r(t), rd(t), r2);
      EXPECT_LT((m.omega - omegaFD(A, t)).norm(), 1e-9) << trial << " t=" << t;
      EXPECT_LT((m.epsilon - diffFD(w, t, 1e-5)).norm(), 1e-7) << trial << " t=" << t;
      // the two independent forms agree
      EXPECT_LT((m.omega - k.omega).norm(), 1e-12);
      EXPECT_LT((m.epsilon - k.epsilon).norm(), 1e-11);
    }
  }
  // exactly r = 0: ω = r′, ε = r″
  const AngularMotion z = rotationVectorMotion(Vec3::Zero(), Vec3(1, 2, 3), Vec3(-1, 0.5, 2));
  EXPECT_LT((z.omega - Vec3(1, 2, 3)).norm(), 1e-15);
  EXPECT_LT((z.epsilon - Vec3(-1, 0.5, 2)).norm(), 1e-15);
}

TEST(AngularMotion, R5_PaulMatricesReferenceValues) {
  // R5: φ = 0.3, ϑ = 0.5, rates (1, 2, 3), accelerations (0.5, −1, 0.25)
  const AngularMotion m = paulDriveMotion(Vec3(0.3, 0.5, 0.0), Vec3(1, 2, 3), Vec3(0.5, -1, 0.25));
  EXPECT_NEAR(m.omega.x(), 0.3249850084, 1e-9);
  EXPECT_NEAR(m.omega.y(), 2.1940328467, 1e-9);
  EXPECT_NEAR(m.omega.z(), 2.7551651238, 1e-9);
  EXPECT_NEAR(m.epsilon.x(), 1.3405307566, 1e-9);
  EXPECT_NEAR(m.epsilon.y(), 0.3716020559, 1e-9);
  EXPECT_NEAR(m.epsilon.z(), -1.6370977949, 1e-9);
}

TEST(AngularMotion, W2_PaulMatricesMatchFiniteDifferences) {
  auto ang = [](double t) { return Vec3(0.3 + t - 0.2 * t * t, 0.5 + 2 * t, -0.1 + 3 * t + 0.4 * t * t); };
  auto angd = [](double t) { return Vec3(1 - 0.4 * t, 2.0, 3 + 0.8 * t); };
  const Vec3 angdd(-0.4, 0.0, 0.8);
  auto A = [&](double t) { const Vec3 a = ang(t); return driveRotation(a[0], a[1], a[2]); };
  auto w = [&](double t) { return paulDriveMotion(ang(t), angd(t), angdd).omega; };
  for (double t : {-0.4, 0.0, 0.3, 0.8}) {
    const AngularMotion m = paulDriveMotion(ang(t), angd(t), angdd);
    EXPECT_LT((m.omega - omegaFD(A, t)).norm(), 1e-9);
    EXPECT_LT((m.epsilon - diffFD(w, t)).norm(), 1e-8);
  }
}

TEST(AngularMotion, W3_EulerWristMatchesFiniteDifferences) {
  auto e = [](double t) { return Vec3(0.2 + 0.7 * t, 0.9 - 0.5 * t + 0.3 * t * t, -0.4 + 1.3 * t); };
  auto ed = [](double t) { return Vec3(0.7, -0.5 + 0.6 * t, 1.3); };
  const Vec3 edd(0, 0.6, 0);
  auto A = [&](double t) { const Vec3 a = e(t); return eulerZYZ(a[0], a[1], a[2]); };
  auto w = [&](double t) { return eulerZYZMotion(e(t), ed(t), edd).omega; };
  for (double t : {-0.5, 0.0, 0.6}) {
    const AngularMotion m = eulerZYZMotion(e(t), ed(t), edd);
    EXPECT_LT((m.omega - omegaFD(A, t)).norm(), 1e-9);
    EXPECT_LT((m.epsilon - diffFD(w, t)).norm(), 1e-8);
  }
}

TEST(AngularMotion, W4_Example44CorrectedMatchesFiniteDifferences) {
  // T_{0,m}(t) = COORD(s(t))·POS_BC·D(t)·TOOL⁻¹ (4.116) with COORD on a conveyor (4.118)–(4.120)
  std::mt19937 g(2024);
  for (int trial = 0; trial < 5; ++trial) {
    const Frame T_B_0 = randomFrame(g), T_CONV_X = randomFrame(g), posBC = randomFrame(g),
                tool = randomFrame(g);
    const double phiConv = 0.3 + trial;
    const CoordFrame coord =
        CoordFrame::onConveyor(T_B_0, ConveyorModel::planar(phiConv, Vec3(0.2, -0.1, 0.4)), T_CONV_X);
    const double s0 = 0.1, sd0 = 0.3, sdd = -0.7;  // s̈ ≠ 0
    auto s = [&](double t) { return s0 + sd0 * t + 0.5 * sdd * t * t; };
    // the drive parameters: smooth functions of t
    auto prm = [&](double t) {
      DriveParams d;
      d.x = 0.1 + 0.2 * t; d.y = -0.3 * t * t; d.z = 0.05 + 0.1 * t;
      d.phi = 0.4 + 0.9 * t; d.theta = 0.6 - 0.5 * t + 0.2 * t * t; d.psi = -0.2 + 1.1 * t;
      return d;
    };
    auto T0m = [&](double t) { return coord.at(s(t)) * posBC * driveMatrix(prm(t)) * tool.inverse(); };
    for (double t : {0.0, 0.35}) {
      const DriveParams d = prm(t);
      const Vec3 ang(d.phi, d.theta, d.psi), angd(0.9, -0.5 + 0.4 * t, 1.1), angdd(0, 0.4, 0);
      const AngularMotion m1 = paulDriveMotion(ang, angd, angdd);  // (4.114), (4.115)
      const Vec3 dp(0.2, -0.6 * t, 0.1), ddp(0, -0.6, 0);
      const Mat3 Astar = coord.at(s(t)).R * posBC.R;  // [FIX-E9]
      const FrameRates r = flangeRates(coord.originVelocity(sd0 + sdd * t), coord.originAcceleration(sdd),
                                       Astar, driveRotation(d.phi, d.theta, d.psi), dp, ddp,
                                       m1.omega, m1.epsilon, tool);
      const double h = 1e-4;
      const Vec3 vFD = (T0m(t + h).p - T0m(t - h).p) / (2 * h);
      const Vec3 aFD = (T0m(t + h).p - 2 * T0m(t).p + T0m(t - h).p) / (h * h);
      auto Rm = [&](double tt) { return T0m(tt).R; };
      auto wf = [&](double tt) { return omegaFD(Rm, tt, 1e-6); };
      EXPECT_LT((r.v - vFD).norm(), 1e-7);
      EXPECT_LT((r.a - aFD).norm(), 1e-5);
      EXPECT_LT((r.omega - omegaFD(Rm, t)).norm(), 1e-8);
      EXPECT_LT((r.epsilon - diffFD(wf, t, 1e-4)).norm(), 1e-5);
      // the book's A⋆ = A_COORD alone is wrong unless A_{POS,BC} = I (E9)
      const FrameRates book = flangeRates(coord.originVelocity(sd0 + sdd * t), coord.originAcceleration(sdd),
                                          coord.at(s(t)).R, driveRotation(d.phi, d.theta, d.psi), dp,
                                          ddp, m1.omega, m1.epsilon, tool);
      EXPECT_GT((book.omega - omegaFD(Rm, t)).norm(), 1e-3);
    }
  }
}

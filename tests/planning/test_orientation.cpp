// Orientation interpolation of one segment, every mode of §4.5 (spec/30 §S7, §S8; T-C1,
// T-C2, T-C3, T-C4, T-C5(b)).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "trajkit/core/axis_angle.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/core/euler.hpp"
#include "trajkit/core/rotation.hpp"
#include "trajkit/planning/orientation.hpp"

using namespace trajkit;

namespace {

const OrientationMode kModes[] = {OrientationMode::EulerZYZ, OrientationMode::SingleAxis,
                                  OrientationMode::TwoAxis, OrientationMode::RotVecQuartic,
                                  OrientationMode::PaulDrive};

Vec3 omegaFD(const OrientationSegment& s, double t, double h = 1e-6) {
  const Mat3 dA = (s.evaluate(t + h).R - s.evaluate(t - h).R) / (2 * h);
  return vex(Mat3(dA * s.evaluate(t).R.transpose()));
}

Mat3 randomRotation(std::mt19937& g, double maxAngle) {
  std::normal_distribution<double> n;
  std::uniform_real_distribution<double> u(0.2, 1.0);
  return rotAxis(Vec3(Vec3(n(g), n(g), n(g)).normalized()), maxAngle * u(g));
}

struct Triple {
  Mat3 Bp, B, C;
};

// B′ and C moderately far from B, as in a planned path (and away from Euler gimbal lock)
Triple randomTriple(std::mt19937& g) {
  Triple t;
  t.B = eulerZYZ(0.4, 1.1, -0.3) * randomRotation(g, 0.3);
  t.Bp = t.B * randomRotation(g, 0.4);
  t.C = t.B * randomRotation(g, 1.0);
  return t;
}

}  // namespace

TEST(Orientation, C1_ExactEndFramesEveryMode) {
  std::mt19937 g(1);
  for (OrientationMode mode : kModes)
    for (BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic})
      for (int i = 0; i < 10; ++i) {
        const Triple tr = randomTriple(g);
        const double tau = 0.3, T = 1.3;
        const OrientationSegment s(mode, kind, tr.Bp, tr.B, tr.C, tau, T);
        EXPECT_LT((s.evaluate(-tau).R - tr.Bp).norm(), 1e-12) << toString(mode);  // (4.59), (4.85)
        EXPECT_LT((s.evaluate(T).R - tr.C).norm(), 1e-12) << toString(mode);      // (4.60), (4.86)
      }
}

TEST(Orientation, OmegaAndEpsilonMatchFiniteDifferences) {
  std::mt19937 g(2);
  for (OrientationMode mode : kModes)
    for (BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
      const Triple tr = randomTriple(g);
      const double tau = 0.25, T = 1.1;
      const OrientationSegment s(mode, kind, tr.Bp, tr.B, tr.C, tau, T);
      for (double t : {-0.2, -0.05, 0.0, 0.13, 0.2, 0.5, 0.8}) {
        const OrientationSample o = s.evaluate(t);
        EXPECT_LT((o.omega - omegaFD(s, t)).norm(), 1e-8) << toString(mode) << " t=" << t;
        const Vec3 epsFD = (s.evaluate(t + 1e-6).omega - s.evaluate(t - 1e-6).omega) / 2e-6;
        EXPECT_LT((o.epsilon - epsFD).norm(), 1e-6) << toString(mode) << " t=" << t;
      }
    }
}

TEST(Orientation, C4_ContinuityAtPlusMinusTau) {
  std::mt19937 g(3);
  const double tau = 0.3, T = 1.2, d = 1e-9;
  for (OrientationMode mode : kModes)
    for (BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
      const Triple tr = randomTriple(g);
      const OrientationSegment s(mode, kind, tr.Bp, tr.B, tr.C, tau, T);
      const BlendKind k = s.kind();
      // at +τ: pose and (except Paul) ω continuous; ε continuous only for the quartic blends
      const OrientationSample l = s.evaluate(tau - d), r = s.evaluate(tau + d);
      EXPECT_LT((l.R - r.R).norm(), 1e-8);
      if (mode != OrientationMode::PaulDrive) {
        EXPECT_LT((l.omega - r.omega).norm(), 1e-7) << toString(mode);
        if (k == BlendKind::Quartic)
          EXPECT_LT((l.epsilon - r.epsilon).norm(), 1e-6) << toString(mode);
        else
          EXPECT_GT((l.epsilon - r.epsilon).norm(), 1e-3) << toString(mode);
      } else {
        // ω jumps by 2|sin(ϑ/2)|·|φ̇| at +τ (S8.3 [DER])
        const double phid = (s.driveC().phi - s.driveBprime().phi) / (2 * tau);
        const double thetaTau = s.driveC().theta * tau / T;  // ϑ(τ) on the line
        EXPECT_NEAR((l.omega - r.omega).norm(), 2 * std::abs(std::sin(thetaTau / 2)) * std::abs(phid), 1e-6);
      }
    }
}

TEST(Orientation, C2_C3_StraightPartRotatesAboutOneAxis) {
  std::mt19937 g(4);
  const double tau = 0.3, T = 1.5;
  for (OrientationMode mode : {OrientationMode::SingleAxis, OrientationMode::TwoAxis,
                               OrientationMode::RotVecQuartic})
    for (BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
      const Triple tr = randomTriple(g);
      const OrientationSegment s(mode, kind, tr.Bp, tr.B, tr.C, tau, T);
      const AxisAngle bb = axisAngle(Mat3(tr.B.transpose() * tr.C));
      for (double t : {tau, 0.7, T - tau, T}) {
        const OrientationSample o = s.evaluate(t);
        // A_B⁻¹A(t) = Rot(b, βt/T), |ω| = β/T
        EXPECT_LT((tr.B.transpose() * o.R - rotAxis(bb.t, bb.phi * t / T)).norm(), 1e-12);
        EXPECT_NEAR(o.omega.norm(), bb.phi / T, 1e-12);
        if (t > tau) {  // the parabolic a₀ holds on [−τ, τ]
          EXPECT_LT(o.epsilon.norm(), 1e-12);
        }
      }
    }
  // Paul: φ = φ_C and (ϑ, ψ) = (t/T)(ϑ_C, ψ_C); |ω| = √(ϑ_C² + ψ_C²)/T
  for (BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
    const Triple tr = randomTriple(g);
    const OrientationSegment s(OrientationMode::PaulDrive, kind, tr.Bp, tr.B, tr.C, tau, T);
    const DriveParams c = s.driveC();
    for (double t : {tau + 1e-12, 0.9, T - tau}) {
      const OrientationSample o = s.evaluate(t);
      EXPECT_LT((tr.B.transpose() * o.R - driveRotation(c.phi, c.theta * t / T, c.psi * t / T)).norm(), 1e-12);
      EXPECT_NEAR(o.omega.norm(), std::hypot(c.theta, c.psi) / T, 1e-12);
    }
    EXPECT_NEAR(OrientationSegment::travelAngle(OrientationMode::PaulDrive, tr.Bp, tr.B, tr.C),
                std::hypot(c.theta, c.psi), 1e-14);
  }
}

TEST(Orientation, TwoAxisMidpointAndRotvecRelation) {
  // (4.58b) parabolic at t = 0: α(0) = α/4, β(0) = τβ/(4T) (S7.1 [DER])
  std::mt19937 g(5);
  const Triple tr = randomTriple(g);
  const double tau = 0.3, T = 1.4;
  const OrientationSegment s(OrientationMode::TwoAxis, BlendKind::Parabolic, tr.Bp, tr.B, tr.C, tau, T);
  const AxisAngle a = axisAngle(Mat3(tr.B.transpose() * tr.Bp));
  const AxisAngle b = axisAngle(Mat3(tr.B.transpose() * tr.C));
  const Mat3 expected = tr.B * rotAxis(a.t, a.phi / 4) * rotAxis(b.t, tau * b.phi / (4 * T));
  EXPECT_LT((s.evaluate(0).R - expected).norm(), 1e-12);
  EXPECT_LT((s.rotvecBprime() - a.t * a.phi).norm(), 1e-12);
}

TEST(Orientation, C5b_CommonAxisReducesToTheScalarBlend) {
  // rotations about one fixed axis z, no translation: the angle is the scalar blend
  const double aBp = -0.5, aC = 1.2, tau = 0.3, T = 1.5;
  const Mat3 B = eulerZYZ(0.3, 0.2, 0.1);
  for (BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
    const BlendSegment<double> ref = BlendSegment<double>::fromPoints(kind, aBp, 0.0, aC, tau, T);
    for (OrientationMode mode : {OrientationMode::SingleAxis, OrientationMode::TwoAxis,
                                 OrientationMode::PaulDrive}) {
      const OrientationSegment s(mode, kind, B * rotZ(aBp), B, B * rotZ(aC), tau, T);
      for (double t : {-0.3, -0.1, 0.0, 0.2, 0.3, 0.8, 1.5}) {
        EXPECT_LT((s.evaluate(t).R - B * rotZ(ref.pos(t))).norm(), 1e-12) << toString(mode) << t;
        EXPECT_LT((s.evaluate(t).omega - B.col(2) * ref.vel(t)).norm(), 1e-12) << toString(mode) << t;
      }
    }
  }
}

TEST(Orientation, EulerNearPicksTheClosestRepresentation) {
  const Vec3 ref(3.0, 0.8, -3.0);
  const Vec3 e = eulerZYZNear(eulerZYZ(3.2, 0.8, -3.1), ref);
  EXPECT_NEAR(e[0], 3.2, 1e-12);
  EXPECT_NEAR(e[1], 0.8, 1e-12);
  EXPECT_NEAR(e[2], -3.1, 1e-12);
  // the other branch (φ+π, −ϑ, ψ+π) when it is closer
  const Vec3 e2 = eulerZYZNear(eulerZYZ(0.1, 0.5, 0.2), Vec3(0.1 + M_PI, -0.5, 0.2 + M_PI));
  EXPECT_NEAR(e2[1], -0.5, 1e-12);
  EXPECT_THROW(orientationModeFromString("slerp"), Error);
  EXPECT_EQ(orientationModeFromString("paul"), OrientationMode::PaulDrive);
}

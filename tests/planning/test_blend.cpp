// Scalar and vector blends (spec/30 §S3–§S4): reference case R1, T-B1 … T-B8.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "trajkit/core/error.hpp"
#include "trajkit/planning/blend.hpp"
#include "trajkit/planning/timing.hpp"

using namespace trajkit;

namespace {

constexpr double kAlg = 1e-12;

ScalarBlendSegment r1(BlendKind kind) {
  // R1: B′ = 1, B = 3, C = −2, τ = 0.4, T = 2 ⇒ v_BB′ = 5, v_CB = −2.5, Δv = −7.5
  return ScalarBlendSegment::fromPoints(kind, 1.0, 3.0, -2.0, 0.4, 2.0);
}

}  // namespace

TEST(BlendR1, ParabolicTable) {
  const auto s = r1(BlendKind::Parabolic);
  EXPECT_NEAR(s.vBB, 5.0, kAlg);
  EXPECT_NEAR(s.vCB, -2.5, kAlg);
  const double t[] = {-0.4, -0.2, 0, 0.2, 0.4, 1.0, 2.0};
  const double y[] = {1, 1.8125, 2.25, 2.3125, 2, 0.5, -2};
  const double yd[] = {5, 3.125, 1.25, -0.625, -2.5, -2.5, -2.5};
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(s.pos(t[i]), y[i], kAlg) << "t = " << t[i];
    EXPECT_NEAR(s.vel(t[i]), yd[i], kAlg) << "t = " << t[i];
  }
  for (double ti : {-0.4, -0.2, 0.0, 0.2, 0.4}) EXPECT_NEAR(s.acc(ti), -9.375, kAlg);
  EXPECT_NEAR(s.acc(0.4 + 1e-9), 0.0, kAlg);  // right of +τ
  EXPECT_EQ(s.acc(1.0), 0.0);
  EXPECT_NEAR(s.parabolic().a0(), -9.375, kAlg);  // (4.15)
  EXPECT_NEAR(s.deviation(), 2.25 - 3.0, kAlg);   // (4.20): Δvτ/4 = −0.75
}

TEST(BlendR1, QuarticTableAndCoefficients) {
  const auto s = r1(BlendKind::Quartic);
  const auto q = s.quartic();
  EXPECT_NEAR(q.a0, 87.890625, 1e-11);
  EXPECT_EQ(q.a1, 0.0);
  EXPECT_NEAR(q.a2, -14.0625, kAlg);
  EXPECT_NEAR(q.a3, 1.25, kAlg);
  EXPECT_NEAR(q.a4, 2.4375, kAlg);
  const double t[] = {-0.4, -0.2, 0, 0.2, 0.4, 1.0, 2.0};
  const double y[] = {1, 1.91796875, 2.4375, 2.41796875, 2, 0.5, -2};
  const double yd[] = {5, 3.828125, 1.25, -1.328125, -2.5, -2.5, -2.5};
  const double ydd[] = {0, -10.546875, -14.0625, -10.546875, 0, 0, 0};
  const double yddd[] = {-70.3125, -35.15625, 0, 35.15625, 70.3125, 0, 0};
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(s.pos(t[i]), y[i], kAlg) << "t = " << t[i];
    EXPECT_NEAR(s.vel(t[i]), yd[i], kAlg) << "t = " << t[i];
    EXPECT_NEAR(s.acc(t[i]), ydd[i], 1e-11) << "t = " << t[i];
    if (i < 5) {
      EXPECT_NEAR(s.jerk(t[i]), yddd[i], 1e-10) << "t = " << t[i];
    }
  }
  EXPECT_EQ(s.jerk(0.4 + 1e-9), 0.0);  // right of +τ
  EXPECT_NEAR(s.deviation(), 2.4375 - 3.0, kAlg);  // (4.43): 3Δvτ/16
}

TEST(Blend, BoundaryConditionsRandom) {  // T-B1
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-3, 3), Ut(0.05, 1.0), Uk(2.0, 6.0);
  for (int c = 0; c < 200; ++c) {
    for (BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
      const double Bp = U(rng), B = U(rng), C = U(rng), tau = Ut(rng), T = tau * Uk(rng);
      const auto s = ScalarBlendSegment::fromPoints(kind, Bp, B, C, tau, T);
      const double sc = 1 + std::abs(Bp) + std::abs(B) + std::abs(C);
      EXPECT_NEAR(s.pos(-tau), Bp, kAlg * sc);
      EXPECT_NEAR(s.vel(-tau), (B - Bp) / tau, kAlg * sc / tau);
      EXPECT_NEAR(s.pos(tau), B + tau * (C - B) / T, kAlg * sc);
      EXPECT_NEAR(s.vel(tau), (C - B) / T, kAlg * sc / tau);
      EXPECT_NEAR(s.pos(T), C, kAlg * sc);
      EXPECT_NEAR(s.Bprime(), Bp, kAlg * sc);
      EXPECT_NEAR(s.C(), C, kAlg * sc);
      if (kind == BlendKind::Quartic) {
        // y″(±τ) = 0 and y(−τ) = B′ without being imposed (S4.2)
        const auto q = s.quartic();
        EXPECT_NEAR(q.acc(-tau), 0.0, 1e-10 * sc / (tau * tau));
        EXPECT_NEAR(q.acc(tau), 0.0, 1e-10 * sc / (tau * tau));
        EXPECT_NEAR(q.pos(-tau), Bp, kAlg * sc);
      }
    }
  }
}

TEST(Blend, ContinuityAndJumpsAtPlusMinusTau) {  // T-B2, one-sided differences h = 1e-7
  const double h = 1e-7;
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> U(-2, 2), Ut(0.2, 0.8);
  for (int c = 0; c < 50; ++c) {
    const double Bp = U(rng), B = U(rng), C = U(rng), tau = Ut(rng), T = 3 * tau;
    for (BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
      const auto s = ScalarBlendSegment::fromPoints(kind, Bp, B, C, tau, T);
      const double dv = s.vCB - s.vBB;
      // the size of the next derivative bounds the one-sided difference error
      const double amax = std::abs(dv) * 0.75 / tau, jmax = 1.5 * std::abs(dv) / (tau * tau);
      // position: the blend and the straight lines meet exactly at ±τ
      const double blendM = kind == BlendKind::Parabolic ? s.parabolic().pos(-tau) : s.quartic().pos(-tau);
      const double blendP = kind == BlendKind::Parabolic ? s.parabolic().pos(tau) : s.quartic().pos(tau);
      EXPECT_NEAR(blendM, Bp, 1e-12);
      EXPECT_NEAR(blendP, B + tau * s.vCB, 1e-12);
      for (double t0 : {-tau, tau}) {
        // velocity from one-sided differences of the position, each side
        const double vr = (s.pos(t0 + h) - s.pos(t0)) / h, vl = (s.pos(t0) - s.pos(t0 - h)) / h;
        EXPECT_NEAR(vr, vl, 2 * h * amax + 1e-7);
        const double ajump = s.acc(t0 + h) - s.acc(t0 - h);
        const double jjump = s.jerk(t0 + h) - s.jerk(t0 - h);
        if (kind == BlendKind::Parabolic) {
          const double a0 = dv / (2 * tau);
          EXPECT_NEAR(ajump, t0 < 0 ? a0 : -a0, 1e-9);
        } else {
          EXPECT_NEAR(ajump, 0.0, 2 * h * jmax + 1e-9);
          // right − left = +(3/2)Δv/τ² at both ends; inside, y⁗ = 2a₀ bounds the error
          EXPECT_NEAR(jjump, 1.5 * dv / (tau * tau), 2 * h * std::abs(1.5 * dv / (tau * tau * tau)) + 1e-9);
        }
      }
    }
  }
}

TEST(Blend, AnalyticDerivativesMatchFiniteDifferences) {
  const double h = 1e-6;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> U(-2, 2), Ut(0.2, 0.8), Us(-0.99, 0.99);
  for (int c = 0; c < 50; ++c) {
    const double Bp = U(rng), B = U(rng), C = U(rng), tau = Ut(rng), T = 2.5 * tau;
    for (BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
      const auto s = ScalarBlendSegment::fromPoints(kind, Bp, B, C, tau, T);
      const double t = Us(rng) * tau;  // inside the blend
      EXPECT_NEAR(s.vel(t), (s.pos(t + h) - s.pos(t - h)) / (2 * h), 1e-8);
      EXPECT_NEAR(s.acc(t), (s.vel(t + h) - s.vel(t - h)) / (2 * h), 1e-7);
      if (kind == BlendKind::Quartic) {
        EXPECT_NEAR(s.jerk(t), (s.acc(t + h) - s.acc(t - h)) / (2 * h), 1e-5);
      }
    }
  }
}

TEST(Blend, ViaPointDeviation) {  // T-B3
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> U(-2, 2), Ut(0.1, 0.6);
  for (int c = 0; c < 100; ++c) {
    const double Bp = U(rng), B = U(rng), C = U(rng), tau = Ut(rng), T = 2.2 * tau;
    const auto p = ScalarBlendSegment::fromPoints(BlendKind::Parabolic, Bp, B, C, tau, T);
    const auto q = ScalarBlendSegment::fromPoints(BlendKind::Quartic, Bp, B, C, tau, T);
    const double dv = (C - B) / T - (B - Bp) / tau;
    EXPECT_NEAR(p.pos(0) - B, dv * tau / 4, 1e-12 * (1 + std::abs(dv)));
    EXPECT_NEAR(q.pos(0) - B, 3 * dv * tau / 16, 1e-12 * (1 + std::abs(dv)));
    EXPECT_NEAR(p.deviation(), dv * tau / 4, 1e-12 * (1 + std::abs(dv)));
    EXPECT_NEAR(q.deviation(), 3 * dv * tau / 16, 1e-12 * (1 + std::abs(dv)));
  }
  // vector version: ‖q(0) − q_B‖ equals the norm of the per-coordinate deviations
  VecX Bp(3), B(3), C(3);
  Bp << 0.1, -0.5, 2.0;
  B << 1.0, 0.3, 1.0;
  C << 0.5, 1.5, -0.2;
  const auto v = BlendSegmentX::fromPoints(BlendKind::Quartic, Bp, B, C, 0.3, 1.1);
  const VecX dv = (C - B) / 1.1 - (B - Bp) / 0.3;
  EXPECT_NEAR((v.pos(0) - B).norm(), (3.0 / 16.0) * 0.3 * dv.norm(), 1e-12);
  double minDist = 1e9;
  for (int k = 0; k <= 2000; ++k) minDist = std::min(minDist, (v.pos(-0.3 + 0.6 * k / 2000) - B).norm());
  EXPECT_LE(minDist, (v.pos(0) - B).norm() + 1e-15);
}

TEST(Blend, VectorBlendIsCoordinateWiseScalar) {
  VecX Bp(4), B(4), C(4);
  Bp << 0.1, -0.5, 2.0, 0.0;
  B << 1.0, 0.3, 1.0, 0.0;
  C << 0.5, 1.5, -0.2, 0.7;
  for (BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
    const auto v = BlendSegmentX::fromPoints(kind, Bp, B, C, 0.25, 0.9);
    Vec3 b3p = Bp.head<3>(), b3 = B.head<3>(), c3 = C.head<3>();
    const auto v3 = BlendSegment3::fromPoints(kind, b3p, b3, c3, 0.25, 0.9);
    for (double t : {-0.3, -0.25, -0.1, 0.0, 0.2, 0.25, 0.5, 0.9}) {
      for (int i = 0; i < 4; ++i) {
        const auto s = ScalarBlendSegment::fromPoints(kind, Bp[i], B[i], C[i], 0.25, 0.9);
        EXPECT_NEAR(v.pos(t)[i], s.pos(t), 1e-15);
        EXPECT_NEAR(v.vel(t)[i], s.vel(t), 1e-14);
        EXPECT_NEAR(v.acc(t)[i], s.acc(t), 1e-13);
        if (i < 3) {
          EXPECT_NEAR(v3.pos(t)[i], s.pos(t), 1e-15);
        }
      }
    }
  }
}

TEST(Blend, LimitsRespectedWithRuleTiming) {  // T-B4, T-B5
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> Uv(0.2, 3.0), Ua(0.5, 10.0), U(-1, 1), Ud(-5, 5);
  for (int c = 0; c < 300; ++c) {
    for (BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
      const double vmax = Uv(rng), amax = Ua(rng);
      const double tau = tauScalar(vmax, amax, kind);
      const double B = Ud(rng), C = Ud(rng);
      const double vBB = vmax * U(rng);  // the previous segment obeyed the velocity limit
      const double T = segmentTimeScalar(B, C, vmax, tau);
      const auto s = ScalarBlendSegment::fromVelocities(kind, B, vBB, (C - B) / T, tau, T);
      const double lo = std::min(s.vBB, s.vCB), hi = std::max(s.vBB, s.vCB);
      for (int k = 0; k <= 400; ++k) {
        const double t = -tau + (T - tau + tau) * k / 400.0;
        EXPECT_LE(std::abs(s.vel(t)), vmax * (1 + 1e-12));
        EXPECT_LE(std::abs(s.acc(t)), amax * (1 + 1e-12));
        if (t <= tau) {
          EXPECT_GE(s.vel(t), lo - 1e-12);
          EXPECT_LE(s.vel(t), hi + 1e-12);
        }
      }
    }
  }
  // worst case: v_BB′ = y′max, v_CB = −y′max gives equality in the acceleration bound
  for (BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
    const double vmax = 1.3, amax = 4.0, tau = tauScalar(vmax, amax, kind);
    const auto s = ScalarBlendSegment::fromVelocities(kind, 0.0, vmax, -vmax, tau, 3 * tau);
    EXPECT_NEAR(std::abs(s.acc(0.0)), amax, 1e-12);
    EXPECT_NEAR(std::abs(s.vel(-tau)), vmax, 1e-12);
  }
}

TEST(Blend, PaulHFormEqualsQuartic) {  // T-B6
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> U(-2, 2), Ut(0.1, 0.7), Us(-1, 1);
  for (int c = 0; c < 200; ++c) {
    const double Bp = U(rng), B = U(rng), C = U(rng), tau = Ut(rng), T = 2.7 * tau;
    const auto s = ScalarBlendSegment::fromPoints(BlendKind::Quartic, Bp, B, C, tau, T);
    const double t = Us(rng) * tau;
    EXPECT_NEAR(paulQuarticPos(Bp, B, C, tau, T, t), s.pos(t), 1e-14);
  }
  VecX Bp = VecX::LinSpaced(3, -1, 1), B = VecX::LinSpaced(3, 0.5, 2), C = VecX::LinSpaced(3, 2, -2);
  const auto v = BlendSegmentX::fromPoints(BlendKind::Quartic, Bp, B, C, 0.3, 1.0);
  EXPECT_LT((paulQuarticPos<VecX>(Bp, B, C, 0.3, 1.0, 0.1) - v.pos(0.1)).norm(), 1e-14);
}

TEST(Blend, DuplicatedPointStopsAtRest) {  // T-B7, (4.22)–(4.23)
  for (BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
    const double vmax = 1.0, amax = 2.0, tau = tauScalar(vmax, amax, kind);
    const double B = 0.7, C = B;
    const double T = segmentTimeScalar(B, C, vmax, tau);
    EXPECT_EQ(T, 2 * tau);
    const auto s = ScalarBlendSegment::fromPoints(kind, 0.2, B, C, tau, T);
    EXPECT_NEAR(s.pos(tau), B, 1e-15);
    EXPECT_NEAR(s.vel(tau), 0.0, 1e-15);
    if (kind == BlendKind::Quartic) {
      EXPECT_NEAR(s.acc(tau), 0.0, 1e-12);
    }
    EXPECT_EQ(s.switchTime(), tau);  // the segment ends exactly at the stop
  }
}

TEST(Blend, RejectsBadTimes) {
  EXPECT_THROW(ScalarBlendSegment::fromPoints(BlendKind::Quartic, 0, 1, 2, 0.0, 1.0), Error);
  EXPECT_THROW(ScalarBlendSegment::fromPoints(BlendKind::Quartic, 0, 1, 2, -0.1, 1.0), Error);
  EXPECT_THROW(ScalarBlendSegment::fromPoints(BlendKind::Quartic, 0, 1, 2, 0.5, 0.9), Error);
  EXPECT_THROW(ScalarBlendSegment::fromPoints(BlendKind::Parabolic, 0, NAN, 2, 0.5, 1.0), Error);
  VecX a = VecX::Zero(2), b = VecX::Zero(3);
  EXPECT_THROW(BlendSegmentX::fromPoints(BlendKind::Quartic, a, b, b, 0.5, 1.0), Error);
}

// ---- Taylor's pursuit (§S3.4, T-B8) -----------------------------------------------------

TEST(Pursuit, CorrectedFormProperties) {
  const double tau = 0.4, T = 2.0, dt = 0.01;
  const double y0 = 0.0, B = 1.0, C = 3.0;  // the spec's pursuit run with the R1 times
  const auto run = pursuitScalar(y0, B, C, tau, T, dt);
  ASSERT_GE(run.t.size(), 3u);
  EXPECT_EQ(run.y.front(), y0);  // y(−τ) = B′
  for (size_t k = 0; k + 1 < run.t.size(); ++k) {
    const double t = run.t[k], d = run.t[k + 1] - t;
    const double Bk = pursuitTarget(B, C, tau, T, t);
    EXPECT_LE(std::abs(run.y[k + 1] - run.y[k]), d * std::abs(Bk - run.y[k]) / (T - t) + 1e-12);
  }
  EXPECT_NEAR(run.t.back(), T, 1e-12);
  EXPECT_NEAR(run.y.back(), pursuitTarget(B, C, tau, T, T - dt), 1e-12);  // y(T) = B_k(T−Δt)
  EXPECT_NEAR(run.y[run.y.size() - 2], 2.927, 5e-4);  // spec: ≈ 2.927 at the last sample < T
  // convergence to C as Δt → 0: |y(T) − C| = Δt·v_CB here
  const auto fine = pursuitScalar(y0, B, C, tau, T, dt / 10);
  EXPECT_LT(std::abs(fine.y.back() - C), std::abs(run.y.back() - C));
  EXPECT_NEAR(std::abs(fine.y.back() - C), dt / 10 * (C - B) / T, 1e-9);
}

TEST(Pursuit, BookLiteralFormDiverges) {
  // Erratum E2: with (C − y(t)) in (4.27) every step jumps by ≈ |C − B_k| instead of O(Δt), and
  // the error to the target grows (faster for smaller Δt) — the printed form is unusable.
  const double tau = 0.4, T = 2.0, y0 = 0.0, B = 1.0, C = 3.0;
  for (double dt : {0.01, 0.001}) {
    const auto lit = pursuitScalar(y0, B, C, tau, T, dt, PursuitForm::BookLiteral);
    const auto cor = pursuitScalar(y0, B, C, tau, T, dt, PursuitForm::Corrected);
    EXPECT_GT(std::abs(lit.y[1] - lit.y[0]), 1.9);   // ≈ |C − B_k(−τ)| = 2
    EXPECT_LT(std::abs(cor.y[1] - cor.y[0]), 0.5 * dt);
    // at mid-segment the literal error to B_k is huge and scales like 1/Δt
    const size_t mid = lit.t.size() / 2;
    const double Bk = pursuitTarget(B, C, tau, T, lit.t[mid]);
    EXPECT_GT(std::abs(lit.y[mid] - Bk), 0.5 / dt);
    EXPECT_LT(std::abs(cor.y[mid] - Bk), 2.0);  // first-order lag, bounded
  }
}

// Timing rules: τ (4.18)/(4.41)/(4.44) [FIX-E3], (4.55)/(4.87); T (4.19), §4.4.1, (4.56)/(4.88).
#include <gtest/gtest.h>

#include "trajkit/core/error.hpp"
#include "trajkit/planning/timing.hpp"

using namespace trajkit;

TEST(Timing, TauFactorsFollowErratumE3) {
  EXPECT_EQ(tauFactor(BlendKind::Parabolic), 1.0);  // (4.18)
  EXPECT_EQ(tauFactor(BlendKind::Quartic), 1.5);    // (4.41)
  EXPECT_DOUBLE_EQ(tauScalar(2.0, 8.0, BlendKind::Parabolic), 0.25);
  EXPECT_DOUBLE_EQ(tauScalar(2.0, 8.0, BlendKind::Quartic), 0.375);
}

TEST(Timing, TauJointR2) {
  VecX qd(2), qdd(2);
  qd << 1.0, 1.5;
  qdd << 4, 6;
  EXPECT_DOUBLE_EQ(tauJoint(qd, qdd, BlendKind::Quartic), 0.375);  // R2: 1.5·max(0.25, 0.25)
  EXPECT_DOUBLE_EQ(tauJoint(qd, qdd, BlendKind::Parabolic), 0.25);
  EXPECT_DOUBLE_EQ(tauJoint(qd, qdd, BlendKind::Parabolic, 1.5), 0.375);  // the book's factor
  qdd << 4, 3;  // joint 2 ratio 0.5 dominates
  EXPECT_DOUBLE_EQ(tauJoint(qd, qdd, BlendKind::Quartic), 0.75);
}

TEST(Timing, TauJointRejectsBadLimitsNamingTheJoint) {
  VecX qd(3), qdd(3);
  qd << 1, 0, 1;
  qdd << 1, 1, 1;
  try {
    tauJoint(qd, qdd, BlendKind::Quartic);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_EQ(e.where().key, "qd_max[1]");
  }
  qd << 1, 1, 1;
  qdd << 1, 1, -2;
  try {
    tauJoint(qd, qdd, BlendKind::Quartic);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().key, "qdd_max[2]");
  }
  EXPECT_THROW(tauJoint(qd, VecX::Ones(2), BlendKind::Quartic), Error);
  EXPECT_THROW(tauJoint(VecX::Ones(3), VecX::Ones(3), BlendKind::Quartic, 0.0), Error);
}

TEST(Timing, SegmentTimes) {
  EXPECT_DOUBLE_EQ(segmentTimeScalar(3, -2, 2.5, 0.4), 2.0);     // (4.19): 5/2.5
  EXPECT_DOUBLE_EQ(segmentTimeScalar(3, 3.1, 2.5, 0.4), 0.8);    // ≥ 2τ
  EXPECT_DOUBLE_EQ(segmentTimeScalar(3, -2, 2.5, 0.4, 3.0), 3.0);  // T_min
  VecX qB(2), qC(2), qd(2);
  qB << 1.0, 0.5;
  qC << 1.2, -0.8;
  qd << 1.0, 1.5;
  int critical = -5;
  EXPECT_NEAR(segmentTimeJoint(qB, qC, qd, 0.375, 0, &critical), 1.3 / 1.5, 1e-15);  // R2 seg 1
  EXPECT_EQ(critical, 1);
  EXPECT_DOUBLE_EQ(segmentTimeJoint(qB, qB, qd, 0.375, 0, &critical), 0.75);  // = 2τ
  EXPECT_EQ(critical, -1);
  EXPECT_DOUBLE_EQ(segmentTimeJoint(qB, qC, qd, 0.375, 2.0, &critical), 2.0);
  EXPECT_EQ(critical, -1);
}

TEST(Timing, CartesianRules) {
  // (4.55) and (4.87): τ = c·max{v/a, ω/ε}
  EXPECT_DOUBLE_EQ(tauCartesian(0.5, 2.0, 1.0, 2.0, BlendKind::Parabolic), 0.5);
  EXPECT_DOUBLE_EQ(tauCartesian(0.5, 2.0, 1.0, 2.0, BlendKind::Quartic), 0.75);
  // (4.56)/(4.88) corrected: ‖p_C − p_B‖/v_max, |β|/ω_max, 2τ
  EXPECT_DOUBLE_EQ(segmentTimeCartesian(1.0, 0.2, 0.5, 1.0, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(segmentTimeCartesian(0.1, 3.0, 0.5, 1.0, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(segmentTimeCartesian(0.1, -0.2, 0.5, 1.0, 0.5), 1.0);
  EXPECT_THROW(segmentTimeCartesian(0.1, 0.2, 0.0, 1.0, 0.5), Error);
}

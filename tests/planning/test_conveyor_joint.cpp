// §4.4.2 joint-space planning with a moving conveyor: T-J5 (corrected vs book policy, E4),
// T-J6 (arrival exactness), T-J7 (stopped conveyor = §4.4.1), velocity check and derating.
// Test robot: planar 2R arm, l₁ = 1, l₂ = 0.8, one elbow branch, exact FK and IK.
#include <gtest/gtest.h>

#include <cmath>

#include "trajkit/core/error.hpp"
#include "trajkit/planning/conveyor_joint.hpp"
#include "trajkit/planning/joint_planner.hpp"
#include "trajkit/planning/trajectory.hpp"

using namespace trajkit;

namespace {

constexpr double l1 = 1.0, l2 = 0.8;

Eigen::Vector2d fk2r(const VecX& q) {
  return {l1 * std::cos(q[0]) + l2 * std::cos(q[0] + q[1]),
          l1 * std::sin(q[0]) + l2 * std::sin(q[0] + q[1])};
}

VecX ik2r(const Eigen::Vector2d& p) {
  const double c2 = (p.squaredNorm() - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  if (std::abs(c2) > 1) return VecX::Constant(2, NAN);  // unreachable: the planner must object
  const double s2 = -std::sqrt(1 - c2 * c2);              // one fixed elbow branch
  VecX q(2);
  q[1] = std::atan2(s2, c2);
  q[0] = std::atan2(p.y(), p.x()) - std::atan2(l2 * s2, l1 + l2 * c2);
  return q;
}

/// The goal points ride on a belt moving along e: p_i(s) = p_i(0) + s·e
/// (COORD(s)·POS·TOOL⁻¹ reduced to the TCP position of the planar arm).
struct Belt {
  std::vector<Eigen::Vector2d> points{{1.3, 0.5}, {1.5, 0.15}, {1.1, 0.75}, {1.4, 0.35}};
  Eigen::Vector2d e{-1.0, 0.0};
  Eigen::Vector2d target(int via, double s) const { return points[via] + s * e; }
};

ConveyorJointInput beltInput(const Belt& belt, const ConveyorSignal& sig, ConveyorJointPolicy pol) {
  ConveyorJointInput in;
  in.q_start = ik2r({1.2, 0.2});
  in.via_count = static_cast<int>(belt.points.size());
  in.goal = [belt](int via, double s, const VecX&) { return ik2r(belt.target(via, s)); };
  in.conveyor = sig;
  in.qd_max = VecX::Constant(2, 0);
  in.qd_max << 1.0, 1.5;
  in.qdd_max = VecX::Constant(2, 0);
  in.qdd_max << 4, 6;
  in.blend = BlendKind::Quartic;
  in.policy = pol;
  return in;
}

struct SwitchJump {
  VecX dq, dqd, dqdd;
  VecX kOld;
};

/// Jumps (new − old) of q, q̇, q̈ at every replanning, evaluated on the continuous-time
/// segment functions (old segment at relative T−τ, new one at −τ).
std::vector<SwitchJump> switchJumps(const ConveyorJointPlan& plan, const ConveyorSignal& sig) {
  std::vector<SwitchJump> out;
  const auto& segs = plan.trajectory.segments();
  for (size_t j = 1; j < segs.size(); ++j) {
    const auto& o = segs[j - 1];
    const auto& n = segs[j];
    const double ts = n.start;
    const double tau = n.plan.tau;
    const ConveyorState c = sig(ts);
    const VecX qo = o.plan.pos(o.plan.T - tau) + o.k * (c.s - o.s1);
    const VecX qn = n.plan.pos(-tau) + n.k * (c.s - n.s1);
    const VecX vo = o.plan.vel(o.plan.T - tau) + o.k * c.sd;
    const VecX vn = n.plan.vel(-tau) + n.k * c.sd;
    const VecX ao = o.plan.acc(o.plan.T - tau) + o.k * c.sdd;
    const VecX an = n.plan.acc(-tau) + n.k * c.sdd;
    out.push_back({qn - qo, vn - vo, an - ao, o.k});
  }
  return out;
}

}  // namespace

TEST(ConveyorJoint, CorrectedPolicyIsVelocityContinuous) {  // T-J5, S10
  const Belt belt;
  const ConveyorSignal sig = conveyorProfile(0.0, 0.25);
  const ConveyorJointPlan plan = planConveyorJoint(beltInput(belt, sig, ConveyorJointPolicy::Corrected));
  ASSERT_EQ(plan.segments.size(), belt.points.size() + 1);
  const auto jumps = switchJumps(plan, sig);
  double kSeen = 0;
  for (const auto& j : jumps) {
    EXPECT_LT(j.dq.cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT(j.dqd.cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT(j.dqdd.cwiseAbs().maxCoeff(), 1e-9);  // quartic + constant speed: C² as well
    kSeen = std::max(kSeen, j.kOld.norm());
  }
  EXPECT_GT(kSeen, 0.1);  // the conveyor term is really active
  // the first segment starts at rest even though the belt moves
  EXPECT_LT(plan.trajectory.velocity(0.0).norm(), 1e-12);
  // one-sided finite differences on the Trajectory agree (1e-7 step)
  const double h = 1e-7;
  for (const auto& s : plan.trajectory.segments()) {
    if (s.start <= 0) continue;
    const VecX qm = plan.trajectory.position(s.start - h), q0 = plan.trajectory.position(s.start),
               qp = plan.trajectory.position(s.start + h);
    EXPECT_LT(((qp - q0) / h - (q0 - qm) / h).cwiseAbs().maxCoeff(), 1e-5);
  }
}

TEST(ConveyorJoint, BookPolicyJumpsByKOldTimesSpeed) {  // T-J5 regression documenting E4
  const Belt belt;
  const double sd = 0.25;
  const ConveyorSignal sig = conveyorProfile(0.0, sd);
  const ConveyorJointPlan plan = planConveyorJoint(beltInput(belt, sig, ConveyorJointPolicy::Book));
  const auto jumps = switchJumps(plan, sig);
  double biggest = 0;
  for (const auto& j : jumps) {
    EXPECT_LT(j.dq.cwiseAbs().maxCoeff(), 1e-12);  // position stays continuous
    // Δq̇ = −k_old·ṡ + k(ṡ − (ŝ₀ − s₁)/τ), and ŝ₀ − s₁ = τṡ for the exact estimate
    EXPECT_LT((j.dqd + j.kOld * sd).cwiseAbs().maxCoeff(), 1e-9);
    biggest = std::max(biggest, j.dqd.norm());
  }
  EXPECT_GT(biggest, 0.05);  // the book's step 1 really jumps
  RecordProperty("book_max_velocity_jump", std::to_string(biggest));
}

TEST(ConveyorJoint, ArrivalIsExactWhenThePredictionHolds) {  // T-J6
  const Belt belt;
  for (auto pol : {ConveyorJointPolicy::Corrected, ConveyorJointPolicy::Book}) {
    const ConveyorSignal sig = conveyorProfile(0.05, 0.25);
    const ConveyorJointPlan plan = planConveyorJoint(beltInput(belt, sig, pol));
    const auto& segs = plan.trajectory.segments();
    for (size_t j = 0; j < segs.size(); ++j) {
      const auto& s = segs[j];
      const double T = s.plan.T, tAbs = s.start + s.plan.tau + T;  // relative time T
      const VecX q = s.plan.pos(T) + s.k * (sig(tAbs).s - s.s1);
      const int via = plan.segments[j].via_index;
      EXPECT_LT((fk2r(q) - belt.target(via, sig(tAbs).s)).norm(), 1e-12) << "segment " << j;
    }
  }
}

TEST(ConveyorJoint, StoppedConveyorEqualsStationaryPlanner) {  // T-J7
  const Belt belt;
  const ConveyorSignal sig = conveyorProfile(0.3, 0.0);
  ConveyorJointInput cin = beltInput(belt, sig, ConveyorJointPolicy::Corrected);
  cin.exact = {false, true, false, false};  // via point 1 passed exactly (4.22)
  const ConveyorJointPlan cp = planConveyorJoint(cin);
  ASSERT_EQ(cp.segments.size(), belt.points.size() + 2);
  EXPECT_EQ(cp.segments[2].via_index, 1);  // the stop copy of via point 1
  JointPlannerInput jin;
  jin.q_start = cin.q_start;
  for (int i = 0; i < cin.via_count; ++i) {
    JointViaPoint v;
    v.q = ik2r(belt.target(i, 0.3));
    v.exact = cin.exact[i];
    jin.via.push_back(v);
  }
  jin.qd_max = cin.qd_max;
  jin.qdd_max = cin.qdd_max;
  jin.blend = cin.blend;
  const JointPlan jp = planJoint(jin);
  ASSERT_EQ(cp.trajectory.segments().size(), jp.trajectory.segments().size());
  for (size_t j = 0; j < jp.trajectory.segments().size(); ++j) {
    const auto& a = cp.trajectory.segments()[j];
    const auto& b = jp.trajectory.segments()[j];
    EXPECT_EQ(a.k.norm(), 0.0);
    EXPECT_EQ(a.start, b.start);
    EXPECT_EQ(a.plan.T, b.plan.T);
    EXPECT_EQ((a.plan.B - b.plan.B).norm(), 0.0);
    EXPECT_EQ((a.plan.vBB - b.plan.vBB).norm(), 0.0);
    EXPECT_EQ((a.plan.vCB - b.plan.vCB).norm(), 0.0);
  }
  for (double t = 0; t <= jp.duration; t += 0.01)
    EXPECT_EQ((cp.trajectory.position(t) - jp.trajectory.position(t)).norm(), 0.0);
}

TEST(ConveyorJoint, ConveyorStopsMidwayTheGuardDropsK) {
  const Belt belt;
  // an abrupt stop at t = 1.5 s (the belt is held by its brake)
  const ConveyorSignal sig = [](double t) {
    return t < 1.5 ? ConveyorState{0.25 * t, 0.25, 0.0} : ConveyorState{0.25 * 1.5, 0.0, 0.0};
  };
  const ConveyorJointPlan plan = planConveyorJoint(beltInput(belt, sig, ConveyorJointPolicy::Corrected));
  bool sawMoving = false, sawStopped = false;
  for (const auto& r : plan.segments) {
    if (r.start > 1.5 + 0.01) {  // estimator window lies after the stop
      EXPECT_EQ(r.k.norm(), 0.0);
      EXPECT_EQ(r.sd_est, 0.0);
      sawStopped = true;
    } else if (r.start < 1.5 - 0.01 && r.start > 0) {
      EXPECT_GT(r.k.norm(), 0.0);
      sawMoving = true;
    }
  }
  EXPECT_TRUE(sawMoving);
  EXPECT_TRUE(sawStopped);
  // the final point is held where the (stopped) belt put it
  const VecX qEnd = plan.trajectory.position(plan.duration + 1.0);
  EXPECT_LT((fk2r(qEnd) - belt.target(3, 0.25 * 1.5)).norm(), 1e-12);
}

TEST(ConveyorJoint, VelocityCheckAndDerating) {
  const Belt belt;
  const ConveyorSignal sig = conveyorProfile(0.0, 0.25);
  ConveyorJointInput in = beltInput(belt, sig, ConveyorJointPolicy::Corrected);
  const ConveyorJointPlan p1 = planConveyorJoint(in);
  // the reported ratio is the sampled max |q̇_i|/q′max_i
  VecX ratio = VecX::Zero(2);
  for (double t = 0; t <= p1.duration; t += 0.0005)
    ratio = ratio.cwiseMax(p1.trajectory.velocity(t).cwiseAbs().cwiseQuotient(in.qd_max));
  EXPECT_NEAR(p1.velocity_ratio.maxCoeff(), ratio.maxCoeff(), 1e-3);
  EXPECT_EQ(p1.velocity_limit_exceeded, p1.velocity_ratio.maxCoeff() > 1 + 1e-9);
  in.velocity_derating = 0.5;
  const ConveyorJointPlan p2 = planConveyorJoint(in);
  EXPECT_GT(p2.duration, p1.duration);
  EXPECT_LT(p2.velocity_ratio.maxCoeff(), p1.velocity_ratio.maxCoeff());
}

TEST(ConveyorJoint, BadInputs) {
  const Belt belt;
  const ConveyorSignal sig = conveyorProfile(0.0, 0.25);
  ConveyorJointInput in = beltInput(belt, sig, ConveyorJointPolicy::Corrected);
  in.qd_max[0] = -1;
  EXPECT_THROW(planConveyorJoint(in), Error);
  in = beltInput(belt, sig, ConveyorJointPolicy::Corrected);
  in.velocity_derating = 0;
  EXPECT_THROW(planConveyorJoint(in), Error);
  in = beltInput(belt, sig, ConveyorJointPolicy::Corrected);
  in.goal = nullptr;
  EXPECT_THROW(planConveyorJoint(in), Error);
  // an unreachable goal is a numerical failure naming the via point
  Belt far = belt;
  far.points[2] = {3.0, 0.0};
  in = beltInput(far, sig, ConveyorJointPolicy::Corrected);
  in.labels = {"A", "B", "MOVE", "D"};
  try {
    planConveyorJoint(in);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Numerical);
    EXPECT_NE(e.message().find("via point 2 ('MOVE')"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().key, "via[2]");
  }
  EXPECT_THROW(conveyorTable({{0.0, 0.0}, {0.0, 1.0}}), Error);
  EXPECT_THROW(conveyorTable({{0.0, 0.0}}), Error);
}

TEST(ConveyorJoint, TableSignalAndRampProfile) {
  const ConveyorSignal tab = conveyorTable({{0.0, 0.0}, {1.0, 0.2}, {2.0, 0.2}});
  EXPECT_DOUBLE_EQ(tab(0.5).s, 0.1);
  EXPECT_DOUBLE_EQ(tab(0.5).sd, 0.2);
  EXPECT_DOUBLE_EQ(tab(1.5).sd, 0.0);
  EXPECT_DOUBLE_EQ(tab(-1.0).s, 0.0);
  EXPECT_DOUBLE_EQ(tab(9.0).s, 0.2);
  // an accelerating belt: the backward-difference estimate lags, so the corrected policy is
  // continuous only up to O(s̈·Δ) at the switches — far below the book policy's jumps
  const Belt belt;
  const ConveyorSignal ramp = conveyorProfile(0.0, 0.1, 0.1);
  const auto cor = switchJumps(planConveyorJoint(beltInput(belt, ramp, ConveyorJointPolicy::Corrected)), ramp);
  const auto book = switchJumps(planConveyorJoint(beltInput(belt, ramp, ConveyorJointPolicy::Book)), ramp);
  double jc = 0, jb = 0;
  for (const auto& j : cor) jc = std::max(jc, j.dqd.norm());
  for (const auto& j : book) jb = std::max(jb, j.dqd.norm());
  EXPECT_LT(jc, 0.01);
  EXPECT_GT(jb, 10 * jc);
}

// §4.4.1 joint-space planner: reference case R2, T-J1 … T-J4, randomised limit checks,
// passing distances, exact passage, prescribed times and bad inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "trajkit/core/error.hpp"
#include "trajkit/planning/joint_planner.hpp"
#include "trajkit/planning/timing.hpp"

using namespace trajkit;

namespace {

VecX v2(double a, double b) {
  VecX v(2);
  v << a, b;
  return v;
}

JointPlannerInput r2Input(BlendKind kind = BlendKind::Quartic) {
  JointPlannerInput in;
  in.q_start = v2(0, 0);
  in.via.resize(3);
  in.via[0].q = v2(1.0, 0.5);
  in.via[1].q = v2(1.2, -0.8);
  in.via[2].q = v2(0.3, -0.2);
  in.qd_max = v2(1.0, 1.5);
  in.qdd_max = v2(4, 6);
  in.blend = kind;
  return in;
}

void expectVecNear(const VecX& a, const VecX& b, double tol, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), tol) << what << "\n got " << a.transpose()
                                                << "\n want " << b.transpose();
}

/// Random via-point problem: dof joints, m via points, random limits, random exact flags.
JointPlannerInput randomInput(std::mt19937& rng, BlendKind kind) {
  std::uniform_int_distribution<int> Ud(1, 6), Um(1, 6), Ub(0, 4);
  std::uniform_real_distribution<double> Uq(-2, 2), Uv(0.2, 3.0), Ua(0.5, 20.0);
  const int n = Ud(rng), m = Um(rng);
  JointPlannerInput in;
  in.blend = kind;
  in.q_start = VecX::NullaryExpr(n, [&](Eigen::Index) { return Uq(rng); });
  in.qd_max = VecX::NullaryExpr(n, [&](Eigen::Index) { return Uv(rng); });
  in.qdd_max = VecX::NullaryExpr(n, [&](Eigen::Index) { return Ua(rng); });
  for (int i = 0; i < m; ++i) {
    JointViaPoint v;
    v.q = VecX::NullaryExpr(n, [&](Eigen::Index) { return Uq(rng); });
    if (i > 0 && Ub(rng) == 0) v.q = in.via.back().q;  // a repeated point: C = B
    v.exact = Ub(rng) == 0;
    in.via.push_back(v);
  }
  return in;
}

}  // namespace

TEST(JointPlanner, ReferenceCaseR2) {
  const JointPlan plan = planJoint(r2Input());
  ASSERT_EQ(plan.status, JointPlanStatus::Ok);
  EXPECT_DOUBLE_EQ(plan.tau, 0.375);
  ASSERT_EQ(plan.segment_times.size(), 4u);
  const auto& segs = plan.trajectory.segments();
  const double T1 = 1.3 / 1.5;
  const double starts[] = {0, 1.0, 1.8666667, 2.7666667};
  const double Ts[] = {1.0, 0.8666667, 0.9, 0.75};
  const VecX Bp[] = {v2(0, 0), v2(0.625, 0.3125), v2(1.1134615, -0.2375), v2(0.675, -0.45)};
  const VecX B[] = {v2(0, 0), v2(1.0, 0.5), v2(1.2, -0.8), v2(0.3, -0.2)};
  const VecX C[] = {v2(1.0, 0.5), v2(1.2, -0.8), v2(0.3, -0.2), v2(0.3, -0.2)};
  const VecX vBB[] = {v2(0, 0), v2(1.0, 0.5), v2(0.2307692, -1.5), v2(-1.0, 0.6666667)};
  const VecX vCB[] = {v2(1.0, 0.5), v2(0.2307692, -1.5), v2(-1.0, 0.6666667), v2(0, 0)};
  const VecX dev[] = {v2(0.0703125, 0.03515625), v2(-0.0540865, -0.140625),
                      v2(-0.0865385, 0.1523438), v2(0.0703125, -0.046875)};
  for (int j = 0; j < 4; ++j) {
    const std::string w = "segment " + std::to_string(j);
    EXPECT_NEAR(plan.segment_starts[j], starts[j], 5e-8) << w;
    EXPECT_NEAR(segs[j].start, starts[j], 5e-8) << w;
    EXPECT_NEAR(plan.segment_times[j], Ts[j], 5e-8) << w;
    expectVecNear(segs[j].plan.Bprime(), Bp[j], 5e-8, w + " B'");
    expectVecNear(segs[j].plan.B, B[j], 1e-15, w + " B");
    expectVecNear(segs[j].plan.C(), C[j], 1e-14, w + " C");
    expectVecNear(segs[j].plan.vBB, vBB[j], 5e-8, w + " vBB'");
    expectVecNear(segs[j].plan.vCB, vCB[j], 5e-8, w + " vCB");
    expectVecNear(plan.via_reports[j].deviation, dev[j], 5e-8, w + " q(0)-qB");
    // the q(0) − q_B column equals (3/16)(v_CB − v_BB′)τ, and the trajectory agrees
    expectVecNear(plan.via_reports[j].deviation,
                  (3.0 / 16.0) * (segs[j].plan.vCB - segs[j].plan.vBB) * 0.375, 1e-15, w);
    expectVecNear(plan.trajectory.position(segs[j].start + 0.375) - B[j],
                  plan.via_reports[j].deviation, 1e-14, w);
  }
  // exact values where they are short to write
  EXPECT_NEAR(plan.segment_times[1], T1, 1e-15);
  EXPECT_EQ(plan.critical_joint[1], 1);  // joint 2 (index 1) is critical in segment 1
  EXPECT_EQ(plan.critical_joint[3], -1);  // the stop copy: T = 2τ
  EXPECT_NEAR(plan.duration, 3.5166667, 5e-8);
  // stops exactly at (0.3, −0.2), at rest, and holds
  expectVecNear(plan.trajectory.position(plan.duration), v2(0.3, -0.2), 1e-15, "stop");
  expectVecNear(plan.trajectory.velocity(plan.duration), v2(0, 0), 1e-15, "stop velocity");
  expectVecNear(plan.trajectory.acceleration(plan.duration), v2(0, 0), 1e-13, "stop acc");
  expectVecNear(plan.trajectory.position(plan.duration + 5), v2(0.3, -0.2), 1e-15, "hold");
  expectVecNear(plan.trajectory.velocity(plan.duration + 5), v2(0, 0), 0, "hold velocity");
  // the reported maxima equal the analytic ones and respect the limits
  EXPECT_NEAR(plan.max_velocity[0], 1.0, 1e-15);
  EXPECT_NEAR(plan.max_velocity[1], 1.5, 1e-15);
  EXPECT_LE(plan.max_acceleration[0], 4 * (1 + 1e-12));
  EXPECT_LE(plan.max_acceleration[1], 6 * (1 + 1e-12));
}

TEST(JointPlanner, SwitchContinuityExact) {  // T-J1
  for (BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
    const JointPlan plan = planJoint(r2Input(kind));
    const auto& segs = plan.trajectory.segments();
    for (size_t j = 1; j < segs.size(); ++j) {
      const auto& o = segs[j - 1].plan;
      const auto& nw = segs[j].plan;
      expectVecNear(nw.pos(-nw.tau), o.pos(o.T - o.tau), 1e-15, "position at switch");
      expectVecNear(nw.vBB, o.vCB, 1e-12, "v_BB' = v_CB,old");
      expectVecNear(nw.vel(-nw.tau), o.vel(o.T - o.tau), 1e-12, "velocity at switch");
      if (kind == BlendKind::Quartic) {
        expectVecNear(nw.acc(-nw.tau), VecX::Zero(2), 1e-12, "acc new");
        expectVecNear(o.acc(o.T - o.tau), VecX::Zero(2), 1e-12, "acc old");
      }
    }
  }
}

TEST(JointPlanner, OneSidedContinuityAtEveryBoundary) {  // S10 / S13 jump definition
  const double h = 1e-7;
  for (BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
    const JointPlan plan = planJoint(r2Input(kind));
    const Trajectory& tr = plan.trajectory;
    std::vector<double> bounds;
    for (const auto& s : tr.segments()) {
      bounds.push_back(s.start);                      // switch (relative −τ)
      bounds.push_back(s.start + 2 * plan.tau);       // end of blend (relative +τ)
    }
    for (double tb : bounds) {
      if (tb <= tr.startTime() || tb >= tr.endTime()) continue;
      const VecX qm = tr.position(tb - h), q0 = tr.position(tb), qp = tr.position(tb + h);
      expectVecNear(qp, qm, 1e-6, "position jump");
      const VecX vl = (q0 - qm) / h, vr = (qp - q0) / h;
      expectVecNear(vr, vl, 1e-5, "velocity jump (one-sided FD)");
      expectVecNear(tr.velocity(tb + h), tr.velocity(tb - h), 1e-5, "velocity jump");
      const VecX aj = tr.acceleration(tb + h) - tr.acceleration(tb - h);
      if (kind == BlendKind::Quartic) {
        expectVecNear(aj, VecX::Zero(2), 1e-5, "acceleration jump");
      }
    }
  }
}

TEST(JointPlanner, RandomisedLimitsCoordinationStraightnessAndStop) {  // T-J2 … T-J4
  std::mt19937 rng(2024);
  for (int c = 0; c < 120; ++c) {
    for (BlendKind kind : {BlendKind::Parabolic, BlendKind::Quartic}) {
      const JointPlannerInput in = randomInput(rng, kind);
      const JointPlan plan = planJoint(in);
      const Trajectory& tr = plan.trajectory;
      const int n = tr.dof();
      const double tau = plan.tau;
      EXPECT_DOUBLE_EQ(tau, tauJoint(in.qd_max, in.qdd_max, kind));
      // limits never exceeded (dense sampling) and the reported maxima are the true ones
      VecX vs = VecX::Zero(n), as = VecX::Zero(n);
      const int K = 3000;
      for (int k = 0; k <= K; ++k) {
        const JointState st = tr.state(tr.endTime() * k / K);
        vs = vs.cwiseMax(st.qd.cwiseAbs());
        as = as.cwiseMax(st.qdd.cwiseAbs());
      }
      for (int i = 0; i < n; ++i) {
        EXPECT_LE(vs[i], in.qd_max[i] * (1 + 1e-12));
        EXPECT_LE(as[i], in.qdd_max[i] * (1 + 1e-12));
        EXPECT_LE(plan.max_velocity[i], in.qd_max[i] * (1 + 1e-12));
        EXPECT_LE(plan.max_acceleration[i], in.qdd_max[i] * (1 + 1e-12));
        EXPECT_GE(plan.max_velocity[i], vs[i] - 1e-12);
        EXPECT_GE(plan.max_acceleration[i], as[i] - 1e-12);
      }
      const auto& segs = tr.segments();
      for (size_t j = 0; j < segs.size(); ++j) {
        const auto& p = segs[j].plan;
        const VecX qB = p.B, qC = p.C();
        // T-J2: T = max(max_i |Δq_i|/q′max_i, 2τ); the critical joint runs at q′max
        double Trule = 0;
        for (int i = 0; i < n; ++i) Trule = std::max(Trule, std::abs(qC[i] - qB[i]) / in.qd_max[i]);
        EXPECT_NEAR(p.T, std::max(Trule, 2 * tau), 1e-12 * std::max(1.0, p.T));
        if (p.T > 2 * tau * (1 + 1e-12)) {
          const int cj = plan.critical_joint[j];
          ASSERT_GE(cj, 0);
          EXPECT_NEAR(std::abs(p.vCB[cj]), in.qd_max[cj], 1e-12);
        }
        // T-J3: straight in joint space on [τ, T−τ]: on the segment q_B → q_C
        for (int k = 0; k <= 10; ++k) {
          const double t = tau + (p.T - 2 * tau) * k / 10.0;
          const VecX q = tr.position(segs[j].start + tau + t);
          const double lambda = t / p.T;
          expectVecNear(q, qB + lambda * (qC - qB), 1e-12, "straight part");
          EXPECT_GE(lambda, 0.0);
          EXPECT_LE(lambda, 1.0);
        }
        // passing distances: nominal = ‖deviation‖, min ≤ nominal and = brute-force min
        const ViaPointReport& r = plan.via_reports[j];
        const double c4 = kind == BlendKind::Parabolic ? 0.25 : 3.0 / 16.0;
        EXPECT_NEAR(r.distance_nominal, c4 * tau * (p.vCB - p.vBB).norm(), 1e-12);
        double brute = 1e300;
        for (int k = 0; k <= 4000; ++k) brute = std::min(brute, (p.pos(-tau + 2 * tau * k / 4000.0) - qB).norm());
        EXPECT_LE(r.distance_min, r.distance_nominal + 1e-15);
        EXPECT_LE(r.distance_min, brute + 1e-13);
        // the grid resolves the minimum only to (speed × grid step)
        const double grid = std::max(p.vBB.norm(), p.vCB.norm()) * 2 * tau / 4000.0;
        EXPECT_GE(r.distance_min, brute - grid - 1e-12);
      }
      // T-J4: first state is q_start at rest; first blend collinear with q_start → q_C
      expectVecNear(tr.position(0), in.q_start, 1e-15, "start");  // up to the last bit
      expectVecNear(tr.velocity(0), VecX::Zero(n), 1e-15, "start velocity");
      const VecX d0 = segs[0].plan.C() - in.q_start;
      for (double t : {-0.5 * tau, 0.0, 0.5 * tau, tau}) {
        const VecX e = segs[0].plan.pos(t) - in.q_start;
        if (d0.norm() > 0) {
          EXPECT_NEAR((e - e.dot(d0) / d0.squaredNorm() * d0).norm(), 0.0, 1e-13);
        } else {
          EXPECT_EQ(e.norm(), 0.0);
        }
      }
      // the final point is reached exactly with zero velocity (and acceleration) and held
      const VecX qf = in.via.back().q;
      expectVecNear(tr.position(tr.endTime()), qf, 1e-13, "final point");
      expectVecNear(tr.velocity(tr.endTime()), VecX::Zero(n), 1e-13, "final velocity");
      expectVecNear(tr.position(tr.endTime() + 1), qf, 1e-13, "hold");
      // exact via points: the robot stops on them (the stop copy ends at rest on q)
      for (size_t j = 0; j < segs.size(); ++j) {
        if (!plan.segment_stops[j]) continue;
        const int vi = plan.segment_goal[j];
        EXPECT_EQ(segs[j].plan.T, 2 * tau);
        expectVecNear(segs[j].plan.pos(tau), in.via[vi].q, 1e-13, "exact via point");
        expectVecNear(segs[j].plan.vel(tau), VecX::Zero(n), 1e-13, "exact via at rest");
        // the passage distance of the stop copy (B of the next unit) is 0
        if (j + 1 < segs.size()) {
          EXPECT_TRUE(plan.via_reports[j + 1].duplicate);
          EXPECT_EQ(plan.via_reports[j + 1].via_index, vi);
          EXPECT_LT(plan.via_reports[j + 1].distance_min, 1e-12);
        }
      }
    }
  }
}

TEST(JointPlanner, ExactViaPointIsDuplicated) {
  JointPlannerInput in = r2Input();
  in.via[1].exact = true;
  in.via[1].label = "MOVE";
  const JointPlan plan = planJoint(in);
  ASSERT_EQ(plan.segment_times.size(), 5u);
  EXPECT_DOUBLE_EQ(plan.segment_times[2], 2 * plan.tau);
  const auto& s2 = plan.trajectory.segments()[2];
  const auto& s3 = plan.trajectory.segments()[3];
  expectVecNear(s2.plan.pos(plan.tau), in.via[1].q, 1e-15, "stop on the exact point");
  expectVecNear(s3.plan.Bprime(), in.via[1].q, 1e-15, "restart from it");
  expectVecNear(s3.plan.vBB, VecX::Zero(2), 1e-15, "restart at rest");
  EXPECT_TRUE(plan.segment_stops[2]);
  EXPECT_EQ(plan.segment_goal[2], 1);
  EXPECT_TRUE(plan.via_reports[3].duplicate);  // B of unit 3 is the stop copy
  EXPECT_EQ(plan.via_reports[3].via_index, 1);
  EXPECT_LT(plan.via_reports[3].distance_min, 1e-15);  // passed exactly
}

TEST(JointPlanner, MinimumAndPrescribedTimes) {
  JointPlannerInput in = r2Input();
  in.via[0].T_min = 1.5;
  in.via[1].duration = 2.0;
  JointPlan plan = planJoint(in);
  EXPECT_DOUBLE_EQ(plan.segment_times[0], 1.5);
  EXPECT_DOUBLE_EQ(plan.segment_times[1], 2.0);
  EXPECT_NEAR(plan.segment_times[2], 0.9, 1e-15);
  // absolute passage times: T := time − previous passage; nominal passage = time + τ
  in = r2Input();
  in.via[0].time = 1.2;
  in.via[1].time = 2.5;
  in.via[2].time = 4.0;
  plan = planJoint(in);
  EXPECT_NEAR(plan.segment_times[0], 1.2, 1e-15);
  EXPECT_NEAR(plan.segment_times[1], 1.3, 1e-15);
  EXPECT_NEAR(plan.segment_times[2], 1.5, 1e-15);
  EXPECT_NEAR(plan.via_reports[3].nominal_time, 4.0 + plan.tau, 1e-15);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(plan.critical_joint[j], -1);
}

TEST(JointPlanner, BadInputsNameTheViaPoint) {
  auto expectError = [](const JointPlannerInput& in, ErrorKind kind, const std::string& key,
                        const std::string& fragment, JointPlanStatus status, int via) {
    try {
      planJoint(in);
      ADD_FAILURE() << "no error for " << key;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), kind) << e.what();
      EXPECT_EQ(e.where().key, key) << e.what();
      EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
    }
    const JointPlan p = tryPlanJoint(in);
    EXPECT_EQ(p.status, status) << p.message;
    EXPECT_EQ(p.failed_via, via);
    EXPECT_TRUE(p.trajectory.empty());
    EXPECT_FALSE(p.message.empty());
  };
  JointPlannerInput in = r2Input();
  in.qd_max[1] = 0;
  expectError(in, ErrorKind::BadInput, "qd_max[1]", "qd_max[1]", JointPlanStatus::InvalidInput, -1);
  in = r2Input();
  in.qdd_max[0] = -3;
  expectError(in, ErrorKind::BadInput, "qdd_max[0]", "positive", JointPlanStatus::InvalidInput, -1);
  in = r2Input();
  in.qd_max = VecX::Ones(3);
  expectError(in, ErrorKind::BadInput, "qd_max", "expected 2", JointPlanStatus::InvalidInput, -1);
  in = r2Input();
  in.via[2].q = VecX::Ones(3);
  expectError(in, ErrorKind::BadInput, "via[2].q", "via point 2", JointPlanStatus::InvalidInput, 2);
  in = r2Input();
  in.via[1].q[0] = NAN;
  expectError(in, ErrorKind::BadInput, "via[1].q", "via point 1", JointPlanStatus::InvalidInput, 1);
  in = r2Input();
  in.via.clear();
  expectError(in, ErrorKind::BadInput, "via", "no via points", JointPlanStatus::InvalidInput, -1);
  // times out of order
  in = r2Input();
  in.via[0].time = 2.0;
  in.via[1].time = 1.5;
  in.via[1].label = "APPROACH";
  expectError(in, ErrorKind::BadInput, "via[1].time", "via point 1 ('APPROACH')",
              JointPlanStatus::TimesOutOfOrder, 1);
  // infeasible prescribed time: joint 2 needs 1.3/1.5 s for the second segment
  in = r2Input();
  in.via[1].duration = 0.5;
  expectError(in, ErrorKind::Numerical, "via[1].duration", "joint 1 needs 0.8666666667",
              JointPlanStatus::InfeasibleTiming, 1);
  in = r2Input();
  in.via[0].time = 0.5;  // shorter than |Δq0|/q′max = 1 s
  expectError(in, ErrorKind::Numerical, "via[0].time", "via point 0", JointPlanStatus::InfeasibleTiming, 0);
  in = r2Input();
  in.via[2].duration = 0.6;  // below |Δq_0|/q′max_0 = 0.9 s
  expectError(in, ErrorKind::Numerical, "via[2].duration", "joint 0", JointPlanStatus::InfeasibleTiming, 2);
  // τ override too short for q″max: the first blend (around the start) accelerates too hard
  in = r2Input();
  in.tau = 0.05;
  expectError(in, ErrorKind::Numerical, "tau", "start point", JointPlanStatus::InfeasibleTiming, -1);
  // … and when only a later blend is too hard, it is named: start → (0.1, 0) is slow
  in = r2Input();
  in.via[0].q = v2(0.05, 0.0);
  in.via[0].duration = 2.0;
  in.tau = 0.1;  // first blend: 0.19 ≤ 4; blend at via 0: (3/4)·0.975/0.1 = 7.3 > 4
  in.via[1].q = v2(1.25, 0.0);
  expectError(in, ErrorKind::Numerical, "tau", "via point 0", JointPlanStatus::InfeasibleTiming, 0);
  in = r2Input();
  in.tau = 0.0;
  expectError(in, ErrorKind::BadInput, "tau", "tau", JointPlanStatus::InvalidInput, -1);
  in = r2Input();
  in.via[0].duration = 1.0;
  in.via[0].time = 1.0;
  expectError(in, ErrorKind::BadInput, "via[0].time", "not both", JointPlanStatus::InvalidInput, 0);
}

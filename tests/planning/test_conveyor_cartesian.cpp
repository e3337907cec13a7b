// Task frames and Cartesian planning on a moving conveyor (spec/30 §S2, §S7.2, §S8; tests
// T-C7, T-C8, arrival exactness).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "trajkit/core/axis_angle.hpp"
#include "trajkit/core/rotation.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/planning/conveyor_cartesian.hpp"

#include "cartesian_fixtures.hpp"

using namespace trajkit;

namespace {

using cartesian_test::puma;
using cartesian_test::q6;

Frame randomFrame(std::mt19937& g) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> n;
  return Frame(rotAxis(Vec3(n(g), n(g), n(g)).normalized(), 3.0 * u(g)), Vec3(u(g), u(g), u(g)));
}

double frameDiff(const Frame& a, const Frame& b) { return (a.matrix() - b.matrix()).norm(); }

const VecX kStart = q6(0.2, -0.6, 0.3, 0.4, 0.8, -0.3);

// A conveyor along direction φ_CONV = 0.4 in the base plane; the robot base is rotated and
// offset in K_B; goals are given on the belt (COORD = T_{B,0}⁻¹ T_{B,CONV}(s) T_{CONV,X}).
struct Scene {
  Frame T_B_0 = Frame(rotZ(0.1), Vec3(0.05, -0.02, 0.3));
  ConveyorModel belt = ConveyorModel::planar(0.4, Vec3(0.0, 0.0, 0.0));
  Frame T_CONV_X = Frame(rotZ(-0.2), Vec3(0.1, 0.0, -0.25));
  Frame tool = Frame(rotY(0.1), Vec3(0.0, 0.0, 0.08));
  CoordFrame coord() const { return CoordFrame::onConveyor(T_B_0, belt, T_CONV_X); }
  // a via point whose flange goal at belt travel s = 0 is FK(q)
  CartesianViaPoint via(const VecX& q, const std::string& label) const {
    CartesianViaPoint v;
    v.coord = coord();
    v.tool = tool;
    v.pos = coord().at(0.0).inverse() * flangeFrame(puma(), q) * tool;
    v.label = label;
    return v;
  }
  std::vector<CartesianViaPoint> vias() const {
    return {via(q6(0.45, -0.45, 0.15, 0.55, 0.95, 0.1), "APPROACH"),
            via(q6(0.1, -0.7, 0.4, 0.25, 0.7, -0.4), "MOVE")};
  }
};

CartesianPlannerOptions quarticOptions() {
  CartesianPlannerOptions o;
  o.orientation = OrientationMode::RotVecQuartic;
  o.limits = {0.3, 1.2, 0.8, 2.5};
  o.dt = 0.01;
  return o;
}

}  // namespace

TEST(TaskFrames, CompactSchemeEqualsTheFrameChain) {
  std::mt19937 g(9);
  for (int i = 0; i < 20; ++i) {
    TaskGraph tg;
    tg.T_B_0 = randomFrame(g);
    tg.T_m_E = randomFrame(g);
    tg.conveyor = ConveyorModel::planar(0.3 * i, Vec3(0.1, 0.2, 0.3));
    tg.T_CONV_BLOCK = randomFrame(g);
    tg.T_BLOCK_HOLE = randomFrame(g);
    tg.T_HOLE_OBJ = randomFrame(g);
    tg.T_E_OBJ = randomFrame(g);
    for (double s : {0.0, 0.37, -1.2}) {
      EXPECT_LT(frameDiff(tg.T0mChain(s), tg.T0mCompact(s)), 1e-12);  // (4.1) = (4.5)
      // (4.6)/(4.7): moving the conveyor keeps POS = COORD⁻¹·T_{0,m}·TOOL
      const Frame coord1 = tg.coord().at(s), coord2 = tg.coord().at(s + 0.5);
      const Frame T0m1 = tg.T0mCompact(s);
      const Frame moved = conveyorTransfer(coord2, coord1, T0m1);
      EXPECT_LT(frameDiff(coord2.inverse() * moved * tg.tool(true),
                          coord1.inverse() * T0m1 * tg.tool(true)), 1e-12);
      EXPECT_LT(frameDiff(moved, tg.T0mCompact(s + 0.5)), 1e-12);
    }
    // (4.71): re-expressing POS in another COORD and TOOL keeps the flange pose
    const Frame c1 = randomFrame(g), c2 = randomFrame(g), t1 = randomFrame(g), t2 = randomFrame(g),
                pos = randomFrame(g);
    EXPECT_LT(frameDiff(flangeGoal(c2, reexpress(c1, pos, t1, c2, t2), t2), flangeGoal(c1, pos, t1)), 1e-12);
  }
  // the COORD origin moves along A_{B,0}ᵀ e_CONV (4.124), and the belt does not rotate
  TaskGraph tg;
  tg.T_B_0 = Frame(rotZ(0.7), Vec3(1, 2, 3));
  tg.conveyor = ConveyorModel::planar(0.25, Vec3::Zero());
  const CoordFrame c = tg.coord();
  const double h = 1e-6;
  EXPECT_LT(((c.at(0.3 + h).p - c.at(0.3 - h).p) / (2 * h) - c.originVelocity(1.0)).norm(), 1e-9);
  EXPECT_LT((c.at(0.3).R - c.at(1.3).R).norm(), 1e-15);
  ConveyorModel bad;
  bad.e_CONV = Vec3(1, 1, 0);
  EXPECT_THROW(bad.validate(), Error);
}

TEST(ConveyorCartesian, C7_RelativeMotionIndependentOfTheConveyorAndExactArrival) {
  const Scene sc;
  const auto vias = sc.vias();
  const Frame start = flangeFrame(puma(), kStart);
  CartesianPlannerOptions o = quarticOptions();
  o.hold_time = 0.5;
  const ConveyorSignal constant = conveyorProfile(0.0, 0.05);
  const ConveyorSignal stopping = conveyorStopping(0.0, 0.08, 1.0, 0.1);
  const CartesianPlan a = CartesianPlan::build(start, vias, o, constant);
  const CartesianPlan b = CartesianPlan::build(start, vias, o, stopping);
  ASSERT_EQ(a.segments().size(), b.segments().size());
  ASSERT_NEAR(a.duration(), b.duration(), 1e-15);
  for (double t = 0; t <= a.duration() + 0.5; t += 0.037) {
    const CartesianState sa = a.at(t), sb = b.at(t);
    const PlannedSegment& ps = a.segments()[sa.segment];
    // POS(t) = COORD_C(s(t))⁻¹·T_{0,m}(t)·TOOL_C does not depend on s(t)
    const Frame pa = ps.coord.at(sa.s).inverse() * sa.T0m * ps.tool;
    const Frame pb = ps.coord.at(sb.s).inverse() * sb.T0m * ps.tool;
    EXPECT_LT(frameDiff(pa, pb), 1e-12) << t;
  }
  // arrival: T_{0,m}(T) = COORD(s(T))·POS_C·TOOL_C⁻¹ exactly, for both conveyor motions
  for (const CartesianPlan* p : {&a, &b}) {
    const ConveyorSignal& sig = p == &a ? constant : stopping;
    for (int k = 0; k < static_cast<int>(p->segments().size()); ++k) {
      const PlannedSegment& ps = p->segments()[k];
      const CartesianState end = p->atSegment(k, ps.segment.T());
      EXPECT_LT(frameDiff(end.T0m, vias[ps.via].T0m(sig(end.t).s)), 1e-12);
    }
    // at rest on the belt after the stop: the flange moves with the conveyor, error 0
    for (double t : {p->duration(), p->duration() + 0.3}) {
      const CartesianState st = p->at(t);
      EXPECT_LT(frameDiff(st.T0m, vias.back().T0m(sig(t).s)), 1e-12);
      EXPECT_LT((st.rates.v - vias.back().coord.originVelocity(sig(t).sd)).norm(), 1e-12);
      EXPECT_LT(st.rates.omega.norm(), 1e-12);
    }
  }
}

TEST(ConveyorCartesian, RatesIncludeTheConveyorMotion) {
  const Scene sc;
  const ConveyorSignal accelerating = conveyorProfile(0.02, 0.04, 0.03);  // s̈ ≠ 0
  for (OrientationMode mode : {OrientationMode::RotVecQuartic, OrientationMode::PaulDrive,
                               OrientationMode::EulerZYZ}) {
    CartesianPlannerOptions o = quarticOptions();
    o.orientation = mode;
    const CartesianPlan plan = CartesianPlan::build(flangeFrame(puma(), kStart), sc.vias(), o, accelerating);
    const double h = 1e-5;
    for (double t : {0.2, 0.9, 1.7, 2.6}) {
      const CartesianState s = plan.at(t), p = plan.at(t + h), m = plan.at(t - h);
      if (p.segment != m.segment) continue;
      EXPECT_LT((s.rates.v - (p.T0m.p - m.T0m.p) / (2 * h)).norm(), 1e-8) << toString(mode);
      EXPECT_LT((s.rates.a - (p.rates.v - m.rates.v) / (2 * h)).norm(), 1e-7) << toString(mode);
      const Vec3 w = vex(Mat3((p.T0m.R - m.T0m.R) / (2 * h) * s.T0m.R.transpose()));
      EXPECT_LT((s.rates.omega - w).norm(), 1e-8) << toString(mode);
    }
  }
}

TEST(ConveyorCartesian, TrackingOnThePumaReachesTheMovingGoalExactly) {
  const Scene sc;
  const auto vias = sc.vias();
  CartesianPlannerOptions o = quarticOptions();
  o.hold_time = 0.3;
  const ConveyorSignal belt = conveyorProfile(0.0, 0.04);
  const CartesianTrajectory tr = planCartesian(puma(), kStart, vias, o, belt);
  for (const CartesianSample& s : tr.samples)
    ASSERT_LT(frameDiff(flangeFrame(puma(), s.q), s.T0m), 1e-9) << s.t;
  // zero tracking error on arrival at the conveyor-borne frame, and while holding it
  const CartesianSample& arrive = *std::find_if(tr.samples.begin(), tr.samples.end(), [&](const CartesianSample& s) {
    return s.t >= tr.plan.duration() - 1e-12;
  });
  for (const CartesianSample* s : {&arrive, &tr.samples.back()}) {
    EXPECT_LT(frameDiff(s->T0m, vias.back().T0m(belt(s->t).s)), 1e-12) << s->t;
    EXPECT_LT(frameDiff(flangeFrame(puma(), s->q), vias.back().T0m(belt(s->t).s)), 1e-9);
    // the joints move with the conveyor: J q̇ = (conveyor velocity, 0)
    EXPECT_LT((s->rates.v - vias.back().coord.originVelocity(0.04)).norm(), 1e-12);
    EXPECT_GT(s->qd.norm(), 1e-3);
  }
}

TEST(ConveyorCartesian, C8_PursuitShrinksTheErrorByFAndConverges) {
  // stopped conveyor: B and C fixed; the current pose is off the target
  const Frame B(rotZ(0.3) * rotX(0.2), Vec3(0.4, 0.1, 0.2));
  const Frame C(rotZ(0.9) * rotY(-0.4), Vec3(0.3, 0.35, 0.1));
  const Frame current(rotZ(0.1) * rotX(0.5), Vec3(0.45, 0.0, 0.25));
  const CartesianLimits lim{0.3, 1.0, 0.8, 2.0};
  const double tau = 0.3;
  double finalErr[2];
  int idx = 0;
  for (double dt : {0.01, 0.001}) {
    CartesianPursuit P(current, B, C, lim, tau, dt);
    // (4.69): T from the frames at −τ
    const double beta = axisAngle(Mat3(B.R.transpose() * C.R)).phi;
    EXPECT_NEAR(P.T(), std::max({(C.p - B.p).norm() / lim.v_max, beta / lim.w_max, 2 * tau}), 1e-15);
    while (P.t() < P.T() - 1e-12) {
      const double t = P.t();
      const Frame next = P.step(B, C);
      const double f = t + dt >= P.T() ? 0.0 : (P.T() - (t + dt)) / (P.T() - t);
      // the error to this tick's target shrinks by exactly f, in angle (4.68) and position (4.67)
      EXPECT_NEAR(axisAngle(Mat3(next.R.transpose() * P.target().R)).phi, f * P.lastErrorAngle(), 1e-12);
      EXPECT_NEAR((P.target().p - next.p).norm(), f * P.lastErrorDistance(), 1e-12);
      EXPECT_LE(f, 1.0);
    }
    // at t = T the output is the target: B_k(T − Δt), which tends to C as Δt → 0
    EXPECT_LT(frameDiff(P.pose(), P.target()), 1e-15);
    finalErr[idx++] = frameDiff(P.pose(), C);
  }
  EXPECT_LT(finalErr[1], 0.2 * finalErr[0]);
  EXPECT_LT(finalErr[1], 2e-3);
}

TEST(ConveyorCartesian, PursuitOnTheMovingConveyorFollowsTheGoal) {
  const Scene sc;
  const auto vias = sc.vias();
  CartesianPlannerOptions o = quarticOptions();
  o.blend = BlendKind::Parabolic;
  o.dt = 0.005;
  o.hold_time = 0.5;
  o.joint_rates = JointRateMethod::FiniteDifference;
  const ConveyorSignal belt = conveyorProfile(0.0, 0.04);
  const CartesianTrajectory tr = pursueCartesian(puma(), kStart, vias, o, belt);
  ASSERT_GT(tr.samples.size(), 100u);
  EXPECT_LT((tr.samples.front().q - kStart).norm(), 1e-10);
  for (const CartesianSample& s : tr.samples)
    ASSERT_LT(frameDiff(flangeFrame(puma(), s.q), s.T0m), 1e-9) << s.t;
  // while holding, the pose is the goal one sample earlier (first-order lag of Δt)
  const CartesianSample& last = tr.samples.back();
  const Frame goalPrev = vias.back().T0m(belt(last.t - o.dt).s);
  EXPECT_LT(frameDiff(last.T0m, goalPrev), 1e-12);
  EXPECT_LT((last.T0m.p - vias.back().T0m(belt(last.t).s).p).norm(), 0.04 * o.dt + 1e-12);
  // the commanded pose moves smoothly: no sample step larger than v_max·Δt plus the belt
  for (std::size_t i = 1; i < tr.samples.size(); ++i)
    EXPECT_LT((tr.samples[i].T0m.p - tr.samples[i - 1].T0m.p).norm(), 2 * (o.limits.v_max + 0.04) * o.dt);
}

// plan.cartesian: the tool moves on straight lines through goal frames (spec/30 §S6–§S9, book
// §4.5): parabolic or quartic position blends, every orientation mode of orientation.hpp
// (Euler ZYZ, single axis, two axes, rotation-vector quartic, Paul's drive transform), goals
// COORD·POS·TOOL⁻¹ that may ride on a moving conveyor, inverse geometry at every sample on the
// start's configuration branch.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "common.hpp"
#include "continuity_output.hpp"
#include "kinds.hpp"
#include "plan_common.hpp"
#include "trajkit/core/axis_angle.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/inverse.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/planning/cartesian_planner.hpp"
#include "trajkit/planning/conveyor_cartesian.hpp"
#include "trajkit/planning/joint_planner.hpp"
#include "trajkit/planning/sampling.hpp"
#include "trajkit/planning/timing.hpp"

namespace trajkit::io {
namespace {

struct CartesianSetup {
  Robot robot;
  VecX q_start;
  std::vector<CartesianViaPoint> vias;
  std::vector<std::string> labels;            ///< as written ("" when none)
  std::vector<std::optional<double>> durations;
  std::vector<SourceLocation> viaWhere, goalWhere, durationWhere;
  CartesianPlannerOptions options;
  std::optional<ConveyorSpec> conveyor;
  SamplingSpec sampling;
  std::string orientationName;
  SourceLocation limitsWhere;
  bool pursuit = false;  ///< §4.5.1 moving: Taylor's pursuit of the moving goal (4.62)–(4.69)
};

OrientationMode readOrientation(const Value& root, std::string& name) {
  const std::optional<Value> v = root.find("orientation");
  name = v ? v->choice({"euler_zyz", "single_axis", "two_axis", "rotvec_quartic", "rotation_vector", "paul", "drive_transform"})
           : std::string("paul");
  if (name == "rotation_vector") return OrientationMode::RotVecQuartic;
  if (name == "drive_transform") return OrientationMode::PaulDrive;
  return orientationModeFromString(name);
}

ConveyorSignal signalOf(const CartesianSetup& s) { return s.conveyor ? s.conveyor->signal : ConveyorSignal{}; }

double angleBetween(const Mat3& a, const Mat3& b) { return rotationVector(Mat3(a.transpose() * b)).norm(); }

/// The continuous plan (no inverse geometry); a prescribed duration the limits cannot meet is
/// a numerical failure at its key.
CartesianPlan buildPlan(const CartesianSetup& s) {
  const CartesianPlan plan = CartesianPlan::build(flangeFrame(s.robot, s.q_start), s.vias, s.options, signalOf(s));
  for (const PlannedSegment& ps : plan.segments()) {
    if (ps.duplicate || !s.durations[ps.via]) continue;
    const double want = *s.durations[ps.via];
    if (ps.segment.T() > want * (1 + 1e-12))
      throwNumerical(viaPointName(ps.via, s.labels[ps.via]) + ": prescribed duration " + std::to_string(want) +
                         " s is too short: the Cartesian limits need " + std::to_string(ps.segment.T()) + " s",
                     s.durationWhere[ps.via]);
  }
  return plan;
}

/// Every goal must be reachable where the robot is to arrive (numerical failure at the goal's
/// key, before any sample is computed).
void checkGoalsReachable(const CartesianSetup& s, const CartesianPlan& plan) {
  const ConveyorSignal signal = signalOf(s);
  for (const PlannedSegment& ps : plan.segments()) {
    if (ps.duplicate) continue;
    const double tArrive = ps.start + ps.segment.T() + plan.tau();  // relative T
    const Frame T0m = s.vias[ps.via].T0m(signal ? signal(tArrive).s : 0.0);
    const IkResult r = inverseGeometry(s.robot, s.robot.base * T0m * s.robot.tool);
    const bool ok = r.status != IkStatus::NotConverged &&
                    std::any_of(r.solutions.begin(), r.solutions.end(), [](const IkSolution& x) { return x.within_limits; });
    if (!ok) {
      const Frame T_BE = s.robot.base * T0m * s.robot.tool;
      std::ostringstream os;
      os.precision(6);
      os << viaPointName(ps.via, s.labels[ps.via]) << " is out of reach at t = " << tArrive << " s: tool frame p = ("
         << T_BE.p.x() << ", " << T_BE.p.y() << ", " << T_BE.p.z() << "): " << toString(r.status)
         << (r.message.empty() ? std::string(" (no solution within the joint limits)") : ": " + r.message);
      throwNumerical(os.str(), s.goalWhere[ps.via]);
    }
  }
}

CartesianSetup readSetup(const Value& root, const ProblemContext& context) {
  CartesianSetup s;
  s.robot = context.robot(root);
  const int n = s.robot.dof();
  s.q_start = root.at("start", "the start joint vector (the robot is at rest there), rad/m or {deg: [...]}").angles(n);
  s.options.blend = readBlend(root);
  s.options.orientation = readOrientation(root, s.orientationName);
  if (auto l = root.find("limits")) {
    l->allowKeys({"v_max", "a_max", "w_max", "e_max"});
    s.limitsWhere = l->where();
    if (auto x = l->find("v_max")) s.options.limits.v_max = x->positive();
    if (auto x = l->find("a_max")) s.options.limits.a_max = x->positive();
    if (auto x = l->find("w_max")) s.options.limits.w_max = x->positive();
    if (auto x = l->find("e_max")) s.options.limits.e_max = x->positive();
  }
  if (auto t = root.find("tau")) s.options.tau = t->positive();
  if (auto h = root.find("hold")) s.options.hold_time = h->nonNegative();
  s.options.joint_rates = n == 6 ? JointRateMethod::Jacobian : JointRateMethod::FiniteDifference;
  if (auto j = root.find("joint_rates")) {
    const std::string m = j->choice({"jacobian", "finite_difference"});
    if (m == "jacobian" && n != 6) j->fail("joint_rates: jacobian needs a 6-joint robot ('" + s.robot.name + "' has " + std::to_string(n) + ")");
    s.options.joint_rates = m == "jacobian" ? JointRateMethod::Jacobian : JointRateMethod::FiniteDifference;
  }
  s.conveyor = readConveyor(root.find("conveyor"));
  if (auto p = root.find("pursuit")) {
    s.pursuit = p->boolean();
    // The pursuit is the book's discontinuous-acceleration version with its own orientation
    // step (the rotation toward the target, (4.62)); blend and orientation do not apply.
    if (s.pursuit)
      for (const char* k : {"blend", "orientation"})
        if (root.has(k)) root.at(k, "").fail(std::string("'") + k + "' does not apply to the pursuit (pursuit: true, book 4.5.1)");
  }
  s.sampling = readSampling(root.find("sampling"), {"fixed", "book", "coarse_fine"});
  if (s.sampling.mode == "book") {
    // §S5.2 [IMPL] Book: the replanning instants exactly, Δt inside (as plan.joint's mode: book)
    if (s.pursuit)
      root.at("sampling", "").at("mode", "").fail("mode: book does not apply to the pursuit (pursuit: true steps by the fixed period; use mode: fixed)");
    s.options.sampling = SamplingMode::Book;
  }
  s.options.dt = s.sampling.mode == "coarse_fine" ? s.sampling.coarse_period : s.sampling.period;

  const std::vector<Value> items = root.at("via_points", "a list of goal frames {pos: FRAME, coord: ..., tool: ...}").list(1);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Value& item = items[i];
    item.allowKeys({"pos", "coord", "tool", "label", "exact", "T_min", "duration"});
    CartesianViaPoint v;
    const Value pos = item.at("pos", "the goal frame POS (in the base frame, or in 'coord')");
    v.pos = pos.frame();
    v.coord = readCoord(item.find("coord"), s.robot, s.conveyor);
    v.tool = item.has("tool") ? item.at("tool", "").frame() : s.robot.tool;
    std::string label = item.has("label") ? item.at("label", "").string() : std::string();
    for (std::size_t k = 0; k < i && !label.empty(); ++k)
      if (s.labels[k] == label) item.at("label", "").fail("label '" + label + "' is already used by via point " + std::to_string(k));
    s.labels.push_back(label);
    v.label = label.empty() ? "via_points[" + std::to_string(i) + "]" : label;
    if (auto x = item.find("exact")) v.exact = x->boolean();
    if (auto x = item.find("T_min")) v.Tmin = x->nonNegative();
    std::optional<double> duration;
    SourceLocation durationWhere;
    if (auto x = item.find("duration")) {
      if (item.has("T_min")) x->fail("give either a duration or a T_min, not both");
      duration = x->positive();
      v.Tmin = *duration;  // T := max(rule T, duration); buildPlan checks the rule T fits
      durationWhere = x->where();
    }
    s.vias.push_back(v);
    s.durations.push_back(duration);
    s.viaWhere.push_back(item.where());
    s.goalWhere.push_back(pos.where());
    s.durationWhere.push_back(durationWhere);
  }
  return s;
}

/// The commanded tool frame T_{B,E} and its twist (K_B) from the flange's T_{0,m}, v, ω (K_0).
void toolState(const Robot& robot, const Frame& T0m, const Vec3& v, const Vec3& w, Frame& T_BE, Vec3& vE, Vec3& wE) {
  T_BE = robot.base * T0m * robot.tool;
  const Vec3 r = T0m.R * robot.tool.p;  // flange origin → TCP, in K_0
  vE = robot.base.R * (v + w.cross(r));
  wE = robot.base.R * w;
}

struct Samples {
  JointSamples joints;
  MatX cart;  ///< px py pz r11..r33 vx vy vz wx wy wz
};

Samples tabulate(const CartesianSetup& s, const CartesianTrajectory& traj) {
  const Robot& robot = s.robot;
  const int n = robot.dof();
  Samples out;
  if (s.sampling.mode == "coarse_fine") {
    // The planner works every coarse period; the joint processors extrapolate linearly every
    // fine period (§S6.3). The Cartesian columns are what those joint commands do: FK and J q̇.
    SampledTrajectory coarse;
    const auto m = static_cast<Eigen::Index>(traj.samples.size());
    coarse.t.resize(m);
    coarse.q.resize(m, n);
    for (Eigen::Index k = 0; k < m; ++k) {
      coarse.t[k] = traj.samples[k].t;
      coarse.q.row(k) = traj.samples[k].q.transpose();
    }
    const SampledTrajectory fine = refineCoarseFine(coarse, s.sampling.period);
    out.joints = {fine.t, fine.q, fine.qd, fine.qdd};
    out.cart.resize(fine.size(), 18);
    for (Eigen::Index k = 0; k < fine.size(); ++k) {
      const VecX q = fine.q.row(k).transpose();
      const Frame T = forwardKinematics(robot, q);
      const Vec6 tw = jacobian(robot, q, JacobianFrame::World) * VecX(fine.qd.row(k).transpose());
      out.cart.row(k) << T.p.transpose(), T.R.row(0), T.R.row(1), T.R.row(2), tw.head<3>().transpose(), tw.tail<3>().transpose();
    }
    return out;
  }
  const auto m = static_cast<Eigen::Index>(traj.samples.size());
  out.joints.t.resize(m);
  out.joints.q.resize(m, n);
  out.joints.qd.resize(m, n);
  out.joints.qdd.resize(m, n);
  out.cart.resize(m, 18);
  for (Eigen::Index k = 0; k < m; ++k) {
    const CartesianSample& c = traj.samples[k];
    out.joints.t[k] = c.t;
    out.joints.q.row(k) = c.q.transpose();
    out.joints.qd.row(k) = c.qd.transpose();
    out.joints.qdd.row(k) = c.qdd.transpose();
    Frame T;
    Vec3 v, w;
    toolState(robot, c.T0m, c.rates.v, c.rates.omega, T, v, w);
    out.cart.row(k) << T.p.transpose(), T.R.row(0), T.R.row(1), T.R.row(2), v.transpose(), w.transpose();
  }
  return out;
}

nlohmann::json driveJson(const DriveParams& d) {
  // x, y, z are not listed: the translation is the position blend of the segment.
  return {{"phi", d.phi}, {"theta", d.theta}, {"psi", d.psi}, {"axis_defined", d.axisDefined}};
}

/// The sampler's numerical errors name the time, frame and goal label; add the goal's location.
[[noreturn]] void rethrowAtGoal(const CartesianSetup& s, const Error& e) {
  for (std::size_t i = 0; i < s.vias.size(); ++i)
    if (e.message().find("via point '" + s.vias[i].label + "'") != std::string::npos)
      throw Error(e.kind(), e.message(), s.viaWhere[i]);
  throw e;
}

void addTableAndPlots(Output& out, const Robot& robot, const Samples& smp) {
  const int n = robot.dof();
  Table table = jointTrajectoryTable(smp.joints);
  const std::vector<std::string> cartNames = {"px", "py", "pz", "r11", "r12", "r13", "r21", "r22", "r23",
                                              "r31", "r32", "r33", "vx", "vy", "vz", "wx", "wy", "wz"};
  const Eigen::Index c0 = table.rows.cols();
  table.rows.conservativeResize(Eigen::NoChange, c0 + 18);
  table.rows.rightCols(18) = smp.cart;
  for (const std::string& c : cartNames) table.header.push_back(c);
  out.addTable("trajectory.csv", std::move(table));
  addJointPlots(out, robot.name, "trajectory.csv", n);
  const int px = static_cast<int>(c0);
  out.addPlot({"path.png", robot.name + ": tool position", "trajectory.csv", 0, {px, px + 1, px + 2}, "t [s]", "p [m]"});
  out.addPlot({"path_xy.png", robot.name + ": tool path, top view", "trajectory.csv", px, {px + 1}, "x [m]", "y [m]"});
  out.addPlot({"tool_velocity.png", robot.name + ": tool velocity", "trajectory.csv", 0, {px + 12, px + 13, px + 14},
               "t [s]", "v [m/s]"});
}

nlohmann::json jointLimitsJson(const Robot& robot, const Samples& smp) {
  const int n = robot.dof();
  VecX qdLim(n), qddLim(n);
  for (int i = 0; i < n; ++i) {
    qdLim[i] = robot.joints[i].limits.qd_max;
    qddLim[i] = robot.joints[i].limits.qdd_max;
  }
  const VecX qdReached = smp.joints.qd.cwiseAbs().colwise().maxCoeff().transpose();
  const VecX qddReached = smp.joints.qdd.cwiseAbs().colwise().maxCoeff().transpose();
  bool within = true;
  for (int i = 0; i < n; ++i) within = within && qdReached[i] <= qdLim[i] && qddReached[i] <= qddLim[i];
  return {{"qd", limitReport(qdReached, qdLim)}, {"qdd", limitReport(qddReached, qddLim)}, {"within_limits", within}};
}

/// What plan.cartesian guarantees for the joint motion (spec/30 §S10; the joints inherit the
/// tool's smoothness through the inverse geometry) and why its velocity may jump.
void writeCartesianContinuity(Output& out, const CartesianSetup& s, const JointSamples& smp, bool quiet) {
  ContinuityGuarantee g;
  ContinuityNote note;
  const std::string beltType = s.conveyor ? s.conveyor->description.value("type", "") : "";
  const bool steadyBelt = !s.conveyor || (beltType == "profile" && s.conveyor->description.value("a", 0.0) == 0.0);
  const OrientationMode o = s.options.orientation;
  // Quartic position blends with a rotation-vector quartic or Euler angles on quartics are
  // C²; parabolic blends, (4.58a)/(4.58b) and Paul's ω step the acceleration.
  g.acceleration = steadyBelt && (o == OrientationMode::RotVecQuartic ||
                                  (o == OrientationMode::EulerZYZ && s.options.blend == BlendKind::Quartic));
  if (s.sampling.mode == "coarse_fine") {
    g = {false, false, false};
    note = {"coarse/fine scheme (spec/30 S6.3): the joint processors extrapolate the coarse samples linearly, so q and q̇"
            " step at every coarse sample",
            "sample the plan directly (`sampling: {mode: fixed}`), or retime with optimize.path_timing"};
  } else if (s.pursuit) {
    g = {true, false, false};
    note = {"pursuit (spec/30 S7.2, book 4.5.1): each step's velocity is not matched to the previous one",
            "plan with `pursuit: false` (the goal frames ride on the belt exactly, 4.84)"};
  } else if (o == OrientationMode::PaulDrive) {
    g.velocity = false;
    note = {"Paul drive transform (spec/30 S8.3): ω jumps by 2|sin(ϑ/2)|·|φ̇| at the blend start and end (±τ)",
            "use `orientation: rotvec_quartic` (continuous ω and ε), or retime with optimize.path_timing"};
  } else if (beltType == "table") {
    g.velocity = false;
    note = {"conveyor speed step: the goal frames follow the belt, whose table profile changes speed abruptly",
            "give a smooth belt profile ({s0, v, a} or {s0, v, stop_at, decel})"};
  }
  writeContinuity(out, smp, {g}, note, quiet);
}

nlohmann::json limitsJson(const CartesianLimits& l) {
  return {{"v_max", l.v_max}, {"a_max", l.a_max}, {"w_max", l.w_max}, {"e_max", l.e_max}};
}

/// §4.5.1 with a moving conveyor: the commanded pose chases the moving goals sample by sample
/// (pursueCartesian, corrected (4.67) [FIX-E2]); rates by differences of the samples. The final
/// pose error tends to 0 with Δt (T-C8), it is not exact: it is reported.
void solvePursuit(const CartesianSetup& setup, Output& out, bool quiet) {
  const Robot& robot = setup.robot;
  const ConveyorSignal signal = signalOf(setup);
  CartesianTrajectory traj;
  try {
    traj = pursueCartesian(robot, setup.q_start, setup.vias, setup.options, signal);
  } catch (const Error& e) {
    rethrowAtGoal(setup, e);
  }
  const Samples smp = tabulate(setup, traj);
  nlohmann::json& r = out.result();
  r["robot"] = robot.name;
  r["pursuit"] = true;
  r["limits"] = limitsJson(setup.options.limits);
  r["tau"] = setup.options.tau ? *setup.options.tau
                               : tauCartesian(setup.options.limits.v_max, setup.options.limits.a_max,
                                              setup.options.limits.w_max, setup.options.limits.e_max, BlendKind::Parabolic);
  r["sampling"] = toJson(setup.sampling);
  r["samples"] = smp.joints.t.size();
  if (setup.conveyor) r["conveyor"] = setup.conveyor->description;
  r["joints"] = jointLimitsJson(robot, smp);
  r["branch"] = indicators(robot, setup.q_start);
  const CartesianSample& lastSample = traj.samples.back();
  const Frame goal = setup.vias.back().T0m(signal ? signal(lastSample.t).s : 0.0);
  r["final"] = {{"time", lastSample.t}, {"q", toJson(lastSample.q)},
                {"position_error", (lastSample.T0m.p - goal.p).norm()}, {"angle_error", angleBetween(lastSample.T0m.R, goal.R)}};
  writeCartesianContinuity(out, setup, smp.joints, quiet);
  addTableAndPlots(out, robot, smp);
}

}  // namespace

ProblemKind planCartesianKind() {
  ProblemKind kind;
  kind.name = "plan.cartesian";
  kind.summary = "Cartesian straight-line trajectory through goal frames, on a conveyor too (book 4.5, Paul's drive transform)";
  kind.keys = {"robot", "start", "via_points", "limits", "blend", "orientation", "tau", "hold", "joint_rates",
               "conveyor", "pursuit", "sampling"};
  kind.parse = [](const Value& root, const ProblemContext& context) -> Job {
    const CartesianSetup setup = readSetup(root, context);
    // The continuous plan is cheap: build it now so that `trajkit check` finds what the
    // planner rejects as bad input; numerical failures are the solve's to report.
    std::optional<double> duration;
    try {
      duration = buildPlan(setup).duration() + setup.options.hold_time;
    } catch (const Error& e) {
      if (e.kind() == ErrorKind::BadInput) throwBadInput(e.message(), root.at("via_points", "").where());
    }
    if (duration) requireSampleCount(*duration, setup.sampling, root);
    const bool quiet = context.quiet;
    if (setup.pursuit) return [setup, quiet](Output& out) { solvePursuit(setup, out, quiet); };
    return [setup, quiet](Output& out) {
      const Robot& robot = setup.robot;
      const CartesianPlan plan = buildPlan(setup);
      checkGoalsReachable(setup, plan);
      const ConveyorSignal signal = signalOf(setup);
      CartesianTrajectory traj;
      try {
        traj = planCartesian(robot, setup.q_start, setup.vias, setup.options, signal);
      } catch (const Error& e) {
        rethrowAtGoal(setup, e);
      }
      const Samples smp = tabulate(setup, traj);

      nlohmann::json& r = out.result();
      r["robot"] = robot.name;
      r["blend"] = toString(setup.options.orientation == OrientationMode::RotVecQuartic ? BlendKind::Quartic : setup.options.blend);
      r["orientation"] = toString(setup.options.orientation);
      r["limits"] = limitsJson(setup.options.limits);
      r["tau"] = plan.tau();
      r["duration"] = plan.duration();
      r["sampling"] = toJson(setup.sampling);
      r["samples"] = smp.joints.t.size();
      r["joint_rates"] = setup.options.joint_rates == JointRateMethod::Jacobian ? "jacobian" : "finite_difference";
      if (setup.conveyor) r["conveyor"] = setup.conveyor->description;

      // Segments; per via point the passage (T-B3) and the goal reached (T-C1).
      nlohmann::json segments = nlohmann::json::array();
      nlohmann::json vias = nlohmann::json::array();
      const auto& segs = plan.segments();
      for (std::size_t j = 0; j < segs.size(); ++j) {
        const PlannedSegment& ps = segs[j];
        nlohmann::json e = {{"goal", ps.via}, {"label", setup.labels[ps.via]}, {"stop", ps.duplicate},
                            {"start", ps.start}, {"T", ps.segment.T()}};
        const OrientationSegment& o = ps.segment.orientation();
        if (o.mode() == OrientationMode::PaulDrive)
          e["drive"] = {{"from", driveJson(o.driveBprime())}, {"to", driveJson(o.driveC())}, {"axis_flipped", o.axisFlipped()}};
        else if (o.mode() != OrientationMode::EulerZYZ)
          e["rotation_angle"] = o.rotvecC().norm();
        segments.push_back(e);
        if (ps.duplicate) continue;
        // Goal reached by the segment function at its own T (T-C1 a), in K_0.
        const CartesianState atT = plan.atSegment(static_cast<int>(j), ps.segment.T());
        const Frame goalT = setup.vias[ps.via].T0m(atT.s);
        nlohmann::json v = {{"index", ps.via}, {"label", setup.labels[ps.via]}, {"exact", setup.vias[ps.via].exact},
                            {"arrival_time", atT.t},
                            {"goal_error_at_T", {{"position", (atT.T0m.p - goalT.p).norm()}, {"angle", angleBetween(atT.T0m.R, goalT.R)}}}};
        if (j + 1 < segs.size()) {
          // The blend around this goal belongs to the next segment (its B), relative time 0.
          const CartesianSegment& next = segs[j + 1].segment;
          const BlendSegment<Vec3>& pb = next.position();
          const BlendSegmentX px = BlendSegmentX::fromVelocities(pb.kind, VecX(pb.B), VecX(pb.vBB), VecX(pb.vCB), pb.tau, pb.T);
          v["passing"] = {{"nominal_time", segs[j + 1].start + plan.tau()},
                          {"distance_nominal", pb.deviation().norm()},
                          {"distance_min", minDistanceToVia(px)},
                          {"angle_nominal", angleBetween(next.relative(0).pos.R, next.posB().R)}};
        }
        if (j + 1 < segs.size() && segs[j + 1].duplicate) {
          // The stop on an exact or the final goal (T-C1 b): relative T − τ of the stop copy.
          const CartesianState stop = plan.atSegment(static_cast<int>(j + 1), segs[j + 1].segment.T() - plan.tau());
          const Frame goal = setup.vias[ps.via].T0m(stop.s);
          v["stop"] = {{"time", stop.t}, {"position_error", (stop.T0m.p - goal.p).norm()},
                       {"angle_error", angleBetween(stop.T0m.R, goal.R)}};
        }
        vias.push_back(v);
      }
      r["segments"] = segments;
      r["via_points"] = vias;

      // Joint motion against the robot's limits (sampled), and the configuration branch.
      r["joints"] = jointLimitsJson(robot, smp);
      r["branch"] = indicators(robot, setup.q_start);
      const Eigen::Index last = smp.joints.t.size() - 1;
      const VecX qEnd = smp.joints.q.row(last).transpose();
      const double tEnd = smp.joints.t[last];
      const Frame goalEnd = robot.base * setup.vias.back().T0m(signal ? signal(tEnd).s : 0.0) * robot.tool;
      const Frame fkEnd = forwardKinematics(robot, qEnd);
      r["final"] = {{"time", tEnd}, {"q", toJson(qEnd)}, {"branch", indicators(robot, qEnd)},
                    {"position_error", (fkEnd.p - goalEnd.p).norm()}, {"angle_error", angleBetween(fkEnd.R, goalEnd.R)}};
      writeCartesianContinuity(out, setup, smp.joints, quiet);

      addTableAndPlots(out, robot, smp);
    };
  };
  return kind;
}

}  // namespace trajkit::io

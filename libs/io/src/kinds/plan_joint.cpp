// plan.joint: coordinated joint-space planning through via points (spec/30 §S5.2, book
// §4.4.1): parabolic or quartic blends, universal τ, start and stop at rest, exact passage by
// duplication; via points as joint vectors or as tool frames (q := solve(T), the branch
// nearest the previous point). With a `conveyor:`, goals riding on the belt are planned by the
// moving-conveyor method (§S5.3, book §4.4.2): q(t) = P(t) + k·(s(t) − s₁), the corrected
// replanning step [FIX-E4] by default.
#include <cmath>

#include <Eigen/Geometry>
#include <sstream>

#include "common.hpp"
#include "continuity_output.hpp"
#include "kinds.hpp"
#include "plan_common.hpp"
#include "trajkit/core/angle.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/inverse.hpp"
#include "trajkit/planning/conveyor_joint.hpp"
#include "trajkit/planning/joint_planner.hpp"
#include "trajkit/planning/sampling.hpp"

namespace trajkit::io {
namespace {

/// A via point as written: a joint vector, or a tool frame solved by inverse geometry.
struct JointVia {
  JointViaPoint point;              ///< q filled in by plan() for frame goals
  std::optional<Frame> T_BE;        ///< stationary goal: the frame of the IK (robot tool included)
  /// goal on the conveyor: T_BE(s) = T_B0·COORD(s)·POS·TOOL⁻¹·T_mE
  std::optional<CoordFrame> coord;
  Frame pos, tool;
  SourceLocation where;             ///< the goal, for IK failures

  Frame goalAt(const Robot& robot, double s) const { return robot.base * coord->at(s) * pos * tool.inverse() * robot.tool; }
};

struct JointSetup {
  Robot robot;
  JointPlannerInput input;
  std::vector<JointVia> vias;
  KeyLocations keys;
  SamplingSpec sampling;
  std::optional<ConveyorSpec> conveyor;
  ConveyorJointPolicy policy = ConveyorJointPolicy::Corrected;
  double velocity_derating = 1.0;
};

std::string frameText(const Frame& T) {
  std::ostringstream os;
  os.precision(6);
  os << "p = (" << T.p.x() << ", " << T.p.y() << ", " << T.p.z() << ")";
  return os.str();
}

/// q := solve(T_BE): the solution within the joint limits nearest to `previous` (revolute
/// angles taken as the 2π representative nearest `previous` when that stays within limits).
VecX solveVia(const Robot& robot, const JointVia& via, const Frame& T_BE, int index, const VecX& previous,
             const std::string& when = "") {
  InverseGeometryOptions o;
  o.seed = previous;
  o.analytic.q_ref = previous;
  const IkResult r = inverseGeometry(robot, T_BE, o);
  VecX best;
  double bestDistance = INFINITY;
  for (const IkSolution& s : r.solutions) {
    if (r.status == IkStatus::NotConverged || !s.within_limits) continue;
    VecX q = s.q;
    for (int i = 0; i < robot.dof(); ++i) {
      if (!robot.joints[i].revolute()) continue;
      const double shifted = previous[i] + angleDiff(q[i], previous[i]);
      const JointLimits& l = robot.joints[i].limits;
      if (shifted >= l.q_min && shifted <= l.q_max) q[i] = shifted;
    }
    if ((q - previous).norm() < bestDistance) {
      bestDistance = (q - previous).norm();
      best = q;
    }
  }
  if (best.size() == 0)
    throwNumerical(viaPointName(index, via.point.label) + " is out of reach" + when + ": inverse geometry of the tool frame " +
                       frameText(T_BE) + ": " + toString(r.status) +
                       (r.message.empty() ? std::string(" (no solution within the joint limits)") : ": " + r.message),
                   via.where);
  return best;
}

/// Inverse geometry of the frame goals, then the plan; planner errors at their file locations.
JointPlan plan(JointSetup& s) {
  VecX previous = s.input.q_start;
  for (std::size_t i = 0; i < s.vias.size(); ++i) {
    if (s.vias[i].T_BE) s.vias[i].point.q = solveVia(s.robot, s.vias[i], *s.vias[i].T_BE, static_cast<int>(i), previous);
    s.input.via[i] = s.vias[i].point;
    previous = s.vias[i].point.q;
  }
  try {
    return planJoint(s.input);
  } catch (const Error& e) {
    s.keys.rethrow(e);
  }
}

/// §4.4.2: the goals' joint vectors at conveyor travel s by inverse geometry (seeded by the
/// previous goal for branch continuity); fixed goals keep their q.
ConveyorJointPlan planOnConveyor(JointSetup& s) {
  ConveyorJointInput in;
  in.q_start = s.input.q_start;
  in.via_count = static_cast<int>(s.vias.size());
  VecX previous = s.input.q_start;
  for (std::size_t i = 0; i < s.vias.size(); ++i) {
    JointVia& v = s.vias[i];
    if (v.T_BE) v.point.q = solveVia(s.robot, v, *v.T_BE, static_cast<int>(i), previous);
    else if (v.coord) v.point.q = solveVia(s.robot, v, v.goalAt(s.robot, 0.0), static_cast<int>(i), previous, " at s = 0");
    previous = v.point.q;
    in.labels.push_back(v.point.label);
    in.exact.push_back(v.point.exact);
  }
  const Robot robot = s.robot;
  const std::vector<JointVia> vias = s.vias;
  in.goal = [robot, vias](int via, double travel, const VecX& seed) -> VecX {
    const JointVia& v = vias[via];
    if (!v.coord) return v.point.q;
    std::ostringstream when;
    when << " at conveyor travel s = " << travel;
    return solveVia(robot, v, v.goalAt(robot, travel), via, seed.size() ? seed : v.point.q, when.str());
  };
  in.conveyor = s.conveyor->signal;
  in.estimator.dt = s.sampling.period;
  in.qd_max = s.input.qd_max;
  in.qdd_max = s.input.qdd_max;
  in.blend = s.input.blend;
  in.tau = s.input.tau;
  in.tau_factor = s.input.tau_factor;
  in.policy = s.policy;
  in.velocity_derating = s.velocity_derating;
  try {
    return planConveyorJoint(in);
  } catch (const Error& e) {
    s.keys.rethrow(e);
  }
}

JointSetup readSetup(const Value& root, const ProblemContext& context) {
  JointSetup s;
  s.robot = context.robot(root);
  const int n = s.robot.dof();
  const Value robotKey = root.at("robot", "");
  const Value start = root.at("start", "the start joint vector (the robot is at rest there), rad/m or {deg: [...]}");
  s.input.q_start = start.angles(n);
  s.keys.add("q_start", start);
  s.input.blend = readBlend(root);

  const std::optional<Value> limits = root.find("limits");
  if (limits) limits->allowKeys({"qd_max", "qdd_max"});
  for (const bool acceleration : {false, true}) {
    const std::string name = acceleration ? "qdd_max" : "qd_max";
    VecX& target = acceleration ? s.input.qdd_max : s.input.qd_max;
    const std::optional<Value> v = limits ? limits->find(name) : std::nullopt;
    if (v) {
      target = readJointLimit(*v, n);
      s.keys.add(name, *v);
      if (v->isSequence()) {
        const std::vector<Value> items = v->list();
        for (std::size_t i = 0; i < items.size(); ++i) s.keys.add(name + "[" + std::to_string(i) + "]", items[i]);
      }
    } else {
      target = robotJointLimit(s.robot, acceleration, robotKey, "limits." + name);
      s.keys.add(name, robotKey);
    }
  }
  if (auto t = root.find("tau")) {
    s.input.tau = t->number();
    s.keys.add("tau", *t);
  } else if (limits) {
    s.keys.add("tau", *limits);  // τ follows from the limits by (4.44)
  } else {
    s.keys.add("tau", robotKey);
  }
  if (auto f = root.find("tau_factor")) {
    s.input.tau_factor = f->number();
    s.keys.add("tau_factor", *f);
  }

  s.conveyor = readConveyor(root.find("conveyor"));
  if (auto p = root.find("conveyor_policy")) {
    if (!s.conveyor) p->fail("conveyor_policy needs a 'conveyor:'");
    s.policy = p->choice({"corrected", "book"}) == "book" ? ConveyorJointPolicy::Book : ConveyorJointPolicy::Corrected;
  }
  if (auto d = root.find("velocity_derating")) {
    if (!s.conveyor) d->fail("velocity_derating needs a 'conveyor:'");
    s.velocity_derating = d->positive();
    if (s.velocity_derating > 1) d->fail("expected a factor in (0, 1]");
    s.keys.add("velocity_derating", *d);
  }

  const Value viaList = root.at("via_points", "a list of via points: joint vectors or {q: ...} / {pos: FRAME} maps");
  s.keys.add("via", viaList);
  const std::vector<Value> items = viaList.list(1);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Value& item = items[i];
    const std::string key = "via[" + std::to_string(i) + "]";
    s.keys.add(key, item);
    JointVia v;
    v.where = item.where();
    if (item.isSequence() || (item.isMap() && item.has("deg"))) {
      v.point.q = item.angles(n);
    } else {
      item.allowKeys({"q", "pos", "coord", "tool", "label", "exact", "T_min", "duration", "time"});
      if (item.has("q") == item.has("pos"))
        item.fail("expected exactly one of 'q' (a joint vector) or 'pos' (a tool frame in the base frame)");
      if (auto q = item.find("q")) {
        v.point.q = q->angles(n);
        s.keys.add(key + ".q", *q);
        for (const char* k : {"tool", "coord"})
          if (item.has(k)) item.at(k, "").fail(std::string("'") + k + "' applies to a 'pos' goal only");
      } else {
        const Value pos = item.at("pos", "");
        // The goal is the pose of the tool frame E′ (flange · tool); the IK solves for the
        // robot's own tool frame E: T_BE = pos · tool⁻¹ · T_mE.
        v.tool = item.has("tool") ? item.at("tool", "").frame() : s.robot.tool;
        v.pos = pos.frame();
        v.where = pos.where();
        const CoordFrame coord = readCoord(item.find("coord"), s.robot, s.conveyor);
        if (coord.moving()) v.coord = coord;
        else v.T_BE = s.robot.base * coord.fixed * v.pos * v.tool.inverse() * s.robot.tool;
      }
      if (auto x = item.find("label")) v.point.label = x->string();
      if (auto x = item.find("exact")) v.point.exact = x->boolean();
      for (const char* field : {"T_min", "duration", "time"}) {
        const std::optional<Value> x = item.find(field);
        if (!x) continue;
        s.keys.add(key + "." + field, *x);
        if (s.conveyor) x->fail(std::string(field) + " is not available with a conveyor (book 4.4.2 times every segment by its limits)");
        const double value = x->number();
        if (std::string(field) == "T_min") v.point.T_min = value;
        else if (std::string(field) == "duration") v.point.duration = value;
        else v.point.time = value;
      }
    }
    s.input.via.push_back(v.point);
    s.vias.push_back(v);
  }
  s.sampling = readSampling(root.find("sampling"), {"fixed", "book", "coarse_fine"});
  return s;
}

SampledTrajectory sampleJointPlan(const Trajectory& traj, const SamplingSpec& s) {
  if (s.mode == "book") return sample(traj, s.period, SamplingMode::Book);
  if (s.mode == "coarse_fine")
    return sampleCoarseFine(stateFunction(traj), traj.dof(), traj.startTime(), traj.endTime(),
                            CoarseFineOptions{s.coarse_period, s.period});
  return sample(traj, s.period, SamplingMode::FixedRate);
}

/// What plan.joint guarantees (spec/30 §S10) and why its velocity may jump: the coarse/fine
/// extrapolation steps q̇ every coarse period (§S6.3); on a conveyor q̇ = Ṗ + k·ṡ follows the
/// belt speed, which a table profile steps, and the Book replanning policy jumps by ≈ k_old·ṡ
/// at each switch (§S5.3); the acceleration is continuous only for quartic blends (with a
/// belt at constant speed).
void writeJointContinuity(Output& out, const JointSetup& s, const JointSamples& smp, bool quiet) {
  ContinuityGuarantee g;
  ContinuityNote note;
  const std::string beltType = s.conveyor ? s.conveyor->description.value("type", "") : "";
  g.acceleration = s.input.blend == BlendKind::Quartic &&
                   (!s.conveyor || (beltType == "profile" && s.conveyor->description.value("a", 0.0) == 0.0));
  if (s.sampling.mode == "coarse_fine") {
    g = {false, false, false};
    note = {"coarse/fine scheme (spec/30 S6.3): the joint processors extrapolate the coarse samples linearly, so q and q̇"
            " step at every coarse sample",
            "sample the plan directly (`sampling: {mode: fixed}`), or retime with optimize.path_timing"};
  } else if (s.conveyor && s.policy == ConveyorJointPolicy::Book) {
    g.velocity = false;
    note = {"the book's replanning policy on a moving conveyor (spec/30 S5.3): q̇ jumps by about k_old·ṡ at each switch",
            "use `conveyor_policy: corrected`"};
  } else if (s.conveyor && beltType == "table") {
    g.velocity = false;
    note = {"conveyor speed step: q̇ = Ṗ + k·ṡ follows the belt speed, which a table profile changes abruptly",
            "give a smooth belt profile ({s0, v, a} or {s0, v, stop_at, decel})"};
  }
  writeContinuity(out, smp, {g}, note, quiet);
}

void solveOnConveyor(JointSetup& setup, Output& out, bool quiet) {
  const ConveyorJointPlan p = planOnConveyor(setup);
  const Robot& robot = setup.robot;
  const int n = robot.dof();
  const SampledTrajectory smp = sampleJointPlan(p.trajectory, setup.sampling);
  nlohmann::json& r = out.result();
  r["robot"] = robot.name;
  r["blend"] = toString(setup.input.blend);
  r["conveyor"] = setup.conveyor->description;
  r["conveyor_policy"] = setup.policy == ConveyorJointPolicy::Book ? "book" : "corrected";
  r["velocity_derating"] = setup.velocity_derating;
  r["tau"] = p.tau;
  r["duration"] = p.duration;
  r["sampling"] = toJson(setup.sampling);
  r["samples"] = smp.size();
  nlohmann::json segments = nlohmann::json::array();
  for (std::size_t j = 0; j < p.segments.size(); ++j) {
    const ConveyorSegmentReport& g = p.segments[j];
    const bool stop = j > 0 && p.segments[j - 1].via_index == g.via_index;
    nlohmann::json e = {{"goal", g.via_index}, {"label", g.via_index >= 0 ? setup.vias[g.via_index].point.label : ""},
                        {"stop", stop}, {"start", g.start}, {"T", g.T}, {"s1", g.s1}, {"s_hat0", g.s_hat0},
                        {"s_hat2", g.s_hat2}, {"sd_est", g.sd_est}, {"q_B", toJson(g.qB)}, {"q_C", toJson(g.qC)},
                        {"k", toJson(g.k)}};
    const JointVia& v = setup.vias[g.via_index];
    if (v.coord && !stop) {
      // T-J6: the unit's own function at its relative T, q(T) = P(T) + k·(s(T) − s₁), against
      // the goal at s(T) (exact when the prediction ŝ(T) = s(T)).
      const TrajectorySegment& ts = p.trajectory.segments()[j];
      const double tAbs = ts.start + ts.plan.tau + ts.plan.T;
      const double sT = setup.conveyor->signal(tAbs).s;
      VecX q = ts.plan.pos(ts.plan.T);
      if (ts.k.size()) q += ts.k * (sT - ts.s1);
      const Frame fk = forwardKinematics(robot, q);
      const Frame goal = v.goalAt(robot, sT);
      e["goal_error_at_T"] = {{"time", tAbs}, {"position", (fk.p - goal.p).norm()},
                              {"angle", Eigen::AngleAxisd(Mat3(fk.R.transpose() * goal.R)).angle()}};
    }
    if (stop && v.coord) {
      // The stop on a goal riding on the belt: the tool frame at the end of the stop unit
      // against the goal at the belt travel of that instant. Not exact: k is the secant of the
      // goal's joint vector over [s₁, ŝ₂], so the inverse geometry's curvature in s remains.
      const double tEnd = g.start + g.T;
      const Frame fk = forwardKinematics(robot, p.trajectory.position(tEnd - 1e-12));
      const Frame goal = v.goalAt(robot, setup.conveyor->signal(tEnd - 1e-12).s);
      e["stop_error"] = {{"time", tEnd}, {"position", (fk.p - goal.p).norm()},
                         {"angle", Eigen::AngleAxisd(Mat3(fk.R.transpose() * goal.R)).angle()}};
    }
    segments.push_back(e);
  }
  r["segments"] = segments;
  // Joint motion of the sampled trajectory (the k·(s − s₁) term makes the plan's own maxima
  // depend on s(t)); the planner's sampled velocity check per joint.
  const VecX qdReached = smp.qd.cwiseAbs().colwise().maxCoeff().transpose();
  const VecX qddReached = smp.qdd.cwiseAbs().colwise().maxCoeff().transpose();
  r["joints"] = {{"qd", limitReport(qdReached, setup.input.qd_max)}, {"qdd", limitReport(qddReached, setup.input.qdd_max)},
                 {"velocity_ratio", toJson(p.velocity_ratio)}, {"velocity_limit_exceeded", p.velocity_limit_exceeded}};
  // Arrival on the final goal: FK of the last sample against the goal frame at that s.
  const Eigen::Index last = smp.size() - 1;
  const VecX qEnd = smp.q.row(last).transpose();
  const JointVia& fin = setup.vias.back();
  nlohmann::json final = {{"time", smp.t[last]}, {"q", toJson(qEnd)}};
  if (fin.coord || fin.T_BE) {
    // The planner holds q after its last unit; the goal is met at the end of the stop copy.
    const double tStop = p.duration;
    const VecX qStop = p.trajectory.position(tStop);
    const Frame goal = fin.coord ? fin.goalAt(robot, setup.conveyor->signal(tStop).s) : *fin.T_BE;
    const Frame fk = forwardKinematics(robot, qStop);
    final["stop_time"] = tStop;
    final["position_error"] = (fk.p - goal.p).norm();
    final["angle_error"] = Eigen::AngleAxisd(Mat3(fk.R.transpose() * goal.R)).angle();
  }
  r["final"] = final;
  writeJointContinuity(out, setup, {smp.t, smp.q, smp.qd, smp.qdd}, quiet);
  out.addTable("trajectory.csv", jointTrajectoryTable({smp.t, smp.q, smp.qd, smp.qdd}));
  addJointPlots(out, robot.name, "trajectory.csv", n);
}

}  // namespace

ProblemKind planJointKind() {
  ProblemKind kind;
  kind.name = "plan.joint";
  kind.summary = "joint-space trajectory through via points: parabolic or quartic blends (book 4.4.1)";
  kind.keys = {"robot", "start", "via_points", "limits", "blend", "tau", "tau_factor", "sampling",
               "conveyor", "conveyor_policy", "velocity_derating"};
  kind.parse = [](const Value& root, const ProblemContext& context) -> Job {
    JointSetup setup = readSetup(root, context);
    // Plan once now so that bad input (times out of order, non-positive limits, ...) is found
    // by `trajkit check`; numerical failures (infeasible timing, unreachable goals) are the
    // solve's to report.
    try {
      JointSetup trial = setup;
      const double duration = trial.conveyor ? planOnConveyor(trial).duration : plan(trial).duration;
      requireSampleCount(duration, setup.sampling, root);
    } catch (const Error& e) {
      if (e.kind() == ErrorKind::BadInput) throw;
    }
    const bool quiet = context.quiet;
    if (setup.conveyor) return [setup, quiet](Output& out) mutable { solveOnConveyor(setup, out, quiet); };
    return [setup, quiet](Output& out) mutable {
      const JointPlan p = plan(setup);
      const Robot& robot = setup.robot;
      const int n = robot.dof();
      const SampledTrajectory smp = sampleJointPlan(p.trajectory, setup.sampling);

      nlohmann::json& r = out.result();
      r["robot"] = robot.name;
      r["blend"] = toString(setup.input.blend);
      r["tau"] = p.tau;
      r["duration"] = p.duration;
      r["sampling"] = toJson(setup.sampling);
      r["samples"] = smp.size();
      nlohmann::json segments = nlohmann::json::array();
      for (std::size_t j = 0; j < p.segment_times.size(); ++j) {
        const int goal = p.segment_goal[j];
        segments.push_back({{"goal", goal}, {"label", setup.input.via[goal].label}, {"stop", bool(p.segment_stops[j])},
                            {"start", p.segment_starts[j]}, {"T", p.segment_times[j]},
                            {"critical_joint", p.critical_joint[j] < 0 ? nlohmann::json(nullptr) : nlohmann::json(p.critical_joint[j] + 1)}});
      }
      r["segments"] = segments;
      nlohmann::json vias = nlohmann::json::array();
      for (const ViaPointReport& v : p.via_reports) {
        if (v.via_index < 0 || v.duplicate) continue;  // the start point; the stop copy of a point
        const JointViaPoint& in = setup.input.via[v.via_index];
        nlohmann::json e = {{"index", v.via_index}, {"label", in.label}, {"exact", in.exact}, {"q", toJson(in.q)},
                            {"nominal_time", v.nominal_time}, {"deviation", toJson(v.deviation)},
                            {"distance_nominal", v.distance_nominal}, {"distance_min", v.distance_min}};
        if (setup.vias[v.via_index].T_BE) e["branch"] = indicators(robot, in.q);
        vias.push_back(e);
      }
      r["via_points"] = vias;
      r["joints"] = {{"qd", limitReport(p.max_velocity, setup.input.qd_max)},
                     {"qdd", limitReport(p.max_acceleration, setup.input.qdd_max)}};
      const VecX qEnd = smp.q.row(smp.size() - 1).transpose();
      r["final"] = {{"time", smp.t[smp.size() - 1]}, {"q", toJson(qEnd)},
                    {"error", (qEnd - setup.input.via.back().q).norm()},
                    {"speed", smp.qd.row(smp.size() - 1).norm()}};
      writeJointContinuity(out, setup, {smp.t, smp.q, smp.qd, smp.qdd}, quiet);
      out.addTable("trajectory.csv", jointTrajectoryTable({smp.t, smp.q, smp.qd, smp.qdd}));
      addJointPlots(out, robot.name, "trajectory.csv", n);
    };
  };
  return kind;
}

}  // namespace trajkit::io

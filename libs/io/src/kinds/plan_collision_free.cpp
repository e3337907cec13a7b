// plan.collision_free (spec/80 §S6–§S7): a robot with link geometry in a scene of obstacles,
// a collision-free joint path by OMPL, certified (§S3.4), simplified and turned into a
// certified trajectory by the book's blends with repair (§S4.1–§S4.3) or timed time-optimally
// by the TOPP of optimize.path_timing along a certified curve (§S4.4). Planning failures are
// reported in result.json with their status and exit 1; no path or trajectory is written then.
#include <algorithm>
#include <chrono>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

#include "common.hpp"
#include "collision_setup.hpp"
#include "continuity_output.hpp"
#include "kinds.hpp"
#include "plan_common.hpp"
#include "trajkit/collision/benchmark.hpp"
#include "trajkit/collision/plan.hpp"
#include "trajkit/collision/to_trajectory.hpp"
#include "trajkit/io/geometry_file.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/inverse.hpp"

namespace trajkit::io {
namespace {

using namespace collision;

struct CollisionSetup {
  Robot robot;
  Scene scene;
  AcmOptions acm;
  WorldOptions world;
  PlanRequest request;
  std::string method = "parabolic";  ///< parabolic | quartic | topp | none
  double dt = 0.01;
  TrajectoryOptions trajectory;
  ToppOptions topp;                  ///< method: topp (its .trajectory is `trajectory`)
  bool writePath = true, writeTrajectory = true, writeApproximate = false, clearanceProfile = true;
  std::optional<BenchmarkRequest> benchmark;
  std::string benchmarkLog = "benchmark.log";
};

/// {d1: +1, d23: -1, d5: +1} -> "d1=+1,d23=-1,d5=+1" (the analytic solver's branch string).
std::string readIndicators(const Value& v) {
  v.allowKeys({"d1", "d23", "d5"});
  std::string s;
  for (const char* k : {"d1", "d23", "d5"}) {
    const Value x = v.at(k, "+1 or -1");
    const int i = x.integer();
    if (i != 1 && i != -1) x.fail("expected +1 or -1");
    s += (s.empty() ? "" : ",") + std::string(k) + (i > 0 ? "=+1" : "=-1");
  }
  return s;
}

void readLimits(const Value& v, Robot& robot) {
  v.allowKeys({"q_min", "q_max", "qd_max", "qdd_max", "tau_max"});
  const int n = robot.dof();
  auto perJoint = [&](const char* key, bool angles) -> std::optional<VecX> {
    const std::optional<Value> x = v.find(key);
    if (!x) return std::nullopt;
    return angles ? x->angles(n) : readJointLimit(*x, n);
  };
  const auto qmin = perJoint("q_min", true), qmax = perJoint("q_max", true);
  for (int i = 0; i < n; ++i) {
    JointLimits& l = robot.joints[i].limits;
    if (qmin) l.q_min = (*qmin)[i];
    if (qmax) l.q_max = (*qmax)[i];
    if (!(l.q_min < l.q_max)) v.at(qmin ? "q_min" : "q_max", "").fail("expected q_min < q_max for joint " + std::to_string(i + 1));
  }
  for (const char* key : {"qd_max", "qdd_max", "tau_max"})
    if (const auto x = perJoint(key, false))
      for (int i = 0; i < n; ++i) {
        if (!((*x)[i] > 0)) v.at(key, "").fail("expected positive limits");
        JointLimits& l = robot.joints[i].limits;
        (std::string(key) == "qd_max" ? l.qd_max : std::string(key) == "qdd_max" ? l.qdd_max : l.tau_max) = (*x)[i];
      }
}

VecX readState(const Value& parent, const char* key, const Robot& robot) {
  const Value v = parent.at(key, "{q: joint vector}");
  v.allowKeys({"q"});
  const Value qv = v.at("q", "the joint vector, rad or {deg: [...]}");
  const VecX q = qv.angles(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const JointLimits& l = robot.joints[i].limits;
    if (q[i] < l.q_min || q[i] > l.q_max) {
      std::ostringstream os;
      os << "joint " << i + 1 << " = " << q[i] << " is outside its limits [" << l.q_min << ", " << l.q_max << "]";
      qv.fail(os.str());
    }
  }
  return q;
}

CollisionSetup readSetup(const Value& root, const ProblemContext& context) {
  CollisionSetup s;
  s.robot = context.robot(root);
  const int n = s.robot.dof();
  if (auto l = root.find("limits")) readLimits(*l, s.robot);
  readCollisionGeometry(root, context, s.robot, s.acm, s.world);
  if (s.robot.geometry.empty())
    root.at("robot", "").fail("robot '" + s.robot.name + "' has no collision geometry (give `geometry: {links: ...}` or use puma_book_cell)");
  for (int i = 0; i < n; ++i) {
    const JointLimits& l = s.robot.joints[i].limits;
    if (!l.continuous && (!std::isfinite(l.q_min) || !std::isfinite(l.q_max)))
      root.at("robot", "").fail("joint " + std::to_string(i + 1) +
                                " has no finite position limits (give `limits: {q_min, q_max}`, or `continuous: true` in the robot file)");
  }
  s.scene = readScene(root, context, s.robot);

  PlanRequest& r = s.request;
  r.start = readState(root, "start", s.robot);
  const Value goal = root.at("goal", "{q: joint vector} or {frame: FRAME, ik: {...}}");
  goal.allowKeys({"q", "frame", "ik"});
  if (goal.has("q") == goal.has("frame")) goal.fail("expected exactly one of 'q' (a joint vector) or 'frame' (the tool frame T_BE)");
  if (goal.has("q")) {
    r.goal.q = readState(root, "goal", s.robot);
    if (goal.has("ik")) goal.at("ik", "").fail("'ik' applies to a 'frame' goal only");
  } else {
    r.goal.frame = goal.at("frame", "").frame();
    if (s.robot.ik_family.empty()) goal.at("frame", "").fail("a frame goal needs a robot with an analytic inverse geometry (ik_family)");
    if (auto ik = goal.find("ik")) {
      ik->allowKeys({"branch", "solver"});
      if (auto b = ik->find("branch")) {
        if (b->isMap()) {
          r.goal.branch = IkBranchRule::Indicators;
          r.goal.indicators = readIndicators(*b);
        } else {
          r.goal.branch = b->choice({"nearest", "any"}) == "any" ? IkBranchRule::Any : IkBranchRule::Nearest;
        }
      }
      if (auto x = ik->find("solver")) x->choice({"analytic"});
    }
  }

  if (auto p = root.find("planner")) {
    p->allowKeys({"name", "params", "objective", "optimize", "time_limit", "iterations", "seed", "resolution", "motion_check",
                  "collision_backend"});
    if (auto x = p->find("name")) {
      r.planner = x->string();
      const auto& known = plannerNames();
      if (std::find(known.begin(), known.end(), r.planner) == known.end()) {
        std::string list;
        for (const std::string& nm : known) list += (list.empty() ? "" : ", ") + nm;
        x->fail("unknown planner '" + r.planner + "' (expected one of: " + list + ")");
      }
    }
    if (auto params = p->find("params")) {
      const std::vector<std::string> valid = plannerParameterNames(r.planner);
      if (!params->isMap()) params->fail("expected a map of OMPL planner parameters");
      std::vector<std::string> keys;
      for (const std::string& v : valid) keys.push_back(v);
      params->allowKeys(keys);
      for (const std::string& key : valid)
        if (auto x = params->find(key)) r.params[key] = x->string();
    }
    if (auto x = p->find("objective")) r.objective = x->choice({"path_length", "clearance"});
    if (auto x = p->find("optimize")) {
      r.optimize = x->boolean();
      if (r.optimize && !plannerOptimizing(r.planner)) x->fail("optimize: true needs an optimizing planner (" + r.planner + " is not)");
    }
    if (auto x = p->find("time_limit")) r.timeLimit = x->positive();
    if (auto x = p->find("iterations")) {
      const int it = x->integer();
      if (it < 1) x->fail("expected a positive iteration budget");
      r.iterations = static_cast<unsigned>(it);
    }
    if (auto x = p->find("seed")) {
      const int seed = x->integer();
      if (seed < 1) x->fail("expected a seed >= 1 (OMPL replaces 0)");
      r.seed = static_cast<std::uint32_t>(seed);
    }
    if (auto x = p->find("resolution")) r.resolution = x->positive();
    if (auto x = p->find("collision_backend"))
      s.world.backend = x->choice({"broadphase", "pairwise"}) == "pairwise" ? Backend::Pairwise : Backend::Broadphase;
    if (auto x = p->find("motion_check"))
    {
      const std::string m = x->choice({"discrete", "certified", "padded"});
      r.motionCheck = m == "certified" ? MotionCheck::Certified : m == "padded" ? MotionCheck::Padded : MotionCheck::Discrete;
      if (r.motionCheck == MotionCheck::Padded && !(s.world.robotPadding > 0))
        x->fail("motion_check: padded needs geometry.padding > 0 (the padded-discrete rule of spec/80 §S3.4)");
    }
  }
  if (auto pp = root.find("postprocess")) {
    pp->allowKeys({"repair", "simplify", "certify", "trajectory"});
    if (auto x = pp->find("repair")) r.repair = x->boolean();
    if (auto sv = pp->find("simplify")) {
      sv->allowKeys({"enabled", "max_time", "bspline_steps"});
      if (auto x = sv->find("enabled")) r.simplify.enabled = x->boolean();
      if (auto x = sv->find("max_time")) r.simplify.maxTime = x->positive();
      if (auto x = sv->find("bspline_steps")) {
        r.simplify.bsplineSteps = x->integer();
        if (r.simplify.bsplineSteps < 0) x->fail("expected bspline_steps >= 0");
      }
    }
    if (auto c = pp->find("certify")) {
      c->allowKeys({"min_distance"});
      if (auto x = c->find("min_distance")) r.certify.minDistance = x->positive();
    }
    if (auto t = pp->find("trajectory")) {
      t->allowKeys({"method", "dt", "check_dt", "repair", "corners", "intervals", "torque"});
      if (auto x = t->find("method")) s.method = x->choice({"parabolic", "quartic", "topp", "none"});
      for (const char* key : {"corners", "intervals", "torque"})
        if (t->has(key) && s.method != "topp") t->at(key, "").fail(std::string("'") + key + "' applies to method: topp only");
      if (auto x = t->find("corners")) s.topp.corners = x->choice({"blend", "stop"}) == "stop" ? ToppCorners::Stop : ToppCorners::Blend;
      if (auto x = t->find("intervals")) {
        s.topp.intervals = x->integer();
        if (s.topp.intervals < 2) x->fail("expected at least 2 TOPP intervals");
      }
      if (auto x = t->find("torque")) s.topp.torque = x->boolean();
      if (auto x = t->find("dt")) s.dt = x->positive();
      if (auto x = t->find("check_dt")) s.trajectory.checkDt = x->positive();
      if (auto rep = t->find("repair")) {
        rep->allowKeys({"max_insertions_per_via"});
        if (auto x = rep->find("max_insertions_per_via")) s.trajectory.maxInsertionsPerVia = x->nonNegative();
      }
    }
  }
  s.trajectory.blend = s.method == "quartic" ? BlendKind::Quartic : BlendKind::Parabolic;
  s.trajectory.certify = r.certify;
  s.topp.trajectory = s.trajectory;
  if (s.method != "none")
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(s.robot.joints[i].limits.qd_max) || !std::isfinite(s.robot.joints[i].limits.qdd_max))
        root.at("robot", "").fail("joint " + std::to_string(i + 1) + " has no velocity/acceleration limit for the trajectory (give `limits: {qd_max, qdd_max}`)");
  if (auto b = root.find("benchmark"); b && !b->isScalar()) {
    b->allowKeys({"planners", "runs", "time_limit", "log"});
    if (!s.request.goal.q) root.at("goal", "").fail("a benchmark needs a joint-vector goal (goal.q)");
    BenchmarkRequest br;
    br.name = "trajkit-" + context.name;
    br.scene = context.name;
    for (const Value& pv : b->at("planners", "a list of planner names or {name, params}").list(1)) {
      std::string name;
      std::map<std::string, std::string> params;
      if (pv.isMap()) {
        pv.allowKeys({"name", "params"});
        name = pv.at("name", "the planner name").string();
        if (auto pp = pv.find("params")) {
          const std::vector<std::string> valid = std::find(plannerNames().begin(), plannerNames().end(), name) != plannerNames().end()
                                                     ? plannerParameterNames(name) : std::vector<std::string>{};
          pp->allowKeys(valid);
          for (const std::string& key : valid)
            if (auto x = pp->find(key)) params[key] = x->string();
        }
      } else {
        name = pv.string();
      }
      if (std::find(plannerNames().begin(), plannerNames().end(), name) == plannerNames().end()) {
        std::string list;
        for (const std::string& nm : plannerNames()) list += (list.empty() ? "" : ", ") + nm;
        pv.fail("unknown planner '" + name + "' (expected one of: " + list + ")");
      }
      br.planners.emplace_back(name, params);
    }
    if (auto x = b->find("runs")) {
      br.runs = x->integer();
      if (br.runs < 1) x->fail("expected at least 1 run");
    }
    if (auto x = b->find("time_limit")) br.timeLimit = x->positive();
    if (auto x = b->find("log")) s.benchmarkLog = x->string();
    s.benchmark = br;
  }
  if (auto o = root.find("outputs")) {
    o->allowKeys({"path", "trajectory", "approximate_path", "clearance_profile", "plots"});
    if (auto x = o->find("path")) s.writePath = x->boolean();
    if (auto x = o->find("trajectory")) s.writeTrajectory = x->boolean();
    if (auto x = o->find("approximate_path")) s.writeApproximate = x->boolean();
    if (auto x = o->find("clearance_profile")) s.clearanceProfile = x->boolean();
    if (auto x = o->find("plots")) x->boolean();
  }
  return s;
}

nlohmann::json clearanceJson(const CollisionWorld& w, const Clearance& c) {
  return {{"clearance", c.d}, {"clearance_pair", c.pair >= 0 ? pairJson(w.pairName(c.pair)) : nlohmann::json(nullptr)}};
}

Table pathTable(const CollisionWorld& w, const std::vector<VecX>& path) {
  const int n = w.robot().dof();
  Table t;
  t.header.push_back("k");
  for (const std::string& c : jointColumns("q", n)) t.header.push_back(c);
  t.header.push_back("clearance_m");
  t.rows.resize(static_cast<Eigen::Index>(path.size()), n + 2);
  for (std::size_t k = 0; k < path.size(); ++k) {
    t.rows(k, 0) = static_cast<double>(k);
    t.rows.row(k).segment(1, n) = path[k].transpose();
    t.rows(k, n + 1) = w.clearance(path[k]).d;
  }
  return t;
}

double tcpLength(const Robot& robot, const std::vector<VecX>& path) {
  double l = 0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
    for (int s = 0; s < 20; ++s) {
      const VecX a = path[k] + (path[k + 1] - path[k]) * (s / 20.0), b = path[k] + (path[k + 1] - path[k]) * ((s + 1) / 20.0);
      l += (forwardKinematics(robot, b).p - forwardKinematics(robot, a).p).norm();
    }
  return l;
}

void solve(const CollisionSetup& s, Output& out, bool quiet) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const AllowedCollisionMatrix acm = buildAcm(s.robot, s.acm);
  const double tAcm = std::chrono::duration<double>(Clock::now() - t0).count();
  const CollisionWorld world(s.robot, s.scene, acm, s.world);
  const Robot& robot = world.robot();
  const int n = robot.dof();
  const PlanResult p = planCollisionFree(world, s.request);
  nlohmann::json& r = out.result();
  r["robot"] = robot.name;
  r["status"] = toString(p.status);
  r["message"] = p.message;
  nlohmann::json warnings = world.warnings();
  for (const std::string& w : p.warnings) warnings.push_back(w);
  r["warnings"] = warnings;
  const PlanRequest& q = s.request;
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [k, v] : p.plannerParams) params[k] = v;
  r["planner"] = {{"name", q.planner}, {"ompl_name", p.omplName}, {"params", params}, {"objective", q.objective},
                  {"optimize", q.optimize}, {"time_limit", q.timeLimit},
                  {"iterations", q.iterations ? nlohmann::json(*q.iterations) : nlohmann::json(nullptr)},
                  {"ompl_status", p.omplStatus.empty() ? nlohmann::json(nullptr) : nlohmann::json(p.omplStatus)},
                  {"ompl_status_code", p.omplStatusCode < 0 ? nlohmann::json(nullptr) : nlohmann::json(p.omplStatusCode)},
                  {"terminated_by", p.terminatedBy.empty() ? nlohmann::json(nullptr) : nlohmann::json(p.terminatedBy)},
                  {"seed", q.seed}, {"reproducible", p.reproducible}, {"graph_states", p.graphStates},
                  {"motion_check", q.motionCheck == MotionCheck::Certified ? "certified"
                                   : q.motionCheck == MotionCheck::Padded  ? "padded"
                                                                           : "discrete"}};
  nlohmann::json statics = nlohmann::json::array();
  for (const StaticPair& sp : world.staticPairsIgnored()) statics.push_back({{"pair", sp.a + "|" + sp.b}, {"depth", sp.depth}});
  r["collision"] = {{"backend", toString(s.world.backend)}, {"resolution_rad", q.resolution},
                    {"longest_valid_segment_fraction", p.validSegmentFraction}, {"max_extent_rad", p.maxExtent},
                    {"r_bound", toJson(world.displacementBound())}, {"padding", s.world.robotPadding},
                    {"pairs_checked", world.pairs().size()}, {"state_checks", p.stateChecks},
                    {"motion_checks", p.motionChecks}, {"valid_motion_fraction", p.validMotionFraction},
                    {"distance_queries", p.distanceQueries}, {"static_pairs_ignored", statics}};
  const std::vector<std::string> names = robotShapeNames(robot);
  nlohmann::json enabled = nlohmann::json::array(), disabled = nlohmann::json::array();
  for (const auto& [a, b] : acm.enabled) enabled.push_back({names[a], names[b]});
  for (const auto& d : acm.disabled)
    disabled.push_back({{"pair", {names[d.a], names[d.b]}}, {"reason", toString(d.why)}, {"fraction", d.fraction}});
  r["self_collision"] = {{"enabled", enabled}, {"disabled", disabled},
                         {"reference_q", toJson(s.acm.qRef.size() ? s.acm.qRef : VecX(VecX::Zero(n)))},
                         {"samples", s.acm.alwaysSamples}, {"seed", s.acm.seed}};
  r["start"] = {{"q", toJson(q.start)}};
  r["start"].update(clearanceJson(world, p.startClearance));
  nlohmann::json candidates = nlohmann::json::array();
  for (const IkCandidate& c : p.ikCandidates)
    candidates.push_back({{"q", toJson(c.q)}, {"branch", c.branch}, {"valid", c.valid},
                          {"reason", c.valid ? nlohmann::json(nullptr) : nlohmann::json(c.reason)}});
  r["goal"] = {{"q", p.goal.size() ? toJson(p.goal) : (q.goal.q ? toJson(*q.goal.q) : nlohmann::json(nullptr))},
               {"frame", q.goal.frame ? toJson(MatX(q.goal.frame->matrix())) : nlohmann::json(nullptr)},
               {"ik_branch", p.goalBranch.empty() ? nlohmann::json(nullptr) : nlohmann::json(p.goalBranch)},
               {"ik_candidates", candidates}};
  if (p.goalClearance.pair >= 0) r["goal"].update(clearanceJson(world, p.goalClearance));
  r["path"] = nullptr;
  r["trajectory"] = nullptr;
  r["approximate"] = p.approximate.empty() ? nlohmann::json(nullptr)
                                           : nlohmann::json{{"distance_to_goal", p.approximateDistance}, {"states", p.approximate.size()}};
  r["timings"] = {{"self_collision_s", tAcm}, {"ik_s", p.ikTime}, {"plan_s", p.planTime}, {"repair_s", p.repairTime},
                  {"simplify_s", p.simplifyTime}, {"certify_s", p.certifyTime}};
  if (p.status != PlanStatus::Solved) {
    if (s.writeApproximate && !p.approximate.empty()) r["approximate"]["file"] = "approximate_path.csv (not written: the solve failed)";
    out.fail(std::string(toString(p.status)) + ": " + p.message);
    return;
  }
  const PathCertificate& c = p.certificate;
  r["path"] = {{"raw_states", p.raw.size()}, {"states", p.path.size()}, {"raw_length_rad", p.rawLength},
               {"length_rad", p.length}, {"tcp_length_m", tcpLength(robot, p.path)}, {"certified", c.ok},
               {"certification_queries", c.queries}, {"min_clearance", c.minClearance},
               {"min_clearance_pair", pairJson(c.minPair)}, {"repaired_segments", p.repairedSegments}};
  if (s.writePath) out.addTable("path.csv", pathTable(world, p.path));
  std::string message = "exact solution, path certified";
  if (s.method != "none") {
    const auto tTraj = Clock::now();
    VecX qdMax(n), qddMax(n), tauMax(n);
    for (int i = 0; i < n; ++i) {
      const JointLimits& l = robot.joints[i].limits;
      qdMax[i] = l.qd_max, qddMax[i] = l.qdd_max, tauMax[i] = l.tau_max;
    }
    // The method's continuous-time trajectory on [0, duration], its report and certificate.
    std::function<JointState(double)> state;
    double duration = 0;
    nlohmann::json info;
    bool certified = false;
    std::string failure;
    ContinuityGuarantee guarantee;
    std::optional<BlendedTrajectory> blend;
    std::optional<ToppCertified> topp;
    if (s.method == "topp") {
      topp = toppCertified(world, p.path, qdMax, qddMax, s.topp);
      const ToppCertified& tp = *topp;
      r["timings"]["topp_setup_s"] = tp.result.runtime_setup;
      r["timings"]["topp_solve_s"] = tp.result.runtime_solve;
      certified = tp.certified;
      failure = tp.message;
      guarantee.acceleration = false;  // s̈ is piecewise constant (§O4.8): q̈ steps between intervals
      const bool blended = s.topp.corners == ToppCorners::Blend;
      const PathCertificate& pc = tp.pathCertificate;
      info = {{"method", "topp"},
              {"corners", toString(s.topp.corners)},
              {"corners_note", blended ? "quartic blends through the certified waypoints (spec/80 S4.1), certified at check_dt and "
                                         "repaired (S4.3), then timed along that curve without stopping"
                                       : "the certified polyline, timed with a stop at every interior waypoint"},
              {"check_dt", s.trajectory.checkDt},
              {"via_points", blended ? tp.blend->waypoints.size() - 1 : p.path.size() - 1},
              {"insertions", blended ? tp.blend->insertions : 0},
              {"stops", blended ? tp.blend->stopCount : static_cast<int>(p.path.size()) - 2},
              {"curve", {{"certified", pc.ok}, {"min_clearance", pc.ok ? nlohmann::json(pc.minClearance) : nlohmann::json(nullptr)},
                         {"min_clearance_pair", pairJson(pc.minPair)}, {"certification_queries", pc.queries},
                         {"certificate", blended ? "S4.2 chords of the blend in its own time (|q''(s)| <= qdd_max)" : "S3.4 on the polyline"},
                         {"blend_duration_s", blended ? nlohmann::json(tp.blend->duration) : nlohmann::json(nullptr)}}}};
      if (tp.result.ok()) {
        duration = tp.duration;
        state = [&tp](double t) { return tp.state(t); };
        const optimize::ToppLimitRatios& lr = tp.ratios;
        auto ratios = [](const VecX& v) {
          nlohmann::json a = nlohmann::json::array();
          for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(std::isfinite(v[i]) ? nlohmann::json(v[i]) : nlohmann::json(nullptr));
          return a;
        };
        double worst = 0;
        for (const VecX* v : {&lr.qd_between, &lr.qdd_between, &lr.tau_between})
          for (Eigen::Index i = 0; i < v->size(); ++i)
            if (std::isfinite((*v)[i])) worst = std::max(worst, (*v)[i]);
        info["topp"] = {{"algorithm", "reachability"}, {"status", std::string(optimize::name(tp.result.status))},
                        {"intervals", static_cast<int>(tp.problem.grid.size()) - 1}, {"scheme", optimize::toString(tp.problem.scheme)},
                        {"torque_limits", tp.problem.limits.hasTorque()},
                        {"qd_ratio_points", ratios(lr.qd_points)}, {"qd_ratio_between_points", ratios(lr.qd_between)},
                        {"qdd_ratio_points", ratios(lr.qdd_points)}, {"qdd_ratio_between_points", ratios(lr.qdd_between)},
                        {"tau_ratio_points", ratios(lr.tau_points)}, {"tau_ratio_between_points", ratios(lr.tau_between)},
                        {"max_ratio_between_points", worst}, {"exceeded_between_points", worst > 1 + 1e-9}};
        info["chord_margin_m"] = chordMargin(world.displacementBound(), tp.qddBound, s.trajectory.checkDt);
        info["chord_margin_qdd_bound"] = toJson(tp.qddBound);
      } else {
        info["topp"] = {{"algorithm", "reachability"}, {"status", std::string(optimize::name(tp.result.status))},
                        {"message", tp.result.message}};
      }
    } else {
      blend = blendCertified(world, p.path, qdMax, qddMax, s.trajectory);
      const BlendedTrajectory& b = *blend;
      certified = b.certified;
      failure = "the path is certified but its " + s.method + " trajectory is not, after " + std::to_string(b.insertions) +
                " insertions and " + std::to_string(b.stopCount) + " stops";
      guarantee.acceleration = s.method == "quartic";  // (4.43): quartic blends are C²
      const Trajectory& traj = b.plan.trajectory;
      const double tStart = traj.startTime();
      duration = b.duration;
      state = [&traj, tStart](double t) { return traj.state(tStart + t); };
      info = {{"method", s.method}, {"tau", b.plan.tau}, {"check_dt", s.trajectory.checkDt},
              {"chord_margin_m", chordMargin(world.displacementBound(), qddMax, s.trajectory.checkDt)},
              {"via_points", b.waypoints.size() - 1}, {"insertions", b.insertions}, {"stops", b.stopCount}};
    }
    r["timings"]["trajectory_s"] = std::chrono::duration<double>(Clock::now() - tTraj).count();
    const PathCertificate& cert = topp ? topp->certificate : blend->certificate;
    info["certified"] = certified;
    info["min_clearance"] = cert.queries > 0 ? nlohmann::json(cert.minClearance) : nlohmann::json(nullptr);
    info["min_clearance_pair"] = pairJson(cert.minPair);
    info["certification_queries"] = cert.queries;
    if (!state) {  // the timing itself failed: nothing to sample
      r["trajectory"] = info;
      r["status"] = toString(PlanStatus::ValidationFailed);
      r["message"] = "the path is certified but " + failure;
      out.fail("validation_failed: " + r["message"].get<std::string>());
      return;
    }
    // Samples at multiples of dt plus the exact end time (§S7.2).
    std::vector<double> times;
    for (long k = 0; k * s.dt < duration - 1e-12; ++k) times.push_back(k * s.dt);
    times.push_back(duration);
    JointSamples smp;
    smp.t.resize(static_cast<Eigen::Index>(times.size()));
    smp.q.resize(smp.t.size(), n);
    smp.qd.resize(smp.t.size(), n);
    smp.qdd.resize(smp.t.size(), n);
    MatX clearance(smp.t.size(), 1), tau;
    if (topp) tau.resize(smp.t.size(), n);
    DynamicsWorkspace ws;
    VecX tauK;
    double minSampleClearance = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < times.size(); ++k) {
      const JointState st = state(times[k]);
      smp.t[k] = times[k];
      smp.q.row(k) = st.q.transpose();
      smp.qd.row(k) = st.qd.transpose();
      smp.qdd.row(k) = st.qdd.transpose();
      if (topp) {
        optimize::toppInverseDynamics(topp->problem, st.q, st.qd, st.qdd, ws, tauK);
        tau.row(k) = tauK.transpose();
      }
      clearance(k, 0) = s.clearanceProfile ? world.clearance(st.q).d : 0.0;
      minSampleClearance = std::min(minSampleClearance, clearance(k, 0));
    }
    info["duration_s"] = duration;
    info["samples"] = times.size();
    info["dt"] = s.dt;
    info["min_sample_clearance"] = s.clearanceProfile ? nlohmann::json(minSampleClearance) : nlohmann::json(nullptr);
    info["joints"] = {{"qd", limitReport(smp.qd.cwiseAbs().colwise().maxCoeff().transpose(), qdMax)},
                      {"qdd", limitReport(smp.qdd.cwiseAbs().colwise().maxCoeff().transpose(), qddMax)}};
    if (topp) {
      info["joints"]["tau"] = limitReport(tau.cwiseAbs().colwise().maxCoeff().transpose(), tauMax);
      info["joints"]["at"] = "output samples (topp.*_ratio_* hold the ratios at and between the TOPP gridpoints)";
    } else {
      info["joints"]["qd"] = limitReport(blend->plan.max_velocity, qdMax);
      info["joints"]["qdd"] = limitReport(blend->plan.max_acceleration, qddMax);
    }
    info["end_error"] = (smp.q.row(smp.t.size() - 1).transpose() - p.path.back()).norm();
    r["trajectory"] = info;
    if (!certified) {
      r["status"] = toString(PlanStatus::ValidationFailed);
      r["message"] = topp ? "the path is certified but " + failure : failure;
      out.fail("validation_failed: " + r["message"].get<std::string>());
      return;
    }
    writeContinuity(out, smp, {guarantee}, {}, quiet);
    message += ", trajectory certified";
    if (s.writeTrajectory) {
      std::vector<std::pair<std::string, MatX>> extra;
      if (topp) extra.emplace_back("tau", tau);
      Table t = jointTrajectoryTable(smp, extra);
      if (s.clearanceProfile) {
        t.header.push_back("clearance_m");
        MatX rows(t.rows.rows(), t.rows.cols() + 1);
        rows << t.rows, clearance;
        t.rows = rows;
      }
      out.addTable("trajectory.csv", t);
      addJointPlots(out, robot.name, "trajectory.csv", n);
      if (topp) {
        Plot torque{"tau.png", robot.name + ": joint torques of the time-optimal trajectory", "trajectory.csv", 0, {}, "t [s]", "tau [N m | N]"};
        for (int i = 0; i < n; ++i) torque.y_columns.push_back(1 + 3 * n + i);
        out.addPlot(torque);
      }
      if (s.clearanceProfile)
        out.addPlot({"clearance.png", robot.name + ": clearance along the trajectory (not a certificate)", "trajectory.csv", 0,
                     {static_cast<int>(t.header.size()) - 1}, "t [s]", "clearance [m]"});
    }
  }
  if (s.writePath) {
    Plot path{"path.png", robot.name + ": certified joint path (waypoints)", "path.csv", 0, {}, "waypoint k", "q [rad | m]"};
    for (int i = 0; i < n; ++i) path.y_columns.push_back(1 + i);
    out.addPlot(path);
  }
  r["message"] = message;
  if (s.benchmark) {
    const auto tBench = Clock::now();
    const BenchmarkResult b = runBenchmark(world, s.request, *s.benchmark);
    r["timings"]["benchmark_s"] = std::chrono::duration<double>(Clock::now() - tBench).count();
    nlohmann::json summary = nlohmann::json::array();
    for (const PlannerSummary& p : b.summary)
      summary.push_back({{"planner", p.planner}, {"runs", p.runs}, {"successes", p.successes}, {"success_rate", p.successRate},
                         {"timings", {{"median_time_s", p.medianTime}, {"max_time_s", p.maxTime}}},
                         {"median_length_rad", p.medianLength}});
    r["benchmark"] = {{"log", s.benchmarkLog}, {"runs", s.benchmark->runs}, {"time_limit", s.benchmark->timeLimit},
                      {"success", "exact solution and certified path (OMPL's own 'solved' counts uncertified paths)"},
                      {"planners", summary}};
    out.addText(s.benchmarkLog, b.log);
    Table t;
    t.header = {"planner_index", "run", "status", "solved", "certified", "time_s", "length_rad", "min_clearance_m"};
    t.rows.resize(static_cast<Eigen::Index>(b.rows.size()), 8);
    for (std::size_t k = 0; k < b.rows.size(); ++k) {
      const BenchmarkRow& row = b.rows[k];
      const auto planner = std::find_if(s.benchmark->planners.begin(), s.benchmark->planners.end(),
                                        [&](const auto& p) { return p.first == row.planner; });
      t.rows.row(k) << static_cast<double>(planner - s.benchmark->planners.begin()), row.run, row.status, row.solved,
          row.certified, row.time, row.length, row.minClearance;
    }
    out.addTable("benchmark.csv", t);
  }
}

}  // namespace

ProblemKind planCollisionFreeKind() {
  ProblemKind kind;
  kind.name = "plan.collision_free";
  kind.summary = "collision-free joint path (FCL + OMPL), certified, into a certified blended or time-optimal (TOPP) trajectory (spec/80)";
  kind.keys = {"robot", "limits", "geometry", "scene", "start", "goal", "planner", "postprocess", "outputs", "benchmark"};
  kind.parse = [](const Value& root, const ProblemContext& context) -> Job {
    CollisionSetup setup = readSetup(root, context);
    // Shapes, names and self-collision names are checked now, so `trajkit check` finds them.
    checkAcmNames(root, setup.robot, setup.acm);
    const bool quiet = context.quiet;
    return [setup, quiet](Output& out) { solve(setup, out, quiet); };
  };
  return kind;
}

}  // namespace trajkit::io

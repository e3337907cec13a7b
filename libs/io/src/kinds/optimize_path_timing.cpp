// optimize.path_timing: time-optimal parameterisation of a fixed joint path under velocity,
// acceleration and torque limits (spec/70 §O4, §O9.2–§O9.4) — reachability analysis (trajkit's
// TOPP-RA algorithm) or the convex NLP with Ipopt, or both. The path is a line, a polyline
// (corners stop), a cubic spline through waypoints, a CSV of samples in s, or the
// trajectory.csv of any planner's solve (its q(t) as the path, s = t/T), so a plan can be
// retimed to the robot's torque limits.
#include <cmath>
#include <cstdio>
#include <memory>

#include "common.hpp"
#include "continuity_output.hpp"
#include "kinds.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/optimize/nlp.hpp"
#include "trajkit/optimize/topp.hpp"
#include "trajkit/optimize/topp_trajectory.hpp"

namespace trajkit::io {
namespace {

using namespace trajkit::optimize;

/// Everything the job needs, by value (the path and robot are shared, immutable).
struct Setup {
  std::shared_ptr<const Robot> robot;  ///< null without `robot:`
  std::shared_ptr<const GeometricPath> path;
  nlohmann::json path_info;
  ToppProblem problem;  ///< robot/path pointers refreshed by bind()
  std::string grid_kind = "uniform";
  int intervals = 100;
  std::string method = "reachability";
  SolverOptions solver = toppSolverOptions();
  double sample_dt = 0.001;
  bool viscous_warning = false;

  ToppProblem bind() const {
    ToppProblem p = problem;
    p.robot = robot.get();
    p.path = path.get();
    return p;
  }
};

bool isNull(const Value& v) { return !v.isMap() && !v.isSequence() && !v.isScalar(); }

/// A joint vector of n positive limits (or one number for every joint); `null`: none.
VecX readLimit(const Value& v, int n, bool negative) {
  if (isNull(v)) return VecX();
  VecX x = v.isScalar() ? VecX::Constant(n, v.number()) : v.vector(n);
  for (int i = 0; i < n; ++i)
    if (negative ? !(x[i] < 0) : !(x[i] > 0))
      v.fail(std::string("expected ") + (negative ? "negative" : "positive") + " limits (joint " + std::to_string(i + 1) +
             " has " + std::to_string(x[i]) + ")");
  return x;
}

/// The robot file's per-joint limit, empty when no joint has one.
VecX robotLimit(const Robot* robot, double trajkit::JointLimits::*member) {
  if (!robot) return VecX();
  VecX x(robot->dof());
  bool any = false;
  for (int i = 0; i < robot->dof(); ++i) {
    x[i] = robot->joints[i].limits.*member;
    any = any || std::isfinite(x[i]);
  }
  return any ? x : VecX();
}

MatX readWaypoints(const Value& v, int n) {
  const std::vector<Value> items = v.list(2);
  const int dof = n > 0 ? n : static_cast<int>(items[0].angles().size());
  MatX w(items.size(), dof);
  for (std::size_t j = 0; j < items.size(); ++j) w.row(j) = items[j].angles(dof).transpose();
  return w;
}

std::vector<double> readKnots(const std::optional<Value>& v, const MatX& w) {
  if (!v || (v->isScalar() && v->string() == "uniform")) return makeKnots(w, KnotSpacing::Uniform);
  if (v->isScalar()) {
    v->choice({"uniform", "chord"});
    try {
      return makeKnots(w, KnotSpacing::Chord);
    } catch (const Error& e) {
      v->fail(e.message());
    }
  }
  const VecX k = v->vector(static_cast<int>(w.rows()));
  for (Eigen::Index j = 1; j < k.size(); ++j)
    if (!(k[j] > k[j - 1])) v->fail("knots must increase strictly (knot " + std::to_string(j) + ")");
  return std::vector<double>(k.data(), k.data() + k.size());
}

/// `path:` — line | polyline | spline | file.
void readPath(const Value& v, const ProblemContext& context, Setup& s) {
  const int n = s.robot ? s.robot->dof() : -1;
  const std::string type = v.at("type", "the path type: line, polyline, spline or file").choice({"line", "polyline", "spline", "file"});
  s.path_info = {{"type", type}};
  if (type == "line") {
    v.allowKeys({"type", "from", "to"});
    const VecX from = v.at("from", "the start joint vector").angles(n);
    const VecX to = v.at("to", "the end joint vector").angles(static_cast<int>(from.size()));
    if ((to - from).isZero(0.0)) v.at("to", "").fail("the line has zero length (from = to)");
    s.path = std::make_shared<LinePath>(from, to);
  } else if (type == "polyline" || type == "spline") {
    if (type == "polyline") v.allowKeys({"type", "waypoints", "knots"});
    else v.allowKeys({"type", "waypoints", "knots", "bc"});
    const Value wv = v.at("waypoints", "a list of at least 2 joint vectors");
    const MatX w = readWaypoints(wv, n);
    const std::vector<double> knots = readKnots(v.find("knots"), w);
    if (type == "polyline") {
      for (Eigen::Index j = 1; j < w.rows(); ++j)
        if ((w.row(j) - w.row(j - 1)).isZero(0.0)) wv.fail("waypoints " + std::to_string(j - 1) + " and " + std::to_string(j) + " coincide");
      s.path = std::make_shared<PolylinePath>(w, knots);
    } else {
      SplineBc bc = SplineBc::NotAKnot;
      std::string name = "not_a_knot";
      if (auto b = v.find("bc")) {
        name = b->choice({"natural", "clamped", "not_a_knot"});
        bc = name == "natural" ? SplineBc::Natural : name == "clamped" ? SplineBc::Clamped : SplineBc::NotAKnot;
      }
      s.path = std::make_shared<CubicSplinePath>(w, knots, bc);
      s.path_info["bc"] = name;
    }
    s.path_info["waypoints"] = w.rows();
    s.path_info["knots"] = knots;
  } else {
    v.allowKeys({"type", "file"});
    const Value f = v.at("file", "a CSV file: a planner's trajectory.csv (t, q1.., qd1.., qdd1..) or s, q1.. [, dq1.., ddq1..]");
    const Table t = readCsv(context.resolve(f.string()), f.where());
    auto block = [&](const std::string& prefix, int dof, bool required) {
      MatX m(t.rows.rows(), dof);
      for (int i = 0; i < dof; ++i) {
        const int c = t.column(prefix + std::to_string(i + 1));
        if (c < 0) {
          if (!required) return MatX();
          f.fail("the CSV file has no column '" + prefix + std::to_string(i + 1) + "'");
        }
        m.col(i) = t.rows.col(c);
      }
      return m;
    };
    int dof = n;
    if (dof < 0) {
      dof = 0;
      while (t.column("q" + std::to_string(dof + 1)) >= 0) ++dof;
      if (dof == 0) f.fail("the CSV file has no column 'q1'");
    }
    auto increasing = [&](const VecX& x, const char* name) {
      if (x.size() < 2) f.fail("the CSV file needs at least 2 rows");
      for (Eigen::Index k = 1; k < x.size(); ++k)
        if (!(x[k] > x[k - 1])) f.fail(std::string("column '") + name + "' must increase strictly (row " + std::to_string(k + 2) + ")");
    };
    try {
      if (t.column("t") >= 0) {  // a planner's trajectory: q(t) is the path
        SampledTrajectory tr;
        tr.t = t.rows.col(t.column("t"));
        increasing(tr.t, "t");
        tr.q = block("q", dof, true);
        tr.qd = block("qd", dof, true);
        tr.qdd = block("qdd", dof, true);
        auto timed = std::make_shared<TimedTrajectoryPath>(tr);
        s.path_info["source"] = "trajectory";
        s.path_info["time_start"] = timed->timeStart();
        s.path_info["time_span"] = timed->timeSpan();
        s.path_info["samples_used"] = timed->samplesUsed();
        s.path_info["interpolation"] = "quintic Hermite of (q, qd, qdd) samples";
        s.path = timed;
      } else if (t.column("s") >= 0) {
        const VecX sv = t.rows.col(t.column("s"));
        increasing(sv, "s");
        const std::vector<double> sk(sv.data(), sv.data() + sv.size());
        const MatX q = block("q", dof, true), dq = block("dq", dof, false), ddq = block("ddq", dof, false);
        if (dq.size() && ddq.size()) {
          s.path = std::make_shared<HermitePath>(sk, q, dq, ddq);
          s.path_info["interpolation"] = "quintic Hermite of (q, dq, ddq) samples";
        } else {
          s.path = sampledPath(sk, q);
          s.path_info["interpolation"] = sv.size() >= 4 ? "not-a-knot cubic spline" : "natural cubic spline";
        }
        s.path_info["source"] = "samples";
        s.path_info["samples"] = sv.size();
      } else {
        f.fail("the CSV file has neither a column 't' (a trajectory) nor 's' (path samples)");
      }
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::BadInput || !e.where().file.empty()) throw;
      f.fail(e.message());
    }
    s.path_info["file"] = f.string();
  }
  if (n > 0 && s.path->dof() != n) v.fail("the path has " + std::to_string(s.path->dof()) + " joints, the robot " + std::to_string(n));
  s.path_info["s_start"] = s.path->sStart();
  s.path_info["s_end"] = s.path->sEnd();
  s.path_info["corners"] = s.path->corners();
}

Setup readSetup(const Value& root, const ProblemContext& context) {
  Setup s;
  if (root.has("robot")) s.robot = std::make_shared<const Robot>(context.robot(root));
  ToppProblem& p = s.problem;
  p.dynamics = {true, Armature::full, false};
  if (auto m = root.find("model")) {
    m->allowKeys({"gravity", "armature", "friction"});
    if (!s.robot) m->fail("'model' needs a 'robot'");
    if (auto g = m->find("gravity")) p.dynamics.gravity = g->boolean();
    if (auto a = m->find("armature")) p.dynamics.armature = readArmature(*a);  // full | reflected | none
    if (auto f = m->find("friction")) p.dynamics.friction = f->choice({"none", "coulomb"}) == "coulomb";
  }
  if (s.robot && p.dynamics.friction)
    for (const Actuator& a : s.robot->actuators) s.viscous_warning = s.viscous_warning || a.B != 0;

  readPath(root.at("path", "the geometric path {type: line | polyline | spline | file, ...}"), context, s);
  const int n = s.path->dof();

  const std::optional<Value> limits = root.find("limits");
  if (limits) limits->allowKeys({"qd_max", "qdd_max", "qdd_min", "tau_max", "tau_min"});
  auto limit = [&](const char* key, double trajkit::JointLimits::*member, bool negative) -> VecX {
    if (limits)
      if (auto v = limits->find(key)) return readLimit(*v, n, negative);
    return member ? robotLimit(s.robot.get(), member) : VecX();
  };
  p.limits.qd_max = limit("qd_max", &trajkit::JointLimits::qd_max, false);
  p.limits.qdd_max = limit("qdd_max", &trajkit::JointLimits::qdd_max, false);
  p.limits.qdd_min = limit("qdd_min", nullptr, true);
  p.limits.tau_max = limit("tau_max", &trajkit::JointLimits::tau_max, false);
  if (limits)
    if (auto v = limits->find("tau_min")) {
      if (!isNull(*v)) p.limits.tau_min = v->isScalar() ? VecX::Constant(n, v->number()) : v->vector(n);
      if (p.limits.tau_min.size() && !p.limits.tau_max.size()) v->fail("tau_min needs tau_max");
      for (int i = 0; i < p.limits.tau_min.size(); ++i)
        if (!(p.limits.tau_min[i] < p.limits.tau_max[i]))
          v->fail("expected tau_min < tau_max (joint " + std::to_string(i + 1) + ")");
    }
  if (p.limits.hasTorque() && !s.robot) (limits ? *limits : root).fail("torque limits need a 'robot'");
  if (!p.limits.qd_max.size() && !p.limits.qdd_max.size() && !p.limits.hasTorque())
    (limits ? *limits : root).fail("no limits: give qd_max, qdd_max or tau_max (or a robot whose file has them)");

  if (auto b = root.find("boundary")) {
    b->allowKeys({"sd_start", "sd_end"});
    if (auto x = b->find("sd_start")) p.sd_start = x->nonNegative();
    if (auto x = b->find("sd_end")) p.sd_end = x->nonNegative();
  }

  const std::optional<Value> disc = root.find("discretisation");
  if (disc) disc->allowKeys({"intervals", "grid", "scheme"});
  if (disc && disc->has("intervals")) {
    const Value iv = disc->at("intervals", "");
    s.intervals = iv.integer();
    if (s.intervals < 2) iv.fail("expected at least 2 intervals");
  }
  if (disc && disc->has("scheme")) {
    const std::string scheme = disc->at("scheme", "").choice({"midpoint", "interpolation", "collocation"});
    p.scheme = scheme == "midpoint" ? ToppScheme::Midpoint : scheme == "interpolation" ? ToppScheme::Interpolation : ToppScheme::Collocation;
  }
  const bool corners = !s.path->corners().empty();
  s.grid_kind = corners ? "breakpoints" : "uniform";
  std::optional<Value> gridKey = disc ? disc->find("grid") : std::nullopt;
  if (gridKey && gridKey->isSequence()) {
    if (disc->has("intervals")) disc->at("intervals", "").fail("give either intervals or an explicit grid");
    const VecX g = gridKey->vector();
    p.grid.assign(g.data(), g.data() + g.size());
    s.grid_kind = "explicit";
    s.intervals = static_cast<int>(g.size()) - 1;
  } else {
    if (gridKey) s.grid_kind = gridKey->choice({"uniform", "breakpoints"});
    p.grid = s.grid_kind == "uniform" ? uniformGrid(*s.path, s.intervals) : breakpointGrid(*s.path, s.intervals);
  }

  if (auto m = root.find("method")) s.method = m->choice({"reachability", "convex", "both"});
  if (auto o = root.find("objective")) {  // J = w_T·T + w_E·∫‖τ‖²_W dt (§O4.3)
    o->allowKeys({"time", "energy"});
    if (auto x = o->find("time")) s.problem.w_time = x->nonNegative();
    if (auto x = o->find("energy")) {
      s.problem.w_energy = x->nonNegative();
      if (s.problem.w_energy > 0 && s.method != "convex") x->fail("energy > 0 requires method: convex (the reachability passes are time-optimal only)");
      if (s.problem.w_energy > 0 && !s.problem.limits.hasTorque()) x->fail("the energy term needs torque limits (limits.tau_max), which also normalise it");
    }
    if (!(s.problem.w_time + s.problem.w_energy > 0)) o->fail("expected time > 0 or energy > 0");
  }
  if (auto sv = root.find("solver")) {
    sv->allowKeys({"tol", "max_iter"});
    if (s.method == "reachability") sv->fail("solver options apply to method: convex or both");
    if (auto x = sv->find("tol")) s.solver.tol = x->positive();
    if (auto x = sv->find("max_iter")) {
      s.solver.max_iter = x->integer();
      if (s.solver.max_iter < 1) x->fail("expected a positive iteration count");
    }
  }
  if (auto o = root.find("output")) {
    o->allowKeys({"sample_dt"});
    if (auto x = o->find("sample_dt")) s.sample_dt = x->positive();
  }

  // Pre-solve checks (limits, grid, static torques at the gridpoints), at their keys.
  const ToppProblem bound = s.bind();
  try {
    validate(bound);
    buildStageRows(computePathCoefficients(bound), bound);
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::BadInput) throw;
    const std::string& m = e.message();
    if (m.find("torque") != std::string::npos && limits && limits->has("tau_max")) limits->at("tau_max", "").fail(m);
    if (m.find("grid") != std::string::npos || m.find("corner") != std::string::npos) (gridKey ? *gridKey : disc ? *disc : root).fail(m);
    if (m.rfind("boundary", 0) == 0 && root.has("boundary")) root.at("boundary", "").fail(m);
    (limits ? *limits : root).fail(m);
  }
  return s;
}

nlohmann::json numberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
nlohmann::json ratiosJson(const VecX& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(numberOrNull(v[i]));
  return a;
}

nlohmann::json solverJson(const SolveSummary& s) {
  return {{"name", "ipopt"},
          {"version", ipoptVersion()},
          {"linear_solver", "mumps"},
          {"return_code", s.return_code},
          {"return_name", s.return_name},
          {"solver_return", s.solver_return},
          {"iterations", s.iterations},
          {"evaluations", {{"f", s.evals.f}, {"grad_f", s.evals.grad_f}, {"g", s.evals.g}, {"jac_g", s.evals.jac_g}, {"h", s.evals.h}}},
          {"timings", {{"wall_time_s", s.wall_time}, {"cpu_time_s", s.cpu_time}, {"eval_time_s", s.eval_time}}},
          {"final",
           {{"objective", s.objective},
            {"constraint_violation", s.constraint_violation},
            {"dual_infeasibility", s.dual_infeasibility},
            {"complementarity", s.complementarity}}}};
}

nlohmann::json failureJson(const ToppResult& r) {
  if (!r.failed_at) return nullptr;
  return {{"k", r.failed_at->k}, {"s", r.failed_at->s}, {"binding", r.failed_at->binding}};
}

void solve(const Setup& setup, Output& out, const ProblemContext& context) {
  const ToppProblem p = setup.bind();
  const int n = p.path->dof();
  if (setup.viscous_warning && !context.quiet)
    std::fprintf(stderr, "trajkit: warning: viscous friction (actuator B) is not part of the path-timing rows; "
                         "the torques of trajectory.csv include it\n");
  std::optional<ToppResult> reach, cvx;
  if (setup.method != "convex") {
    reach = solveToppReachability(p);
    if (!reach->ok()) throwNumerical("path timing failed (" + std::string(name(reach->status)) + "): " + reach->message);
  }
  if (setup.method != "reachability") {
    std::vector<double> start;
    if (reach) {  // §O4.5: start from half the reachability solution
      start = reach->b;
      for (double& b : start) b *= 0.5;
    }
    cvx = solveToppConvex(p, setup.solver, reach ? &start : nullptr);
    if (!cvx->ok()) throwNumerical("path timing failed (convex, " + std::string(name(cvx->status)) + "): " + cvx->message);
    if (cvx->status == Status::Acceptable && !context.quiet) std::fprintf(stderr, "trajkit: warning: %s\n", cvx->message.c_str());
  }
  const ToppResult& r = reach ? *reach : *cvx;
  const ToppTrajectory tr = sampleToppTrajectory(p, r, setup.sample_dt);
  const ToppLimitRatios lr = toppLimitRatios(p, r, 10);

  nlohmann::json& j = out.result();
  j["robot"] = p.robot ? nlohmann::json(p.robot->name) : nlohmann::json(nullptr);
  j["n"] = n;
  j["status"] = name(r.status);
  j["message"] = r.message;
  j["exit_code"] = 0;
  j["duration"] = r.duration;
  j["method"] = setup.method;
  if (p.w_energy > 0)
    j["objective"] = {{"time", p.w_time}, {"energy", p.w_energy}, {"energy_integral", r.energy},
                      {"value", p.w_time * r.duration + p.w_energy * r.energy}, {"normalise", "limits"}};
  j["model"] = p.robot ? nlohmann::json{{"gravity", p.dynamics.gravity},
                                        {"armature", armatureName(p.dynamics.armature)},
                                        {"friction", p.dynamics.friction ? "coulomb" : "none"}}
                       : nlohmann::json(nullptr);
  j["path"] = setup.path_info;
  j["discretisation"] = {{"intervals", static_cast<int>(p.grid.size()) - 1}, {"gridpoints", p.grid.size()}, {"grid", setup.grid_kind},
                         {"scheme", toString(p.scheme)}};
  j["boundary"] = {{"sd_start", p.sd_start}, {"sd_end", p.sd_end}};
  auto limitJson = [](const VecX& v) { return v.size() ? ratiosJson(v) : nlohmann::json(nullptr); };
  j["limits"] = {{"qd_max", limitJson(p.limits.qd_max)},
                 {"qdd_max", limitJson(p.limits.qdd_max)},
                 {"qdd_min", limitJson(p.limits.qdd_min)},
                 {"tau_max", limitJson(p.limits.tau_max)},
                 {"tau_min", limitJson(p.limits.tau_min)},
                 {"samples_per_interval", lr.per_interval},
                 {"qd_ratio_points", ratiosJson(lr.qd_points)},
                 {"qd_ratio_between_points", ratiosJson(lr.qd_between)},
                 {"qdd_ratio_points", ratiosJson(lr.qdd_points)},
                 {"qdd_ratio_between_points", ratiosJson(lr.qdd_between)},
                 {"tau_ratio_points", p.robot ? ratiosJson(lr.tau_points) : nlohmann::json(nullptr)},
                 {"tau_ratio_between_points", p.robot ? ratiosJson(lr.tau_between) : nlohmann::json(nullptr)}};
  double worst = 0;
  for (const VecX* v : {&lr.qd_between, &lr.qdd_between, &lr.tau_between})
    for (Eigen::Index i = 0; i < v->size(); ++i)
      if (std::isfinite((*v)[i])) worst = std::max(worst, (*v)[i]);
  j["limits"]["max_ratio_between_points"] = worst;
  j["limits"]["exceeded_between_points"] = worst > 1 + 1e-9;
  if (reach)
    j["reachability"] = {{"status", name(reach->status)}, {"duration", reach->duration}, {"failed_at", failureJson(*reach)},
                         {"timings", {{"runtime_setup_s", reach->runtime_setup}, {"runtime_solve_s", reach->runtime_solve}}}};
  else
    j["reachability"] = nullptr;
  if (cvx) {
    j["convex"] = {{"status", name(cvx->status)}, {"duration", cvx->duration}, {"solver", solverJson(*cvx->convex)},
                   {"timings", {{"runtime_setup_s", cvx->runtime_setup}, {"runtime_solve_s", cvx->runtime_solve}}}};
  } else {
    j["convex"] = nullptr;
  }
  if (reach && cvx) {
    double db = 0, bmax = 0;
    for (std::size_t k = 0; k < reach->b.size(); ++k) {
      db = std::max(db, std::abs(reach->b[k] - cvx->b[k]));
      bmax = std::max(bmax, reach->b[k]);
    }
    j["comparison"] = {{"duration_reachability", reach->duration}, {"duration_convex", cvx->duration},
                       {"relative_difference", (cvx->duration - reach->duration) / reach->duration},
                       {"max_b_difference", db}, {"max_b", bmax}};
  }
  j["samples"] = tr.size();
  j["timings"]["setup_s"] = r.runtime_setup;
  j["timings"]["solve_s"] = r.runtime_solve;

  // trajectory.csv: t, q, q̇, q̈ (, τ)
  std::vector<std::pair<std::string, MatX>> extra;
  if (p.robot) extra.push_back({"tau", tr.tau});
  out.addTable("trajectory.csv", jointTrajectoryTable({tr.t, tr.q, tr.qd, tr.qdd}, extra));
  // q̇ = q′ṡ is continuous (ṡ is, and b = 0 at a corner of the path); q̈ = q′s̈ + q″ṡ² steps
  // with s̈ = a_k at every gridpoint (spec/70 O4.8).
  writeContinuity(out, {tr.t, tr.q, tr.qd, tr.qdd}, {ContinuityGuarantee{true, true, false}}, {}, context.quiet);

  // phase_plane.csv: k, s, b, sd, a (on [s_k, s_{k+1}]; the last row repeats a_{N−1}), t, b_max (, K_lo, K_hi)
  const int K = static_cast<int>(r.s.size());
  Table pp;
  pp.header = {"k", "s", "b", "sd", "a", "t", "b_max"};
  if (reach) {
    pp.header.push_back("K_lo");
    pp.header.push_back("K_hi");
  }
  pp.rows.resize(K, static_cast<Eigen::Index>(pp.header.size()));
  for (int k = 0; k < K; ++k) {
    pp.rows(k, 0) = k;
    pp.rows(k, 1) = r.s[k];
    pp.rows(k, 2) = r.b[k];
    pp.rows(k, 3) = std::sqrt(std::max(r.b[k], 0.0));
    pp.rows(k, 4) = r.a[std::min(k, K - 2)];
    pp.rows(k, 5) = r.t[k];
    pp.rows(k, 6) = r.b_max[k];
    if (reach) {
      pp.rows(k, 7) = reach->controllable[k][0];
      pp.rows(k, 8) = reach->controllable[k][1];
    }
  }
  out.addTable("phase_plane.csv", pp);

  // limit_ratios.csv: t, |q̇_i|/q̇max_i (, τ_i against its bound), for the plot
  Table lt;
  lt.header = {"t"};
  std::vector<int> qdCols, tauCols;
  for (int i = 0; i < n; ++i)
    if (p.limits.qd_max.size() && std::isfinite(p.limits.qd_max[i])) qdCols.push_back(i);
  if (p.robot && p.limits.tau_max.size())
    for (int i = 0; i < n; ++i)
      if (std::isfinite(p.limits.tau_max[i])) tauCols.push_back(i);
  for (int i : qdCols) lt.header.push_back("qd_ratio" + std::to_string(i + 1));
  for (int i : tauCols) lt.header.push_back("tau_ratio" + std::to_string(i + 1));
  lt.rows.resize(tr.size(), static_cast<Eigen::Index>(lt.header.size()));
  for (Eigen::Index m = 0; m < tr.size(); ++m) {
    Eigen::Index c = 0;
    lt.rows(m, c++) = tr.t[m];
    for (int i : qdCols) lt.rows(m, c++) = tr.qd(m, i) / p.limits.qd_max[i];
    for (int i : tauCols) {
      const double lo = p.limits.tau_min.size() ? p.limits.tau_min[i] : -p.limits.tau_max[i];
      const double tau = tr.tau(m, i);
      lt.rows(m, c++) = tau >= 0 ? tau / p.limits.tau_max[i] : (lo < 0 ? -tau / lo : 0.0);
    }
  }
  out.addTable("limit_ratios.csv", lt);

  const std::string title = p.robot ? p.robot->name : std::string("path");
  Plot q{"q.png", title + ": joint positions (time-optimal)", "trajectory.csv", 0, {}, "t [s]", "q [rad | m]"};
  Plot qd{"qd.png", title + ": joint velocities", "trajectory.csv", 0, {}, "t [s]", "qd [rad/s | m/s]"};
  for (int i = 0; i < n; ++i) {
    q.y_columns.push_back(1 + i);
    qd.y_columns.push_back(1 + n + i);
  }
  out.addPlot(q);
  out.addPlot(qd);
  if (lt.header.size() > 1) {
    Plot ratio{"limit_ratios.png", title + ": qd/qd_max and tau/tau_max (signed side)", "limit_ratios.csv", 0, {}, "t [s]", "ratio"};
    for (std::size_t c = 1; c < lt.header.size(); ++c) ratio.y_columns.push_back(static_cast<int>(c));
    out.addPlot(ratio);
  }
  Plot phase{"phase_plane.png", title + ": phase plane b = sd^2 with b_max" + std::string(reach ? " and the controllable band" : ""),
             "phase_plane.csv", 1, {2, 6}, "s", "b = sd^2 [1/s^2]"};
  if (reach) {
    phase.y_columns.push_back(7);
    phase.y_columns.push_back(8);
  }
  out.addPlot(phase);
}

}  // namespace

ProblemKind optimizePathTimingKind() {
  ProblemKind kind;
  kind.name = "optimize.path_timing";
  kind.summary = "time-optimal timing of a fixed joint path under velocity, acceleration and torque limits (TOPP)";
  kind.keys = {"robot", "model", "path", "limits", "boundary", "discretisation", "method", "objective", "solver", "output"};
  kind.parse = [](const Value& root, const ProblemContext& context) -> Job {
    const Setup setup = readSetup(root, context);
    return [setup, context](Output& out) { solve(setup, out, context); };
  };
  return kind;
}

}  // namespace trajkit::io

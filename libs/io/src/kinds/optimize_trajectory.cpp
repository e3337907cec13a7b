// optimize.trajectory: minimum-time / energy / jerk / acceleration trajectories by direct
// collocation over the robot's inverse dynamics, solved with Ipopt (spec/70 §O2–§O3, §O5,
// §O9.1, §O9.3–§O9.4). Parsing checks everything (§O3.2, §O5.3) before the job solves.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "common.hpp"
#include "continuity_output.hpp"
#include "kinds.hpp"
#include "optimize_clearance.hpp"
#include "plan_common.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/optimize/trajectory_optimizer.hpp"

namespace trajkit::io {
namespace {

using namespace trajkit::optimize;

constexpr double kInf = std::numeric_limits<double>::infinity();

bool isNull(const Value& v) { return !v.isMap() && !v.isSequence() && !v.isScalar(); }

/// A limit vector: list of n | one number for every joint | null (no limit) | robot.
VecX readLimit(const std::optional<Value>& v, const VecX& robotValue, int n, bool positive, double nullValue) {
  if (!v) return robotValue;
  if (isNull(*v)) return VecX::Constant(n, nullValue);
  VecX x;
  if (v->isScalar()) {
    if (v->string() == "robot") return robotValue;
    x = VecX::Constant(n, v->number());
  } else {
    x = v->vector(n);
  }
  if (positive)
    for (int i = 0; i < n; ++i)
      if (!(x[i] > 0)) v->fail("joint " + std::to_string(i + 1) + " is " + std::to_string(x[i]) + "; expected a positive limit or null");
  return x;
}

/// `qd:` / `qdd:` of a boundary state: a vector, 0, or (where allowed) free.
std::optional<VecX> readRate(const std::optional<Value>& v, int n, bool allowFree, std::optional<VecX> dflt) {
  if (!v) return dflt;
  if (v->isScalar() && allowFree && v->string() == "free") return std::nullopt;
  if (v->isScalar()) {
    if (v->number() != 0) v->fail(allowFree ? "expected a list, 0 or free" : "expected a list or 0");
    return VecX::Zero(n);
  }
  return v->vector(n);
}

/// A tool-frame target (§O2.6, §O9.1): `frame` (T_BE′ in the base frame), `tool` (T_mE′,
/// default the robot's), `match` (subset of x, y, z plus at most one of rot | z_axis; default
/// [x, y, z, rot]), `tolerance: {position, orientation}` (default 0: equalities).
FrameTarget readFrameTarget(const Value& v, const Robot& robot) {
  FrameTarget t;
  t.target = v.at("frame", "").frame();
  t.tool = v.has("tool") ? v.at("tool", "").frame() : robot.tool;
  if (auto m = v.find("match")) {
    t.position = {false, false, false};
    t.orientation = FrameTarget::Orientation::None;
    for (const Value& item : m->list(1)) {
      const std::string c = item.choice({"x", "y", "z", "rot", "z_axis"});
      if (c == "rot" || c == "z_axis") {
        if (t.orientation != FrameTarget::Orientation::None) item.fail("match takes at most one of rot | z_axis");
        t.orientation = c == "rot" ? FrameTarget::Orientation::Full : FrameTarget::Orientation::ZAxis;
      } else {
        bool& b = t.position[static_cast<std::size_t>(c[0] - 'x')];
        if (b) item.fail("'" + c + "' is listed twice");
        b = true;
      }
    }
  }
  if (auto tol = v.find("tolerance")) {
    tol->allowKeys({"position", "orientation"});
    if (auto x = tol->find("position")) t.position_tol = x->nonNegative();
    if (auto x = tol->find("orientation")) t.orientation_tol = x->nonNegative();
  }
  return t;
}

BoundaryState readState(const Value& v, int n, KeyLocations& keys, const std::string& key) {
  v.allowKeys({"q", "qd", "qdd"});
  BoundaryState s;
  const Value q = v.at("q", "joint positions");
  s.q = q.angles(n);
  keys.add(key + ".q", q);
  keys.add(key, v);
  s.qd = readRate(v.find("qd"), n, true, VecX::Zero(n));
  s.qdd = readRate(v.find("qdd"), n, true, std::nullopt);
  if (auto x = v.find("qd")) keys.add(key + ".qd", *x);
  if (auto x = v.find("qdd")) keys.add(key + ".qdd", *x);
  return s;
}

struct Setup {
  Robot robot;
  CollocationProblem problem;
  SolverOptions solver;
  std::string guess_from = "planner";
  BlendKind blend = BlendKind::Quartic;
  bool time_scaling = true;
  std::optional<JointSamples> guess_samples;
  double sample_dt = 0.001;
  bool write_trajectory = true, write_nodes = true, write_plot = true, write_ipopt_log = false;
  std::string reg_torque = "auto";
  std::vector<std::string> warnings;
  std::optional<ClearanceSetup> clearance;  ///< `collision:` given: clearance rows (spec/80 §S4.5)
};

std::string schemeName(Scheme s) {
  switch (s) {
    case Scheme::Trapezoidal: return "trapezoidal";
    case Scheme::HermiteSimpson: return "hermite_simpson";
    case Scheme::LinearAcceleration: return "linear_acceleration";
  }
  return "trapezoidal";
}

nlohmann::json ratios(const VecX& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(std::isnan(v[i]) ? nlohmann::json() : nlohmann::json(v[i]));
  return a;
}

Setup parse(const Value& root, const ProblemContext& context) {
  Setup s;
  s.robot = context.robot(root);
  const int n = s.robot.dof();
  CollocationProblem& p = s.problem;
  s.clearance = readClearanceSetup(root, context, s.robot);
  KeyLocations keys;

  if (auto m = root.find("model")) {
    m->allowKeys({"gravity", "armature", "friction"});
    if (auto x = m->find("gravity")) p.dynamics.gravity = x->boolean();
    if (auto x = m->find("armature")) p.dynamics.armature = readArmature(*x);
    // none, or both: the robot file's viscous and Coulomb friction (Coulomb regularised by
    // its Tc_velocity); viscous-only / Coulomb-only are not separable in the dynamics yet.
    p.dynamics.friction = m->find("friction") && m->find("friction")->choice({"none", "both"}) == "both";
  } else {
    p.dynamics.friction = false;
  }

  const optimize::JointLimits robotLimits = fromRobot(s.robot);
  p.limits = robotLimits;
  if (auto l = root.find("limits")) {
    l->allowKeys({"q_min", "q_max", "qd_max", "qdd_max", "tau_max", "tau_min"});
    p.limits.q_min = readLimit(l->find("q_min"), robotLimits.q_min, n, false, -kInf);
    p.limits.q_max = readLimit(l->find("q_max"), robotLimits.q_max, n, false, kInf);
    p.limits.qd_max = readLimit(l->find("qd_max"), robotLimits.qd_max, n, true, kInf);
    p.limits.qdd_max = readLimit(l->find("qdd_max"), robotLimits.qdd_max, n, true, kInf);
    p.limits.tau_max = readLimit(l->find("tau_max"), robotLimits.tau_max, n, true, kInf);
    p.limits.tau_min = readLimit(l->find("tau_min"), -p.limits.tau_max, n, false, -kInf);
    if (auto x = l->find("tau_min"); x && x->isScalar() && !isNull(*x) && x->string() == "robot") p.limits.tau_min = -p.limits.tau_max;
    for (const char* k : {"q_min", "q_max", "qd_max", "qdd_max", "tau_max", "tau_min"})
      if (auto x = l->find(k)) keys.add(std::string("limits.") + k, *x);
    keys.add("limits", *l);
    for (int i = 0; i < n; ++i) {
      if (!(p.limits.tau_max[i] > p.limits.tau_min[i]))
        (l->find("tau_min") ? *l->find("tau_min") : l->at("tau_max", ""))
            .fail("joint " + std::to_string(i + 1) + ": tau_min = " + std::to_string(p.limits.tau_min[i]) +
                  " is not below tau_max = " + std::to_string(p.limits.tau_max[i]));
      if (!(p.limits.q_max[i] > p.limits.q_min[i]))
        (l->find("q_max") ? *l->find("q_max") : *l)
            .fail("joint " + std::to_string(i + 1) + ": q_min is not below q_max");
    }
  }

  p.start = readState(root.at("start", "the start state {q: [...], qd: 0, qdd: free}"), n, keys, "start");
  {
    const Value goal = root.at("goal", "the goal state {q: [...] | frame: FRAME, qd: 0, qdd: free}");
    if (goal.has("q") == goal.has("frame"))
      goal.fail("expected exactly one of 'q' (a joint vector) or 'frame' (the tool frame T_BE in the base frame)");
    if (goal.has("q")) {
      for (const char* k : {"tool", "match", "tolerance", "branch"})
        if (goal.has(k)) goal.at(k, "").fail(std::string("'") + k + "' applies to a 'frame' goal only");
      p.goal = readState(goal, n, keys, "goal");
    } else {
      goal.allowKeys({"frame", "tool", "match", "tolerance", "branch", "qd", "qdd"});
      if (auto b = goal.find("branch")) b->choice({"auto"});
      p.goal.frame = readFrameTarget(goal, s.robot);
      p.goal.q = p.start.q;
      p.goal.qd = readRate(goal.find("qd"), n, true, VecX::Zero(n));
      p.goal.qdd = readRate(goal.find("qdd"), n, true, std::nullopt);
      keys.add("goal", goal);
      keys.add("goal.q", goal.at("frame", ""));
      if (auto x = goal.find("qd")) keys.add("goal.qd", *x);
      if (auto x = goal.find("qdd")) keys.add("goal.qdd", *x);
    }
  }
  if (auto vias = root.find("vias")) {
    const std::vector<Value> items = vias->list();
    for (std::size_t k = 0; k < items.size(); ++k) {
      const Value& v = items[k];
      const std::string key = "vias[" + std::to_string(k) + "]";
      v.allowKeys({"q", "frame", "tool", "match", "tolerance", "time", "stop", "intervals"});
      if (v.has("q") == v.has("frame"))
        v.fail("expected exactly one of 'q' (a joint vector) or 'frame' (the tool frame T_BE in the base frame)");
      Via via;
      if (v.has("q")) {
        for (const char* k : {"tool", "match", "tolerance"})
          if (v.has(k)) v.at(k, "").fail(std::string("'") + k + "' applies to a 'frame' via only");
        via.q = v.at("q", "the via's joint positions").angles(n);
      } else {
        via.frame = readFrameTarget(v, s.robot);
      }
      if (auto t = v.find("time"); t && !(t->isScalar() && t->string() == "free")) via.time = t->positive();
      if (auto x = v.find("stop")) via.stop = x->boolean();
      if (auto x = v.find("intervals")) {
        via.intervals = x->integer();
        if (*via.intervals < 1) x->fail("expected at least 1 interval");
      }
      keys.add(key, v);
      keys.add(key + ".q", v.at(v.has("q") ? "q" : "frame", ""));
      if (auto t = v.find("time")) keys.add(key + ".time", *t);
      p.vias.push_back(via);
    }
  }

  if (auto t = root.find("time")) {
    t->allowKeys({"mode", "T", "bounds", "initial"});
    keys.add("time", *t);
    p.time.fixed = t->find("mode") && t->find("mode")->choice({"free", "fixed"}) == "fixed";
    if (p.time.fixed) {
      const Value T = t->at("T", "the fixed duration in s");
      p.time.T = T.positive();
      keys.add("time.T", T);
      if (t->has("bounds")) t->at("bounds", "").fail("bounds apply to a free duration only (time.mode: fixed)");
    } else if (auto T = t->find("T"); T && !isNull(*T)) {
      T->fail("T is the fixed duration; with time.mode: free use bounds or initial");
    }
    if (auto b = t->find("bounds")) {
      const VecX bb = b->vector(2);
      if (!(bb[0] > 0) || !(bb[1] > bb[0])) b->fail("expected [T_min, T_max] with 0 < T_min < T_max");
      p.time.T_min = bb[0], p.time.T_max = bb[1], p.time.T_max_given = true;
      keys.add("time.bounds", *b);
    }
    if (auto x = t->find("initial"); x && !(x->isScalar() && x->string() == "auto")) p.time.initial = x->positive();
    if (auto x = t->find("mode")) keys.add("time.mode", *x);
  }
  if (!p.time.fixed) keys.add("time.mode", root);

  if (auto o = root.find("objective")) {
    o->allowKeys({"time", "energy", "jerk", "acceleration", "normalise"});
    keys.add("objective", *o);
    if (auto x = o->find("time")) p.objective.time = x->nonNegative(), keys.add("objective.time", *x);
    if (auto x = o->find("energy")) p.objective.energy = x->nonNegative();
    if (auto x = o->find("jerk")) p.objective.jerk = x->nonNegative();
    if (auto x = o->find("acceleration")) p.objective.acceleration = x->nonNegative();
    if (auto x = o->find("normalise"))
      p.objective.normalise = x->choice({"limits", "none"}) == "none" ? Normalise::None : Normalise::Limits;
  } else {
    keys.add("objective", root);
  }
  p.objective.reg_torque = p.objective.time > 0 ? 1e-2 : 0;  // auto (§O3.2 rule 3)
  if (auto r = root.find("regularisation")) {
    r->allowKeys({"torque", "jerk"});
    if (auto x = r->find("torque"); x && !(x->isScalar() && x->string() == "auto")) p.objective.reg_torque = x->nonNegative(), s.reg_torque = "given";
    if (auto x = r->find("jerk")) p.objective.reg_jerk = x->nonNegative();
  }

  if (auto tr = root.find("transcription")) {
    tr->allowKeys({"scheme", "dynamics", "torque_variables", "intervals"});
    if (auto x = tr->find("scheme")) {
      const std::string sc = x->choice({"trapezoidal", "hermite_simpson", "linear_acceleration"});
      p.scheme = sc == "hermite_simpson" ? Scheme::HermiteSimpson
                 : sc == "linear_acceleration" ? Scheme::LinearAcceleration : Scheme::Trapezoidal;
    }
    if (auto x = tr->find("dynamics")) {
      p.form = x->choice({"inverse", "forward"}) == "forward" ? DynamicsForm::Forward : DynamicsForm::Inverse;
      keys.add("transcription.dynamics", *x);
    }
    if (auto x = tr->find("torque_variables"); x && !x->boolean()) x->fail("only torque_variables: true is implemented");
    if (auto x = tr->find("intervals")) {
      p.intervals = x->integer();
      keys.add("transcription.intervals", *x);
      if (p.intervals < 2) x->fail("expected at least 2 intervals");
    }
  }
  keys.add("transcription.intervals", root);
  keys.add("transcription.dynamics", root);

  if (auto g = root.find("initial_guess")) {
    g->allowKeys({"from", "blend", "file", "time_scaling"});
    if (auto x = g->find("from")) s.guess_from = x->choice({"planner", "straight", "file"});
    if (auto x = g->find("blend")) s.blend = x->choice({"quartic", "parabolic"}) == "parabolic" ? BlendKind::Parabolic : BlendKind::Quartic;
    if (auto x = g->find("time_scaling")) s.time_scaling = x->boolean();
    if (s.guess_from == "file") {
      const Value f = g->at("file", "a trajectory.csv (columns t, q1.., qd1.., qdd1..)");
      const Table t = readCsv(context.resolve(f.string()), f.where());
      JointSamples js;
      js.t = t.rows.col(0);
      js.q.resize(t.rows.rows(), n), js.qd.resize(t.rows.rows(), n), js.qdd.resize(t.rows.rows(), n);
      for (const char* prefix : {"q", "qd", "qdd"})
        for (int i = 0; i < n; ++i) {
          const int c = t.column(prefix + std::to_string(i + 1));
          if (c < 0) f.fail(std::string("the CSV file has no column '") + prefix + std::to_string(i + 1) + "'");
          MatX& m = prefix == std::string("q") ? js.q : prefix == std::string("qd") ? js.qd : js.qdd;
          m.col(i) = t.rows.col(c);
        }
      if (t.column("t") != 0) f.fail("the CSV file's first column must be 't'");
      for (Eigen::Index k = 1; k < js.t.size(); ++k)
        if (!(js.t[k] > js.t[k - 1])) f.fail("times must increase strictly (row " + std::to_string(k + 2) + ")");
      s.guess_samples = js;
    } else if (g->has("file")) {
      g->at("file", "").fail("file is used only with from: file");
    }
  }

  if (auto so = root.find("solver")) {
    so->allowKeys({"tol", "constr_viol_tol", "max_iter", "max_cpu_time", "wall_time", "hessian", "mu_strategy",
                   "linear_solver", "scaling", "derivative_test", "options"});
    SolverOptions& o = s.solver;
    if (auto x = so->find("tol")) o.tol = x->positive();
    if (auto x = so->find("constr_viol_tol")) o.constr_viol_tol = x->positive();
    if (auto x = so->find("max_iter")) {
      o.max_iter = x->integer();
      if (o.max_iter < 0) x->fail("expected a non-negative iteration count");
    }
    if (auto x = so->find("max_cpu_time")) o.max_cpu_time = x->positive();
    if (auto x = so->find("wall_time"); x && !isNull(*x)) o.wall_time = x->positive();
    // §O2.10: auto = exact without a time term when the exact Hessian covers the problem (ID
    // form, joint-space goal and vias), else limited-memory; exact outside that scope is an error.
    if (auto x = so->find("hessian")) {
      const std::string h = x->choice({"auto", "limited_memory", "exact"});
      o.hessian = h == "exact" ? Hessian::Exact : h == "auto" ? Hessian::Auto : Hessian::LimitedMemory;
      bool frames = p.goal.frame.has_value();
      for (const Via& v : p.vias) frames = frames || v.frame.has_value();
      if (o.hessian == Hessian::Exact && (p.form == DynamicsForm::Forward || frames))
        x->fail("the exact Hessian covers dynamics: inverse with joint-space goal and vias only; expected limited_memory or auto");
    }
    if (auto x = so->find("mu_strategy")) o.mu_strategy = x->choice({"adaptive", "monotone"}) == "monotone" ? MuStrategy::Monotone : MuStrategy::Adaptive;
    if (auto x = so->find("linear_solver"))
      if (x->string() != "mumps")
        x->fail("'" + x->string() + "' is not available in this Ipopt build (Debian's 3.11.9 has no HSL, Pardiso or WSMP); expected mumps");
    if (auto x = so->find("scaling")) x->choice({"gradient"});
    if (auto x = so->find("derivative_test")) {
      const std::string d = x->choice({"none", "first_order", "second_order"});
      o.derivative_test = d == "first_order" ? DerivativeTest::FirstOrder : d == "second_order" ? DerivativeTest::SecondOrder : DerivativeTest::None;
      if (o.derivative_test == DerivativeTest::SecondOrder && o.hessian != Hessian::Exact)
        x->fail("second_order needs the exact Hessian (solver.hessian: exact); expected none or first_order");
    }
    if (auto opts = so->find("options")) {
      if (!opts->isMap() && !isNull(*opts)) opts->fail("expected a map of Ipopt option names to values");
      if (opts->isMap()) {
        // The whitelist of §O6.3 that makes sense per problem (names Ipopt registers).
        const std::vector<std::string> allowed = {
            "acceptable_tol", "acceptable_iter", "acceptable_constr_viol_tol", "acceptable_dual_inf_tol",
            "acceptable_compl_inf_tol", "acceptable_obj_change_tol", "mu_init", "mu_oracle", "nlp_scaling_max_gradient",
            "bound_relax_factor", "bound_push", "bound_frac", "print_frequency_iter", "limited_memory_max_history",
            "limited_memory_update_type", "limited_memory_initialization", "limited_memory_init_val",
            "limited_memory_max_skipping", "mumps_permuting_scaling", "mumps_scaling", "mumps_pivtol"};
        opts->allowKeys(allowed);
        for (const std::string& option : allowed) {
          auto x = opts->find(option);
          if (!x) continue;
          OptionType type{};
          isWhitelistedOption(option, &type);
          if (type == OptionType::Integer) o.extra[option] = x->integer();
          else if (type == OptionType::Number) o.extra[option] = x->number();
          else o.extra[option] = x->string();
        }
      }
    }
  }

  if (auto out = root.find("output")) {
    out->allowKeys({"sample_dt", "files"});
    if (auto x = out->find("sample_dt")) s.sample_dt = x->positive();
    if (auto f = out->find("files")) {
      s.write_trajectory = s.write_nodes = s.write_plot = false;
      for (const Value& item : f->list()) {
        const std::string w = item.choice({"trajectory", "nodes", "plot", "ipopt_log"});
        if (w == "ipopt_log") s.write_ipopt_log = true;
        if (w == "trajectory") s.write_trajectory = true;
        if (w == "nodes") s.write_nodes = true;
        if (w == "plot") s.write_plot = true;
      }
    }
  }

  if (s.clearance) s.clearance->options.checkDt = s.sample_dt;  // certified at the output rate (§S4.2)
  p.robot = &s.robot;
  try {
    guessFrameWaypoints(p);
    s.warnings = checkWellPosed(p);
  } catch (const Error& e) {
    keys.rethrow(e);
  }
  return s;
}

/// A temporary file for Ipopt's `output_file`, removed when it goes out of scope.
class IpoptLogFile {
 public:
  explicit IpoptLogFile(bool enabled) {
    if (!enabled) return;
    static int counter = 0;
    path_ = (std::filesystem::temp_directory_path() /
             ("trajkit-ipopt-" + std::to_string(getpid()) + "-" + std::to_string(++counter) + ".log"))
                .string();
  }
  ~IpoptLogFile() {
    if (!path_.empty()) std::filesystem::remove(path_);
  }
  IpoptLogFile(const IpoptLogFile&) = delete;
  IpoptLogFile& operator=(const IpoptLogFile&) = delete;
  const std::string& path() const { return path_; }
  std::string read() const {
    std::ifstream in(path_);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  std::string path_;
};

InitialGuess makeGuess(const Setup& s, const CollocationProblem& p) {
  InitialGuess g;
  if (s.guess_from == "planner") g = fromPlanner(p, s.blend);
  else if (s.guess_from == "straight") g = straight(p);
  else {
    const JointSamples& js = *s.guess_samples;
    g = fromSamples(p, std::vector<double>(js.t.data(), js.t.data() + js.t.size()), js.q, js.qd, js.qdd);
  }
  if (p.time.initial) g = withDuration(g, *p.time.initial);
  else if (s.time_scaling && s.guess_from != "file") g = scaleTime(g, hollerbachScale(*p.robot, p.dynamics, g, p.limits));
  return g;
}

void writeResult(const Setup& s, const CollocationProblem& p, const CollocationResult& r, Output& out, bool quiet) {
  const int n = p.dof();
  nlohmann::json& j = out.result();
  const SolveSummary& sm = r.summary;
  j["robot"] = s.robot.name;
  j["n"] = n;
  j["status"] = std::string(name(sm.status));
  j["message"] = sm.message;
  j["exit_code"] = exitCode(sm.status);
  j["duration"] = r.duration;
  j["objective"] = {{"value", r.objective.value},
                    {"terms", {{"time", r.objective.time}, {"energy", r.objective.energy}, {"jerk", r.objective.jerk},
                               {"acceleration", r.objective.acceleration}, {"regularisation", r.objective.regularisation}}},
                    {"regularisation_share", r.objective.value != 0 ? r.objective.regularisation / r.objective.value : 0.0},
                    {"weights", {{"time", p.objective.time}, {"energy", p.objective.energy}, {"jerk", p.objective.jerk},
                                 {"acceleration", p.objective.acceleration}, {"regularisation_torque", p.objective.reg_torque},
                                 {"regularisation_jerk", p.objective.reg_jerk}}},
                    {"normalise", p.objective.normalise == Normalise::Limits ? "limits" : "none"}};
  nlohmann::json phases = nlohmann::json::array();
  for (std::size_t k = 0; k < r.phase_durations.size(); ++k)
    phases.push_back({{"duration", r.phase_durations[k]}, {"intervals", r.phase_intervals[k]}, {"fixed", static_cast<bool>(r.phase_fixed[k])}});
  j["phases"] = phases;
  const TranscriptionInfo& t = r.transcription;
  std::ostringstream hash;
  hash << std::hex << t.structure_hash;
  j["transcription"] = {{"scheme", schemeName(p.scheme)}, {"dynamics", p.form == DynamicsForm::Forward ? "forward" : "inverse"}, {"torque_variables", true},
                        {"intervals", t.intervals}, {"points", t.points}, {"variables", t.variables},
                        {"constraints", t.constraints}, {"jacobian_nonzeros", t.jacobian_nonzeros},
                        {"hessian_nonzeros", t.hessian_nonzeros}, {"structure_hash", hash.str()}};
  nlohmann::json history = nlohmann::json::array();
  for (const IterationRecord& h : sm.history)
    history.push_back({{"iter", h.iter}, {"obj", h.obj}, {"inf_pr", h.inf_pr}, {"inf_du", h.inf_du}, {"mu", h.mu}});
  j["solver"] = {{"name", "ipopt"}, {"version", ipoptVersion()}, {"linear_solver", "mumps"},
                 {"return_code", sm.return_code}, {"return_name", sm.return_name}, {"solver_return", sm.solver_return},
                 {"iterations", sm.iterations},
                 {"evaluations", {{"f", sm.evals.f}, {"grad_f", sm.evals.grad_f}, {"g", sm.evals.g}, {"jac_g", sm.evals.jac_g}, {"h", sm.evals.h}}},
                 {"final", {{"constraint_violation", sm.constraint_violation}, {"dual_infeasibility", sm.dual_infeasibility},
                            {"complementarity", sm.complementarity}, {"kkt_error", sm.kkt_error}}},
                 {"options", {{"tol", s.solver.tol}, {"constr_viol_tol", s.solver.constr_viol_tol}, {"max_iter", s.solver.max_iter},
                              {"hessian_approximation", r.exact_hessian ? "exact" : "limited-memory"},
                              {"mu_strategy", s.solver.mu_strategy == MuStrategy::Adaptive ? "adaptive" : "monotone"}}},
                 {"history", history}};
  j["timings"]["solve_wall_s"] = sm.wall_time;
  j["timings"]["solve_cpu_s"] = sm.cpu_time;
  j["timings"]["eval_s"] = sm.eval_time;
  j["timings"]["jacobian_s"] = sm.jac_time;
  const LimitReport& L = r.limits;
  j["limits"] = {{"tau_ratio_points", ratios(L.tau_ratio_points)}, {"tau_ratio_between_points", ratios(L.tau_ratio_between_points)},
                 {"qd_ratio_points", ratios(L.qd_ratio_points)}, {"qd_ratio_between_points", ratios(L.qd_ratio_between_points)},
                 {"qdd_ratio_points", ratios(L.qdd_ratio_points)}, {"qdd_ratio_between_points", ratios(L.qdd_ratio_between_points)},
                 {"qdd_max_abs", toJson(L.qdd_max_abs)},
                 {"saturated_points", {{"tau", L.saturated_tau}, {"qd", L.saturated_qd}}},
                 {"exceeded_between_points", L.exceeded_between_points}};
  const auto frameJson = [](const std::optional<FrameError>& e, bool position) -> nlohmann::json {
    const double x = !e ? std::nan("") : position ? e->position : e->orientation;
    return std::isnan(x) ? nlohmann::json() : nlohmann::json(x);
  };
  j["boundary"] = {{"goal_position_error_m", frameJson(r.goal_frame_error, true)},
                   {"goal_orientation_error_rad", frameJson(r.goal_frame_error, false)},
                   {"max_node_mismatch", L.max_node_mismatch}, {"max_defect", L.max_defect},
                   {"max_dynamics_residual", L.max_dynamics_residual}};
  if (!p.vias.empty()) {
    nlohmann::json vias = nlohmann::json::array();
    double t = 0;
    for (std::size_t v = 0; v < p.vias.size(); ++v) {
      t += r.phase_durations[v];
      vias.push_back({{"time", t}, {"position_error_m", frameJson(r.via_frame_errors[v], true)},
                      {"orientation_error_rad", frameJson(r.via_frame_errors[v], false)}});
    }
    j["vias"] = vias;
  }
  j["initial_guess"] = {{"source", r.guess_source}, {"T0", r.guess_duration}, {"time_scale", r.guess_time_scale}};
  nlohmann::json viol = nlohmann::json::array();
  for (const Violation& v : sm.worst)
    viol.push_back({{"kind", v.kind}, {"joint", v.joint >= 0 ? nlohmann::json(v.joint + 1) : nlohmann::json()},
                    {"point", v.point >= 0 ? nlohmann::json(v.point) : nlohmann::json()},
                    {"t", std::isnan(v.t) ? nlohmann::json() : nlohmann::json(v.t)}, {"amount", v.amount}});
  j["violations"] = viol;
  std::vector<std::string> warnings = s.warnings;
  if (sm.status == Status::Acceptable) warnings.push_back(sm.message);
  if (L.exceeded_between_points)
    warnings.push_back("a limit is exceeded between the collocation points (see limits.*_between_points); the discrete "
                       "solution respects the limits at the points only");
  j["warnings"] = warnings;

  if (s.write_trajectory) {
    const SampledTrajectory st = r.sample(s.sample_dt);
    const JointSamples js{Eigen::Map<const VecX>(st.t.data(), static_cast<Eigen::Index>(st.t.size())), st.q, st.qd, st.qdd};
    out.addTable("trajectory.csv", jointTrajectoryTable(js, {{"tau", st.tau}}));
    // The interpolant of §O2.12: q̈ is continuous in every scheme (piecewise linear through the
    // nodes, or the HS quadratic); (T) integrates q, q̇ from each interval's start node, so at
    // the next node they step by the transcription error (boundary.max_node_mismatch).
    const bool exact = p.scheme != Scheme::Trapezoidal;
    writeContinuity(out, js, {ContinuityGuarantee{exact, exact, true}},
                    exact ? ContinuityNote{}
                          : ContinuityNote{"trapezoidal collocation (spec/70 O2.12): q and q̇ are integrated from each interval's"
                                           " start node and meet the next node only to the transcription error",
                                           "use `transcription: {scheme: linear_acceleration}` or more intervals"},
                    quiet);
    if (s.write_plot) {
      // τ/τ_max per joint (τ_min side for negative torques), the ratio the limits bound.
      Table ratio;
      ratio.header = {"t"};
      for (const std::string& c : jointColumns("tau_ratio", n)) ratio.header.push_back(c);
      ratio.rows.resize(static_cast<Eigen::Index>(st.t.size()), n + 1);
      for (std::size_t k = 0; k < st.t.size(); ++k) {
        const auto row = static_cast<Eigen::Index>(k);
        ratio.rows(row, 0) = st.t[k];
        for (int i = 0; i < n; ++i) {
          const double tau = st.tau(row, i);
          const double lim = tau >= 0 ? p.limits.tau_max[i] : -p.limits.tau_min[i];
          ratio.rows(row, 1 + i) = std::isfinite(lim) && lim > 0 ? tau / lim : 0.0;
        }
      }
      out.addTable("tau_ratio.csv", ratio);
      Plot q{"q.png", s.robot.name + ": joint positions", "trajectory.csv", 0, {}, "t [s]", "q [rad | m]"};
      Plot qd{"qd.png", s.robot.name + ": joint velocities", "trajectory.csv", 0, {}, "t [s]", "qd [rad/s | m/s]"};
      Plot tr{"tau_ratio.png", s.robot.name + ": torque / torque limit", "tau_ratio.csv", 0, {}, "t [s]", "tau / tau_max"};
      for (int i = 0; i < n; ++i) q.y_columns.push_back(1 + i), qd.y_columns.push_back(1 + n + i), tr.y_columns.push_back(1 + i);
      out.addPlot(q);
      out.addPlot(qd);
      out.addPlot(tr);
    }
  }
  if (s.write_nodes) {
    Table nodes;
    nodes.header = {"k", "kind", "phase", "t"};
    for (const char* prefix : {"q", "qd", "qdd", "tau"})
      for (const std::string& c : jointColumns(prefix, n)) nodes.header.push_back(c);
    const auto np = static_cast<Eigen::Index>(r.point_times.size());
    nodes.rows.resize(np, 4 + 4 * n);
    for (Eigen::Index k = 0; k < np; ++k) {
      const auto u = static_cast<std::size_t>(k);
      nodes.rows(k, 0) = static_cast<double>(k);
      nodes.rows(k, 1) = r.point_is_midpoint[u] ? 1 : 0;  // 0 node, 1 midpoint (HS)
      nodes.rows(k, 2) = r.point_phase[u];
      nodes.rows(k, 3) = r.point_times[u];
      nodes.rows.block(k, 4, 1, n) = r.q.row(k);
      nodes.rows.block(k, 4 + n, 1, n) = r.qd.row(k);
      nodes.rows.block(k, 4 + 2 * n, 1, n) = r.qdd.row(k);
      nodes.rows.block(k, 4 + 3 * n, 1, n) = r.tau.row(k);
    }
    out.addTable("nodes.csv", nodes);
  }
}

}  // namespace

ProblemKind optimizeTrajectoryKind() {
  ProblemKind kind;
  kind.name = "optimize.trajectory";
  kind.summary = "minimum-time/energy/jerk trajectories by direct collocation over the dynamics (Ipopt)";
  kind.keys = {"robot", "model", "limits", "start", "goal", "vias", "time", "objective", "regularisation",
               "transcription", "initial_guess", "solver", "output", "collision"};
  kind.parse = [](const Value& root, const ProblemContext& context) -> Job {
    auto setup = std::make_shared<Setup>(parse(root, context));
    setup->problem.robot = &setup->robot;
    // Progress on stderr only when it is a terminal (DESIGN.md), so captured stderr holds
    // only the warnings and the error line.
    const bool quiet = context.quiet || !isatty(STDERR_FILENO);
    return [setup, quiet](Output& out) {
      const Setup& s = *setup;
      const CollocationProblem& p = s.problem;
      const InitialGuess guess = makeGuess(s, p);
      for (const std::string& w : s.warnings)
        if (!quiet) std::fprintf(stderr, "trajkit: warning: %s\n", w.c_str());
      StderrProgress progress(10);
      // ipopt_log: Ipopt prints (file_print_level 5) into a private temporary file, which becomes
      // `ipopt.log` of the output, written atomically with everything else (or not at all).
      SolverOptions solver = s.solver;
      const IpoptLogFile log(s.write_ipopt_log);
      solver.log_file = log.path();
      std::unique_ptr<collision::CollisionWorld> world;
      std::optional<collision::ClearanceOptimizeResult> clearance;
      if (s.clearance) {  // the active-set loop with certification (spec/80 §S4.5)
        world = makeClearanceWorld(s.robot, *s.clearance);
        clearance = collision::optimizeWithClearance(*world, p, solver, guess, s.clearance->options, quiet ? nullptr : &progress);
      }
      const CollocationResult r = clearance ? clearance->result : solveTrajectory(p, solver, guess, quiet ? nullptr : &progress);
      if (s.write_ipopt_log) out.addText("ipopt.log", log.read());
      if (!succeeded(r.summary.status))
        throwNumerical(std::string(name(r.summary.status)) + ": " + r.summary.message);
      if (r.summary.status == Status::Acceptable && !quiet)
        std::fprintf(stderr, "trajkit: warning: %s\n", r.summary.message.c_str());
      writeResult(s, p, r, out, quiet);
      if (clearance) writeClearanceResult(*world, *s.clearance, *clearance, s.sample_dt, out);
    };
  };
  return kind;
}

}  // namespace trajkit::io

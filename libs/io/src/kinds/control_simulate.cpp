// control.simulate: one of the book's controllers (spec/40 §2–§4; laws in trajkit/control) in
// closed loop with the robot (trajkit/sim), tracking a joint or Cartesian reference, optionally
// against contact planes and with an estimated model. Writes simulation.csv, result.json
// (tracking errors, forces, Lyapunov function where the spec states one) and the plots.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "common.hpp"
#include "continuity_output.hpp"
#include "kinds.hpp"
#include "simulation_bounds.hpp"
#include "design_common.hpp"
#include "trajkit/control/decentralized_servo.hpp"
#include "trajkit/control/force_control.hpp"
#include "trajkit/control/free_motion.hpp"
#include "trajkit/control/joint_control.hpp"
#include "trajkit/control/slotine_li.hpp"
#include "trajkit/control/slotine_li_cartesian.hpp"
#include "trajkit/control/sliding_siso.hpp"
#include "trajkit/control/slotine_li_constrained.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/control/mrac.hpp"
#include "trajkit/control/opspace_constrained.hpp"
#include "trajkit/control/opspace_free.hpp"
#include "trajkit/control/opspace_redundant.hpp"
#include "trajkit/sim/signal_recorder.hpp"
#include "trajkit/dynamics/regressor.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/sim/lq_tracking.hpp"
#include "trajkit/sim/simulate.hpp"

namespace trajkit::io {
namespace {

// The controller types of spec/40 §9 this kind runs, by family.
const std::vector<std::string> kJointTypes = {"decentralized_servo", "computed_torque", "joint_pid", "sliding_siso", "sliding_robot", "perturbation_lq", "slotine_li_joint", "mrac"};
const std::vector<std::string> kCartesianTypes = {"rmac", "slotine_li_cartesian", "slotine_li_constrained", "stiffness", "impedance", "hybrid",
                                                  "opspace_free", "opspace_constrained", "opspace_redundant"};

bool isCartesian(const std::string& type) {
  return std::find(kCartesianTypes.begin(), kCartesianTypes.end(), type) != kCartesianTypes.end();
}

/// A gain: a number (the same for every entry) or a list of n numbers, each > 0 (or >= 0).
VecX readGain(const Value& c, const std::string& key, int n, bool allow_zero, std::optional<double> fallback = {}) {
  if (!c.has(key)) {
    if (fallback) return VecX::Constant(n, *fallback);
    c.at(key, "a gain: a number, or a list with one entry per coordinate");  // fails: missing
  }
  const Value v = c.at(key, "");
  VecX g = v.isScalar() ? VecX::Constant(n, v.number()) : v.vector(n);
  for (int i = 0; i < n; ++i)
    if (!(allow_zero ? g[i] >= 0 : g[i] > 0))
      v.fail(std::string("expected ") + (allow_zero ? "gains >= 0" : "positive gains") + ", got " + std::to_string(g[i]) +
             " at entry " + std::to_string(i + 1));
  return g;
}

const char* kAxisNames[6] = {"x", "y", "z", "rx", "ry", "rz"};

TaskSpace readTask(const Value& c, const Robot& robot) {
  TaskSpace task;
  if (auto t = c.find("task")) {
    task.rows.clear();
    for (const Value& r : t->list(1)) {
      const std::string a = r.choice({"x", "y", "z", "rx", "ry", "rz"});
      int idx = 0;
      while (a != kAxisNames[idx]) ++idx;
      if (std::find(task.rows.begin(), task.rows.end(), idx) != task.rows.end()) r.fail("task axis '" + a + "' given twice");
      task.rows.push_back(idx);
    }
  } else {
    task.rows = robot.dof() >= 6 ? std::vector<int>{0, 1, 2, 3, 4, 5}
                : robot.dof() == 2 ? std::vector<int>{0, 1}
                                   : std::vector<int>{0, 1, 2};
  }
  return task;
}

/// A Cartesian reference for the position rows of `task`: {csv: FILE} with px, py, pz (and
/// vx.., ax.. when present) or {samples: [{t, p: [..task rows..], v, a}]}.
Reference readCartesianReference(const Value& v, const ProblemContext& context, const TaskSpace& task) {
  v.allowKeys({"csv", "samples"});
  if (v.has("csv") == v.has("samples")) v.fail("expected exactly one of 'csv' (a trajectory file) or 'samples' (a list)");
  const int m = task.dim();
  VecX t;
  MatX x, xd, xdd;
  if (auto csv = v.find("csv")) {
    const Table tab = readCsv(context.resolve(csv->string()), csv->where());
    const int tc = tab.column("t");
    if (tc < 0) csv->fail("the CSV file has no column 't'");
    t = tab.rows.col(tc);
    x = xd = xdd = MatX::Zero(t.size(), m);
    const char* pos[3] = {"px", "py", "pz"};
    const char* vel[3] = {"vx", "vy", "vz"};
    const char* acc[3] = {"ax", "ay", "az"};
    for (int i = 0; i < m; ++i) {
      const int r = task.rows[static_cast<std::size_t>(i)];
      if (r >= 3) continue;
      const int c = tab.column(pos[r]);
      if (c < 0) csv->fail(std::string("the CSV file has no column '") + pos[r] + "' (a Cartesian controller reads px, py, pz [, vx.., ax..])");
      x.col(i) = tab.rows.col(c);
      if (int cv = tab.column(vel[r]); cv >= 0) xd.col(i) = tab.rows.col(cv);
      if (int ca = tab.column(acc[r]); ca >= 0) xdd.col(i) = tab.rows.col(ca);
    }
  } else {
    const std::vector<Value> items = v.at("samples", "").list(1);
    t.resize(items.size());
    x = xd = xdd = MatX::Zero(items.size(), m);
    std::vector<int> pos;  // task rows that are positions
    for (int i = 0; i < m; ++i)
      if (task.rows[static_cast<std::size_t>(i)] < 3) pos.push_back(i);
    for (std::size_t k = 0; k < items.size(); ++k) {
      items[k].allowKeys({"t", "p", "v", "a"});
      t[k] = items[k].at("t", "the sample time in s").number();
      // p, v, a: one entry per position axis of the task (rotation axes take `orientation`).
      auto put = [&](const char* key, MatX& dst, bool required) {
        if (!required && !items[k].has(key)) return;
        const VecX val = items[k].at(key, "one entry per position axis of the task, m (m/s, m/s^2)").vector(static_cast<int>(pos.size()));
        for (std::size_t i = 0; i < pos.size(); ++i) dst(static_cast<Eigen::Index>(k), pos[i]) = val[static_cast<Eigen::Index>(i)];
      };
      put("p", x, true);
      put("v", xd, false);
      put("a", xdd, false);
    }
  }
  for (Eigen::Index k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1])) v.fail("sample times must increase strictly (sample " + std::to_string(k) + ")");
  return Reference(t, x, xd, xdd);
}

std::vector<ContactPlane> readEnvironment(const std::optional<Value>& v) {
  std::vector<ContactPlane> planes;
  if (!v) return planes;
  for (const Value& p : v->list(1)) {
    p.allowKeys({"normal", "point", "stiffness", "damping"});
    ContactPlane c;
    const Value nv = p.at("normal", "the unit normal pointing into the environment");
    const VecX n = nv.vector(3);
    if (!(n.norm() > 0)) nv.fail("expected a non-zero normal");
    c.normal = Vec3(n).normalized();
    c.point = Vec3(p.at("point", "a point of the undeformed surface [x, y, z] in m").vector(3));
    c.stiffness = p.at("stiffness", "the environment stiffness K_E in N/m").positive();
    c.damping = p.has("damping") ? p.at("damping", "").nonNegative() : 0.0;
    planes.push_back(c);
  }
  return planes;
}

/// model_estimate: {robot: FILE} or {scale: s} (every link inertial parameter and rotor inertia × s).
Robot readModelEstimate(const std::optional<Value>& v, const ProblemContext& context, const Robot& plant) {
  if (!v) return plant;
  v->allowKeys({"robot", "scale"});
  if (v->has("robot") == v->has("scale")) v->fail("expected exactly one of 'robot' (a robot file) or 'scale' (a factor)");
  if (v->has("robot")) {
    const Robot r = context.robot(*v);
    if (r.dof() != plant.dof())
      v->at("robot", "").fail("the estimated model has " + std::to_string(r.dof()) + " joints, the robot " + std::to_string(plant.dof()));
    return r;
  }
  const double s = v->at("scale", "").positive();
  VecX p = dynamicParameters(plant);
  const int n = plant.dof();
  p.head(kLinkParameterCount * n) *= s;
  for (int i = 0; i < n; ++i) p[kLinkParameterCount * n + kActuatorParameterCount * i] *= s;  // Jm
  return withDynamicParameters(plant, p);
}

/// The type named by `tv`, one of kJointTypes or kCartesianTypes.
std::string requireKnownType(const Value& tv) {
  std::vector<std::string> all = kJointTypes;
  all.insert(all.end(), kCartesianTypes.begin(), kCartesianTypes.end());
  const std::string type = tv.string();
  if (std::find(all.begin(), all.end(), type) == all.end()) {
    std::string list;
    for (const std::string& s : all) list += (list.empty() ? "" : ", ") + s;
    tv.fail("unknown controller type '" + type + "'; expected one of: " + list);
  }
  return type;
}

// What result.json reports of an operational-space controller (spec/40 §3.6).
struct OpspaceReport {
  bool active = false;
  double v_max = 0;         // > 0: goal-only motion (6.89)–(6.91)
  double eps = 0;           // the singular region D_eps (6.128); 0: off
  Eigen::Index signal = 0;  // the column of the controller signal "eta" (then w, singular)
};

struct ControllerSetup {
  std::string type;
  double control_period = 1e-3, duration = 0;  // inputs of the designs that sample the reference
  std::function<std::unique_ptr<Controller>()> make;
  TaskSpace task;           // Cartesian controllers
  VecX S;                   // hybrid selection (empty otherwise)
  MatX Smat;                // a non-diagonal selection (opspace_constrained with Sigma_f, A_f)
  VecX F_a;                 // hybrid force reference
  SlotineLiGains slotine;   // for the Lyapunov function
  std::vector<ServoDesign> servo;  // decentralized servo: the designs
  VecX Dbar;
  double eta = 0;           // sliding_siso: for the reaching-time bound (5.101)
  nlohmann::json design;    // what the controller's design computed (written as result.json "design")
  OpspaceReport opspace;    // operational-space controllers
  VecX Kp;                  // stiffness, impedance: for the static contact equilibrium
};

/// The static contact equilibrium of stiffness / impedance control against one plane (spec/40
/// §3.4 [S], with the plane's K_E n nᵀ for K_E): (K_p + K_E n nᵀ) x* = K_p x_a + K_E n nᵀ x_E over
/// the task's position axes, F = K_E (n·(x* − x_E)) n when that is > 0 (else no contact, x* = x_a).
/// Compared with the run's end (x_a: the reference there). Null unless there is exactly one plane
/// whose normal lies within the task's position axes.
nlohmann::json staticContact(const ControllerSetup& setup, const std::vector<ContactPlane>& env, const VecX& xa_end,
                             const VecX& x_end, const Vec3& F_end, const VecX& qd_end) {
  if (env.size() != 1 || setup.Kp.size() == 0) return nullptr;
  std::vector<int> pos;  // task entries that are position axes
  for (int i = 0; i < setup.task.dim(); ++i)
    if (setup.task.rows[static_cast<std::size_t>(i)] < 3) pos.push_back(i);
  const ContactPlane& c = env[0];
  const Eigen::Index p = static_cast<Eigen::Index>(pos.size());
  VecX nP(p), xa(p), xE(p), xe(p), Kp(p);
  for (Eigen::Index i = 0; i < p; ++i) {
    const int k = pos[static_cast<std::size_t>(i)], axis = setup.task.rows[static_cast<std::size_t>(k)];
    nP[i] = c.normal[axis];
    xE[i] = c.point[axis];
    xa[i] = xa_end[k];
    xe[i] = x_end[k];
    Kp[i] = setup.Kp[k];
  }
  if (std::abs(nP.squaredNorm() - 1) > 1e-12) return nullptr;  // the normal leaves the task's position axes
  VecX xs = xa;
  Vec3 F = Vec3::Zero();
  if (nP.dot(xa - xE) > 0) {  // x_a behind the surface: contact at equilibrium
    const MatX A = MatX(Kp.asDiagonal()) + c.stiffness * nP * nP.transpose();
    xs = A.ldlt().solve(VecX(Kp.cwiseProduct(xa) + c.stiffness * nP * nP.dot(xE)));
    F = c.stiffness * nP.dot(xs - xE) * c.normal;  // the robot on the environment (§1.5)
  }
  return {{"x_star", toJson(xs)}, {"force", toJson(VecX(F))}, {"final_force_error", (F_end - F).norm()},
          {"final_position_error", (xe - xs).norm()}, {"final_max_abs_qd", qd_end.cwiseAbs().maxCoeff()},
          {"formula", "(K_p + K_E n n^T) x* = K_p x_a + K_E n n^T x_E over the task's position axes (spec/40 §3.4)"}};
}

/// The robust term (7.42) and dead zone (7.46) keys shared by both Slotine–Li forms.
void readSlotineLiRobust(const Value& c, int n, SlotineLiGains& g) {
  if (c.has("k")) g.k = readGain(c, "k", n, true);
  if (c.has("phi")) g.phi = readGain(c, "phi", n, true);
  g.dead_zone = c.has("dead_zone") && c.at("dead_zone", "").boolean();
  if (g.dead_zone && g.phi.size() == 0) c.at("dead_zone", "").fail("the adaptation dead zone needs the layer widths 'phi'");
}

/// The operational-space family (spec/40 §3.6, §9): opspace_free (6.86)–(6.92),
/// opspace_constrained (6.101), opspace_redundant (6.123); setup.task is read already.
void readOpspace(const Value& c, const std::string& type, const Robot& model, const Reference& ref,
                 const std::vector<ContactPlane>& env, int n, const DynamicsOptions& terms, ControllerSetup& setup) {
  const bool constrained = type == "opspace_constrained", redundant = type == "opspace_redundant";
  std::vector<std::string> keys = {"type", "task", "orientation", "Kp", "Kv", "Ki", "v_max", "singular_eps", "kv_stab"};
  if (constrained)
    for (const char* k : {"S", "Sigma_f", "A_f", "Sigma_tau", "A_tau", "Kvf", "KPF", "KIF", "lim", "F_a", "impact_duration"}) keys.emplace_back(k);
  c.allowKeys(keys);
  const int m = setup.task.dim();
  const Value where = c.has("task") ? c.at("task", "") : c;
  if (redundant && m >= n)
    where.fail("opspace_redundant needs fewer task axes than joints (" + std::to_string(n) + "), got " + std::to_string(m) +
               " (as many: opspace_free or opspace_constrained)");
  if (!redundant && m != n)
    where.fail(type + " is the non-redundant method: as many task axes as joints (" + std::to_string(n) + "), got " +
               std::to_string(m) + (m < n ? " (fewer: opspace_redundant)" : ""));
  if (constrained && env.empty()) c.fail("opspace_constrained needs an 'environment' to push against (and to sense the force)");
  OpspaceMotionGains g;
  g.Kp = readGain(c, "Kp", m, false);
  g.Kv = readGain(c, "Kv", m, false);
  if (c.has("v_max")) {
    g.v_max = c.at("v_max", "the speed limit of the goal-only motion (6.91), m/s").positive();
    if (c.has("Ki")) c.at("Ki", "").fail("the goal-only motion (6.89) has no integral gain; drop 'Ki' or 'v_max'");
  } else {
    g.Ki = readGain(c, "Ki", m, true, 0.0);
  }
  OpspaceSingularRegion sr;
  double kv_stab = 0;
  if (c.has("kv_stab")) kv_stab = c.at("kv_stab", "the null-space damping k_v,stab > 0 (6.120)").positive();
  if (c.has("singular_eps")) {
    sr.eps = c.at("singular_eps", "the singular region |det J| <= eps (6.128)").positive();
    if (!c.has("kv_stab")) c.at("singular_eps", "").fail("the singular region damps the singular direction: give 'kv_stab' (6.120)");
    sr.kv_stab = kv_stab;
  } else if (redundant && !c.has("kv_stab")) {
    c.at("kv_stab", "the null-space damping k_v,stab > 0 of (6.120)");  // fails: missing
  } else if (!redundant && c.has("kv_stab")) {
    c.at("kv_stab", "").fail("kv_stab damps the null space of a redundant robot or the singular direction inside 'singular_eps'; give 'singular_eps' too");
  }
  if (redundant)
    for (int i = 0; i < m; ++i)
      if (kv_stab > g.Kv[i])
        c.at("kv_stab", "").fail("expected kv_stab <= Kv (D of (6.125) is positive definite for k_v >= k_v,stab > 0)");
  if (auto o = c.find("orientation")) setup.task.R_a = o->rotation();
  setup.opspace = {true, g.v_max, sr.eps, constrained ? m : 0};
  const TaskSpace task = setup.task;
  if (type == "opspace_free") {
    setup.make = [=] { return std::make_unique<OpspaceFree>(model, task, ref, g, sr, terms); };
  } else if (redundant) {
    setup.make = [=] { return std::make_unique<OpspaceRedundant>(model, task, ref, g, kv_stab, sr, terms); };
  } else {
    OpspaceForceGains f;
    const bool spec = c.has("Sigma_f") || c.has("Sigma_tau") || c.has("A_f") || c.has("A_tau");
    if (spec == c.has("S"))
      c.fail("give the selection either as 'S' (1 motion, 0 force per task axis) or as 'Sigma_f' [, 'A_f', 'Sigma_tau', 'A_tau'] (6.76)-(6.78)");
    if (!spec) {
      const Value sv = c.at("S", "");
      const VecX S = sv.vector(m);
      for (int i = 0; i < m; ++i)
        if (S[i] != 0 && S[i] != 1) sv.fail("expected 0 (force) or 1 (motion) per task axis");
      f.S = S.asDiagonal();
      setup.S = S;
    } else {
      // (6.78a) S = blkdiag(A_f^T Sigma_f A_f, A_tau^T Sigma_tau A_tau), restricted to the task axes.
      TaskSpec ts;
      auto sigma = [&](const char* key, Vec3& out) {
        if (!c.has(key)) return;
        const Value v = c.at(key, "");
        out = Vec3(v.vector(3));
        for (int i = 0; i < 3; ++i)
          if (out[i] != 0 && out[i] != 1) v.fail("expected 0 (force) or 1 (free motion) per K_f axis (6.76)");
      };
      sigma("Sigma_f", ts.Sigma_f);
      sigma("Sigma_tau", ts.Sigma_tau);
      // A_f as in the spec: it maps K_0 into K_f coordinates, its rows are the K_f axes in K_0.
      if (auto a = c.find("A_f")) ts.A_f = a->rotation();
      if (auto a = c.find("A_tau")) ts.A_tau = a->rotation();
      const Mat6 S6 = selectionMatrix(ts);
      f.S = MatX(m, m);
      for (int i = 0; i < m; ++i) {
        const int r = setup.task.rows[static_cast<std::size_t>(i)];
        for (int j = 0; j < m; ++j) f.S(i, j) = S6(r, setup.task.rows[static_cast<std::size_t>(j)]);
        for (int k = 0; k < 6; ++k)
          if (std::find(setup.task.rows.begin(), setup.task.rows.end(), k) == setup.task.rows.end() && std::abs(S6(r, k)) > 1e-12)
            c.at(c.has("A_f") ? "A_f" : "Sigma_f", "").fail(std::string("the selection couples the task axis '") + kAxisNames[r] +
                                                             "' with '" + kAxisNames[k] + "', which is not in the task");
      }
      setup.Smat = f.S;
    }
    f.Kvf = readGain(c, "Kvf", m, true, 0.0);
    f.KPF = readGain(c, "KPF", m, true, 0.0);
    f.KIF = readGain(c, "KIF", m, true, 0.0);
    f.lim = readGain(c, "lim", m, false, std::numeric_limits<double>::infinity());
    f.F_a = c.at("F_a", "the force reference per task axis (robot on environment), N").vector(m);
    if (c.has("impact_duration")) f.impact_duration = c.at("impact_duration", "the impact transient in s (F*_aktiv = 0)").nonNegative();
    setup.F_a = f.F_a;
    setup.make = [=] { return std::make_unique<OpspaceConstrained>(model, task, ref, g, f, env, sr, terms); };
  }
}

ControllerSetup readController(const Value& c, const Robot& model, const Reference& ref, double model_period,
                               const std::vector<ContactPlane>& env, const Robot& robot, const Mat3& R_start,
                               const SimulationOptions& o) {
  ControllerSetup setup;
  setup.control_period = o.control_period;
  setup.duration = o.duration;
  setup.type = requireKnownType(c.at("type", "the controller type"));
  const int n = robot.dof();
  const std::string& type = setup.type;
  if (type == "computed_torque") {
    c.allowKeys({"type", "KP", "KD", "KI", "poles"});
    VecX kP, kD, kI;
    if (auto poles = c.find("poles")) {
      poles->allowKeys({"a", "b"});
      if (c.has("KP") || c.has("KD") || c.has("KI")) poles->fail("give either 'poles' or the gains KP, KD, KI");
      const PidPolynomialGains g = pidFromPoles(poles->at("a", "the real pole a > 0 of (s+a)(s+b)^2").positive(),
                                                poles->at("b", "the double pole b > 0").positive());  // (5.94)
      kP = VecX::Constant(n, g.kP);
      kD = VecX::Constant(n, g.kD);
      kI = VecX::Constant(n, g.kI);
    } else {
      kP = readGain(c, "KP", n, false);
      kD = readGain(c, "KD", n, false);
      kI = readGain(c, "KI", n, true, 0.0);
      for (int i = 0; i < n; ++i)
        if (!pidStable(kD[i], kP[i], kI[i]))
          c.at("KI", "").fail("joint " + std::to_string(i + 1) + ": KD*KP > KI is needed for a stable error polynomial (5.93)");
    }
    setup.make = [=] { return std::make_unique<ComputedTorque>(model, ref, kP, kD, kI, model_period); };
  } else if (type == "decentralized_servo") {
    c.allowKeys({"type", "c1", "c2", "R", "f0struct", "feedforward", "load_period"});
    // Θ, ν, f_m from the model's actuators; the design (5.46)–(5.51) for ξ = 1 at the mean load
    // D̄_ii of the reference (5.22), Θ0* = Θ*_set = Θ*.
    const VecX c1 = readGain(c, "c1", n, true), c2 = readGain(c, "c2", n, false), R = readGain(c, "R", n, false);
    const VecX f0 = readGain(c, "f0struct", n, false);
    ServoFeedforward ff;
    if (auto fv = c.find("feedforward")) {
      for (const Value& x : fv->list()) {
        const std::string f = x.choice({"velocity", "acceleration", "load"});
        (f == "velocity" ? ff.velocity : f == "acceleration" ? ff.acceleration : ff.load) = true;
      }
    }
    if (auto lp = c.find("load_period")) ff.load_period = lp->positive();
    std::vector<DcMotorParams> motors;
    for (int i = 0; i < n; ++i) {
      const Actuator& a = model.actuators.at(static_cast<std::size_t>(i));
      if (!(a.Jm > 0)) c.fail("the decentralized servo needs a motor per joint: joint " + std::to_string(i + 1) +
                              " of the model has no rotor inertia (actuator Jm)");
      motors.push_back({a.Jm, std::abs(a.G), a.B, 0.0, c1[i], c2[i], R[i]});
    }
    VecX a(n), ad(n), add(n);
    const int samples = 200;
    MatX qs(samples + 1, n);
    for (int k = 0; k <= samples; ++k) {
      ref.evaluate(ref.startTime() + o.duration * k / samples, a, ad, add);
      qs.row(k) = a.transpose();
    }
    const VecX Dbar = meanInertiaDiagonal(model, qs);
    std::vector<ServoDesign> designs;
    for (int i = 0; i < n; ++i) {
      const DcMotorParams& m = motors[static_cast<std::size_t>(i)];
      const double Ts = m.Theta + Dbar[i] / (m.nu * m.nu);
      designs.push_back(designServo(m, Dbar[i], f0[i], Ts, Ts));
    }
    setup.servo = designs;
    setup.Dbar = Dbar;
    setup.make = [=] { return std::make_unique<DecentralizedServo>(model, ref, motors, designs, Dbar, ff); };
  } else if (type == "joint_pid") {
    c.allowKeys({"type", "KP", "KI", "KD", "gravity_feedforward"});
    const VecX a = readGain(c, "KP", n, false), b = readGain(c, "KI", n, true, 0.0), cc = readGain(c, "KD", n, false);
    const bool grav = c.has("gravity_feedforward") ? c.at("gravity_feedforward", "").boolean() : false;
    setup.make = [=] { return std::make_unique<JointPid>(model, ref, a, b, cc, grav); };
  } else if (type == "sliding_robot") {
    c.allowKeys({"type", "lambda", "k", "phi", "phi_mode", "b_min", "b_max"});
    SlidingRobotGains g;
    g.lambda = c.at("lambda", "the surface parameter lambda > 0 (5.162c)").positive();
    g.k = readGain(c, "k", n, false);
    if (c.has("b_min") != c.has("b_max")) c.fail("give both 'b_min' and 'b_max' (bounds of (H^-1 Hhat)_ii, (5.161)) or neither");
    if (c.has("b_min")) {
      g.b_min = readGain(c, "b_min", n, false);
      g.b_max = readGain(c, "b_max", n, false);
      for (int i = 0; i < n; ++i)
        if (g.b_max[i] < g.b_min[i]) c.at("b_max", "").fail("expected b_max >= b_min");
    }
    const std::string mode = c.has("phi_mode") ? c.at("phi_mode", "").choice({"const", "balance"}) : "const";
    if (mode == "balance") {
      if (c.has("phi")) c.at("phi", "").fail("phi_mode: balance sets phi = beta k / lambda ((5.155) for a constant k); drop 'phi'");
      g.phi = balancedLayer(g);
    } else {
      g.phi = readGain(c, "phi", n, true);
    }
    setup.make = [=] { return std::make_unique<SlidingRobot>(model, ref, g); };
  } else if (type == "sliding_siso") {
    c.allowKeys({"type", "lambda", "eta", "phi", "phi_mode", "phi_min", "surface", "F", "b_min", "b_max"});
    if (n != 1) c.at("type", "").fail("sliding_siso is the SISO law of (5.97)-(5.156): it needs a robot with one joint, got " + std::to_string(n));
    SisoSlidingOptions so;
    so.lambda = c.at("lambda", "the surface parameter lambda > 0 (5.99)").positive();
    so.eta = c.at("eta", "the reaching rate eta > 0 of the sliding condition (5.100)").positive();
    const std::string mode = c.has("phi_mode") ? c.at("phi_mode", "").choice({"const", "balance"}) : "const";
    if (mode == "balance") {
      if (c.has("phi")) c.at("phi", "").fail("phi_mode: balance integrates phi(t) from (5.148)/(5.155)-(5.156) with phi(0) = beta k(x_a(0))/lambda; drop 'phi'");
      so.phi_mode = BoundaryLayerMode::Balance;
      if (c.has("phi_min")) so.phi_min = c.at("phi_min", "the floor of phi(t)").positive();
    } else {
      if (c.has("phi_min")) c.at("phi_min", "").fail("phi_min is the floor of the time-varying layer: it needs phi_mode: balance");
      so.phi = c.at("phi", "the boundary-layer width phi >= 0 (0: the sign law (5.105))").nonNegative();
    }
    if (c.has("surface"))
      so.surface = c.at("surface", "").choice({"proportional", "integral"}) == "integral" ? SlidingSurface::Integral : SlidingSurface::Proportional;
    SlidingSisoBounds b;
    b.F = c.at("F", "the bound F >= |f - f_hat| of the model error (5.110), rad/s^2 (m/s^2)").nonNegative();
    if (c.has("b_min") != c.has("b_max")) c.fail("give both 'b_min' and 'b_max' (bounds of the input gain b = 1/H, (5.128)) or neither");
    if (c.has("b_min")) {
      b.b_min = c.at("b_min", "the lower bound of b = 1/H").positive();
      b.b_max = c.at("b_max", "the upper bound of b = 1/H").positive();
      if (b.b_max < b.b_min) c.at("b_max", "").fail("expected b_max >= b_min");
    }
    setup.eta = so.eta;
    setup.make = [=] { return std::make_unique<SlidingSiso>(model, ref, so, b); };
  } else if (type == "perturbation_lq") {
    c.allowKeys({"type", "Q", "R", "QN"});
    const Value qv = c.at("Q", "the state weight on [q - q_ref; qd - qd_ref] (2n x 2n)"), rw = c.at("R", "the torque weight (n x n)");
    auto weight = [](const Value& v, Eigen::Index size, const std::string& what) {
      MatX M = readDesignMatrix(v);
      if (M.rows() == 1 && M.cols() == 1 && size > 1) M = M(0, 0) * MatX::Identity(size, size);
      requireShape(v, M, size, size, what);
      return M;
    };
    const MatX Q = weight(qv, 2 * n, "the state weight Q"), R = weight(rw, n, "the torque weight R");
    requirePositiveSemidefinite(qv, Q, "the state weight Q");
    requirePositiveDefinite(rw, R, "the torque weight R");
    MatX QN;
    if (auto qn = c.find("QN")) {
      QN = weight(*qn, 2 * n, "the terminal weight QN");
      requirePositiveSemidefinite(*qn, QN, "the terminal weight QN");
    }
    // The LQ design along the reference sampled at the control period (spec/40 §2.5, option 1):
    // linearisation (5.179), ZOH, backward Riccati recursion (trajkit/sim/lq_tracking.hpp).
    const double Ts = setup.control_period;
    const int N = std::max(1, static_cast<int>(std::llround(setup.duration / Ts)));
    LqTrackingReference lr;
    lr.t.resize(N + 1);
    lr.q.resize(N + 1, n);
    lr.qd.resize(N + 1, n);
    lr.qdd.resize(N + 1, n);
    VecX a(n), ad(n), add(n);
    for (int k = 0; k <= N; ++k) {
      lr.t[k] = ref.startTime() + k * Ts;
      ref.evaluate(lr.t[k], a, ad, add);
      lr.q.row(k) = a.transpose();
      lr.qd.row(k) = ad.transpose();
      lr.qdd.row(k) = add.transpose();
    }
    LqTrackingOptions lo;
    lo.dynamics.friction = false;
    auto design = std::make_shared<LqTrackingDesign>();
    const std::optional<std::string> failure =
        runDesign(c.where(), [&] { *design = designLqTracking(model, lr, Ts, Q, R, QN, lo); });
    if (failure) throwNumerical(*failure);
    setup.make = [design] { return std::make_unique<LqTrackingController>(*design); };
  } else if (type == "slotine_li_joint") {
    c.allowKeys({"type", "Lambda", "KP", "KD", "Gamma", "k", "phi", "dead_zone"});
    SlotineLiGains g;
    g.Lambda = readGain(c, "Lambda", n, false);
    g.KP = readGain(c, "KP", n, true, 0.0);
    g.KD = readGain(c, "KD", n, false);
    g.Gamma = readGain(c, "Gamma", parameterCount(robot), false);
    readSlotineLiRobust(c, n, g);
    setup.slotine = g;
    setup.make = [=] { return std::make_unique<SlotineLiJoint>(model, ref, g); };
  } else if (type == "mrac") {
    // Nicosia–Tomei, case (ii) (7.20); omitted gains follow the bounds (7.16) × margin over the
    // configurations of the reference path (and its start).
    c.allowKeys({"type", "P_u", "k_d1", "k_d2", "k_d3", "k_i", "R_star", "delta", "margin"});
    const VecX Rstar = readGain(c, "R_star", 2 * n, false, 1.0);
    MracGains g;
    g.P_L = mracLyapunovMatrix(VecX::Constant(n, -1), VecX::Constant(n, -1), Rstar.head(n), Rstar.tail(n));
    const double margin = c.has("margin") ? c.at("margin", "").positive() : 1.2;
    std::optional<MracGainBounds> bounds;
    if (!c.has("P_u") || !c.has("k_d1") || !c.has("k_d3")) {
      std::vector<VecX> configurations;
      VecX qa(n), qda(n), qdda(n);
      for (int k = 0; k <= 200; ++k) {
        ref.evaluate(ref.startTime() + o.duration * k / 200.0, qa, qda, qdda);
        configurations.push_back(qa);
      }
      bounds = mracGainBounds(model, configurations);
    }
    auto gain = [&](const char* key, double bound) { return c.has(key) ? c.at(key, "").nonNegative() : margin * bound; };
    g.k_u = c.has("P_u") ? c.at("P_u", "").positive() : margin * bounds->k_u;
    g.k_d1 = gain("k_d1", bounds ? bounds->k_d1 : 0);
    g.k_d2 = gain("k_d2", 0);
    g.k_d3 = gain("k_d3", bounds ? bounds->k_d3 : 0);
    g.k_i = gain("k_i", 0);
    // δ: by default the layer the sampled law needs (mracSampledLayer; a smaller one lets the
    // lightest joint chatter in a period-2 cycle with zero mean torque).
    const MracSampledLayer layer = mracSampledLayer(model, ref, g, o.control_period, ref.startTime(), o.duration);
    g.delta = c.has("delta") ? c.at("delta", "").positive() : layer.delta_min;
    setup.design = {{"P_L", toJson(g.P_L)}, {"k_u", g.k_u}, {"k_d1", g.k_d1}, {"k_d2", g.k_d2}, {"k_d3", g.k_d3},
                    {"k_i", g.k_i}, {"delta", g.delta}};
    setup.design["sampled_layer"] = {{"delta_min", layer.delta_min}, {"max_magnitude", layer.max_magnitude},
                                     {"min_eig_H", layer.min_eig_H}, {"delta_sufficient", g.delta >= layer.delta_min}};
    if (g.delta < layer.delta_min)
      setup.design["sampled_layer"]["note"] = "delta < delta_min = control_period * max magnitude / min eig H: the sampled "
                                              "unit-vector law overshoots on the lightest joint and may chatter there";
    if (bounds)
      setup.design["bounds_7_16"] = {{"margin", margin}, {"k_u", bounds->k_u}, {"k_d1", bounds->k_d1}, {"k_d3", bounds->k_d3},
                                     {"max_trace_H", bounds->max_trace_H}, {"max_B1L1", bounds->max_B1L1},
                                     {"max_B1L2", bounds->max_B1L2},
                                     {"over", "the reference path's configurations (Coulomb friction not covered)"}};
    setup.make = [=] { return std::make_unique<MracNicosiaTomei>(n, ref, g); };
  } else {
    setup.task = readTask(c, robot);
    setup.task.R_a = R_start;
    const int m = setup.task.dim();
    if (type == "rmac") {
      c.allowKeys({"type", "task", "orientation", "orientation_error", "k1", "k2"});
      if (m != n)
        (c.has("task") ? c.at("task", "") : c).fail("RMAC needs J^-1: as many task axes as joints (" + std::to_string(n) + "), got " +
                                                   std::to_string(m));
      const double k1 = c.at("k1", "the velocity gain k1 > 0 of (5.172)").positive();
      const double k2 = c.at("k2", "the position gain k2 > 0 of (5.172)").positive();
      if (auto o = c.find("orientation")) setup.task.R_a = o->rotation();
      if (auto oe = c.find("orientation_error")) setup.task.exact_orientation = oe->choice({"approximate", "exact"}) == "exact";
      const TaskSpace task = setup.task;
      setup.make = [=] { return std::make_unique<Rmac>(model, task, ref, k1, k2); };
    } else if (type == "slotine_li_cartesian") {
      c.allowKeys({"type", "task", "orientation", "Lambda", "KD", "Gamma", "k", "phi", "dead_zone"});
      if (m != n)
        (c.has("task") ? c.at("task", "") : c).fail("Slotine-Li in Cartesian coordinates needs J^-1 (7.50a): as many task axes as joints (" +
                                                   std::to_string(n) + "), got " + std::to_string(m));
      SlotineLiGains g;
      g.Lambda = readGain(c, "Lambda", m, false);
      g.KD = readGain(c, "KD", n, false);
      g.Gamma = readGain(c, "Gamma", parameterCount(robot), false);
      readSlotineLiRobust(c, n, g);
      if (auto o = c.find("orientation")) setup.task.R_a = o->rotation();
      setup.slotine = g;
      const TaskSpace task = setup.task;
      setup.make = [=] { return std::make_unique<SlotineLiCartesian>(model, task, ref, g); };
    } else if (type == "slotine_li_constrained") {
      c.allowKeys({"type", "task", "orientation", "S", "Lambda", "KP", "KD", "Gamma", "F_a", "KPF", "Kvf"});
      if (m != n)
        (c.has("task") ? c.at("task", "") : c).fail("constrained Slotine-Li needs J^-1: as many task axes as joints (" + std::to_string(n) +
                                                   "), got " + std::to_string(m));
      if (env.empty()) c.fail("constrained Slotine-Li needs an 'environment' to push against (and to sense the force)");
      SlotineLiConstrainedGains g;
      const Value sv = c.at("S", "the selection per task axis: 1 position (x_CP), 0 force (x_CF)");
      g.S = sv.vector(m);
      for (int i = 0; i < m; ++i)
        if (g.S[i] != 0 && g.S[i] != 1) sv.fail("expected 0 (force) or 1 (position) per task axis");
      g.Lambda = readGain(c, "Lambda", m, false);
      g.KP = readGain(c, "KP", m, true, 0.0);
      g.KD = readGain(c, "KD", m, false);
      g.Gamma = readGain(c, "Gamma", parameterCount(robot), false);
      g.F_a = c.at("F_a", "the force reference per task axis (robot on environment), N").vector(m);
      g.KPF = readGain(c, "KPF", m, true);
      g.Kvf = readGain(c, "Kvf", m, true);
      if (auto o = c.find("orientation")) setup.task.R_a = o->rotation();
      setup.S = g.S;
      setup.F_a = g.F_a;
      const TaskSpace task = setup.task;
      setup.make = [=] { return std::make_unique<SlotineLiConstrained>(model, task, ref, g, env); };
    } else if (type == "stiffness" || type == "impedance") {
      c.allowKeys({"type", "task", "orientation", "Kp", "Kv"});
      const VecX Kp = readGain(c, "Kp", m, false);
      const VecX Kv = type == "impedance" ? readGain(c, "Kv", m, false) : VecX::Zero(m);
      if (type == "stiffness" && c.has("Kv")) c.at("Kv", "").fail("stiffness control (6.60) has no Kv; use type: impedance");
      if (auto o = c.find("orientation")) setup.task.R_a = o->rotation();
      const TaskSpace task = setup.task;
      setup.Kp = Kp;
      setup.make = [=] { return std::make_unique<Impedance>(model, task, ref, Kp, Kv); };
    } else if (type.rfind("opspace_", 0) == 0) {
      readOpspace(c, type, model, ref, env, n, o.dynamics, setup);  // the model with the plant's terms
    } else {  // hybrid
      c.allowKeys({"type", "task", "orientation", "S", "KP", "KD", "KI", "KPF", "KIF", "lim", "Kvf", "F_a"});
      if (m != n)
        (c.has("task") ? c.at("task", "") : c).fail("hybrid control needs J^-1: as many task axes as joints (" + std::to_string(n) + "), got " +
                                                   std::to_string(m));
      if (env.empty()) c.fail("hybrid control needs an 'environment' to push against (and to sense the force)");
      HybridGains g;
      const Value sv = c.at("S", "the selection per task axis: 1 position, 0 force");
      g.S = sv.vector(m);
      for (int i = 0; i < m; ++i)
        if (g.S[i] != 0 && g.S[i] != 1) sv.fail("expected 0 (force) or 1 (position) per task axis");
      g.KP = readGain(c, "KP", n, false);
      g.KD = readGain(c, "KD", n, false);
      g.KI = readGain(c, "KI", n, true, 0.0);
      g.KPF = readGain(c, "KPF", m, true);
      g.KIF = readGain(c, "KIF", m, true, 0.0);
      g.lim = readGain(c, "lim", m, false, std::numeric_limits<double>::infinity());
      g.Kvf = readGain(c, "Kvf", m, true, 0.0);
      g.F_a = c.at("F_a", "the force reference per task axis (robot on environment), N").vector(m);
      if (auto o = c.find("orientation")) setup.task.R_a = o->rotation();
      setup.S = g.S;
      setup.F_a = g.F_a;
      const TaskSpace task = setup.task;
      setup.make = [=] { return std::make_unique<HybridPositionForce>(model, task, ref, g, env); };
    }
  }
  return setup;
}

nlohmann::json errorStatistics(const MatX& e) {
  const nlohmann::json s = columnStatistics(e);
  return {{"max_abs_error", s["max_abs"]}, {"rms_error", s["rms"]}};
}

/// result.json "opspace": the singularity measure w (6.128) and the samples inside D_eps; for
/// the goal-only motion (6.89)–(6.91) the task speed against v_max, the deviation from the
/// straight line x(0) → goal (the reference at the end) and the final distance (position axes).
nlohmann::json opspaceReport(const ControllerSetup& setup, const MatX& sig, const MatX& x, const MatX& xdot, const MatX& xref) {
  const OpspaceReport& r = setup.opspace;
  const Eigen::Index N = sig.rows(), c0 = r.signal;
  nlohmann::json op;
  op["singularity_measure"] = {{"min", sig.col(c0 + 1).minCoeff()}, {"max", sig.col(c0 + 1).maxCoeff()},
                               {"final", sig(N - 1, c0 + 1)}};
  if (r.eps > 0) {
    const Eigen::Index inside = (sig.col(c0 + 2).array() > 0.5).count();
    op["singular_region"] = {{"eps", r.eps}, {"samples_inside", inside},
                             {"note", "inside D_eps the singular direction is not tracked: it is damped and moved out of the region"}};
  }
  if (r.v_max > 0) {
    std::vector<Eigen::Index> pos;
    for (std::size_t i = 0; i < setup.task.rows.size(); ++i)
      if (setup.task.rows[i] < 3) pos.push_back(static_cast<Eigen::Index>(i));
    auto positions = [&](const MatX& M, Eigen::Index k) {
      VecX v(static_cast<Eigen::Index>(pos.size()));
      for (std::size_t i = 0; i < pos.size(); ++i) v[static_cast<Eigen::Index>(i)] = M(k, pos[i]);
      return v;
    };
    const VecX x0 = positions(x, 0), goal = positions(xref, N - 1);
    const VecX d = (goal - x0).normalized();
    double max_speed = 0, max_dev = 0;
    for (Eigen::Index k = 0; k < N; ++k) {
      max_speed = std::max(max_speed, positions(xdot, k).norm());
      const VecX dx = positions(x, k) - x0;
      max_dev = std::max(max_dev, (dx - dx.dot(d) * d).norm());
    }
    op["goal_only"] = {{"v_max", r.v_max}, {"max_speed", max_speed}, {"speed_within_limit", max_speed <= r.v_max * (1 + 1e-6)},
                       {"max_line_deviation", max_dev}, {"final_distance", (goal - positions(x, N - 1)).norm()},
                       {"min_eta", sig.col(c0).minCoeff()}};
  }
  return op;
}

/// `evaluation: sampled | continuous` (spec/40 §7, §9). Continuous evaluation calls the law at
/// every RK stage, out of time order, so it is open only to the memoryless laws: those whose
/// compute() is a function of (t, q, q̇) alone, without integrals, filters, adaptation or a
/// model stage held over model_period.
void readEvaluation(const Value& root, const Value& cv, const std::string& type, double model_period, SimulationOptions& o) {
  const auto ev = root.find("evaluation");
  if (!ev || ev->choice({"sampled", "continuous"}) == "sampled") return;
  static const std::vector<std::string> kMemoryless = {"computed_torque", "rmac", "stiffness", "impedance", "opspace_free",
                                                       "opspace_redundant"};
  std::string allowed;
  for (const std::string& t : kMemoryless) allowed += (allowed.empty() ? "" : ", ") + t;
  const std::string why = "continuous evaluation calls the controller at every integrator stage, which only a memoryless law allows (" +
                          allowed + ", without integral gain or model_period)";
  if (std::find(kMemoryless.begin(), kMemoryless.end(), type) == kMemoryless.end())
    ev->fail(why + "; '" + type + "' has internal state: use evaluation: sampled");
  for (const char* integral : {"KI", "Ki", "poles"})
    if (cv.has(integral)) ev->fail(why + "; '" + integral + "' adds an integral state: use evaluation: sampled");
  if (model_period > 0) ev->fail(why + "; model_period holds a model stage: use evaluation: sampled");
  o.evaluation = ControllerEvaluation::Continuous;
}

}  // namespace

ProblemKind controlSimulateKind() {
  ProblemKind kind;
  kind.name = "control.simulate";
  kind.summary = "a controller of the book (computed torque, PID, Slotine-Li, impedance, hybrid, ...) in closed loop";
  kind.keys = {"robot", "reference", "controller", "model_estimate", "environment", "initial", "duration",
               "control_period", "evaluation", "model_period", "integrator", "log_period", "torque_limits", "terms"};
  kind.parse = [](const Value& root, const ProblemContext& context) -> Job {
    const Robot robot = context.robot(root);
    const int n = robot.dof();
    const Value cv = root.at("controller", "the controller {type: ..., gains}");
    const std::string type = cv.at("type", "the controller type").string();
    const bool cartesian = isCartesian(type);
    requireKnownType(cv.at("type", ""));
    const std::vector<ContactPlane> env = readEnvironment(root.find("environment"));
    const Robot model = readModelEstimate(root.find("model_estimate"), context, robot);

    // The reference: joint samples for joint controllers, task positions for Cartesian ones.
    const Value rv = root.at("reference", "the reference {csv: FILE} or {samples: [...]}");
    std::optional<Reference> ref;
    std::optional<JointSamples> joint;
    TaskSpace task;
    if (cartesian) {
      task = readTask(cv, robot);
      ref = readCartesianReference(rv, context, task);
    } else {
      joint = readJointTrajectory(rv, context, n);
      ref = Reference(joint->t, joint->q, joint->qd, joint->qdd);
    }
    const double t0 = ref->startTime();

    SimulationOptions o;
    o.integrator = Integrator::RK4;
    o.step = 1e-4;
    readIntegrator(root.find("integrator"), o);
    o.control_period = root.has("control_period") ? root.at("control_period", "").positive() : 1e-3;
    const double model_period = root.has("model_period") ? root.at("model_period", "the model-stage period in s").positive() : 0.0;
    if (model_period > 0 && model_period < o.control_period * (1 - 1e-9))
      root.at("model_period", "").fail("the model stage cannot run faster than the torque stage (control_period)");
    readEvaluation(root, cv, type, model_period, o);
    if (root.has("log_period")) root.at("log_period", "").fail("control.simulate logs at every control instant; log_period is not used");
    o.duration = root.has("duration") ? root.at("duration", "the simulated time in s").positive() : ref->duration();
    if (!(o.duration > 0)) rv.fail("the reference spans no time; give 'duration'");
    // Before the designs that sample the reference at the control period (perturbation_lq).
    requireBoundedRun(o, (root.has("duration") ? root.at("duration", "") : rv).where());
    readTorqueLimits(root.find("torque_limits"), n, o);
    o.dynamics = readDynamicsTerms(root.find("terms"));
    o.environment = env;

    SimulationInput input;
    input.t0 = t0;
    if (auto iv = root.find("initial")) {
      iv->allowKeys({"q", "qd"});
      input.q0 = iv->at("q", "initial joint positions").angles(n);
      input.qd0 = iv->has("qd") ? iv->at("qd", "").angles(n) : VecX::Zero(n);
    } else if (cartesian) {
      root.at("initial", "the initial joint state {q: [...], qd: [...]} (a Cartesian reference does not fix it)");
    } else {
      input.q0 = joint->q.row(0).transpose();
      input.qd0 = joint->qd.row(0).transpose();
    }
    // Cartesian controllers hold the start orientation unless `orientation` is given.
    KinematicsData kin0(robot);
    const Mat3 R0 = computeForwardKinematics<double>(robot, kin0, input.q0).R;
    const ControllerSetup setup = readController(cv, model, *ref, model_period, env, robot, R0, o);
    // Building once here reports bad gains (sizes, signs) before any output.
    try {
      (void)setup.make();
    } catch (const Error& e) {
      if (e.kind() == ErrorKind::Numerical) throw;
      cv.fail(e.message());
    }
    return [=](Output& out) {
      std::unique_ptr<Controller> controller = setup.make();
      SignalRecorder rec(*controller);
      const SimulationResult r = simulate(robot, rec, input, o);
      if (!r.ok()) throwNumerical(std::string("simulation stopped (") + toString(r.status) + "): " + r.message);
      const SimulationLog& log = r.log;
      const Eigen::Index N = log.size();
      const int m = cartesian ? setup.task.dim() : n;
      // Reference and error per log row.
      MatX xref(N, m), x(N, m), err(N, m), xdot(cartesian ? N : 0, m);
      {
        VecX a(ref->dim()), ad(ref->dim()), add(ref->dim());
        KinematicsData kin(robot);
        TaskState st;
        for (Eigen::Index k = 0; k < N; ++k) {
          ref->evaluate(log.t[k], a, ad, add);
          if (cartesian) {
            const VecX q = log.q.row(k).transpose(), qd = log.qd.row(k).transpose();
            evaluateTask(robot, setup.task, kin, q, qd, a, st);
            for (int i = 0; i < m; ++i)
              if (setup.task.rows[static_cast<std::size_t>(i)] >= 3) a[i] = 0;
            xref.row(k) = a.transpose();
            x.row(k) = st.x.transpose();
            xdot.row(k) = st.xd.transpose();
            err.row(k) = st.e.transpose();
          } else {
            xref.row(k) = a.transpose();
            x.row(k) = log.q.row(k);
            err.row(k) = (a - log.q.row(k).transpose()).transpose();
          }
        }
      }
      // Controller signals per row (the end-time row repeats the last control instant).
      const std::vector<std::string> signalNames = controller->signalNames();
      MatX sig(N, static_cast<Eigen::Index>(signalNames.size()));
      if (o.evaluation == ControllerEvaluation::Continuous) {
        // A memoryless law: its signals at each log row are those of a call at that row's state.
        VecX tau(n), row;
        for (Eigen::Index k = 0; k < N && sig.cols(); ++k) {
          tau.setZero();
          controller->compute(log.t[k], log.q.row(k).transpose(), log.qd.row(k).transpose(), tau);
          controller->signals(row);
          sig.row(k) = row.transpose();
        }
      } else {
        for (Eigen::Index k = 0; k < N && sig.cols(); ++k)
          sig.row(k) = rec.rows()[static_cast<std::size_t>(std::min<Eigen::Index>(k, static_cast<Eigen::Index>(rec.rows().size()) - 1))].transpose();
      }

      nlohmann::json& j = out.result();
      j["robot"] = robot.name;
      j["controller"] = type;
      j["status"] = toString(r.status);
      j["final_time"] = r.final_time;
      j["samples"] = N;
      j["control_period"] = o.control_period;
      j["evaluation"] = o.evaluation == ControllerEvaluation::Continuous ? "continuous" : "sampled";
      j["model_period"] = model_period > 0 ? model_period : o.control_period;
      j["q_final"] = toJson(r.q_final);
      j["tracking"] = errorStatistics(err);
      j["tracking"]["final_error"] = toJson(VecX(err.row(N - 1).transpose()));
      if (cartesian) {
        nlohmann::json axes = nlohmann::json::array();
        for (int rr : setup.task.rows) axes.push_back(kAxisNames[rr]);
        j["tracking"]["coordinates"] = axes;
        j["tracking"]["units"] = "m (position axes), rad (rotation axes: t sin(phi), (5.169))";
      } else {
        j["tracking"]["coordinates"] = "joints";
      }
      if (setup.Smat.size()) {  // a rotated selection: S̃(F_a − F), S e
        const MatX St = MatX::Identity(m, m) - setup.Smat;
        MatX ferr(N, m), perr(N, m);
        for (Eigen::Index k = 0; k < N; ++k) {
          ferr.row(k) = (St * (setup.F_a - sig.row(k).head(m).transpose())).transpose();
          perr.row(k) = (setup.Smat * err.row(k).transpose()).transpose();
        }
        j["force"] = {{"reference", toJson(setup.F_a)}, {"final", toJson(VecX(sig.row(N - 1).head(m).transpose()))},
                      {"final_error", toJson(VecX(ferr.row(N - 1).transpose()))},
                      {"rms_error", columnStatistics(ferr)["rms"]}, {"selection_S", toJson(setup.Smat)}};
        j["tracking"]["position_directions"] = errorStatistics(perr);
      }
      if (setup.S.size()) {  // hybrid and opspace_constrained: the force directions
        MatX ferr(N, m);  // the controller's signals begin with its sensed forces
        for (Eigen::Index k = 0; k < N; ++k)
          for (int i = 0; i < m; ++i) ferr(k, i) = (1 - setup.S[i]) * (setup.F_a[i] - sig(k, i));
        VecX Ffinal = sig.row(N - 1).head(m).transpose();  // the sensed forces come first
        j["force"] = {{"reference", toJson(setup.F_a)}, {"final", toJson(Ffinal)},
                      {"final_error", toJson(VecX(ferr.row(N - 1).transpose()))},
                      {"rms_error", columnStatistics(ferr)["rms"]},
                      {"selection_S", toJson(setup.S)}};
        MatX perr(N, m);
        for (Eigen::Index k = 0; k < N; ++k)
          for (int i = 0; i < m; ++i) perr(k, i) = setup.S[i] * err(k, i);
        j["tracking"]["position_directions"] = errorStatistics(perr);
      }
      if (setup.opspace.active) j["opspace"] = opspaceReport(setup, sig, x, xdot, xref);
      if (!env.empty()) {
        j["contact_force"] = {{"final", toJson(VecX(log.force.row(N - 1).transpose()))},
                              {"max_abs", columnStatistics(log.force)["max_abs"]}};
        const nlohmann::json sc = staticContact(setup, env, xref.row(N - 1).transpose(), x.row(N - 1).transpose(),
                                                log.force.row(N - 1).transpose(), log.qd.row(N - 1).transpose());
        if (!sc.is_null()) j["contact_force"]["static_contact"] = sc;
      }
      if (type == "sliding_siso") {
        // Signals s, phi. Reaching: outside the layer d/dt(|s| − φ) ≤ −η ((5.100), (5.142)), so
        // |s| ≤ φ within (|s(0)| − φ(0))/η; with the sign law (φ = 0) s reaches 0 (s changes sign).
        const double s0 = sig(0, 0), phi0 = sig(0, 1);
        Eigen::Index reach = -1;
        for (Eigen::Index k = 0; k < N && reach < 0; ++k) {
          const double sk = sig(k, 0), phik = sig(k, 1);
          if (phik > 0 ? std::abs(sk) <= phik : (sk == 0 || sk * s0 < 0 || s0 == 0)) reach = k;
        }
        double maxS = 0, maxRatio = 0;
        for (Eigen::Index k = std::max<Eigen::Index>(reach, 0); reach >= 0 && k < N; ++k) {
          maxS = std::max(maxS, std::abs(sig(k, 0)));
          if (sig(k, 1) > 0) maxRatio = std::max(maxRatio, std::abs(sig(k, 0)) / sig(k, 1));
        }
        const double bound = std::max(0.0, std::abs(s0) - phi0) / setup.eta;
        nlohmann::json& sl = j["sliding"];
        sl["s0"] = s0;
        sl["reach_time_bound"] = bound;
        sl["reach_time"] = reach >= 0 ? nlohmann::json(log.t[reach] - t0) : nlohmann::json(nullptr);
        sl["reached_within_bound"] = reach >= 0 && log.t[reach] - t0 <= bound + o.control_period;
        sl["max_abs_s_after_reaching"] = maxS;
        if (phi0 > 0) {
          sl["max_s_over_phi_after_reaching"] = maxRatio;
          sl["within_layer_after_reaching"] = reach >= 0 && maxRatio <= 1;
        }
        sl["phi"] = {{"initial", phi0}, {"min", sig.col(1).minCoeff()}, {"max", sig.col(1).maxCoeff()}};
      }
      const bool slotine = type == "slotine_li_joint" || type == "slotine_li_cartesian";
      if (slotine) {
        // V = ½ sᵀH(q)s + ½ (q_r − q)ᵀK_P(q_r − q) + ½ α̃ᵀΓα̃  (7.28), with the plant's α; in
        // Cartesian coordinates s = s̃ = q̇_r − q̇ and K̃_P = 0 (7.50).
        const SlotineLiGains& g = setup.slotine;
        const bool joint = type == "slotine_li_joint";
        const Eigen::Index th = joint ? 2 * n : n;  // the estimate's first signal column
        const VecX alpha = dynamicParameters(robot);
        DynamicsWorkspace ws(robot);
        MatX H(n, n);
        VecX V(N);
        for (Eigen::Index k = 0; k < N; ++k) {
          const VecX s = sig.row(k).segment(0, n).transpose();
          const VecX ie = joint ? VecX(g.Lambda.cwiseProduct(sig.row(k).segment(n, n).transpose())) : VecX::Zero(n);
          const VecX KPie = joint ? VecX(g.KP.cwiseProduct(ie)) : VecX::Zero(n);
          const VecX at = alpha - sig.row(k).segment(th, alpha.size()).transpose();
          const VecX q = log.q.row(k).transpose();
          crba<double>(robot, q, ws, H, o.dynamics);
          V[k] = 0.5 * s.dot(H * s) + 0.5 * ie.dot(KPie) + 0.5 * at.dot(g.Gamma.cwiseProduct(at));
        }
        double maxInc = 0;
        for (Eigen::Index k = 1; k < N; ++k) maxInc = std::max(maxInc, V[k] - V[k - 1]);
        j["lyapunov"] = {{"function", joint ? "V = 1/2 s'Hs + 1/2 (q_r-q)'KP(q_r-q) + 1/2 (alpha-alpha_hat)'Gamma(alpha-alpha_hat) (7.28)"
                                             : "V = 1/2 s'Hs + 1/2 (alpha-alpha_hat)'Gamma(alpha-alpha_hat), s = J^-1 xd_r - qd (7.28), (7.50)"},
                         {"initial", V[0]}, {"final", V[N - 1]}, {"max_increase", maxInc},
                         {"nonincreasing", maxInc <= 1e-9 * std::max(1.0, V[0])}};
        j["estimates"] = {{"initial", toJson(VecX(sig.row(0).segment(th, alpha.size()).transpose()))},
                          {"final", toJson(VecX(sig.row(N - 1).segment(th, alpha.size()).transpose()))},
                          {"true", toJson(alpha)}};
        MatX wide(N, sig.cols() + 1);  // V is logged beside the signals
        wide << sig, V;
        sig = wide;
      }
      if (type == "slotine_li_constrained") {  // signals F (m), then α̂
        const Eigen::Index p = sig.cols() - m;
        j["estimates"] = {{"initial", toJson(VecX(sig.row(0).segment(m, p).transpose()))},
                          {"final", toJson(VecX(sig.row(N - 1).segment(m, p).transpose()))},
                          {"true", toJson(dynamicParameters(robot))}};
      }
      if (!setup.design.is_null()) j["design"] = setup.design;
      if (!setup.servo.empty()) {
        nlohmann::json d = nlohmann::json::array();
        for (std::size_t i = 0; i < setup.servo.size(); ++i) {
          const ServoDesign& s = setup.servo[i];
          d.push_back({{"Dbar", setup.Dbar[static_cast<Eigen::Index>(i)]}, {"Theta_star", s.Theta_star}, {"f", s.f}, {"Am", s.Am},
                       {"Ae", s.Ae}, {"G", s.G}, {"Av_merged", s.Av}, {"Av_impl", s.Av_impl}, {"omega0", s.omega0}, {"xi", s.xi},
                       {"K", s.K}, {"Tv", s.Tv}});
        }
        j["servo_design"] = d;
      }
      j["integrator"] = {{"method", o.integrator == Integrator::RK4 ? "rk4" : "dormand_prince"},
                         {"steps", r.summary.steps}, {"controller_calls", r.summary.controller_calls},
                         {"saturated_controls", r.summary.saturated_controls}};
      j["timings"]["simulation_s"] = r.summary.wall_time;

      // simulation.csv: t, q, qd, tau, reference, actual task coordinates (Cartesian), errors,
      // contact force, controller signals.
      Table t;
      t.header = {"t"};
      const std::string rp = cartesian ? "x_ref_" : "q_ref", ep = cartesian ? "e_" : "e";
      for (const char* p : {"q", "qd", "tau"})
        for (const std::string& c : jointColumns(p, n)) t.header.push_back(c);
      std::vector<std::string> refNames, xNames, errNames;
      for (int i = 0; i < m; ++i) {
        const std::string suffix = cartesian ? kAxisNames[setup.task.rows[static_cast<std::size_t>(i)]] : std::to_string(i + 1);
        refNames.push_back(rp + suffix);
        xNames.push_back("x_" + suffix);
        errNames.push_back(ep + suffix);
      }
      const int refCol = static_cast<int>(t.header.size());
      for (const auto& s : refNames) t.header.push_back(s);
      int xCol = 1;  // joint controllers: the actual q columns
      if (cartesian) {
        xCol = static_cast<int>(t.header.size());
        for (const auto& s : xNames) t.header.push_back(s);
      }
      const int errCol = static_cast<int>(t.header.size());
      for (const auto& s : errNames) t.header.push_back(s);
      const int forceCol = static_cast<int>(t.header.size());
      if (!env.empty())
        for (const char* s : {"fx", "fy", "fz"}) t.header.push_back(s);
      for (const auto& s : signalNames) t.header.push_back(s);
      if (slotine) t.header.push_back("V");
      t.rows.resize(N, static_cast<Eigen::Index>(t.header.size()));
      t.rows.col(0) = log.t;
      Eigen::Index c = 1;
      auto put = [&](const MatX& b) {
        t.rows.middleCols(c, b.cols()) = b;
        c += b.cols();
      };
      put(log.q);
      put(log.qd);
      put(log.tau);
      put(xref);
      if (cartesian) put(x);
      put(err);
      if (!env.empty()) put(log.force);
      put(sig);
      out.addTable("simulation.csv", t);
      // The integrated q and q̇ are continuous; q̈ steps with the torque held per control period
      // (the log is at the control instants, each q̈ with the new torque) and inside the
      // intervals, where Coulomb friction switches with the sign of q̇ and contact forces act, so
      // the samples need not explain Δq̇. As in dynamics.simulate, such a sampling artefact is
      // reported in result.json, not on the terminal.
      writeContinuity(out, {log.t, log.q, log.qd, log.qdd}, {ContinuityGuarantee{true, true, false}},
                      {"q̈ changes inside the control periods (Coulomb friction switches with the sign of q̇, contact forces), so"
                       " the logged q̈ need not explain Δq̇; the simulated q̇ is continuous",
                       "a shorter control_period samples the motion more densely"},
                      true);

      std::vector<int> refCols, actCols, errCols, tauCols;
      for (int i = 0; i < m; ++i) {
        refCols.push_back(refCol + i);
        actCols.push_back(xCol + i);
        errCols.push_back(errCol + i);
      }
      for (int i = 0; i < n; ++i) tauCols.push_back(1 + 2 * n + i);
      const std::string unit = cartesian ? "[m | rad]" : "[rad | m]";
      out.addPlot(trackingPlot(cartesian ? "x.png" : "q.png",
                               robot.name + ": " + type + ", reference (dashed) and actual (solid)", "simulation.csv",
                               refCols, actCols, errCols, (cartesian ? "x " : "q ") + unit, "error " + unit));
      out.addPlot(seriesPlot("tau.png", robot.name + ": " + type + ", joint torques", "simulation.csv", tauCols, "tau [N m | N]"));
      if (!env.empty())
        out.addPlot(seriesPlot("force.png", robot.name + ": contact force (robot on environment)", "simulation.csv",
                               {forceCol, forceCol + 1, forceCol + 2}, "F [N]"));
    };
  };
  return kind;
}

}  // namespace trajkit::io

// underactuated.simulate: the free-floating space robot (spec/60) under an open-loop input or a
// controller (PFL, underactuated Wen–Bayard, task-space decoupling, Laplace servo + PD).
#include <cmath>
#include <memory>
#include <sstream>

#include "continuity_output.hpp"
#include "kinds.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/io/floating_base_file.hpp"
#include "trajkit/io/limits.hpp"
#include "trajkit/underactuated/laplace_servo.hpp"
#include "trajkit/underactuated/simulate.hpp"

namespace trajkit::io {
namespace {

using namespace underactuated;
using ControllerFactory = std::function<std::shared_ptr<const SpaceController>()>;

Mat2 diagonalGains(const Value& g, const char* key, const char* what) {
  const Value v = g.at(key, what);
  const VecX d = v.vector(2);
  if (!(d[0] > 0 && d[1] > 0)) v.fail("expected two positive gains");
  return Mat2(d.asDiagonal());
}

struct Annulus {
  double r_min, r_max;
};
Annulus workspace(const PlanarFreeFloating2Link& m) {
  const SpaceRobotCoefficients& k = m.coefficients();
  const double sum = k.a0 + k.a1 + k.a2, mx = std::max({k.a0, k.a1, k.a2});
  return {std::max(0.0, 2 * mx - sum), sum};
}

void checkInWorkspace(const Value& v, const Vec2& p, const PlanarFreeFloating2Link& m) {
  const Annulus a = workspace(m);
  const double r = p.norm();
  if (r > a.r_max || r < a.r_min) {
    std::ostringstream s;
    s << "the end-effector target (" << p[0] << ", " << p[1] << ") is outside the workspace: |p| = " << r
      << " m, reachable (CoM frame) " << a.r_min << " <= |p| <= " << a.r_max << " m";
    v.fail(s.str());
  }
}

std::function<Vec2(double)> readInput(const Value& v) {
  v.allowKeys({"constant", "sinusoid"});
  if (v.has("constant") == v.has("sinusoid")) v.fail("expected exactly one of 'constant' or 'sinusoid'");
  if (auto c = v.find("constant")) {
    const Vec2 u = c->vector(2);
    return [u](double) { return u; };
  }
  const Value s = v.at("sinusoid", "");
  s.allowKeys({"amplitude", "omega", "phase", "offset"});
  const Vec2 a = s.at("amplitude", "per-channel amplitudes, N m").vector(2);
  const Vec2 w = s.at("omega", "per-channel angular frequencies, rad/s").vector(2);
  const Vec2 ph = s.has("phase") ? Vec2(s.at("phase", "").angles(2)) : Vec2::Zero();
  const Vec2 off = s.has("offset") ? Vec2(s.at("offset", "").vector(2)) : Vec2::Zero();
  return [a, w, ph, off](double t) {  // u_j = offset_j + a_j sin(ω_j t + φ_j)
    return Vec2(off[0] + a[0] * std::sin(w[0] * t + ph[0]), off[1] + a[1] * std::sin(w[1] * t + ph[1]));
  };
}

struct ControllerSpec {
  std::string type;
  ControllerFactory make;
  nlohmann::json info = nlohmann::json::object();
  std::shared_ptr<const Path2> ee_path;  // for the workspace check along the run
};

ControllerSpec readController(const Value& c, const std::shared_ptr<const PlanarFreeFloating2Link>& model, const Vec3d& q0,
                              const Vec3d& qd0, double duration) {
  c.allowKeys({"type", "P", "D", "reference", "linearization", "A", "consistency"});
  ControllerSpec spec;
  const Value typeValue = c.at("type", "pfl | underactuated_wb | task_space | laplace_servo | wen_bayard");
  spec.type = typeValue.choice({"pfl", "underactuated_wb", "task_space", "laplace_servo", "wen_bayard"});
  if (spec.type == "wen_bayard")
    typeValue.fail("wen_bayard (2.14) needs u in R^3 (fully actuated); the space robot has 2 inputs for 3 coordinates: "
                   "use underactuated_wb (the momentum-completed design of spec/60 §5.3) or pfl");
  const Mat2 P = diagonalGains(c, "P", "diagonal position gains [p1, p2]");
  const Mat2 D = diagonalGains(c, "D", "diagonal velocity gains [d1, d2]");
  const Value ref = c.at("reference", "{joints: {to, time}} or {ee_line: {to, time}} or {ee_arc: {centre, angle, time}}");
  ref.allowKeys({"joints", "ee_line", "ee_arc"});
  if (int(ref.has("joints")) + int(ref.has("ee_line")) + int(ref.has("ee_arc")) != 1)
    ref.fail("expected exactly one of 'joints', 'ee_line' or 'ee_arc'");
  const double L0 = model->angularMomentum(q0, qd0);
  spec.info["L0"] = L0;
  std::shared_ptr<const Path2> joint_path, ee_path;
  if (auto j = ref.find("joints")) {
    j->allowKeys({"from", "to", "time"});
    const Vec2 from = j->has("from") ? Vec2(j->at("from", "").angles(2)) : Vec2(q0.tail<2>());
    const Vec2 to = j->at("to", "the final joint pair [q1, q2]").angles(2);
    const double T = j->has("time") ? j->at("time", "").positive() : duration;
    joint_path = std::make_shared<const RampPath>(from, to, T);
    spec.info["reference"] = {{"type", "joints"}, {"from", toJson(VecX(from))}, {"to", toJson(VecX(to))}, {"time", T}};
  } else {
    const Vec2 p0 = model->endEffector(q0);
    if (auto l = ref.find("ee_line")) {
      l->allowKeys({"to", "time"});
      const Value toValue = l->at("to", "the end-effector target [x, y] (m, CoM frame)");
      const Vec2 to = toValue.vector(2);
      checkInWorkspace(toValue, to, *model);
      const double T = l->has("time") ? l->at("time", "").positive() : duration;
      ee_path = std::make_shared<const RampPath>(p0, to, T);
      spec.info["reference"] = {{"type", "ee_line"}, {"from", toJson(VecX(p0))}, {"to", toJson(VecX(to))}, {"time", T}};
    } else {
      const Value a = ref.at("ee_arc", "");
      a.allowKeys({"centre", "angle", "time"});
      const Vec2 centre = a.at("centre", "the arc centre [x, y] (m, CoM frame)").vector(2);
      const double angle = a.at("angle", "the swept angle (rad)").angle();
      const double T = a.has("time") ? a.at("time", "").positive() : duration;
      ee_path = std::make_shared<const ArcPath>(p0, centre, angle, T);
      spec.info["reference"] = {{"type", "ee_arc"}, {"from", toJson(VecX(p0))}, {"centre", toJson(VecX(centre))},
                                {"angle", angle}, {"time", T}};
    }
    spec.ee_path = ee_path;
  }
  if (spec.type == "laplace_servo") {
    if (!joint_path) ref.fail("laplace_servo takes a 'joints' reference y_d(t) for the constraint A q = y_d");
    const Vec3d q_star = c.has("linearization") ? Vec3d(c.at("linearization", "").angles(3)) : q0;
    Mat23 A;
    A << 0, 1, 0, 0, 0, 1;  // A = H^T: the joint-space constraint
    if (auto x = c.find("A")) A = x->matrix(2, 3);
    LaplaceServoSolver solver(linearize(*model, q_star), MatX(A));
    if (!solver.relativeDegreeTwo())
      c.at("A", "").fail("A M(q*)^-1 H is singular: the servo constraint has no relative-degree-2 solution");
    Vec2 y0, yd0, ydd0;
    joint_path->evaluate(0, y0, yd0, ydd0);
    const ServoConsistency cons = solver.consistency(q0, qd0, y0, yd0);
    const std::string policy = c.has("consistency") ? c.at("consistency", "").choice({"error", "allow"}) : "error";
    if (!cons.consistent && policy == "error") {
      std::ostringstream s;
      s << "the initial state is inconsistent with the servo constraint (|y_d(0) - A q(0)| = " << cons.position_mismatch
        << ", |y_d'(0) - A qd(0)| = " << cons.velocity_mismatch
        << "): the open-loop solution has impulses at t = 0 (spec/60 §4.4); set consistency: allow to run with the PD correction only";
      c.at("reference", "").fail(s.str());
    }
    nlohmann::json zeros = nlohmann::json::array(), unstable = nlohmann::json::array();
    for (auto z : solver.invariantZeros()) zeros.push_back({z.real(), z.imag()});
    for (auto z : solver.unstableZeros()) unstable.push_back({z.real(), z.imag()});
    spec.info["laplace"] = {{"linearization", toJson(VecX(q_star))}, {"A", toJson(MatX(A))}, {"W_inverse", toJson(solver.Winverse())},
                            {"solvable", solver.solvable()}, {"invariant_zeros", zeros}, {"unstable_zeros", unstable},
                            {"consistent", cons.consistent}, {"impulse_delta_dot", toJson(cons.impulse_delta_dot)},
                            {"impulse_delta", toJson(cons.impulse_delta)}};
    spec.make = [model, q_star, A, joint_path, P, D] {
      return std::make_shared<const LaplaceServoController>(model, q_star, A, joint_path, P, D);
    };
  } else if (spec.type == "task_space") {
    if (!ee_path) ref.fail("task_space tracks an end-effector path: give 'ee_line' or 'ee_arc'");
    spec.make = [model, ee_path, P, D] { return std::make_shared<const TaskSpaceDecouplingController>(model, ee_path, P, D); };
  } else {
    const ActuatedLaw law = spec.type == "pfl" ? ActuatedLaw::CollocatedPfl : ActuatedLaw::UnderactuatedWenBayard;
    spec.make = [model, joint_path, ee_path, L0, law, P, D]() -> std::shared_ptr<const SpaceController> {
      std::shared_ptr<const MomentumReference> r;
      if (joint_path) r = std::make_shared<const JointMomentumReference>(model, joint_path, L0);
      else r = std::make_shared<const TaskMomentumReference>(model, ee_path, L0);
      return std::make_shared<const MomentumTrackingController>(model, r, law, P, D);
    };
  }
  spec.info["P"] = toJson(VecX(P.diagonal()));
  spec.info["D"] = toJson(VecX(D.diagonal()));
  return spec;
}

double maxAbs(const MatX& m) { return m.size() ? m.cwiseAbs().maxCoeff() : 0.0; }

}  // namespace

ProblemKind underactuatedSimulateKind() {
  ProblemKind kind;
  kind.name = "underactuated.simulate";
  kind.summary = "the free-floating space robot (spec/60) in time: open-loop torques or PFL / Wen-Bayard / task-space / Laplace servo control";
  kind.keys = {"robot", "initial", "duration", "steps", "log_every", "input", "controller"};
  kind.parse = [](const Value& root, const ProblemContext& context) -> Job {
    const FloatingBaseRobot fb = floatingBaseRobot(root, context);
    auto model = std::make_shared<const PlanarFreeFloating2Link>(fb.params);
    const Value initial = root.at("initial", "the initial state {q: [q0, q1, q2], qd: [...]}");
    initial.allowKeys({"q", "qd"});
    const Vec3d q0 = initial.at("q", "the initial base angle and joint angles [q0, q1, q2] (rad)").angles(3);
    const Vec3d qd0 = initial.has("qd") ? Vec3d(initial.at("qd", "").angles(3)) : Vec3d::Zero();
    SpaceSimulationOptions options;
    options.duration = root.at("duration", "the simulated time in s").positive();
    // Bounded before the cast (duration: 1e308 made the default step count overflow int).
    const double steps = root.has("steps") ? root.at("steps", "").integer() : std::ceil(options.duration / 1e-3);
    const SourceLocation stepsWhere = root.at(root.has("steps") ? "steps" : "duration", "").where();
    limits::require(steps, limits::kMaxSimulationSteps, "the simulation", "RK4 steps (steps, default duration / 1 ms)",
                    "shorten 'duration' or give fewer 'steps'", stepsWhere);
    options.steps = static_cast<int>(steps);
    if (options.steps < 1) root.at("steps", "").fail("expected at least one RK4 step");
    options.log_every = root.has("log_every") ? root.at("log_every", "").integer() : 10;
    if (options.log_every < 1) root.at("log_every", "").fail("expected a positive integer");
    limits::require(std::ceil(steps / options.log_every), limits::kMaxOutputSamples, "simulation.csv", "rows (steps / log_every)",
                    "shorten 'duration' or raise 'log_every'", stepsWhere);
    if (root.has("input") == root.has("controller")) root.fail("expected exactly one of 'input' (open-loop torques) or 'controller'");
    ControllerSpec spec;
    if (auto in = root.find("input")) {
      const auto u = readInput(*in);
      spec.type = "open_loop";
      spec.make = [u] { return std::make_shared<const OpenLoopInput>(u); };
    } else {
      spec = readController(root.at("controller", ""), model, q0, qd0, options.duration);
    }
    const std::string name = fb.name;
    const bool quiet = context.quiet;
    return [model, name, q0, qd0, options, spec, quiet](Output& out) {
      const std::shared_ptr<const SpaceController> controller = spec.make();
      const SpaceSimulationResult r = simulate(*model, *controller, q0, qd0, options);
      const SpaceSimulationLog& L = r.log;
      const Eigen::Index n = L.t.size();
      if (spec.ee_path) {  // the reference itself must stay reachable between the checked targets
        const Annulus a = workspace(*model);
        for (Eigen::Index i = 0; i < n; ++i) {
          const double rr = L.ee_desired.row(i).norm();
          if (rr > a.r_max || rr < a.r_min) {
            std::ostringstream s;
            s << "the end-effector reference is unreachable at t = " << L.t[i] << " s: |p_d| = " << rr
              << " m is outside the workspace " << a.r_min << " <= |p| <= " << a.r_max << " m";
            throwNumerical(s.str());
          }
        }
      }
      nlohmann::json& res = out.result();
      res["robot"] = name;
      res["status"] = "ok";
      res["controller"] = spec.type;
      if (!spec.info.empty()) res["control"] = spec.info;
      res["final_time"] = L.t[n - 1];
      res["steps"] = options.steps;
      res["q_final"] = toJson(VecX(r.q_final));
      res["qd_final"] = toJson(VecX(r.qd_final));
      res["ee_final"] = toJson(VecX(model->endEffector(r.q_final)));
      res["base_offset_final"] = toJson(VecX(model->baseOffset(r.q_final)));
      res["momentum"] = {{"initial", L.momentum[0]}, {"final", L.momentum[n - 1]}, {"max_drift", r.max_momentum_drift}};
      res["energy"] = {{"initial", L.energy[0]}, {"final", L.energy[n - 1]}, {"work", L.work[n - 1]},
                       {"max_balance_error", r.max_energy_balance_error}};
      res["u"] = {{"max_abs", toJson(VecX(L.u.cwiseAbs().colwise().maxCoeff().transpose()))}};
      // simulation.csv
      std::vector<std::string> h = {"t", "q0", "q1", "q2", "qd0", "qd1", "qd2", "qdd0", "qdd1", "qdd2", "u1", "u2",
                                    "T", "p0", "work", "x_E", "y_E"};
      std::vector<MatX> blocks = {L.t, L.q, L.qd, L.qdd, L.u, L.energy, L.momentum, L.work, L.ee};
      nlohmann::json tracking = nlohmann::json::object();
      const int first_q_d = static_cast<int>(h.size());
      if (L.q_desired.cols() == 3) {
        const MatX e = L.q_desired - L.q;
        for (const char* c : {"q0_d", "q1_d", "q2_d", "e_q0", "e_q1", "e_q2"}) h.push_back(c);
        blocks.push_back(L.q_desired);
        blocks.push_back(e);
        tracking["joint_error_max"] = maxAbs(e.rightCols(2));
        tracking["joint_error_final"] = toJson(VecX(e.row(n - 1).tail(2).transpose()));
        tracking["base_error_final"] = -e(n - 1, 0);  // q0 − q0_d: the uncontrolled base offset (§5.3 step 4)
        tracking["base_error_max"] = maxAbs(e.col(0));
      }
      const int first_ee_d = static_cast<int>(h.size());
      if (L.ee_desired.cols() == 2) {
        const MatX e = L.ee_desired - L.ee;
        for (const char* c : {"x_E_d", "y_E_d", "e_x", "e_y"}) h.push_back(c);
        blocks.push_back(L.ee_desired);
        blocks.push_back(e);
        VecX norms = e.rowwise().norm();
        tracking["ee_error_max"] = norms.maxCoeff();
        tracking["ee_error_final"] = norms[n - 1];
      }
      if (!tracking.empty()) res["tracking"] = tracking;
      Table sim;
      sim.header = h;
      sim.rows.resize(n, static_cast<Eigen::Index>(h.size()));
      Eigen::Index col = 0;
      for (const MatX& b : blocks) {
        sim.rows.middleCols(col, b.cols()) = b;
        col += b.cols();
      }
      out.addTable("simulation.csv", sim);
      // RK4 on the state: q (base angle q0 and the joints) and q̇ are continuous; q̈ follows the
      // control law u, which may step (a switching law, a reference with blends).
      writeContinuity(out, {L.t, L.q, L.qd, L.qdd}, {ContinuityGuarantee{true, true, false}}, {}, quiet);
      // bodies.csv: every body's pose in the CoM frame, for animation
      Table bodies;
      bodies.header = {"t", "base_x", "base_y", "base_angle", "link1_x", "link1_y", "link1_angle", "link2_x", "link2_y",
                       "link2_angle", "joint1_x", "joint1_y", "joint2_x", "joint2_y", "ee_x", "ee_y"};
      bodies.rows.resize(n, 16);
      for (Eigen::Index i = 0; i < n; ++i) {
        const Vec3d q = L.q.row(i).transpose();
        const Mat23 rho = model->bodyPositionsCoM(q), joints = model->jointPositionsCoM(q);
        const Vec2 ee = model->endEffector(q);
        bodies.rows.row(i) << L.t[i], rho(0, 0), rho(1, 0), q[0], rho(0, 1), rho(1, 1), q[0] + q[1], rho(0, 2), rho(1, 2),
            q.sum(), joints(0, 1), joints(1, 1), joints(0, 2), joints(1, 2), ee[0], ee[1];
      }
      out.addTable("bodies.csv", bodies);
      out.addPlot({"q.png", name + ": base angle and joints", "simulation.csv", 0,
                   L.q_desired.cols() ? std::vector<int>{1, 2, 3, first_q_d, first_q_d + 1, first_q_d + 2} : std::vector<int>{1, 2, 3},
                   "t [s]", "q [rad]"});
      out.addPlot({"u.png", name + ": joint torques", "simulation.csv", 0, {10, 11}, "t [s]", "u [N m]"});
      out.addPlot({"ee_path.png", name + ": end-effector path (CoM frame)", "simulation.csv", 15,
                   L.ee_desired.cols() ? std::vector<int>{16, first_ee_d + 1} : std::vector<int>{16}, "x_E [m]", "y_E [m]"});
      if (L.q_desired.cols()) out.addPlot({"error.png", name + ": tracking error q_d - q", "simulation.csv", 0,
                                           {first_q_d + 3, first_q_d + 4, first_q_d + 5}, "t [s]", "e [rad]"});
      if (L.ee_desired.cols()) out.addPlot({"ee_error.png", name + ": end-effector error p_d - p_E", "simulation.csv", 0,
                                            {first_ee_d + 2, first_ee_d + 3}, "t [s]", "e [m]"});
      out.addPlot({"invariants.png", name + ": momentum p0 and energy T", "simulation.csv", 0, {12, 13, 14}, "t [s]", "p0 [N m s], T, work [J]"});
    };
  };
  return kind;
}

}  // namespace trajkit::io

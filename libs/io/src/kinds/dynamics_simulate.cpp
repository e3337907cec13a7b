// dynamics.simulate: the robot under a torque input or PD plus gravity, integrated in time.
#include <memory>

#include "common.hpp"
#include "continuity_output.hpp"
#include "trajkit/io/limits.hpp"
#include "kinds.hpp"
#include "simulation_bounds.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/sim/pd_gravity.hpp"
#include "trajkit/sim/simulate.hpp"
#include "trajkit/sim/torque_profile.hpp"

namespace trajkit::io {
namespace {

// Builds the controller afresh for each solve (controllers keep state).
using ControllerFactory = std::function<std::unique_ptr<Controller>()>;

ControllerFactory readInput(const Value& v, const ProblemContext& context, const Robot& robot) {
  v.allowKeys({"pd_gravity", "torque"});
  if (v.has("pd_gravity") == v.has("torque")) v.fail("expected exactly one of 'pd_gravity' or 'torque'");
  const int n = robot.dof();
  if (auto pd = v.find("pd_gravity")) {
    pd->allowKeys({"setpoint", "kp", "kd", "gravity_compensation"});
    const VecX setpoint = pd->at("setpoint", "the joint set point").angles(n);
    const VecX kp = pd->at("kp", "per-joint proportional gains (N·m/rad)").vector(n);
    const VecX kd = pd->at("kd", "per-joint derivative gains (N·m·s/rad)").vector(n);
    for (int i = 0; i < n; ++i) {
      if (!(kp[i] > 0)) pd->at("kp", "").fail("expected positive gains");
      if (!(kd[i] > 0)) pd->at("kd", "").fail("expected positive gains");
    }
    const bool compensate = pd->has("gravity_compensation") ? pd->at("gravity_compensation", "").boolean() : true;
    return [robot, setpoint, kp, kd, compensate] {
      return std::make_unique<PdGravityController>(robot, setpoint, MatX(kp.asDiagonal()), MatX(kd.asDiagonal()), compensate);
    };
  }
  const Value torque = v.at("torque", "");
  torque.allowKeys({"constant", "csv", "samples", "interpolation"});
  if (auto c = torque.find("constant")) {
    const VecX tau = c->vector(n);
    return [tau] { return std::make_unique<TorqueProfile>([tau](double) { return tau; }); };
  }
  const Interpolation interp = !torque.has("interpolation") || torque.at("interpolation", "").choice({"linear", "zero_order"}) == "linear"
                                   ? Interpolation::Linear : Interpolation::ZeroOrder;
  VecX times;
  MatX values;
  if (auto csv = torque.find("csv")) {
    const Table t = readCsv(context.resolve(csv->string()), csv->where());
    const int tc = t.column("t");
    if (tc < 0) csv->fail("the CSV file has no column 't'");
    times = t.rows.col(tc);
    values.resize(t.rows.rows(), n);
    for (int i = 0; i < n; ++i) {
      const int c = t.column("tau" + std::to_string(i + 1));
      if (c < 0) csv->fail("the CSV file has no column 'tau" + std::to_string(i + 1) + "'");
      values.col(i) = t.rows.col(c);
    }
  } else if (auto samples = torque.find("samples")) {
    const std::vector<Value> items = samples->list(1);
    times.resize(items.size());
    values.resize(items.size(), n);
    for (std::size_t k = 0; k < items.size(); ++k) {
      items[k].allowKeys({"t", "tau"});
      times[k] = items[k].at("t", "the sample time in s").number();
      values.row(k) = items[k].at("tau", "joint torques").vector(n).transpose();
    }
  } else {
    torque.fail("expected one of 'constant', 'csv' or 'samples'");
  }
  for (Eigen::Index k = 1; k < times.size(); ++k)
    if (!(times[k] > times[k - 1])) torque.fail("torque sample times must increase strictly (sample " + std::to_string(k) + ")");
  return [times, values, interp] { return std::make_unique<TorqueProfile>(times, values, interp); };
}

SimulationOptions readOptions(const Value& root, const Robot& robot) {
  SimulationOptions o;
  o.duration = root.at("duration", "the simulated time in s").positive();
  readIntegrator(root.find("integrator"), o);
  if (auto x = root.find("control_period")) o.control_period = x->positive();
  if (auto x = root.find("log_period")) o.log_period = x->positive();
  if (auto x = root.find("log_energy")) o.log_energy = x->boolean();
  readTorqueLimits(root.find("torque_limits"), robot.dof(), o);
  o.dynamics = readDynamicsTerms(root.find("terms"));
  return o;
}

}  // namespace

void requireBoundedRun(const SimulationOptions& o, const SourceLocation& where) {
  const double calls = o.duration / o.control_period;
  limits::require(calls, limits::kMaxSimulationSteps, "the simulation", "controller calls (duration / control_period)",
                  "shorten 'duration' or lengthen 'control_period'", where);
  if (o.integrator == Integrator::RK4)
    limits::require(o.duration / o.step, static_cast<double>(o.max_steps), "the simulation", "RK4 steps (duration / step)",
                    "shorten 'duration' or lengthen 'integrator.step'", where);
  const double rows = o.duration / (o.log_period > 0 ? o.log_period : o.control_period);
  limits::require(rows, limits::kMaxOutputSamples, "simulation.csv", "rows (duration / log_period)",
                  "shorten 'duration' or lengthen 'log_period'", where);
}

ProblemKind dynamicsSimulateKind() {
  ProblemKind kind;
  kind.name = "dynamics.simulate";
  kind.summary = "forward dynamics in time under a torque input or PD plus gravity";
  kind.keys = {"robot", "initial", "duration", "input", "integrator", "control_period", "log_period",
               "log_energy", "torque_limits", "terms"};
  kind.parse = [](const Value& root, const ProblemContext& context) -> Job {
    const Robot robot = context.robot(root);
    const Value initial = root.at("initial", "the initial state {q: [...], qd: [...]}");
    initial.allowKeys({"q", "qd"});
    SimulationInput input;
    input.q0 = initial.at("q", "initial joint positions").angles(robot.dof());
    input.qd0 = initial.has("qd") ? initial.at("qd", "").angles(robot.dof()) : VecX::Zero(robot.dof());
    const ControllerFactory makeController = readInput(root.at("input", "{pd_gravity: {...}} or {torque: {...}}"), context, robot);
    const SimulationOptions options = readOptions(root, robot);
    requireBoundedRun(options, root.at("duration", "").where());
    const bool quiet = context.quiet;
    return [robot, input, makeController, options, quiet](Output& out) {
      std::unique_ptr<Controller> controller = makeController();
      const SimulationResult r = simulate(robot, *controller, input, options);
      if (!r.ok())
        throwNumerical(std::string("simulation stopped (") + toString(r.status) + "): " + r.message);
      const SimulationLog& log = r.log;
      out.result()["robot"] = robot.name;
      out.result()["status"] = toString(r.status);
      out.result()["final_time"] = r.final_time;
      out.result()["q_final"] = toJson(r.q_final);
      out.result()["qd_final"] = toJson(r.qd_final);
      out.result()["samples"] = log.size();
      out.result()["tau"] = columnStatistics(log.tau);
      out.result()["integrator"] = {{"method", options.integrator == Integrator::RK4 ? "rk4" : "dormand_prince"},
                                    {"steps", r.summary.steps}, {"rejected_steps", r.summary.rejected_steps},
                                    {"controller_calls", r.summary.controller_calls},
                                    {"saturated_controls", r.summary.saturated_controls}};
      out.result()["timings"]["simulation_s"] = r.summary.wall_time;
      std::vector<std::pair<std::string, MatX>> extra = {{"tau", log.tau}};
      if (options.log_energy) {
        out.result()["energy"] = {{"initial", log.energy[0]}, {"final", log.energy[log.size() - 1]},
                                  {"max_relative_drift", ((log.energy.array() - log.energy[0]).abs().maxCoeff()) /
                                                             std::max(1e-300, std::abs(log.energy[0]))}};
        MatX e(log.size(), 3);
        e << log.kinetic, log.potential, log.energy;
        extra.push_back({"energy", e});
      }
      // The integrated q̇ is continuous; q̈ steps with the held torque at every control instant
      // (and with Coulomb friction), so between log samples longer than a control period the
      // samples need not explain Δq̇.
      const ContinuityNote note =
          options.log_period > options.control_period
              ? ContinuityNote{"q̈ changes between the log samples (the torque is held per control period, friction switches)",
                               "log every control period (omit log_period) to see the motion between the samples"}
              : ContinuityNote{};
      // Such a sampling artefact is reported in result.json, not on the terminal.
      writeContinuity(out, {log.t, log.q, log.qd, log.qdd}, {ContinuityGuarantee{true, true, false}}, note,
                      quiet || !note.cause.empty());
      out.addTable("simulation.csv", jointTrajectoryTable({log.t, log.q, log.qd, log.qdd}, extra));
      const int n = robot.dof();
      Plot q{"q.png", robot.name + ": joint positions", "simulation.csv", 0, {}, "t [s]", "q [rad | m]"};
      Plot tau{"tau.png", robot.name + ": joint torques", "simulation.csv", 0, {}, "t [s]", "tau [N m | N]"};
      for (int i = 0; i < n; ++i) {
        q.y_columns.push_back(1 + i);
        tau.y_columns.push_back(1 + 3 * n + i);
      }
      out.addPlot(q);
      out.addPlot(tau);
    };
  };
  return kind;
}

}  // namespace trajkit::io

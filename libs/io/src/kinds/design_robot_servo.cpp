// design.robot_servo: an LQG joint servo for a robot about a rest configuration q₀, designed on
// the linearised, ZOH-discretised model and run in the nonlinear closed-loop simulator. The
// design, the controller and the Monte Carlo statistics are trajkit/sim/lqg_servo.hpp; this kind
// reads the problem file and writes result.json, servo.csv and the plots.
#include <memory>

#include "common.hpp"
#include "design_common.hpp"
#include "kinds.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/sim/lqg_servo.hpp"

namespace trajkit::io {
namespace {

/// A number (the same for every joint) or one value per joint.
VecX perJoint(const Value& v, int n) {
  if (v.isScalar()) return VecX::Constant(n, v.number());
  return v.vector(n);
}

/// A weight: a number (times I), a list of rows, or {diag: [..]}.
MatX readWeight(const Value& v, Eigen::Index size, const std::string& what) {
  MatX M = readDesignMatrix(v);
  if (M.rows() == 1 && M.cols() == 1 && size > 1) M = M(0, 0) * MatX::Identity(size, size);
  requireShape(v, M, size, size, what);
  return M;
}

}  // namespace

ProblemKind designRobotServoKind() {
  ProblemKind kind;
  kind.name = "design.robot_servo";
  kind.summary = "LQG joint servo (DLQR + steady-state Kalman filter) about a rest pose, checked in the nonlinear simulator";
  kind.keys = {"robot", "operating_point", "control_period", "weights", "noise", "initial_offset",
               "duration", "integrator_step", "monte_carlo", "terms"};
  kind.parse = [](const Value& root, const ProblemContext& context) -> Job {
    const Robot robot = context.robot(root);
    const int n = robot.dof();
    const Value op = root.at("operating_point", "the rest configuration {q: [...]}");
    op.allowKeys({"q"});
    const VecX q0 = op.at("q", "the joint positions of the operating point").angles(n);
    const double Ts = root.at("control_period", "the control period in s").positive();
    LqgServoOptions mcOptions;
    mcOptions.duration = root.at("duration", "the simulated time in s").positive();
    const Value off = root.at("initial_offset", "the start perturbation {q: [...]}");
    off.allowKeys({"q"});
    const VecX offset = off.at("q", "the joint offsets of the start from the operating point").angles(n);
    if (offset.cwiseAbs().maxCoeff() == 0) off.at("q", "").fail("expected a non-zero offset (the response is measured against it)");
    mcOptions.integrator_step = root.has("integrator_step") ? root.at("integrator_step", "").positive() : Ts / 5;

    const Value w = root.at("weights", "the LQ weights {Q: 2n x 2n, R: n x n}");
    w.allowKeys({"Q", "R"});
    const Value qv = w.at("Q", "the state weight on [q - q0; qd]"), rv = w.at("R", "the torque weight");
    const MatX Q = readWeight(qv, 2 * n, "the state weight Q"), R = readWeight(rv, n, "the torque weight R");
    requirePositiveSemidefinite(qv, Q, "the state weight Q");
    requirePositiveDefinite(rv, R, "the torque weight R");

    const Value nz = root.at("noise", "{position_std: rad, process: N m}");
    nz.allowKeys({"position_std", "process"});
    const Value pv = nz.at("position_std", "the measurement noise std of q (rad or m)");
    const Value tv = nz.at("process", "the torque noise std (N m or N)");
    LqgServoNoise noise{perJoint(pv, n), perJoint(tv, n)};
    for (int i = 0; i < n; ++i) {
      if (!(noise.position_std[i] > 0)) pv.fail("expected positive standard deviations (the filter needs R > 0)");
      if (!(noise.torque_std[i] > 0)) tv.fail("expected positive standard deviations (the noise must excite every mode)");
    }

    mcOptions.runs = 20;
    mcOptions.seed = 1;
    if (auto mc = root.find("monte_carlo")) {
      mc->allowKeys({"runs", "seed"});
      if (auto r = mc->find("runs")) {
        mcOptions.runs = r->integer();
        if (mcOptions.runs < 2) r->fail("expected at least 2 runs");
      }
      if (auto s = mc->find("seed")) {
        const int si = s->integer();
        if (si < 0) s->fail("expected a non-negative seed");
        mcOptions.seed = static_cast<unsigned>(si);
      }
    }
    DynamicsOptions terms;
    terms.friction = false;  // default off: Coulomb friction is not in the linear design model
    if (root.has("terms")) terms = readDynamicsTerms(root.find("terms"));

    auto d = std::make_shared<LqgServoDesign>();
    const std::optional<std::string> failure = runDesign(root.at("weights", "").where(), [&] {
      *d = designLqgServo(robot, q0, Ts, Q, R, noise, terms);
    });

    return [=](Output& out) {
      if (failure) throwNumerical(*failure);
      const LqgServoSummary sum = runLqgServoMonteCarlo(robot, *d, offset, mcOptions);
      const LqgServoResponse& resp = sum.response;
      const LqgServoMonteCarlo& mc = sum.monte_carlo;

      nlohmann::json& j = out.result();
      j["robot"] = robot.name;
      j["operating_point"] = toJson(d->q0);
      j["tau0"] = toJson(d->tau0);
      j["control_period"] = d->Ts;
      j["terms"] = toJson(terms);
      j["estimator_form"] = "filter: x_hat(k|k) = x_hat(k) + L (y(k) - C x_hat(k)), u = -K x_hat(k|k), x_hat(k+1) = Phi x_hat(k|k) + Gamma u";
      j["Phi"] = toJson(d->Phi);
      j["Gamma"] = toJson(d->Gamma);
      j["K"] = toJson(d->K);
      j["L"] = toJson(d->Kf);
      j["G_predictor"] = toJson(d->G);
      j["P"] = toJson(d->P);
      j["Sigma_predicted"] = toJson(d->Sigma);
      j["poles"] = {{"regulator", spectrumJson(d->regulatorPoles)},
                    {"estimator", spectrumJson(d->estimatorPoles)},
                    {"closed_loop", spectrumJson(d->closedLoopPoles)},
                    {"closed_loop_max_modulus", d->closedLoopPoles.cwiseAbs().maxCoeff()}};
      nlohmann::json settling = nlohmann::json::array();
      for (const std::optional<double>& s : resp.settling_time) settling.push_back(s ? nlohmann::json(*s) : nlohmann::json());
      j["response"] = {{"noise", "none"},
                       {"initial_offset", toJson(offset)},
                       {"settled", resp.settled},
                       {"settling_time_2pct", settling},
                       {"overshoot_pct", toJson(resp.overshoot_pct)},
                       {"final_error", toJson(resp.final_error)}};
      j["monte_carlo"] = {{"runs", mc.runs},
                          {"seed", mc.seed},
                          {"time", mc.time},
                          {"P_diag", toJson(mc.predicted_diag)},
                          {"empirical_diag", toJson(mc.empirical_diag)},
                          {"ratio", toJson(mc.ratio)},
                          {"tolerance", mc.tolerance},
                          {"pass", mc.pass},
                          {"time_averaged_ratio", toJson(mc.time_averaged_ratio)},
                          {"time_averaged_samples", mc.time_averaged_samples},
                          {"rms_position_error_end", toJson(mc.rms_position_error_end)}};
      j["timings"]["simulation_s"] = sum.simulation_wall_time;

      const std::vector<LqgServoSample>& first = sum.first_run_log;
      Table t;
      t.header.push_back("t");
      for (const char* p : {"q", "qd", "tau", "qhat", "q_ref", "e"})
        for (const std::string& c : jointColumns(p, n)) t.header.push_back(c);
      t.rows.resize(static_cast<Eigen::Index>(first.size()), 1 + 6 * n);
      for (std::size_t k = 0; k < first.size(); ++k) {
        const LqgServoSample& s = first[k];
        t.rows.row(static_cast<Eigen::Index>(k)) << s.t, s.q.transpose(), s.qd.transpose(), s.tau.transpose(), s.qhat.transpose(),
            d->q0.transpose(), (d->q0 - s.q).transpose();
      }
      out.addTable("servo.csv", t);
      std::vector<int> ref, act, err, tauCols, qhat;
      for (int i = 0; i < n; ++i) {
        act.push_back(1 + i);
        tauCols.push_back(1 + 2 * n + i);
        qhat.push_back(1 + 3 * n + i);
        ref.push_back(1 + 4 * n + i);
        err.push_back(1 + 5 * n + i);
      }
      const Plot q = trackingPlot("q.png", robot.name + ": LQG servo (Monte Carlo run 1), set point (dashed) and q (solid)", "servo.csv",
                                  ref, act, err, "q [rad | m]", "q_ref - q [rad | m]");
      const Plot tau = seriesPlot("tau.png", robot.name + ": LQG servo, joint torques", "servo.csv", tauCols, "tau [N m | N]");
      out.addPlot(seriesPlot("qhat.png", robot.name + ": LQG servo, Kalman estimates qhat", "servo.csv", qhat, "qhat [rad | m]"));
      out.addPlot(q);
      out.addPlot(tau);
    };
  };
  return kind;
}

}  // namespace trajkit::io

// design.robot_tracking: finite-horizon, time-varying LQ tracking of a joint-planner trajectory
// (spec/50 G.2): feedforward τ_ff = rnea along the reference, gains K_k of dlqrFinite on the
// ZOH-discretised linearisations, run in the nonlinear simulator from the reference and from a
// perturbed start. Design and controller: trajkit/sim/lq_tracking.hpp; this kind plans the
// reference (trajkit/planning/joint_planner.hpp), reads the problem file and writes
// result.json, tracking.csv and the plots.
#include <cmath>
#include <memory>

#include "common.hpp"
#include "design_common.hpp"
#include "kinds.hpp"
#include "plan_common.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/planning/joint_planner.hpp"
#include "trajkit/planning/sampling.hpp"
#include "trajkit/sim/lq_tracking.hpp"

namespace trajkit::io {
namespace {

/// A weight: a number (times I), a list of rows, or {diag: [..]}.
MatX readWeight(const Value& v, Eigen::Index size, const std::string& what) {
  MatX M = readDesignMatrix(v);
  if (M.rows() == 1 && M.cols() == 1 && size > 1) M = M(0, 0) * MatX::Identity(size, size);
  requireShape(v, M, size, size, what);
  return M;
}

/// A number (the same for every joint) or one value per joint.
VecX perJoint(const Value& v, int n) {
  if (v.isScalar()) return VecX::Constant(n, v.number());
  return v.vector(n);
}

nlohmann::json runJson(const LqTrackingRun& r) {
  return {{"max_position_error", r.max_position_error}, {"final_position_error", r.final_position_error}, {"cost", r.cost}};
}

}  // namespace

ProblemKind designRobotTrackingKind() {
  ProblemKind kind;
  kind.name = "design.robot_tracking";
  kind.summary = "finite-horizon time-varying LQ tracking of a planned joint trajectory, checked in the nonlinear simulator";
  kind.keys = {"robot", "reference", "control_period", "weights", "initial_offset", "integrator_step", "terms"};
  kind.parse = [](const Value& root, const ProblemContext& context) -> Job {
    const Robot robot = context.robot(root);
    const int n = robot.dof();
    const double Ts = root.at("control_period", "the control period in s").positive();

    const Value rv = root.at("reference", "the planned reference {start, via, qd_max, qdd_max}");
    rv.allowKeys({"start", "via", "qd_max", "qdd_max", "blend"});
    JointPlannerInput plan;
    KeyLocations keys;  // the planner's error keys ("via[1]", "qd_max") → file locations
    plan.q_start = rv.at("start", "the start configuration (at rest)").angles(n);
    const Value viaList = rv.at("via", "a list of joint configurations");
    keys.add("via", viaList);
    const std::vector<Value> vias = viaList.list(1);
    for (std::size_t i = 0; i < vias.size(); ++i) {
      JointViaPoint p;
      p.q = vias[i].angles(n);
      plan.via.push_back(p);
      keys.add("via[" + std::to_string(i) + "]", vias[i]);
    }
    const Value vmax = rv.at("qd_max", "the joint velocity limits"), amax = rv.at("qdd_max", "the joint acceleration limits");
    plan.qd_max = perJoint(vmax, n);
    plan.qdd_max = perJoint(amax, n);
    keys.add("qd_max", vmax);
    keys.add("qdd_max", amax);
    plan.blend = readBlend(rv);

    const Value w = root.at("weights", "the LQ weights {Q: 2n x 2n, R: n x n, QN: 2n x 2n (optional)}");
    w.allowKeys({"Q", "R", "QN"});
    const Value qv = w.at("Q", "the state weight on [q - q_ref; qd - qd_ref]"), rw = w.at("R", "the torque weight");
    const MatX Q = readWeight(qv, 2 * n, "the state weight Q"), R = readWeight(rw, n, "the torque weight R");
    requirePositiveSemidefinite(qv, Q, "the state weight Q");
    requirePositiveDefinite(rw, R, "the torque weight R");
    MatX QN;  // empty: the stationary DARE solution at the end point
    if (auto qn = w.find("QN")) {
      QN = readWeight(*qn, 2 * n, "the terminal weight QN");
      requirePositiveSemidefinite(*qn, QN, "the terminal weight QN");
    }
    const Value off = root.at("initial_offset", "the start perturbation {q: [...]}");
    off.allowKeys({"q"});
    const VecX offset = off.at("q", "the joint offsets of the start from the reference").angles(n);
    LqTrackingRunOptions runOptions;
    runOptions.integrator_step = root.has("integrator_step") ? root.at("integrator_step", "").positive() : Ts / 10;
    LqTrackingOptions options;
    options.dynamics.friction = false;  // default off: Coulomb friction jumps at rest (no linearisation)
    if (root.has("terms")) options.dynamics = readDynamicsTerms(root.find("terms"));
    runOptions.plant = options.dynamics;

    JointPlan planned;
    try {
      planned = planJoint(plan);
    } catch (const Error& e) {
      keys.rethrow(e);
    }
    auto jp = std::make_shared<JointPlan>(std::move(planned));
    auto d = std::make_shared<LqTrackingDesign>();
    const std::optional<std::string> failure = runDesign(w.where(), [&] {
      const SampledTrajectory s = sample(jp->trajectory, Ts);
      *d = designLqTracking(robot, LqTrackingReference{s.t, s.q, s.qd, s.qdd}, Ts, Q, R, QN, options);
    });

    return [=](Output& out) {
      if (failure) throwNumerical(*failure);
      const VecX q0 = d->q_ref.row(0).transpose(), qd0 = d->qd_ref.row(0).transpose();
      const LqTrackingRun nominal = runLqTracking(robot, *d, q0, qd0, runOptions);
      const LqTrackingRun perturbed = runLqTracking(robot, *d, q0 + offset, qd0, runOptions);
      // The cost of the difference perturbed − nominal (the ZOH error of the nominal run cancels)
      // is what the linear time-varying model predicts as x₀ᵀP₀x₀.
      double diffCost = 0;
      for (std::size_t k = 0; k < perturbed.log.size(); ++k) {
        const VecX e = perturbed.log[k].error - nominal.log[k].error, u = perturbed.log[k].du - nominal.log[k].du;
        diffCost += e.dot(d->Q * e) + u.dot(d->R * u);
      }
      const VecX eN = perturbed.final_error - nominal.final_error;
      diffCost += eN.dot(d->QN * eN);
      const int N = d->steps();

      nlohmann::json& j = out.result();
      j["robot"] = robot.name;
      j["control_period"] = d->Ts;
      j["terms"] = toJson(options.dynamics);
      j["reference"] = {{"planner", "joint"},
                        {"duration", jp->duration},
                        {"tau", jp->tau},
                        {"segment_times", jp->segment_times},
                        {"samples", N + 1},
                        {"max_velocity", toJson(jp->max_velocity)},
                        {"max_acceleration", toJson(jp->max_acceleration)}};
      j["control_law"] = "tau(k) = tau_ff(k) - K(k) (x(k) - x_ref(k)), x = [q; qd], tau_ff = rnea(q_ref, qd_ref, qdd_ref)";
      j["terminal_weight"] = QN.size() ? "given" : "stationary DARE solution at the end point";
      j["K_0"] = toJson(d->K.front());
      j["K_mid"] = toJson(d->K[static_cast<std::size_t>(N / 2)]);
      j["K_last"] = toJson(d->K.back());
      j["P_0"] = toJson(d->P0());
      j["QN"] = toJson(d->QN);
      j["tau_ff_max"] = toJson(VecX(d->tau_ff.cwiseAbs().colwise().maxCoeff().transpose()));
      j["nominal"] = runJson(nominal);
      j["perturbed"] = runJson(perturbed);
      j["perturbed"]["initial_offset"] = toJson(offset);
      j["perturbed"]["final_error_fraction"] = perturbed.final_position_error / offset.cwiseAbs().maxCoeff();
      j["cost_prediction"] = {{"predicted_x0_P0_x0", perturbed.predicted_cost},
                              {"simulated_difference_cost", diffCost},
                              {"relative_difference", std::abs(diffCost - perturbed.predicted_cost) / perturbed.predicted_cost}};
      j["timings"]["simulation_s"] = nominal.wall_time + perturbed.wall_time;

      Table t;
      t.header.push_back("t");
      for (const char* p : {"q_ref", "q", "tau_ff", "tau", "e"})
        for (const std::string& c : jointColumns(p, n)) t.header.push_back(c);
      t.rows.resize(N, 1 + 5 * n);
      for (int k = 0; k < N; ++k) {
        const LqTrackingSample& s = perturbed.log[static_cast<std::size_t>(k)];
        t.rows.row(k) << s.t, d->q_ref.row(k), d->q_ref.row(k) + s.error.head(n).transpose(), d->tau_ff.row(k),
            s.tau.transpose(), -s.error.head(n).transpose();
      }
      out.addTable("tracking.csv", t);
      std::vector<int> ref, act, err, tauCols;
      for (int i = 0; i < n; ++i) {
        ref.push_back(1 + i);
        act.push_back(1 + n + i);
        err.push_back(1 + 4 * n + i);
      }
      const Plot q = trackingPlot("q.png", robot.name + ": LQ tracking from the perturbed start, q_ref (dashed) and q (solid)",
                                  "tracking.csv", ref, act, err, "q [rad | m]", "q_ref - q [rad | m]");
      // Feedforward dashed, applied solid, in the joint's colour.
      Plot tau = trackingPlot("tau.png", robot.name + ": LQ tracking, feedforward (dashed) and applied (solid) torques", "tracking.csv",
                              {}, {}, {}, "tau [N m | N]", "");
      for (int i = 0; i < n; ++i) {
        tau.y_columns.insert(tau.y_columns.end(), {1 + 2 * n + i, 1 + 3 * n + i});
        tau.colours.insert(tau.colours.end(), {i, i});
        tau.dashed.insert(tau.dashed.end(), {true, false});
      }
      out.addPlot(q);
      out.addPlot(tau);
    };
  };
  return kind;
}

}  // namespace trajkit::io

// design.robot_servo: an LQG joint servo for a robot about a rest configuration q₀, designed on
// the linearised, ZOH-discretised model and run in the nonlinear closed-loop simulator.
//
// Design (deviation coordinates δx = [q − q₀; q̇], δτ = τ − τ₀, τ₀ = g(q₀)):
//   continuous  δẋ = A δx + B δτ  (lineariseAtRest)  →  Φ, Γ  (ZOH c2d at the control period, F.24)
//   regulator   u_k = −K x̂_{k|k},  K = dlqr(Φ, Γ, Q, R)  (G.40)
//   estimator   Kalman FILTER form (correction then prediction, spec/50 H):
//               x̂_{k|k} = x̂_k + K^f (y_k − C x̂_k),   x̂_{k+1} = Φ x̂_{k|k} + Γ u_k,
//               with the steady-state gains of steadyStateKalman (the dual DARE):
//   noise       torque noise w_k ~ N(0, diag σ_τ²), held over each period like the control, so the
//               discrete process noise is exactly Qn = Γ diag(σ_τ²) Γᵀ; measurement y_k = q_k − q₀ + z_k,
//               z_k ~ N(0, σ_q² I), Rn = diag(σ_q²).
//   P           = Σ_{k|k}, the filtered covariance: the prediction of E (x_k − x̂_{k|k})(…)ᵀ that the
//               Monte Carlo run checks.
#include <Eigen/Eigenvalues>

#include <cmath>
#include <memory>
#include <random>

#include "common.hpp"
#include "design_common.hpp"
#include "kinds.hpp"
#include "trajkit/control/c2d.hpp"
#include "trajkit/control/kalman.hpp"
#include "trajkit/control/linearise.hpp"
#include "trajkit/control/lqr.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/sim/simulate.hpp"

namespace trajkit::io {
namespace {

struct ServoDesign {
  VecX q0, tau0;
  MatX Phi, Gamma, C, K, Kf, G, P, Sigma;
  control::CVec regulatorPoles, estimatorPoles, closedLoopPoles;
  double Ts = 0;
};

/// One sample of the controller's own log (at a control instant).
struct ServoSample {
  double t;
  VecX q, qd, tau, qhat;
  VecX error;  ///< x − x̂_{k|k} in deviation coordinates
};

/// The LQG controller: measures q with noise, runs the steady-state Kalman filter on the
/// discrete linear model and applies τ = τ₀ − K x̂_{k|k} (+ the torque process noise, which
/// stands for an unmodelled disturbance and is not known to the filter).
class LqgServoController final : public Controller {
 public:
  LqgServoController(const ServoDesign& d, VecX sigmaQ, VecX sigmaTau, unsigned seed)
      : d_(d), sigmaQ_(std::move(sigmaQ)), sigmaTau_(std::move(sigmaTau)), seed_(seed) {}

  void reset() override {
    rng_.seed(seed_);
    started_ = false;
    log_.clear();
  }

  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override {
    const Eigen::Index n = q.size();
    VecX y = q - d_.q0;
    for (Eigen::Index i = 0; i < n; ++i) y[i] += sigmaQ_[i] * normal_(rng_);
    if (!started_) {  // x̂_0 = [y_0; 0]: the first measurement starts the estimate (at rest)
      xhat_ = VecX::Zero(2 * n);
      xhat_.head(n) = y;
      started_ = true;
    }
    xhat_ += d_.Kf * (y - d_.C * xhat_);  // correction x̂_{k|k}
    const VecX u = -d_.K * xhat_;
    VecX w(n);
    for (Eigen::Index i = 0; i < n; ++i) w[i] = sigmaTau_[i] * normal_(rng_);
    tau = d_.tau0 + u + w;
    VecX x(2 * n);
    x << q - d_.q0, qd;
    log_.push_back({t, q, qd, tau, d_.q0 + xhat_.head(n), x - xhat_});
    xhat_ = d_.Phi * xhat_ + d_.Gamma * u;  // prediction x̂_{k+1}
  }

  const std::vector<ServoSample>& log() const { return log_; }

 private:
  const ServoDesign& d_;
  VecX sigmaQ_, sigmaTau_;
  unsigned seed_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  VecX xhat_;
  bool started_ = false;
  std::vector<ServoSample> log_;
};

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

/// Augmented discrete closed loop in (x, x̂_k), x̂_k the prediction (see the header comment).
MatX closedLoopMatrix(const ServoDesign& d) {
  const Eigen::Index m = d.Phi.rows();
  const MatX I = MatX::Identity(m, m);
  const MatX F = d.Phi - d.Gamma * d.K;
  const MatX KfC = d.Kf * d.C;
  MatX Acl(2 * m, 2 * m);
  Acl << d.Phi - d.Gamma * d.K * KfC, -d.Gamma * d.K * (I - KfC), F * KfC, F * (I - KfC);
  return Acl;
}

struct JointResponse {
  std::vector<nlohmann::json> settling, overshoot, finalError;
  bool settled = true;
};

/// Settling time to 2 % of the initial offset (of the largest offset for a joint that starts
/// at q₀), overshoot past q₀ in % of that offset, final |q − q₀|.
JointResponse response(const std::vector<ServoSample>& log, const VecX& q0, const VecX& offset) {
  JointResponse r;
  const double maxOffset = offset.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < q0.size(); ++i) {
    const double ref = offset[i] != 0 ? std::abs(offset[i]) : maxOffset;
    const double sign = offset[i] > 0 ? 1.0 : offset[i] < 0 ? -1.0 : 0.0;
    double settle = log.front().t, over = 0;
    bool inside = true;
    for (const ServoSample& s : log) {
      const double dev = s.q[i] - q0[i];
      if (std::abs(dev) > 0.02 * ref) {
        settle = s.t;  // last time outside the band; settled from the next sample on
        inside = false;
      } else if (!inside) {
        inside = true;
        settle = s.t;
      }
      over = std::max(over, sign != 0 ? -sign * dev : std::abs(dev));
    }
    if (!inside) r.settled = false;
    r.settling.push_back(inside ? nlohmann::json(settle) : nlohmann::json());
    r.overshoot.push_back(100.0 * over / ref);
    r.finalError.push_back(std::abs(log.back().q[i] - q0[i]));
  }
  return r;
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
    auto d = std::make_shared<ServoDesign>();
    d->q0 = op.at("q", "the joint positions of the operating point").angles(n);
    d->Ts = root.at("control_period", "the control period in s").positive();
    const double duration = root.at("duration", "the simulated time in s").positive();
    const Value off = root.at("initial_offset", "the start perturbation {q: [...]}");
    off.allowKeys({"q"});
    const VecX offset = off.at("q", "the joint offsets of the start from the operating point").angles(n);
    if (offset.cwiseAbs().maxCoeff() == 0) off.at("q", "").fail("expected a non-zero offset (the response is measured against it)");
    const double step = root.has("integrator_step") ? root.at("integrator_step", "").positive() : d->Ts / 5;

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
    const VecX sigmaQ = perJoint(pv, n), sigmaTau = perJoint(tv, n);
    for (int i = 0; i < n; ++i) {
      if (!(sigmaQ[i] > 0)) pv.fail("expected positive standard deviations (the filter needs R > 0)");
      if (!(sigmaTau[i] > 0)) tv.fail("expected positive standard deviations (the noise must excite every mode)");
    }

    int runs = 20;
    unsigned seed = 1;
    if (auto mc = root.find("monte_carlo")) {
      mc->allowKeys({"runs", "seed"});
      if (auto r = mc->find("runs")) {
        runs = r->integer();
        if (runs < 2) r->fail("expected at least 2 runs");
      }
      if (auto s = mc->find("seed")) {
        const int si = s->integer();
        if (si < 0) s->fail("expected a non-negative seed");
        seed = static_cast<unsigned>(si);
      }
    }
    DynamicsOptions terms;
    terms.friction = false;  // default off: Coulomb friction is not in the linear design model
    if (root.has("terms")) terms = readDynamicsTerms(root.find("terms"));

    const std::optional<std::string> failure = runDesign(root.at("weights", "").where(), [&] {
      const control::RobotLinearisation lin = control::lineariseAtRest(robot, d->q0, terms);
      d->tau0 = lin.u0;
      const control::Discretization dz = control::c2d(lin.sys.A, lin.sys.B, d->Ts);
      d->Phi = dz.Phi;
      d->Gamma = dz.Gamma;
      d->C = lin.sys.C;
      const control::LqrResult lq = control::dlqr(d->Phi, d->Gamma, Q, R);
      d->K = lq.K;
      d->regulatorPoles = lq.poles;
      const MatX Qn = d->Gamma * sigmaTau.array().square().matrix().asDiagonal() * d->Gamma.transpose();
      const MatX Rn = sigmaQ.array().square().matrix().asDiagonal();
      const control::KalmanSteadyState kf = control::steadyStateKalman(d->Phi, d->C, Qn, Rn);
      d->Kf = kf.Kf;
      d->G = kf.G;
      d->P = kf.SigmaFiltered;
      d->Sigma = kf.Sigma;
      d->estimatorPoles = kf.poles;
      d->closedLoopPoles = Eigen::EigenSolver<MatX>(closedLoopMatrix(*d), false).eigenvalues();
    });

    return [=](Output& out) {
      if (failure) throwNumerical(*failure);
      SimulationOptions o;
      o.duration = duration;
      o.integrator = Integrator::RK4;
      o.step = step;
      o.control_period = d->Ts;
      o.log_period = duration;  // the controller keeps its own log at every control instant
      o.dynamics = terms;
      SimulationInput in;
      in.q0 = d->q0 + offset;
      in.qd0 = VecX::Zero(n);
      auto run = [&](const VecX& sq, const VecX& st, unsigned s) {
        LqgServoController c(*d, sq, st, s);
        const SimulationResult r = simulate(robot, c, in, o);
        if (!r.ok()) throwNumerical(std::string("simulation stopped (") + toString(r.status) + "): " + r.message);
        return std::make_pair(c.log(), r.summary.wall_time);
      };
      double wall = 0;
      // Noise-free response: the deterministic LQG transient (the filter still starts at x̂ = 0).
      const auto [nominal, w0] = run(VecX::Zero(n), VecX::Zero(n), 0);
      wall += w0;
      const JointResponse resp = response(nominal, d->q0, offset);

      // Monte Carlo: x − x̂_{k|k} at the last control instant (independent across runs) and
      // pooled over the second half of every run (correlated in time: informative only).
      const Eigen::Index m = 2 * n;
      MatX endCov = MatX::Zero(m, m), avgCov = MatX::Zero(m, m);
      long avgCount = 0;
      VecX endPosSq = VecX::Zero(n);
      std::vector<ServoSample> first;
      double endTime = 0;
      for (int k = 0; k < runs; ++k) {
        auto [log, wk] = run(sigmaQ, sigmaTau, seed + static_cast<unsigned>(k));
        wall += wk;
        const ServoSample& last = log.back();
        endTime = last.t;
        endCov += last.error * last.error.transpose();
        endPosSq += (last.q - d->q0).array().square().matrix();
        for (std::size_t j = log.size() / 2; j < log.size(); ++j) {
          avgCov += log[j].error * log[j].error.transpose();
          ++avgCount;
        }
        if (k == 0) first = std::move(log);
      }
      endCov /= runs;
      avgCov /= static_cast<double>(avgCount);
      const VecX pd = d->P.diagonal();
      const VecX ratio = endCov.diagonal().cwiseQuotient(pd), ratioAvg = avgCov.diagonal().cwiseQuotient(pd);
      // The zero-mean sample variance of N Gaussian samples has relative std sqrt(2/N).
      const double tol = 3.0 * std::sqrt(2.0 / runs);
      const bool pass = ((ratio.array() - 1.0).abs() <= tol).all();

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
      j["response"] = {{"noise", "none"},
                       {"initial_offset", toJson(offset)},
                       {"settled", resp.settled},
                       {"settling_time_2pct", resp.settling},
                       {"overshoot_pct", resp.overshoot},
                       {"final_error", resp.finalError}};
      j["monte_carlo"] = {{"runs", runs},
                          {"seed", seed},
                          {"time", endTime},
                          {"P_diag", toJson(pd)},
                          {"empirical_diag", toJson(VecX(endCov.diagonal()))},
                          {"ratio", toJson(ratio)},
                          {"tolerance", tol},
                          {"pass", pass},
                          {"time_averaged_ratio", toJson(ratioAvg)},
                          {"time_averaged_samples", avgCount},
                          {"rms_position_error_end", toJson(VecX((endPosSq / runs).cwiseSqrt()))}};
      j["timings"]["simulation_s"] = wall;

      Table t;
      t.header.push_back("t");
      for (const char* p : {"q", "qd", "tau", "qhat"})
        for (const std::string& c : jointColumns(p, n)) t.header.push_back(c);
      t.rows.resize(static_cast<Eigen::Index>(first.size()), 1 + 4 * n);
      for (std::size_t k = 0; k < first.size(); ++k) {
        const ServoSample& s = first[k];
        t.rows.row(static_cast<Eigen::Index>(k)) << s.t, s.q.transpose(), s.qd.transpose(), s.tau.transpose(), s.qhat.transpose();
      }
      out.addTable("servo.csv", t);
      Plot q{"q.png", robot.name + ": LQG servo, joint positions q and estimates qhat (Monte Carlo run 1)", "servo.csv", 0, {}, "t [s]", "q [rad | m]"};
      Plot tau{"tau.png", robot.name + ": LQG servo, joint torques", "servo.csv", 0, {}, "t [s]", "tau [N m | N]"};
      for (int i = 0; i < n; ++i) {
        q.y_columns.push_back(1 + i);
        q.y_columns.push_back(1 + 3 * n + i);
        tau.y_columns.push_back(1 + 2 * n + i);
      }
      out.addPlot(q);
      out.addPlot(tau);
    };
  };
  return kind;
}

}  // namespace trajkit::io

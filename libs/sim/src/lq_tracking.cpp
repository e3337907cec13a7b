// Finite-horizon, time-varying LQ tracking along a reference trajectory (see lq_tracking.hpp).
#include "trajkit/sim/lq_tracking.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <string>

#include "trajkit/control/c2d.hpp"
#include "trajkit/control/linearise.hpp"
#include "trajkit/control/lqr.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/core/format.hpp"
#include "trajkit/dynamics/rnea.hpp"
#include "trajkit/sim/simulate.hpp"

namespace trajkit {
namespace {

std::string shape(const MatX& M) { return std::to_string(M.rows()) + "x" + std::to_string(M.cols()); }

/// size×size, finite, symmetric; then ⪰ 0 (psd) or > 0 (Cholesky).
void requireWeight(const MatX& M, Eigen::Index size, const char* what, bool definite) {
  const std::string who = std::string("designLqTracking: ") + what;
  if (M.rows() != size || M.cols() != size)
    throwBadInput(who + " must be " + std::to_string(size) + "x" + std::to_string(size) + ", got " + shape(M));
  if (!M.allFinite()) throwBadInput(who + " must be finite");
  const double scale = std::max(1.0, M.norm());
  if ((M - M.transpose()).norm() > 1e-12 * scale) throwBadInput(who + " must be symmetric");
  if (definite) {
    if (Eigen::LLT<MatX>(M).info() != Eigen::Success) throwBadInput(who + " must be positive definite");
    return;
  }
  const double minEig = Eigen::SelfAdjointEigenSolver<MatX>(M, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
  if (minEig < -1e-12 * scale)
    throwBadInput(who + " must be positive semidefinite (smallest eigenvalue " + formatNumber(minEig) + ")");
}

}  // namespace

VecX LqTrackingDesign::referenceState(int k) const {
  const int n = dof();
  const int kk = std::clamp(k, 0, static_cast<int>(q_ref.rows()) - 1);
  VecX x(2 * n);
  x << q_ref.row(kk).transpose(), qd_ref.row(kk).transpose();
  return x;
}

double LqTrackingDesign::predictedCost(const VecX& q, const VecX& qd) const {
  const int n = dof();
  if (q.size() != n || qd.size() != n || P.empty())
    throwBadInput("LqTrackingDesign::predictedCost: expected q and qd with " + std::to_string(n) +
                  " entries and a design with a horizon");
  VecX x(2 * n);
  x << q, qd;
  const VecX e = x - referenceState(0);
  return e.dot(P.front() * e);
}

LqTrackingDesign designLqTracking(const Robot& robot, const LqTrackingReference& ref, double Ts, const MatX& Q,
                                  const MatX& R, const MatX& QN, const LqTrackingOptions& options) {
  const Eigen::Index n = robot.dof();
  if (n == 0) throwBadInput("designLqTracking: the robot has no joints");
  if (!(Ts > 0) || !std::isfinite(Ts))
    throwBadInput("designLqTracking: the control period Ts must be finite and > 0, got " + formatNumber(Ts));
  if (!(options.time_tolerance > 0)) throwBadInput("designLqTracking: time_tolerance must be > 0");
  const Eigen::Index S = ref.t.size();
  if (S < 2)
    throwBadInput("designLqTracking: the reference needs at least 2 samples (one step), got " + std::to_string(S));
  auto requireSamples = [&](const MatX& M, const char* what) {
    if (M.rows() != S || M.cols() != n)
      throwBadInput(std::string("designLqTracking: reference.") + what + " must be " + std::to_string(S) + "x" +
                    std::to_string(n) + " (one row per sample, one column per joint), got " + shape(M));
    if (!M.allFinite()) throwBadInput(std::string("designLqTracking: reference.") + what + " must be finite");
  };
  requireSamples(ref.q, "q");
  requireSamples(ref.qd, "qd");
  requireSamples(ref.qdd, "qdd");
  if (!ref.t.allFinite()) throwBadInput("designLqTracking: reference.t must be finite");
  for (Eigen::Index k = 0; k + 1 < S; ++k)
    if (std::abs(ref.t[k + 1] - ref.t[k] - Ts) > options.time_tolerance * Ts)
      throwBadInput("designLqTracking: the reference samples must be spaced by Ts = " + formatNumber(Ts) + " s; t[" +
                    std::to_string(k + 1) + "] - t[" + std::to_string(k) + "] = " + formatNumber(ref.t[k + 1] - ref.t[k]));
  requireWeight(Q, 2 * n, "the state weight Q (on [q - q_ref; qd - qd_ref])", false);
  if (QN.size() != 0) requireWeight(QN, 2 * n, "the terminal weight QN (or an empty matrix)", false);
  requireWeight(R, n, "the torque weight R", true);

  LqTrackingDesign d;
  d.Ts = Ts;
  d.t = ref.t;
  d.q_ref = ref.q;
  d.qd_ref = ref.qd;
  d.qdd_ref = ref.qdd;
  d.Q = Q;
  d.R = R;
  d.dynamics = options.dynamics;
  d.tau_ff.resize(S, n);
  const Eigen::Index N = S - 1;
  std::vector<VecX> qs, qds, taus;
  qs.reserve(N);
  qds.reserve(N);
  taus.reserve(N);
  for (Eigen::Index k = 0; k < S; ++k) {
    const VecX q = ref.q.row(k).transpose(), qd = ref.qd.row(k).transpose(), qdd = ref.qdd.row(k).transpose();
    const VecX tau = rnea<double>(robot, q, qd, qdd, options.dynamics);  // exact feedforward
    d.tau_ff.row(k) = tau.transpose();
    if (k < N) {  // step k is linearised at its starting sample (ZOH: the torque is held from t_k)
      qs.push_back(q);
      qds.push_back(qd);
      taus.push_back(tau);
    }
  }
  const std::vector<control::RobotLinearisation> lin =
      control::lineariseAlongTrajectory(robot, qs, qds, taus, options.dynamics);
  if (QN.size() != 0) {
    d.QN = QN;
  } else {  // the stationary cost-to-go of the final sample's model: no end effect at t_N (G.40)
    const VecX qN = ref.q.row(N).transpose(), qdN = ref.qd.row(N).transpose();
    const control::RobotLinearisation last =
        control::linearise(robot, qN, qdN, VecX(d.tau_ff.row(N).transpose()), options.dynamics);
    const control::Discretization dN = control::c2d(last.sys.A, last.sys.B, Ts);
    d.QN = control::dlqr(dN.Phi, dN.Gamma, Q, R).S;
  }
  for (const control::RobotLinearisation& l : lin)
    if (!l.coulombKinks.empty()) ++d.coulomb_kink_samples;
  control::DiscreteLinearisation dz = control::discretise(lin, Ts);  // (F.24) per frozen sample
  d.Phi = std::move(dz.Phi);
  d.Gamma = std::move(dz.Gamma);
  // (G.37)–(G.41): K_k = (R + Γ_kᵀP_{k+1}Γ_k)⁻¹Γ_kᵀP_{k+1}Φ_k backwards from P_N = Q_N.
  control::FiniteHorizonLQ lq =
      control::dlqrFinite(d.Phi, d.Gamma, {Q}, {R}, d.QN, static_cast<int>(N), {}, options.update_form);
  d.K = std::move(lq.K);
  d.P = std::move(lq.P);
  for (const MatX& P : d.P)
    if (!P.allFinite()) throwNumerical("designLqTracking: the Riccati recursion produced a non-finite P_k");
  return d;
}

LqTrackingController::LqTrackingController(LqTrackingDesign design) : d_(std::move(design)) {
  const Eigen::Index n = d_.q_ref.cols();
  const Eigen::Index S = d_.q_ref.rows();
  bool ok = n > 0 && S >= 2 && d_.Ts > 0 && d_.t.size() == S && d_.qd_ref.rows() == S && d_.qd_ref.cols() == n &&
            d_.tau_ff.rows() == S && d_.tau_ff.cols() == n && static_cast<Eigen::Index>(d_.K.size()) == S - 1;
  if (ok)
    for (const MatX& K : d_.K) ok = ok && K.rows() == n && K.cols() == 2 * n;
  if (!ok) throwBadInput("LqTrackingController: the design is empty or inconsistent (use designLqTracking)");
}

void LqTrackingController::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  const int n = d_.dof();
  if (q.size() != n || qd.size() != n)
    throwBadInput("LqTrackingController: the state has " + std::to_string(q.size()) + " joints, the design " +
                  std::to_string(n));
  const int N = d_.steps();
  const double s = (t - d_.t[0]) / d_.Ts;
  const double kr = std::round(s);
  if (std::abs(s - kr) > 1e-6)
    throwBadInput("LqTrackingController: called at t = " + formatNumber(t) + " s, not a sample instant t_0 + k·Ts (t_0 = " +
                  formatNumber(d_.t[0]) + " s, Ts = " + formatNumber(d_.Ts) + " s); set the control period to the design's Ts");
  const int k = static_cast<int>(std::clamp(kr, 0.0, static_cast<double>(N)));
  const int kg = std::min(k, N - 1);  // hold the last gain after the horizon
  VecX x(2 * n);
  x << q, qd;
  const VecX e = x - d_.referenceState(k);
  const VecX du = -d_.K[kg] * e;
  tau = d_.tau_ff.row(k).transpose() + du;
  log_.push_back({t, k, e, du, tau});
}

LqTrackingRun runLqTracking(const Robot& robot, const LqTrackingDesign& design, const VecX& q0, const VecX& qd0,
                            const LqTrackingRunOptions& options) {
  const Eigen::Index n = robot.dof();
  if (design.dof() != n)
    throwBadInput("runLqTracking: the design is for " + std::to_string(design.dof()) + " joints, the robot has " +
                  std::to_string(n));
  if (q0.size() != n || qd0.size() != n || !q0.allFinite() || !qd0.allFinite())
    throwBadInput("runLqTracking: q0 and qd0 must be finite with " + std::to_string(n) + " entries");
  if (!(options.integrator_step >= 0) || !std::isfinite(options.integrator_step))
    throwBadInput("runLqTracking: integrator_step must be >= 0 (0 selects Ts / 10)");
  const int N = design.steps();
  LqTrackingController c(design);

  SimulationOptions o;
  o.duration = N * design.Ts;
  o.integrator = Integrator::RK4;
  o.step = options.integrator_step > 0 ? options.integrator_step : design.Ts / 10;
  o.control_period = design.Ts;
  o.log_period = o.duration;  // the controller logs every control instant; the end state comes from here
  o.dynamics = options.plant;
  SimulationInput in{q0, qd0, design.t[0]};
  const SimulationResult r = simulate(robot, c, in, o);
  if (!r.ok()) throwNumerical(std::string("runLqTracking: simulation stopped (") + toString(r.status) + "): " + r.message);

  LqTrackingRun out;
  out.log = c.log();
  out.wall_time = r.summary.wall_time;
  VecX xN(2 * n);
  xN << r.q_final, r.qd_final;
  out.final_error = xN - design.referenceState(N);
  out.final_position_error = out.final_error.head(n).cwiseAbs().maxCoeff();
  out.max_position_error = out.final_position_error;
  for (const LqTrackingSample& s : out.log) {
    out.max_position_error = std::max(out.max_position_error, s.error.head(n).cwiseAbs().maxCoeff());
    if (s.k < N) out.cost += s.error.dot(design.Q * s.error) + s.du.dot(design.R * s.du);
  }
  out.cost += out.final_error.dot(design.QN * out.final_error);
  out.predicted_cost = design.predictedCost(q0, qd0);
  return out;
}

}  // namespace trajkit

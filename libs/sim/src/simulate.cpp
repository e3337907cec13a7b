// Closed-loop simulation: plant x = [q; q̇], ẋ = [q̇; q̈(q, q̇, τ)] with q̈ from the forward
// dynamics (2.107), τ sampled from the controller at the control instants and held in between
// (zero-order hold, spec/40 §5 RT-1/RT-2). Between two control instants the plant is a smooth
// ODE, so every integrator works segment by segment and never steps across an instant, where
// ẋ jumps and a step across it would lose the integrator's order. With continuous evaluation
// (ControllerEvaluation::Continuous) the torque is instead computed inside the right-hand side
// at every integrator stage, so ẋ = f(x, τ(t, x)) is one smooth ODE.
#include "trajkit/sim/simulate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include <boost/numeric/odeint.hpp>

#include "trajkit/core/error.hpp"
#include "trajkit/core/progress.hpp"
#include "trajkit/dynamics/energy.hpp"
#include "trajkit/dynamics/forward_dynamics.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/kinematics/jacobian.hpp"

namespace trajkit {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;

std::string timeString(double t) {
  std::ostringstream s;
  s.precision(10);
  s << "t = " << t << " s";
  return s.str();
}

/// The plant as odeint sees it. τ is held by the simulation loop; the right-hand side never
/// throws for a bad state: a non-finite state or a failed factorisation gives a NaN derivative
/// (remembered in `failure`), which the loop turns into a rejected step or NumericalFailure.
class Plant {
 public:
  Plant(const Robot& robot, const DynamicsOptions& options, const std::vector<ContactPlane>& environment)
      : robot_(robot), options_(options), environment_(environment), n_(robot.dof()), ws_(robot), kin_(robot),
        q_(VecX::Zero(n_)), qd_(VecX::Zero(n_)), qdd_(VecX::Zero(n_)), tau_total_(VecX::Zero(n_)), tau(VecX::Zero(n_)) {}

  /// Continuous evaluation: τ = controller(t, q, q̇) at every evaluation, clipped to `limits`.
  void evaluateControllerAtEveryStage(Controller& controller, const VecX& limits) {
    controller_ = &controller;
    limits_ = limits;
  }

  void operator()(const State& x, State& dxdt, double t) {
    ++evaluations;
    if (!acceleration(x, t)) {
      std::fill(dxdt.begin(), dxdt.end(), std::numeric_limits<double>::quiet_NaN());
      return;
    }
    for (int i = 0; i < n_; ++i) {
      dxdt[i] = x[n_ + i];
      dxdt[n_ + i] = qdd_[i];
    }
  }

  /// q̈ at state x and time t into qdd(); false (and `failure` set) when it cannot be computed.
  bool acceleration(const State& x, double t) {
    failure.clear();
    for (int i = 0; i < n_; ++i) {
      q_[i] = x[i];
      qd_[i] = x[n_ + i];
    }
    if (!q_.allFinite() || !qd_.allFinite()) {
      failure = "non-finite state";
      return false;
    }
    if (controller_ && !controllerTorque(t)) return false;
    try {
      if (environment_.empty()) {
        forwardDynamics(robot_, q_, qd_, tau, ws_, qdd_, options_);
      } else {
        // Contact at the TCP (spec/40 §1.5): τ + J_vᵀ f_env.
        const Frame T = computeForwardKinematics<double>(robot_, kin_, q_);
        computeJacobian<double>(robot_, kin_, q_, JacobianFrame::World, kin_.J);
        const Vec3 v = kin_.J.topRows<3>() * qd_;
        f_env_ = trajkit::environmentForce(environment_, T.p, v);
        tau_total_ = tau;
        tau_total_.noalias() += kin_.J.topRows<3>().transpose() * f_env_;
        forwardDynamics(robot_, q_, qd_, tau_total_, ws_, qdd_, options_);
      }
    } catch (const Error& e) {
      failure = e.message();
      return false;
    }
    if (!qdd_.allFinite()) {
      failure = "non-finite acceleration";
      return false;
    }
    return true;
  }

  const VecX& q() const { return q_; }
  const VecX& qd() const { return qd_; }
  const VecX& qdd() const { return qdd_; }
  /// The environment's force on the robot at the last evaluated state.
  const Vec3& environmentForce() const { return f_env_; }

 private:
  bool controllerTorque(double t) {
    tau.setZero();
    try {
      controller_->compute(t, q_, qd_, tau);
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::Numerical) throw;  // a wrongly set-up controller is bad input
      failure = "the controller failed: " + e.message();
      return false;
    }
    ++controller_calls;
    if (tau.size() != n_)
      throwBadInput("simulation: the controller returned " + std::to_string(tau.size()) +
                    " torques for a robot with " + std::to_string(n_) + " joints");
    if (!tau.allFinite()) {
      failure = "the controller returned a non-finite torque";
      return false;
    }
    bool clipped = false;
    for (int i = 0; i < n_; ++i) {
      if (tau[i] > limits_[i]) { tau[i] = limits_[i]; clipped = true; }
      if (tau[i] < -limits_[i]) { tau[i] = -limits_[i]; clipped = true; }
    }
    if (clipped) ++saturated_controls;
    return true;
  }

  Controller* controller_ = nullptr;  // continuous evaluation only
  VecX limits_;
  const Robot& robot_;
  DynamicsOptions options_;
  std::vector<ContactPlane> environment_;
  int n_;
  DynamicsWorkspace ws_;
  KinematicsData kin_;
  VecX q_, qd_, qdd_, tau_total_;
  Vec3 f_env_ = Vec3::Zero();

 public:
  VecX tau;              ///< the held torque (continuous evaluation: the last evaluated one)
  long evaluations = 0;  ///< integrator calls (the log's own evaluations are not counted)
  long controller_calls = 0, saturated_controls = 0;  ///< continuous evaluation's counts
  std::string failure;   ///< why the last evaluation failed
};

VecX torqueBounds(const Robot& robot, const SimulationOptions& o) {
  const int n = robot.dof();
  VecX lim = VecX::Constant(n, std::numeric_limits<double>::infinity());
  switch (o.torque_limits) {
    case TorqueLimitMode::Off: break;
    case TorqueLimitMode::FromRobot:
      for (int i = 0; i < n; ++i) lim[i] = robot.joints[i].limits.tau_max;
      break;
    case TorqueLimitMode::Explicit:
      if (o.tau_max.size() != n)
        throwBadInput("simulation: torque_limits = Explicit needs tau_max with one bound per joint (" +
                      std::to_string(n) + "), got " + std::to_string(o.tau_max.size()));
      lim = o.tau_max;
      break;
  }
  for (int i = 0; i < n; ++i)
    if (!(lim[i] > 0))
      throwBadInput("simulation: torque bound of joint " + std::to_string(i + 1) + " must be > 0");
  return lim;
}

void checkOptions(const Robot& robot, const SimulationInput& in, const SimulationOptions& o) {
  validate(robot);
  const int n = robot.dof();
  if (in.q0.size() != n || in.qd0.size() != n)
    throwBadInput("simulation: the robot has " + std::to_string(n) + " joints, got q0 of length " +
                  std::to_string(in.q0.size()) + " and qd0 of length " + std::to_string(in.qd0.size()));
  if (!in.q0.allFinite() || !in.qd0.allFinite() || !std::isfinite(in.t0))
    throwBadInput("simulation: the initial state and time must be finite");
  auto positive = [](double v, const char* what) {
    if (!(v > 0) || !std::isfinite(v)) throwBadInput(std::string("simulation: ") + what + " must be a finite number > 0");
  };
  positive(o.duration, "duration");
  positive(o.control_period, "control_period");
  if (!(o.log_period >= 0) || !std::isfinite(o.log_period))
    throwBadInput("simulation: log_period must be >= 0 (0: log at every control instant)");
  if (o.integrator == Integrator::RK4) {
    positive(o.step, "step");
  } else {
    if (!(o.abs_tol >= 0) || !(o.rel_tol >= 0) || !(o.abs_tol + o.rel_tol > 0) ||
        !std::isfinite(o.abs_tol + o.rel_tol))
      throwBadInput("simulation: abs_tol and rel_tol must be >= 0 and not both zero");
    positive(o.initial_step, "initial_step");
    if (!(o.min_step >= 0) || !(o.min_step < o.initial_step))
      throwBadInput("simulation: min_step must be >= 0 and below initial_step");
  }
  if (o.max_steps <= 0) throwBadInput("simulation: max_steps must be > 0");
  positive(o.divergence_limit, "divergence_limit");
  validate(o.environment);
}

/// The run itself; one object so that the integrators share the log and the counters.
class Run {
 public:
  Run(const Robot& robot, Controller& controller, const SimulationInput& in, const SimulationOptions& o)
      : robot_(robot), controller_(controller), o_(o), n_(robot.dof()), plant_(robot, o.dynamics, o.environment),
        limits_(torqueBounds(robot, o)), x_(2 * static_cast<std::size_t>(n_)), x_good_(x_.size()),
        q_(n_), qd_(n_) {
    t0_ = in.t0;
    t_end_ = in.t0 + o.duration;
    Tc_ = o.control_period;
    Tl_ = o.log_period > 0 ? o.log_period : o.control_period;
    // Instants closer than tol are the same instant (k·T_s and k'·T_log computed separately
    // differ by rounding only).
    tol_ = std::max(1e-9 * std::min(Tc_, Tl_), 16 * std::numeric_limits<double>::epsilon() *
                                                   (std::abs(t0_) + o.duration));
    segments_ = countBelow(o.duration, Tc_);
    log_grid_ = countBelow(o.duration, Tl_);
    const Eigen::Index rows = log_grid_ + 1;  // + the sample at the end time
    log_.t.resize(rows);
    log_.q.resize(rows, n_);
    log_.qd.resize(rows, n_);
    log_.qdd.resize(rows, n_);
    log_.tau.resize(rows, n_);
    if (!o.environment.empty()) log_.force.resize(rows, 3);
    if (o.log_energy) {
      log_.kinetic.resize(rows);
      log_.potential.resize(rows);
      log_.energy.resize(rows);
    }
    for (int i = 0; i < n_; ++i) {
      x_[i] = in.q0[i];
      x_[n_ + i] = in.qd0[i];
    }
    x_good_ = x_;
    t_good_ = t0_;
    continuous_ = o.evaluation == ControllerEvaluation::Continuous;
    if (continuous_) plant_.evaluateControllerAtEveryStage(controller_, limits_);
  }

  SimulationResult run() {
    controller_.reset();
    double t = t0_;
    for (long j = 0; j < segments_ && status_ == SimulationStatus::Finished; ++j) {
      const bool last = j + 1 == segments_;
      const double seg_end = last ? t_end_ : t0_ + static_cast<double>(j + 1) * Tc_;
      reportProgress(static_cast<double>(j) / static_cast<double>(segments_));
      if (!continuous_ && !control(t)) break;
      while (status_ == SimulationStatus::Finished && k_ < log_grid_ && logTime(k_) <= t + tol_) record(t, x_);
      if (status_ != SimulationStatus::Finished) break;
      const bool ok = o_.integrator == Integrator::RK4 ? integrateRk4(t, seg_end) : integrateDopri(t, seg_end);
      if (!ok) break;
      t = seg_end;
      if (last) record(t, x_);  // the sample at the end time, with the torque held over the last period
    }
    return finish();
  }

 private:
  // Number of k >= 0 with k·period < span − tol.
  long countBelow(double span, double period) const {
    long c = static_cast<long>(std::ceil((span - tol_) / period));
    while (c > 1 && static_cast<double>(c - 1) * period >= span - tol_) --c;
    while (static_cast<double>(c) * period < span - tol_) ++c;
    return std::max(c, 1L);
  }

  double logTime(Eigen::Index k) const {
    return k < log_grid_ ? t0_ + static_cast<double>(k) * Tl_ : t_end_;
  }

  bool fail(SimulationStatus status, double when, const std::string& why) {
    status_ = status;
    failure_time_ = when;
    message_ = why + " at " + timeString(when);
    return false;
  }

  /// Samples the controller at t and sets the held torque (with the limits applied).
  bool control(double t) {
    for (int i = 0; i < n_; ++i) {
      q_[i] = x_[i];
      qd_[i] = x_[n_ + i];
    }
    VecX& tau = plant_.tau;
    tau.setZero();
    try {
      controller_.compute(t, q_, qd_, tau);
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::Numerical) throw;  // a wrongly set-up controller is bad input
      return fail(SimulationStatus::NumericalFailure, t, "the controller failed: " + e.message());
    }
    ++summary_.controller_calls;
    if (tau.size() != n_)
      throwBadInput("simulation: the controller returned " + std::to_string(tau.size()) +
                    " torques for a robot with " + std::to_string(n_) + " joints");
    if (!tau.allFinite()) return fail(SimulationStatus::NumericalFailure, t, "the controller returned a non-finite torque");
    bool clipped = false;
    for (int i = 0; i < n_; ++i) {
      if (tau[i] > limits_[i]) { tau[i] = limits_[i]; clipped = true; }
      if (tau[i] < -limits_[i]) { tau[i] = -limits_[i]; clipped = true; }
    }
    if (clipped) ++summary_.saturated_controls;
    return true;
  }

  /// Appends the log row for state x at time t (τ: the held torque).
  void record(double t, const State& x) {
    if (!plant_.acceleration(x, t)) {
      fail(SimulationStatus::NumericalFailure, t, plant_.failure);
      return;
    }
    log_.t[k_] = t;
    log_.q.row(k_) = plant_.q().transpose();
    log_.qd.row(k_) = plant_.qd().transpose();
    log_.qdd.row(k_) = plant_.qdd().transpose();
    log_.tau.row(k_) = plant_.tau.transpose();
    if (!o_.environment.empty()) log_.force.row(k_) = -plant_.environmentForce().transpose();
    if (o_.log_energy) {
      const double K = kineticEnergy<double>(robot_, plant_.q(), plant_.qd(), o_.dynamics);  // (3.14) + rotors
      const double P = potentialEnergy<double>(robot_, plant_.q(), o_.dynamics);  // (3.41)
      log_.kinetic[k_] = K;
      log_.potential[k_] = P;
      log_.energy[k_] = K + P;
    }
    ++k_;
  }

  /// Checks a new state; false: the run is stopped (the last good state stays).
  bool acceptState(const State& x, double t) {
    for (double v : x) {
      if (!std::isfinite(v)) return fail(SimulationStatus::NumericalFailure, t, "non-finite state");
      if (std::abs(v) > o_.divergence_limit)
        return fail(SimulationStatus::NumericalFailure, t, "state diverged (|x| > divergence_limit)");
    }
    return true;
  }

  bool attemptAllowed(double t) {
    if (summary_.steps + summary_.rejected_steps < o_.max_steps) return true;
    return fail(SimulationStatus::StepLimitReached, t, "max_steps = " + std::to_string(o_.max_steps) + " used up");
  }

  /// RK4 over [a, b]: each piece between log instants in equal steps of at most `step`.
  bool integrateRk4(double a, double b) {
    auto sys = [this](const State& x, State& dx, double t) { plant_(x, dx, t); };
    double s = a;
    while (true) {
      const bool to_log = k_ < log_grid_ && logTime(k_) < b - tol_;
      const double e = to_log ? logTime(k_) : b;
      const long m = std::max(1L, static_cast<long>(std::ceil((e - s) / o_.step - 1e-9)));
      const double h = (e - s) / static_cast<double>(m);
      for (long i = 0; i < m; ++i) {
        const double ti = s + static_cast<double>(i) * h;
        if (!attemptAllowed(ti)) return false;
        rk4_.do_step(sys, x_, ti, h);
        ++summary_.steps;
        const double tn = i + 1 == m ? e : ti + h;
        if (!acceptState(x_, tn)) return false;
        x_good_ = x_;
        t_good_ = tn;
      }
      if (!to_log) return true;
      record(e, x_);
      if (status_ != SimulationStatus::Finished) return false;
      s = e;
    }
  }

  /// Dormand–Prince 5(4) over [a, b], never stepping past b; log instants inside a step from
  /// the dense output of the accepted step (Hairer–Nørsett–Wanner's continuous extension).
  bool integrateDopri(double a, double b) {
    auto sys = [this](const State& x, State& dx, double t) { plant_(x, dx, t); };
    dxdt_.resize(x_.size());
    x_new_.resize(x_.size());
    dxdt_new_.resize(x_.size());
    x_log_.resize(x_.size());
    // The torque changed at a, so the FSAL derivative of the previous segment is stale.
    sys(x_, dxdt_, a);
    if (!acceptDerivative(a)) return false;
    double t = a;
    while (b - t > tol_) {
      const double remaining = b - t;
      const bool clamped = dt_ >= remaining - tol_;
      double dt = clamped ? remaining : dt_;
      if (!attemptAllowed(t)) return false;
      double t_try = t;
      const auto result = dopri_.try_step(sys, x_, dxdt_, t_try, x_new_, dxdt_new_, dt);
      const bool finite_step = std::all_of(x_new_.begin(), x_new_.end(), [](double v) { return std::isfinite(v); }) &&
                               std::all_of(dxdt_new_.begin(), dxdt_new_.end(), [](double v) { return std::isfinite(v); });
      if (result == odeint::fail || !finite_step) {
        ++summary_.rejected_steps;
        // A non-finite trial step is rejected like an inaccurate one, with the largest cut.
        dt_ = finite_step && std::isfinite(dt) ? dt : 0.2 * (clamped ? remaining : dt_);
        if (dt_ < o_.min_step) {
          if (!finite_step)
            return fail(SimulationStatus::NumericalFailure, t,
                        (plant_.failure.empty() ? std::string("non-finite state") : plant_.failure) +
                            " even with steps below min_step");
          return fail(SimulationStatus::StepSizeUnderflow, t,
                      "step size " + std::to_string(dt_) + " s below min_step");
        }
        continue;
      }
      ++summary_.steps;
      const double t_new = clamped ? b : t_try;
      if (!acceptState(x_new_, t_new)) return false;
      // Dense output for the log instants inside (t, t_new); one at b is the next segment's.
      while (k_ < log_grid_ && logTime(k_) < std::min(t_new + tol_, b - tol_)) {
        const double tl = std::min(logTime(k_), t_new);
        dopri_.stepper().calc_state(tl, x_log_, x_, dxdt_, t, x_new_, dxdt_new_, t_new);
        record(tl, x_log_);
        if (status_ != SimulationStatus::Finished) return false;
      }
      // After a step shortened to hit b, keep the longer step the controller had wanted.
      dt_ = clamped ? std::max(dt, dt_) : dt;
      std::swap(x_, x_new_);
      std::swap(dxdt_, dxdt_new_);
      t = t_new;
      x_good_ = x_;
      t_good_ = t;
    }
    return true;
  }

  bool acceptDerivative(double t) {
    if (std::all_of(dxdt_.begin(), dxdt_.end(), [](double v) { return std::isfinite(v); })) return true;
    return fail(SimulationStatus::NumericalFailure, t, plant_.failure.empty() ? "non-finite derivative" : plant_.failure);
  }

  SimulationResult finish() {
    SimulationResult r;
    r.status = status_;
    r.message = message_;
    r.final_time = t_good_;
    r.failure_time = status_ == SimulationStatus::Finished ? t_good_ : failure_time_;
    r.q_final.resize(n_);
    r.qd_final.resize(n_);
    for (int i = 0; i < n_; ++i) {
      r.q_final[i] = x_good_[i];
      r.qd_final[i] = x_good_[n_ + i];
    }
    if (k_ < log_.t.size()) {  // a failed run: keep the rows written so far
      log_.t.conservativeResize(k_);
      log_.q.conservativeResize(k_, n_);
      log_.qd.conservativeResize(k_, n_);
      log_.qdd.conservativeResize(k_, n_);
      log_.tau.conservativeResize(k_, n_);
      if (!o_.environment.empty()) log_.force.conservativeResize(k_, 3);
      if (o_.log_energy) {
        log_.kinetic.conservativeResize(k_);
        log_.potential.conservativeResize(k_);
        log_.energy.conservativeResize(k_);
      }
    }
    r.log = std::move(log_);
    summary_.rhs_evaluations = plant_.evaluations;
    summary_.controller_calls += plant_.controller_calls;
    summary_.saturated_controls += plant_.saturated_controls;
    r.summary = summary_;
    return r;
  }

  const Robot& robot_;
  Controller& controller_;
  const SimulationOptions& o_;
  int n_;
  Plant plant_;
  VecX limits_;
  State x_, x_good_;
  VecX q_, qd_;
  double t0_ = 0, t_end_ = 0, Tc_ = 0, Tl_ = 0, tol_ = 0;
  long segments_ = 0;
  bool continuous_ = false;
  Eigen::Index log_grid_ = 0;
  Eigen::Index k_ = 0;  // next log row
  SimulationLog log_;
  SimulationSummary summary_;
  SimulationStatus status_ = SimulationStatus::Finished;
  std::string message_;
  double failure_time_ = 0, t_good_ = 0;

  odeint::runge_kutta4<State> rk4_;
  // Dormand–Prince 5(4) with the standard error checker |err_i| ≤ abs + rel·(|x_i| + h|ẋ_i|).
  using Dopri = odeint::controlled_runge_kutta<odeint::runge_kutta_dopri5<State>>;
  Dopri dopri_{Dopri::error_checker_type(o_.abs_tol, o_.rel_tol, 1.0, 1.0)};
  double dt_ = o_.initial_step;  // the step the controller wants next
  State dxdt_, x_new_, dxdt_new_, x_log_;
};

}  // namespace

SimulationResult simulate(const Robot& robot, Controller& controller, const SimulationInput& input,
                          const SimulationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  checkOptions(robot, input, options);
  Run run(robot, controller, input, options);
  SimulationResult result = run.run();
  result.summary.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace trajkit

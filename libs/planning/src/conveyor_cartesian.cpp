#include "trajkit/planning/conveyor_cartesian.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <functional>

#include "trajkit/core/axis_angle.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/inverse.hpp"
#include "trajkit/planning/timing.hpp"

namespace trajkit {

CartesianPursuit::CartesianPursuit(const Frame& current, const Frame& B0, const Frame& C0,
                                   const CartesianLimits& limits, double tau, double dt,
                                   double Tmin)
    : tau_(tau), dt_(dt), t_(-tau), pose_(current), target_(B0) {
  if (!(tau > 0) || !(dt > 0)) throwBadInput("CartesianPursuit needs τ > 0 and Δt > 0");
  const double beta0 = axisAngle(Mat3(B0.R.transpose() * C0.R)).phi;  // β(−τ) of (4.63)
  T_ = segmentTimeCartesian((C0.p - B0.p).norm(), beta0, limits.v_max, limits.w_max, tau,
                            Tmin);  // (4.69)
}

Frame CartesianPursuit::step(const Frame& B, const Frame& C) {
  const double t = t_;
  // 1. (4.63): Rot(b, β) = A_B(t)⁻¹A_C(t), as the rotation vector bβ
  const Vec3 bBeta = rotationVector(Mat3(B.R.transpose() * C.R));
  // 2. the parabolic profile of (4.64)–(4.65) with B′ := B (v_BB′ = 0)
  const double g = t <= tau_ ? (tau_ + t) * (tau_ + t) / (4 * tau_ * T_) : t / T_;
  target_.R = B.R * rotationFromVector(Vec3(g * bBeta));  // (4.66)
  target_.p = B.p + g * (C.p - B.p);                       // (4.64)
  // 3. (4.62): Rot(a, α) = A(t)⁻¹A_k(t)
  const Vec3 aAlpha = rotationVector(Mat3(pose_.R.transpose() * target_.R));
  alpha_ = aAlpha.norm();
  dist_ = (target_.p - pose_.p).norm();
  // 4. the error factor; f := 0 once t + Δt ≥ T
  const double f = t + dt_ >= T_ ? 0.0 : (T_ - (t + dt_)) / (T_ - t);
  // 5. (4.67) [FIX-E2] and (4.68)
  pose_.p = target_.p - f * (target_.p - pose_.p);
  pose_.R = target_.R * rotationFromVector(Vec3(-f * aAlpha));
  t_ = t + dt_;
  return pose_;
}

namespace {

using GoalFn = std::function<Frame(double s)>;

Vec3 rotationDifference(const Mat3& Ra, const Mat3& Rb) {
  return rotationVector(Mat3(Ra * Rb.transpose()));  // ≈ ω·Δt for Ra = R(t+Δt), Rb = R(t)
}

}  // namespace

CartesianTrajectory pursueCartesian(const Robot& robot, const VecX& q_start,
                                    const std::vector<CartesianViaPoint>& vias,
                                    const CartesianPlannerOptions& options,
                                    const ConveyorSignal& conveyor) {
  checkJointVector(robot, q_start.size());
  if (vias.empty()) throwBadInput("Cartesian pursuit needs at least one via point");
  const double dt = options.dt;
  if (!(dt > 0)) throwBadInput("Cartesian pursuit: the sampling period dt must be positive");
  // the pursuit is a recursion over uniform ticks (4.67): it has no Book sampling
  if (options.sampling != SamplingMode::FixedRate)
    throwBadInput("Cartesian pursuit: only SamplingMode::FixedRate applies (uniform ticks of (4.67))");
  // §4.5.1: discontinuous acceleration, τ by (4.55) unless given
  const double tau = options.tau ? *options.tau
                                 : tauCartesian(options.limits.v_max, options.limits.a_max,
                                                options.limits.w_max, options.limits.e_max,
                                                BlendKind::Parabolic);
  const auto sAt = [&](double t) { return conveyor ? conveyor(t).s : 0.0; };

  const std::vector<GoalVisit> sequence = goalSequence(vias, static_cast<bool>(conveyor));

  const Frame start = flangeFrame(robot, q_start);
  GoalFn prevGoal = [start](double) { return start; };
  std::vector<double> times{0.0};
  std::vector<Frame> poses{start};
  std::vector<int> segOf{0};
  std::vector<std::string> labels;
  Frame pose = start;
  double tAbs = 0.0;  // absolute time of the current segment's relative −τ
  for (std::size_t k = 0; k < sequence.size(); ++k) {
    const CartesianViaPoint& via = vias[sequence[k].via];
    const GoalFn goal = [&via](double s) { return via.T0m(s); };
    labels.push_back(via.label);
    const double s0 = sAt(tAbs);
    CartesianPursuit P(pose, prevGoal(s0), goal(s0), options.limits, tau, dt, sequence[k].Tmin);
    const bool last = k + 1 == sequence.size();
    // switch at the first tick with t ≥ T − τ; the last segment runs to T and is then held
    const double tStop = last ? P.T() + options.hold_time : P.T() - tau;
    while (P.t() < tStop - 1e-9 * dt) {
      const double s = sAt(tAbs + P.t() + tau);
      pose = P.step(prevGoal(s), goal(s));
      times.push_back(tAbs + P.t() + tau);
      poses.push_back(pose);
      segOf.push_back(static_cast<int>(k));
    }
    tAbs += P.t() + tau;
    prevGoal = goal;
  }

  CartesianTrajectory out;
  out.joint_rates = JointRateMethod::FiniteDifference;
  const std::string branch0 =
      options.indicator ? options.indicator(robot, q_start) : indicators(robot, q_start);
  const std::size_t n = times.size();
  out.samples.resize(n);
  VecX qPrev = q_start;
  for (std::size_t i = 0; i < n; ++i) {
    CartesianSample& smp = out.samples[i];
    smp.t = times[i];
    smp.segment = segOf[i];
    smp.T0m = poses[i];
    smp.q = continueSolution(robot, poses[i], qPrev, branch0, options, times[i], labels[segOf[i]]);
    smp.branch = branch0;
    qPrev = smp.q;
  }
  // differences of the samples (uniform Δt): central inside, one-sided at the ends
  const auto idx = [&](std::size_t i) { return std::pair{i == 0 ? 0 : i - 1, i + 1 == n ? i : i + 1}; };
  for (std::size_t i = 0; i < n; ++i) {
    const auto [a, b] = idx(i);
    const double h = times[b] - times[a];
    CartesianSample& smp = out.samples[i];
    if (h <= 0) {
      smp.qd = VecX::Zero(robot.dof());
      continue;
    }
    smp.rates.v = (poses[b].p - poses[a].p) / h;
    smp.rates.omega = rotationDifference(poses[b].R, poses[a].R) / h;
    smp.qd = (out.samples[b].q - out.samples[a].q) / h;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto [a, b] = idx(i);
    const double h = times[b] - times[a];
    CartesianSample& smp = out.samples[i];
    if (h <= 0) {
      smp.qdd = VecX::Zero(robot.dof());
      continue;
    }
    smp.rates.a = (out.samples[b].rates.v - out.samples[a].rates.v) / h;
    smp.rates.epsilon = (out.samples[b].rates.omega - out.samples[a].rates.omega) / h;
    smp.qdd = (out.samples[b].qd - out.samples[a].qd) / h;
  }
  return out;
}

}  // namespace trajkit

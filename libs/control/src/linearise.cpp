// Linearised robot dynamics: exact Jacobians of q̈(q, q̇, τ) by ceres::Jet through the templated
// forwardDynamics of libs/dynamics (jet.hpp provides the Jet12 instantiation), and the DC-motor
// circuit of spec/20 §8.4 when the input is the motor voltage.
#include "trajkit/control/linearise.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Cholesky>

#include "trajkit/control/c2d.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/forward_dynamics.hpp"
#include "trajkit/dynamics/jet.hpp"
#include "trajkit/dynamics/rnea.hpp"

namespace trajkit::control {

namespace {

void requireVector(const VecX& v, int n, const std::string& name) {
  if (v.size() != n)
    throwBadInput("linearise: " + name + " must have " + std::to_string(n) +
                  " entries (one per joint), got " + std::to_string(v.size()));
  if (!v.allFinite()) throwBadInput("linearise: " + name + " contains NaN or infinite entries");
}

void requireMotors(const Robot& robot, const char* who) {
  for (int i = 0; i < robot.dof(); ++i)
    if (!robot.actuators[size_t(i)].voltageDriven())
      throwBadInput(std::string(who) + ": a voltage input needs a motor circuit (actuator.motor with Kt and R) on every joint; joint " +
                    std::to_string(i + 1) + " has none");
}

/// Torque-input model at (q₀, q̇₀, τ₀): A (2n×2n), B (2n×n), q̈₀.
struct TorqueModel {
  Mat A, B;
  Vec qdd0;
};

TorqueModel torqueModel(const Robot& robot, const VecX& q0, const VecX& qd0, const VecX& tau0,
                        const DynamicsOptions& options) {
  const int n = robot.dof();
  // ∂q̈/∂(q, q̇): 2n directions, 12 per Jet pass (one pass up to 6 DOF).
  using J = Jet12;
  constexpr int kDirs = 12;
  Mat dqdd(n, 2 * n);
  Vec qdd0(n);
  for (int c0 = 0; c0 < 2 * n; c0 += kDirs) {
    VecXT<J> q(n), qd(n), tau(n);
    for (int i = 0; i < n; ++i) {
      q[i] = J(q0[i]);
      qd[i] = J(qd0[i]);
      tau[i] = J(tau0[i]);
    }
    for (int l = 0; l < kDirs && c0 + l < 2 * n; ++l) {
      const int j = c0 + l;
      if (j < n) q[j].v[l] = 1.0;
      else qd[j - n].v[l] = 1.0;
    }
    const VecXT<J> qdd = forwardDynamics<J>(robot, q, qd, tau, options);
    for (int i = 0; i < n; ++i) {
      qdd0[i] = qdd[i].a;
      for (int l = 0; l < kDirs && c0 + l < 2 * n; ++l) dqdd(i, c0 + l) = qdd[i].v[l];
    }
  }
  // ∂q̈/∂τ = H(q₀)⁻¹ exactly (q̈ is affine in τ), with the same armature option.
  const MatX H = crba<double>(robot, q0, options);
  Eigen::LLT<Mat> llt(H);
  if (llt.info() != Eigen::Success)
    throwNumerical("linearise: the inertia matrix H(q0) is not positive definite");
  const Mat Hinv = llt.solve(Mat::Identity(n, n));

  TorqueModel m;
  m.A = Mat::Zero(2 * n, 2 * n);
  m.B = Mat::Zero(2 * n, n);
  m.A.topRightCorner(n, n).setIdentity();
  m.A.bottomRows(n) = dqdd;
  m.B.bottomRows(n) = 0.5 * (Hinv + Hinv.transpose());
  m.qdd0 = qdd0;
  return m;
}

}  // namespace

VecX motorVoltage(const Robot& robot, const VecX& qd, const VecX& tau) {
  const int n = robot.dof();
  requireMotors(robot, "motorVoltage");
  requireVector(qd, n, "qd");
  requireVector(tau, n, "tau");
  VecX u(n);
  for (int i = 0; i < n; ++i) {
    const Actuator& a = robot.actuators[size_t(i)];
    u[i] = a.R * tau[i] / (a.G * a.Kt) + a.Ke * a.G * qd[i];  // (5.16)–(5.18) with di/dt = 0
  }
  return u;
}

RobotLinearisation linearise(const Robot& robot, const VecX& q0, const VecX& qd0,
                             const VecX& u0, const DynamicsOptions& options,
                             LinearisationInput input) {
  const int n = robot.dof();
  if (n == 0) throwBadInput("linearise: the robot has no joints");
  requireVector(q0, n, "q0");
  requireVector(qd0, n, "qd0");
  requireVector(u0, n, input == LinearisationInput::Voltage ? "u0 (voltages)" : "tau0");
  const bool voltage = input == LinearisationInput::Voltage;
  if (voltage) requireMotors(robot, "linearise");

  // The drive torque as an affine function of the state and the input: δτ = Tx δx + Tu δu.
  RobotLinearisation out;
  out.input = input;
  VecX tau0 = u0;
  std::vector<double> current0;
  if (voltage)
    for (int i = 0; i < n; ++i) {
      const Actuator& a = robot.actuators[size_t(i)];
      const double i0 = (u0[i] - a.Ke * a.G * qd0[i]) / a.R;  // the circuit at rest (L di/dt = 0)
      tau0[i] = a.G * a.Kt * i0;
      if (a.L > 0) {
        out.currentJoints.push_back(i);
        current0.push_back(i0);
      }
    }
  const int nc = static_cast<int>(out.currentJoints.size());
  const int N = 2 * n + nc;
  Mat Tx = Mat::Zero(n, N), Tu = Mat::Zero(n, n);
  Mat A = Mat::Zero(N, N), B = Mat::Zero(N, n);
  if (voltage) {
    for (int i = 0, c = 0; i < n; ++i) {
      const Actuator& a = robot.actuators[size_t(i)];
      if (a.L > 0) {  // τ = G Kt i;  L di/dt = u − R i − Ke G q̇   (5.16), (5.17)
        const int row = 2 * n + c++;
        Tx(i, row) = a.G * a.Kt;
        A(row, n + i) = -a.Ke * a.G / a.L;
        A(row, row) = -a.R / a.L;
        B(row, i) = 1.0 / a.L;
      } else {  // τ = (G Kt / R)(u − Ke G q̇)   (5.16) with L_r ≈ 0, cf. (5.34)
        Tx(i, n + i) = -a.G * a.G * a.Kt * a.Ke / a.R;
        Tu(i, i) = a.G * a.Kt / a.R;
      }
    }
  }
  const TorqueModel tm = torqueModel(robot, q0, qd0, tau0, options);
  A.topLeftCorner(2 * n, 2 * n) = tm.A;
  if (voltage) {
    A.topRows(2 * n) += tm.B * Tx;
    B.topRows(2 * n) = tm.B * Tu;
  } else {
    B = tm.B;
  }
  Mat C = Mat::Zero(n, N);
  C.leftCols(n).setIdentity();

  out.sys = makeStateSpace(A, B, C);
  out.x0.resize(N);
  out.x0.head(n) = q0;
  out.x0.segment(n, n) = qd0;
  for (int c = 0; c < nc; ++c) out.x0[2 * n + c] = current0[size_t(c)];
  out.u0 = u0;
  out.f0 = Vec::Zero(N);
  out.f0.head(n) = qd0;
  out.f0.segment(n, n) = tm.qdd0;
  if (options.friction)
    for (int i = 0; i < n; ++i) {
      const Actuator& a = robot.actuators[size_t(i)];
      // A regularised joint (Tc_velocity > 0) has no jump: the Jacobian holds its slope at rest,
      // exact for symmetric friction; asymmetric friction keeps a slope kink there (the Jacobian
      // holds the mean of the one-sided slopes, see dynamics/friction.hpp), so it stays listed.
      const bool jump = a.Tc_pos != 0.0 || a.Tc_neg != 0.0;
      const bool smooth = a.Tc_velocity > 0.0 && a.Tc_pos == -a.Tc_neg;
      if (qd0[i] == 0.0 && jump && !smooth) out.coulombKinks.push_back(i);
    }
  return out;
}

RobotLinearisation lineariseAtRest(const Robot& robot, const VecX& q0,
                                   const DynamicsOptions& options, LinearisationInput input) {
  const int n = robot.dof();
  requireVector(q0, n, "q0");
  const VecX zero = VecX::Zero(n);
  // τ₀ = rnea(q₀, 0, 0): gravity only (friction is zero at rest, Coulomb's jump excluded).
  const VecX tau0 = rnea(robot, q0, zero, zero, options);
  const VecX u0 = input == LinearisationInput::Voltage ? motorVoltage(robot, zero, tau0) : tau0;
  return linearise(robot, q0, zero, u0, options, input);
}

std::vector<RobotLinearisation> lineariseAlongTrajectory(const Robot& robot,
                                                         const std::vector<VecX>& q,
                                                         const std::vector<VecX>& qd,
                                                         const std::vector<VecX>& tau,
                                                         const DynamicsOptions& options,
                                                         LinearisationInput input) {
  if (q.size() != qd.size() || q.size() != tau.size())
    throwBadInput("lineariseAlongTrajectory: q, qd and tau must have the same number of samples (" +
                  std::to_string(q.size()) + ", " + std::to_string(qd.size()) + ", " +
                  std::to_string(tau.size()) + ")");
  std::vector<RobotLinearisation> out;
  out.reserve(q.size());
  for (size_t k = 0; k < q.size(); ++k) {
    try {
      const VecX u = input == LinearisationInput::Voltage ? motorVoltage(robot, qd[k], tau[k]) : tau[k];
      out.push_back(linearise(robot, q[k], qd[k], u, options, input));
    } catch (const Error& e) {
      const std::string msg = "sample " + std::to_string(k) + ": " + e.message();
      if (e.kind() == ErrorKind::BadInput) throwBadInput(msg);
      throwNumerical(msg);
    }
  }
  return out;
}

DiscreteLinearisation discretise(const std::vector<RobotLinearisation>& lin, double Ts) {
  if (!(Ts > 0.0) || !std::isfinite(Ts))
    throwBadInput("discretise: the sample time must be positive and finite");
  if (lin.empty()) throwBadInput("discretise: no linearisations");
  DiscreteLinearisation out;
  out.Ts = Ts;
  out.C = lin.front().sys.C;
  for (const auto& l : lin) {
    const Discretization d = c2d(l.sys.A, l.sys.B, Ts);  // (F.24), design1's c2d
    out.Phi.push_back(d.Phi);
    out.Gamma.push_back(d.Gamma);
  }
  return out;
}

}  // namespace trajkit::control


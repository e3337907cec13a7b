// Linearised robot dynamics: exact Jacobians of q̈(q, q̇, τ) by ceres::Jet through the templated
// forwardDynamics of libs/dynamics (jet.hpp provides the Jet12 instantiation).
// TEMPORARY guard (design2): libs/control/CMakeLists.txt must link trajkit::dynamics
// (`trajkit_add_module(control DEPS trajkit::dynamics)`). Until it does, this file compiles to
// nothing so that the rest of the control module still builds; callers of linearise() then
// fail to link. Remove the guard with that CMake change.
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

}  // namespace

RobotLinearisation linearise(const Robot& robot, const VecX& q0, const VecX& qd0,
                             const VecX& tau0, const DynamicsOptions& options) {
  const int n = robot.dof();
  if (n == 0) throwBadInput("linearise: the robot has no joints");
  requireVector(q0, n, "q0");
  requireVector(qd0, n, "qd0");
  requireVector(tau0, n, "tau0");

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

  Mat A = Mat::Zero(2 * n, 2 * n), B = Mat::Zero(2 * n, n), C = Mat::Zero(n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomRows(n) = dqdd;
  B.bottomRows(n) = 0.5 * (Hinv + Hinv.transpose());
  C.leftCols(n).setIdentity();

  RobotLinearisation out;
  out.sys = makeStateSpace(A, B, C);
  out.x0.resize(2 * n);
  out.x0 << q0, qd0;
  out.u0 = tau0;
  out.f0.resize(2 * n);
  out.f0 << qd0, qdd0;
  if (options.friction)
    for (int i = 0; i < n; ++i) {
      const Actuator& a = robot.actuators[size_t(i)];
      if (qd0[i] == 0.0 && (a.Tc_pos != 0.0 || a.Tc_neg != 0.0)) out.coulombKinks.push_back(i);
    }
  return out;
}

RobotLinearisation lineariseAtRest(const Robot& robot, const VecX& q0,
                                   const DynamicsOptions& options) {
  const int n = robot.dof();
  requireVector(q0, n, "q0");
  const VecX zero = VecX::Zero(n);
  // τ₀ = rnea(q₀, 0, 0): gravity only (friction is zero at rest, Coulomb's jump excluded).
  const VecX tau0 = rnea(robot, q0, zero, zero, options);
  return linearise(robot, q0, zero, tau0, options);
}

std::vector<RobotLinearisation> lineariseAlongTrajectory(const Robot& robot,
                                                         const std::vector<VecX>& q,
                                                         const std::vector<VecX>& qd,
                                                         const std::vector<VecX>& tau,
                                                         const DynamicsOptions& options) {
  if (q.size() != qd.size() || q.size() != tau.size())
    throwBadInput("lineariseAlongTrajectory: q, qd and tau must have the same number of samples (" +
                  std::to_string(q.size()) + ", " + std::to_string(qd.size()) + ", " +
                  std::to_string(tau.size()) + ")");
  std::vector<RobotLinearisation> out;
  out.reserve(q.size());
  for (size_t k = 0; k < q.size(); ++k) {
    try {
      out.push_back(linearise(robot, q[k], qd[k], tau[k], options));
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


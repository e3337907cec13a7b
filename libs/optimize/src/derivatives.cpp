// ∂ID/∂(q, q̇, q̈) (spec/70 §O2.9): by default the analytic derivatives of libs/dynamics
// (rneaDerivatives: tangent Newton–Euler recursion plus the CRBA, allocation-free); on request
// from ceres::Jet passes on the Jet sizes instantiated by libs/dynamics (jet.hpp), each pass
// seeding up to K of the 3n directions with unit dual parts (tests compare the two).
#include "trajkit/optimize/derivatives.hpp"

#include <variant>

#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/forward_dynamics.hpp"
#include "trajkit/dynamics/jet.hpp"
#include "trajkit/dynamics/rnea_derivatives.hpp"

namespace trajkit::optimize {

namespace {

// One pass set of f(x, y, u) seeded in the 3n directions (x, y, u): the inverse dynamics
// (x, y, u) = (q, q̇, q̈) → τ, or with `forward` the forward dynamics (q, q̇, τ) → q̈.
template <int K>
struct JetPass {
  using J = JetN<K>;
  DynamicsWorkspaceT<J> ws;
  VecXT<J> q, qd, qdd, tau;
  bool forward = false;

  void run(const Robot& robot, const DynamicsOptions& options, const double* q0, const double* qd0,
           const double* qdd0, double* tau_out, double* dtau) {
    const int n = robot.dof();
    const int dirs = 3 * n;
    q.resize(n), qd.resize(n), qdd.resize(n);
    for (int first = 0; first < dirs; first += K) {
      for (int j = 0; j < n; ++j) {
        q[j] = J(q0[j]), qd[j] = J(qd0[j]), qdd[j] = J(qdd0[j]);
      }
      const int last = std::min(dirs, first + K);
      for (int d = first; d < last; ++d) {
        const int var = d / n, j = d % n;
        J& x = var == 0 ? q[j] : var == 1 ? qd[j] : qdd[j];
        x.v[d - first] = 1.0;
      }
      if (forward) forwardDynamics(robot, q, qd, qdd, ws, tau, options);  // qdd holds τ here
      else rnea(robot, q, qd, qdd, ws, tau, options);
      for (int i = 0; i < n; ++i) {
        for (int d = first; d < last; ++d) dtau[i * dirs + d] = tau[i].v[d - first];
        if (first == 0) tau_out[i] = tau[i].a;
      }
    }
  }
};

// The same from rneaDerivatives. FD form (§O2.4): with q̈ = FD(q, q̇, τ), ID(q, q̇, q̈) = τ gives
// ∂q̈/∂(q, q̇, τ) = H⁻¹ [−∂ID/∂q, −∂ID/∂q̇, I] at (q, q̇, q̈), H = ∂ID/∂q̈ (implicit function theorem).
struct AnalyticPass {
  RneaDerivativesWorkspace ws;
  DynamicsWorkspace fd;
  MatX dq, dqd, dqdd;
  VecX q, qd, u, out;

  void run(const Robot& robot, const DynamicsOptions& options, bool forward, const double* q0, const double* qd0,
           const double* u0, double* out_values, double* d) {
    const int n = robot.dof();
    const int dirs = 3 * n;
    if (ws.dof != n) ws.resize(n);
    q = Eigen::Map<const VecX>(q0, n);
    qd = Eigen::Map<const VecX>(qd0, n);
    u = Eigen::Map<const VecX>(u0, n);
    if (!forward) {
      rneaDerivatives(robot, q, qd, u, ws, dq, dqd, dqdd, options);
      for (int i = 0; i < n; ++i) {
        double* row = d + i * dirs;
        for (int j = 0; j < n; ++j) row[j] = dq(i, j), row[n + j] = dqd(i, j), row[2 * n + j] = dqdd(i, j);
        out_values[i] = ws.tau[i];
      }
      return;
    }
    forwardDynamics(robot, q, qd, u, fd, out, options);  // out = q̈; fd.llt holds the factor of H
    rneaDerivatives(robot, q, qd, out, ws, dq, dqd, dqdd, options);
    const Eigen::LLT<MatX>& llt = fd.llt;
    llt.solveInPlace(dq);
    llt.solveInPlace(dqd);
    dqdd.setIdentity();
    llt.solveInPlace(dqdd);
    for (int i = 0; i < n; ++i) {
      double* row = d + i * dirs;
      for (int j = 0; j < n; ++j) row[j] = -dq(i, j), row[n + j] = -dqd(i, j), row[2 * n + j] = dqdd(i, j);
      out_values[i] = out[i];
    }
  }
};

}  // namespace

struct InverseDynamicsJacobian::Impl {
  const Robot& robot;
  DynamicsOptions options;
  int size;
  std::variant<AnalyticPass, JetPass<6>, JetPass<12>, JetPass<18>, JetPass<21>> pass;
  DynamicsWorkspace ws;
  VecX q, qd, qdd, tau;

  bool forward = false;
  Impl(const Robot& r, const DynamicsOptions& o, int s, bool fwd) : robot(r), options(o), size(s), forward(fwd) {
    switch (s) {
      case 0: break;  // AnalyticPass
      case 6: pass.emplace<JetPass<6>>(); break;
      case 12: pass.emplace<JetPass<12>>(); break;
      case 18: pass.emplace<JetPass<18>>(); break;
      case 21: pass.emplace<JetPass<21>>(); break;
      default: throwBadInput("InverseDynamicsJacobian: jet size must be 6, 12, 18 or 21");
    }
    std::visit([&](auto& p) {
      if constexpr (!std::is_same_v<std::decay_t<decltype(p)>, AnalyticPass>) p.forward = fwd;
    }, pass);
  }
};

InverseDynamicsJacobian::InverseDynamicsJacobian(const Robot& robot, const DynamicsOptions& options, int jet_size,
                                                 bool forward) {
  impl_ = std::make_unique<Impl>(robot, options, jet_size, forward);
}

InverseDynamicsJacobian::~InverseDynamicsJacobian() = default;

void InverseDynamicsJacobian::evaluate(const double* q, const double* qd, const double* qdd, double* tau,
                                       double* dtau) {
  Impl& m = *impl_;
  std::visit([&](auto& p) {
    if constexpr (std::is_same_v<std::decay_t<decltype(p)>, AnalyticPass>) p.run(m.robot, m.options, m.forward, q, qd, qdd, tau, dtau);
    else p.run(m.robot, m.options, q, qd, qdd, tau, dtau);
  }, m.pass);
}

void InverseDynamicsJacobian::value(const double* q, const double* qd, const double* qdd, double* tau) {
  Impl& m = *impl_;
  const int n = m.robot.dof();
  m.q = Eigen::Map<const VecX>(q, n);
  m.qd = Eigen::Map<const VecX>(qd, n);
  m.qdd = Eigen::Map<const VecX>(qdd, n);
  if (m.forward) forwardDynamics(m.robot, m.q, m.qd, m.qdd, m.ws, m.tau, m.options);
  else rnea(m.robot, m.q, m.qd, m.qdd, m.ws, m.tau, m.options);
  for (int i = 0; i < n; ++i) tau[i] = m.tau[i];
}

int InverseDynamicsJacobian::jetSize() const { return impl_->size; }
int InverseDynamicsJacobian::passes() const {
  if (impl_->size == 0) return 1;
  const int dirs = 3 * impl_->robot.dof();
  return (dirs + impl_->size - 1) / impl_->size;
}

}  // namespace trajkit::optimize

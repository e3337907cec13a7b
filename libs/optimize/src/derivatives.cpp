// ∂ID/∂(q, q̇, q̈) from ceres::Jet passes (spec/70 §O2.9), on the Jet sizes instantiated by
// libs/dynamics (jet.hpp). Each pass seeds up to K of the 3n directions with unit dual parts.
#include "trajkit/optimize/derivatives.hpp"

#include <variant>

#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/jet.hpp"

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

}  // namespace

struct InverseDynamicsJacobian::Impl {
  const Robot& robot;
  DynamicsOptions options;
  int size;
  std::variant<JetPass<6>, JetPass<12>, JetPass<18>, JetPass<21>> pass;
  DynamicsWorkspace ws;
  VecX q, qd, qdd, tau;

  bool forward = false;
  Impl(const Robot& r, const DynamicsOptions& o, int s, bool fwd) : robot(r), options(o), size(s), forward(fwd) {
    switch (s) {
      case 6: pass.emplace<JetPass<6>>(); break;
      case 12: pass.emplace<JetPass<12>>(); break;
      case 18: pass.emplace<JetPass<18>>(); break;
      case 21: pass.emplace<JetPass<21>>(); break;
      default: throwBadInput("InverseDynamicsJacobian: jet size must be 6, 12, 18 or 21");
    }
    std::visit([&](auto& p) { p.forward = fwd; }, pass);
  }
};

InverseDynamicsJacobian::InverseDynamicsJacobian(const Robot& robot, const DynamicsOptions& options, int jet_size,
                                                 bool forward) {
  const int dirs = 3 * robot.dof();
  if (jet_size == 0) jet_size = dirs <= 6 ? 6 : dirs <= 12 ? 12 : dirs <= 18 ? 18 : 21;
  impl_ = std::make_unique<Impl>(robot, options, jet_size, forward);
}

InverseDynamicsJacobian::~InverseDynamicsJacobian() = default;

void InverseDynamicsJacobian::evaluate(const double* q, const double* qd, const double* qdd, double* tau,
                                       double* dtau) {
  std::visit([&](auto& p) { p.run(impl_->robot, impl_->options, q, qd, qdd, tau, dtau); }, impl_->pass);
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
  const int dirs = 3 * impl_->robot.dof();
  return (dirs + impl_->size - 1) / impl_->size;
}

}  // namespace trajkit::optimize

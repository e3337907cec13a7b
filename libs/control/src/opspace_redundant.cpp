#include "trajkit/control/opspace_redundant.hpp"

#include <cmath>

#include "trajkit/core/error.hpp"

namespace trajkit {

OpspaceRedundant::OpspaceRedundant(const Robot& model, TaskSpace task, Reference reference, OpspaceMotionGains gains,
                                   double kv_stab, OpspaceSingularRegion singular, DynamicsOptions terms)
    : law_(model, std::move(task), std::move(reference), std::move(gains), singular, terms, "OpspaceRedundant"),
      kv_stab_(kv_stab) {
  const int m = law_.task().dim(), n = model.dof();
  if (m >= n)
    throwBadInput("OpspaceRedundant: a redundant robot has fewer task rows than joints (" + std::to_string(n) + "), got " +
                  std::to_string(m) + " (as many: opspace_free)");
  if (!(kv_stab > 0) || !std::isfinite(kv_stab)) throwBadInput("OpspaceRedundant: kv_stab must be > 0 (6.120)");
  zero_ = VecX::Zero(m);
}

void OpspaceRedundant::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  law_.evaluate(t, q, qd);
  law_.torque(qd, law_.motionCommand(), zero_, kv_stab_, tau);  // (6.123)
}

void OpspaceRedundant::signals(VecX& out) const {
  out.resize(3);
  law_.writeSignals(out);
}

}  // namespace trajkit

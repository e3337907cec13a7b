#include "trajkit/control/opspace_free.hpp"

#include "trajkit/core/error.hpp"

namespace trajkit {

OpspaceFree::OpspaceFree(const Robot& model, TaskSpace task, Reference reference, OpspaceMotionGains gains,
                         OpspaceSingularRegion singular, DynamicsOptions terms)
    : law_(model, std::move(task), std::move(reference), std::move(gains), singular, terms, "OpspaceFree") {
  const int m = law_.task().dim(), n = model.dof();
  if (m != n)
    throwBadInput("OpspaceFree: the non-redundant method needs as many task rows as joints (" + std::to_string(n) + "), got " +
                  std::to_string(m) + " (fewer: opspace_redundant)");
  zero_ = VecX::Zero(m);
}

void OpspaceFree::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  law_.evaluate(t, q, qd);
  law_.torque(qd, law_.motionCommand(), zero_, 0.0, tau);  // (6.86), (6.83)
}

void OpspaceFree::signals(VecX& out) const {
  out.resize(3);
  law_.writeSignals(out);
}

}  // namespace trajkit

#include "trajkit/core/error.hpp"
#include "trajkit/sim/controller.hpp"

namespace trajkit {

FunctionController::FunctionController(Law law, Reset on_reset)
    : law_(std::move(law)), on_reset_(std::move(on_reset)) {
  if (!law_) throwBadInput("FunctionController: the control law is empty");
}

void FunctionController::reset() {
  if (on_reset_) on_reset_();
}

void FunctionController::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  const Eigen::Index n = tau.size();
  VecX out = law_(t, q, qd);
  if (out.size() != n)
    throwBadInput("FunctionController: the control law returned " + std::to_string(out.size()) +
                  " torques for a robot with " + std::to_string(n) + " joints");
  tau = std::move(out);
}

}  // namespace trajkit

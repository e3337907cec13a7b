#include "trajkit/sim/pd_gravity.hpp"

#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/rnea.hpp"

namespace trajkit {

PdGravityController::PdGravityController(const Robot& robot, VecX q_setpoint, MatX Kp, MatX Kd,
                                         bool gravity_compensation)
    : robot_(robot), q_d_(std::move(q_setpoint)), Kp_(std::move(Kp)), Kd_(std::move(Kd)),
      gravity_compensation_(gravity_compensation), ws_(robot), g_(VecX::Zero(robot.dof())), e_(VecX::Zero(robot.dof())) {
  const int n = robot.dof();
  if (q_d_.size() != n)
    throwBadInput("PdGravityController: set point has " + std::to_string(q_d_.size()) +
                  " entries for a robot with " + std::to_string(n) + " joints");
  if (Kp_.rows() != n || Kp_.cols() != n || Kd_.rows() != n || Kd_.cols() != n)
    throwBadInput("PdGravityController: Kp and Kd must be " + std::to_string(n) + "x" + std::to_string(n));
  if (!q_d_.allFinite() || !Kp_.allFinite() || !Kd_.allFinite())
    throwBadInput("PdGravityController: set point and gains must be finite");
}

void PdGravityController::compute(double /*t*/, const VecX& q, const VecX& qd, VecX& tau) {
  e_ = q_d_ - q;  // error = reference − actual (spec/40 §0.1)
  tau.noalias() = Kp_ * e_;
  tau.noalias() -= Kd_ * qd;
  if (gravity_compensation_) {
    computeGravity<double>(robot_, q, ws_, g_);  // g(q) = ∂P/∂q (3.50)
    tau += g_;
  }
}

}  // namespace trajkit

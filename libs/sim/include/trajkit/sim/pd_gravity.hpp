#pragma once
// PD control with gravity compensation (set-point regulation):
//   τ = Kp (q_d − q) − Kd q̇ + g(q)
// With Kp, Kd symmetric positive definite the set point q_d is globally asymptotically stable
// for the rigid robot (Lyapunov V = ½ q̇ᵀHq̇ + ½ eᵀKp e, LaSalle; spec/40 §2.1.6 and App. C).
// The error sign convention is spec/40 §0.1: error = reference − actual.
#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/model/robot.hpp"
#include "trajkit/sim/controller.hpp"

namespace trajkit {

class PdGravityController final : public Controller {
 public:
  /// Kp, Kd: n×n gain matrices (pass `kp.asDiagonal()` for decentralised gains), finite.
  /// gravity_compensation = false gives plain PD (steady-state error under gravity).
  PdGravityController(const Robot& robot, VecX q_setpoint, MatX Kp, MatX Kd,
                      bool gravity_compensation = true);

  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;

  const VecX& setpoint() const { return q_d_; }

 private:
  Robot robot_;  // a copy: the controller must not dangle when the caller's model goes away
  VecX q_d_;
  MatX Kp_, Kd_;
  bool gravity_compensation_;
  DynamicsWorkspace ws_;  // scratch for g(q)
  VecX g_, e_;  // g(q) and q_d − q, kept to stay allocation-free (RT-1)
};

}  // namespace trajkit

#pragma once
// The composite actuator + robot model of spec/40 §1.4: m DC-motor joints (5.1) in state-space
// form (5.31) (with the rotor inductance L_r: x^i = (q_i, q̇_i, i_ri)) or (5.35) (L_r = 0:
// x^i = (q_i, q̇_i)), with Θ* replaced by the rotor inertia Θ and F* by the full load F_i, coupled
// through the rigid robot H(q)q̈ + h(q, q̇) = F (5.2), eliminated by (5.12)–(5.14) with the
// corrected acceleration selector τ2 ([E] (5.12)–(5.14)):
//   F = (I − Hτ2D)⁻¹{Hτ2(Ax + BN) + h},   ẋ = Ax + BN + DF                          (5.13), (5.11)
// The simulator uses the equivalent direct augmented form of §1.4 [S] (directAugmentedDerivative).
#include <vector>

#include "trajkit/control/decentralized_servo.hpp"
#include "trajkit/core/types.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// One drive with its rotor inductance L_r (0: the reduced model (5.35)).
struct CompositeDrive {
  DcMotorParams motor;
  double L = 0;  ///< L_r, H
};

/// The block-diagonal matrices (5.4)–(5.10): x = (x^1; …; x^m), ẋ = Ax + BN(u) + DF (5.11),
/// q = τ1 x, q̇ = τ2 x (5.3).
struct CompositeActuatorModel {
  MatX A, B, D, tau1, tau2;
  std::vector<int> offset;  ///< index of q_i in x
};

/// (A^i, b^i, d^i) of (5.31) (L_r > 0) or (5.35) (L_r = 0) per drive, with Θ (rotor only) and
/// f = f_m + f_gear/ν² (5.25). Throws BadInput on Θ, ν, R_r ≤ 0 or L_r < 0.
CompositeActuatorModel compositeActuatorModel(const std::vector<CompositeDrive>& drives);

/// ẋ of (5.14) for the voltages N (after the saturation): H, h of `robot` without rotor terms
/// and friction (the drives carry them).
VecX compositeActuatorDerivative(const Robot& robot, const CompositeActuatorModel& model, const VecX& x, const VecX& N);

/// ẋ of the direct augmented form of §1.4 [S]:
///   (H + diag(ν²Θ)) q̈ + h + diag(ν² f_m + f_gear) q̇ = diag(ν c2) i_r,
///   L_r di_r/dt = N − c1 ν q̇ − R_r i_r   (i_r = (N − c1νq̇)/R_r if L_r = 0),
/// in the state ordering of compositeActuatorModel.
VecX directAugmentedDerivative(const Robot& robot, const std::vector<CompositeDrive>& drives, const VecX& x, const VecX& N);

}  // namespace trajkit

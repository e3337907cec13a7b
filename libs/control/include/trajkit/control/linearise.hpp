#pragma once
// Linearisation of the robot dynamics (with actuators: armature, friction, as selected by
// DynamicsOptions) about an operating point, for LQ/Kalman design.
//
//   ẋ = f(x, τ) = [q̇; q̈(q, q̇, τ)],  x = [q; q̇],  q̈ = H(q)⁻¹(τ − h(q,q̇) − g(q) − τ_f(q̇))
//   δẋ = A δx + B δτ,  δy = C δx  with  δx = x − x₀, δτ = τ − τ₀, y = q:
//   A = [[0, I], [∂q̈/∂q, ∂q̈/∂q̇]],  B = [[0], [H(q₀)⁻¹]],  C = [I 0],  D = 0.
// ∂q̈/∂q and ∂q̈/∂q̇ are exact: forward-mode derivatives (ceres::Jet) through the same
// templated forwardDynamics that computes q̈. Away from an equilibrium f(x₀, τ₀) ≠ 0 and the
// model is the affine δẋ = f₀ + A δx + B δτ; f₀ is returned.
//
// When the actuators carry a DC-motor circuit (Actuator::voltageDriven) the input may be the
// motor voltages instead (spec/20 §8.4, the coupled model after (5.35)): per joint
//   L = 0:  τ = (G·Kt/R)(u − Ke·G·q̇)                                   (5.16)–(5.18), L_r ≈ 0
//   L > 0:  τ = G·Kt·i,  L di/dt = u − R i − Ke·G·q̇   (i joins the state after [q; q̇])
// which for one joint reproduces (5.34) and the transfer function (5.32).
#include <vector>

#include "trajkit/control/state_space.hpp"
#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit::control {

/// What the linear model's input u is.
enum class LinearisationInput {
  Torque,   ///< the joint-side drive torques τ
  Voltage,  ///< the motor voltages; every actuator needs a motor circuit (Actuator::voltageDriven)
};

struct RobotLinearisation {
  StateSpace sys;  ///< continuous (Ts = 0): A N×N, B N×n, C n×N = [I 0], D = 0; N = 2n + #currents
  Vec x0;          ///< [q₀; q̇₀; i₀ of currentJoints]
  Vec u0;          ///< τ₀, or the voltages u₀
  LinearisationInput input = LinearisationInput::Torque;
  /// Joints whose armature current is a state (Voltage input with L > 0), in state order.
  std::vector<int> currentJoints;
  Vec f0;          ///< f(x₀, τ₀) = [q̇₀; q̈₀]; zero at an equilibrium
  /// Joints with q̇₀ᵢ = 0 and Coulomb friction switched on: f jumps there (sign q̇), so the
  /// Jacobian holds only one-sided (viscous) information for them.
  std::vector<int> coulombKinks;
};

/// Linearises about (q₀, q̇₀, u₀), u₀ = τ₀ or the voltages (then each current i₀ is the
/// circuit's own equilibrium (u₀ − Ke·G·q̇₀)/R). Throws BadInput on wrong sizes, non-finite
/// values or a Voltage input without motor circuits, Numerical when H(q₀) is not positive definite.
RobotLinearisation linearise(const Robot& robot, const VecX& q0, const VecX& qd0,
                             const VecX& u0, const DynamicsOptions& options = {},
                             LinearisationInput input = LinearisationInput::Torque);

/// Equilibrium at rest: q̇₀ = 0 and τ₀ = g(q₀) (the torque that holds the robot still), or the
/// voltages u₀ = R·τ₀/(G·Kt) that produce it.
RobotLinearisation lineariseAtRest(const Robot& robot, const VecX& q0,
                                   const DynamicsOptions& options = {},
                                   LinearisationInput input = LinearisationInput::Torque);

/// Linearisation at every sample of a trajectory (q_k, q̇_k, τ_k), e.g. τ_k = rnea(q_k, q̇_k, q̈_k).
/// With a Voltage input u_k = motorVoltage(robot, q̇_k, τ_k) (the L di/dt term is neglected).
std::vector<RobotLinearisation> lineariseAlongTrajectory(const Robot& robot,
                                                         const std::vector<VecX>& q,
                                                         const std::vector<VecX>& qd,
                                                         const std::vector<VecX>& tau,
                                                         const DynamicsOptions& options = {},
                                                         LinearisationInput input = LinearisationInput::Torque);

/// The voltages that drive the torques τ at joint rates q̇ with steady currents:
/// u = R·τ/(G·Kt) + Ke·G·q̇ per joint (5.16)–(5.18). BadInput without motor circuits.
VecX motorVoltage(const Robot& robot, const VecX& qd, const VecX& tau);

/// Zero-order-hold discretisation of each frozen linearisation with design1's c2d (F.24):
/// δx_{k+1} ≈ Φ_k δx_k + Γ_k δτ_k (the time variation within a sample and f₀ are neglected).
/// The result feeds dlqrFinite directly.
struct DiscreteLinearisation {
  std::vector<Mat> Phi, Gamma;
  Mat C;
  double Ts = 0.0;
};
DiscreteLinearisation discretise(const std::vector<RobotLinearisation>& lin, double Ts);

}  // namespace trajkit::control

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
#include <vector>

#include "trajkit/control/state_space.hpp"
#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit::control {

struct RobotLinearisation {
  StateSpace sys;  ///< continuous (Ts = 0): A 2n×2n, B 2n×n, C n×2n = [I 0], D = 0
  Vec x0;          ///< [q₀; q̇₀]
  Vec u0;          ///< τ₀
  Vec f0;          ///< f(x₀, τ₀) = [q̇₀; q̈₀]; zero at an equilibrium
  /// Joints with q̇₀ᵢ = 0 and Coulomb friction switched on: f jumps there (sign q̇), so the
  /// Jacobian holds only one-sided (viscous) information for them.
  std::vector<int> coulombKinks;
};

/// Linearises about (q₀, q̇₀, τ₀). Throws BadInput on wrong sizes or non-finite values,
/// Numerical when H(q₀) is not positive definite.
RobotLinearisation linearise(const Robot& robot, const VecX& q0, const VecX& qd0,
                             const VecX& tau0, const DynamicsOptions& options = {});

/// Equilibrium at rest: q̇₀ = 0 and τ₀ = g(q₀) (the torque that holds the robot still).
RobotLinearisation lineariseAtRest(const Robot& robot, const VecX& q0,
                                   const DynamicsOptions& options = {});

/// Linearisation at every sample of a trajectory (q_k, q̇_k, τ_k), e.g. τ_k = rnea(q_k, q̇_k, q̈_k).
std::vector<RobotLinearisation> lineariseAlongTrajectory(const Robot& robot,
                                                         const std::vector<VecX>& q,
                                                         const std::vector<VecX>& qd,
                                                         const std::vector<VecX>& tau,
                                                         const DynamicsOptions& options = {});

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

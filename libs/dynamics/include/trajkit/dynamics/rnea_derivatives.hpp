#pragma once
// Analytic first derivatives of the inverse dynamics τ = ID(q, q̇, q̈) of rnea.hpp, with every
// term rnea includes (gravity, the three armature models, viscous and Coulomb friction):
//   ∂τ/∂q, ∂τ/∂q̇ by the tangent (forward-mode) recursion of the Newton–Euler passes, all 2n
//   directions at once, in double; ∂τ/∂q̈ = H(q) (+ H^R) by the CRBA (τ is affine in q̈).
// The role of Pinocchio's computeRNEADerivatives (Carpentier & Mansard, RSS 2018), in the
// frames of this module (everything of link i in K_i, moments about O_i). Equal to the
// ceres::Jet derivatives of rnea to rounding, about an order of magnitude faster.
#include <vector>

#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// Scratch memory of rneaDerivatives (Pinocchio's Data): size it once for a robot and reuse
/// it; rneaDerivatives re-sizes it itself (allocating) only when the dof changes.
struct RneaDerivativesWorkspace {
  /// 3 × 2n derivatives of one 3-vector: columns ∂/∂q_1..∂/∂q_n, then ∂/∂q̇_1..∂/∂q̇_n.
  /// Row-major, so that the column-wise vector operations run along contiguous rows.
  using Tangent = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;

  RneaDerivativesWorkspace() = default;
  explicit RneaDerivativesWorkspace(const Robot& robot) { resize(robot.dof()); }
  void resize(int n);

  int dof = -1;
  DynamicsWorkspace dynamics;        ///< the value pass (R, p*, ω, ε, a per link) and the CRBA
  std::vector<Tangent> dw, de, da;   ///< per link: ∂ω_i, ∂ε_i, ∂a_i (K_i)
  Tangent df, dn;                    ///< backward pass: ∂f, ∂n of the current link (K_i)
  Tangent t1, t2;                    ///< temporaries
  Eigen::Matrix<double, 1, Eigen::Dynamic> row;  ///< ∂τ_i
  VecX tau;  ///< τ = rnea(q, q̇, q̈) itself, a by-product of the value pass
};

/// ∂τ/∂q, ∂τ/∂q̇ and ∂τ/∂q̈ (each n × n, sized here) of rnea(robot, q, qd, qdd, options) at
/// (q, q̇, q̈); τ itself is left in ws.tau. The Coulomb term is differentiated like rnea's expression (zero away from the
/// regularisation band; inside it the slope of the band). No allocation once `ws` is sized and
/// the outputs have the right size. Throws BadInput on wrong sizes or non-finite inputs.
void rneaDerivatives(const Robot& robot, const VecX& q, const VecX& qd, const VecX& qdd,
                     RneaDerivativesWorkspace& ws, MatX& dtau_dq, MatX& dtau_dqd, MatX& dtau_dqdd,
                     const DynamicsOptions& options = {});

}  // namespace trajkit

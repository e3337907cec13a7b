#pragma once
// Coriolis/centripetal matrix C(q, q̇) with C_ik = Σ_j D_ijk q̇_j   (J.8)
// built from the Christoffel symbols D_ijk of (3.65)/(J.7) (and D^R_ijk of (3.133) with the
// rotors), so that h_K = C q̇ and Ḣ − 2C is skew-symmetric (J.12).
#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// C(q, q̇). Only options.armature is used (rotor gyroscopic couplings).
/// Computed column by column from the symmetric bilinear velocity form c(x, y) of the
/// Newton–Euler recursion by polarisation, c(q̇, e_k) = ¼[h_K(q̇+e_k) − h_K(q̇−e_k)]:
/// 2m recursions, O(m²), exact up to round-off (h_K is exactly quadratic in q̇).
template <class S>
MatXT<S> computeCoriolisMatrix(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd,
                               const DynamicsOptions& options = {});
template <class S>
void computeCoriolisMatrix(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd,
                           DynamicsWorkspaceT<S>& ws, MatXT<S>& C, const DynamicsOptions& options = {});

}  // namespace trajkit

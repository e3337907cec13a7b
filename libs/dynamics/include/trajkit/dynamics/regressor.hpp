#pragma once
// Linear parameterisation τ = Y(q, q̇, q̈) p   (spec/20 §11, from (3.32) with Θ_0 = −g)
//
// Parameter vector p (length 14·m), link block first, then the actuator block:
//   p[10(s−1) + 0..9] = link s: [ m, m·r_x, m·r_y, m·r_z, I_xx, I_xy, I_xz, I_yy, I_yz, I_zz ]
//       r = centre of mass in K_s; I = inertia about the ORIGIN O_s of K_s in K_s axes (3.7),
//       given by its matrix entries (I_xy = I(0,1) = −∫xy dm, i.e. minus the book's
//       positive product integral K_xy of (3.2)).
//   p[10m + 4(i−1) + 0..3] = joint i: [ Jm, B, Tc_pos, Tc_neg ] (motor side, as in Actuator)
//       Jm enters through the rotor terms (G²Jm and the gyroscopic couplings), B through
//       G²B q̇, Tc_pos through |G|·[q̇ > 0], Tc_neg through |G|·[q̇ < 0] (two columns, so that
//       asymmetric Coulomb friction is identifiable; both are zero at q̇ = 0). With a
//       regularised joint (Actuator::Tc_velocity = v_s > 0) the columns are |G|·w⁺(q̇), |G|·w⁻(q̇)
//       of friction.hpp (|G|·s(q̇/v_s) on the side of q̇ inside |q̇| < v_s): v_s is a model
//       constant, not a parameter, so Y p stays linear in p.
// The shape of Y does not depend on the options; switched-off terms give zero columns
// (armature → Jm columns, friction → B and Tc columns, gravity → the gravity part of the link
// columns). Y never divides by a mass, so any p (also non-physical) is valid for Y p.
#include <Eigen/Core>

#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

inline constexpr int kLinkParameterCount = 10;
inline constexpr int kActuatorParameterCount = 4;

using LinkParameters = Eigen::Matrix<double, 10, 1>;

/// 14·dof.
inline int parameterCount(const Robot& robot) {
  return (kLinkParameterCount + kActuatorParameterCount) * robot.dof();
}

/// [m, m r, I about O (xx, xy, xz, yy, yz, zz)] of one link   (3.7)
LinkParameters linkParameters(const LinkInertia& link);

/// Inverse of linkParameters. Throws BadInput when the mass is not positive but the first
/// moment is non-zero, or when the recovered inertia about the centre of mass is not finite.
/// (Does not check physical plausibility; use validate(Robot) for that.)
LinkInertia linkInertiaFromParameters(const LinkParameters& p);

/// p of the whole robot in the order documented above.
VecX dynamicParameters(const Robot& robot);

/// A copy of `robot` with links and actuators taken from p (inverse of dynamicParameters).
Robot withDynamicParameters(const Robot& robot, const VecX& p);

/// Y(q, q̇, q̈), dof × 14·dof.
template <class S>
MatXT<S> regressor(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd, const VecXT<S>& qdd,
                   const DynamicsOptions& options = {});
template <class S>
void regressor(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd, const VecXT<S>& qdd,
               DynamicsWorkspaceT<S>& ws, MatXT<S>& Y, const DynamicsOptions& options = {});

}  // namespace trajkit

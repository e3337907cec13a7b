#pragma once
// Inverse dynamics τ = ID(q, q̇, q̈) by the O(m) recursive Newton–Euler algorithm
// (spec/20 §5.7, the τ-only variant of §3.3), with the actuator terms of §3.5 and the
// link-side friction of §8.4. Templated on the scalar (double, ceres::Jet via jet.hpp).
#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// Joint torques (forces for prismatic joints), link side:
///   τ = (H + H^R) q̈ + h_K + h^R + g(q) + τ_f(q̇)
/// H^R, h^R: rotor of joint i turning at G_i·q̇_i about joint axis i, mounted on link i−1
/// ((3.131), (3.132a); the rotor's mass and transverse inertia are assumed lumped into link
/// i−1 by §3.5 (i)); g: gravity (3.50); τ_f: viscous G²B q̇ and Coulomb |G|·Tc friction.
/// Each group is switched by `options`. Throws BadInput on wrong sizes or non-finite inputs.
template <class S>
VecXT<S> rnea(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd, const VecXT<S>& qdd,
              const DynamicsOptions& options = {});

/// Allocation-free variant: tau must not alias q, qd or qdd.
template <class S>
void rnea(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd, const VecXT<S>& qdd,
          DynamicsWorkspaceT<S>& ws, VecXT<S>& tau, const DynamicsOptions& options = {});

/// h(q, q̇) = ID(q, q̇, 0): velocity, gravity and friction terms together (per options).
template <class S>
VecXT<S> nonLinearEffects(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd,
                          const DynamicsOptions& options = {});
template <class S>
void nonLinearEffects(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd,
                      DynamicsWorkspaceT<S>& ws, VecXT<S>& h, const DynamicsOptions& options = {});

/// Gravity vector g(q) = ∂P/∂q, i.e. h_P of (3.50) / D_i of (3.66).
template <class S>
VecXT<S> computeGravity(const Robot& robot, const VecXT<S>& q);
template <class S>
void computeGravity(const Robot& robot, const VecXT<S>& q, DynamicsWorkspaceT<S>& ws, VecXT<S>& g);

/// Link-side friction τ_f,i = G_i² B_i q̇_i + |G_i| Tc_i(sign q̇_i) (Tc_pos for q̇ > 0, Tc_neg
/// for q̇ < 0, zero at q̇ = 0: no stiction model). With Actuator::Tc_velocity > 0 the sign is
/// regularised inside |q̇_i| < Tc_velocity (friction.hpp); unchanged outside that band.
template <class S>
VecXT<S> frictionTorques(const Robot& robot, const VecXT<S>& qd);

}  // namespace trajkit

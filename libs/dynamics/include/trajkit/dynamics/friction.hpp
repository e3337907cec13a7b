#pragma once
// Coulomb friction with an optional regularisation band (stiction tolerance), shared by every
// place the dynamics evaluates friction: rnea / nonLinearEffects / forwardDynamics (through
// dynamics_detail::frictionTorque), frictionTorques, the direct (Lagrange) equations and the
// regressor's Coulomb columns.
//
// Exact model (Actuator::Tc_velocity = 0, the default): the link-side Coulomb torque is
// |G|·Tc_pos for q̇ > 0, |G|·Tc_neg for q̇ < 0 and 0 at q̇ = 0 (spec/20 §8.4). Its jump at
// q̇ = 0 makes an adaptive integrator's step collapse when a joint comes to rest.
//
// Regularised model (v_s = Tc_velocity > 0): sign(q̇) is replaced by s(q̇/v_s) with
//     s(x) = x(3 − x²)/2   for |x| < 1,     s(x) = sign(x)   for |x| ≥ 1.
// Why this form (and not tanh(x) or x/√(1+x²), which never reach ±1):
//   - it is exactly ±1 for |q̇| ≥ v_s, so a motion that stays out of the band gives results
//     bit-identical to the exact model, and v_s is a true width: beyond it nothing changes;
//   - it is C¹: s(±1) = ±1 and s'(x) = 3(1 − x²)/2 vanishes at |x| = 1, matching the
//     constant outside (s'' jumps there, which an adaptive 5(4) method tolerates: the error
//     constant changes, the step does not collapse);
//   - it is odd, and monotone (s' ≥ 0 on [−1, 1]), so friction never pushes a joint along its
//     motion (τ_f·q̇ ≥ 0: it only dissipates) and s has a single zero at q̇ = 0;
//   - its slope at rest, s'(0) = 3/2, makes the joint behave like a viscous damper
//     1.5·|G|·Tc/v_s near q̇ = 0 — the stiction tolerance: a load below |G|·Tc lets the joint
//     creep at less than v_s instead of sticking exactly.
//   It is the smoothstep 3t² − 2t³ mapped from t ∈ [0, 1] to x = 2t − 1 ∈ [−1, 1].
//
// Asymmetric friction (Tc_pos ≠ −Tc_neg) keeps the two regressor columns (so that it stays
// identifiable and linear in the parameters): τ_c = |G|·(Tc_pos·w⁺ + Tc_neg·w⁻) with
// w⁺ = max(s, 0), w⁻ = max(−s, 0). For q̇ ≠ 0 only one weight is non-zero, so the torque
// is continuous and dissipative; with Tc_pos ≠ −Tc_neg its slope at q̇ = 0 differs on the two
// sides (1.5|G|Tc_pos/v_s and 1.5|G||Tc_neg|/v_s). At exactly q̇ = 0 both weights are s/2
// (value 0), so a ceres::Jet there carries the mean of the two one-sided slopes — the exact
// derivative when the friction is symmetric, the common case.
// All comparisons on a ceres::Jet compare its value.
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// s(x): x(3 − x²)/2 inside |x| < 1, exactly ±1 outside (C¹, odd, monotone).
template <class S>
inline S regularisedSign(const S& x) {
  if (x >= S(1)) return S(1);
  if (x <= S(-1)) return S(-1);
  return x * (S(3) - x * x) * S(0.5);
}

/// Whether joint velocity qd lies inside the regularisation band of act (never for the exact model).
template <class S>
inline bool inCoulombBand(const Actuator& act, const S& qd) {
  return act.Tc_velocity > 0 && qd < S(act.Tc_velocity) && qd > S(-act.Tc_velocity);
}

/// Weights of the two Coulomb parameters: link-side Coulomb torque = |G|·(Tc_pos·pos + Tc_neg·neg).
template <class S>
struct CoulombWeights {
  S pos, neg;
};

/// w⁺, w⁻ of joint friction at joint velocity qd. Exact model (Tc_velocity = 0) or |qd| ≥
/// Tc_velocity: [qd > 0], [qd < 0] (both 0 at qd = 0). Inside the band: see the file comment.
template <class S>
inline CoulombWeights<S> coulombWeights(const Actuator& act, const S& qd) {
  CoulombWeights<S> w{S(0), S(0)};
  if (inCoulombBand(act, qd)) {
    const S s = regularisedSign<S>(qd / S(act.Tc_velocity));
    if (qd > S(0)) {
      w.pos = s;
    } else if (qd < S(0)) {
      w.neg = -s;
    } else {  // value 0; a Jet keeps the mean of the one-sided slopes
      w.pos = S(0.5) * s;
      w.neg = S(-0.5) * s;
    }
    return w;
  }
  if (qd > S(0)) w.pos = S(1);
  else if (qd < S(0)) w.neg = S(1);
  return w;
}

}  // namespace trajkit

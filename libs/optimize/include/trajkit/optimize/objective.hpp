#pragma once
// The objective of §O3.1 on the collocation variables: weights per joint (normalisation) and
// the value of each term. Quadratures per scheme (§O2.3):
//   ∫‖v‖²_W dt ≈ (T)  Σ (h/2)(‖v_a‖² + ‖v_b‖²)
//               (HS) Σ (h/6)(‖v_a‖² + 4‖v_c‖² + ‖v_b‖²)
//               (LA) Σ (h/3)(‖v_a‖² + v_aᵀW v_b + ‖v_b‖²)
//   ∫‖q⃛‖²_W dt ≈ (T, LA) Σ ‖qdd_b − qdd_a‖²_W / h;  (HS) Σ (h/6)(‖j₀‖² + 4‖j_m‖² + ‖j₁‖²)
#include "trajkit/core/types.hpp"

namespace trajkit::optimize {

/// Per-joint weights W of the integrands (§O3.1): 1/τref², 1/q̈ref², 1/jref² for
/// `normalise: limits`, all ones for `normalise: none`.
struct ObjectiveScales {
  VecX w_tau, w_acc, w_jerk;
};

/// Values of the objective's terms at a point z, each already multiplied by its weight:
/// value = time + energy + jerk + acceleration + regularisation.
struct ObjectiveTerms {
  double time = 0;            ///< w_T · Σ T_φ
  double energy = 0;          ///< w_E · ∫‖τ‖²_W
  double jerk = 0;            ///< w_J · ∫‖q⃛‖²_W
  double acceleration = 0;    ///< w_A · ∫‖q̈‖²_W
  double regularisation = 0;  ///< ρ_τ ∫‖τ‖²_W + ρ_J ∫‖q⃛‖²_W
  double energy_integral = 0; ///< ∫‖τ‖²_W dt itself (unweighted)
  double value = 0;
};

}  // namespace trajkit::optimize

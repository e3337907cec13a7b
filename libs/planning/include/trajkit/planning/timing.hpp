#pragma once
// Timing rules of spec/30: the blend half-time τ and the segment time T from velocity and
// acceleration limits. τ is "universal" (one value for the whole path, a pessimistic choice that
// avoids iterations, §S5.2); T is computed per segment and is never shorter than 2τ.
#include <optional>

#include "trajkit/core/types.hpp"
#include "trajkit/planning/blend.hpp"

namespace trajkit {

/// The factor c in τ = c·y′max/y″max: 1 for parabolic blends (4.18), 3/2 for quartic (4.41).
/// (4.44) prints 3/2 "for discontinuous acceleration"; that is erratum E3.
double tauFactor(BlendKind kind);

/// τ for one scalar coordinate: c·y′max/y″max, (4.18) / (4.41). Throws (bad input) unless both
/// limits are positive and finite.
double tauScalar(double velocityMax, double accelerationMax, BlendKind kind);

/// Joint-space τ, (4.44) [FIX-E3]: c·max_i q′_{i,max}/q″_{i,max}, with c = tauFactor(kind)
/// unless `factorOverride` is given (S14.2 `tau_factor_joint`). Throws (bad input) on size
/// mismatch or a non-positive limit, naming the joint.
double tauJoint(const VecX& qdMax, const VecX& qddMax, BlendKind kind,
                std::optional<double> factorOverride = std::nullopt);

/// Cartesian τ: c·max{v_max/a_max, ω_max/ε_max}; c = 1 (4.55) or 3/2 (4.87).
double tauCartesian(double vMax, double aMax, double wMax, double eMax, BlendKind kind);

/// Scalar segment time (4.19) with the §4.4 rule: T = max{|C − B|/y′max, 2τ, T_min}.
double segmentTimeScalar(double B, double C, double velocityMax, double tau, double Tmin = 0);

/// Joint segment time (§4.4.1 step 1): T = max{max_i |q_Ci − q_Bi|/q′_{i,max}, 2τ, T_min}.
/// If `criticalJoint` is given it receives the index of the joint that needs the longest time
/// (−1 when T is set by 2τ or T_min).
double segmentTimeJoint(const VecX& qB, const VecX& qC, const VecX& qdMax, double tau,
                        double Tmin = 0, int* criticalJoint = nullptr);

/// Cartesian segment time (4.56)/(4.69)/(4.88) as corrected (E5, E7):
/// T = max{‖p_C − p_B‖/v_max, |β|/ω_max, 2τ, T_min}, β the rotation angle B → C.
double segmentTimeCartesian(double distance, double angle, double vMax, double wMax, double tau,
                            double Tmin = 0);

}  // namespace trajkit

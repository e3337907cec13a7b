#pragma once
// Scalar and vector blends of spec/30 §S3–§S4 (book §4.2–§4.3): one planning unit B′ → B → C
// in relative time t ∈ [−τ, T] (t = 0 is the nominal passage at B).
//
//  * BlendKind::Parabolic — constant acceleration on [−τ, τ], (4.9)–(4.21): C¹, y″ jumps at ±τ.
//  * BlendKind::Quartic   — y″ = a₀(t² − τ²) on [−τ, τ], (4.28)–(4.39): C², y‴ jumps at ±τ.
//
// Every type is templated on the value type V: `double` for one scalar coordinate, or an Eigen
// column vector (Vec3 for a Cartesian position, VecX for coordinated joints). All coordinates of
// a vector blend share τ and T, which is what "coordinated" means in §4.4.1.
// Explicit instantiations (blend.cpp): V = double, Vec3, Vec6, VecX.
#include <vector>

#include "trajkit/core/types.hpp"

namespace trajkit {

/// Which transition is used around a via point.
enum class BlendKind {
  Parabolic,  ///< §4.2: discontinuous acceleration, τ = y′max/y″max (4.18)
  Quartic,    ///< §4.3: continuous acceleration (Paul), τ ≥ (3/2)·y′max/y″max (4.41)
};

const char* toString(BlendKind kind);

/// Constant-acceleration blend on [−τ, τ]   (4.9)–(4.17), (4.20)
template <class V>
struct ParabolicBlend {
  V B;          ///< via point
  V vBB;        ///< incoming velocity v_{BB′} = (B − B′)/τ   (4.12)
  V vCB;        ///< outgoing velocity v_{CB} = (C − B)/T    (4.13)
  double tau = 0;

  V a0() const;              ///< (4.15): (v_CB − v_BB′)/(2τ), the constant acceleration
  V pos(double t) const;     ///< (4.14)
  V vel(double t) const;     ///< ((τ−t)/(2τ))v_BB′ + ((τ+t)/(2τ))v_CB
  V acc(double t) const;     ///< a₀ (the closed interval [−τ, τ], (4.9))
  V deviation() const;       ///< y(0) − B = (v_CB − v_BB′)τ/4   (4.20)
};

/// Quartic (continuous-acceleration) blend on [−τ, τ]; coefficients (4.34)–(4.38).
/// y = a₀t⁴/12 + a₁t³/6 + a₂t²/2 + a₃t + a₄   (4.30)
template <class V>
struct QuarticBlend {
  V a0, a1, a2, a3, a4;
  double tau = 0;

  /// (4.34)–(4.38) with Δv = v_CB − v_BB′.
  static QuarticBlend fromVelocities(const V& B, const V& vBB, const V& vCB, double tau);

  V pos(double t) const;   ///< (4.30)
  V vel(double t) const;   ///< (4.29)
  V acc(double t) const;   ///< (4.28)
  V jerk(double t) const;  ///< 2a₀t (+a₁): the jerk inside the blend
  V deviation() const;     ///< y(0) − B = a₄ − B = (3/16)Δvτ   (4.38)/(4.43)
};

/// A whole planning unit: the blend on [−τ, τ] followed by the straight line
/// y = B + t·v_CB for t > τ ((4.21), (4.39)). It is executed for t ∈ [−τ, T−τ]; it may be
/// evaluated up to t = T (where y(T) = C) and beyond (the straight line continues).
/// For t < −τ it returns the incoming straight line B′ + (t+τ)·v_BB′ (zero acceleration).
template <class V>
struct BlendSegment {
  BlendKind kind = BlendKind::Quartic;
  V B;              ///< via point B (nominal passage at t = 0)
  V vBB;            ///< v_{BB′} = (B − B′)/τ
  V vCB;            ///< v_{CB} = (C − B)/T
  double tau = 0;   ///< blend half-time τ > 0
  double T = 0;     ///< segment time T ≥ 2τ (the line B→C is travelled in T)

  /// Build from the triple B′, B, C: v_BB′ = (B − B′)/τ, v_CB = (C − B)/T   (4.12)–(4.13).
  /// Throws trajkit::Error (bad input) if τ ≤ 0 or T < 2τ.
  static BlendSegment fromPoints(BlendKind kind, const V& Bprime, const V& B, const V& C,
                                 double tau, double T);
  /// Same from the two velocities.
  static BlendSegment fromVelocities(BlendKind kind, const V& B, const V& vBB, const V& vCB,
                                     double tau, double T);

  V pos(double t) const;
  V vel(double t) const;
  /// Inside [−τ, τ] the blend's acceleration (parabolic: a₀ on the closed interval).
  V acc(double t) const;
  V jerk(double t) const;  ///< quartic: 2a₀t inside the blend; parabolic: 0

  V Bprime() const;        ///< B′ = B − τ·v_BB′ = pos(−τ)
  V C() const;             ///< C = B + T·v_CB = pos(T)
  V deviation() const;     ///< pos(0) − B: (4.20) or (4.43)
  double switchTime() const { return T - tau; }  ///< relative time of the next replanning

  ParabolicBlend<V> parabolic() const;  ///< the blend part as a ParabolicBlend
  QuarticBlend<V> quartic() const;      ///< the blend part as a QuarticBlend
};

using ScalarBlendSegment = BlendSegment<double>;
using BlendSegment3 = BlendSegment<Vec3>;
using BlendSegmentX = BlendSegment<VecX>;

/// Paul's normalised form of the quartic blend ([DER] S4.2), h = (t+τ)/(2τ) ∈ [0, 1]:
/// y = [(ΔC·τ/T + ΔB)(2 − h)h² − 2ΔB]h + B + ΔB, ΔB = B′ − B, ΔC = C − B. Test oracle for (4.30).
template <class V>
V paulQuarticPos(const V& Bprime, const V& B, const V& C, double tau, double T, double t);

// ---------------------------------------------------------------------------------------------
// Taylor's combined "pursuit" strategy, §S3.4 (4.24)–(4.27), scalar, CORRECTED form [FIX-E2].

/// Which form of (4.27) is used.
enum class PursuitForm {
  Corrected,  ///< y(t+Δt) = B_k(t) − (T−(t+Δt))/(T−t)·(B_k(t) − y(t))   [FIX-E2], default
  BookLiteral ///< the printed form with (C − y(t)) in place of (B_k(t) − y(t)); DIVERGES —
              ///< kept only to document erratum E2 (tests show the jump and non-convergence)
};

/// The moving target B_k(t) of (4.26): B + (τ+t)²/(4τ)·v_CB on [−τ, τ], B + t·v_CB after.
double pursuitTarget(double B, double C, double tau, double T, double t);

/// One step of (4.27): y(t+Δt) from y(t). If t+Δt ≥ T the output is the target itself
/// (f = 0). B and C may be re-evaluated by the caller every sample (moving conveyor).
double pursuitStep(double y, double B, double C, double tau, double T, double t, double dt,
                   PursuitForm form = PursuitForm::Corrected);

/// Samples of one pursuit segment: times t_k = −τ + kΔt (k = 0..K, last one ≤ T) and outputs
/// y_k with y_0 = y(−τ) = B′ (the current position), B and C constant.
struct PursuitRun {
  std::vector<double> t;
  std::vector<double> y;
};
PursuitRun pursuitScalar(double Bprime, double B, double C, double tau, double T, double dt,
                         PursuitForm form = PursuitForm::Corrected);

}  // namespace trajkit

#pragma once
// Definitions of the blend templates of blend.hpp. Included only by blend.cpp, which
// instantiates them explicitly for double, Vec3, Vec6 and VecX.
#include <cmath>
#include <string>

#include "trajkit/core/error.hpp"
#include "trajkit/planning/blend.hpp"

namespace trajkit {
namespace blend_detail {

inline Eigen::Index dimOf(double) { return 1; }
template <class Derived>
Eigen::Index dimOf(const Eigen::MatrixBase<Derived>& v) { return v.size(); }

inline bool allFinite(double v) { return std::isfinite(v); }
template <class Derived>
bool allFinite(const Eigen::MatrixBase<Derived>& v) { return v.allFinite(); }

/// The zero of V with the dimension of `like` (works for double and Eigen vectors).
template <class V>
V zeroLike(const V& like) { return V(like * 0.0); }

inline void checkTauT(double tau, double T) {
  if (!(std::isfinite(tau) && tau > 0))
    throwBadInput("blend half-time tau must be positive and finite, got " + std::to_string(tau));
  // T ≥ 2τ makes the switching instant T−τ lie on the straight part (S3.1); a relative
  // tolerance admits T computed as 2τ in another order of operations.
  if (!(std::isfinite(T) && T >= 2 * tau * (1 - 1e-12)))
    throwBadInput("segment time T = " + std::to_string(T) + " must be at least 2*tau = " +
                  std::to_string(2 * tau));
}

}  // namespace blend_detail

// ----- ParabolicBlend ----------------------------------------------------------------------

template <class V>
V ParabolicBlend<V>::a0() const {
  return V((vCB - vBB) / (2 * tau));  // (4.15)
}

template <class V>
V ParabolicBlend<V>::pos(double t) const {
  // (4.14)
  return V(-((tau - t) * (tau - t) / (4 * tau)) * vBB + ((tau + t) * (tau + t) / (4 * tau)) * vCB +
           B);
}

template <class V>
V ParabolicBlend<V>::vel(double t) const {
  return V(((tau - t) / (2 * tau)) * vBB + ((tau + t) / (2 * tau)) * vCB);  // d/dt (4.14)
}

template <class V>
V ParabolicBlend<V>::acc(double) const {
  return a0();  // (4.9)
}

template <class V>
V ParabolicBlend<V>::deviation() const {
  return V((vCB - vBB) * (tau / 4));  // (4.20)
}

// ----- QuarticBlend ------------------------------------------------------------------------

template <class V>
QuarticBlend<V> QuarticBlend<V>::fromVelocities(const V& B, const V& vBB, const V& vCB,
                                                double tau) {
  const V dv = vCB - vBB;
  QuarticBlend q;
  q.tau = tau;
  q.a0 = V(-0.75 * dv / (tau * tau * tau));  // (4.36)
  q.a1 = blend_detail::zeroLike(B);          // (4.34)
  q.a2 = V(0.75 * dv / tau);                 // (4.37) = −a₀τ² (4.34)
  q.a3 = V(0.5 * (vBB + vCB));               // (4.35)
  q.a4 = V(B + (3.0 / 16.0) * tau * dv);     // (4.38)
  return q;
}

template <class V>
V QuarticBlend<V>::pos(double t) const {
  const double t2 = t * t;
  return V(a0 * (t2 * t2 / 12) + a1 * (t2 * t / 6) + a2 * (t2 / 2) + a3 * t + a4);  // (4.30)
}

template <class V>
V QuarticBlend<V>::vel(double t) const {
  const double t2 = t * t;
  return V(a0 * (t2 * t / 3) + a1 * (t2 / 2) + a2 * t + a3);  // (4.29)
}

template <class V>
V QuarticBlend<V>::acc(double t) const {
  return V(a0 * (t * t) + a1 * t + a2);  // (4.28)
}

template <class V>
V QuarticBlend<V>::jerk(double t) const {
  return V(a0 * (2 * t) + a1);
}

template <class V>
V QuarticBlend<V>::deviation() const {
  return V(a2 * (tau * tau / 4));  // a₄ − B = (3/16)Δvτ = a₂τ²/4, (4.37)–(4.38), (4.43)
}

// ----- BlendSegment ------------------------------------------------------------------------

template <class V>
BlendSegment<V> BlendSegment<V>::fromVelocities(BlendKind kind, const V& B, const V& vBB,
                                                const V& vCB, double tau, double T) {
  blend_detail::checkTauT(tau, T);
  if (blend_detail::dimOf(vBB) != blend_detail::dimOf(B) ||
      blend_detail::dimOf(vCB) != blend_detail::dimOf(B))
    throwBadInput("blend: B, v_BB' and v_CB must have the same dimension");
  if (!blend_detail::allFinite(B) || !blend_detail::allFinite(vBB) || !blend_detail::allFinite(vCB))
    throwBadInput("blend: non-finite via point or velocity");
  BlendSegment s;
  s.kind = kind;
  s.B = B;
  s.vBB = vBB;
  s.vCB = vCB;
  s.tau = tau;
  s.T = T;
  return s;
}

template <class V>
BlendSegment<V> BlendSegment<V>::fromPoints(BlendKind kind, const V& Bprime, const V& B,
                                            const V& C, double tau, double T) {
  blend_detail::checkTauT(tau, T);
  if (blend_detail::dimOf(Bprime) != blend_detail::dimOf(B) ||
      blend_detail::dimOf(C) != blend_detail::dimOf(B))
    throwBadInput("blend: B', B and C must have the same dimension");
  return fromVelocities(kind, B, V((B - Bprime) / tau), V((C - B) / T), tau, T);  // (4.12)–(4.13)
}

template <class V>
ParabolicBlend<V> BlendSegment<V>::parabolic() const {
  return ParabolicBlend<V>{B, vBB, vCB, tau};
}

template <class V>
QuarticBlend<V> BlendSegment<V>::quartic() const {
  return QuarticBlend<V>::fromVelocities(B, vBB, vCB, tau);
}

template <class V>
V BlendSegment<V>::pos(double t) const {
  if (t < -tau) return V(B - tau * vBB + (t + tau) * vBB);  // incoming line (previous segment)
  if (t > tau) return V(B + t * vCB);                        // (4.21), (4.39)
  return kind == BlendKind::Parabolic ? parabolic().pos(t) : quartic().pos(t);
}

template <class V>
V BlendSegment<V>::vel(double t) const {
  if (t < -tau) return vBB;
  if (t > tau) return vCB;
  return kind == BlendKind::Parabolic ? parabolic().vel(t) : quartic().vel(t);
}

template <class V>
V BlendSegment<V>::acc(double t) const {
  if (t < -tau || t > tau) return blend_detail::zeroLike(B);
  return kind == BlendKind::Parabolic ? parabolic().acc(t) : quartic().acc(t);
}

template <class V>
V BlendSegment<V>::jerk(double t) const {
  if (t < -tau || t > tau || kind == BlendKind::Parabolic) return blend_detail::zeroLike(B);
  return quartic().jerk(t);
}

template <class V>
V BlendSegment<V>::Bprime() const {
  return V(B - tau * vBB);  // (4.12)
}

template <class V>
V BlendSegment<V>::C() const {
  return V(B + T * vCB);  // (4.13)
}

template <class V>
V BlendSegment<V>::deviation() const {
  return kind == BlendKind::Parabolic ? parabolic().deviation() : quartic().deviation();
}

template <class V>
V paulQuarticPos(const V& Bprime, const V& B, const V& C, double tau, double T, double t) {
  // [DER] S4.2, Paul 1981: h = (t+τ)/(2τ)
  const double h = (t + tau) / (2 * tau);
  const V dB = Bprime - B;
  const V dC = C - B;
  return V(((dC * (tau / T) + dB) * ((2 - h) * h * h) - 2 * dB) * h + B + dB);
}

}  // namespace trajkit

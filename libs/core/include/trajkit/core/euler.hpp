#pragma once
// Euler Z–Y'–Z'' and RPY (Z–Y'–X'') angles: the forward matrices and the inverse problems
// with both branches and the degenerate (gimbal) cases (spec/10 §2.9, §2.10; book §1.5–§1.6).
// Angles are (φ, θ, ψ) in that order, returned in (−π, π]. Inverse solutions use atan2 only.
#include <cmath>
#include <optional>
#include <type_traits>

#include "trajkit/core/types.hpp"

namespace trajkit {

/// Which of the two inverse solutions: Euler "+" has S_θ > 0, "−" has S_θ < 0 (spec §2.9);
/// RPY "+" has C_θ > 0, "−" has C_θ < 0 (spec §2.10). Ignored in the degenerate cases.
enum class AngleBranch : int { Positive = +1, Negative = -1 };

struct AngleSetOptions {
  /// Degenerate when √(n_x² + n_y²) < ε (Euler, i.e. |S_θ| < ε) or √(l_x² + l_y²) < ε
  /// (RPY, |C_θ| < ε). Default 1e-10: snapping θ to 0, π or ∓π/2 then moves the reproduced
  /// matrix by less than 1e-10, and outside the band φ is determined to about 1e-6 rad.
  double degeneracy_tol = 1e-10;
};

template <class S>
struct AngleSetSolutionT {
  Vec3T<S> angles = Vec3T<S>::Zero();  ///< (φ, θ, ψ), each in (−π, π]
  /// Only φ+ψ (Euler θ = 0, RPY θ = −π/2) or ψ−φ (Euler θ = π, RPY θ = π/2) is determined;
  /// it was split with ψ = 0, or by the previous-value rule (1.69)/(1.72)–(1.73).
  bool degenerate = false;
};
using AngleSetSolution = AngleSetSolutionT<double>;

/// Euler(φ,θ,ψ) = Rot(z,φ) Rot(y',θ) Rot(z'',ψ) = Rz(φ) Ry(θ) Rz(ψ)   (1.65)
template <class S>
Mat3T<S> eulerZYZ(const S& phi, const S& theta, const S& psi) {
  using std::cos;
  using std::sin;
  const S cf = cos(phi), sf = sin(phi), ct = cos(theta), st = sin(theta), cp = cos(psi),
          sp = sin(psi);
  Mat3T<S> r;
  r << cf * ct * cp - sf * sp, -cf * ct * sp - sf * cp, cf * st,
       sf * ct * cp + cf * sp, -sf * ct * sp + cf * cp, sf * st,
       -st * cp, st * sp, ct;
  return r;
}

/// RPY(φ,θ,ψ) = Rot(z,φ) Rot(y',θ) Rot(x'',ψ) = Rz(φ) Ry(θ) Rx(ψ)   (1.81)
template <class S>
Mat3T<S> rpy(const S& phi, const S& theta, const S& psi) {
  using std::cos;
  using std::sin;
  const S cf = cos(phi), sf = sin(phi), ct = cos(theta), st = sin(theta), cp = cos(psi),
          sp = sin(psi);
  Mat3T<S> r;
  r << cf * ct, cf * st * sp - sf * cp, cf * st * cp + sf * sp,
       sf * ct, sf * st * sp + cf * cp, sf * st * cp - cf * sp,
       -st, ct * sp, ct * cp;
  return r;
}

// (`previous` is a non-deduced context, so a plain Vec3 or std::nullopt binds to it.)

/// (φ, θ, ψ) with eulerZYZ(φ, θ, ψ) = R   (1.67)–(1.80). With `previous`, the degenerate
/// cases split the change of φ+ψ (θ = 0) or ψ−φ (θ = π) equally (1.69), (1.72)–(1.73);
/// without it they take ψ = 0. R must be a rotation matrix.
template <class S>
AngleSetSolutionT<S> eulerZYZInverse(const Mat3T<S>& R,
                                     AngleBranch branch = AngleBranch::Positive,
                                     const std::optional<Vec3T<std::type_identity_t<S>>>& previous = std::nullopt,
                                     const AngleSetOptions& options = {});

/// (φ, θ, ψ) with rpy(φ, θ, ψ) = R   (1.83)–(1.93), corrected per spec §13 #5, #6.
/// Degenerate θ = −π/2: φ+ψ = atan2(−m_x, m_y); θ = +π/2: ψ−φ = atan2(m_x, m_y).
template <class S>
AngleSetSolutionT<S> rpyInverse(const Mat3T<S>& R, AngleBranch branch = AngleBranch::Positive,
                                const std::optional<Vec3T<std::type_identity_t<S>>>& previous = std::nullopt,
                                const AngleSetOptions& options = {});

/// The matrix E(φ, θ) with ω = E (φ̇, θ̇, ψ̇) for ZYZ Euler angles, ω in the fixed frame:
/// columns (0,0,1), (−S_φ, C_φ, 0), (C_φS_θ, S_φS_θ, C_θ) — the bottom rows of (2.91).
template <class S>
Mat3T<S> eulerRatesMatrix(const S& phi, const S& theta) {
  using std::cos;
  using std::sin;
  const S cf = cos(phi), sf = sin(phi), ct = cos(theta), st = sin(theta);
  Mat3T<S> e;
  e << S(0), -sf, cf * st,
       S(0), cf, sf * st,
       S(1), S(0), ct;
  return e;
}

/// ^0ω of Euler(φ(t), θ(t), ψ(t)) from the rates (φ̇, θ̇, ψ̇) (spec §7.7, §15.2 item 25).
/// ψ does not enter; it is a parameter so that calls read like the angle set they belong to.
template <class S>
Vec3T<S> eulerRatesToOmega(const S& phi, const S& theta, const S& /*psi*/,
                           const Vec3T<S>& rates) {
  return eulerRatesMatrix(phi, theta) * rates;
}

/// The same for RPY: ω = (0,0,1) φ̇ + Rz(φ) j θ̇ + Rz(φ) Ry(θ) i ψ̇, i.e. columns
/// (0,0,1), (−S_φ, C_φ, 0), (C_φC_θ, S_φC_θ, −S_θ). (Not in the book; derived from (1.81).)
template <class S>
Mat3T<S> rpyRatesMatrix(const S& phi, const S& theta) {
  using std::cos;
  using std::sin;
  const S cf = cos(phi), sf = sin(phi), ct = cos(theta), st = sin(theta);
  Mat3T<S> e;
  e << S(0), -sf, cf * ct,
       S(0), cf, sf * ct,
       S(1), S(0), -st;
  return e;
}

extern template AngleSetSolutionT<double> eulerZYZInverse(const Mat3T<double>&, AngleBranch,
                                                          const std::optional<Vec3T<double>>&,
                                                          const AngleSetOptions&);
extern template AngleSetSolutionT<double> rpyInverse(const Mat3T<double>&, AngleBranch,
                                                     const std::optional<Vec3T<double>>&,
                                                     const AngleSetOptions&);

}  // namespace trajkit

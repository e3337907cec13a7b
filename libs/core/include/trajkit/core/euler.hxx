#pragma once
// Definitions for euler.hpp. Include this only from a .cpp that instantiates a scalar.
#include <cmath>

#include "trajkit/core/angle.hpp"
#include "trajkit/core/euler.hpp"

namespace trajkit {

namespace detail {
/// Split a determined combination between φ and ψ. `sum_sign` = +1 when φ+ψ is known
/// (change both by half of its change (1.69)), −1 when ψ−φ is known (change φ by minus half
/// and ψ by plus half (1.72)–(1.73)). Without a previous value: ψ = 0. The change is wrapped
/// to (−π, π] before halving, so a jump across ±π does not turn into a half-turn.
template <class S>
void splitDegenerate(const S& combo, int sum_sign, const std::optional<Vec3T<S>>& previous,
                     S& phi, S& psi) {
  if (!previous) {
    psi = S(0);
    phi = wrapAngle(S(S(sum_sign) * combo));  // φ+ψ = combo  or  ψ−φ = combo
    return;
  }
  const S phi_old = (*previous)(0), psi_old = (*previous)(2);
  const S combo_old = psi_old + S(sum_sign) * phi_old;
  const S half = wrapAngle(S(combo - combo_old)) / S(2);
  phi = wrapAngle(S(phi_old + S(sum_sign) * half));
  psi = wrapAngle(S(psi_old + half));
}
}  // namespace detail

template <class S>
AngleSetSolutionT<S> eulerZYZInverse(const Mat3T<S>& R, AngleBranch branch,
                                     const std::optional<Vec3T<std::type_identity_t<S>>>& previous,
                                     const AngleSetOptions& options) {
  using std::atan2;
  using std::cos;
  using std::sin;
  const S lx = R(0, 0), ly = R(1, 0), mx = R(0, 1), my = R(1, 1);
  const S nx = R(0, 2), ny = R(1, 2), nz = R(2, 2);
  AngleSetSolutionT<S> out;
  S phi, theta, psi;
  const S eps(options.degeneracy_tol);
  if (nx * nx + ny * ny < eps * eps) {  // a) S_θ = 0
    out.degenerate = true;
    if (nz > S(0)) {  // i) θ = 0: φ + ψ = atan2(l_y, l_x)   (1.67)–(1.69)
      theta = S(0);
      detail::splitDegenerate(S(atan2(ly, lx)), +1, previous, phi, psi);
    } else {          // ii) θ = π: ψ − φ = atan2(m_x, m_y)   (1.70)–(1.73)
      theta = S(kPi);
      detail::splitDegenerate(S(atan2(mx, my)), -1, previous, phi, psi);
    }
  } else {  // b) two branches   (1.74)–(1.80)
    phi = atan2(ny, nx);                                          // (1.74)
    if (branch == AngleBranch::Negative) phi = wrapAngle(S(phi + S(kPi)));
    const S cf = cos(phi), sf = sin(phi);
    theta = atan2(cf * nx + sf * ny, nz);                         // (1.75)–(1.77)
    psi = atan2(-sf * lx + cf * ly, -sf * mx + cf * my);          // (1.78)–(1.80)
  }
  out.angles = Vec3T<S>(phi, theta, psi);
  return out;
}

template <class S>
AngleSetSolutionT<S> rpyInverse(const Mat3T<S>& R, AngleBranch branch,
                                const std::optional<Vec3T<std::type_identity_t<S>>>& previous,
                                const AngleSetOptions& options) {
  using std::atan2;
  using std::cos;
  using std::sin;
  const S lx = R(0, 0), ly = R(1, 0), lz = R(2, 0), mx = R(0, 1), my = R(1, 1);
  const S nx = R(0, 2), ny = R(1, 2);
  AngleSetSolutionT<S> out;
  S phi, theta, psi;
  const S eps(options.degeneracy_tol);
  if (lx * lx + ly * ly < eps * eps) {  // a) C_θ = 0
    out.degenerate = true;
    if (lz > S(0)) {  // i) l_z = −S_θ = 1, θ = −π/2: φ + ψ = atan2(−m_x, m_y)   (1.83)–(1.84)
      theta = S(-kPi / 2);
      detail::splitDegenerate(S(atan2(-mx, my)), +1, previous, phi, psi);
    } else {  // ii) l_z = −S_θ = −1 [corrected #6], θ = π/2: ψ − φ = atan2(m_x, m_y)  (1.85)–(1.86)
      theta = S(kPi / 2);
      detail::splitDegenerate(S(atan2(mx, my)), -1, previous, phi, psi);
    }
  } else {  // b) two branches   (1.87)–(1.93)
    phi = atan2(ly, lx);                                          // (1.87)
    if (branch == AngleBranch::Negative) phi = wrapAngle(S(phi + S(kPi)));
    const S cf = cos(phi), sf = sin(phi);
    theta = atan2(-lz, sf * ly + cf * lx);                        // (1.88)–(1.90)
    psi = atan2(sf * nx - cf * ny, -sf * mx + cf * my);           // (1.91)–(1.93)
  }
  out.angles = Vec3T<S>(phi, theta, psi);
  return out;
}

}  // namespace trajkit

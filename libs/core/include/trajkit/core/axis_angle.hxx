#pragma once
// Definitions for axis_angle.hpp. Include this only from a .cpp that instantiates a scalar.
#include <cmath>

#include "trajkit/core/angle.hpp"
#include "trajkit/core/axis_angle.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/core/rotation.hpp"

namespace trajkit {

namespace detail {
/// (m_z − n_y, n_x − l_z, l_y − m_x) = 2 S_φ t   (1.56): twice vex of the antisymmetric part.
template <class S>
Vec3T<S> axisDifferences(const Mat3T<S>& R) {
  return Vec3T<S>(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
}
}  // namespace detail

template <class S>
AxisAngleT<S> axisAngle(const Mat3T<S>& R, const AxisAngleOptions& options) {
  using std::atan2;
  using std::sqrt;
  AxisAngleT<S> out;
  const S c = (R.trace() - S(1)) / S(2);                 // C_φ   (1.55)
  const Vec3T<S> diff = detail::axisDifferences(R);      // 2 S_φ t
  const S norm = diff.norm();
  S s = norm / S(2);                                      // S_φ ≥ 0   (1.56)
  out.phi = atan2(s, c);                                  // φ ∈ [0, π]

  if (out.phi < S(options.tol)) {  // φ ≈ 0: any axis (1.4, "infinitely many solutions")
    out.status = AxisAngleStatus::AnyAxis;
    if (norm > S(0)) out.t = diff / norm;  // the best guess; Rot(t, φ) = R either way
    return out;
  }

  if (options.method == AxisAngleMethod::Book) {
    if (s < S(options.tol))
      throwNumerical("axisAngle (book method (1.57)-(1.59)): undefined at phi = pi, where "
                     "S_phi = 0 loses the signs of t; use AxisAngleMethod::Robust");
    // (1.57)–(1.59); sign(0) := +1 (spec §2.8). Rounding can make the radicand slightly
    // negative when a component of t is 0; it is clamped to 0.
    const S one_minus_c = S(1) - c;
    for (int i = 0; i < 3; ++i) {
      S q = (R(i, i) - c) / one_minus_c;
      if (q < S(0)) q = S(0);
      out.t(i) = diff(i) < S(0) ? -sqrt(q) : sqrt(q);
    }
    out.status = AxisAngleStatus::Ok;
    return out;
  }

  if (c >= S(0)) {  // φ ≤ π/2: the differences are large enough; t = diff / (2 S_φ)
    out.t = diff / norm;
  } else {
    // φ > π/2: (R + Rᵀ)/2 − C_φ I = (1 − C_φ) t tᵀ with 1 − C_φ ∈ (1, 2]. The column of the
    // largest diagonal entry is ∝ t and well conditioned; its sign comes from diff = 2 S_φ t.
    const Mat3T<S> M = (R + R.transpose()) / S(2) - c * Mat3T<S>::Identity();
    int k = 0;
    if (M(1, 1) > M(k, k)) k = 1;
    if (M(2, 2) > M(k, k)) k = 2;
    Vec3T<S> t = M.col(k);
    t /= t.norm();
    if (t.dot(diff) < S(0)) t = -t;
    out.t = t;
    s = t.dot(diff) / S(2);  // S_φ projected on t: less sensitive to rounding than ‖diff‖/2
    out.phi = atan2(s, c);
  }
  out.status = (S(kPi) - out.phi < S(options.tol)) ? AxisAngleStatus::HalfTurn
                                                    : AxisAngleStatus::Ok;
  return out;
}

template <class S>
Vec3T<S> rotationVector(const Mat3T<S>& R) {
  const AxisAngleT<S> aa = axisAngle(R);
  return aa.t * aa.phi;
}

template <class S>
Mat3T<S> rotationFromVector(const Vec3T<S>& r) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S phi2 = r.squaredNorm();
  S a, b;  // S_φ/φ and (1 − C_φ)/φ²
  if (phi2 < S(1e-8)) {  // φ < 1e-4: the series truncation error is below 1e-20
    a = S(1) - phi2 / S(6) + phi2 * phi2 / S(120);
    b = S(0.5) - phi2 / S(24) + phi2 * phi2 / S(720);
  } else {
    const S phi = sqrt(phi2);
    a = sin(phi) / phi;
    b = (S(1) - cos(phi)) / phi2;
  }
  const Mat3T<S> K = skew(r);
  return Mat3T<S>::Identity() + a * K + b * (K * K);
}

}  // namespace trajkit

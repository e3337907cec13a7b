#pragma once
// Elementary rotations, Rodrigues' formula and the cross-product matrix (spec/10 §2.2–§2.7).
// All are active rotations: the columns of the result are the rotated axes in the old frame.
#include <cmath>

#include "trajkit/core/types.hpp"

namespace trajkit {

/// [a×], the cross-product matrix: skew(a) * b == a.cross(b)   (1.15)
template <class S>
Mat3T<S> skew(const Vec3T<S>& a) {
  Mat3T<S> m;
  m << S(0), -a.z(), a.y(), a.z(), S(0), -a.x(), -a.y(), a.x(), S(0);
  return m;
}

/// The vector of a skew-symmetric matrix, vex(skew(a)) == a; uses the antisymmetric part.
template <class S>
Vec3T<S> vex(const Mat3T<S>& m) {
  return Vec3T<S>(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1)) * S(0.5);
}

/// [a∘b] = a bᵀ, the dyadic product   (1.20)
template <class S>
Mat3T<S> dyad(const Vec3T<S>& a, const Vec3T<S>& b) {
  return a * b.transpose();
}

/// Rot(x, φ)   (1.25)
template <class S>
Mat3T<S> rotX(const S& phi) {
  using std::cos;
  using std::sin;
  const S c = cos(phi), s = sin(phi);
  Mat3T<S> r;
  r << S(1), S(0), S(0), S(0), c, -s, S(0), s, c;
  return r;
}

/// Rot(y, φ)   (1.27)
template <class S>
Mat3T<S> rotY(const S& phi) {
  using std::cos;
  using std::sin;
  const S c = cos(phi), s = sin(phi);
  Mat3T<S> r;
  r << c, S(0), s, S(0), S(1), S(0), -s, S(0), c;
  return r;
}

/// Rot(z, φ)   (1.29)
template <class S>
Mat3T<S> rotZ(const S& phi) {
  using std::cos;
  using std::sin;
  const S c = cos(phi), s = sin(phi);
  Mat3T<S> r;
  r << c, -s, S(0), s, c, S(0), S(0), S(0), S(1);
  return r;
}

/// Rot(t, φ) by Rodrigues: C I + (1 − C) t tᵀ + S [t×], t a unit vector   (1.44)
template <class S>
Mat3T<S> rotAxis(const Vec3T<S>& t, const S& phi) {
  using std::cos;
  using std::sin;
  const S c = cos(phi), s = sin(phi);
  return c * Mat3T<S>::Identity() + (S(1) - c) * dyad(t, t) + s * skew(t);
}

/// Rot(t, φ) x without forming the matrix   (1.42)
template <class S>
Vec3T<S> rotateVector(const Vec3T<S>& t, const S& phi, const Vec3T<S>& x) {
  using std::cos;
  using std::sin;
  const S c = cos(phi), s = sin(phi);
  return c * x + (S(1) - c) * t * t.dot(x) + s * (skew(t) * x);  // skew: no Eigen/Geometry
}

/// True when RᵀR = I and det R = +1 within tol (max-abs entry of RᵀR − I, and |det − 1|).
inline bool isRotationMatrix(const Mat3T<double>& R, double tol = 1e-9) {
  return (R.transpose() * R - Mat3T<double>::Identity()).cwiseAbs().maxCoeff() <= tol &&
         std::abs(R(0, 0) * (R(1, 1) * R(2, 2) - R(1, 2) * R(2, 1)) +
                  R(0, 1) * (R(1, 2) * R(2, 0) - R(1, 0) * R(2, 2)) +
                  R(0, 2) * (R(1, 0) * R(2, 1) - R(1, 1) * R(2, 0)) - 1.0) <= tol;
}

}  // namespace trajkit

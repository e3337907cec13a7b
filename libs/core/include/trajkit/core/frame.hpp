#pragma once
// Homogeneous frames (spec/10 §2.11): T = [[A, p], [0, 1]] stored as rotation + translation,
// which is smaller and faster than a 4x4 matrix and exact in its last row by construction.
#include "trajkit/core/rotation.hpp"
#include "trajkit/core/types.hpp"

namespace trajkit {

template <class S>
struct FrameT {
  Mat3T<S> R = Mat3T<S>::Identity();  ///< A: columns l, m, n (the new axes in the old frame)
  Vec3T<S> p = Vec3T<S>::Zero();      ///< origin of the new frame in the old frame

  FrameT() = default;
  FrameT(const Mat3T<S>& rotation, const Vec3T<S>& translation) : R(rotation), p(translation) {}

  static FrameT Identity() { return FrameT(); }
  static FrameT Trans(const Vec3T<S>& v) { return FrameT(Mat3T<S>::Identity(), v); }
  static FrameT Rot(const Mat3T<S>& r) { return FrameT(r, Vec3T<S>::Zero()); }
  /// Trans(x, a), Trans(y, a), Trans(z, a): pure translations along one axis   (§2.11)
  static FrameT TransX(const S& a) { return Trans(Vec3T<S>(a, S(0), S(0))); }
  static FrameT TransY(const S& a) { return Trans(Vec3T<S>(S(0), a, S(0))); }
  static FrameT TransZ(const S& a) { return Trans(Vec3T<S>(S(0), S(0), a)); }
  /// Rot(x|y|z, φ) and Rot(t, φ) as homogeneous transforms [[Rot, 0], [0, 1]]
  static FrameT RotX(const S& phi) { return Rot(rotX(phi)); }
  static FrameT RotY(const S& phi) { return Rot(rotY(phi)); }
  static FrameT RotZ(const S& phi) { return Rot(rotZ(phi)); }
  static FrameT RotAxis(const Vec3T<S>& t, const S& phi) { return Rot(rotAxis(t, phi)); }
  static FrameT fromMatrix(const Mat4T<S>& m) {
    return FrameT(m.template topLeftCorner<3, 3>(), m.template topRightCorner<3, 1>());
  }

  /// T1 T2   (1.98)
  FrameT operator*(const FrameT& o) const { return FrameT(R * o.R, R * o.p + p); }
  /// T x for a point x (homogeneous coordinate 1)
  Vec3T<S> operator*(const Vec3T<S>& x) const { return R * x + p; }
  /// T x for a point: A x + p   (1.95)
  Vec3T<S> transformPoint(const Vec3T<S>& x) const { return R * x + p; }
  /// A v for a free vector (direction, velocity): the translation does not act on it
  Vec3T<S> transformVector(const Vec3T<S>& v) const { return R * v; }
  /// T⁻¹ = [[Aᵀ, −Aᵀp], [0, 1]]   (1.107)
  FrameT inverse() const { return FrameT(R.transpose(), -(R.transpose() * p)); }

  Mat4T<S> matrix() const {
    Mat4T<S> m = Mat4T<S>::Identity();
    m.template topLeftCorner<3, 3>() = R;
    m.template topRightCorner<3, 1>() = p;
    return m;
  }
  template <class T>
  FrameT<T> cast() const {
    return FrameT<T>(R.template cast<T>(), p.template cast<T>());
  }
};

using Frame = FrameT<double>;

/// T1 T2   (1.98)
template <class S>
FrameT<S> compose(const FrameT<S>& T1, const FrameT<S>& T2) {
  return T1 * T2;
}

}  // namespace trajkit

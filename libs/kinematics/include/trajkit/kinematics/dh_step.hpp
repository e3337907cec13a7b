#pragma once
// The inner step of every forward pass over a DH chain: T_{0,i} = T_{0,i−1} · T_{i−1,i}(q_i)
// with T_{i−1,i} = Rot(z,θ)·Trans(z,d)·Trans(x,a)·Rot(x,α)   (1.120), multiplied into the
// running frame with the structure of (1.120) exploited instead of forming T_{i−1,i} and a
// generic frame product. Shared by flangeFrame / forwardKinematics / linkFrames (forward.hpp)
// and the workspace path computeLinkFrames (jacobian.hxx). Implementation detail.
//
// Cost per joint: one sincos of the joint angle (none for d/a joints; the constant angles' sin/cos
// are looked up or cached) and 30 multiplications + 18 additions, against two sin/cos pairs and
// 42 + 27 for dhTransform followed by a generic frame product. Templated on the scalar: S = double, or
// ceres::Jet (the constant trigonometry and the constant lengths stay double there, so they
// cost Jet × double, not Jet × Jet, products).
#include <cmath>
#include <numbers>
#include <type_traits>

#include "trajkit/core/frame.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {
namespace detail {

/// s = sin x, c = cos x. For double and float one libm sincos call (GCC would usually fuse
/// adjacent std::sin/std::cos of the same argument itself; this does not rely on it). Other
/// scalars (ceres::Jet) use their own sin/cos, found by argument-dependent lookup.
template <class S>
inline void sinCos(const S& x, S& s, S& c) {
#if defined(__GNUC__) && !defined(__clang__)  // clang has no __builtin_sincos
  if constexpr (std::is_same_v<S, double>) {
    __builtin_sincos(x, &s, &c);
    return;
  } else if constexpr (std::is_same_v<S, float>) {
    __builtin_sincosf(x, &s, &c);
    return;
  }
#endif
  using std::cos;
  using std::sin;
  s = sin(x);
  c = cos(x);
}

/// sin and cos of a DH angle that does not depend on q.
struct SinCos {
  double s = 0, c = 1;
};

/// sin/cos of a constant DH angle. Real DH tables almost only use 0, ±π/2 and ±π (also when
/// written in degrees: deg2rad(90) == π/2 exactly), so those are looked up instead of calling
/// libm; the table holds std::sin/std::cos of the same doubles (e.g. cos(π/2) = 6.1e-17, not 0),
/// so the result is bit for bit what sincos(angle) gives. Any other angle is computed.
inline SinCos constantSinCos(double angle) {
  struct QuarterTurns {
    double s_half, c_half, s_pi, c_pi;
  };
  constexpr double pi = std::numbers::pi;  // (not trajkit::kPi: this header is included widely)
  static const QuarterTurns k{std::sin(pi / 2), std::cos(pi / 2), std::sin(pi), std::cos(pi)};
  if (angle == 0) return {angle, 1.0};  // keeps the sign of −0 as sin does
  if (angle == pi / 2) return {k.s_half, k.c_half};
  if (angle == -pi / 2) return {-k.s_half, k.c_half};  // sin odd, cos even
  if (angle == pi) return {k.s_pi, k.c_pi};
  if (angle == -pi) return {-k.s_pi, k.c_pi};
  SinCos r;
  sinCos(angle, r.s, r.c);
  return r;
}

/// The trigonometry of a joint's constant DH angles: θ for d/a/α joints, α for θ/d/a joints
/// (the entry of the joint variable is unused and left at cos 1, sin 0).
struct ConstantDHTrig {
  SinCos theta, alpha;
};

inline ConstantDHTrig constantTrig(const DHJoint& j) {
  ConstantDHTrig k;
  if (j.general()) return k;  // no DH angles
  if (j.variable != JointVariable::Theta) k.theta = constantSinCos(j.theta);
  if (j.variable != JointVariable::Alpha) k.alpha = constantSinCos(j.alpha);
  return k;
}

/// out = prev · T_{i−1,i} with T_{i−1,i} of (1.120) applied column by column, so that only the
/// products that are not known zeros are formed (x, y, z, p: the columns of prev):
///   x_i = C_θ x + S_θ y,  y' = C_θ y − S_θ x           (Rot(z,θ))
///   y_i = C_α y' + S_α z,  z_i = C_α z − S_α y'         (Rot(x,α))
///   p_i = p + a x_i + d z                               (Trans(z,d)·Trans(x,a))
/// out may be prev (the columns are read into temporaries first). The types of the
/// trigonometric factors and of a, d may differ from S (double constants with Jet frames).
template <class S, class T, class U, class A, class D>
[[gnu::always_inline]] inline void composeDH(const FrameT<S>& prev, const T& ct, const T& st, const U& ca,
                                             const U& sa, const A& a, const D& d, FrameT<S>& out) {
  const Vec3T<S> x = ct * prev.R.col(0) + st * prev.R.col(1);
  const Vec3T<S> yp = ct * prev.R.col(1) - st * prev.R.col(0);
  const Vec3T<S> z = prev.R.col(2);
  out.p = prev.p + a * x + d * z;
  out.R.col(0) = x;
  out.R.col(1) = ca * yp + sa * z;
  out.R.col(2) = ca * z - sa * yp;
}

/// out = prev · T_{i−1,i}(q) for joint j   (1.120), given the trigonometry of its constant
/// angles (constantTrig(j), or a cached copy of it). Only the joint angle's sin/cos is computed.
template <class S>
[[gnu::always_inline]] inline void composeJoint(const FrameT<S>& prev, const DHJoint& j, const S& q,
                                                const ConstantDHTrig& k, FrameT<S>& out) {
  switch (j.variable) {
    case JointVariable::Theta: {  // θ = θ_offset + q
      S st, ct;
      sinCos(S(j.theta + q), st, ct);
      composeDH(prev, ct, st, k.alpha.c, k.alpha.s, j.a, j.d, out);
      return;
    }
    case JointVariable::D:  // d = d_offset + q
      composeDH(prev, k.theta.c, k.theta.s, k.alpha.c, k.alpha.s, j.a, S(j.d + q), out);
      return;
    case JointVariable::A:  // a = a_offset + q
      composeDH(prev, k.theta.c, k.theta.s, k.alpha.c, k.alpha.s, S(j.a + q), j.d, out);
      return;
    case JointVariable::Alpha: {  // α = α_offset + q
      S sa, ca;
      sinCos(S(j.alpha + q), sa, ca);
      composeDH(prev, k.theta.c, k.theta.s, ca, sa, j.a, j.d, out);
      return;
    }
    case JointVariable::Revolute:  // general form: prev · origin · Rot(axis, q)
    case JointVariable::Prismatic:  // general form: prev · origin · Trans(axis q)
      out = prev * dhTransform(j, q);
      return;
  }
}

}  // namespace detail
}  // namespace trajkit

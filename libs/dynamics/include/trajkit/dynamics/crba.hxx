#pragma once
// Definitions for crba.hpp; included only by the .cpp files that instantiate them.
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/detail/joint_geometry.hpp"

namespace trajkit {
namespace dynamics_detail {

/// A symmetric 3×3 matrix by its six entries, in scalars like V3 (joint_geometry.hpp) and for
/// the same reason.
template <class S>
struct Sym3 {
  S xx, yy, zz, xy, xz, yz;

  static Sym3 of(const Mat3T<S>& M) { return {M(0, 0), M(1, 1), M(2, 2), M(0, 1), M(0, 2), M(1, 2)}; }
  Mat3T<S> full() const {
    Mat3T<S> M;
    M << xx, xy, xz, xy, yy, yz, xz, yz, zz;
    return M;
  }
  template <class B>
  V3<S> operator*(const V3<B>& v) const {
    return {xx * v.x + xy * v.y + xz * v.z, xy * v.x + yy * v.y + yz * v.z, xz * v.x + yz * v.y + zz * v.z};
  }
};

/// G M Gᵀ for the plane rotation G by (c, s) in the plane (a, b) (G_aa = G_bb = c,
/// G_ba = −G_ab = s) of a symmetric M; ak, bk: the entries of the third row.
template <class S>
inline void planeRotateSymmetric(S& aa, S& bb, S& ab, S& ak, S& bk, const S& c, const S& s) {
  const S cc = c * c, ss = s * s, cs = c * s, Maa = aa, Mbb = bb, Mab = ab, Mak = ak;
  aa = cc * Maa - S(2) * cs * Mab + ss * Mbb;
  bb = ss * Maa + S(2) * cs * Mab + cc * Mbb;
  ab = cs * (Maa - Mbb) + (cc - ss) * Mab;
  ak = c * Mak - s * bk;
  bk = s * Mak + c * bk;
}

/// A M Aᵀ: the symmetric M of K_i in the axes of K_{i−1}. DH joints: Rz(θ)·(Rx(α) M Rx(α)ᵀ)·Rz(θ)ᵀ
/// by two plane rotations; general joints: the full product.
template <class S>
inline Sym3<S> rotateSymmetric(const JointRotation<S>& A, Sym3<S> M) {
  if (A.A) return Sym3<S>::of(*A.A * M.full() * A.A->transpose());
  planeRotateSymmetric(M.yy, M.zz, M.yz, M.xy, M.xz, A.ca, A.sa);  // Rx(α): plane (y, z)
  planeRotateSymmetric(M.xx, M.yy, M.xy, M.xz, M.yz, A.ct, A.st);  // Rz(θ): plane (x, y)
  return M;
}

/// Inertia about O_i of link i: I_c + m S(c), S(x) = [x×]ᵀ[x×] = |x|²1 − x xᵀ   (3.1), (3.7)
template <class S>
inline Sym3<S> inertiaAboutOrigin(const LinkInertia& L) {
  const S m(L.mass), x(L.com[0]), y(L.com[1]), z(L.com[2]);
  const Mat3& I = L.inertia;
  return {S(I(0, 0)) + m * (y * y + z * z), S(I(1, 1)) + m * (x * x + z * z), S(I(2, 2)) + m * (x * x + y * y),
          S(I(0, 1)) - m * x * y,           S(I(0, 2)) - m * x * z,           S(I(1, 2)) - m * y * z};
}

template <class S>
void crbaKernel(const Robot& robot, const VecXT<S>& q, DynamicsWorkspaceT<S>& ws, MatXT<S>& H,
                const DynamicsOptions& opt) {
  const int n = robot.dof();
  refreshJointConstants(robot, ws.joint);
  for (int i = 0; i < n; ++i) localTransform(robot.joints[i], ws.joint[i], q[i], ws.R[i], ws.ps[i]);
  // Composite body i..m about O_i in K_i as (mass, first moment, inertia about O_i): linear in
  // the parameters, no division by the mass. Carried in locals from one link to the next; the
  // workspace copies are for the caller only.
  S m(0);
  V3<S> h{S(0), S(0), S(0)};
  Sym3<S> I{S(0), S(0), S(0), S(0), S(0), S(0)};
  for (int i = n - 1; i >= 0; --i) {
    const LinkInertia& L = robot.links[i];
    Sym3<S> Ii = inertiaAboutOrigin<S>(L);
    V3<S> hi = V3<S>::of(Vec3(L.mass * L.com));
    if (i + 1 < n) {
      // shift composite i+1 from K_{i+1} into K_i: p = p_{i,i+1} in K_i, h_R = A h. With
      // g = m p + h_R, the parallel-axis terms of (3.7) for a body of mass m and first moment
      // h_R about O_{i+1} are (p·(g + h_R)) 1 − p gᵀ − h_R pᵀ (a symmetric sum).
      const JointRotation<S> A = JointRotation<S>::stored(robot.joints[i + 1], ws.R[i + 1]);
      const V3<S> p = A.apply(V3<S>::of(ws.ps[i + 1]));
      const V3<S> hR = A.apply(h);
      const V3<S> g = m * p + hR;
      const Sym3<S> IR = rotateSymmetric(A, I);
      const S s0 = dot(p, g + hR);
      Ii.xx += IR.xx + s0 - p.x * g.x - hR.x * p.x;
      Ii.yy += IR.yy + s0 - p.y * g.y - hR.y * p.y;
      Ii.zz += IR.zz + s0 - p.z * g.z - hR.z * p.z;
      Ii.xy += IR.xy - p.x * g.y - hR.x * p.y;
      Ii.xz += IR.xz - p.x * g.z - hR.x * p.z;
      Ii.yz += IR.yz - p.y * g.z - hR.y * p.z;
      hi = hi + g;
      m += S(L.mass);
    } else {
      m = S(L.mass);
    }
    h = hi;
    I = Ii;
    ws.cm[i] = m;
    ws.ch[i] = h.eigen();
    ws.cI[i] = I.full();
    // Column i: momentum (f, n) of the composite moving with the unit twist (t, d) of joint i.
    const JointConstants& c = ws.joint[i];
    const V3<double> t = V3<double>::of(c.t), d = V3<double>::of(c.d);
    V3<S> f = m * d + cross(t, h);
    V3<S> nm = I * t + cross(h, d);
    H(i, i) = dot(t, nm) + dot(d, f);
    if (hasArmature(opt)) {
      const Actuator& act = robot.actuators[i];
      H(i, i) += S(act.Jm * act.G * act.G);                          // (3.131) j = i
      if (hasRotorCouplings(opt))
        nm = nm + S(act.Jm * act.G) * V3<double>::of(c.axis);        // rotor momentum on link i−1
    }
    for (int j = i - 1; j >= 0; --j) {
      const JointRotation<S> A = JointRotation<S>::stored(robot.joints[j + 1], ws.R[j + 1]);
      nm = A.apply(nm + cross(V3<S>::of(ws.ps[j + 1]), f));
      f = A.apply(f);
      const JointConstants& cj = ws.joint[j];
      H(i, j) = dot(V3<double>::of(cj.t), nm) + dot(V3<double>::of(cj.d), f);
      H(j, i) = H(i, j);
    }
  }
}

}  // namespace dynamics_detail

template <class S>
void crba(const Robot& robot, const VecXT<S>& q, DynamicsWorkspaceT<S>& ws, MatXT<S>& H,
          const DynamicsOptions& options) {
  using namespace dynamics_detail;
  checkRobot(robot);
  checkVector(robot, q, "q");
  ws.resize(robot.dof());
  if (H.rows() != robot.dof() || H.cols() != robot.dof()) H.resize(robot.dof(), robot.dof());
  crbaKernel(robot, q, ws, H, options);
}

template <class S>
MatXT<S> crba(const Robot& robot, const VecXT<S>& q, const DynamicsOptions& options) {
  DynamicsWorkspaceT<S> ws(robot);
  MatXT<S> H(robot.dof(), robot.dof());
  crba(robot, q, ws, H, options);
  return H;
}

}  // namespace trajkit

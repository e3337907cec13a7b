#pragma once
// Definitions for crba.hpp; included only by the .cpp files that instantiate them.
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/detail/joint_geometry.hpp"

namespace trajkit {
namespace dynamics_detail {

/// S(x) = [x×]ᵀ[x×] = |x|²I − x xᵀ   (3.1)
template <class S>
inline Mat3T<S> crossGram(const Vec3T<S>& x) {
  return Mat3T<S>::Identity() * x.squaredNorm() - x * x.transpose();
}

template <class S>
void crbaKernel(const Robot& robot, const VecXT<S>& q, DynamicsWorkspaceT<S>& ws, MatXT<S>& H,
                const DynamicsOptions& opt) {
  const int n = robot.dof();
  refreshJointConstants(robot, ws.joint);
  for (int i = 0; i < n; ++i) localTransform(robot.joints[i], ws.joint[i], q[i], ws.R[i], ws.ps[i]);
  for (int i = n - 1; i >= 0; --i) {
    // Composite body i..m about O_i in K_i as (mass, first moment, inertia about O_i): linear in
    // the parameters, no division by the mass. Link inertia about O_i by (3.7).
    const LinkInertia& L = robot.links[i];
    const Vec3T<S> com = L.com.template cast<S>();
    S& m = ws.cm[i];
    Vec3T<S>& h = ws.ch[i];
    Mat3T<S>& I = ws.cI[i];
    m = S(L.mass);
    h = m * com;
    I = L.inertia.template cast<S>() + m * crossGram(com);
    if (i + 1 < n) {
      // shift composite i+1 from K_{i+1} into K_i: p = p_{i,i+1} in K_i, h_R = A h
      const Mat3T<S>& R = ws.R[i + 1];
      const Vec3T<S> p = R * ws.ps[i + 1];
      const Vec3T<S> hR = R * ws.ch[i + 1];
      const S& mc = ws.cm[i + 1];
      m += mc;
      h += hR + mc * p;
      I += R * ws.cI[i + 1] * R.transpose() + mc * crossGram(p) +
           Mat3T<S>::Identity() * (S(2) * p.dot(hR)) - p * hR.transpose() - hR * p.transpose();
    }
    // Column i: momentum (f, n) of the composite moving with the unit twist (t, d) of joint i.
    const JointConstants& c = ws.joint[i];
    const Vec3T<S> t = c.t.template cast<S>(), d = c.d.template cast<S>();
    Vec3T<S> f = m * d + t.cross(h);
    Vec3T<S> nm = I * t + h.cross(d);
    H(i, i) = t.dot(nm) + d.dot(f);
    if (hasArmature(opt)) {
      const Actuator& act = robot.actuators[i];
      H(i, i) += S(act.Jm * act.G * act.G);                         // (3.131) j = i
      if (hasRotorCouplings(opt))
        nm += S(act.Jm * act.G) * c.axis.template cast<S>();         // rotor momentum on link i−1
    }
    for (int j = i - 1; j >= 0; --j) {
      const Mat3T<S>& R = ws.R[j + 1];
      nm = R * (nm + ws.ps[j + 1].cross(f));
      f = R * f;
      const JointConstants& cj = ws.joint[j];
      H(i, j) = cj.t.template cast<S>().dot(nm) + cj.d.template cast<S>().dot(f);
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

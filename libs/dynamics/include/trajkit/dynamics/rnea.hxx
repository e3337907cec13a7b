#pragma once
// Definitions for rnea.hpp; included only by the .cpp files that instantiate them.
#include "trajkit/dynamics/detail/joint_geometry.hpp"
#include "trajkit/dynamics/rnea.hpp"

namespace trajkit {
namespace dynamics_detail {

/// The kernel, without argument checks. Everything of link i is in K_i, moments about O_i.
template <class S>
void rneaKernel(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd, const VecXT<S>& qdd,
                DynamicsWorkspaceT<S>& ws, VecXT<S>& tau, const DynamicsOptions& opt) {
  const int n = robot.dof();
  refreshJointConstants(robot, ws.joint);
  // Forward pass (2.118)–(2.121); ⁰a_0 = −g folds gravity into the accelerations (§5.7).
  const V3<S> zero{S(0), S(0), S(0)};
  V3<S> wp = zero, ep = zero, ap = opt.gravity ? V3<S>::of(-gravityInK0(robot)) : zero;
  for (int i = 0; i < n; ++i) {
    const JointConstants& c = ws.joint[i];
    const JointRotation<S> A = localTransform(robot.joints[i], c, q[i], ws.R[i], ws.ps[i]);
    const V3<S> ps = V3<S>::of(ws.ps[i]);
    const V3<double> t = V3<double>::of(c.t), d = V3<double>::of(c.d);
    const V3<S> wr = A.inverse(wp), er = A.inverse(ep);  // parent's ω, ε in K_i
    const V3<S> tq = t * qd[i], dq = d * qd[i];
    const V3<S> w = wr + tq;
    const V3<S> e = er + t * qdd[i] + cross(w, tq);
    // 2 ω × d q̇ − t q̇ × d q̇ of (2.121) as one cross product
    ap = A.inverse(ap) + cross(er, ps) + cross(wr, cross(wr, ps)) + cross(S(2) * w - tq, dq) + d * qdd[i];
    ws.a[i] = ap.eigen();
    ws.w[i] = w.eigen();
    ws.wd[i] = e.eigen();
    wp = w;
    ep = e;
  }
  // Backward pass: f_i, n_i exerted on link i by link i−1; τ_i = t·n_i + d·f_i.
  V3<S> fc = zero, nc = zero;  // child's f, n + rotor moment, in K_{i+1}
  for (int i = n - 1; i >= 0; --i) {
    const JointConstants& c = ws.joint[i];
    const LinkInertia& L = robot.links[i];
    const V3<double> com = V3<double>::of(L.com);
    const V3<S> w = V3<S>::of(ws.w[i]), e = V3<S>::of(ws.wd[i]);
    const V3<S> ac = V3<S>::of(ws.a[i]) + cross(e, com) + cross(w, cross(w, com));  // (B.26)
    const V3<S> F = L.mass * ac;
    V3<S> f = F, m = cross(com, F) + mul(L.inertia, e) + cross(w, mul(L.inertia, w));
    if (i + 1 < n) {
      const JointRotation<S> Ac = JointRotation<S>::stored(robot.joints[i + 1], ws.R[i + 1]);
      f = f + Ac.apply(fc);
      m = m + Ac.apply(nc + cross(V3<S>::of(ws.ps[i + 1]), fc));
    }
    S ti = dot(V3<double>::of(c.t), m) + dot(V3<double>::of(c.d), f);
    nc = m;
    fc = f;
    if (hasArmature(opt)) {
      // Rotor of joint i (on link i−1, spinning at G q̇_i about the joint axis):
      //   joint i: K_R ν² q̈_i (reflected) + K_R ν⟨t_R, ε_{i−1}⟩ (full)     (3.126), (3.128)
      //   links before (full): reaction moment K_R ν (q̈_i t_R + ω_{i−1} × t_R q̇_i)   (3.124), (3.125)
      const Actuator& act = robot.actuators[i];
      if (hasRotorCouplings(opt)) {
        const V3<double> ax = V3<double>::of(c.axis);
        const S JG(act.Jm * act.G);
        ti += JG * (dot(ax, e) - S(c.kappa) * qdd[i]) + S(act.Jm * act.G * act.G) * qdd[i];
        nc = nc + JG * (ax * qdd[i] + cross(w, ax) * qd[i]);
      } else {
        ti += S(act.Jm * act.G * act.G) * qdd[i];
      }
    }
    if (opt.friction) ti += frictionTorque(robot.actuators[i], qd[i]);
    tau[i] = ti;
  }
}

}  // namespace dynamics_detail

template <class S>
void rnea(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd, const VecXT<S>& qdd,
          DynamicsWorkspaceT<S>& ws, VecXT<S>& tau, const DynamicsOptions& options) {
  using namespace dynamics_detail;
  checkRobot(robot);
  checkVector(robot, q, "q");
  checkVector(robot, qd, "qd");
  checkVector(robot, qdd, "qdd");
  ws.resize(robot.dof());
  tau.resize(robot.dof());
  rneaKernel(robot, q, qd, qdd, ws, tau, options);
}

template <class S>
VecXT<S> rnea(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd, const VecXT<S>& qdd,
              const DynamicsOptions& options) {
  DynamicsWorkspaceT<S> ws(robot);
  VecXT<S> tau(robot.dof());
  rnea(robot, q, qd, qdd, ws, tau, options);
  return tau;
}

template <class S>
void nonLinearEffects(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd,
                      DynamicsWorkspaceT<S>& ws, VecXT<S>& h, const DynamicsOptions& options) {
  using namespace dynamics_detail;
  checkRobot(robot);
  checkVector(robot, q, "q");
  checkVector(robot, qd, "qd");
  ws.resize(robot.dof());
  h.resize(robot.dof());
  rneaKernel(robot, q, qd, ws.zero, ws, h, options);
}

template <class S>
VecXT<S> nonLinearEffects(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd,
                          const DynamicsOptions& options) {
  DynamicsWorkspaceT<S> ws(robot);
  VecXT<S> h(robot.dof());
  nonLinearEffects(robot, q, qd, ws, h, options);
  return h;
}

template <class S>
void computeGravity(const Robot& robot, const VecXT<S>& q, DynamicsWorkspaceT<S>& ws, VecXT<S>& g) {
  using namespace dynamics_detail;
  checkRobot(robot);
  checkVector(robot, q, "q");
  ws.resize(robot.dof());
  g.resize(robot.dof());
  rneaKernel(robot, q, ws.zero, ws.zero, ws, g, DynamicsOptions{true, Armature::none, false});
}

template <class S>
VecXT<S> computeGravity(const Robot& robot, const VecXT<S>& q) {
  DynamicsWorkspaceT<S> ws(robot);
  VecXT<S> g(robot.dof());
  computeGravity(robot, q, ws, g);
  return g;
}

template <class S>
VecXT<S> frictionTorques(const Robot& robot, const VecXT<S>& qd) {
  using namespace dynamics_detail;
  checkRobot(robot);
  checkVector(robot, qd, "qd");
  VecXT<S> tf(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) tf[i] = frictionTorque(robot.actuators[i], qd[i]);
  return tf;
}

}  // namespace trajkit

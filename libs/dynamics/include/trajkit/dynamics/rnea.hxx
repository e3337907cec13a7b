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
  Vec3T<S> wp = Vec3T<S>::Zero(), ep = Vec3T<S>::Zero();
  Vec3T<S> ap = opt.gravity ? Vec3T<S>((-gravityInK0(robot)).template cast<S>()) : Vec3T<S>::Zero();
  for (int i = 0; i < n; ++i) {
    const JointConstants& c = ws.joint[i];
    Mat3T<S>& R = ws.R[i];
    Vec3T<S>& ps = ws.ps[i];
    localTransform(robot.joints[i], c, q[i], R, ps);
    const Vec3T<S> t = c.t.template cast<S>(), d = c.d.template cast<S>();
    const Vec3T<S> wr = R.transpose() * wp, er = R.transpose() * ep;  // parent's ω, ε in K_i
    const Vec3T<S> tq = t * qd[i], dq = d * qd[i];
    const Vec3T<S> w = wr + tq;
    const Vec3T<S> e = er + t * qdd[i] + w.cross(tq);
    ws.a[i] = R.transpose() * ap + er.cross(ps) + wr.cross(wr.cross(ps)) + S(2) * w.cross(dq) -
              tq.cross(dq) + d * qdd[i];
    ws.w[i] = w;
    ws.wd[i] = e;
    wp = w;
    ep = e;
    ap = ws.a[i];
  }
  // Backward pass: f_i, n_i exerted on link i by link i−1; τ_i = t·n_i + d·f_i.
  Vec3T<S> fc = Vec3T<S>::Zero(), nc = Vec3T<S>::Zero();  // child's f, n + rotor moment, in K_{i+1}
  for (int i = n - 1; i >= 0; --i) {
    const JointConstants& c = ws.joint[i];
    const LinkInertia& L = robot.links[i];
    const Vec3T<S> com = L.com.template cast<S>();
    const Mat3T<S> Ic = L.inertia.template cast<S>();
    const Vec3T<S>& w = ws.w[i];
    const Vec3T<S>& e = ws.wd[i];
    const Vec3T<S> ac = ws.a[i] + e.cross(com) + w.cross(w.cross(com));  // (B.26)
    const Vec3T<S> F = S(L.mass) * ac;
    Vec3T<S> f = F, m = com.cross(F) + Ic * e + w.cross(Ic * w);
    if (i + 1 < n) {
      const Mat3T<S>& Rc = ws.R[i + 1];
      f += Rc * fc;
      m += Rc * (nc + ws.ps[i + 1].cross(fc));
    }
    S ti = c.t.template cast<S>().dot(m) + c.d.template cast<S>().dot(f);
    nc = m;
    fc = f;
    if (hasArmature(opt)) {
      // Rotor of joint i (on link i−1, spinning at G q̇_i about the joint axis):
      //   joint i: K_R ν² q̈_i (reflected) + K_R ν⟨t_R, ε_{i−1}⟩ (full)     (3.126), (3.128)
      //   links before (full): reaction moment K_R ν (q̈_i t_R + ω_{i−1} × t_R q̇_i)   (3.124), (3.125)
      const Actuator& act = robot.actuators[i];
      if (hasRotorCouplings(opt)) {
        const Vec3T<S> ax = c.axis.template cast<S>();
        const S JG(act.Jm * act.G);
        ti += JG * (ax.dot(e) - S(c.kappa) * qdd[i]) + S(act.Jm * act.G * act.G) * qdd[i];
        nc += JG * (ax * qdd[i] + w.cross(ax) * qd[i]);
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

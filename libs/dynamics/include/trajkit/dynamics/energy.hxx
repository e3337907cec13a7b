#pragma once
// Definitions for energy.hpp; included only by the .cpp files that instantiate them.
#include "trajkit/dynamics/detail/joint_geometry.hpp"
#include "trajkit/dynamics/energy.hpp"

namespace trajkit {

template <class S>
S kineticEnergy(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd, const DynamicsOptions& options) {
  using namespace dynamics_detail;
  checkRobot(robot);
  checkVector(robot, q, "q");
  checkVector(robot, qd, "qd");
  std::vector<JointConstants> jc(robot.dof());
  refreshJointConstants(robot, jc);
  Vec3T<S> wp = Vec3T<S>::Zero(), vp = Vec3T<S>::Zero();  // ω and velocity of O_{i−1}, in K_{i−1}
  S K(0);
  Mat3T<S> R;
  Vec3T<S> ps;
  for (int i = 0; i < robot.dof(); ++i) {
    const JointConstants& c = jc[i];
    localTransform(robot.joints[i], c, q[i], R, ps);
    const Vec3T<S> wr = R.transpose() * wp;
    const Vec3T<S> w = wr + c.t.template cast<S>() * qd[i];                          // (2.119)
    const Vec3T<S> v = R.transpose() * vp + wr.cross(ps) + c.d.template cast<S>() * qd[i];
    const LinkInertia& L = robot.links[i];
    const Vec3T<S> com = L.com.template cast<S>();
    const Vec3T<S> vc = v + w.cross(com);                                           // (B.25)
    K += S(0.5 * L.mass) * vc.squaredNorm() + S(0.5) * w.dot(L.inertia.template cast<S>() * w);
    if (hasArmature(options)) {
      const Actuator& act = robot.actuators[i];
      if (hasRotorCouplings(options))
        K += S(act.Jm * act.G) * qd[i] * c.axis.template cast<S>().dot(wr) +
             S(0.5 * act.Jm * act.G * act.G) * qd[i] * qd[i];
      else
        K += S(0.5 * act.Jm * act.G * act.G) * qd[i] * qd[i];
    }
    wp = w;
    vp = v;
  }
  return K;
}

template <class S>
S potentialEnergy(const Robot& robot, const VecXT<S>& q, const DynamicsOptions& options) {
  using namespace dynamics_detail;
  checkRobot(robot);
  checkVector(robot, q, "q");
  if (!options.gravity) return S(0);
  std::vector<JointConstants> jc(robot.dof());
  refreshJointConstants(robot, jc);
  Mat3T<S> A = robot.base.R.template cast<S>(), R;
  Vec3T<S> p = robot.base.p.template cast<S>(), ps;
  const Vec3T<S> g = robot.gravity.template cast<S>();
  S P(0);
  for (int i = 0; i < robot.dof(); ++i) {
    localTransform(robot.joints[i], jc[i], q[i], R, ps);
    p += A * (R * ps);  // p_{i−1,i} = A_{i−1,i} p*_i
    A = A * R;
    const LinkInertia& L = robot.links[i];
    P -= S(L.mass) * g.dot(A * L.com.template cast<S>() + p);  // (3.41)
  }
  return P;
}

}  // namespace trajkit

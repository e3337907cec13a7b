#pragma once
// Definitions for regressor.hpp; included only by the .cpp files that instantiate them.
#include "trajkit/dynamics/detail/joint_geometry.hpp"
#include "trajkit/dynamics/regressor.hpp"
#include "trajkit/core/rotation.hpp"

namespace trajkit {

template <class S>
void regressor(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd, const VecXT<S>& qdd,
               DynamicsWorkspaceT<S>& ws, MatXT<S>& Y, const DynamicsOptions& opt) {
  using namespace dynamics_detail;
  checkRobot(robot);
  checkVector(robot, q, "q");
  checkVector(robot, qd, "qd");
  checkVector(robot, qdd, "qdd");
  const int n = robot.dof();
  ws.resize(n);
  Y.setZero(n, parameterCount(robot));
  refreshJointConstants(robot, ws.joint);
  // Kinematics exactly as in rnea (2.118)–(2.121), ⁰a_0 = −g.
  Vec3T<S> wp = Vec3T<S>::Zero(), ep = Vec3T<S>::Zero();
  Vec3T<S> ap = opt.gravity ? Vec3T<S>((-gravityInK0(robot)).template cast<S>()) : Vec3T<S>::Zero();
  for (int i = 0; i < n; ++i) {
    const JointConstants& c = ws.joint[i];
    localTransform(robot.joints[i], c, q[i], ws.R[i], ws.ps[i]);
    const Mat3T<S>& R = ws.R[i];
    const Vec3T<S>& ps = ws.ps[i];
    const Vec3T<S> t = c.t.template cast<S>(), d = c.d.template cast<S>();
    const Vec3T<S> wr = R.transpose() * wp, er = R.transpose() * ep;
    const Vec3T<S> tq = t * qd[i], dq = d * qd[i];
    ws.w[i] = wr + tq;
    ws.wd[i] = er + t * qdd[i] + ws.w[i].cross(tq);
    ws.a[i] = R.transpose() * ap + er.cross(ps) + wr.cross(wr.cross(ps)) + S(2) * ws.w[i].cross(dq) -
              tq.cross(dq) + d * qdd[i];
    wp = ws.w[i];
    ep = ws.wd[i];
    ap = ws.a[i];
  }
  using Mat6x10 = Eigen::Matrix<S, 6, 10>;
  for (int s = 0; s < n; ++s) {
    // Wrench of link s on its own, linear in p_s   (3.32):
    //   f = m a + ε×(m r) + ω×(ω×(m r)),   n = I ε + ω×(I ω) + (m r)×a   (about O_s, in K_s)
    const Vec3T<S>& w = ws.w[s];
    const Vec3T<S>& e = ws.wd[s];
    const Vec3T<S>& a = ws.a[s];
    Mat6x10 W = Mat6x10::Zero();
    W.template block<3, 1>(0, 0) = a;
    W.template block<3, 3>(0, 1) = skew(e) + skew(w) * skew(w);
    W.template block<3, 3>(3, 1) = -skew(a);
    // I ε + ω × I ω for the six symmetric basis matrices xx, xy, xz, yy, yz, zz
    static constexpr int rows[6] = {0, 0, 0, 1, 1, 2}, cols[6] = {0, 1, 2, 1, 2, 2};
    for (int k = 0; k < 6; ++k) {
      Mat3T<S> E = Mat3T<S>::Zero();
      E(rows[k], cols[k]) = S(1);
      E(cols[k], rows[k]) = S(1);
      W.template block<3, 1>(3, 4 + k) = E * e + w.cross(E * w);
    }
    // Transmit to joints s, s−1, ..., 1: τ_j = d_j·f + t_j·n (in K_j), then shift to K_{j−1}.
    for (int j = s; j >= 0; --j) {
      const JointConstants& cj = ws.joint[j];
      Y.row(j).segment(10 * s, 10) = cj.d.template cast<S>().transpose() * W.template topRows<3>() +
                                     cj.t.template cast<S>().transpose() * W.template bottomRows<3>();
      if (j == 0) break;
      const Mat3T<S>& R = ws.R[j];
      W.template bottomRows<3>() = R * (W.template bottomRows<3>() + skew(ws.ps[j]) * W.template topRows<3>());
      W.template topRows<3>() = R * W.template topRows<3>();
    }
  }
  const int base = kLinkParameterCount * n;
  for (int i = 0; i < n; ++i) {
    const JointConstants& c = ws.joint[i];
    const Actuator& act = robot.actuators[i];
    const int col = base + kActuatorParameterCount * i;
    if (hasArmature(opt)) {  // rotor terms per unit Jm: (3.124)–(3.128)
      Y(i, col) = S(act.G * act.G) * qdd[i];
      if (hasRotorCouplings(opt)) {
        const Vec3T<S> ax = c.axis.template cast<S>();
        Y(i, col) += S(act.G) * (ax.dot(ws.wd[i]) - S(c.kappa) * qdd[i]);
        Vec3T<S> m = S(act.G) * (ax * qdd[i] + ws.w[i].cross(ax) * qd[i]);  // moment on link i−1, in K_i
        for (int j = i - 1; j >= 0; --j) {
          m = ws.R[j + 1] * m;
          Y(j, col) += ws.joint[j].t.template cast<S>().dot(m);
        }
      }
    }
    if (opt.friction) {
      Y(i, col + 1) = S(act.G * act.G) * qd[i];
      if (inCoulombBand(act, qd[i])) {  // regularised: |G|·w⁺, |G|·w⁻ (friction.hpp), still linear in Tc
        const CoulombWeights<S> cw = coulombWeights(act, qd[i]);
        Y(i, col + 2) = S(std::abs(act.G)) * cw.pos;
        Y(i, col + 3) = S(std::abs(act.G)) * cw.neg;
      } else {
        if (qd[i] > S(0)) Y(i, col + 2) = S(std::abs(act.G));
        if (qd[i] < S(0)) Y(i, col + 3) = S(std::abs(act.G));
      }
    }
  }
}

template <class S>
MatXT<S> regressor(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd, const VecXT<S>& qdd,
                   const DynamicsOptions& options) {
  DynamicsWorkspaceT<S> ws(robot);
  MatXT<S> Y;
  regressor(robot, q, qd, qdd, ws, Y, options);
  return Y;
}

}  // namespace trajkit

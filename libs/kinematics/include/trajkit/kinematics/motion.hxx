#pragma once
// Definitions of motion.hpp; included by src/motion.cpp (explicit instantiation for double).
#include "trajkit/core/error.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/jacobian.hxx"
#include "trajkit/kinematics/motion.hpp"
#include "trajkit/kinematics/partial_velocities.hxx"

namespace trajkit {
namespace detail {

template <class S>
void checkMotionInputs(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd, const VecXT<S>* qdd) {
  checkJointVector(robot, q.size());
  checkJointVector(robot, qd.size());
  if (qdd) checkJointVector(robot, qdd->size());
}

/// The constant-per-instant quantities of joint i in the recursion of §9: A_{i−1,i}⁻¹, p_{i−1,i},
/// ^i t_{i−1} and ^i d_{i−1} (2.8), (2.9), §3.4.
template <class S>
struct JointStepT {
  Mat3T<S> At;
  Vec3T<S> p, ti, di;
};

template <class S>
JointStepT<S> jointStep(const DHJoint& joint, const S& q) {
  const FrameT<S> T = dhTransform(joint, q);  // T_{i−1,i}: A, p
  const JointAxisT<S> axis = jointAxis(joint, T);
  JointStepT<S> st;
  st.At = T.R.transpose();  // A_{i−1,i}⁻¹
  st.p = T.p;
  // ^i t_{i−1} = A⁻¹ κ t_{i−1},  ^i d_{i−1} = A⁻¹{(1−κ) t + κ t × (p − point)}   (2.8), (2.9), §3.4
  st.ti = axis.revolute ? Vec3T<S>(st.At * axis.t) : Vec3T<S>(Vec3T<S>::Zero());
  st.di = st.At * jointPointVelocity(axis, st.p);
  return st;
}

/// Motion of link i from that of link i−1 (2.118)–(2.121).
template <class S>
void propagateLinkMotion(const JointStepT<S>& st, const LinkMotionT<S>& prev, const S& qdi, const S& qddi,
                         LinkMotionT<S>& cur) {
  const Mat3T<S>& At = st.At;
  const Vec3T<S>&p = st.p, &ti = st.ti, &di = st.di;
  cur.omega = At * prev.omega + ti * qdi;                                                    // (2.118), (2.124)
  cur.epsilon = At * prev.epsilon + ti * qddi + cur.omega.cross(ti * qdi);                   // (2.119)
  cur.v = At * (prev.v + prev.omega.cross(p)) + di * qdi;                                    // (2.120)
  cur.a = At * (prev.a + prev.epsilon.cross(p) + prev.omega.cross(prev.omega.cross(p))) +
          S(2) * cur.omega.cross(di * qdi) - (ti * qdi).cross(di * qdi) + di * qddi;         // (2.121)
}

}  // namespace detail

template <class S>
RecursiveKinematicsT<S> recursiveKinematics(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd,
                                            const VecXT<S>& qdd, const Vec3T<S>& base_acceleration) {
  detail::checkMotionInputs(robot, q, qd, &qdd);
  const int m = robot.dof();
  RecursiveKinematicsT<S> r;
  r.link.assign(m + 1, LinkMotionT<S>());
  r.Gamma.assign(m + 1, Mat3XT<S>::Zero(3, m));
  r.Omega.assign(m + 1, Mat3XT<S>::Zero(3, m));
  r.Phi.assign(m + 1, Vec3T<S>::Zero());
  r.Theta.assign(m + 1, Vec3T<S>::Zero());
  r.link[0].a = base_acceleration;  // fixed base; ^0a_0 optional (e.g. −g)
  r.Theta[0] = base_acceleration;   // so that ^0a_0 = Ω_0 q̈ + Θ_0 holds too
  for (int i = 1; i <= m; ++i) {
    const detail::JointStepT<S> st = detail::jointStep(robot.joints[i - 1], q[i - 1]);
    const Mat3T<S>& At = st.At;
    const Vec3T<S>&p = st.p, &ti = st.ti, &di = st.di;
    const LinkMotionT<S>& prev = r.link[i - 1];
    LinkMotionT<S>& cur = r.link[i];
    const S qdi = qd[i - 1];
    detail::propagateLinkMotion(st, prev, qdi, S(qdd[i - 1]), cur);  // (2.118)–(2.121)

    for (int j = 0; j < i - 1; ++j) {
      const Vec3T<S> g = r.Gamma[i - 1].col(j);
      r.Gamma[i].col(j) = At * g;                                                              // (2.122)
      r.Omega[i].col(j) = At * (Vec3T<S>(r.Omega[i - 1].col(j)) + g.cross(p));                 // (2.126)
    }
    r.Gamma[i].col(i - 1) = ti;                                                                // (2.123)
    r.Omega[i].col(i - 1) = di;                                                                // (2.127)
    r.Phi[i] = At * r.Phi[i - 1] + cur.omega.cross(ti * qdi);                                  // (2.125)
    r.Theta[i] = At * (r.Theta[i - 1] + r.Phi[i - 1].cross(p) + prev.omega.cross(prev.omega.cross(p))) +
                 S(2) * cur.omega.cross(di * qdi) - (ti * qdi).cross(di * qdi);                // (2.128)
  }
  return r;
}

template <class S>
LinkMotionT<S> directKinematics(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd, const VecXT<S>& qdd,
                                int i) {
  detail::checkMotionInputs(robot, q, qd, &qdd);
  if (i < 0) i = robot.dof();
  if (i < 1 || i > robot.dof()) throwBadInput("directKinematics: link index " + std::to_string(i) + " out of 1..m");
  const PartialVelocitiesT<S> pv = partialVelocities(robot, q, i);  // ^i t_{j−1}, ^i d_{j−1}
  LinkMotionT<S> out;
  Vec3T<S> omega_before = Vec3T<S>::Zero();  // Σ_{k<j} ^i t_{k−1} q̇_k
  for (int j = 0; j < i; ++j) {
    const Vec3T<S> t = pv.t.col(j), d = pv.d.col(j);
    out.omega += t * qd[j];                                 // (2.135)
    out.v += d * qd[j];                                     // (2.136)
    out.epsilon += t * qdd[j] + omega_before.cross(t * qd[j]);  // (2.137)
    Vec3T<S> later = Vec3T<S>::Zero();                      // Σ_{k>j} ^i d_{k−1} q̇_k
    for (int k = j + 1; k < i; ++k) later += pv.d.col(k) * qd[k];
    out.a += d * qdd[j] + (t * qd[j]).cross(d * qd[j] + S(2) * later);  // (2.138)
    omega_before += t * qd[j];
  }
  return out;
}

template <class S>
void computeJacobianDot(const Robot& robot, JacobianDotDataT<S>& data, const JointRef<S>& q, const JointRef<S>& qd,
                        Mat6XT<S>& Jd) {
  checkJointVector(robot, q.size());
  checkJointVector(robot, qd.size());
  const int m = robot.dof();
  if (static_cast<int>(data.axes.size()) != m) data.resize(m);
  // ^0J_m, leaving T_{0,i} in data.kin.oMi.
  computeJacobian(robot, data.kin, q, JacobianFrame::Reference, data.kin.J);
  const std::vector<FrameT<S>>& T = data.kin.oMi;
  // Axis u_j and a point o_j on it in K_0 (§3.4); both are fixed in link j−1.
  std::vector<JointAxisT<S>>& ax = data.axes;
  for (int j = 0; j < m; ++j) {
    const JointAxisT<S> local = jointAxis(robot.joints[j], dhTransform(robot.joints[j], S(q[j])));
    ax[j] = {T[j].R * local.t, T[j] * local.point, local.revolute};
  }
  const Vec3T<S> vm = data.kin.J.template topRows<3>() * qd;  // velocity of O_m
  const Vec3T<S>& pm = T[m].p;
  Jd.setZero(6, m);
  Vec3T<S> omega = Vec3T<S>::Zero();  // ω_{j−1} of link j−1 in K_0
  for (int j = 0; j < m; ++j) {
    const JointAxisT<S>& a = ax[j];
    // Velocity of the point o_j (fixed in link j−1): Σ_{k<j} [κ u_k × (o_j − o_k) + (1−κ) u_k] q̇_k
    Vec3T<S> vo = Vec3T<S>::Zero();
    for (int k = 0; k < j; ++k) vo += jointPointVelocity(ax[k], a.point) * qd[k];
    const Vec3T<S> ud = omega.cross(a.t);  // u̇_j = ω_{j−1} × u_j
    if (a.revolute) {
      Jd.col(j) << ud.cross(pm - a.point) + a.t.cross(vm - vo), ud;  // d/dt [u × (p_m − o); u]
    } else {
      Jd.col(j) << ud, Vec3T<S>::Zero();  // d/dt [u; 0]
    }
    if (a.revolute) omega += a.t * qd[j];
  }
}

template <class S>
Mat6XT<S> jacobianDot(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd) {
  detail::checkMotionInputs<S>(robot, q, qd, nullptr);
  JacobianDotDataT<S> data(robot);
  Mat6XT<S> Jd(6, robot.dof());
  computeJacobianDot(robot, data, q, qd, Jd);
  return Jd;
}

template <class S>
Vec6T<S> jacobianDotTimesQdot(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd, JacobianFrame frame) {
  detail::checkMotionInputs<S>(robot, q, qd, nullptr);
  const int m = robot.dof();
  // The link-motion part of the recursion (2.118)–(2.121) with q̈ = 0 (no Γ, Ω storage, so no
  // heap allocation): ^m quantities a = Θ_m, ε = Φ_m.
  LinkMotionT<S> fl;
  for (int i = 1; i <= m; ++i) {
    const LinkMotionT<S> prev = fl;
    detail::propagateLinkMotion(detail::jointStep(robot.joints[i - 1], q[i - 1]), prev, qd[i - 1], S(0), fl);
  }
  const FrameT<S> T0m = flangeFrame(robot, q);
  Vec6T<S> out;
  switch (frame) {
    case JacobianFrame::Flange: out << fl.a, fl.epsilon; break;                          // (2.98)
    case JacobianFrame::Reference: out << T0m.R * fl.a, T0m.R * fl.epsilon; break;       // (2.99)
    case JacobianFrame::World:
    case JacobianFrame::Tool: {
      // TCP acceleration by the rigid-body rule (B.26): a_E = a_m + ε × r + ω × (ω × r), in K_m.
      const Vec3T<S> r = robot.tool.p.cast<S>();
      const Vec3T<S> aE = fl.a + fl.epsilon.cross(r) + fl.omega.cross(fl.omega.cross(r));
      const Mat3T<S> Rot = frame == JacobianFrame::World ? Mat3T<S>(robot.base.R.cast<S>() * T0m.R)
                                                         : Mat3T<S>(robot.tool.R.cast<S>().transpose());
      out << Rot * aE, Rot * fl.epsilon;
      break;
    }
  }
  return out;
}

}  // namespace trajkit

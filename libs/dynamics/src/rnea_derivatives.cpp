// Analytic derivatives of the recursive Newton–Euler inverse dynamics (rnea_derivatives.hpp).
//
// The value recursion is rneaKernel's (rnea.hxx: (2.118)–(2.121), (B.26), the rotor terms
// (3.124)–(3.128), friction §8.4). Its tangent: every 3-vector x of the recursion carries the
// 3 × 2n matrix ∂x/∂(q, q̇), with the columns of joint k interleaved (2k: ∂/∂q_k, 2k+1:
// ∂/∂q̇_k), so that in the forward pass the tangents of link i are nonzero only in the first
// 2(i+1) columns. Two identities of the local transforms carry the q-dependence:
//   ∂(A_{i−1,i}ᵀ x)/∂q_i = (A_{i−1,i}ᵀ x) × t_i   (A′ = A [t×]: rotation about t_i, fixed in K_i;
//                                                  t_i = 0 for prismatic joints)
//   ∂p*_i/∂q_i = p*_i × t_i + d_i                  (p*_i = Aᵀ p_{i−1,i}, and Aᵀ ∂p/∂q_i = d_i (2.9))
// and ∂(A x)/∂q_i = A (t_i × x) for the child-to-parent transforms of the backward pass.
#include "trajkit/dynamics/rnea_derivatives.hpp"

#include <ceres/jet.h>

#include "trajkit/core/rotation.hpp"
#include "trajkit/dynamics/crba.hxx"
#include "trajkit/dynamics/detail/joint_geometry.hpp"

namespace trajkit {
namespace {

using Tangent = RneaDerivativesWorkspace::Tangent;

/// Y.leftCols(m) = A X.leftCols(m)
inline void mul(const Mat3& A, const Tangent& X, Tangent& Y, int m) {
  for (int r = 0; r < 3; ++r)
    Y.row(r).head(m) = A(r, 0) * X.row(0).head(m) + A(r, 1) * X.row(1).head(m) + A(r, 2) * X.row(2).head(m);
}
/// Y.leftCols(m) += A X.leftCols(m)
inline void mulAdd(const Mat3& A, const Tangent& X, Tangent& Y, int m) {
  for (int r = 0; r < 3; ++r)
    Y.row(r).head(m) += A(r, 0) * X.row(0).head(m) + A(r, 1) * X.row(1).head(m) + A(r, 2) * X.row(2).head(m);
}
/// Y.leftCols(m) = Aᵀ X.leftCols(m)
inline void mulT(const Mat3& A, const Tangent& X, Tangent& Y, int m) {
  for (int r = 0; r < 3; ++r)
    Y.row(r).head(m) = A(0, r) * X.row(0).head(m) + A(1, r) * X.row(1).head(m) + A(2, r) * X.row(2).head(m);
}

}  // namespace

void RneaDerivativesWorkspace::resize(int n) {
  if (n == dof) return;
  dof = n;
  dynamics.resize(n);
  const auto un = static_cast<std::size_t>(n);
  // Zero once: the forward pass writes only the first 2(i+1) columns of link i's tangents.
  dw.assign(un, Tangent::Zero(3, 2 * n));
  de.assign(un, Tangent::Zero(3, 2 * n));
  da.assign(un, Tangent::Zero(3, 2 * n));
  for (Tangent* t : {&df, &dn, &t1, &t2}) *t = Tangent::Zero(3, 2 * n);
  row = Eigen::Matrix<double, 1, Eigen::Dynamic>::Zero(2 * n);
  tau = VecX::Zero(n);
}

void rneaDerivatives(const Robot& robot, const VecX& q, const VecX& qd, const VecX& qdd,
                     RneaDerivativesWorkspace& ws, MatX& dtau_dq, MatX& dtau_dqd, MatX& dtau_dqdd,
                     const DynamicsOptions& opt) {
  using namespace dynamics_detail;
  checkRobot(robot);
  checkVector(robot, q, "q");
  checkVector(robot, qd, "qd");
  checkVector(robot, qdd, "qdd");
  const int n = robot.dof(), M = 2 * n;
  ws.resize(n);
  if (dtau_dq.rows() != n || dtau_dq.cols() != n) dtau_dq.resize(n, n);
  if (dtau_dqd.rows() != n || dtau_dqd.cols() != n) dtau_dqd.resize(n, n);
  DynamicsWorkspace& d = ws.dynamics;
  refreshJointConstants(robot, d.joint);

  // ---- forward pass: values as rneaKernel, tangents of ω, ε, a ----
  Vec3 wp = Vec3::Zero(), ep = Vec3::Zero();
  Vec3 ap = opt.gravity ? Vec3(-gravityInK0(robot)) : Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const JointConstants& c = d.joint[i];
    Mat3& R = d.R[i];
    Vec3& ps = d.ps[i];
    localTransform(robot.joints[i], c, q[i], R, ps);
    const Vec3 &t = c.t, &dv = c.d;
    const double v = qd[i];
    const Vec3 wr = R.transpose() * wp, er = R.transpose() * ep, ar = R.transpose() * ap;
    const Vec3 tq = t * v, dq = dv * v;
    const Vec3 w = wr + tq;
    const Vec3 e = er + t * qdd[i] + w.cross(tq);
    const Vec3 a = ar + er.cross(ps) + wr.cross(wr.cross(ps)) + 2.0 * w.cross(dq) - tq.cross(dq) + dv * qdd[i];
    d.w[i] = w;
    d.wd[i] = e;
    d.a[i] = a;

    const int m = 2 * (i + 1), cq = 2 * i, cv = 2 * i + 1;
    Tangent &dW = ws.dw[i], &dE = ws.de[i], &dA = ws.da[i];
    Tangent &dWr = ws.t1, &dEr = ws.t2;
    if (i == 0) {
      dWr.leftCols(m).setZero();
      dEr.leftCols(m).setZero();
      dA.leftCols(m).setZero();
    } else {
      mulT(R, ws.dw[i - 1], dWr, m - 2);
      mulT(R, ws.de[i - 1], dEr, m - 2);
      mulT(R, ws.da[i - 1], dA, m - 2);
      dWr.col(cq).setZero(); dWr.col(cv).setZero();
      dEr.col(cq).setZero(); dEr.col(cv).setZero();
      dA.col(cq).setZero(); dA.col(cv).setZero();
    }
    dWr.col(cq) = wr.cross(t);  // rotation of the parent's ω, ε, a into the moving K_i
    dEr.col(cq) = er.cross(t);
    dA.col(cq) += ar.cross(t);
    // ω = ω_r + t q̇
    dW.leftCols(m) = dWr.leftCols(m);
    dW.col(cv) += t;
    // ε = ε_r + t q̈ + ω × t q̇
    dE.leftCols(m) = dEr.leftCols(m);
    mulAdd(Mat3(-v * skew(t)), dW, dE, m);
    dE.col(cv) += w.cross(t);
    // a = a_r + ε_r × p* + ω_r × (ω_r × p*) + 2 ω × d q̇ − t q̇ × d q̇ + d q̈
    mulAdd(Mat3(-skew(ps)), dEr, dA, m);
    mulAdd(Mat3(-(skew(wr) * skew(ps) + skew(wr.cross(ps)))), dWr, dA, m);
    mulAdd(Mat3(-2.0 * v * skew(dv)), dW, dA, m);
    const Vec3 dps = ps.cross(t) + dv;
    dA.col(cq) += er.cross(dps) + wr.cross(wr.cross(dps));
    dA.col(cv) += 2.0 * w.cross(dv) - 2.0 * v * t.cross(dv);
    wp = w;
    ep = e;
    ap = a;
  }

  // ---- backward pass: f_i, n_i (on link i by link i−1, moment about O_i) and their tangents ----
  Vec3 fc = Vec3::Zero(), nc = Vec3::Zero();  // child's f and n (+ rotor moment), in K_{i+1}
  Tangent &dfc = ws.df, &dnc = ws.dn;        // their tangents
  Tangent &dF = ws.t1, &dm = ws.t2;
  for (int i = n - 1; i >= 0; --i) {
    const JointConstants& c = d.joint[i];
    const LinkInertia& L = robot.links[i];
    const Vec3& com = L.com;
    const Mat3& Ic = L.inertia;
    const Vec3 &w = d.w[i], &e = d.wd[i];
    const int m = 2 * (i + 1);
    const Vec3 ac = d.a[i] + e.cross(com) + w.cross(w.cross(com));  // (B.26)
    const Vec3 F = L.mass * ac;
    Vec3 f = F;
    const Vec3 Iw = Ic * w;
    Vec3 mo = com.cross(F) + Ic * e + w.cross(Iw);
    // own link: ∂a_c = ∂a − [c×] ∂ε − ([ω×][c×] + [(ω×c)×]) ∂ω, ∂F = m ∂a_c,
    // ∂n = [c×] ∂F + I ∂ε + ([ω×] I − [(Iω)×]) ∂ω
    dF.leftCols(m) = L.mass * ws.da[i].leftCols(m);
    mulAdd(Mat3(-L.mass * skew(com)), ws.de[i], dF, m);
    mulAdd(Mat3(-L.mass * (skew(w) * skew(com) + skew(w.cross(com)))), ws.dw[i], dF, m);
    mul(skew(com), dF, dm, m);
    mulAdd(Ic, ws.de[i], dm, m);
    mulAdd(Mat3(skew(w) * Ic - skew(Iw)), ws.dw[i], dm, m);
    if (i + 1 < n) {
      // child through A = A_{i,i+1}(q_{i+1}): f += A f_c, n += A (n_c + p*_c × f_c)
      const Mat3& Rc = d.R[i + 1];
      const Vec3& psc = d.ps[i + 1];
      const JointConstants& cc = d.joint[i + 1];
      const Vec3 mc = nc + psc.cross(fc);
      f += Rc * fc;
      mo += Rc * mc;
      const int cq = 2 * (i + 1);
      // ∂(n_c + p*_c × f_c) = ∂n_c + [p*_c×] ∂f_c, and ∂p*_c/∂q_{i+1} × f_c
      mulAdd(skew(psc), dfc, dnc, M);
      dnc.col(cq) += (psc.cross(cc.t) + cc.d).cross(fc);
      // ∂(A x)/∂q_{i+1} = A (t_c × x)
      dfc.col(cq) += cc.t.cross(fc);
      dnc.col(cq) += cc.t.cross(mc);
      dF.rightCols(M - m).setZero();
      dm.rightCols(M - m).setZero();
      mulAdd(Rc, dfc, dF, M);
      mulAdd(Rc, dnc, dm, M);
    } else {
      dF.rightCols(M - m).setZero();
      dm.rightCols(M - m).setZero();
    }
    // τ_i = t·n_i + d·f_i
    double ti = c.t.dot(mo) + c.d.dot(f);
    ws.row.noalias() = c.t.transpose() * dm + c.d.transpose() * dF;
    nc = mo;
    fc = f;
    std::swap(dfc, dF);
    std::swap(dnc, dm);
    if (opt.armature == Armature::full) {
      // rotor of joint i: τ_i += K_R ν ⟨t_R, ε_i⟩ + ...; n_i += K_R ν (q̈ t_R + ω_i × t_R q̇)   (3.124)–(3.128)
      const Actuator& act = robot.actuators[i];
      const double JG = act.Jm * act.G;
      ti += JG * (c.axis.dot(e) - c.kappa * qdd[i]) + act.Jm * act.G * act.G * qdd[i];
      ws.row.noalias() += JG * c.axis.transpose() * ws.de[i];
      nc += JG * (c.axis * qdd[i] + w.cross(c.axis) * qd[i]);
      mulAdd(Mat3(-JG * qd[i] * skew(c.axis)), ws.dw[i], dnc, m);
      dnc.col(2 * i + 1) += JG * w.cross(c.axis);
    } else if (opt.armature == Armature::reflected) {
      const Actuator& act = robot.actuators[i];
      ti += act.Jm * act.G * act.G * qdd[i];
    }
    if (opt.friction) {
      const ceres::Jet<double, 1> fr = frictionTorque(robot.actuators[i], ceres::Jet<double, 1>(qd[i], 0));
      ti += fr.a;
      ws.row[2 * i + 1] += fr.v[0];
    }
    ws.tau[i] = ti;
    for (int k = 0; k < n; ++k) {
      dtau_dq(i, k) = ws.row[2 * k];
      dtau_dqd(i, k) = ws.row[2 * k + 1];
    }
  }
  // ∂τ/∂q̈ = H(q) (+ H^R per options.armature): τ is affine in q̈
  if (dtau_dqdd.rows() != n || dtau_dqdd.cols() != n) dtau_dqdd.resize(n, n);
  crbaKernel(robot, q, d, dtau_dqdd, opt);
}

}  // namespace trajkit

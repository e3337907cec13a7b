#include "trajkit/control/force_control.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "trajkit/control/gain_checks.hpp"
#include "trajkit/core/axis_angle.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/rnea.hpp"

namespace trajkit {

Vec3 environmentForce(const std::vector<ContactPlane>& planes, const Vec3& p, const Vec3& v) {
  Vec3 f = Vec3::Zero();
  for (const ContactPlane& c : planes) {
    const double delta = c.normal.dot(p - c.point);  // penetration (§1.5)
    if (delta <= 0) continue;
    const double push = std::max(0.0, c.stiffness * delta + c.damping * c.normal.dot(v));
    f -= push * c.normal;  // f_env = −(K_E δ + D_E δ̇) n
  }
  return f;
}

void validate(const std::vector<ContactPlane>& planes) {
  for (std::size_t k = 0; k < planes.size(); ++k) {
    const ContactPlane& c = planes[k];
    if (!(std::abs(c.normal.norm() - 1) < 1e-9)) throwBadInput("contact plane " + std::to_string(k + 1) + ": the normal must be a unit vector");
    if (!(c.stiffness >= 0) || !(c.damping >= 0) || !c.point.allFinite())
      throwBadInput("contact plane " + std::to_string(k + 1) + ": stiffness and damping must be >= 0");
  }
}

namespace {

void checkTask(const TaskSpace& task, const char* who) {
  if (task.rows.empty()) throwBadInput(std::string(who) + ": no task rows");
  for (int r : task.rows)
    if (r < 0 || r > 5) throwBadInput(std::string(who) + ": task rows must be in 0..5");
}

}  // namespace

void evaluateTask(const Robot& robot, const TaskSpace& task, KinematicsData& kin, const VecX& q, const VecX& qd,
                  const VecX& x_a, TaskState& out) {
  const int m = task.dim(), n = robot.dof();
  const Frame T = computeForwardKinematics<double>(robot, kin, q);
  computeJacobian<double>(robot, kin, q, JacobianFrame::World, kin.J);
  if (out.J.rows() != m || out.J.cols() != n) out.J.resize(m, n);
  if (out.x.size() != m) { out.x.resize(m); out.e.resize(m); out.xd.resize(m); }
  // (5.169): ½(l × l_a + m × m_a + n × n_a) = t sin φ, the rotation from R to R_a.
  const Vec3 rot = task.exact_orientation
                       ? Vec3(rotationVector<double>(Mat3(task.R_a * T.R.transpose())))  // (5.165): R_e = R_a Rᵀ
                       : Vec3(0.5 * (T.R.col(0).cross(task.R_a.col(0)) + T.R.col(1).cross(task.R_a.col(1)) +
                                     T.R.col(2).cross(task.R_a.col(2))));
  for (int i = 0; i < m; ++i) {
    const int r = task.rows[static_cast<std::size_t>(i)];
    out.J.row(i) = kin.J.row(r);
    if (r < 3) {
      out.x[i] = T.p[r];
      out.e[i] = x_a[i] - T.p[r];
    } else {
      out.x[i] = 0;
      out.e[i] = rot[r - 3];
    }
  }
  out.xd.noalias() = out.J * qd;  // (6.65)
}

void sensedForce(const Robot& robot, const TaskSpace& task, const std::vector<ContactPlane>& planes,
                 KinematicsData& kin, const VecX& q, const VecX& qd, VecX& F) {
  const Frame T = computeForwardKinematics<double>(robot, kin, q);
  computeJacobian<double>(robot, kin, q, JacobianFrame::World, kin.J);
  const Vec3 v = kin.J.topRows<3>() * qd;
  const Vec3 f = -environmentForce(planes, T.p, v);  // robot on environment (§1.5 sign convention)
  for (int i = 0; i < task.dim(); ++i) {
    const int r = task.rows[static_cast<std::size_t>(i)];
    F[i] = r < 3 ? f[r] : 0.0;
  }
}

Impedance::Impedance(const Robot& model, TaskSpace task, Reference reference, VecX Kp, VecX Kv)
    : model_(model), task_(std::move(task)), ref_(std::move(reference)), Kp_(std::move(Kp)), Kv_(std::move(Kv)),
      kin_(model), ws_(model) {
  checkTask(task_, "Impedance");
  const int m = task_.dim();
  requireReferenceDim(ref_.dim(), m, "Impedance", "task rows");
  requireGainVector(Kp_, m, "Impedance", "Kp", false);
  requireGainVector(Kv_, m, "Impedance", "Kv", true);
  xa_ = xda_ = xdda_ = F_ = VecX::Zero(m);
  g_ = VecX::Zero(model_.dof());
}

void Impedance::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  ref_.evaluate(t, xa_, xda_, xdda_);
  for (int i = 0; i < task_.dim(); ++i)
    if (task_.rows[static_cast<std::size_t>(i)] >= 3) xda_[i] = 0;
  evaluateTask(model_, task_, kin_, q, qd, xa_, st_);
  F_ = Kp_.cwiseProduct(st_.e) + Kv_.cwiseProduct(xda_ - st_.xd);  // (6.61); K_v = 0 gives (6.60)
  tau.noalias() = st_.J.transpose() * F_;
  computeGravity<double>(model_, q, ws_, g_);  // ĥ_g(q)
  tau += g_;
}

HybridPositionForce::HybridPositionForce(const Robot& model, TaskSpace task, Reference reference, HybridGains gains,
                                         std::vector<ContactPlane> environment)
    : model_(model), task_(std::move(task)), ref_(std::move(reference)), g_(std::move(gains)), env_(std::move(environment)),
      kin_(model), ws_(model) {
  checkTask(task_, "HybridPositionForce");
  validate(env_);
  const int m = task_.dim(), n = model_.dof();
  if (m != n)
    throwBadInput("HybridPositionForce: J^-1 needs as many task rows as joints (" + std::to_string(n) + "), got " + std::to_string(m));
  requireReferenceDim(ref_.dim(), m, "HybridPositionForce", "task rows");
  if (g_.S.size() != m) throwBadInput("HybridPositionForce: S needs one entry per task row");
  for (Eigen::Index i = 0; i < m; ++i)
    if (g_.S[i] != 0 && g_.S[i] != 1) throwBadInput("HybridPositionForce: S entries must be 0 (force) or 1 (position)");
  requireGainVector(g_.KP, n, "HybridPositionForce", "KP", true);
  requireGainVector(g_.KD, n, "HybridPositionForce", "KD", true);
  requireGainVector(g_.KI, n, "HybridPositionForce", "KI", true);
  requireGainVector(g_.KPF, m, "HybridPositionForce", "KPF", true);
  requireGainVector(g_.KIF, m, "HybridPositionForce", "KIF", true);
  requireGainVector(g_.lim, m, "HybridPositionForce", "lim", false);
  requireGainVector(g_.Kvf, m, "HybridPositionForce", "Kvf", true);
  if (g_.F_a.size() != m) throwBadInput("HybridPositionForce: F_a needs one entry per task row");
  xa_ = xda_ = xdda_ = eF_ = iF_ = F_ = Fcmd_ = VecX::Zero(m);
  dq_ = dqd_ = iq_ = g_q_ = tmp_ = VecX::Zero(n);
  lu_ = Eigen::PartialPivLU<MatX>(n);
}

void HybridPositionForce::reset() {
  iq_.setZero();
  iF_.setZero();
  started_ = false;
}

void HybridPositionForce::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  ref_.evaluate(t, xa_, xda_, xdda_);
  evaluateTask(model_, task_, kin_, q, qd, xa_, st_);
  sensedForce(model_, task_, env_, kin_, q, qd, F_);
  const double dt = started_ ? t - t_prev_ : 0.0;
  started_ = true;
  t_prev_ = t;
  lu_.compute(st_.J);
  tmp_ = g_.S.cwiseProduct(st_.e);
  dq_ = lu_.solve(tmp_);  // Δq = J⁻¹ S (x_a − x)
  tmp_ = g_.S.cwiseProduct(xda_ - st_.xd);
  dqd_ = lu_.solve(tmp_);  // Δq̇ = J⁻¹ S (ẋ_a − ẋ)
  iq_ += dt * dq_;
  const VecX& S = g_.S;
  for (int i = 0; i < task_.dim(); ++i) {
    eF_[i] = (1 - S[i]) * (g_.F_a[i] - F_[i]);
    iF_[i] += dt * std::clamp(eF_[i], -g_.lim[i], g_.lim[i]);  // lim(e_F) before integration
    Fcmd_[i] = (1 - S[i]) * (g_.F_a[i] - g_.Kvf[i] * st_.xd[i]) + g_.KPF[i] * eF_[i] + g_.KIF[i] * iF_[i];
  }
  tau = g_.KP.cwiseProduct(dq_) + g_.KI.cwiseProduct(iq_) + g_.KD.cwiseProduct(dqd_);
  tau.noalias() += st_.J.transpose() * Fcmd_;
  computeGravity<double>(model_, q, ws_, g_q_);  // ĥ_g(q) [S]
  tau += g_q_;
}

std::vector<std::string> HybridPositionForce::signalNames() const {
  return indexedNames("F", task_.dim());
}

void HybridPositionForce::signals(VecX& out) const { out = F_; }

}  // namespace trajkit

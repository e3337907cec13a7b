#include "trajkit/control/operational_space.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "trajkit/control/gain_checks.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/rnea.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/kinematics/motion.hpp"

namespace trajkit {

MatX operationalInertia(const MatX& H, const MatX& J) {
  const MatX HiJt = H.llt().solve(J.transpose());
  const MatX Lambda_inv = J * HiJt;  // J H⁻¹ Jᵀ (the G of §0.3)
  return Lambda_inv.llt().solve(MatX::Identity(J.rows(), J.rows()));  // (6.114)
}

MatX dynamicallyConsistentInverse(const MatX& H, const MatX& J) {
  return H.llt().solve(J.transpose()) * operationalInertia(H, J);  // (6.109)
}

MatX nullSpaceProjector(const MatX& H, const MatX& J) {
  return MatX::Identity(J.cols(), J.cols()) - J.transpose() * dynamicallyConsistentInverse(H, J).transpose();  // (6.115)
}

MatX redundantDamping(const MatX& H, const MatX& J, double kv, double kv_stab) {
  return (kv - kv_stab) * J.transpose() * operationalInertia(H, J) * J + kv_stab * H;  // (6.125), sign corrected
}

double singularityMeasure(const MatX& J) {
  if (J.rows() == J.cols()) return std::abs(J.partialPivLu().determinant());  // (6.128)
  return std::sqrt(std::max(0.0, (J * J.transpose()).partialPivLu().determinant()));  // [S]
}

Mat6 selectionMatrix(const TaskSpec& spec) {
  for (int i = 0; i < 3; ++i)
    if ((spec.Sigma_f[i] != 0 && spec.Sigma_f[i] != 1) || (spec.Sigma_tau[i] != 0 && spec.Sigma_tau[i] != 1))
      throwBadInput("selectionMatrix: the entries of Sigma_f and Sigma_tau must be 0 (force) or 1 (motion) (6.76)");
  if (!(spec.A_f * spec.A_f.transpose()).isApprox(Mat3::Identity(), 1e-6) ||
      !(spec.A_tau * spec.A_tau.transpose()).isApprox(Mat3::Identity(), 1e-6))
    throwBadInput("selectionMatrix: A_f and A_tau must be rotations (A^T = A^-1)");
  Mat6 S = Mat6::Zero();
  S.topLeftCorner<3, 3>() = spec.A_f.transpose() * spec.Sigma_f.asDiagonal() * spec.A_f;          // (6.78a)
  S.bottomRightCorner<3, 3>() = spec.A_tau.transpose() * spec.Sigma_tau.asDiagonal() * spec.A_tau;
  return S;
}

OpspaceLaw::OpspaceLaw(const Robot& model, TaskSpace task, Reference reference, OpspaceMotionGains gains,
                       OpspaceSingularRegion singular, DynamicsOptions terms, const char* who)
    : model_(model), task_(std::move(task)), ref_(std::move(reference)), g_(std::move(gains)), sing_(singular),
      terms_(terms), kin_(model), ws_(model) {
  if (task_.rows.empty()) throwBadInput(std::string(who) + ": no task rows");
  for (int r : task_.rows)
    if (r < 0 || r > 5) throwBadInput(std::string(who) + ": task rows must be in 0..5");
  const int m = task_.dim(), n = model_.dof();
  if (m > n) throwBadInput(std::string(who) + ": more task rows (" + std::to_string(m) + ") than joints (" + std::to_string(n) + ")");
  requireReferenceDim(ref_.dim(), m, who, "task rows");
  requireGainVector(g_.Kp, m, who, "Kp", false);
  requireGainVector(g_.Kv, m, who, "Kv", false);
  if (g_.Ki.size() == 0) g_.Ki = VecX::Zero(m);
  requireGainVector(g_.Ki, m, who, "Ki", true);
  if (!(g_.v_max >= 0) || !std::isfinite(g_.v_max)) throwBadInput(std::string(who) + ": v_max must be >= 0");
  if (g_.v_max > 0 && g_.Ki.any()) throwBadInput(std::string(who) + ": the goal-only motion (6.89) has no integral gain Ki");
  if (!(sing_.eps >= 0) || !std::isfinite(sing_.eps)) throwBadInput(std::string(who) + ": the singular-region eps must be >= 0");
  if (sing_.eps > 0 && !(sing_.kv_stab > 0)) throwBadInput(std::string(who) + ": the singular region needs kv_stab > 0 (6.120)");
  H_ = MatX::Zero(n, n);
  Hllt_ = Eigen::LLT<MatX>(n);
  h_ = d_ = VecX::Zero(n);
  Jw_ = MatX::Zero(m, n);
  alpha_ = xa_ = xda_ = xdda_ = Fm_ = ie_ = VecX::Zero(m);
}

void OpspaceLaw::reset() {
  ie_.setZero();
  started_ = false;
  eta_ = 1;
}

void OpspaceLaw::evaluate(double t, const VecX& q, const VecX& qd) {
  ref_.evaluate(t, xa_, xda_, xdda_);
  const int m = task_.dim();
  for (int i = 0; i < m; ++i)
    if (task_.rows[static_cast<std::size_t>(i)] >= 3) xda_[i] = xdda_[i] = 0;  // fixed orientation R_a
  evaluateTask(model_, task_, kin_, q, qd, xa_, st_);
  crba<double>(model_, q, ws_, H_, terms_);
  Hllt_.compute(H_);
  nonLinearEffects<double>(model_, q, qd, ws_, h_, terms_);  // ĥ_ccs + ĥ_g
  const Vec6 jdqd = jacobianDotTimesQdot<double>(model_, q, qd, JacobianFrame::World);  // α = J̇q̇ (6.81)
  for (int i = 0; i < m; ++i) alpha_[i] = jdqd[task_.rows[static_cast<std::size_t>(i)]];
  dt_ = started_ ? t - t_prev_ : 0.0;
  started_ = true;
  t_prev_ = t;
  if (g_.v_max > 0) {
    // (6.90) ẋ_a := K_P K_V⁻¹ (x_a − x), (6.91) η := min{1, v_max/‖ẋ_a‖}, (6.89) F* := K_V(η ẋ_a − ẋ).
    xda_ = g_.Kp.cwiseQuotient(g_.Kv).cwiseProduct(st_.e);
    double speed2 = 0;
    bool any_position = false;
    for (int i = 0; i < m; ++i)
      if (task_.rows[static_cast<std::size_t>(i)] < 3) {
        speed2 += xda_[i] * xda_[i];
        any_position = true;
      }
    const double speed = any_position ? std::sqrt(speed2) : xda_.norm();
    eta_ = speed > g_.v_max ? g_.v_max / speed : 1.0;
    Fm_ = g_.Kv.cwiseProduct(eta_ * xda_ - st_.xd);
  } else {
    ie_ += dt_ * st_.e;
    // (6.87) F*_mozg := ẍ_a + K_P(x_a − x) + K_V(ẋ_a − ẋ) + K_I ∫(x_a − x) dt
    Fm_ = xdda_ + g_.Kp.cwiseProduct(st_.e) + g_.Kv.cwiseProduct(xda_ - st_.xd) + g_.Ki.cwiseProduct(ie_);
  }
  w_ = singularityMeasure(st_.J);
  singular_ = sing_.eps > 0 && w_ <= sing_.eps;  // q ∈ D_ε (6.128)
  if (singular_) leaveSingularRegion(q);
}

double OpspaceLaw::measureAt(const VecX& q) {
  computeJacobian<double>(model_, kin_, q, JacobianFrame::World, kin_.J);
  for (int i = 0; i < task_.dim(); ++i) Jw_.row(i) = kin_.J.row(task_.rows[static_cast<std::size_t>(i)]);
  return singularityMeasure(Jw_);
}

void OpspaceLaw::leaveSingularRegion(const VecX& q) {
  // The singular direction in joint space: the right singular vector d of J's smallest singular
  // value (J d = σ_min u_min, so U_rᵀ J d = 0: motion along d leaves the reduced task alone).
  // Oriented so that w grows along it (the current branch, sign of det J, is kept), and
  // commanded at the rate ṡ_a = (K_P/K_V)(2ε − w)/(∂w/∂s), i.e. ẇ_a = K_P K_V⁻¹ (2ε − w) as in
  // (6.90) towards a target beyond the boundary ε, so that the region is left [S].
  svd_.compute(st_.J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  d_ = svd_.matrixV().col(task_.dim() - 1);  // decreasing order: the m-th is the smallest
  const double h = 1e-6;
  const double g = (measureAt(q + h * d_) - measureAt(q - h * d_)) / (2 * h);  // ∂w/∂s along d
  if (g < 0) d_ = -d_;
  const double ratio = g_.Kp.cwiseQuotient(g_.Kv).minCoeff();
  sd_a_ = std::abs(g) > 1e-9 ? ratio * (2 * sing_.eps - w_) / std::abs(g) : 0.0;
}

void OpspaceLaw::torque(const VecX& qd, const VecX& a, const VecX& b, double kv_stab, VecX& tau) {
  const int m = task_.dim();
  const double k = kv_stab > 0 ? kv_stab : (singular_ ? sing_.kv_stab : 0.0);
  at_ = a - alpha_;
  if (singular_) {
    // Restrict the task to the span of the left singular vectors of the m − 1 largest singular
    // values (JacobiSVD sorts them in decreasing order): J_r = U_rᵀ J, v_r = U_rᵀ v.
    svd_.compute(st_.J, Eigen::ComputeFullU);
    T_ = svd_.matrixU().leftCols(m - 1).transpose();
    Jt_.noalias() = T_ * st_.J;
    const VecX ar = T_ * at_, br = T_ * b;
    at_ = ar;
    bt_ = br;
  } else {
    Jt_ = st_.J;
    bt_ = b;
  }
  tau = h_;  // ĥ_ccs + ĥ_g
  if (Jt_.rows() > 0) {
    HiJt_ = Hllt_.solve(Jt_.transpose());  // Ĥ⁻¹ Jᵀ
    Lambda_ = (Jt_ * HiJt_).llt().solve(MatX::Identity(Jt_.rows(), Jt_.rows()));  // Ĥ* (6.114)
    Ft_.noalias() = Lambda_ * at_;
    Ft_ += bt_;
    if (k > 0) Ft_.noalias() += Lambda_ * (k * (Jt_ * qd));  // Ĥ* F_stab, F_stab = k_v,stab ẋ (6.121)–(6.122)
    tau.noalias() += Jt_.transpose() * Ft_;
  }
  if (k > 0) tau.noalias() -= k * (H_ * qd);  // τ_stab = −k_v,stab Ĥ q̇ (6.120)
  // Inside D_ε: τ_stab = −k_v,stab Ĥ (q̇ − ṡ_a d), the null-space torque that moves the robot out
  // along the singular direction (Ĥ d is not seen by the reduced task: J_r Ĥ⁻¹ Ĥ d = J_r d = 0).
  if (singular_ && k > 0) tau.noalias() += (k * sd_a_) * (H_ * d_);
}

void OpspaceLaw::writeSignals(Eigen::Ref<VecX> out) const {
  out << eta_, w_, singular_ ? 1.0 : 0.0;
}

}  // namespace trajkit

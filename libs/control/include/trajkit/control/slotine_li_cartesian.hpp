#pragma once
// Slotine–Li self-tuning adaptive control in Cartesian coordinates (spec/40 §4.4, (7.47)–(7.50)),
// implemented by fictitious joint references so that the joint-space regressor is reused:
//   ẋ_r = ẋ_a + Λ(x_a − x),  ẍ_r = ẍ_a + Λ(ẋ_a − ẋ)                                 (7.48b–c)
//   q̇_r = J⁻¹(q) ẋ_r,  q̈_r = J⁻¹(q){ẍ_r − J̇(q, q̇) q̇_r},  s̃ = q̇_r − q̇              (7.50a), (7.50d)
//   τ̃ = Y(q, q̇, q̇_r, q̈_r) α̂ + K̃_D s̃ [+ (k_i sat(s̃_i/φ_i))_i]                      (7.50c), K̃_P = 0
//   α̂̇ = Γ⁻¹ Yᵀ s̃_Δ (dead zone as in the joint law (7.46))                              (7.50d)
// K̃_P = 0 because the book leaves q_r undefined [S]. Task rows as in TaskSpace (TCP, base
// axes); rotation rows track the fixed orientation R_a (ω_a = ε_a = 0) with the error of
// evaluateTask. J must be square (as many task rows as joints) and regular along the path.
#include <Eigen/LU>

#include "trajkit/control/controller.hpp"
#include "trajkit/control/force_control.hpp"
#include "trajkit/control/reference.hpp"
#include "trajkit/control/slotine_li.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/kinematics/motion.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// ^BJ̇_E(q, q̇) of the TCP in base axes (the time derivative of computeJacobian(World)), from
/// jacobianDot (K_0, flange origin) by differentiating the twist shift v_E = v_m + ω × r:
///   J̇_v = R_B (J̇_v,m + J̇_ω,m × r + J_ω,m × (ω_m × r)),  J̇_ω = R_B J̇_ω,m,  r = A_{0,m} p_{m,E}.
Mat6X tcpJacobianDot(const Robot& robot, const VecX& q, const VecX& qd);

/// Same into Jd, with the workspace `data`: no heap allocation once data and Jd have the robot's
/// size (the by-value form above wraps it, so both give bit-identical results).
void tcpJacobianDot(const Robot& robot, const VecX& q, const VecX& qd, JacobianDotData& data, Mat6X& Jd);

/// The fictitious joint references of (7.50a) for given ẋ_r, ẍ_r (task rows), the task
/// Jacobian J (square) and J̇ (task rows of tcpJacobianDot).
void fictitiousJointReferences(const Eigen::PartialPivLU<MatX>& J_lu, const MatX& Jdot, const VecX& xd_r,
                               const VecX& xdd_r, VecX& qd_r, VecX& qdd_r);
/// Same with the scratch `rhs` (task rows) for ẍ_r − J̇ q̇_r: no heap allocation once sized.
void fictitiousJointReferences(const Eigen::PartialPivLU<MatX>& J_lu, const MatX& Jdot, const VecX& xd_r,
                               const VecX& xdd_r, VecX& qd_r, VecX& qdd_r, VecX& rhs);

class SlotineLiCartesian final : public Controller {
 public:
  /// gains: Lambda per task row, KD (= K̃_D), k and phi per joint, Gamma per standard parameter;
  /// KP must be empty or zero (K̃_P = 0). `model` supplies α̂(0) = dynamicParameters(model).
  SlotineLiCartesian(const Robot& model, TaskSpace task, Reference reference, SlotineLiGains gains,
                     DynamicsOptions terms = {});
  void reset() override;
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;
  /// s̃ (n), α̂ (14n).
  std::vector<std::string> signalNames() const override;
  void signals(VecX& out) const override;

  const VecX& estimate() const { return theta_; }
  const SlotineLiGains& gains() const { return g_; }
  /// The last instant's references and regressor (for tests and logs).
  const VecX& xdRef() const { return xdr_; }
  const VecX& xddRef() const { return xddr_; }
  const VecX& qdRef() const { return qdr_; }
  const VecX& qddRef() const { return qddr_; }
  const MatX& regressorMatrix() const { return Y_; }
  const TaskState& taskState() const { return st_; }

 private:
  Robot model_;
  TaskSpace task_;
  Reference ref_;
  SlotineLiGains g_;
  DynamicsOptions terms_;
  KinematicsData kin_;
  DynamicsWorkspace ws_;
  TaskState st_;
  Eigen::PartialPivLU<MatX> lu_;
  JacobianDotData jd_data_;
  Mat6X Jd_;
  MatX Jdot_, Y_;
  RegressorScratch scratch_;
  VecX theta0_, theta_, rate_, zero_;
  VecX xa_, xda_, xdda_, xdr_, xddr_, rhs_, qdr_, qddr_, s_, sD_;
  double t_prev_ = 0;
  bool started_ = false;
};

}  // namespace trajkit

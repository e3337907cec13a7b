#pragma once
// Slotine–Li self-tuning adaptive control of constrained motion (spec/40 §4.5, (7.51)–(7.66)),
// with the constraint frame K_f = K_τ = the base frame (R = I of (7.52)) and the reordering
// (7.56)–(7.57) given by a selection per task row: S_i = 1 a position-controllable direction
// (x_CP), S_i = 0 an interaction-force direction (x_CF). In the task rows of TaskSpace (TCP, base
// axes, square J), with e = x_a − x:
//   ẋ_r = S{ẋ_a + Λ_P e},  ẍ_r = S{ẍ_a + Λ_P(ẋ_a − ẋ)},  x_r − x = S{e + Λ_P∫e}     (7.61a–c), ẋ_CF,r = 0 (7.58)
//   q̇_r = J⁻¹ẋ_r,  q̈_r = J⁻¹(ẍ_r − J̇q̇_r)                                          (regressor note of §4.5, Ṙ = 0)
//   F_C = J⁻ᵀY(q, q̇, q̇_r, q̈_r)α̂                        (Ĥ*ẍ_r + Ĉ*ẋ_r + D̂*, both blocks of (7.61d), (7.63))
//       + S{K_P1(x_r − x) + K_D1(ẋ_r − ẋ)}                                          (7.61d)
//       + (I − S){F_a + K_P2(F_a − F_meas) − K_V2 ẋ}                                 (7.63), K_V2 constant (7.64)
//   τ = JᵀF_C                                                                       (7.66) corrected
//   α̂̇ = Γ⁻¹Y_Pᵀ(ẋ_CPr − ẋ_CP) = Γ⁻¹YᵀJ⁻¹S(ẋ_r − ẋ)                               (7.62), Y_P = S-rows of J⁻ᵀY
// F_meas is the force the robot exerts on the environment in the task rows, from the contact
// planes evaluated at the sampled state (the sensor model of HybridPositionForce). With an exact
// model at equilibrium F_meas = F_a in the force rows (§4.5 [S]); the law does not adapt to the
// contact stiffness.
#include <vector>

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

struct SlotineLiConstrainedGains {
  VecX S;       ///< per task row: 1 position (x_CP), 0 force (x_CF)
  VecX Lambda;  ///< Λ_P > 0 per task row (used in the position rows), 1/s
  VecX KP;      ///< K_P1 ≥ 0 per task row (position rows; empty: 0)
  VecX KD;      ///< K_D1 > 0 per task row (position rows)
  VecX Gamma;   ///< Γ > 0 per standard parameter (14·dof); the update uses Γ⁻¹
  VecX F_a;     ///< constant force reference per task row (force rows), robot on environment, N
  VecX KPF;     ///< K_P2 ≥ 0 per task row (force rows)
  VecX Kvf;     ///< K_V2 ≥ 0 per task row (force rows), N·s/m
};

class SlotineLiConstrained final : public Controller {
 public:
  /// `model` supplies the structure and α̂(0) = dynamicParameters(model); J must be square
  /// (as many task rows as joints). Throws BadInput on sizes or signs.
  SlotineLiConstrained(const Robot& model, TaskSpace task, Reference reference, SlotineLiConstrainedGains gains,
                       std::vector<ContactPlane> environment, DynamicsOptions terms = {});
  void reset() override;
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;
  /// F1..Fm (measured, per task row), theta1..theta(14n) (α̂).
  std::vector<std::string> signalNames() const override;
  void signals(VecX& out) const override;

  const VecX& estimate() const { return theta_; }
  const VecX& measuredForce() const { return F_; }
  const MatX& regressorMatrix() const { return Y_; }
  const VecX& qdRef() const { return qdr_; }
  const VecX& qddRef() const { return qddr_; }

 private:
  Robot model_;
  TaskSpace task_;
  Reference ref_;
  SlotineLiConstrainedGains g_;
  std::vector<ContactPlane> env_;
  DynamicsOptions terms_;
  KinematicsData kin_;
  DynamicsWorkspace ws_;
  TaskState st_;
  Eigen::PartialPivLU<MatX> lu_;
  JacobianDotData jd_data_;
  Mat6X Jd_;
  MatX Jdot_, Y_;
  RegressorScratch scratch_;
  VecX theta0_, theta_, rate_;
  VecX xa_, xda_, xdda_, xdr_, xddr_, integral_, F_, Fc_, sx_, sq_, qdr_, qddr_, tmp_;
  double t_prev_ = 0;
  bool started_ = false;
};

}  // namespace trajkit

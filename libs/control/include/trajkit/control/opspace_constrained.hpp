#pragma once
// Operational-space control of constrained motion, non-redundant robot (spec/40 §3.6.3):
//   τ = Jᵀ{ Ĥ*[S F*_mozg + S̃ F*_csill] + S̃ F*_aktiv } + ĥ_ccs + ĥ_g − Jᵀ Ĥ* α     (6.101)
//   F*_csill = −K_vf ẋ (6.99),   F*_aktiv = F_a + K_Pf(F_a − F) + K_If ∫(F_a − F) dt  (6.100, K_Jf = K_If)
// (≡ (6.102) τ = Ĥ J⁻¹{S F*_mozg + S̃ F*_csill − α} + Jᵀ S̃ F*_aktiv + ĥ_ccs + ĥ_g, by JᵀĤ* = ĤJ⁻¹).
// S is a symmetric projector over the task rows (K_0 axes): diag(s_i) (s_i = 1 motion, 0 force)
// or the task rows of selectionMatrix(TaskSpec) (6.78a) for rotated K_f, K_τ; S̃ = I − S
// (6.77), (6.78b). The gains K_vf, K_Pf, K_If act per K_0 axis before S̃. F is the force the robot exerts on the environment, read
// by the sensor model (the contact planes at the sampled state). [S]: the force error is clamped
// to ±lim before integration (as in the hybrid law); impact mode (§3.6.3): for impact_duration
// after the first contact F*_aktiv = 0 (damping only, pure dissipation) and nothing integrates.
#include <vector>

#include "trajkit/control/operational_space.hpp"

namespace trajkit {

struct OpspaceForceGains {
  MatX S;         ///< m×m symmetric projector over the task rows (diag: 1 motion, 0 force)
  VecX Kvf;       ///< damping in the force directions (6.99), >= 0
  VecX KPF, KIF;  ///< force P and I (6.100), >= 0
  VecX lim;       ///< clamp of F_a − F before integration, > 0; empty: none
  VecX F_a;       ///< constant force reference (robot on environment) per task row, N
  double impact_duration = 0;  ///< s; 0: no impact mode
};

class OpspaceConstrained final : public Controller {
 public:
  OpspaceConstrained(const Robot& model, TaskSpace task, Reference reference, OpspaceMotionGains gains,
                     OpspaceForceGains force, std::vector<ContactPlane> environment, OpspaceSingularRegion singular = {},
                     DynamicsOptions terms = {});
  void reset() override;
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;
  /// F1..Fm (sensed force per task row), eta, w, singular, impact (1 during the impact mode).
  std::vector<std::string> signalNames() const override;
  void signals(VecX& out) const override;
  const OpspaceLaw& law() const { return law_; }

 private:
  OpspaceLaw law_;
  OpspaceForceGains f_;
  std::vector<ContactPlane> env_;
  KinematicsData kin_;
  MatX St_;  // S̃ = I − S
  VecX F_, eF_, iF_, a_, b_, csill_, aktiv_;
  double t_contact_ = 0;
  bool contact_ = false, impact_ = false;
};

}  // namespace trajkit

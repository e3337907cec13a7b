#pragma once
// Operational-space control of a redundant robot (spec/40 §3.6.4, dim q > dim x), free motion
// with null-space damping (6.123):
//   τ = Jᵀ Ĥ* {F*_mozg + F_stab} + τ_stab + ĥ_ccs + ĥ_g − Jᵀ Ĥ* α,
//   Ĥ* = (J Ĥ⁻¹ Jᵀ)⁻¹ (6.114), F_stab = k_v,stab ẋ (6.122), τ_stab = −k_v,stab Ĥ q̇ (6.120),
// i.e. (6.116) plus the projected damping (I − JᵀJ#ᵀ)τ_stab (6.119) = τ_stab + JᵀĤ*F_stab
// (6.121). The task error obeys (6.88) as in free motion (null-space torques cause no
// end-effector acceleration), and with K_V = k_v I, friction neglected, the velocity terms
// dissipate −q̇ᵀDq̇ with D = (k_v − k_v,stab)JᵀĤ*J + k_v,stab Ĥ > 0 (6.124)–(6.126, corrected),
// so the self-motion decays too (without τ_stab it is only stable (6.117)–(6.118)).
#include "trajkit/control/operational_space.hpp"

namespace trajkit {

class OpspaceRedundant final : public Controller {
 public:
  /// kv_stab > 0; task rows < joints.
  OpspaceRedundant(const Robot& model, TaskSpace task, Reference reference, OpspaceMotionGains gains, double kv_stab,
                   OpspaceSingularRegion singular = {}, DynamicsOptions terms = {});
  void reset() override { law_.reset(); }
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;
  /// eta (6.91), w (6.128), singular (1 inside D_ε).
  std::vector<std::string> signalNames() const override { return OpspaceLaw::signalNames(); }
  void signals(VecX& out) const override;
  const OpspaceLaw& law() const { return law_; }

 private:
  OpspaceLaw law_;
  double kv_stab_;
  VecX zero_;
};

}  // namespace trajkit

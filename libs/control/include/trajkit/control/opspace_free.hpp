#pragma once
// Operational-space control of free motion, non-redundant robot (Khatib; spec/40 §3.6.2):
//   F := Ĥ*(x) F*_mozg + ĥ*_ccs(x, ẋ) + ĥ*_g(x)   (6.86),   τ = Jᵀ F   (6.83)
// with (6.85b–d) this is τ = Jᵀ Ĥ* (F*_mozg − α) + ĥ_ccs + ĥ_g, and F*_mozg is the tracking
// command (6.87) or the goal-only command (6.89)–(6.91). With the exact model every task
// coordinate obeys ẍ_i = ẍ_ia + k_Pi e_i + k_Vi ė_i + k_Ii ∫e_i (6.88) (goal-only: (6.92)),
// exactly for position rows, to first order for rotation rows. J square (as many task rows as
// joints); the singular region D_ε is handled as in operational_space.hpp.
#include "trajkit/control/operational_space.hpp"

namespace trajkit {

class OpspaceFree final : public Controller {
 public:
  OpspaceFree(const Robot& model, TaskSpace task, Reference reference, OpspaceMotionGains gains,
              OpspaceSingularRegion singular = {}, DynamicsOptions terms = {});
  void reset() override { law_.reset(); }
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;
  /// eta (6.91), w (6.128), singular (1 inside D_ε).
  std::vector<std::string> signalNames() const override { return OpspaceLaw::signalNames(); }
  void signals(VecX& out) const override;
  const OpspaceLaw& law() const { return law_; }

 private:
  OpspaceLaw law_;
  VecX zero_;
};

}  // namespace trajkit

#pragma once
// Slotine–Li self-tuning adaptive control in joint coordinates (spec/40 §4.3, (7.36)–(7.46)):
//   q̇_r = q̇_a + Λ(q_a − q),  q̈_r = q̈_a + Λ(q̇_a − q̇),  s = q̇_r − q̇               (7.38b–c)
//   τ = Y(q, q̇, q̇_r, q̈_r) α̂ + K_P(q_r − q) + K_D s [+ (k_i sat(s_i/φ_i))_i]        (7.38d), (7.42b)
//   α̂̇ = Γ⁻¹ Yᵀ s_Δ,  s_Δ,i = 0 inside |s_i| ≤ φ_i (dead zone, (7.46)), s_Δ = s without it   (7.39)
// α is the standard parameter vector of trajkit/dynamics/regressor.hpp (14 per joint), so
// the law works on any robot. Y(q, q̇, ż, z̈) = H z̈ + C(q, q̇) ż + g with the Christoffel C is
// built from the rnea regressor by polarisation of the quadratic velocity terms:
//   C(q, q̇) ż = ¼ [c(q̇ + ż) − c(q̇ − ż)],  c(v) = C(q, v) v,
// exact because Σ_jk Γ_ijk v_j w_k is a symmetric bilinear form (App. J (J.7)–(J.8)).
#include "trajkit/control/controller.hpp"
#include "trajkit/control/reference.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

struct SlotineLiGains {
  VecX Lambda;     ///< diag Λ > 0, 1/s
  VecX KP;         ///< diag K_P ≥ 0 (may be 0)
  VecX KD;         ///< diag K_D > 0
  VecX Gamma;      ///< diag Γ > 0 (the update uses Γ⁻¹), one per parameter (14·dof)
  VecX k;          ///< robust gains k_i ≥ 0 of (7.42) (empty: no robust term)
  VecX phi;        ///< boundary layer φ_i ≥ 0 of sat(s_i/φ_i) (empty or 0: sign); also the dead zone
  bool dead_zone = false;  ///< freeze adaptation inside |s_i| ≤ φ_i (7.46)
};

/// Scratch of slotineLiRegressor (sized on first use).
struct RegressorScratch {
  MatX Y;
  VecX zero, v;
};

/// Y(q, q̇, ż, z̈) (dof × 14·dof): H z̈ + C(q, q̇) ż + g(q) per parameter, friction excluded;
/// `terms.gravity`/`terms.armature` switch those groups. Allocation-free once the scratch and
/// Y have their sizes.
void slotineLiRegressor(const Robot& robot, const VecX& q, const VecX& qd, const VecX& zd, const VecX& zdd,
                        DynamicsWorkspace& ws, RegressorScratch& scratch, MatX& Y, const DynamicsOptions& terms = {});

/// The checks shared by both forms: KD (n, > 0), Gamma (p, > 0), k and phi (n, >= 0, optional),
/// and phi present when dead_zone. BadInput "<who>: ...".
void requireSlotineLiGains(const SlotineLiGains& g, int n, int p, const char* who);

/// The part of the law shared by the joint (7.38d), (7.39) and Cartesian (7.50c)–(7.50d) forms,
/// given Y(q, q̇, q̇_r, q̈_r) and s = q̇_r − q̇:
///   τ = Y α̂ + (p + K_D s) [+ (k_i sat(s_i/φ_i))_i],  rate = α̂̇ = Γ⁻¹ Yᵀ s_Δ  (7.42b), (7.46)
/// with p = K_P(q_r − q) in joint space and 0 in Cartesian coordinates (K̃_P = 0).
void slotineLiLaw(const MatX& Y, const VecX& theta, const VecX& s, const VecX& p, const SlotineLiGains& g,
                  VecX& tau, VecX& sD, VecX& rate);

class SlotineLiJoint final : public Controller {
 public:
  /// `model` supplies the structure (and α̂(0) = dynamicParameters(model)).
  SlotineLiJoint(const Robot& model, Reference reference, SlotineLiGains gains, DynamicsOptions terms = {});
  void reset() override;
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;
  /// s (n), ∫(q_a − q) (n), α̂ (14n).
  std::vector<std::string> signalNames() const override;
  void signals(VecX& out) const override;

  const VecX& estimate() const { return theta_; }
  const SlotineLiGains& gains() const { return g_; }

 private:
  Robot model_;
  Reference ref_;
  SlotineLiGains g_;
  DynamicsOptions terms_;
  DynamicsWorkspace ws_;
  VecX theta0_, theta_, rate_;
  MatX Y_;
  RegressorScratch scratch_;
  VecX qa_, qda_, qdda_, e_, integral_, qdr_, qddr_, s_, sD_, p_;
  double t_prev_ = 0;
  bool started_ = false;
};

}  // namespace trajkit

#pragma once
// Joint-space tracking controllers of spec/40 §2: computed torque (5.89)–(5.91) with an
// estimated model, and the decentralized joint PID (5.59)/(5.61). Error = reference − actual
// (spec/40 §0.1); every gain is positive.
#include "trajkit/control/controller.hpp"
#include "trajkit/control/rate_group.hpp"
#include "trajkit/control/reference.hpp"
#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// PID gains of the error polynomial s³ + k_D s² + k_P s + k_I (5.93).
struct PidPolynomialGains {
  double kD = 0, kP = 0, kI = 0;
};
/// The aperiodic choice (s + a)(s + b)²: k_D = a + 2b, k_P = 2ab + b², k_I = ab²  (5.94).
PidPolynomialGains pidFromPoles(double a, double b);
/// Routh condition of (5.93): k_D > 0, k_I ≥ 0, k_D k_P > k_I (k_I = 0: k_P > 0).
bool pidStable(double kD, double kP, double kI);

/// Computed torque (nonlinear decoupling, inverse dynamics):
///   F = Ĥ(q) u + ĥ(q, q̇)                                                       (5.89)
///   u = q̈_a + k_P (q_a − q) + k_I ∫(q_a − q) dt + k_D (q̇_a − q̇)                 (5.91)
/// With the exact model the error obeys ë + k_D ė + k_P e + k_I ∫e = 0 (5.92); with an
/// estimated model q̈ = H⁻¹{Ĥu + ĥ − h} (5.95)–(5.96). Ĥ, ĥ come from `model` (the estimate)
/// in the model stage, recomputed every `model_period` (0: every control instant) and held.
class ComputedTorque final : public Controller {
 public:
  /// kP, kD, kI: one gain per joint (kI may be zero); the Routh condition is checked per joint.
  ComputedTorque(const Robot& model, Reference reference, VecX kP, VecX kD, VecX kI,
                 double model_period = 0, DynamicsOptions terms = {});
  void reset() override;
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;

 private:
  Robot model_;
  Reference ref_;
  VecX kP_, kD_, kI_;
  RateGroup model_stage_;
  DynamicsOptions terms_;
  DynamicsWorkspace ws_;
  DoubleBuffer<MatX> H_;
  DoubleBuffer<VecX> h_;
  VecX qa_, qda_, qdda_, e_, integral_, u_;
  double t_prev_ = 0;
  bool started_ = false;
};

/// Decentralized joint PID (Arimoto–Miyazaki), tracking form of (5.59):
///   τ_i = a_i (q_ai − q_i) + b_i ∫(q_ai − q_i) dt + c_i (q̇_ai − q̇_i)  [+ ĝ_i(q)  (5.61)]
/// For a set point (q̇_a = 0) the last term is −c_i q̇_i as in (5.59).
class JointPid final : public Controller {
 public:
  JointPid(const Robot& model, Reference reference, VecX a, VecX b, VecX c, bool gravity_feedforward);
  void reset() override;
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;

 private:
  Robot model_;
  Reference ref_;
  VecX a_, b_, c_;
  bool gravity_;
  DynamicsWorkspace ws_;
  VecX qa_, qda_, qdda_, e_, integral_, g_;
  double t_prev_ = 0;
  bool started_ = false;
};

/// Arimoto's sufficient rule of §2.1.6 for f̃ ≡ 0: with α = c_min/(2λ_max(H) + c_min),
/// a_i > c_i and 0 < b_i < α(a_i − c_i)/2. Returns α when the gains satisfy it, 0 otherwise.
double arimotoRuleAlpha(const VecX& a, const VecX& b, const VecX& c, double lambda_max_H);

}  // namespace trajkit

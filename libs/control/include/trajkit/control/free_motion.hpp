#pragma once
// More free-motion controllers of spec/40 §2: robot variable-structure control (5.157)–(5.162)
// with a boundary layer, and resolved-motion acceleration control (RMAC, (5.172)–(5.176)).
#include <Eigen/LU>

#include "trajkit/control/controller.hpp"
#include "trajkit/control/force_control.hpp"
#include "trajkit/control/reference.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// sat(s/φ) (5.133); φ = 0 gives sign(s) with sign(0) = 0 (5.132).
inline double saturation(double s, double phi) {
  if (phi > 0) return s > phi ? 1.0 : (s < -phi ? -1.0 : s / phi);
  return (s > 0) - (s < 0);
}

struct SlidingRobotGains {
  double lambda = 0;  ///< λ > 0 of the integral surface (5.162c), 1/s
  VecX k;             ///< switching gains k_i > 0 (chosen ≥ the bound (5.162d)), rad/s²
  VecX phi;           ///< boundary-layer widths φ_i ≥ 0 (0: sign, chattering)
  VecX b_min, b_max;  ///< bounds of (H⁻¹Ĥ)_ii (5.161); empty: b̂_i = 1 (G_i = 1, β_i = 1)
};

/// Robot sliding-mode control (5.162) with the integral surface and a constant boundary layer:
///   s_i = q̃̇_i + 2λq̃_i + λ²∫q̃_i − q̃̇_i(0) − 2λq̃_i(0)                  (5.162c)  (s(0) = 0)
///   û_i = q̈_ai + 2λq̃̇_i + λ²q̃_i                                        (5.162b)
///   u_i = G_i {û_i + k_i sat(s_i/φ_i)},  G_i = 1/sqrt(b_i,min b_i,max)   (5.162a), (5.161)
///   F = Ĥ u + ĥ                                                        (5.158)
/// Inside the layer |q̃_i| ≤ 2φ_i/λ (§2.3.3, integral surface).
class SlidingRobot final : public Controller {
 public:
  SlidingRobot(const Robot& model, Reference reference, SlidingRobotGains gains, DynamicsOptions terms = {});
  void reset() override;
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;
  /// s_1..s_n
  std::vector<std::string> signalNames() const override;
  void signals(VecX& out) const override { out = s_; }

 private:
  Robot model_;
  Reference ref_;
  SlidingRobotGains g_;
  DynamicsOptions terms_;
  DynamicsWorkspace ws_;
  MatX H_;
  VecX G_, qa_, qda_, qdda_, e_, ed_, integral_, s0_, s_, u_, h_;
  double t_prev_ = 0;
  bool started_ = false;
};

/// The phase-balance layer of a constant gain: φ_i = β_i k_i/λ, the steady state of (5.155)
/// (β_i = sqrt(b_i,max/b_i,min), 1 without bounds).
VecX balancedLayer(const SlidingRobotGains& g);

/// Resolved-motion acceleration control (Luh–Walker–Paul), in the task rows of `task`
/// (square J, TCP, base frame):
///   q̈ = −k1 q̇ + J⁻¹{ẍ_a + k1 ẋ_a + k2 e − J̇q̇}    (5.175),   F = rnea(q, q̇, q̈) of the model  (5.176)
/// so the position error obeys ë + k1 ė + k2 e = 0 (5.172) with the exact model. Rotation rows
/// take ω_a = ε_a = 0 towards the fixed R_a.
class Rmac final : public Controller {
 public:
  /// k1, k2 > 0; aperiodic when k1² ≥ 4k2 (5.173).
  Rmac(const Robot& model, TaskSpace task, Reference reference, double k1, double k2, DynamicsOptions terms = {});
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;

 private:
  Robot model_;
  TaskSpace task_;
  Reference ref_;
  double k1_, k2_;
  DynamicsOptions terms_;
  KinematicsData kin_;
  DynamicsWorkspace ws_;
  TaskState st_;
  Eigen::PartialPivLU<MatX> lu_;
  VecX xa_, xda_, xdda_, rhs_, qdd_;
};

}  // namespace trajkit

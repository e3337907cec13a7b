#pragma once
// The operational-space method (Khatib), spec/40 §3.6: the task-space model quantities and the
// law shared by its three forms (free, constrained, redundant; opspace_free.hpp,
// opspace_constrained.hpp, opspace_redundant.hpp). All task quantities are in K_0 at the TCP
// (TaskSpace rows: positions with p_a − p, rotations with t sin φ (5.169) towards a fixed R_a).
//
// The one law behind all three, (6.127) with (6.121) substituted (errata (6.116), (6.125)):
//   τ = Jᵀ{ Ĥ* [S F*_mozg + S̃ F*_csill − α] + S̃ F*_aktiv } + ĥ + (I − Jᵀ J#ᵀ) τ_stab
// with Ĥ* = (J Ĥ⁻¹ Jᵀ)⁻¹ (6.114), ĥ = ĥ_ccs + ĥ_g, τ_stab = −k_v,stab Ĥ q̇ (6.120) and
// (I − JᵀJ#ᵀ)τ_stab = τ_stab + JᵀĤ* k_v,stab ẋ (6.121). Free motion: S = I, k_v,stab = 0 ((6.86)
// as τ = JᵀF (6.83)); constrained: (6.101); redundant: (6.123).
//
// Singular region (§3.6.5): D_ε = {q : w(q) ≤ ε} (6.128), w = |det J| (sqrt(det(J Jᵀ)) for a
// non-square J). Inside D_ε the task is restricted to the subspace orthogonal to the singular
// direction, the left singular vector u_min of J's smallest singular value: J_r = U_rᵀ J and every
// task vector v becomes U_rᵀ v. The robot is then redundant for the reduced task, and the
// null-space damping (6.119)–(6.121) controls the motion along the singular direction, so Ĥ*
// never inverts the vanishing singular value and the torques stay bounded. To leave the region
// the book controls the rate of det J towards the value of |det J| = ε, its sign choosing the
// configuration; it gives no formula. Here [S]: the null-space damping targets the joint
// velocity ṡ_a d along the singular direction d (J's right singular vector), oriented so that
// w grows in the current branch, with ẇ_a = K_P K_V⁻¹ (2ε − w) (the form of (6.90)) aiming
// beyond the boundary; once w > ε the full task law resumes.
#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <string>
#include <vector>

#include "trajkit/control/force_control.hpp"
#include "trajkit/control/reference.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// J# = H⁻¹ Jᵀ (J H⁻¹ Jᵀ)⁻¹, the kinetic-energy-minimising (dynamically consistent) inverse (6.109).
MatX dynamicallyConsistentInverse(const MatX& H, const MatX& J);
/// H* = (J H⁻¹ Jᵀ)⁻¹ (6.114); for a square regular J it equals J⁻ᵀ H J⁻¹ (6.85b).
MatX operationalInertia(const MatX& H, const MatX& J);
/// I − Jᵀ J#ᵀ, the projector of (6.115)/(6.119): its torques cause no end-effector acceleration.
MatX nullSpaceProjector(const MatX& H, const MatX& J);
/// D = (k_v − k_v,stab) Jᵀ H* J + k_v,stab H (6.125, sign corrected), τ_diss = −D q̇ (6.124);
/// positive definite for k_v ≥ k_v,stab > 0 (6.126).
MatX redundantDamping(const MatX& H, const MatX& J, double kv, double kv_stab);
/// w(q) of (6.128): |det J| for a square J, sqrt(det(J Jᵀ)) otherwise [S].
double singularityMeasure(const MatX& J);

/// The generalised task specification (6.76)–(6.78): Σ_f, Σ_τ (1: free motion along the K_f /
/// K_τ axis, 0: force / moment controlled) and A_f, A_τ (rows = the K_f / K_τ axes in K_0
/// coordinates, so that A_f maps K_0 vectors into K_f).
struct TaskSpec {
  Vec3 Sigma_f = Vec3::Ones(), Sigma_tau = Vec3::Ones();
  Mat3 A_f = Mat3::Identity(), A_tau = Mat3::Identity();
};
/// S = blkdiag(A_fᵀ Σ_f A_f, A_τᵀ Σ_τ A_τ) (6.78a), a symmetric projector on K_0 twists/wrenches;
/// S̃ = I − S (6.78b). Throws BadInput for σ ∉ {0, 1} or a non-orthonormal A.
Mat6 selectionMatrix(const TaskSpec& spec);

/// The motion command F*_mozg.
struct OpspaceMotionGains {
  VecX Kp, Kv;  ///< per task row, > 0 (6.87)
  VecX Ki;      ///< per task row, >= 0 (6.87); empty: 0. Not used by the goal-only motion.
  /// > 0: goal-position-only motion (6.89)–(6.91) with ‖ẋ_a‖ ≤ v_max (m/s; the norm over the
  /// position rows, over all rows when the task has none). The reference is then the goal.
  double v_max = 0;
};

/// The singular region D_ε (6.128); eps = 0 switches the handling off.
struct OpspaceSingularRegion {
  double eps = 0;      ///< ε of (6.128), in the unit of w (m² for a planar 2-link position task)
  double kv_stab = 0;  ///< k_v,stab > 0 of the null-space damping (6.120) inside D_ε
};

/// The shared evaluation: reference, task state, Ĥ, ĥ, α = J̇q̇, F*_mozg, the singular-region
/// reduction, and the torque of the law above. Used by the three controllers.
class OpspaceLaw {
 public:
  OpspaceLaw(const Robot& model, TaskSpace task, Reference reference, OpspaceMotionGains gains,
             OpspaceSingularRegion singular, DynamicsOptions terms, const char* who);
  void reset();
  /// Evaluates everything at (t, q, q̇) and F*_mozg (6.87) or (6.89)–(6.91).
  void evaluate(double t, const VecX& q, const VecX& qd);
  /// τ = Jᵀ{Ĥ*[a − α] + b} + ĥ + (I − JᵀJ#ᵀ)(−k_v,stab Ĥ q̇) in the (possibly reduced) task,
  /// with a = motion part (task vector, multiplied by Ĥ*) and b = force part (not multiplied).
  /// kv_stab = 0: no null-space damping (the singular region's k_v,stab is used inside D_ε).
  void torque(const VecX& qd, const VecX& a, const VecX& b, double kv_stab, VecX& tau);

  const TaskSpace& task() const { return task_; }
  const TaskState& state() const { return st_; }
  const Robot& model() const { return model_; }
  const VecX& motionCommand() const { return Fm_; }  ///< F*_mozg
  const VecX& alpha() const { return alpha_; }       ///< J̇q̇ of the task rows
  const MatX& inertia() const { return H_; }         ///< Ĥ(q)
  const VecX& bias() const { return h_; }            ///< ĥ = ĥ_ccs + ĥ_g
  double eta() const { return eta_; }                ///< (6.91); 1 outside the goal-only motion
  double measure() const { return w_; }              ///< w(q) (6.128)
  bool singular() const { return singular_; }        ///< q ∈ D_ε
  double dt() const { return dt_; }                  ///< time since the previous evaluation (0 first)
  /// The signals every operational-space controller logs, in this order: eta, w, singular.
  static std::vector<std::string> signalNames() { return {"eta", "w", "singular"}; }
  /// Their values after evaluate() into `out` (size 3): eta(), measure(), 1 inside D_ε else 0.
  void writeSignals(Eigen::Ref<VecX> out) const;

 private:
  double measureAt(const VecX& q);
  void leaveSingularRegion(const VecX& q);

  Robot model_;
  TaskSpace task_;
  Reference ref_;
  OpspaceMotionGains g_;
  OpspaceSingularRegion sing_;
  DynamicsOptions terms_;
  KinematicsData kin_;
  DynamicsWorkspace ws_;
  TaskState st_;
  Eigen::LLT<MatX> Hllt_;
  Eigen::JacobiSVD<MatX> svd_;
  MatX H_, T_, Jt_, HiJt_, Lambda_, Jw_;
  VecX d_, h_, alpha_, xa_, xda_, xdda_, Fm_, ie_, at_, bt_, Ft_;
  double sd_a_ = 0, eta_ = 1, w_ = 0, dt_ = 0, t_prev_ = 0;
  bool singular_ = false, started_ = false;
};

}  // namespace trajkit

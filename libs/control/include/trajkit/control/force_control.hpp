#pragma once
// Cartesian and force control of spec/40 §3: the contact environment of planes (§1.5), the
// task coordinates, implicit stiffness / impedance control (6.60)–(6.61) and hybrid
// position/force control (§3.5, reconstructed law [R]).
#include <vector>

#include <Eigen/LU>

#include "trajkit/control/controller.hpp"
#include "trajkit/control/reference.hpp"
#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// A unilateral plane (§1.5 [S]): penetration δ = nᵀ(p − x_E) of the TCP; when δ > 0 the
/// environment pushes back with f_env = −max(0, K_E δ + D_E δ̇) n (never pulls).
struct ContactPlane {
  Vec3 normal = Vec3::UnitX();  ///< unit, pointing into the environment
  Vec3 point = Vec3::Zero();    ///< x_E, a point of the undeformed surface
  double stiffness = 0;         ///< K_E, N/m
  double damping = 0;           ///< D_E, N·s/m
};

/// Σ_k f_env,k: the force the environment exerts on the robot at TCP position p moving with v.
/// (The force the robot exerts on the environment, what a sensor reads, is its negative.)
Vec3 environmentForce(const std::vector<ContactPlane>& planes, const Vec3& p, const Vec3& v);
/// Throws BadInput for a non-unit normal or negative stiffness/damping.
void validate(const std::vector<ContactPlane>& planes);

/// The task coordinates of a Cartesian controller: a subset of the rows of x = [p; rotation]
/// with twist [v; ω] = ^BJ_E q̇ (TCP, base axes). Position rows 0..2 use p_a − p; rotation
/// rows 3..5 the approximate orientation error ½(l×l_a + m×m_a + n×n_a) = t sin φ (5.169)
/// towards the fixed orientation R_a.
struct TaskSpace {
  std::vector<int> rows = {0, 1, 2};
  Mat3 R_a = Mat3::Identity();
  /// Rotation rows: the exact error tφ of R_a Rᵀ ((5.165), (1.55)–(1.59)) instead of (5.169).
  bool exact_orientation = false;
  int dim() const { return static_cast<int>(rows.size()); }
};

/// Evaluates x (positions of the position rows; 0 for rotation rows), the error e = x_a − x
/// ((5.169) for rotation rows), ẋ = J q̇ and J (task rows × dof). x_a holds the position rows'
/// references (entries of rotation rows are ignored). Allocation-free given sized outputs.
struct TaskState {
  VecX x, e, xd;
  MatX J;
};
void evaluateTask(const Robot& robot, const TaskSpace& task, KinematicsData& kin, const VecX& q, const VecX& qd,
                  const VecX& x_a, TaskState& out);

/// Implicit stiffness (K_v = 0, (6.60)) and impedance control (6.61):
///   τ = ĥ_g(q) + Jᵀ { K_p (x_a − x) + K_v (ẋ_a − ẋ) }
/// No force sensor. The reference gives the position rows' x_a, ẋ_a (rotation rows: 0).
class Impedance final : public Controller {
 public:
  Impedance(const Robot& model, TaskSpace task, Reference reference, VecX Kp, VecX Kv);
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;

 private:
  Robot model_;
  TaskSpace task_;
  Reference ref_;
  VecX Kp_, Kv_;
  KinematicsData kin_;
  DynamicsWorkspace ws_;
  TaskState st_;
  VecX xa_, xda_, xdda_, F_, g_;
};

struct HybridGains {
  VecX S;    ///< selection s_i ∈ {0, 1} per task row: 1 position, 0 force
  VecX KP, KD, KI;  ///< joint-space PID of the position part (per joint)
  VecX KPF, KIF;    ///< force P and I per task row
  VecX lim;         ///< |e_F| clamp before integration per task row (inf: none)
  VecX Kvf;         ///< damping in the force directions per task row (0: none)
  VecX F_a;         ///< constant force reference per task row (robot on environment), N
};

/// Hybrid position/force control (§3.5 [R], Raibert–Craig), all in the base frame (K_c = K_0):
///   Δq = J⁻¹ S (x_a − x), Δq̇ = J⁻¹ S (ẋ_a − ẋ)
///   τ = K_P Δq + K_I ∫Δq + K_D Δq̇ + Jᵀ[(I − S)F_a + K_PF e_F + K_IF ∫lim(e_F)] + ĝ(q) − Jᵀ(I − S)K_vF ẋ
/// with e_F = (I − S)(F_a − F) and F the force the robot exerts on the environment, read from the
/// sensor model (the environment evaluated at the sampled state). J must be square.
class HybridPositionForce final : public Controller {
 public:
  HybridPositionForce(const Robot& model, TaskSpace task, Reference reference, HybridGains gains,
                      std::vector<ContactPlane> environment);
  void reset() override;
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;
  /// The measured force per task row.
  std::vector<std::string> signalNames() const override;
  void signals(VecX& out) const override;

 private:
  Robot model_;
  TaskSpace task_;
  Reference ref_;
  HybridGains g_;
  std::vector<ContactPlane> env_;
  KinematicsData kin_;
  DynamicsWorkspace ws_;
  TaskState st_;
  Eigen::PartialPivLU<MatX> lu_;
  VecX xa_, xda_, xdda_, dq_, dqd_, iq_, eF_, iF_, F_, Fcmd_, g_q_, tmp_;
  double t_prev_ = 0;
  bool started_ = false;
};

/// The force the robot exerts on the environment in the task rows (position rows only; 0 for
/// rotation rows): −f_env at the TCP.
void sensedForce(const Robot& robot, const TaskSpace& task, const std::vector<ContactPlane>& planes,
                 KinematicsData& kin, const VecX& q, const VecX& qd, VecX& F);

}  // namespace trajkit

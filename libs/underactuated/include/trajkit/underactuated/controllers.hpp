#pragma once
// Controllers of the space robot (spec/60 §4, §5): continuous laws u(t, q, q̇, z) with optional
// internal states z (the momentum-completed reference), evaluated by the simulator at every
// integrator stage.
#include <functional>
#include <memory>

#include "trajkit/core/types.hpp"
#include "trajkit/underactuated/references.hpp"
#include "trajkit/underactuated/space_robot.hpp"

namespace trajkit::underactuated {

class SpaceController {
 public:
  virtual ~SpaceController() = default;
  /// Number of internal states z the simulator integrates with the robot.
  virtual int stateCount() const { return 0; }
  virtual VecX initialState(const Vec3d& /*q0*/, const Vec3d& /*qd0*/) const { return VecX(0); }
  /// The input u and ż at (t, q, q̇, z).
  virtual void evaluate(double t, const Vec3d& q, const Vec3d& qd, const VecX& z, Vec2& u, VecX& zdot) const = 0;
  /// The desired configuration and rate at (t, z), if the law has one (for logs and errors).
  virtual bool desired(double /*t*/, const VecX& /*z*/, Vec3d& /*q_d*/, Vec3d& /*qd_d*/) const { return false; }
  /// The desired end-effector position at t, if the law tracks one.
  virtual bool desiredEndEffector(double /*t*/, const VecX& /*z*/, Vec2& /*p_d*/) const { return false; }
};

/// u = u(t): no feedback (the §3 simulation cases).
class OpenLoopInput final : public SpaceController {
 public:
  explicit OpenLoopInput(std::function<Vec2(double)> u) : u_(std::move(u)) {}
  void evaluate(double t, const Vec3d&, const Vec3d&, const VecX&, Vec2& u, VecX& zdot) const override {
    u = u_(t);
    zdot.resize(0);
  }

 private:
  std::function<Vec2(double)> u_;
};

/// The completed reference q_d = (q0_d, q_a,d) of spec/60 §5.3 steps 1–2 and 5.
struct CompletedReference {
  Vec3d q, qd, qdd;
};

class MomentumReference {
 public:
  virtual ~MomentumReference() = default;
  virtual int stateCount() const = 0;
  virtual VecX initialState(const Vec3d& q0) const = 0;
  /// The reference at (t, z) and ż. Throws Numerical (naming t) where it cannot be continued.
  virtual CompletedReference evaluate(double t, const VecX& z, VecX& zdot) const = 0;
  virtual bool endEffector(double /*t*/, Vec2& /*p_d*/) const { return false; }
};

/// Joint reference q_a,d(t) completed by the momentum L0 (§5.3 step 2):
///   q̇0_d = (L0 − M01 q̇1_d − M02 q̇2_d)/M00,  q̈0_d = −(M01 q̈1_d + M02 q̈2_d + C0(q_d, q̇_d))/M00,
/// q0_d = q0(0) + ∫ q̇0_d (z = [q0_d]).
class JointMomentumReference final : public MomentumReference {
 public:
  JointMomentumReference(std::shared_ptr<const PlanarFreeFloating2Link> model, std::shared_ptr<const Path2> qa, double L0);
  int stateCount() const override { return 1; }
  VecX initialState(const Vec3d& q0) const override { return VecX::Constant(1, q0[0]); }
  CompletedReference evaluate(double t, const VecX& z, VecX& zdot) const override;

 private:
  std::shared_ptr<const PlanarFreeFloating2Link> model_;
  std::shared_ptr<const Path2> qa_;
  double L0_;
};

/// End-effector reference p_d(t) turned into joint references through the generalised
/// Jacobian (§5.3 step 5): q̇_a,d = J*⁻¹(ṗ_d − J_0 L0/M00), q̈_a,d = J*⁻¹(p̈_d − J_E b − J̇_E q̇_d)
/// with b = (−C0/M00, 0, 0); z = q_d (base angle and joints integrated from q(0)).
/// Throws Numerical naming t where |det J*| < `singular_tol` (a dynamic singularity).
class TaskMomentumReference final : public MomentumReference {
 public:
  TaskMomentumReference(std::shared_ptr<const PlanarFreeFloating2Link> model, std::shared_ptr<const Path2> p, double L0,
                        double singular_tol = 1e-6);
  int stateCount() const override { return 3; }
  VecX initialState(const Vec3d& q0) const override { return q0; }
  CompletedReference evaluate(double t, const VecX& z, VecX& zdot) const override;
  bool endEffector(double t, Vec2& p_d) const override;

 private:
  std::shared_ptr<const PlanarFreeFloating2Link> model_;
  std::shared_ptr<const Path2> p_;
  double L0_, singular_tol_;
};

/// Feedback of the actuated coordinates on a momentum-completed reference (§5.3 step 4).
enum class ActuatedLaw {
  /// (WB) û = u_ff + P e_a + D ė_a, u_ff = H^T [M(q_d) q̈_d + C(q_d, q̇_d)] (2.14 on the completed q_d)
  UnderactuatedWenBayard,
  /// (PFL) û = M̄(q) v + c̄(q, q̇), v = q̈_a,d + D ė_a + P e_a: ë_a + D ė_a + P e_a = 0 exactly
  CollocatedPfl,
};

class MomentumTrackingController final : public SpaceController {
 public:
  MomentumTrackingController(std::shared_ptr<const PlanarFreeFloating2Link> model,
                             std::shared_ptr<const MomentumReference> reference, ActuatedLaw law, const Mat2& P,
                             const Mat2& D);
  int stateCount() const override { return reference_->stateCount(); }
  VecX initialState(const Vec3d& q0, const Vec3d&) const override { return reference_->initialState(q0); }
  void evaluate(double t, const Vec3d& q, const Vec3d& qd, const VecX& z, Vec2& u, VecX& zdot) const override;
  bool desired(double t, const VecX& z, Vec3d& q_d, Vec3d& qd_d) const override;
  bool desiredEndEffector(double t, const VecX& z, Vec2& p_d) const override;

 private:
  std::shared_ptr<const PlanarFreeFloating2Link> model_;
  std::shared_ptr<const MomentumReference> reference_;
  ActuatedLaw law_;
  Mat2 P_, D_;
};

/// Task-space decoupling (§5.3, alternative): the base rotation left free,
///   u = D⁻¹ (p̈_d + K_D ė + K_P e − J̇_E q̇ + J_E M⁻¹ C),  e = p_d − p_E,
/// so that ë + K_D ė + K_P e = 0. Throws Numerical naming t where |det D| < `singular_tol`.
class TaskSpaceDecouplingController final : public SpaceController {
 public:
  TaskSpaceDecouplingController(std::shared_ptr<const PlanarFreeFloating2Link> model, std::shared_ptr<const Path2> p,
                                const Mat2& Kp, const Mat2& Kd, double singular_tol = 1e-6);
  void evaluate(double t, const Vec3d& q, const Vec3d& qd, const VecX& z, Vec2& u, VecX& zdot) const override;
  bool desiredEndEffector(double t, const VecX& z, Vec2& p_d) const override;

 private:
  std::shared_ptr<const PlanarFreeFloating2Link> model_;
  std::shared_ptr<const Path2> p_;
  Mat2 Kp_, Kd_;
  double singular_tol_;
};

/// Servo-constraint control (§4) of the robot linearised at rest at q*: the open-loop solution
/// of M(q*) q̈ = H u, A q = y_d, u = (A M(q*)⁻¹ H)⁻¹ ÿ_d (§4.4, consistent initial data), plus
/// the PD correction û = u + P e + D ė, e = y_d − A q (4.5).
class LaplaceServoController final : public SpaceController {
 public:
  LaplaceServoController(std::shared_ptr<const PlanarFreeFloating2Link> model, const Vec3d& q_star, const Mat23& A,
                         std::shared_ptr<const Path2> y_d, const Mat2& P, const Mat2& D);
  void evaluate(double t, const Vec3d& q, const Vec3d& qd, const VecX& z, Vec2& u, VecX& zdot) const override;
  /// (A M(q*)⁻¹ H)⁻¹ = M̄(q*) for A = H^T.
  const Mat2& inverseW() const { return W_inv_; }

 private:
  std::shared_ptr<const Path2> y_d_;
  Mat23 A_;
  Mat2 W_inv_, P_, D_;
};

/// The fully actuated Wen–Bayard law (2.14) for M(q) q̈ + C(q, q̇) = u (n inputs):
///   û = M(q_d) q̈_d + C(q_d, q̇_d) + G(q) + P e + D ė, e = q_d − q (G ≡ 0 here).
/// It needs u ∈ ℝⁿ; the space robot (m = 2 < n = 3) uses MomentumTrackingController instead.
struct FullyActuatedModel {
  std::function<MatX(const VecX&)> M;
  std::function<VecX(const VecX&, const VecX&)> C;  ///< the C vector = C_mat(q, q̇) q̇
};
VecX wenBayardControl(const FullyActuatedModel& model, const VecX& q, const VecX& qd, const VecX& q_d,
                      const VecX& qd_d, const VecX& qdd_d, const MatX& P, const MatX& D);

}  // namespace trajkit::underactuated

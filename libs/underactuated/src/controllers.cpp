#include "trajkit/underactuated/controllers.hpp"

#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "trajkit/core/error.hpp"

namespace trajkit::underactuated {

namespace {
std::string timeText(double t) {
  std::ostringstream s;
  s.precision(6);
  s << "t = " << t << " s";
  return s.str();
}
}  // namespace

JointMomentumReference::JointMomentumReference(std::shared_ptr<const PlanarFreeFloating2Link> model,
                                               std::shared_ptr<const Path2> qa, double L0)
    : model_(std::move(model)), qa_(std::move(qa)), L0_(L0) {}

CompletedReference JointMomentumReference::evaluate(double t, const VecX& z, VecX& zdot) const {
  Vec2 p, v, a;
  qa_->evaluate(t, p, v, a);
  CompletedReference r;
  r.q << z[0], p;
  const Mat3d M = model_->massMatrix(r.q);  // depends on q_a,d only
  r.qd << (L0_ - M(0, 1) * v[0] - M(0, 2) * v[1]) / M(0, 0), v;  // §5.3 step 2
  const double C0 = model_->coriolisVector(r.q, r.qd)[0];
  r.qdd << -(M(0, 1) * a[0] + M(0, 2) * a[1] + C0) / M(0, 0), a;  // row 0 of (3.16)
  zdot = VecX::Constant(1, r.qd[0]);
  return r;
}

TaskMomentumReference::TaskMomentumReference(std::shared_ptr<const PlanarFreeFloating2Link> model,
                                             std::shared_ptr<const Path2> p, double L0, double singular_tol)
    : model_(std::move(model)), p_(std::move(p)), L0_(L0), singular_tol_(singular_tol) {}

CompletedReference TaskMomentumReference::evaluate(double t, const VecX& z, VecX& zdot) const {
  Vec2 p, v, a;
  p_->evaluate(t, p, v, a);
  CompletedReference r;
  r.q = z.head<3>();
  const Mat3d M = model_->massMatrix(r.q);
  const Mat23 J = model_->endEffectorJacobian(r.q);
  const Mat2 Js = model_->generalizedJacobian(r.q);
  const double det = Js.determinant();
  if (!(std::abs(det) > singular_tol_)) {
    std::ostringstream s;
    s << "the end-effector reference is unreachable at " << timeText(t) << ": the generalised Jacobian J* is singular (det J* = "
      << det << ", a dynamic singularity, spec/60 §5.3) at q_d = (" << r.q[0] << ", " << r.q[1] << ", " << r.q[2] << ")";
    throwNumerical(s.str());
  }
  const Eigen::PartialPivLU<Mat2> lu(Js);
  const Vec2 qa_dot = lu.solve(v - J.col(0) * L0_ / M(0, 0));  // q̇_a,d = J*⁻¹(ṗ_d − J_0 L0/M00)
  r.qd << model_->baseRateFromMomentum(r.q, qa_dot, L0_), qa_dot;
  const double C0 = model_->coriolisVector(r.q, r.qd)[0];
  const Vec3d b(-C0 / M(0, 0), 0, 0);
  const Vec2 qa_dd = lu.solve(a - J * b - model_->jacobianDotTimesQd(r.q, r.qd));
  r.qdd << -(M(0, 1) * qa_dd[0] + M(0, 2) * qa_dd[1] + C0) / M(0, 0), qa_dd;
  zdot = r.qd;
  return r;
}

bool TaskMomentumReference::endEffector(double t, Vec2& p_d) const {
  Vec2 v, a;
  p_->evaluate(t, p_d, v, a);
  return true;
}

MomentumTrackingController::MomentumTrackingController(std::shared_ptr<const PlanarFreeFloating2Link> model,
                                                       std::shared_ptr<const MomentumReference> reference, ActuatedLaw law,
                                                       const Mat2& P, const Mat2& D)
    : model_(std::move(model)), reference_(std::move(reference)), law_(law), P_(P), D_(D) {}

void MomentumTrackingController::evaluate(double t, const Vec3d& q, const Vec3d& qd, const VecX& z, Vec2& u,
                                          VecX& zdot) const {
  const CompletedReference r = reference_->evaluate(t, z, zdot);
  const Vec2 e = r.q.tail<2>() - q.tail<2>(), ed = r.qd.tail<2>() - qd.tail<2>();
  if (law_ == ActuatedLaw::UnderactuatedWenBayard) {
    // u_ff = H^T [M(q_d) q̈_d + C(q_d, q̇_d)] (§5.3 step 3), then (2.14) on the arm coordinates
    const Vec3d ff = model_->massMatrix(r.q) * r.qdd + model_->coriolisVector(r.q, r.qd);
    u = ff.tail<2>() + P_ * e + D_ * ed;
  } else {
    const ReducedDynamics rd = model_->reducedDynamics(q, qd);
    u = rd.M_bar * (r.qdd.tail<2>() + D_ * ed + P_ * e) + rd.c_bar;
  }
}

bool MomentumTrackingController::desired(double t, const VecX& z, Vec3d& q_d, Vec3d& qd_d) const {
  VecX zdot;
  const CompletedReference r = reference_->evaluate(t, z, zdot);
  q_d = r.q;
  qd_d = r.qd;
  return true;
}

bool MomentumTrackingController::desiredEndEffector(double t, const VecX&, Vec2& p_d) const {
  return reference_->endEffector(t, p_d);
}

TaskSpaceDecouplingController::TaskSpaceDecouplingController(std::shared_ptr<const PlanarFreeFloating2Link> model,
                                                             std::shared_ptr<const Path2> p, const Mat2& Kp,
                                                             const Mat2& Kd, double singular_tol)
    : model_(std::move(model)), p_(std::move(p)), Kp_(Kp), Kd_(Kd), singular_tol_(singular_tol) {}

void TaskSpaceDecouplingController::evaluate(double t, const Vec3d& q, const Vec3d& qd, const VecX&, Vec2& u,
                                             VecX& zdot) const {
  zdot.resize(0);
  Vec2 p, v, a;
  p_->evaluate(t, p, v, a);
  const Eigen::LLT<Mat3d> llt(model_->massMatrix(q));
  const Mat23 J = model_->endEffectorJacobian(q);
  const Mat2 D = J * llt.solve(Mat32(model_->inputMatrix()));
  const double det = D.determinant();
  if (!(std::abs(det) > singular_tol_)) {
    std::ostringstream s;
    s << "the end-effector reference is unreachable at " << timeText(t) << ": the decoupling matrix D = J_E M⁻¹ H is singular (det D = "
      << det << ", spec/60 §6.2) at q = (" << q[0] << ", " << q[1] << ", " << q[2] << ")";
    throwNumerical(s.str());
  }
  const Vec2 e = p - model_->endEffector(q), ed = v - J * qd;
  const Vec2 drift = model_->jacobianDotTimesQd(q, qd) - J * llt.solve(model_->coriolisVector(q, qd));
  u = D.partialPivLu().solve(a + Kd_ * ed + Kp_ * e - drift);
}

bool TaskSpaceDecouplingController::desiredEndEffector(double t, const VecX&, Vec2& p_d) const {
  Vec2 v, a;
  p_->evaluate(t, p_d, v, a);
  return true;
}

LaplaceServoController::LaplaceServoController(std::shared_ptr<const PlanarFreeFloating2Link> model, const Vec3d& q_star,
                                               const Mat23& A, std::shared_ptr<const Path2> y_d, const Mat2& P,
                                               const Mat2& D)
    : y_d_(std::move(y_d)), A_(A), P_(P), D_(D) {
  const Mat2 W = A * model->massMatrix(q_star).llt().solve(Mat32(model->inputMatrix()));  // W = A M⁻¹ H
  const Eigen::FullPivLU<Mat2> lu(W);
  if (!lu.isInvertible())
    throwBadInput("the servo constraint A q = y_d is not solvable with relative degree 2: A M(q*)⁻¹ H is singular");
  W_inv_ = lu.inverse();
}

void LaplaceServoController::evaluate(double t, const Vec3d& q, const Vec3d& qd, const VecX&, Vec2& u, VecX& zdot) const {
  zdot.resize(0);
  Vec2 y, yd, ydd;
  y_d_->evaluate(t, y, yd, ydd);
  u = W_inv_ * ydd + P_ * (y - A_ * q) + D_ * (yd - A_ * qd);  // §4.4 solution + PD correction (4.5)
}

VecX wenBayardControl(const FullyActuatedModel& model, const VecX& q, const VecX& qd, const VecX& q_d, const VecX& qd_d,
                      const VecX& qdd_d, const MatX& P, const MatX& D) {
  return model.M(q_d) * qdd_d + model.C(q_d, qd_d) + P * (q_d - q) + D * (qd_d - qd);  // (2.14), G ≡ 0
}

}  // namespace trajkit::underactuated

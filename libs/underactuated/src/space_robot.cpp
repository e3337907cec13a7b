#include "trajkit/underactuated/space_robot.hpp"

#include <string>

#include <Eigen/Cholesky>

#include "trajkit/core/error.hpp"

namespace trajkit::underactuated {

void validate(const SpaceRobotParams& p) {
  if (!std::isfinite(p.phi0)) throwBadInput("phi0 must be a finite angle");
  const char* names[3] = {"0", "1", "2"};
  for (int i = 0; i < 3; ++i) {
    if (!(std::isfinite(p.m[i]) && p.m[i] > 0))
      throwBadInput("mass m" + std::string(names[i]) + " must be positive, got " + std::to_string(p.m[i]));
    if (!(std::isfinite(p.theta[i]) && p.theta[i] > 0))
      throwBadInput("moment of inertia theta" + std::string(names[i]) + " must be positive, got " + std::to_string(p.theta[i]));
    if (!(std::isfinite(p.l[i]) && p.l[i] > 0))
      throwBadInput("length l" + std::string(names[i]) + " must be positive, got " + std::to_string(p.l[i]));
  }
}

SpaceRobotCoefficients coefficients(const SpaceRobotParams& p) {
  const double m0 = p.m[0], m1 = p.m[1], m2 = p.m[2], mT = m0 + m1 + m2;
  const double l0 = p.l[0], l1 = p.l[1], l2 = p.l[2];
  SpaceRobotCoefficients k;
  k.phi0 = p.phi0;
  k.mT = mT;
  // spec/60 §1.6
  k.A0 = p.theta[0] + l0 * l0 * m0 * (m1 + m2) / mT;
  k.A1 = p.theta[1] + l1 * l1 * (m0 * m1 + 4 * m0 * m2 + m1 * m2) / (4 * mT);
  k.A2 = p.theta[2] + l2 * l2 * m2 * (m0 + m1) / (4 * mT);
  k.B01 = l0 * l1 * m0 * (m1 + 2 * m2) / (2 * mT);
  k.B02 = l0 * l2 * m0 * m2 / (2 * mT);
  k.B12 = l1 * l2 * m2 * (2 * m0 + m1) / (4 * mT);
  // p_E (4.11)/(4.18) = [2 l0 m0 e(α0) + l1 (2m0+m1) e(α1) + l2 (2m0+2m1+m2) e(α2)] / (2 m_T)
  k.a0 = l0 * m0 / mT;
  k.a1 = l1 * (2 * m0 + m1) / (2 * mT);
  k.a2 = l2 * (2 * m0 + 2 * m1 + m2) / (2 * mT);
  return k;
}

namespace {
Mat3d toEigen(const Arr33<double>& a) {
  Mat3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = a[i][j];
  return m;
}
Vec3d toEigen(const Arr3<double>& a) { return {a[0], a[1], a[2]}; }
}  // namespace

PlanarFreeFloating2Link::PlanarFreeFloating2Link(const SpaceRobotParams& params) : params_(params) {
  validate(params_);
  k_ = underactuated::coefficients(params_);
}

Mat3d PlanarFreeFloating2Link::massMatrix(const Vec3d& q) const { return toEigen(massMatrixT(k_, toArray(q))); }

Vec3d PlanarFreeFloating2Link::coriolisVector(const Vec3d& q, const Vec3d& qd) const {
  return toEigen(coriolisVectorT(k_, toArray(q), toArray(qd)));
}

Mat3d PlanarFreeFloating2Link::coriolisMatrix(const Vec3d& q, const Vec3d& qd) const {
  // C_mat[i][j] = Σ_k Γ_ijk q̇_k, Γ_ijk = ½(∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i)  (spec/60 §1.6)
  const auto d = massMatrixDerivativesT(k_, toArray(q));
  Mat3d C = Mat3d::Zero();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) C(i, j) += 0.5 * (d[k][i][j] + d[j][i][k] - d[i][j][k]) * qd[k];
  return C;
}

Mat32 PlanarFreeFloating2Link::inputMatrix() {
  Mat32 H;
  H << 0, 0, 1, 0, 0, 1;
  return H;
}

Vec3d PlanarFreeFloating2Link::forwardDynamics(const Vec3d& q, const Vec3d& qd, const Vec2& u) const {
  const Eigen::LLT<Mat3d> llt(massMatrix(q));
  return llt.solve(inputMatrix() * u - coriolisVector(q, qd));
}

Vec2 PlanarFreeFloating2Link::inverseDynamicsActuated(const Vec3d& q, const Vec3d& qd, const Vec3d& qdd, double tol) const {
  const Vec3d f = massMatrix(q) * qdd + coriolisVector(q, qd);
  if (std::abs(f[0]) > tol)
    throwBadInput("the accelerations violate the unactuated row 0 of M qdd + C = H u (residual " + std::to_string(f[0]) +
                  "): q̈0 is fixed by the momentum");
  return f.tail<2>();
}

double PlanarFreeFloating2Link::kineticEnergy(const Vec3d& q, const Vec3d& qd) const {
  return 0.5 * qd.dot(massMatrix(q) * qd);  // (3.2)
}

double PlanarFreeFloating2Link::angularMomentum(const Vec3d& q, const Vec3d& qd) const {
  return massMatrix(q).row(0).dot(qd);  // p0 = ∂T/∂q̇0 (spec/60 §1.5)
}

Mat23 PlanarFreeFloating2Link::bodyPositionsCoM(const Vec3d& q) const {
  const auto rho = bodyPositionsT(params_, toArray(q));
  Mat23 m;
  for (int i = 0; i < 3; ++i) m.col(i) << rho[i][0], rho[i][1];
  return m;
}

Vec2 PlanarFreeFloating2Link::baseOffset(const Vec3d& q) const { return bodyPositionsCoM(q).col(0); }

Mat23 PlanarFreeFloating2Link::jointPositionsCoM(const Vec3d& q) const {
  const Vec2 r0 = baseOffset(q);
  const double a0 = params_.phi0 + q[0], a1 = q[0] + q[1];
  Mat23 m;
  m.col(0) = r0;
  m.col(1) = r0 + params_.l[0] * Vec2(std::cos(a0), std::sin(a0));
  m.col(2) = m.col(1) + params_.l[1] * Vec2(std::cos(a1), std::sin(a1));
  return m;
}

Vec2 PlanarFreeFloating2Link::endEffector(const Vec3d& q) const {
  const auto p = endEffectorT(k_, toArray(q));
  return {p[0], p[1]};
}

Mat23 PlanarFreeFloating2Link::endEffectorJacobian(const Vec3d& q) const {
  const auto J = endEffectorJacobianT(k_, toArray(q));
  Mat23 m;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = J[r][c];
  return m;
}

Vec2 PlanarFreeFloating2Link::jacobianDotTimesQd(const Vec3d& q, const Vec3d& qd) const {
  const double al[3] = {k_.phi0 + q[0], q[0] + q[1], q[0] + q[1] + q[2]};
  const double w[3] = {qd[0], qd[0] + qd[1], qd[0] + qd[1] + qd[2]};
  const double a[3] = {k_.a0, k_.a1, k_.a2};
  Vec2 r = Vec2::Zero();
  for (int i = 0; i < 3; ++i) r -= a[i] * w[i] * w[i] * Vec2(std::cos(al[i]), std::sin(al[i]));
  return r;
}

ReducedDynamics PlanarFreeFloating2Link::reducedDynamics(const Vec3d& q, const Vec3d& qd) const {
  const Mat3d M = massMatrix(q);
  const Vec3d C = coriolisVector(q, qd);
  const Vec2 Ma0 = M.block<2, 1>(1, 0);
  ReducedDynamics r;
  r.M_bar = M.block<2, 2>(1, 1) - Ma0 * Ma0.transpose() / M(0, 0);  // M̄ = M_aa − M_a0 M_0a / M00
  r.c_bar = C.tail<2>() - Ma0 * C[0] / M(0, 0);                        // c̄ = C_a − M_a0 C0 / M00
  return r;
}

Mat2 PlanarFreeFloating2Link::generalizedJacobian(const Vec3d& q) const {
  const Mat3d M = massMatrix(q);
  const Mat23 J = endEffectorJacobian(q);
  return J.rightCols<2>() - J.col(0) * M.block<1, 2>(0, 1) / M(0, 0);  // J* = J_a − J_0 M_0a / M00
}

Mat2 PlanarFreeFloating2Link::decouplingMatrix(const Vec3d& q) const {
  const Eigen::LLT<Mat3d> llt(massMatrix(q));
  return endEffectorJacobian(q) * llt.solve(Mat32(inputMatrix()));  // D = J_E M⁻¹ H (§6.2)
}

double PlanarFreeFloating2Link::baseRateFromMomentum(const Vec3d& q, const Vec2& qa_dot, double L0) const {
  const Mat3d M = massMatrix(q);
  return (L0 - M(0, 1) * qa_dot[0] - M(0, 2) * qa_dot[1]) / M(0, 0);
}

}  // namespace trajkit::underactuated

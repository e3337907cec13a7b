#include "trajkit/control/compliance.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <string>

#include "trajkit/core/error.hpp"
#include "trajkit/core/rotation.hpp"

namespace trajkit::control {
namespace {

void checkStiffnesses(const Mat6X& J, const VecX& k) {
  if (k.size() != J.cols())
    throwBadInput("compliance: " + std::to_string(k.size()) + " joint stiffnesses for a " + std::to_string(J.cols()) +
                  "-column Jacobian");
  for (Eigen::Index i = 0; i < k.size(); ++i)
    if (!(k[i] > 0) || !std::isfinite(k[i]))
      throwBadInput("compliance: joint stiffness k" + std::to_string(i + 1) + " = " + std::to_string(k[i]) +
                    " must be positive and finite");
}

}  // namespace

Mat6 complianceMatrix(const Mat6X& J, const VecX& k) {
  checkStiffnesses(J, k);
  return J * k.cwiseInverse().asDiagonal() * J.transpose();  // (6.11)
}

Mat6 stiffnessMatrix(const Mat6X& J, const VecX& k) {
  checkStiffnesses(J, k);
  if (J.cols() != 6) throwNumerical("stiffness matrix (6.10) needs a square 6×6 Jacobian, got 6×" + std::to_string(J.cols()));
  const Mat6 Jsq = J;
  const Eigen::FullPivLU<Mat6> lu(Jsq);
  if (!lu.isInvertible()) throwNumerical("stiffness matrix (6.10): the Jacobian is singular");
  const Mat6 Jinv = lu.inverse();
  return Jinv.transpose() * k.asDiagonal() * Jinv;  // (6.10)
}

Mat6X shiftJacobian(const Mat6X& J, const Vec3& r) {
  Mat6X Jr = J;
  Jr.topRows<3>() -= skew(r) * J.bottomRows<3>();  // (6.16), (6.19)
  return Jr;
}

Mat6 shiftPoint(const Mat6& C, const Vec3& r) {
  const Mat3 R = skew(r);
  const Mat3 C11 = C.topLeftCorner<3, 3>(), C12 = C.topRightCorner<3, 3>(), C22 = C.bottomRightCorner<3, 3>();
  Mat6 Cr;  // (6.22)
  Cr.topLeftCorner<3, 3>() = C11 - R * C12.transpose() - C12 * R.transpose() + R * C22 * R.transpose();
  Cr.topRightCorner<3, 3>() = C12 - R * C22;
  Cr.bottomLeftCorner<3, 3>() = C12.transpose() - C22 * R.transpose();
  Cr.bottomRightCorner<3, 3>() = C22;
  return Cr;
}

std::optional<Vec3> complianceCentre(const Mat6& C, double tolerance) {
  // (6.23): [r×]C22 = C12 column by column, r × c_j = −[c_j×] r = C12_j: 9 equations in r.
  const Mat3 C12 = C.topRightCorner<3, 3>(), C22 = C.bottomRightCorner<3, 3>();
  Eigen::Matrix<double, 9, 3> A;
  Eigen::Matrix<double, 9, 1> b;
  for (int j = 0; j < 3; ++j) {
    A.middleRows<3>(3 * j) = -skew(Vec3(C22.col(j)));
    b.segment<3>(3 * j) = C12.col(j);
  }
  const double scale = std::max(C12.norm(), C22.norm());
  if (!(scale > 0)) return Vec3::Zero();  // no coupling and no rotation: every point is a centre
  Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix<double, 9, 3>> cod(A);
  cod.setThreshold(1e-12);
  const Vec3 r = cod.solve(b);  // minimum norm where r is not unique (planar: r_z free (6.29))
  if ((C12 - skew(r) * C22).norm() > tolerance * scale) return std::nullopt;
  return r;
}

double virtualCompliance(const Mat6& C, const Vec3& r, const Vec3& n) {
  const Mat6 Cr = shiftPoint(C, r);
  return n.dot(Cr.topLeftCorner<3, 3>() * n);  // (6.30), (6.31)
}

Vec3 virtualComplianceGradient(const Mat6& C, const Vec3& r, const Vec3& n) {
  const Mat3 N = skew(n);
  const Mat3 C12 = C.topRightCorner<3, 3>(), C22 = C.bottomRightCorner<3, 3>();
  return 2.0 * (N * C12.transpose() * n + N.transpose() * C22 * N * r);  // corrected (6.33)
}

ExtremalDirections extremalDirections(const Mat6& C, const Vec3& r) {
  const Mat3 C11r = shiftPoint(C, r).topLeftCorner<3, 3>();
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (C11r + C11r.transpose()));  // (6.34a)
  return {eig.eigenvalues(), eig.eigenvectors()};
}

Mat6 inverseInertia(const Mat6X& J, const MatX& H) {
  if (H.rows() != J.cols() || H.cols() != J.cols())
    throwBadInput("inverse inertia: H is " + std::to_string(H.rows()) + "×" + std::to_string(H.cols()) + " for a " +
                  std::to_string(J.cols()) + "-column Jacobian");
  const Eigen::LLT<MatX> llt(H);
  if (llt.info() != Eigen::Success) throwNumerical("inverse inertia (6.36): H is not positive definite");
  return J * llt.solve(J.transpose());  // G = J H⁻¹ Jᵀ
}

std::optional<Vec3> generalizedCentroid(const Mat6X& J, const MatX& H, double tolerance) {
  return complianceCentre(inverseInertia(J, H), tolerance);
}

}  // namespace trajkit::control

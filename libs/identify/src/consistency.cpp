// Pseudo-inertia, log-Cholesky inverse, projection and consistency classes (spec/90 §6.4.2, §6.5).
#include "trajkit/identify/consistency.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "trajkit/core/error.hpp"

namespace trajkit::identify {
namespace {

Eigen::Matrix3d inertiaMatrix(const Vec10& p) {  // K with the (3.2) signs
  Eigen::Matrix3d K;
  K << p[4], -p[7], -p[8], -p[7], p[5], -p[9], -p[8], -p[9], p[6];
  return K;
}

}  // namespace

Eigen::Matrix4d pseudoInertia(const Vec10& p) {
  const Eigen::Matrix3d K = inertiaMatrix(p);
  Eigen::Matrix4d J;
  J.topLeftCorner<3, 3>() = 0.5 * K.trace() * Eigen::Matrix3d::Identity() - K;
  J.topRightCorner<3, 1>() = p.segment<3>(1);
  J.bottomLeftCorner<1, 3>() = p.segment<3>(1).transpose();
  J(3, 3) = p[0];
  return J;
}

Vec10 fromPseudoInertia(const Eigen::Matrix4d& J) {
  const Eigen::Matrix3d S = J.topLeftCorner<3, 3>();
  const Eigen::Matrix3d K = S.trace() * Eigen::Matrix3d::Identity() - S;
  Vec10 p;
  p << J(3, 3), J(0, 3), J(1, 3), J(2, 3), K(0, 0), K(1, 1), K(2, 2), -K(0, 1), -K(0, 2), -K(1, 2);
  return p;
}

Vec10 standardToLogCholesky(const Vec10& p) {
  const Eigen::Matrix4d J = pseudoInertia(p);
  Eigen::Matrix4d E = Eigen::Matrix4d::Zero();
  for (int i = 0; i < 4; ++i) E(i, 3 - i) = 1;
  Eigen::LLT<Eigen::Matrix4d> llt(E * J * E);
  if (llt.info() != Eigen::Success || !p.allFinite())
    throwBadInput("the link parameters are not physically consistent (pseudo-inertia not positive definite)");
  const Eigen::Matrix4d L = llt.matrixL();
  const Eigen::Matrix4d U = E * L * E;  // upper triangular, U Uᵀ = J
  const double u44 = U(3, 3);
  Vec10 th;
  th << std::log(u44), std::log(U(0, 0) / u44), std::log(U(1, 1) / u44), std::log(U(2, 2) / u44), U(0, 1) / u44,
      U(1, 2) / u44, U(0, 2) / u44, U(0, 3) / u44, U(1, 3) / u44, U(2, 3) / u44;
  return th;
}

Vec10 projectToConsistent(const Vec10& p, double relFloor) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(pseudoInertia(p));
  Eigen::Vector4d l = es.eigenvalues();
  const double lmax = std::max(l.maxCoeff(), 1e-300);
  l = l.cwiseMax(relFloor * lmax);
  return fromPseudoInertia(es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose());
}

const char* consistencyName(ConsistencyClass c) {
  switch (c) {
    case ConsistencyClass::Full: return "fully_consistent";
    case ConsistencyClass::Semi: return "semi_consistent";
    case ConsistencyClass::Inconsistent: return "inconsistent";
  }
  return "inconsistent";
}

LinkConsistency checkLink(const Vec10& p, int link) {
  LinkConsistency c;
  c.link = link;
  const double m = p[0];
  c.massPositive = m > 0;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(pseudoInertia(p), Eigen::EigenvaluesOnly);
  c.pseudoMinEig = es.eigenvalues()[0];
  c.pseudoMinOverMax = es.eigenvalues()[3] != 0 ? es.eigenvalues()[0] / es.eigenvalues()[3] : 0;
  if (!c.massPositive) {
    c.principalMoments.setConstant(std::numeric_limits<double>::quiet_NaN());
    c.triangleMargin = std::numeric_limits<double>::quiet_NaN();
    c.cls = ConsistencyClass::Inconsistent;
    return c;
  }
  // I_c = K − m [ρ×]ᵀ[ρ×], ρ = h/m   (3.7)
  const Eigen::Vector3d h = p.segment<3>(1);
  const Eigen::Matrix3d Ic = inertiaMatrix(p) - (h.squaredNorm() * Eigen::Matrix3d::Identity() - h * h.transpose()) / m;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ei(Ic, Eigen::EigenvaluesOnly);
  c.principalMoments = ei.eigenvalues();
  const double tr = Ic.trace();
  const double tol = 1e-9 * std::abs(tr);
  const double l1 = c.principalMoments[0], l2 = c.principalMoments[1], l3 = c.principalMoments[2];
  c.triangleMargin = tr != 0 ? (l1 + l2 - l3) / tr : 0;
  if (l1 + l2 > l3 - tol) c.cls = ConsistencyClass::Full;
  else if (l1 > -tol) c.cls = ConsistencyClass::Semi;
  else c.cls = ConsistencyClass::Inconsistent;
  return c;
}

ConsistencyReport checkConsistency(const Model& model, const VecX& p) {
  ConsistencyReport r;
  for (int s = 0; s < model.n; ++s) r.links.push_back(checkLink(p.segment<10>(10 * s), s + 1));
  for (int j = 0; j < model.n; ++j) {
    JointConsistency jc;
    jc.joint = j + 1;
    if (model.fvBegin >= 0) jc.fvNonneg = p[model.fvBegin + j] >= 0;
    if (model.fcBegin >= 0) jc.fcNonneg = p[model.fcBegin + j] >= 0;
    if (model.iaBegin >= 0) jc.iaNonneg = p[model.iaBegin + j] >= 0;
    r.joints.push_back(jc);
  }
  return r;
}

}  // namespace trajkit::identify

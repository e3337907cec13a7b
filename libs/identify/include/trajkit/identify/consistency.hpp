#pragma once
// Physical consistency of link parameters (spec/90 §6.4.2, §6.5): the pseudo-inertia
// J = [Σ h; hᵀ m] (Wensing et al. 2018), its log-Cholesky coordinates (Rucker & Wensing 2022)
// and the per-link / per-joint consistency report.
#include <cmath>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "trajkit/identify/model.hpp"

namespace trajkit::identify {

using Vec10 = Eigen::Matrix<double, 10, 1>;

/// p_s(θ) in closed form (§6.4.2), θ = [α, d1, d2, d3, s12, s23, s13, t1, t2, t3],
/// p_s = [m, mx, my, mz, Kx, Ky, Kz, Kxy, Kxz, Kyz] (positive products). Every θ gives J ≻ 0.
template <class T>
Eigen::Matrix<T, 10, 1> logCholeskyToStandard(const Eigen::Matrix<T, 10, 1>& th) {
  using std::exp;
  const T c = exp(T(2) * th[0]);
  const T e1 = exp(th[1]), e2 = exp(th[2]), e3 = exp(th[3]);
  const T &s12 = th[4], &s23 = th[5], &s13 = th[6], &t1 = th[7], &t2 = th[8], &t3 = th[9];
  Eigen::Matrix<T, 10, 1> p;
  p[0] = c;
  p[1] = c * t1;
  p[2] = c * t2;
  p[3] = c * t3;
  p[4] = c * (s23 * s23 + t2 * t2 + t3 * t3 + e2 * e2 + e3 * e3);
  p[5] = c * (s12 * s12 + s13 * s13 + t1 * t1 + t3 * t3 + e1 * e1 + e3 * e3);
  p[6] = c * (s12 * s12 + s13 * s13 + s23 * s23 + t1 * t1 + t2 * t2 + e1 * e1 + e2 * e2);
  p[7] = c * (s12 * e2 + s13 * s23 + t1 * t2);
  p[8] = c * (s13 * e3 + t1 * t3);
  p[9] = c * (s23 * e3 + t2 * t3);
  return p;
}

/// θ of p_s by the reversed Cholesky factor of J (§6.4.2 "Inverse"); throws Error(BadInput)
/// when J is not positive definite.
Vec10 standardToLogCholesky(const Vec10& p);

/// J = [Σ h; hᵀ m], Σ = ½tr(K) I − K.
Eigen::Matrix4d pseudoInertia(const Vec10& p);
Vec10 fromPseudoInertia(const Eigen::Matrix4d& J);
/// Eigenvalues of J clipped at relFloor·λ_max (§6.4.2 "Projection for priors").
Vec10 projectToConsistent(const Vec10& p, double relFloor = 1e-6);

enum class ConsistencyClass { Full, Semi, Inconsistent };
const char* consistencyName(ConsistencyClass c);  ///< fully_consistent, semi_consistent, inconsistent

struct LinkConsistency {
  int link = 0;  ///< 1-based
  ConsistencyClass cls = ConsistencyClass::Inconsistent;
  bool massPositive = false;
  double pseudoMinEig = 0, pseudoMinOverMax = 0;
  Eigen::Vector3d principalMoments = Eigen::Vector3d::Zero();  ///< ascending; NaN when m ≤ 0
  double triangleMargin = 0;  ///< (λ1 + λ2 − λ3)/tr I_c
};
struct JointConsistency {
  int joint = 0;
  std::optional<bool> fvNonneg, fcNonneg, iaNonneg;  ///< empty when the parameter is not there
};
struct ConsistencyReport {
  std::vector<LinkConsistency> links;
  std::vector<JointConsistency> joints;
  std::optional<bool> wlsRealisable;
};

/// §6.5 for a standard parameter vector of the model's layout.
LinkConsistency checkLink(const Vec10& p, int link);
ConsistencyReport checkConsistency(const Model& model, const VecX& p);

}  // namespace trajkit::identify

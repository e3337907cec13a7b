#pragma once
// The planar free-floating space robot of spec/60: a base (body 0) and a two-link arm, two joint
// actuators, no external force, described in the frame of the system's centre of mass (3 DOF,
// q = (base angle q0, joint 1 q1, joint 2 q2)). Pinocchio style: an immutable model of
// parameters and constant coefficients, free functions templated on the scalar (double, the
// Dual/Taylor numbers of the relative-degree analysis), and a double-valued class for users.
//
// Every formula is the verified compact form of spec/60 §1.6, not the printed appendix F.1 (its
// m22, c1 and c2 are wrong as printed, spec/60 §2.1), and H is 3×2 (not the I2 of (3.17)).
#include <array>
#include <cmath>

#include <Eigen/Core>

namespace trajkit::underactuated {

/// Table 3.1 (spec/60 §1.2) with its printed decimals.
struct SpaceRobotParams {
  double phi0 = M_PI / 6;                     ///< mounting angle of joint 1 on the base, rad
  std::array<double, 3> m{40.0, 4.0, 3.0};    ///< masses m0 (base), m1, m2, kg
  std::array<double, 3> theta{6.667, 0.333, 0.25};  ///< moments of inertia about each CoM, kg m²
  std::array<double, 3> l{1.0, 1.0, 1.0};     ///< l0 (base CoM → joint 1), l1, l2 (link lengths), m
};

/// Throws BadInput unless every m_i, θ_i, l_i is finite and > 0 and φ0 is finite.
void validate(const SpaceRobotParams& p);

/// The constant coefficients of spec/60 §1.6 and of the CoM-frame end-effector position.
struct SpaceRobotCoefficients {
  double phi0 = 0, mT = 0;
  double A0 = 0, A1 = 0, A2 = 0, B01 = 0, B02 = 0, B12 = 0;
  /// p_E = a0 e(α0) + a1 e(α1) + a2 e(α2) (4.11)/(4.18).
  double a0 = 0, a1 = 0, a2 = 0;
};
SpaceRobotCoefficients coefficients(const SpaceRobotParams& p);

template <class T> using Arr2 = std::array<T, 2>;
template <class T> using Arr3 = std::array<T, 3>;
template <class T> using Arr33 = std::array<std::array<T, 3>, 3>;
template <class T> using Arr23 = std::array<std::array<T, 3>, 2>;

// ---------------------------------------------------------------------------------------------
// Templates on the scalar (sin, cos found by ADL for the AD scalars).

/// M(q), spec/60 §1.6 (depends on q1, q2 only: q0 is cyclic).
template <class T>
Arr33<T> massMatrixT(const SpaceRobotCoefficients& k, const Arr3<T>& q) {
  using std::cos;
  const T c01 = cos(k.phi0 - q[1]), c02 = cos(k.phi0 - q[1] - q[2]), c12 = cos(q[2]);
  Arr33<T> M;
  M[0][0] = k.A0 + k.A1 + k.A2 + 2 * k.B01 * c01 + 2 * k.B02 * c02 + 2 * k.B12 * c12;
  M[0][1] = k.A1 + k.A2 + k.B01 * c01 + k.B02 * c02 + 2 * k.B12 * c12;
  M[0][2] = k.A2 + k.B02 * c02 + k.B12 * c12;
  M[1][1] = k.A1 + k.A2 + 2 * k.B12 * c12;
  M[1][2] = k.A2 + k.B12 * c12;
  M[2][2] = T(k.A2);
  M[1][0] = M[0][1];
  M[2][0] = M[0][2];
  M[2][1] = M[1][2];
  return M;
}

/// The Coriolis/centripetal vector C(q, q̇) of M q̈ + C = H u (3.16), spec/60 §1.6.
template <class T>
Arr3<T> coriolisVectorT(const SpaceRobotCoefficients& k, const Arr3<T>& q, const Arr3<T>& v) {
  using std::sin;
  const T s01 = sin(k.phi0 - q[1]), s02 = sin(k.phi0 - q[1] - q[2]), s12 = sin(q[2]);
  Arr3<T> C;
  C[0] = k.B01 * s01 * v[1] * (2 * v[0] + v[1]) + k.B02 * s02 * (v[1] + v[2]) * (2 * v[0] + v[1] + v[2]) -
         k.B12 * s12 * v[2] * (2 * v[0] + 2 * v[1] + v[2]);
  C[1] = -(k.B01 * s01 + k.B02 * s02) * v[0] * v[0] - k.B12 * s12 * v[2] * (2 * v[0] + 2 * v[1] + v[2]);
  C[2] = -k.B02 * s02 * v[0] * v[0] + k.B12 * s12 * (v[0] + v[1]) * (v[0] + v[1]);
  return C;
}

/// ∂M/∂q_j (j = 0, 1, 2), from ∂c01/∂q1 = s01, ∂c02/∂q1 = ∂c02/∂q2 = s02, ∂c12/∂q2 = −s12.
template <class T>
std::array<Arr33<T>, 3> massMatrixDerivativesT(const SpaceRobotCoefficients& k, const Arr3<T>& q) {
  using std::sin;
  const T s01 = sin(k.phi0 - q[1]), s02 = sin(k.phi0 - q[1] - q[2]), s12 = sin(q[2]);
  std::array<Arr33<T>, 3> d;
  for (auto& m : d)
    for (auto& row : m) row.fill(T(0));
  Arr33<T>& d1 = d[1];
  d1[0][0] = 2 * k.B01 * s01 + 2 * k.B02 * s02;
  d1[0][1] = k.B01 * s01 + k.B02 * s02;
  d1[0][2] = k.B02 * s02;
  Arr33<T>& d2 = d[2];
  d2[0][0] = 2 * k.B02 * s02 - 2 * k.B12 * s12;
  d2[0][1] = k.B02 * s02 - 2 * k.B12 * s12;
  d2[0][2] = k.B02 * s02 - k.B12 * s12;
  d2[1][1] = -2 * k.B12 * s12;
  d2[1][2] = -k.B12 * s12;
  for (int j = 1; j < 3; ++j) {
    d[j][1][0] = d[j][0][1];
    d[j][2][0] = d[j][0][2];
    d[j][2][1] = d[j][1][2];
  }
  return d;
}

/// End effector relative to the system CoM, non-rotating frame: (4.11), (4.18).
template <class T>
Arr2<T> endEffectorT(const SpaceRobotCoefficients& k, const Arr3<T>& q) {
  using std::cos;
  using std::sin;
  const T a0 = k.phi0 + q[0], a1 = q[0] + q[1], a2 = q[0] + q[1] + q[2];
  return {k.a0 * cos(a0) + k.a1 * cos(a1) + k.a2 * cos(a2), k.a0 * sin(a0) + k.a1 * sin(a1) + k.a2 * sin(a2)};
}

/// J_E = ∂p_E/∂q (2×3), with ∂e(α)/∂α = E e(α).
template <class T>
Arr23<T> endEffectorJacobianT(const SpaceRobotCoefficients& k, const Arr3<T>& q) {
  using std::cos;
  using std::sin;
  const T a0 = k.phi0 + q[0], a1 = q[0] + q[1], a2 = q[0] + q[1] + q[2];
  // E e(α) = (−sin α, cos α)
  const Arr2<T> t0{-k.a0 * sin(a0), k.a0 * cos(a0)}, t1{-k.a1 * sin(a1), k.a1 * cos(a1)},
      t2{-k.a2 * sin(a2), k.a2 * cos(a2)};
  Arr23<T> J;
  for (int r = 0; r < 2; ++r) {
    J[r][2] = t2[r];
    J[r][1] = t1[r] + t2[r];
    J[r][0] = t0[r] + t1[r] + t2[r];
  }
  return J;
}

/// ρ0, ρ1, ρ2: the bodies' centres of mass relative to the system CoM (3.10)–(3.12).
template <class T>
std::array<Arr2<T>, 3> bodyPositionsT(const SpaceRobotParams& p, const Arr3<T>& q) {
  using std::cos;
  using std::sin;
  const double m0 = p.m[0], m1 = p.m[1], m2 = p.m[2], mT = m0 + m1 + m2;
  const double l0 = p.l[0], l1 = p.l[1], l2 = p.l[2];
  const T a0 = p.phi0 + q[0], a1 = q[0] + q[1], a2 = q[0] + q[1] + q[2];
  const Arr2<T> e0{cos(a0), sin(a0)}, e1{cos(a1), sin(a1)}, e2{cos(a2), sin(a2)};
  std::array<Arr2<T>, 3> rho;
  for (int r = 0; r < 2; ++r) {
    rho[0][r] = -(2 * l0 * (m1 + m2) * e0[r] + l1 * (m1 + 2 * m2) * e1[r] + l2 * m2 * e2[r]) / (2 * mT);
    rho[1][r] = (2 * l0 * m0 * e0[r] + l1 * (m0 - m2) * e1[r] - l2 * m2 * e2[r]) / (2 * mT);
    rho[2][r] = (2 * l0 * m0 * e0[r] + l1 * (2 * m0 + m1) * e1[r] + l2 * (m0 + m1) * e2[r]) / (2 * mT);
  }
  return rho;
}

/// x = A⁻¹ b for a 3×3 matrix by the adjugate (any scalar with + − * /).
template <class T>
Arr3<T> solve3T(const Arr33<T>& A, const Arr3<T>& b) {
  const T c00 = A[1][1] * A[2][2] - A[1][2] * A[2][1];
  const T c01 = A[1][2] * A[2][0] - A[1][0] * A[2][2];
  const T c02 = A[1][0] * A[2][1] - A[1][1] * A[2][0];
  const T det = A[0][0] * c00 + A[0][1] * c01 + A[0][2] * c02;
  const T c10 = A[0][2] * A[2][1] - A[0][1] * A[2][2];
  const T c11 = A[0][0] * A[2][2] - A[0][2] * A[2][0];
  const T c12 = A[0][1] * A[2][0] - A[0][0] * A[2][1];
  const T c20 = A[0][1] * A[1][2] - A[0][2] * A[1][1];
  const T c21 = A[0][2] * A[1][0] - A[0][0] * A[1][2];
  const T c22 = A[0][0] * A[1][1] - A[0][1] * A[1][0];
  // inverse = adjugate / det, adjugate = cofactorᵀ
  return {(c00 * b[0] + c10 * b[1] + c20 * b[2]) / det, (c01 * b[0] + c11 * b[1] + c21 * b[2]) / det,
          (c02 * b[0] + c12 * b[1] + c22 * b[2]) / det};
}

/// q̈ = M⁻¹(H u − C) (4.9), H = [[0,0],[1,0],[0,1]].
template <class T>
Arr3<T> forwardDynamicsT(const SpaceRobotCoefficients& k, const Arr3<T>& q, const Arr3<T>& v, const Arr2<T>& u) {
  const Arr33<T> M = massMatrixT(k, q);
  const Arr3<T> C = coriolisVectorT(k, q, v);
  return solve3T(M, Arr3<T>{-C[0], u[0] - C[1], u[1] - C[2]});
}

// ---------------------------------------------------------------------------------------------
// The double-valued model.

using Vec2 = Eigen::Vector2d;
using Vec3d = Eigen::Vector3d;
using Mat3d = Eigen::Matrix3d;
using Mat2 = Eigen::Matrix2d;
using Mat32 = Eigen::Matrix<double, 3, 2>;
using Mat23 = Eigen::Matrix<double, 2, 3>;

/// M̄ and c̄ of the actuated coordinates (q̈0 eliminated with row 0): M̄ q̈_a + c̄ = u.
struct ReducedDynamics {
  Mat2 M_bar;
  Vec2 c_bar;
};

class PlanarFreeFloating2Link {
 public:
  /// Validates the parameters (BadInput on a non-physical value).
  explicit PlanarFreeFloating2Link(const SpaceRobotParams& params = {});

  const SpaceRobotParams& params() const { return params_; }
  const SpaceRobotCoefficients& coefficients() const { return k_; }

  Mat3d massMatrix(const Vec3d& q) const;
  /// The vector C(q, q̇) of (3.16).
  Vec3d coriolisVector(const Vec3d& q, const Vec3d& qd) const;
  /// The Christoffel matrix C_mat with C_mat q̇ = C(q, q̇) and Ṁ − 2 C_mat skew (2.11).
  Mat3d coriolisMatrix(const Vec3d& q, const Vec3d& qd) const;
  /// H (3×2), spec/60 §1.5.
  static Mat32 inputMatrix();

  Vec3d forwardDynamics(const Vec3d& q, const Vec3d& qd, const Vec2& u) const;
  /// u = H^T (M q̈ + C); throws BadInput if q̈ violates row 0 (the unactuated base) by more than `tol`.
  Vec2 inverseDynamicsActuated(const Vec3d& q, const Vec3d& qd, const Vec3d& qdd, double tol = 1e-9) const;

  double kineticEnergy(const Vec3d& q, const Vec3d& qd) const;
  /// p0 = (M q̇)_0, the angular momentum about the system CoM (conserved for any u).
  double angularMomentum(const Vec3d& q, const Vec3d& qd) const;
  /// ρ0, ρ1, ρ2 (3.10)–(3.12) as the columns of a 2×3 matrix.
  Mat23 bodyPositionsCoM(const Vec3d& q) const;
  /// ρ0: the base CoM relative to the system CoM (r0 = r_S + ρ0).
  Vec2 baseOffset(const Vec3d& q) const;
  /// The positions of joint 1 and joint 2 relative to the system CoM (for drawing).
  Mat23 jointPositionsCoM(const Vec3d& q) const;

  Vec2 endEffector(const Vec3d& q) const;
  Mat23 endEffectorJacobian(const Vec3d& q) const;
  /// J̇_E q̇ = −Σ a_i α̇_i² e(α_i).
  Vec2 jacobianDotTimesQd(const Vec3d& q, const Vec3d& qd) const;

  ReducedDynamics reducedDynamics(const Vec3d& q, const Vec3d& qd) const;
  /// J* = J_a − J_0 M_0a / M00 (spec/60 §5.3 step 5).
  Mat2 generalizedJacobian(const Vec3d& q) const;
  /// D = J_E M⁻¹ H (§6.2): rows (x_E, y_E), columns (u1, u2).
  Mat2 decouplingMatrix(const Vec3d& q) const;
  /// q̇0 = (L0 − M01 q̇1 − M02 q̇2) / M00.
  double baseRateFromMomentum(const Vec3d& q, const Vec2& qa_dot, double L0) const;

 private:
  SpaceRobotParams params_;
  SpaceRobotCoefficients k_;
};

/// Conversions between the array forms of the templates and Eigen.
inline Arr3<double> toArray(const Vec3d& v) { return {v[0], v[1], v[2]}; }

}  // namespace trajkit::underactuated

#pragma once
// The analytic servo-constraint solution by Laplace transform (spec/60 §4, the paper's §2.1):
// M q̈ + B q̇ + K q + G = H u (2.1), servo constraint A q = y_d(t) (2.3), m < n. The corrected
// hypermatrix form of (2.5) (spec/60 §4.2):
//   [ M s² + B s + K  −H ] [Q]   [ M (s q_init + v_init) + B q_init − G/s ]
//   [ A                0 ] [U] = [ Y_d(s)                                  ]
// with its solvability (det P(s) ≢ 0), invariant zeros (roots of det P, reported with their
// sign: a zero with Re s > 0 makes the system non-minimum-phase), the consistency of the
// initial data (otherwise u carries impulses δ and δ̇), the time-domain solution by numerical
// inversion of Q(s), U(s), and the time-domain equivalent (the index-reduced DAE (4.3)).
#include <complex>
#include <functional>
#include <vector>

#include "trajkit/core/types.hpp"
#include "trajkit/underactuated/space_robot.hpp"

namespace trajkit::underactuated {

using VecXc = Eigen::VectorXcd;
using MatXc = Eigen::MatrixXcd;

struct LinearSecondOrderModel {
  MatX M, B, K;  ///< n×n (M invertible)
  VecX G;        ///< n, constant
  MatX H;        ///< n×m
};

/// The space robot linearised at rest at q*: M(q*) q̈ = H u (C is quadratic in q̇, B = K = G = 0, §4.4).
LinearSecondOrderModel linearize(const PlanarFreeFloating2Link& model, const Vec3d& q_star);

/// Impulses of u at t = 0 for inconsistent initial data (relative degree 2, W = A M⁻¹ H invertible):
/// u ⊃ u_ddot δ̇(t) + u_dot δ(t), u_ddot = W⁻¹(y_d(0) − A q_init),
/// u_dot = W⁻¹(ẏ_d(0) − A v_init + A M⁻¹ B M⁻¹ H u_ddot). Both are zero iff the data are consistent.
struct ServoConsistency {
  bool consistent = true;
  VecX impulse_delta_dot, impulse_delta;
  double position_mismatch = 0, velocity_mismatch = 0;  ///< |y_d(0) − A q_init|, |ẏ_d(0) − A v_init|
};

class LaplaceServoSolver {
 public:
  /// Throws BadInput on inconsistent shapes or a singular M.
  LaplaceServoSolver(LinearSecondOrderModel model, MatX A);

  int n() const { return static_cast<int>(model_.M.rows()); }
  int m() const { return static_cast<int>(model_.H.cols()); }

  /// P(s), the (n+m)×(n+m) hypermatrix.
  MatXc hypermatrix(std::complex<double> s) const;
  std::complex<double> detP(std::complex<double> s) const;
  /// det P(s) ≢ 0 (checked at sample points off the axes).
  bool solvable() const;
  /// W = A M⁻¹ H invertible: the constraint has relative degree 2 and the DAE form applies.
  bool relativeDegreeTwo() const { return w_invertible_; }
  /// The finite roots of det P(s) (generalised eigenvalues of the Rosenbrock pencil).
  std::vector<std::complex<double>> invariantZeros() const;
  /// Zeros with Re s > tol (non-minimum-phase: the open-loop u grows).
  std::vector<std::complex<double>> unstableZeros(double tol = 1e-9) const;

  ServoConsistency consistency(const VecX& q_init, const VecX& v_init, const VecX& y0, const VecX& yd0,
                               double tol = 1e-9) const;

  /// Q(s) and U(s) for the reference transform Y_d(s).
  void transform(std::complex<double> s, const VecX& q_init, const VecX& v_init, const VecXc& Yd, VecXc& Q,
                 VecXc& U) const;
  /// q(t), u(t) by the fixed-Talbot inversion of Q(s), U(s) (`nodes` contour points; t > 0).
  void timeDomain(double t, const VecX& q_init, const VecX& v_init,
                  const std::function<VecXc(std::complex<double>)>& Yd, VecX& q, VecX& u, int nodes = 24) const;

  /// The index-reduced DAE input u = W⁻¹ [ÿ_d + A M⁻¹ (B q̇ + K q + G)] (spec/60 §4.3).
  VecX daeInput(const VecX& q, const VecX& qd, const VecX& ydd) const;
  /// q̈ of the model under u.
  VecX acceleration(const VecX& q, const VecX& qd, const VecX& u) const;

  const LinearSecondOrderModel& model() const { return model_; }
  const MatX& A() const { return A_; }
  const MatX& Winverse() const { return W_inv_; }

 private:
  LinearSecondOrderModel model_;
  MatX A_, M_inv_, W_inv_;
  bool w_invertible_ = false;
};

}  // namespace trajkit::underactuated

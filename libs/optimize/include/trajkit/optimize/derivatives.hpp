#pragma once
// Exact derivatives of the inverse (or forward) dynamics (spec/70 §O1, §O2.9): by default the
// analytic rneaDerivatives of libs/dynamics; on request from ceres::Jet passes on the Jet sizes
// libs/dynamics instantiates (6, 12, 18, 21), the 3n directions (q, q̇, q̈) chunked into
// ⌈3n/K⌉ passes. Ceres stays out of this header (the Jet code lives in src/).
#include <memory>

#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit::optimize {

/// τ = ID(q, q̇, q̈) and D = ∂τ/∂(q, q̇, q̈) (n × 3n, row-major: row i, columns q_j, q̇_j, q̈_j).
/// Holds the workspaces; one instance per thread. The robot must outlive it.
class InverseDynamicsJacobian {
 public:
  /// `jet_size` 0 (default): analytic derivatives (rneaDerivatives, about 10× faster than the
  /// Jets); 6, 12, 18 or 21: ceres::Jet passes of that size (chunked), for tests (T-O4: any
  /// chunking, and the analytic form, give the same Jacobian). `forward`: the same for the
  /// forward dynamics q̈ = FD(q, q̇, τ) (§O2.4 FD form): the third argument is τ, the output q̈.
  InverseDynamicsJacobian(const Robot& robot, const DynamicsOptions& options, int jet_size = 0, bool forward = false);
  ~InverseDynamicsJacobian();
  InverseDynamicsJacobian(const InverseDynamicsJacobian&) = delete;
  InverseDynamicsJacobian& operator=(const InverseDynamicsJacobian&) = delete;

  /// tau (n) and dtau (n·3n, row-major).
  void evaluate(const double* q, const double* qd, const double* qdd, double* tau, double* dtau);
  /// tau only, in double.
  void value(const double* q, const double* qd, const double* qdd, double* tau);

  int jetSize() const;  ///< 0 for the analytic derivatives
  int passes() const;   ///< Jet passes per evaluate() (1 for the analytic derivatives)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace trajkit::optimize

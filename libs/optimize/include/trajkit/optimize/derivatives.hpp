#pragma once
// Exact derivatives of the inverse dynamics from ceres::Jet (spec/70 §O1, §O2.9), using the
// Jet sizes libs/dynamics instantiates (6, 12, 18, 21): the 3n directions (q, q̇, q̈) go into
// the smallest instantiated size ≥ 3n, or into ⌈3n/21⌉ passes of Jet<21> beyond 7 joints.
// Ceres stays out of this header (the Jet code lives in src/).
#include <memory>

#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit::optimize {

/// τ = ID(q, q̇, q̈) and D = ∂τ/∂(q, q̇, q̈) (n × 3n, row-major: row i, columns q_j, q̇_j, q̈_j).
/// Holds the workspaces; one instance per thread. The robot must outlive it.
class InverseDynamicsJacobian {
 public:
  /// `jet_size` 0 chooses automatically; 6, 12, 18 or 21 forces that size (chunked passes),
  /// for tests (T-O4: any chunking gives the same Jacobian). `forward`: the same for the
  /// forward dynamics q̈ = FD(q, q̇, τ) (§O2.4 FD form): the third argument is τ, the output q̈.
  InverseDynamicsJacobian(const Robot& robot, const DynamicsOptions& options, int jet_size = 0, bool forward = false);
  ~InverseDynamicsJacobian();
  InverseDynamicsJacobian(const InverseDynamicsJacobian&) = delete;
  InverseDynamicsJacobian& operator=(const InverseDynamicsJacobian&) = delete;

  /// tau (n) and dtau (n·3n, row-major).
  void evaluate(const double* q, const double* qd, const double* qdd, double* tau, double* dtau);
  /// tau only, in double.
  void value(const double* q, const double* qd, const double* qdd, double* tau);

  int jetSize() const;
  int passes() const;  ///< Jet passes per evaluate()

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace trajkit::optimize

#pragma once
// The exact Hessian of the collocation Lagrangian σ f(z) + Σ λ_r g_r(z) (spec/70 §O2.10), lower
// triangle, for the inverse-dynamics form without tool-frame rows:
//   per point p: the lower triangle of its 3n×3n (q, q̇, q̈) block, values −Σ_i λ_{p,i} ∇²ID_i
//     (central differences of the exact gradient λᵀ ∂ID/∂(q, q̇, q̈) from rneaDerivatives,
//     symmetrised; ID is affine in q̈, so the (q̈, q̈) and (q̈, q̇) blocks are exactly 0);
//   the defects' bilinear terms between a free T_φ and q̇ / q̈ (and (T_φ, T_φ) for (LA));
//   the objective's terms (energy / acceleration quadratures, jerk), exactly.
// Each (row, col) pair is given once (Ipopt adds duplicate triplets, §O6.4 item 5).
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "trajkit/dynamics/options.hpp"
#include "trajkit/dynamics/rnea_derivatives.hpp"
#include "trajkit/model/robot.hpp"
#include "trajkit/optimize/collocation_problem.hpp"
#include "trajkit/optimize/objective.hpp"
#include "trajkit/optimize/transcription.hpp"

namespace trajkit::optimize {

class CollocationHessian {
 public:
  /// The transcription the exact Hessian covers: dynamics: inverse, no tool-frame rows.
  static bool supports(const Transcription& tr) { return !tr.forward() && tr.frameRows().empty(); }

  /// The transcription and robot must outlive this object. Throws BadInput when !supports(tr).
  CollocationHessian(const Transcription& tr, const Robot& robot, const DynamicsOptions& dynamics,
                     const ObjectiveWeights& weights, const ObjectiveScales& scales);

  int nonzeros() const { return static_cast<int>(rows_.size()); }
  const std::vector<int>& rows() const { return rows_; }  ///< row ≥ col
  const std::vector<int>& cols() const { return cols_; }
  /// Values in the order of rows()/cols(): ∇²(sigma·f + Σ λ_r g_r) at z.
  void values(const double* z, double sigma, const double* lambda, double* values);
  /// Relative step of the central differences of the ID gradient (absolute step
  /// step·max(1, |x|)); ~eps^(1/3), the error is O(step²).
  static constexpr double kStep = 6e-6;

 private:
  struct Sink;
  /// Calls sink.add(row, col, value) for every term outside the ID blocks (defects, objective).
  template <class S>
  void exactTerms(const double* z, double sigma, const double* lambda, S& sink) const;
  void dynamicsBlocks(const double* z, const double* lambda, double* values);
  int reg(int r, int c);
  int slot(int r, int c) const;

  const Transcription& tr_;
  const Robot& robot_;
  DynamicsOptions dynamics_;
  ObjectiveWeights weights_;
  ObjectiveScales scales_;
  std::vector<int> rows_, cols_;
  std::unordered_map<std::uint64_t, int> slots_;
  RneaDerivativesWorkspace ws_;
  MatX dq_, dqd_, dqdd_;
  VecX q_, qd_, qdd_, gp_, gm_;
  MatX M_;  ///< 3n × 2n: columns ∂(∇λᵀID)/∂x_j for x_j in q, q̇
};

}  // namespace trajkit::optimize

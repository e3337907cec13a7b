#pragma once
// Optimised excitation (spec/90 §4): a finite Fourier series per joint minimising a criterion of
// the base regressor on a time grid (cond, cond + k2/σ_min, BIRDy's cond(WᵀW) + k2/σ_min, or
// −log det WᵀW) under position, velocity and acceleration limits (linear in the coefficients)
// and optional torque limits, from several seeded starts.
//
// Solver (§4.4): Ipopt through optimize::solveNlp (limited-memory Hessian, adaptive μ), with the
// exact criterion gradient of §4.3 (singular-vector formula, Jets over the regressor), the
// limits as rows at the constraint-grid points (linear in the coefficients, constant sparse
// Jacobian; torque rows by Jets), the `start: rest` equalities as linear equality rows. Each
// start is made feasible by the closed-form scaling of §4.2, and so is each returned point
// (Ipopt meets the rows only to its tolerance).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "trajkit/identify/base_parameters.hpp"
#include "trajkit/identify/data.hpp"

namespace trajkit::identify {

enum class ExcitationCriterion { Cond, CondSigma, Birdy, LogDet };
const char* criterionName(ExcitationCriterion c);

struct ExcitationLimits {
  VecX qMin, qMax;   ///< position box (before the margin)
  VecX qdMax, qddMax;
  std::optional<VecX> tauMax;  ///< joint-side torque bound with the nominal model
  double qMargin = 0.05;       ///< δ_q as a fraction of each joint's range
};

struct ExcitationOptions {
  double period = 10;
  int harmonics = 5;
  ExcitationCriterion criterion = ExcitationCriterion::Cond;
  double k2 = 100;
  bool nominalScaling = false;
  int criterionSamples = 200;   ///< K_c per period
  int constraintSamples = 400;  ///< K_g per period
  double vs = 0.01;             ///< tanh width of the Coulomb columns in the criterion
  ExcitationLimits limits;
  bool startAtRest = false;          ///< q̇(0) = q̈(0) = 0
  std::optional<VecX> qStart;        ///< with startAtRest: q(0)
  int starts = 8;
  std::uint64_t seed = 2024;
  std::optional<FourierExcitation> x0;  ///< start 0 (default: q0 at mid-range, a = b = 0.1 u)
  int maxIterations = 300;     ///< Ipopt max_iter per start
  double tol = 1e-6;           ///< Ipopt tol
  double acceptableTol = 1e-4; ///< Ipopt acceptable_tol
  bool progress = false;       ///< one line per start and Ipopt's iterations (every 10th) on stderr
};

struct ExcitationStart {
  /// Ipopt's return status (Solve_Succeeded, Solved_To_Acceptable_Level, ...), except
  /// max_iter_feasible: the iteration limit was reached at a feasible point (§4.4).
  std::string status;
  std::string ipoptStatus;  ///< Ipopt's ApplicationReturnStatus name
  std::string message;      ///< what the status means and what to change (optimize::describe)
  bool converged = false;   ///< optimal or acceptable
  bool feasible = false;    ///< the returned point satisfies every row on the constraint grid
  double value = 0;         ///< J at the returned point (after the feasibility scaling)
  double initialValue = 0;  ///< J at the (scaled) start
  int iterations = 0;
};

struct ExcitationResult {
  FourierExcitation best;
  double value = 0, cond = 0, sigmaMin = 0, condNormalised = 0;
  double initialCond = 0;  ///< κ of start 0 after feasibility scaling
  int bestStart = 0;
  std::vector<ExcitationStart> starts;
  VecX maxAbsQ, maxAbsQd, maxAbsQdd;  ///< on the constraint grid
  double maxViolation = 0;            ///< of the linear rows on the constraint grid (≤ 0: feasible)
  /// Largest excess of the position / velocity / acceleration limits on a grid 8× finer than
  /// the constraint grid (0 when none): what the limits are exceeded by between the samples.
  double maxViolationBetween = 0;
  std::optional<VecX> maxAbsTau;
};

/// J(x) of §4.3 on the criterion grid, with the exact gradient when asked.
double excitationCriterion(const Model& model, const BaseParameterMap& base, const VecX& x,
                           const ExcitationOptions& options, VecX* gradient = nullptr,
                           double* cond = nullptr, double* sigmaMin = nullptr);

/// Largest s ∈ (0, 1] such that q0 + s(q(t) − q0) etc. satisfies the linear constraints on the
/// constraint grid (§4.2). Throws BadInput naming the joint when q0 is outside the box.
double feasibilityScale(const Model& model, const VecX& x, const ExcitationOptions& options);

ExcitationResult optimizeExcitation(const Model& model, const BaseParameterMap& base,
                                    const ExcitationOptions& options);

/// The limits of the robot file (position box, |q̇|, |q̈|); infinite entries are left as they are.
ExcitationLimits limitsFromRobot(const Robot& robot);

}  // namespace trajkit::identify

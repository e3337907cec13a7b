#pragma once
// Physically consistent nonlinear least squares with Ceres (spec/90 §6.4): link parameters in
// log-Cholesky coordinates (every value is fully consistent), rotor inertia and friction bounded
// below by 0, optional robust losses, a prior for the unidentifiable directions (the log-det
// divergence of each link's pseudo-inertia from the prior's, convex in the standard parameters,
// instead of §6.4.3's γ‖θ − θ_prior‖²), a convex Newton start, and the covariance propagated to
// the base parameters. Ceres stays inside src/nls.cpp.
#include <optional>
#include <string>
#include <vector>

#include "trajkit/identify/consistency.hpp"
#include "trajkit/identify/estimators.hpp"

namespace trajkit::identify {

enum class Loss { None, Huber, Cauchy };
const char* lossName(Loss l);

struct NlsOptions {
  /// compressed (mode A, exact, cost independent of N; needs loss None) or rows (mode B, one
  /// residual per sample and joint); Auto = rows iff loss ≠ None.
  enum class Residuals { Auto, Compressed, Rows } residuals = Residuals::Auto;
  Loss loss = Loss::None;
  double lossScale = 0;    ///< 0: 1.345 (Huber), 2.3849 (Cauchy), whitened units
  bool perSample = false;  ///< robust_unit: sample (one block of n residuals per sample)
  double gamma = 1e-4;     ///< prior weight γ: cost γ·D(J_s ‖ J_s^prior) per link (nls.cpp PriorResidual)
  std::optional<VecX> prior;  ///< standard p; default standardFromRobot(model)
  /// LM iterations. Default 1000 rather than spec/90's 200: without the convex start the
  /// directions fixed only by the prior (weight γ) converge slowly (2R at γ = 1e-4: 171
  /// iterations from the prior; 0 from the convex start).
  int maxIterations = 1000;
  int numThreads = 1;
  /// Start Ceres at the optimum of the same cost (mode A data term, no bounds, no loss) found by
  /// damped Newton in the standard parameters, where the cost is convex (nls.cpp ConvexStage);
  /// false: start at the prior (§6.4.3 "Initial point").
  bool convexStart = true;
  bool covariance = true;
  bool scaleCovariance = false;
};

struct NlsResult {
  std::string status;       ///< ok | max_iter
  std::string termination;  ///< Ceres termination type
  std::string residuals;    ///< compressed | rows
  int iterations = 0;
  int convexIterations = 0;     ///< Newton iterations of the convex start (0 without it)
  bool convexConverged = false;  ///< its Newton decrement met the tolerance
  double initialCost = 0, finalCost = 0, timeSeconds = 0;
  VecX p;         ///< standard parameters
  VecX beta;      ///< P_β p
  VecX sdBeta;    ///< NaN where not available
  MatX covBeta;
  MatX covP;      ///< covariance of p (for derived quantities)
  std::vector<bool> atBound;  ///< per standard parameter (only Ia, fv, fc can be true)
  std::vector<Vec10> theta;
  double mahalanobisToWls = 0;
  bool wlsRealisable = false;
  ConsistencyReport consistency;
};

/// §6.4 on the whitened data (σ_j from the WLS estimate `wls`).
NlsResult estimateConsistentNLS(const Model& model, const BaseParameterMap& base, const MatX& Wb, const VecX& y,
                                const LinearEstimate& wls, const NlsOptions& options = {});

/// θ of the prior of link s (§6.4.3): projectToConsistent of the given link, or the default
/// 1 kg body at O_s with Σ = 0.01 I when its mass is not positive.
Vec10 priorTheta(const Vec10& link);

}  // namespace trajkit::identify

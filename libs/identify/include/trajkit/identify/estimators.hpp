#pragma once
// Linear estimators on the base parameters (spec/90 §6.1–§6.3): OLS, WLS with Gautier's
// per-joint noise estimate (or MAD / given / period σ), diagnostics, and the validation
// metrics of §7.1.
#include <string>
#include <vector>

#include "trajkit/identify/base_parameters.hpp"

namespace trajkit::identify {

struct LinearEstimate {
  VecX beta, sd, relSdPercent;  ///< relSdPercent is NaN where β̂_i = 0
  MatX cov;
  VecX sigmaJoint;       ///< WLS: the σ_j used for the weights
  double sigmaPooled = 0;  ///< OLS: √(‖ρ‖²/ν)
  double s2w = 0;          ///< WLS: ‖y_w − W_w β̂‖²/ν
  int dof = 0;             ///< ν = nN − P_b
  VecX residualRms, residualRel;   ///< per joint, §6.3
  std::vector<int> poorlyIdentified;  ///< %σ > 30
  std::vector<std::string> warnings;
};

/// Diagnostics of §6.3 of a base regressor.
struct RegressorDiagnostics {
  double cond = 0, condNormalised = 0, sigmaMin = 0, sigmaMax = 0;
  VecX singularValues;
};
RegressorDiagnostics diagnose(const MatX& Wb);

/// IDIM-OLS (§6.1). Throws Error(Numerical) "insufficient excitation ..." naming the base
/// parameters of the rank-deficient pivots when rank(W_b) < P_b.
LinearEstimate estimateOLS(const MatX& Wb, const VecX& y, int n, const BaseParameterMap& base);

/// Gautier's per-joint σ̂_j (§6.2 step 1).
VecX jointSigmasGautier(const MatX& Wb, const VecX& y, int n);
/// 1.4826·median|ρ_j − median ρ_j| of the per-joint LS residuals (§6.2 `robust`).
VecX jointSigmasMAD(const MatX& Wb, const VecX& y, int n);

/// IDIM-WLS (§6.2) with the given per-joint σ; Σ = (W_wᵀW_w)⁻¹, scaled by s_w² only with
/// scaleCovariance.
LinearEstimate estimateWLS(const MatX& Wb, const VecX& y, int n, const VecX& sigma,
                           const BaseParameterMap& base, bool scaleCovariance = false);

/// Validation metrics of §7.1 on held-out data.
struct ValidationMetrics {
  VecX rms, relative, maxAbs;
  VecX rmsPredicted;    ///< √mean_k (W Σ Wᵀ)_kj,kj (empty without a covariance)
  VecX rmsVsNoiseFree;  ///< empty without the noise-free torque
  VecX relativeVsNoiseFree;
  double totalRelative = 0;
};
ValidationMetrics validate(const MatX& WbVal, const VecX& yVal, const VecX& beta, const MatX* covBeta,
                           int n, const VecX* yNoiseFree = nullptr);

/// Row-wise per-joint RMS and relative norm of a residual r against y (sample-major).
void perJointResiduals(const VecX& r, const VecX& y, int n, VecX& rms, VecX& rel);

}  // namespace trajkit::identify

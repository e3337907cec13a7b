#pragma once
// Discrete-time Kalman filter (spec/50 H) for
//   x_{k+1} = A_kx_k + B_ku_k + v_k,   y_k = C_kx_k + z_k,
//   E v vᵀ = Q_k, E z zᵀ = R_k > 0, E v_k z_kᵀ = S_k (same-time cross-covariance)   (H.1)–(H.2)
// Here Q, R are covariances (in G they are weights).
//
// Predictor form (the book's, H.22): x̂_k is the prediction of x_k from y_0..y_{k−1};
//   G_k = (AΣ_kCᵀ + S)(CΣ_kCᵀ + R)⁻¹                                         (H.22a)
//   Σ_{k+1} = AΣ_kAᵀ + Q − G_k(CΣ_kCᵀ + R)G_kᵀ      (corrected, erratum H.22b)
//   x̂_{k+1} = Ax̂_k + Bu_k + G_k(y_k − Cx̂_k)                                   (H.22c)
// Filter (correction/prediction) form [spec; generalised here to S ≠ 0]:
//   W = CΣ_kCᵀ + R, K^f = Σ_kCᵀW⁻¹, e = y_k − Cx̂_k,
//   x̂_{k|k} = x̂_k + K^f e,  Σ_{k|k} = (I − K^fC)Σ_k(I − K^fC)ᵀ + K^fRK^fᵀ (Joseph form),
//   x̂_{k+1} = Ax̂_{k|k} + Bu_k + SW⁻¹e,
//   Σ_{k+1} = AΣ_{k|k}Aᵀ + Q − AK^fSᵀ − SK^fᵀAᵀ − SW⁻¹Sᵀ;   link G_k = AK^f + SW⁻¹.
// With S = 0 this is the spec's split (G_k = AK^f).
#include "trajkit/control/riccati.hpp"

namespace trajkit::control {

/// Covariance update of the predictor: both are exact for the optimal gain.
enum class CovarianceUpdate {
  Joseph,    ///< (H.10): (A−GC)Σ(A−GC)ᵀ + Q + GRGᵀ − SGᵀ − GSᵀ — stays ⪰ 0 under rounding (default)
  Standard,  ///< (H.22b) corrected: AΣAᵀ + Q − G(CΣCᵀ + R)Gᵀ
};

/// One-step predictor (H.22). Construct with x̂_0 = E x(0) and Σ_0 (H.22d).
class KalmanPredictor {
 public:
  KalmanPredictor(Vec x0, Mat Sigma0, CovarianceUpdate update = CovarianceUpdate::Joseph);

  /// Uses y_k (and u_k) to form x̂_{k+1}, Σ_{k+1}. S may be empty (S = 0), u may be empty when
  /// B has no columns or the input is zero. Throws BadInput on size mismatch, Numerical when
  /// CΣCᵀ + R is not positive definite.
  void step(const Mat& A, const Mat& B, const Mat& C, const Mat& Q, const Mat& R, const Mat& S,
            const Vec& u, const Vec& y);

  const Vec& xhat() const { return x_; }        ///< x̂_k (prediction)
  const Mat& Sigma() const { return Sigma_; }   ///< Σ_k
  const Mat& G() const { return G_; }           ///< gain G_{k−1} of the last step
  const Vec& innovation() const { return e_; }  ///< y_{k−1} − C x̂_{k−1} of the last step

 private:
  Vec x_;
  Mat Sigma_, G_;
  Vec e_;
  CovarianceUpdate update_;
};

/// The same estimator split into measurement correction and time prediction.
class KalmanFilterTwoStep {
 public:
  KalmanFilterTwoStep(Vec x0, Mat Sigma0);

  /// Measurement update with y_k: x̂_{k|k}, Σ_{k|k}, K^f (stored for predict()).
  void correct(const Mat& C, const Mat& R, const Vec& y);
  /// Time update to x̂_{k+1}, Σ_{k+1}; S (may be empty) is the cross-covariance of the step
  /// whose measurement was just used by correct().
  void predict(const Mat& A, const Mat& B, const Mat& Q, const Vec& u, const Mat& S = Mat());

  const Vec& xhat() const { return x_; }        ///< x̂_{k|k} after correct, x̂_{k+1} after predict
  const Mat& Sigma() const { return Sigma_; }   ///< Σ_{k|k} after correct, Σ_{k+1} after predict
  const Mat& Kf() const { return Kf_; }         ///< filter gain of the last correction

 private:
  Vec x_;
  Mat Sigma_, Kf_, Winv_e_, Winv_;  // W⁻¹e and W⁻¹ kept for the S-terms of predict()
  Vec e_;
  bool corrected_ = false;
};

struct KalmanSteadyState {
  Mat Sigma;          ///< Σ = lim Σ_k, the prediction covariance (solves the filter DARE)
  Mat G;              ///< predictor gain (H.22a): x̂⁺ = Ax̂ + Bu + G(y − Cx̂)
  Mat Kf;             ///< filter gain ΣCᵀ(CΣCᵀ + R)⁻¹ (x̂_{k|k} = x̂_k + K^f e)
  Mat SigmaFiltered;  ///< Σ_{k|k} = Σ − K^fCΣ
  CVec poles;         ///< eig(A − GC), inside the unit circle
  RiccatiSummary summary;  ///< of the dual DARE (A ᵀ, Cᵀ, Q, R, S)
};

/// Steady-state filter from the dual DARE: Σ = dare(Aᵀ, Cᵀ, Q, R, S).P and G = K_dualᵀ.
/// Errors as dare(): e.g. "(Aᵀ,Cᵀ) is not stabilisable: mode 1.2 ..." means (A,C) is not
/// detectable; "unobservable from Q − SR⁻¹Sᵀ" on the unit circle means the noise does not excite
/// that mode.
KalmanSteadyState steadyStateKalman(const Mat& A, const Mat& C, const Mat& Q, const Mat& R,
                                    const Mat& S = Mat(), const RiccatiOptions& options = {});

}  // namespace trajkit::control

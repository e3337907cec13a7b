// Discrete Kalman filter, spec/50 H: predictor (H.22), correction/prediction split, steady state
// from the dual DARE.
#include "trajkit/control/kalman.hpp"

#include <Eigen/Cholesky>

#include "trajkit/core/error.hpp"

namespace trajkit::control {

namespace {

Mat symmetrise(const Mat& P) { return 0.5 * (P + P.transpose()); }  // §0.4

void requireSize(const Mat& M, Eigen::Index rows, Eigen::Index cols, const std::string& name) {
  if (M.rows() != rows || M.cols() != cols)
    throwBadInput("Kalman: " + name + " must be " + std::to_string(rows) + "x" +
                  std::to_string(cols) + ", got " + std::to_string(M.rows()) + "x" +
                  std::to_string(M.cols()));
  if (!M.allFinite()) throwBadInput("Kalman: " + name + " contains NaN or infinite entries");
}

void requireState(const Vec& x, const Mat& Sigma) {
  if (x.size() == 0) throwBadInput("Kalman: empty initial state");
  requireSize(Sigma, x.size(), x.size(), "Sigma0");
  if (!x.allFinite()) throwBadInput("Kalman: x0 contains NaN or infinite entries");
  if ((Sigma - Sigma.transpose()).norm() > 1e-10 * std::max(1.0, Sigma.norm()))
    throwBadInput("Kalman: Sigma0 must be symmetric");
}

Vec inputTerm(const Mat& B, const Vec& u, Eigen::Index n) {
  if (B.size() == 0 && u.size() == 0) return Vec::Zero(n);
  requireSize(B, n, B.cols(), "B");
  if (u.size() == 0) return Vec::Zero(n);
  if (u.size() != B.cols())
    throwBadInput("Kalman: u has " + std::to_string(u.size()) + " entries, B has " +
                  std::to_string(B.cols()) + " columns");
  if (!u.allFinite()) throwBadInput("Kalman: u contains NaN or infinite entries");
  return B * u;
}

Eigen::LLT<Mat> innovationCovariance(const Mat& C, const Mat& Sigma, const Mat& R) {
  Eigen::LLT<Mat> W(symmetrise(C * Sigma * C.transpose() + R));
  if (W.info() != Eigen::Success)
    throwNumerical("Kalman: innovation covariance CΣCᵀ + R is not positive definite");
  return W;
}

}  // namespace

KalmanPredictor::KalmanPredictor(Vec x0, Mat Sigma0, CovarianceUpdate update)
    : x_(std::move(x0)), Sigma_(std::move(Sigma0)), update_(update) {
  requireState(x_, Sigma_);
  Sigma_ = symmetrise(Sigma_);
}

void KalmanPredictor::step(const Mat& A, const Mat& B, const Mat& C, const Mat& Q, const Mat& R,
                           const Mat& S, const Vec& u, const Vec& y) {
  const Eigen::Index n = x_.size(), m = C.rows();
  requireSize(A, n, n, "A");
  requireSize(C, m, n, "C");
  requireSize(Q, n, n, "Q");
  requireSize(R, m, m, "R");
  const Mat Sf = S.size() == 0 ? Mat::Zero(n, m) : S;
  requireSize(Sf, n, m, "S");
  if (y.size() != m) throwBadInput("Kalman: y must have " + std::to_string(m) + " entries");
  const Vec Bu = inputTerm(B, u, n);
  const auto W = innovationCovariance(C, Sigma_, R);
  G_ = W.solve((A * Sigma_ * C.transpose() + Sf).transpose()).transpose();  // (H.22a)
  e_ = y - C * x_;
  const Mat Wm = C * Sigma_ * C.transpose() + R;
  if (update_ == CovarianceUpdate::Standard) {
    Sigma_ = A * Sigma_ * A.transpose() + Q - G_ * Wm * G_.transpose();  // (H.22b), corrected
  } else {
    const Mat F = A - G_ * C;  // (H.10)
    const Mat SG = Sf * G_.transpose();
    Sigma_ = F * Sigma_ * F.transpose() + Q + G_ * R * G_.transpose() - SG - SG.transpose();
  }
  Sigma_ = symmetrise(Sigma_);
  x_ = A * x_ + Bu + G_ * e_;  // (H.22c)
}

KalmanFilterTwoStep::KalmanFilterTwoStep(Vec x0, Mat Sigma0)
    : x_(std::move(x0)), Sigma_(std::move(Sigma0)) {
  requireState(x_, Sigma_);
  Sigma_ = symmetrise(Sigma_);
}

void KalmanFilterTwoStep::correct(const Mat& C, const Mat& R, const Vec& y) {
  const Eigen::Index n = x_.size(), m = C.rows();
  requireSize(C, m, n, "C");
  requireSize(R, m, m, "R");
  if (y.size() != m) throwBadInput("Kalman: y must have " + std::to_string(m) + " entries");
  const auto W = innovationCovariance(C, Sigma_, R);
  Kf_ = W.solve(C * Sigma_).transpose();  // ΣCᵀW⁻¹
  e_ = y - C * x_;
  Winv_e_ = W.solve(e_);
  Winv_ = W.solve(Mat::Identity(m, m));
  x_ += Kf_ * e_;
  const Mat IKC = Mat::Identity(n, n) - Kf_ * C;  // Joseph form
  Sigma_ = symmetrise(IKC * Sigma_ * IKC.transpose() + Kf_ * R * Kf_.transpose());
  corrected_ = true;
}

void KalmanFilterTwoStep::predict(const Mat& A, const Mat& B, const Mat& Q, const Vec& u,
                                  const Mat& S) {
  const Eigen::Index n = x_.size();
  requireSize(A, n, n, "A");
  requireSize(Q, n, n, "Q");
  const Vec Bu = inputTerm(B, u, n);
  Mat next = A * Sigma_ * A.transpose() + Q;
  Vec xn = A * x_ + Bu;
  if (S.size() != 0) {
    if (!corrected_)
      throwBadInput("Kalman: predict with a cross-covariance S needs the correction of the "
                    "same step first");
    requireSize(S, n, e_.size(), "S");
    const Mat AKS = A * Kf_ * S.transpose();
    next += -AKS - AKS.transpose() - S * Winv_ * S.transpose();
    xn += S * Winv_e_;  // E[v_k | y_0..y_k] = SW⁻¹e
  }
  Sigma_ = symmetrise(next);
  x_ = xn;
  corrected_ = false;
}

KalmanSteadyState steadyStateKalman(const Mat& A, const Mat& C, const Mat& Q, const Mat& R,
                                    const Mat& S, const RiccatiOptions& options) {
  requireSquare(A, "A");
  const Eigen::Index n = A.rows();
  requireCols(C, n, "C", "one column per state");
  RiccatiSolution dual;
  try {
    // Filter DARE = LQ DARE of the dual data (Aᵀ, Cᵀ, Q, R) with cross term S (spec/50 H).
    dual = dare(A.transpose(), C.transpose(), Q, R, S, options);
  } catch (const Error& e) {
    const std::string msg = "steady-state Kalman filter (dual DARE for (Aᵀ, Cᵀ); "
                            "uncontrollable ⇔ undetectable from C): " + e.message();
    if (e.kind() == ErrorKind::BadInput) throwBadInput(msg);
    throwNumerical(msg);
  }
  KalmanSteadyState out;
  out.Sigma = dual.P;
  out.G = dual.K.transpose();  // G_∞ = K_dualᵀ
  const Mat Wm = C * out.Sigma * C.transpose() + R;
  const Eigen::LLT<Mat> W(symmetrise(Wm));
  if (W.info() != Eigen::Success)
    throwNumerical("steady-state Kalman filter: CΣCᵀ + R is not positive definite");
  out.Kf = W.solve(C * out.Sigma).transpose();
  out.SigmaFiltered = symmetrise(out.Sigma - out.Kf * C * out.Sigma);
  out.poles = dual.summary.closedLoopPoles;  // eig(Aᵀ − CᵀK_dual) = eig(A − GC)
  out.summary = std::move(dual.summary);
  return out;
}

}  // namespace trajkit::control

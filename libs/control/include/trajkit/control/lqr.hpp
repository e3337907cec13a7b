#pragma once
// LQ regulator design (spec/50 G): gains for u = −Kx (library rule, §0.3).
// Continuous: K = R⁻¹(BᵀS + Nᵀ); the book's (G.14b) gain for u = Kx is K_book = −K.
// Discrete:   K = (R + BᵀSB)⁻¹(BᵀSA + Nᵀ) (G.40); the book already uses u = −Kx (G.38).
#include "trajkit/control/riccati.hpp"
#include "trajkit/control/state_space.hpp"

namespace trajkit::control {

struct LqrResult {
  Mat K;       ///< gain for u = −Kx
  Mat Kbook;   ///< the book's gain: −K for continuous time (G.14b), K for discrete (G.38)
  Mat S;       ///< stabilising Riccati solution (cost-to-go matrix)
  CVec poles;  ///< eig(A − BK)
  RiccatiSummary summary;  ///< residual, method, diagnostics (see riccati.hpp)
};

/// Continuous LQR for ẋ = Ax + Bu, J = ∫ xᵀQx + uᵀRu + 2xᵀNu dt (CARE). Errors as care().
LqrResult lqr(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& N = Mat(),
              const RiccatiOptions& options = {});
/// Discrete LQR for x_{k+1} = Ax_k + Bu_k, J = Σ x_kᵀQx_k + u_kᵀRu_k + 2x_kᵀNu_k (DARE).
LqrResult dlqr(const Mat& A, const Mat& B, const Mat& Q, const Mat& R, const Mat& N = Mat(),
               const RiccatiOptions& options = {});
/// lqr or dlqr according to sys.isDiscrete() (C and D are not used).
LqrResult lqr(const StateSpace& sys, const Mat& Q, const Mat& R, const Mat& N = Mat(),
              const RiccatiOptions& options = {});

}  // namespace trajkit::control

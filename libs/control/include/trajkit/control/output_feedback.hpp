#pragma once
// Pole placement by static output feedback u = −Ky, Seraji's two-level rank-one method
// (spec/50 D.6): r + m − 1 poles are placed, the others land where they land.
#include "trajkit/control/linalg.hpp"

namespace trajkit::control {

struct SerajiOptions {
  int fix1 = 0;         ///< coordinate of q_1 fixed to `fixValue` (D.126)
  int fix2 = 0;         ///< coordinate of q_2 fixed to `fixValue` (D.130)
  double fixValue = 1.0;
};

struct SerajiResult {
  Vec q1, k1, q2, k2;   ///< K_i = q_i k_i^T
  Mat K1, K2, K;        ///< K = K_1 + K_2, for u = −Ky (closed loop A − BKC)
  CVec achieved;        ///< eig(A − BKC)
  CVec afterLevel1;     ///< eig(A − BK_1C)
};

/// (D.123)–(D.131). `level1`: r − 1 poles, `level2`: m poles (each set conjugate-closed, so that
/// q_i, k_i are real); `k1`: the free m-vector of level 1 (must keep (A, k_1^T C) observable).
/// Throws BadInput on wrong counts/dimensions, Numerical if a level's linear system is
/// singular (choose another k1 or fixed coordinate).
SerajiResult outputFeedbackSeraji(const Mat& A, const Mat& B, const Mat& C, const CVec& level1,
                                  const CVec& level2, const Vec& k1,
                                  const SerajiOptions& opt = {});

/// C adj(sI − A) B evaluated at s through the Leverrier matrices (exact at eigenvalues of A).
CMat adjugateTransfer(const Mat& A, const Mat& B, const Mat& C, Complex s);

}  // namespace trajkit::control

#pragma once
// Linear time-invariant state-space models (spec/50 D.0): continuous (Ts = 0) or sampled
// with zero-order hold (Ts > 0), controllability/observability matrices and the
// controllability (Kronecker) indices of D.1.2.
#include <vector>

#include "trajkit/control/linalg.hpp"

namespace trajkit::control {

/// ẋ = Ax + Bu, y = Cx + Du (D.1), or x_{k+1} = Ax_k + Bu_k, y_k = Cx_k + Du_k (D.2) when
/// Ts > 0. Sizes: A n×n, B n×r, C m×n, D m×r.
struct StateSpace {
  Mat A, B, C, D;
  double Ts = 0.0;  ///< sample time [s]; 0 means continuous time

  bool isDiscrete() const { return Ts > 0.0; }
  int states() const { return static_cast<int>(A.rows()); }
  int inputs() const { return static_cast<int>(B.cols()); }
  int outputs() const { return static_cast<int>(C.rows()); }
};

/// Builds and validates a model. An empty D means D = 0 (m×r). Throws BadInput with the
/// offending sizes for non-square A, mismatched B/C/D, negative or non-finite Ts.
StateSpace makeStateSpace(Mat A, Mat B, Mat C, Mat D = Mat(), double Ts = 0.0);

/// Throws BadInput unless the sizes of (A,B,C,D) agree and all entries are finite.
void validate(const StateSpace& sys);
/// Throws BadInput unless A is square and B has as many rows as A (and at least one column).
void validatePair(const Mat& A, const Mat& B, const char* bName = "B");

/// (D.5) 𝓛 = (B | AB | ... | A^{n−1}B), n × nr.
Mat controllabilityMatrix(const Mat& A, const Mat& B);
/// Stacked observability matrix [C; CA; ...; CA^{n−1}] (mn × n): the transpose of (D.6).
Mat observabilityMatrix(const Mat& A, const Mat& C);

bool isControllable(const Mat& A, const Mat& B, double tol = kDefaultTol);
bool isObservable(const Mat& A, const Mat& C, double tol = kDefaultTol);

/// Result of the left-to-right scan of 𝓛 (D.1.2).
struct ControllabilityIndices {
  std::vector<int> d;  ///< d_j: b_j, ..., A^{d_j−1} b_j kept; A^{d_j} b_j dependent
  int sigma = 0;       ///< σ_r = Σ d_j = rank 𝓛 (dimension of the controllable subspace)
  Mat keptBasis;       ///< orthonormal basis of the controllable subspace (n × σ_r)
};

/// Controllability (Kronecker) indices by scanning b_1..b_r, Ab_1..Ab_r, ... strictly left
/// to right (D.1.2), with the independence rule of §0.4.
ControllabilityIndices controllabilityIndices(const Mat& A, const Mat& B,
                                              double tol = kDefaultTol);
/// Observability indices = controllability indices of the dual pair (A^T, C^T) (D.1.5).
ControllabilityIndices observabilityIndices(const Mat& A, const Mat& C,
                                            double tol = kDefaultTol);

/// W(s) = C(sI − A)^{−1}B + D (D.3a), or W(z) for a discrete model (D.4).
CMat evalTransfer(const StateSpace& sys, Complex s);

}  // namespace trajkit::control

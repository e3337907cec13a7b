#pragma once
// Pole placement by state feedback (spec/50 D.2): the book's multi-input method through the
// Luenberger form, Ackermann's formula for one input, and a robust multi-input eigenvector
// method (Kautsky–Nichols–Van Dooren, method 0). Library convention (§0.3): every gain K is
// for u = −Kx (closed loop A − BK); the book's D.2 form u = K_book x has K_book = −K.
#include "trajkit/control/canonical.hpp"

namespace trajkit::control {

struct PolePlacementResult {
  Mat K;              ///< gain for u = −Kx
  Mat K_book;         ///< the book's gain for u = K_book x (= −K), (D.21)
  CVec fixedModes;    ///< eig(A_c̄): uncontrollable modes that stay where they are (D.28)
  CVec achieved;      ///< eig(A − BK)
  double poleError = 0.0;  ///< spectrumMismatch(achieved, requested ∪ fixed)
  double coeffError = 0.0; ///< relative error of the closed-loop characteristic polynomial
  double conditionX = 0.0; ///< robust method: condition number of the eigenvector matrix
  int iterations = 0;      ///< robust method: KNV sweeps
  LuenbergerForm form;     ///< Luenberger method only
};

/// (D.29)–(D.36). Poles: exactly σ_r = rank 𝓛 values, closed under conjugation. For an
/// uncontrollable pair, requesting n poles throws BadInput "uncontrollable; fixed modes {..}".
/// Handles poles of any multiplicity (the controllable block becomes cyclic).
PolePlacementResult placeLuenberger(const Mat& A, const Mat& B, const CVec& poles,
                                    double tol = kDefaultTol);

/// Ackermann's formula for one input: K = e_n^T 𝓛^{-1} φ(A) (u = −Kx). Needs (A, b)
/// controllable; otherwise BadInput naming the uncontrollable modes.
PolePlacementResult ackermann(const Mat& A, const Mat& b, const CVec& poles,
                              double tol = kDefaultTol);

struct RobustPlacementOptions {
  int maxSweeps = 100;       ///< KNV sweeps over all eigenvectors
  double stopTol = 1e-8;     ///< stop when |det X| (unit columns) changes by less than this, relatively
  double tol = kDefaultTol;  ///< rank/controllability tolerance
};

/// Robust eigenstructure assignment (Kautsky, Nichols, Van Dooren 1985, method 0): chooses
/// closed-loop eigenvectors as orthogonal as possible, which minimises the sensitivity of the
/// placed poles. Needs (A, B) controllable, rank B = r, and no pole repeated more than rank B
/// times (the eigenvector matrix would be singular: use placeLuenberger/ackermann then).
PolePlacementResult placeRobust(const Mat& A, const Mat& B, const CVec& poles,
                                const RobustPlacementOptions& opt = {});

enum class PlacementMethod { Auto, Luenberger, Ackermann, Robust };
/// Auto: Robust when its preconditions hold, else Luenberger (repeated poles, uncontrollable).
PolePlacementResult placePoles(const Mat& A, const Mat& B, const CVec& poles,
                               PlacementMethod method = PlacementMethod::Auto,
                               double tol = kDefaultTol);

/// Static reference gain (D.37a) for u = −Kx + Lv: L = [C (BK − A)^{-1} B]^{-1}, giving
/// y(∞) = v(∞) for constant v. Needs as many outputs as inputs.
Mat staticReferenceGain(const Mat& A, const Mat& B, const Mat& C, const Mat& K);

/// Relative coefficient error between the characteristic polynomial of M and Π(s − p_i).
double charPolyError(const Mat& M, const CVec& poles);

}  // namespace trajkit::control

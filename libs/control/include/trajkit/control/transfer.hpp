#pragma once
// Transfer functions and matrices, and the conversions of spec/50 F.1–F.3: ZOH discretisation
// of a SISO transfer function by partial fractions (F.1, with the corrected (F.7), (F.8c),
// (F.10) and the (z−1) cancellation of (F.12)), minimal realisation of a transfer matrix
// (F.2) and state equation → transfer matrix by Leverrier–Faddeev (F.3).
#include <vector>

#include "trajkit/control/polynomial.hpp"
#include "trajkit/control/state_space.hpp"

namespace trajkit::control {

/// num(s)/den(s).
struct Rational {
  Polynomial num, den = Polynomial::constant(1.0);
  Complex eval(Complex s) const { return num.eval(s) / den.eval(s); }
};

/// m × r matrix of rational functions.
class TransferMatrix {
 public:
  TransferMatrix() = default;
  TransferMatrix(int rows, int cols) : rows_(rows), cols_(cols), e_(static_cast<size_t>(rows * cols)) {}
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  Rational& operator()(int i, int j) { return e_[static_cast<size_t>(i * cols_ + j)]; }
  const Rational& operator()(int i, int j) const { return e_[static_cast<size_t>(i * cols_ + j)]; }
  CMat eval(Complex s) const;

 private:
  int rows_ = 0, cols_ = 0;
  std::vector<Rational> e_;
};

/// (F.3) W(s) = C adj(sI − A) B / det(sI − A) + D by Leverrier–Faddeev; with `cancel`, common
/// factors of each entry are removed (Euclid with relative tolerance `tol`).
TransferMatrix ss2tf(const StateSpace& sys, bool cancel = true, double tol = 1e-9);

/// (F.2) Minimal realisation: per-entry observable forms (F.14), per-column controllable part
/// (F.16) via the Luenberger form, then the observable part (F.18). D = W(∞) is split off
/// first; improper entries are rejected (BadInput).
StateSpace tf2ssMinimal(const TransferMatrix& W, double tol = 1e-9);

/// Eulerian numbers α_{k,1..k} of (F.8) (corrected recurrence (F.8c)); k ≥ 1.
std::vector<double> eulerianRow(int k);

/// (F.1)–(F.12) W(z) = (1 − z^{−1}) 𝒵{W(s)/s} for proper W(s) = num/den, sample time τ;
/// the common factor (z − 1) is cancelled; the denominator is monic. Roots of s·den closer than
/// rootClusterTol (relative) are one repeated pole: a k-fold root is computed only to about
/// ε^{1/k}, so the default 1e-4 covers multiplicities up to 3–4.
Rational zohSISO(const Polynomial& num, const Polynomial& den, double tau,
                 double rootClusterTol = 1e-4);

}  // namespace trajkit::control

#include "trajkit/control/canonical.hpp"

#include <string>

#include <Eigen/LU>
#include <Eigen/QR>

#include "trajkit/control/state_space.hpp"
#include "trajkit/core/error.hpp"

namespace trajkit::control {

Mat LuenbergerForm::uncontrollableBlock() const {
  const Eigen::Index n = At.rows(), nc = n - sigma;
  return At.bottomRightCorner(nc, nc);
}

Mat LuenbergerObservableForm::toObservable() const {
  return Tlue.transpose().fullPivLu().inverse();
}

int luenbergerRowIndex(const std::vector<int>& d, int i, int k) {
  // ρ(i,k) = r + σ_{i−1} − (i−1) + k + 1 (1-based, D.1.4) → 0-based with 0-based i.
  const int r = static_cast<int>(d.size());
  int sigmaPrev = 0;
  for (int j = 0; j < i; ++j) sigmaPrev += d[static_cast<size_t>(j)];
  return r + sigmaPrev - i + k;
}

std::vector<int> luenbergerPermutation(const std::vector<int>& d) {
  int sigma = 0;
  for (int x : d) sigma += x;
  std::vector<int> p(static_cast<size_t>(sigma), -1);
  int sigmaPrev = 0;
  for (int i = 0; i < static_cast<int>(d.size()); ++i) {
    const int di = d[static_cast<size_t>(i)];
    // (D.32b): slot σ_{i−1}+k+1 of chain i (1-based) sits at T-row ρ(i,k), k = 0..d_i−2.
    for (int k = 0; k + 1 < di; ++k)
      p[static_cast<size_t>(sigmaPrev + k)] = luenbergerRowIndex(d, i, k);
    // (D.32a): the last slot σ_i of chain i sits at T-row i.
    if (di > 0) p[static_cast<size_t>(sigmaPrev + di - 1)] = i;
    sigmaPrev += di;
  }
  return p;
}

LuenbergerForm luenbergerControllable(const Mat& A, const Mat& B, double tol) {
  validatePair(A, B);
  const int n = static_cast<int>(A.rows()), r = static_cast<int>(B.cols());
  LuenbergerForm f;
  // Step 1: indices by the strict left-to-right scan (D.1.2).
  IncrementalBasis gs(n, tol);
  f.d.assign(static_cast<size_t>(r), 0);
  {
    std::vector<bool> alive(static_cast<size_t>(r), true);
    Mat blk = B;
    for (int k = 0; k < n; ++k) {
      for (int j = 0; j < r; ++j) {
        if (!alive[static_cast<size_t>(j)]) continue;
        if (gs.tryAdd(blk.col(j)))
          ++f.d[static_cast<size_t>(j)];
        else
          alive[static_cast<size_t>(j)] = false;
      }
      blk = A * blk;
    }
  }
  for (int j = 0; j < r; ++j)
    if (f.d[static_cast<size_t>(j)] == 0)
      throwBadInput("input column " + std::to_string(j + 1) +
                    " of B is linearly dependent on the columns before it (rank B < r = " +
                    std::to_string(r) +
                    "); B_LUE would be singular (D.35): remove the redundant input");
  f.sigma = gs.size();
  // Step 2: complete with g_{σ_r+1..n} by continuing the scan over e_1..e_n (erratum g_{σ_r+1}).
  for (int k = 0; k < n && gs.size() < n; ++k) gs.tryAdd(Vec::Unit(n, k));
  const Mat G = gs.basis();
  // Step 3 (D.8): raw chains b_j, A b_j, ..., then the completion vectors.
  f.P.resize(n, n);
  int col = 0;
  for (int j = 0; j < r; ++j) {
    Vec v = B.col(j);
    for (int k = 0; k < f.d[static_cast<size_t>(j)]; ++k) {
      f.P.col(col++) = v;
      v = A * v;
    }
  }
  for (int k = f.sigma; k < n; ++k) f.P.col(col++) = G.col(k);
  // Stable inverse (§0.4): Householder QR with column pivoting.
  const Eigen::ColPivHouseholderQR<Mat> qrP(f.P);
  const Mat Pinv = qrP.solve(Mat::Identity(n, n));
  // Step 4 (D.10): q_i^T = row σ_i of P^{-1}.
  std::vector<Vec> q(static_cast<size_t>(r));
  {
    int s = 0;
    for (int i = 0; i < r; ++i) {
      s += f.d[static_cast<size_t>(i)];
      q[static_cast<size_t>(i)] = Pinv.row(s - 1).transpose();
    }
  }
  // Step 5 (D.11, corrected order).
  f.T.resize(n, n);
  for (int i = 0; i < r; ++i) {
    Eigen::RowVectorXd row = q[static_cast<size_t>(i)].transpose();
    for (int k = 0; k < f.d[static_cast<size_t>(i)]; ++k) {
      if (k + 1 == f.d[static_cast<size_t>(i)])
        f.T.row(i) = row;  // q_i^T A^{d_i−1}
      else
        f.T.row(luenbergerRowIndex(f.d, i, k)) = row;  // q_i^T A^k
      row = row * A;
    }
  }
  for (int k = f.sigma; k < n; ++k) f.T.row(k) = G.col(k).transpose();
  const Eigen::FullPivLU<Mat> luT(f.T);
  if (!luT.isInvertible()) throwNumerical("Luenberger transformation T is singular (D.11)");
  f.Tinv = luT.inverse();
  // Step 6 (D.12).
  f.At = f.T * A * f.Tinv;
  f.Bt = f.T * B;
  f.perm = luenbergerPermutation(f.d);
  return f;
}

LuenbergerObservableForm luenbergerObservable(const Mat& A, const Mat& B, const Mat& C,
                                              double tol) {
  requireSquare(A, "A");
  if (C.cols() != A.rows())
    throwBadInput("C must have as many columns as A has rows (" + std::to_string(A.rows()) +
                  "), got " + std::to_string(C.rows()) + "x" + std::to_string(C.cols()));
  if (B.cols() > 0 && B.rows() != A.rows())
    throwBadInput("B must have as many rows as A (" + std::to_string(A.rows()) + ")");
  {
    const GramSchmidtSelection sel = gramSchmidtSelect(C.transpose(), tol);
    for (int i = 0; i < static_cast<int>(C.rows()); ++i)
      if (i >= static_cast<int>(sel.kept.size()) || sel.kept[static_cast<size_t>(i)] != i)
        throwBadInput("output row " + std::to_string(i + 1) +
                      " of C is linearly dependent on the rows before it (rank C < m = " +
                      std::to_string(C.rows()) + "): remove the redundant output");
  }
  const LuenbergerForm dual = luenbergerControllable(A.transpose(), C.transpose(), tol);
  LuenbergerObservableForm o;
  o.Tlue = dual.T;
  o.d = dual.d;
  o.sigma = dual.sigma;
  o.At = dual.At.transpose();             // T^{-T} A T^T = (T A^T T^{-1})^T
  o.Ct = dual.Bt.transpose();             // C T^T = (T C^T)^T
  o.Bt = dual.Tinv.transpose() * B;       // T^{-T} B
  if (B.cols() == 0) o.Bt = Mat::Zero(A.rows(), 0);
  return o;
}

}  // namespace trajkit::control

#include "trajkit/control/frequency_design.hpp"

#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "trajkit/core/error.hpp"

namespace trajkit::control {

namespace {
std::vector<int> columnDegrees(const PolyMatrix& R, const PolyMatrix& P) {
  std::vector<int> d(static_cast<size_t>(P.cols()));
  for (int j = 0; j < P.cols(); ++j) d[static_cast<size_t>(j)] = std::max(R.colDegree(j), P.colDegree(j));
  return d;
}
// Row of coefficients of the polynomial row vector s^shift · M.row(i) in the (E.15a) basis.
Eigen::RowVectorXd coefRow(const PolyMatrix& M, int i, int shift, const std::vector<int>& d, int k) {
  int width = 0;
  for (int dj : d) width += dj + k;
  Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(width);
  for (int j = 0, off = 0; j < M.cols(); ++j) {
    const int len = d[static_cast<size_t>(j)] + k;
    const Polynomial& e = M(i, j);
    for (int t = 0; t <= e.degree(); ++t) {
      if (t + shift >= len) throwBadInput("polynomial degree exceeds the eliminant basis (E.15)");
      row(off + t + shift) = e.coeff(t);
    }
    off += len;
  }
  return row;
}
}  // namespace

Mat eliminantMatrix(const PolyMatrix& R, const PolyMatrix& P, int k) {
  if (P.rows() != P.cols() || R.cols() != P.cols())
    throwBadInput("eliminant matrix needs P square (m x m) and R with m columns");
  const std::vector<int> d = columnDegrees(R, P);
  const int p = R.rows(), m = P.rows();
  int n = 0;
  for (int dj : d) n += dj;
  Mat M(k * (p + m), n + m * k);
  int row = 0;
  for (int sh = 0; sh < k; ++sh)
    for (int i = 0; i < p; ++i) M.row(row++) = coefRow(R, i, sh, d, k);
  for (int sh = 0; sh < k; ++sh)
    for (int i = 0; i < m; ++i) M.row(row++) = coefRow(P, i, sh, d, k);
  return M;
}

WolovichCompensator wolovichCompensator(const PolyMatrix& R, const PolyMatrix& P,
                                        const PolyMatrix& F, const CVec& qPoles, double tol) {
  const int p = R.rows(), m = P.rows();
  if (P.cols() != m || R.cols() != m || F.rows() != m || F.cols() != m)
    throwBadInput("Wolovich compensator needs R p x m, P and F m x m");
  const std::vector<int> d = columnDegrees(R, P);
  int n = 0;
  for (int dj : d) n += dj;
  for (int j = 0; j < m; ++j)
    if (F.colDegree(j) >= P.colDegree(j))
      throwBadInput("column " + std::to_string(j + 1) + " of F must have lower degree than that of P (E.14)");
  WolovichCompensator out;
  // Step 2 (corrected start ⌈n/p⌉).
  int k = std::max(1, (n + p - 1) / p);
  Mat Me;
  for (;; ++k) {
    if (k > std::max(n, 1)) throwBadInput("R and P are not right coprime: the eliminant never reaches full column rank (E.2 step 2)");
    Me = eliminantMatrix(R, P, k);
    if (rankTol(Me, tol) == n + m * k) break;
  }
  out.nu = k;
  const int nu = k;
  // Step 3: drop rows dependent on the rows above them (ν p − n of them).
  IncrementalBasis gs(static_cast<int>(Me.cols()), tol);
  std::vector<int> keptRows;
  for (int i = 0; i < Me.rows(); ++i) {
    if (gs.tryAdd(Me.row(i).transpose()))
      keptRows.push_back(i);
    else
      out.deletedRows.push_back(i);
  }
  Mat Mhat(static_cast<Eigen::Index>(keptRows.size()), Me.cols());
  for (size_t i = 0; i < keptRows.size(); ++i) Mhat.row(static_cast<Eigen::Index>(i)) = Me.row(keptRows[i]);
  // Step 4 (E.16)–(E.17, corrected index).
  if (qPoles.size() != m * (nu - 1))
    throwBadInput("Q(s) needs m(nu - 1) = " + std::to_string(m * (nu - 1)) + " poles (nu = " +
                  std::to_string(nu) + "), got " + std::to_string(qPoles.size()));
  const Polynomial q = Polynomial::fromRoots(qPoles);  // q_1 + q_2 s + ... (q_1 constant)
  out.Q = PolyMatrix(m, m);
  for (int i = 0; i < m; ++i) {
    out.Q(i, i) = Polynomial::monomial(nu - 1);
    if (i > 0) out.Q(i, i - 1) = Polynomial::constant(-1.0);
    std::vector<double> qi(static_cast<size_t>(std::max(nu - 1, 0)), 0.0);
    for (int kk = 0; kk <= nu - 2; ++kk) qi[static_cast<size_t>(kk)] = q.coeff(i * (nu - 1) + kk);
    out.Q(i, m - 1) += Polynomial(qi);
  }
  // Step 5 (E.18): [Ĥ K̂] = (QF)_coef M̂^{-1}.
  const PolyMatrix QF = out.Q * F;
  Mat QFc(m, Me.cols());
  for (int i = 0; i < m; ++i) QFc.row(i) = coefRow(QF, i, 0, d, nu);
  const Eigen::FullPivLU<Mat> lu(Mhat.transpose());
  if (!lu.isInvertible()) throwNumerical("reduced eliminant matrix is singular (E.18)");
  const Mat HKhat = lu.solve(QFc.transpose()).transpose();
  Mat HK = Mat::Zero(m, Me.rows());
  for (size_t i = 0; i < keptRows.size(); ++i) HK.col(keptRows[i]) = HKhat.col(static_cast<Eigen::Index>(i));
  out.H = PolyMatrix(m, p);
  out.K = PolyMatrix(m, m);
  for (int sh = 0; sh < nu; ++sh)
    for (int i = 0; i < m; ++i) {
      for (int c = 0; c < p; ++c)
        out.H(i, c) += Polynomial::monomial(sh, HK(i, sh * p + c));
      for (int c = 0; c < m; ++c)
        out.K(i, c) += Polynomial::monomial(sh, HK(i, nu * p + sh * m + c));
    }
  // (E.13) check QF = KP + HR.
  const PolyMatrix res = QF - (out.K * P + out.H * R);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) out.identityResidual = std::max(out.identityResidual, res(i, j).maxAbsCoeff());
  return out;
}

DecouplingMatrix decouplingMatrixBstar(const TransferMatrix& W) {
  DecouplingMatrix out;
  out.Bstar = Mat::Zero(W.rows(), W.cols());
  for (int i = 0; i < W.rows(); ++i) {
    int fi = -1;
    for (int j = 0; j < W.cols(); ++j) {
      const Rational& e = W(i, j);
      if (e.num.isZero()) continue;
      const int rel = e.den.degree() - e.num.degree();
      if (fi < 0 || rel < fi) fi = rel;
    }
    if (fi < 0) throwBadInput("row " + std::to_string(i + 1) + " of W is zero: B* is undefined (E.24)");
    out.f.push_back(fi);
    for (int j = 0; j < W.cols(); ++j) {
      const Rational& e = W(i, j);
      if (!e.num.isZero() && e.den.degree() - e.num.degree() == fi)
        out.Bstar(i, j) = e.num.leading() / e.den.leading();
    }
  }
  return out;
}

}  // namespace trajkit::control

#include "trajkit/control/output_feedback.hpp"

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "trajkit/control/polynomial.hpp"
#include "trajkit/control/state_space.hpp"
#include "trajkit/core/error.hpp"

namespace trajkit::control {

namespace {

// One complex equation per real pole (real part used) or per conjugate pair (real and
// imaginary parts used, [spec] D.6): returns the representatives with their equation counts.
struct Rep {
  Complex s;
  bool pair;
};
std::vector<Rep> representatives(const CVec& poles) {
  requireConjugateClosed(poles, "output-feedback pole placement");
  std::vector<Rep> reps;
  for (Eigen::Index i = 0; i < poles.size(); ++i) {
    const Complex p = poles(i);
    if (std::abs(p.imag()) <= 1e-9 * std::max(1.0, std::abs(p)))
      reps.push_back({Complex(p.real(), 0.0), false});
    else if (p.imag() > 0)
      reps.push_back({p, true});
  }
  return reps;
}

// Appends the real equations of the complex row equation  w·x = rhs.
void addEquation(std::vector<Eigen::RowVectorXd>& rows, std::vector<double>& rhs,
                 const Eigen::RowVectorXcd& w, Complex b, bool pair) {
  rows.push_back(w.real());
  rhs.push_back(b.real());
  if (pair) {
    rows.push_back(w.imag());
    rhs.push_back(b.imag());
  }
}

Vec solveSquare(const std::vector<Eigen::RowVectorXd>& rows, const std::vector<double>& rhs,
                int unknowns, const char* what) {
  if (static_cast<int>(rows.size()) != unknowns)
    throwBadInput(std::string(what) + ": " + std::to_string(rows.size()) +
                  " real equations for " + std::to_string(unknowns) + " unknowns");
  if (unknowns == 0) return Vec();
  Mat S(unknowns, unknowns);
  Vec b(unknowns);
  for (int i = 0; i < unknowns; ++i) S.row(i) = rows[static_cast<size_t>(i)], b(i) = rhs[static_cast<size_t>(i)];
  const Eigen::FullPivLU<Mat> lu(S);
  if (rankTol(S, 1e-12) < unknowns)
    throwNumerical(std::string(what) +
                   ": the linear system is singular; choose another k1 or fixed coordinate");
  return lu.solve(b);
}

}  // namespace

CMat adjugateTransfer(const Mat& A, const Mat& B, const Mat& C, Complex s) {
  const LeverrierResult lev = charPolyLeverrier(A);
  const int n = static_cast<int>(A.rows());
  CMat adj = CMat::Zero(n, n);  // (F.20) adj(sI − A) = Σ s^{n−1−k} R_k
  for (int k = 0; k < n; ++k) adj = adj * s + lev.R[static_cast<size_t>(k)].cast<Complex>();
  return C.cast<Complex>() * adj * B.cast<Complex>();
}

SerajiResult outputFeedbackSeraji(const Mat& A, const Mat& B, const Mat& C, const CVec& level1,
                                  const CVec& level2, const Vec& k1, const SerajiOptions& opt) {
  validatePair(A, B);
  const int n = static_cast<int>(A.rows()), r = static_cast<int>(B.cols()),
            m = static_cast<int>(C.rows());
  if (C.cols() != n) throwBadInput("C must have " + std::to_string(n) + " columns");
  if (level1.size() != r - 1)
    throwBadInput("Seraji level 1 places r - 1 = " + std::to_string(r - 1) + " poles, got " +
                  std::to_string(level1.size()));
  if (level2.size() != m)
    throwBadInput("Seraji level 2 places m = " + std::to_string(m) + " poles, got " +
                  std::to_string(level2.size()));
  if (k1.size() != m) throwBadInput("k1 must have m = " + std::to_string(m) + " entries");
  if (opt.fix1 < 0 || opt.fix1 >= r || opt.fix2 < 0 || opt.fix2 >= r)
    throwBadInput("fixed coordinates of q1, q2 must lie in 0..r-1");
  if (r + m - 1 > n)
    throwBadInput("Seraji places r + m - 1 = " + std::to_string(r + m - 1) +
                  " poles, more than n = " + std::to_string(n));
  SerajiResult res;
  res.k1 = k1;
  // Level 1 (D.124)–(D.126): P_0(λ) + k_1^T M_0(λ) q_1 = 0.
  const LeverrierResult lev0 = charPolyLeverrier(A);
  res.q1 = Vec::Zero(r);
  if (r > 1) {
    std::vector<Eigen::RowVectorXd> rows;
    std::vector<double> rhs;
    for (const Rep& rep : representatives(level1)) {
      const Eigen::RowVectorXcd w = k1.cast<Complex>().transpose() * adjugateTransfer(A, B, C, rep.s);
      Eigen::RowVectorXcd wf(r - 1);
      for (int j = 0, c = 0; j < r; ++j)
        if (j != opt.fix1) wf(c++) = w(j);
      addEquation(rows, rhs, wf, -lev0.charPoly.eval(rep.s) - w(opt.fix1) * opt.fixValue, rep.pair);
    }
    const Vec x = solveSquare(rows, rhs, r - 1, "Seraji level 1");
    res.q1(opt.fix1) = opt.fixValue;
    for (int j = 0, c = 0; j < r; ++j)
      if (j != opt.fix1) res.q1(j) = x(c++);
  }
  res.K1 = res.q1 * k1.transpose();
  const Mat A1 = A - B * res.K1 * C;
  res.afterLevel1 = eigenvalues(A1);
  // Level 2 (D.127)–(D.131).
  const LeverrierResult lev1 = charPolyLeverrier(A1);
  {
    std::vector<Eigen::RowVectorXd> rows;
    std::vector<double> rhs;
    if (r > 1)
      for (const Rep& rep : representatives(level1)) {
        const CMat M1 = adjugateTransfer(A1, B, C, rep.s);
        Eigen::Index best = 0;  // the independent row w_i^T: the one of largest norm (D.130)
        for (Eigen::Index i = 1; i < M1.rows(); ++i)
          if (M1.row(i).norm() > M1.row(best).norm()) best = i;
        const Eigen::RowVectorXcd w = M1.row(best);
        Eigen::RowVectorXcd wf(r - 1);
        for (int j = 0, c = 0; j < r; ++j)
          if (j != opt.fix2) wf(c++) = w(j);
        addEquation(rows, rhs, wf, -w(opt.fix2) * opt.fixValue, rep.pair);
      }
    const Vec x = solveSquare(rows, rhs, r - 1, "Seraji level 2 (q2)");
    res.q2 = Vec::Zero(r);
    res.q2(opt.fix2) = opt.fixValue;
    for (int j = 0, c = 0; j < r; ++j)
      if (j != opt.fix2) res.q2(j) = x(c++);
  }
  {
    std::vector<Eigen::RowVectorXd> rows;
    std::vector<double> rhs;
    for (const Rep& rep : representatives(level2)) {
      // (D.131, corrected): 0 = P_1(λ) + q_2^T M_1(λ)^T k_2.
      const CVec v = adjugateTransfer(A1, B, C, rep.s) * res.q2.cast<Complex>();
      addEquation(rows, rhs, v.transpose(), -lev1.charPoly.eval(rep.s), rep.pair);
    }
    res.k2 = solveSquare(rows, rhs, m, "Seraji level 2 (k2)");
  }
  res.K2 = res.q2 * res.k2.transpose();
  res.K = res.K1 + res.K2;
  res.achieved = eigenvalues(A - B * res.K * C);
  return res;
}

}  // namespace trajkit::control

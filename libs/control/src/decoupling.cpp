#include "trajkit/control/decoupling.hpp"

#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "trajkit/control/state_space.hpp"
#include "trajkit/core/error.hpp"

namespace trajkit::control {

GilbertStructure gilbertStructure(const Mat& A, const Mat& B, const Mat& C, double tol) {
  validatePair(A, B);
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(C.rows());
  if (C.cols() != n)
    throwBadInput("C must have as many columns as A has rows (" + std::to_string(n) + ")");
  if (B.cols() != m)
    throwBadInput("Gilbert decoupling needs as many inputs as outputs (D.4: m = r), got r = " +
                  std::to_string(B.cols()) + ", m = " + std::to_string(m));
  requireFinite(C, "C");
  GilbertStructure s;
  // Step 1 (D.61): d_i and the Gilbert matrix.
  s.d.assign(static_cast<size_t>(m), -1);
  s.Dg.resize(m, m);
  s.Astar.resize(m, n);
  for (int i = 0; i < m; ++i) {
    Eigen::RowVectorXd ci = C.row(i);
    for (int k = 0; k < n; ++k) {
      const Eigen::RowVectorXd row = ci * B;
      if (row.norm() > tol * std::max(1.0, ci.norm() * B.norm())) {
        s.d[static_cast<size_t>(i)] = k;
        s.Dg.row(i) = row;                // (D.61b)
        s.Astar.row(i) = ci * A;          // (D.62e): C_i A^{d_i+1}
        break;
      }
      ci = ci * A;
    }
    if (s.d[static_cast<size_t>(i)] < 0)
      throwBadInput("output " + std::to_string(i + 1) +
                    " cannot be influenced by the input (C_i A^k B = 0 for k < n): not decouplable");
  }
  const Eigen::FullPivLU<Mat> luD(s.Dg);
  if (rankTol(s.Dg, tol) < m)
    throwBadInput("Gilbert matrix D (D.61c) is singular: the system cannot be decoupled by state "
                  "feedback");
  const Mat Dinv = luD.inverse();
  // Step 2 (D.62f,g).
  s.K1 = -Dinv * s.Astar;
  s.L1 = Dinv;
  const Mat A1 = A + B * s.K1, B1 = B * s.L1;
  if (controllabilityIndices(A, B, tol).sigma < n)
    throwBadInput("Gilbert decoupling (D.63) needs (A, B) controllable");
  // Step 3 (D.63).
  std::vector<Mat> Q(static_cast<size_t>(m) + 1);
  s.p.assign(static_cast<size_t>(m) + 1, 0);
  Mat allQ(n, 0);
  for (int i = 0; i < m; ++i) {
    // 𝓛_i: controllable subspace of the other inputs (D.63a).
    Mat others(n, 0);
    for (int k = 0; k < m; ++k)
      if (k != i) {
        others.conservativeResize(n, others.cols() + 1);
        others.col(others.cols() - 1) = B1.col(k);
      }
    Mat Li(n, 0);
    if (others.cols() > 0) Li = gramSchmidtSelect(controllabilityMatrix(A1, others), tol).basis;
    const Mat H = orthComplement(Li, tol);  // (D.63b) 𝓜_i = 𝓛_i^⊥
    const int pi = static_cast<int>(H.cols());
    // (D.63c): first p_i independent vectors of C_i^T, (C_iA_1)^T, ..., (C_iA_1^{d_i})^T, h_*.
    const int di = s.d[static_cast<size_t>(i)];
    Mat cand(n, di + 1 + pi);
    Eigen::RowVectorXd ci = C.row(i);
    for (int k = 0; k <= di; ++k) {
      cand.col(k) = ci.transpose();
      ci = ci * A1;
    }
    cand.rightCols(pi) = H;
    const GramSchmidtSelection sel = gramSchmidtSelect(cand, tol);
    if (static_cast<int>(sel.kept.size()) < pi || pi < di + 1)
      throwNumerical("Gilbert step 3: could not build Q_" + std::to_string(i + 1) + " (D.63c)");
    Mat Qi(n, pi);
    for (int k = 0; k < pi; ++k) Qi.col(k) = cand.col(sel.kept[static_cast<size_t>(k)]);
    Q[static_cast<size_t>(i)] = Qi;
    s.p[static_cast<size_t>(i)] = pi;
    allQ.conservativeResize(n, allQ.cols() + pi);
    allQ.rightCols(pi) = Qi;
  }
  Q[static_cast<size_t>(m)] = orthComplement(allQ, tol);  // (D.63f)
  s.p[static_cast<size_t>(m)] = static_cast<int>(Q[static_cast<size_t>(m)].cols());
  int total = 0;
  for (int x : s.p) total += x;
  if (total != n)
    throwNumerical("Gilbert step 3: block sizes p_i sum to " + std::to_string(total) +
                   " instead of n = " + std::to_string(n));
  s.T.resize(n, n);  // (D.63g) T = (Q_1, ..., Q_{m+1})^T
  for (int i = 0, row = 0; i <= m; ++i) {
    const Mat& Qi = Q[static_cast<size_t>(i)];
    s.T.middleRows(row, Qi.cols()) = Qi.transpose();
    row += static_cast<int>(Qi.cols());
  }
  const Eigen::FullPivLU<Mat> luT(s.T);
  if (!luT.isInvertible()) throwNumerical("Gilbert transformation T (D.63g) is singular");
  s.Tinv = luT.inverse();
  s.A2 = s.T * A1 * s.Tinv;  // (D.63h)
  s.B2 = s.T * B1;
  s.rdim.resize(static_cast<size_t>(m));
  for (int i = 0, off = 0; i < m; ++i) {
    const int pi = s.p[static_cast<size_t>(i)], di = s.d[static_cast<size_t>(i)];
    const int ri = pi - di - 1;
    s.rdim[static_cast<size_t>(i)] = ri;
    // Φ_i: last r_i rows/columns of 𝒜_i (D.63k); α_i = det(sI − Φ_i), ≡ 1 for r_i = 0.
    const Mat Phi = s.A2.block(off + di + 1, off + di + 1, ri, ri);
    s.alpha.push_back(ri == 0 ? Polynomial::constant(1.0) : charPolyLeverrier(Phi).charPoly);
    off += pi;
  }
  const int pm1 = s.p[static_cast<size_t>(m)];
  s.fixedModes = eigenvalues(s.A2.bottomRightCorner(pm1, pm1));  // (D.64f)
  return s;
}

GilbertResult gilbertDecouple(const Mat& A, const Mat& B, const Mat& C,
                              const std::vector<CVec>& channelPoles, const Vec& lambda,
                              double tol) {
  GilbertResult res;
  res.s = gilbertStructure(A, B, C, tol);
  const GilbertStructure& s = res.s;
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(C.rows());
  if (static_cast<int>(channelPoles.size()) != m)
    throwBadInput("Gilbert decoupling needs one pole set per output (m = " + std::to_string(m) +
                  "), got " + std::to_string(channelPoles.size()));
  if (lambda.size() != 0 && lambda.size() != m)
    throwBadInput("lambda must be empty (unit static gain) or have m = " + std::to_string(m) +
                  " entries");
  Mat K2 = Mat::Zero(m, n);
  res.lambda.resize(m);
  for (int i = 0, off = 0; i < m; ++i) {
    const int pi = s.p[static_cast<size_t>(i)], ri = s.rdim[static_cast<size_t>(i)];
    const CVec& poles = channelPoles[static_cast<size_t>(i)];
    if (poles.size() != pi)
      throwBadInput("channel " + std::to_string(i + 1) + " needs exactly p_" + std::to_string(i + 1) +
                    " = " + std::to_string(pi) + " poles (D.64h), got " +
                    std::to_string(poles.size()));
    const Mat Ai = s.A2.block(off, off, pi, pi);
    const Vec bi = s.B2.block(off, i, pi, 1);
    const Polynomial psi = Polynomial::fromRoots(poles);
    res.psi.push_back(psi);
    const Polynomial& alpha = s.alpha[static_cast<size_t>(i)];
    // Minus convention: α_i = s^{r_i} − α_{i1}s^{r_i−1} − ..., ψ_i = s^{p_i} − σ_{i1}s^{p_i−1} − ...
    Eigen::RowVectorXd pivec = Eigen::RowVectorXd::Zero(pi), sigma(pi);  // (D.64g,h)
    for (int k = 1; k <= ri; ++k) pivec(k - 1) = -alpha.coeff(ri - k);
    for (int k = 1; k <= pi; ++k) sigma(k - 1) = -psi.coeff(pi - k);
    // (D.64i,j): δ_1 = b_i, δ_j = 𝒜_i δ_{j−1} − α_{i,j−1} b_i.
    Mat Delta(pi, pi);
    Delta.col(0) = bi;
    for (int j = 1; j < pi; ++j) Delta.col(j) = Ai * Delta.col(j - 1) - pivec(j - 1) * bi;
    const Eigen::FullPivLU<Mat> luDelta(Delta);
    if (!luDelta.isInvertible())
      throwNumerical("Gilbert: Delta_" + std::to_string(i + 1) + " (D.64j) is singular");
    const Eigen::RowVectorXd theta = (sigma - pivec) * luDelta.inverse();  // (D.64k)
    K2.block(i, off, 1, pi) = theta;                                       // (D.64b)
    if (lambda.size() == 0) {
      const double a0 = alpha.eval(0.0);
      if (std::abs(a0) <= 1e-12 * std::max(1.0, alpha.maxAbsCoeff()))
        throwBadInput("channel " + std::to_string(i + 1) +
                      " has a zero at s = 0 (alpha_i(0) = 0): unit static gain is impossible; "
                      "give lambda explicitly");
      res.lambda(i) = psi.eval(0.0) / a0;  // [spec] unit static gain
    } else {
      res.lambda(i) = lambda(i);
    }
    off += pi;
  }
  // (D.65a,b): K_book = D^{-1}(−A* + K_2 T), L = D^{-1} L_2.
  const Mat Dinv = s.Dg.fullPivLu().inverse();
  res.K_book = Dinv * (-s.Astar + K2 * s.T);
  res.K = -res.K_book;
  res.L = Dinv * Mat(res.lambda.asDiagonal());
  res.achieved = eigenvalues(A + B * res.K_book);
  return res;
}

}  // namespace trajkit::control

#include "trajkit/control/pid_realisation.hpp"

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "trajkit/control/state_space.hpp"
#include "trajkit/core/error.hpp"

namespace trajkit::control {

namespace {

// eig(M) with the kept eigenvalues removed (greedy nearest match).
CVec removeKept(const CVec& all, const Mat& Lambda) {
  const CVec kept = eigenvalues(Lambda);
  std::vector<bool> used(static_cast<size_t>(all.size()), false);
  for (Eigen::Index i = 0; i < kept.size(); ++i) {
    Eigen::Index best = -1;
    for (Eigen::Index j = 0; j < all.size(); ++j)
      if (!used[static_cast<size_t>(j)] &&
          (best < 0 || std::abs(all(j) - kept(i)) < std::abs(all(best) - kept(i))))
        best = j;
    if (best >= 0) used[static_cast<size_t>(best)] = true;
  }
  CVec rest(all.size() - kept.size());
  for (Eigen::Index j = 0, k = 0; j < all.size(); ++j)
    if (!used[static_cast<size_t>(j)] && k < rest.size()) rest(k++) = all(j);
  return rest;
}

bool isStandardOutput(const Mat& C) {
  const Eigen::Index m = C.rows();
  if (C.cols() < m) return false;
  return (C.leftCols(m) - Mat::Identity(m, m)).cwiseAbs().maxCoeff() == 0.0 &&
         (C.cols() == m || C.rightCols(C.cols() - m).cwiseAbs().maxCoeff() == 0.0);
}

void checkGain(const Mat& A, const Mat& B, const Mat& K) {
  validatePair(A, B);
  if (K.rows() != B.cols() || K.cols() != A.rows())
    throwBadInput("K must be r x n = " + std::to_string(B.cols()) + "x" +
                  std::to_string(A.rows()) + ", got " + std::to_string(K.rows()) + "x" +
                  std::to_string(K.cols()));
}

}  // namespace

RealEigenBasis eigRealBasis(const Mat& F, const CVec& selection, double tol) {
  requireSquare(F, "F");
  requireConjugateClosed(selection, "eigenvalue selection");
  Eigen::EigenSolver<Mat> es(F);
  if (es.info() != Eigen::Success) throwNumerical("eigen-decomposition failed");
  const CVec ev = es.eigenvalues();
  const CMat V = es.eigenvectors();
  const Eigen::Index k = selection.size(), n = F.rows();
  RealEigenBasis out;
  out.X.resize(n, k);
  out.Lambda = Mat::Zero(k, k);
  std::vector<bool> used(static_cast<size_t>(ev.size()), false);
  Eigen::Index col = 0;
  std::vector<bool> done(static_cast<size_t>(k), false);
  for (Eigen::Index i = 0; i < k; ++i) {
    if (done[static_cast<size_t>(i)]) continue;
    const Complex want = selection(i);
    Eigen::Index best = -1;
    for (Eigen::Index j = 0; j < ev.size(); ++j)
      if (!used[static_cast<size_t>(j)] &&
          (best < 0 || std::abs(ev(j) - want) < std::abs(ev(best) - want)))
        best = j;
    if (best < 0 || std::abs(ev(best) - want) > tol * std::max(1.0, std::abs(want))) {
      CVec one(1);
      one(0) = want;
      throwBadInput("requested eigenvalue " + formatSpectrum(one) +
                    " is not an eigenvalue of the closed loop " + formatSpectrum(ev));
    }
    used[static_cast<size_t>(best)] = true;
    done[static_cast<size_t>(i)] = true;
    const Complex lam = ev(best);
    if (std::abs(want.imag()) <= 1e-9 * std::max(1.0, std::abs(want))) {
      out.X.col(col) = V.col(best).real();
      out.Lambda(col, col) = lam.real();
      ++col;
      continue;
    }
    // Pair: mark the conjugate in both lists.
    for (Eigen::Index j = 0; j < ev.size(); ++j)
      if (!used[static_cast<size_t>(j)] && std::abs(ev(j) - std::conj(lam)) <= tol * std::max(1.0, std::abs(lam))) {
        used[static_cast<size_t>(j)] = true;
        break;
      }
    for (Eigen::Index j = i + 1; j < k; ++j)
      if (!done[static_cast<size_t>(j)] &&
          std::abs(selection(j) - std::conj(want)) <= 1e-9 * std::max(1.0, std::abs(want))) {
        done[static_cast<size_t>(j)] = true;
        break;
      }
    // λ = α + jβ with β > 0, x = u + jv: F[u v] = [u v][α β; −β α] (D.70).
    CVec x = V.col(best);
    double a = lam.real(), b = lam.imag();
    if (b < 0) x = x.conjugate(), b = -b;
    out.X.col(col) = x.real();
    out.X.col(col + 1) = x.imag();
    out.Lambda(col, col) = a;
    out.Lambda(col, col + 1) = b;
    out.Lambda(col + 1, col) = -b;
    out.Lambda(col + 1, col + 1) = a;
    col += 2;
  }
  return out;
}

ProjectiveResult projectiveControl(const Mat& A, const Mat& B, const Mat& C, const Mat& K,
                                   const CVec& keep) {
  checkGain(A, B, K);
  const Eigen::Index n = A.rows(), m = C.rows();
  if (C.cols() != n) throwBadInput("C must have " + std::to_string(n) + " columns");
  if (keep.size() != m)
    throwBadInput("projective control keeps exactly m = " + std::to_string(m) +
                  " eigenvalues (one per output), got " + std::to_string(keep.size()));
  ProjectiveResult res;
  const Mat F = A - B * K;  // (D.68)
  res.kept = eigRealBasis(F, keep);
  const Mat CX = C * res.kept.X;
  const Eigen::FullPivLU<Mat> lu(CX);
  if (!lu.isInvertible())
    throwBadInput("C X_m is singular: the kept eigenvectors are not visible at the output (D.71)");
  res.Ky = K * res.kept.X * lu.inverse();  // (D.71)
  res.Acl = A - B * res.Ky * C;            // (D.72)
  res.residual = removeKept(eigenvalues(res.Acl), res.kept.Lambda);
  res.standardOutput = isStandardOutput(C);
  if (res.standardOutput) {
    const Mat U = res.kept.X.topRows(m), Vb = res.kept.X.bottomRows(n - m);
    res.N = Vb * U.fullPivLu().inverse();                                   // (D.76)
    res.Ar = A.bottomRightCorner(n - m, n - m) - res.N * A.topRightCorner(m, n - m);  // (D.77)
  }
  return res;
}

FictitiousSystem projectiveFictitious(const Mat& A, const Mat& B, const Mat& C, const Mat& K,
                                      const CVec& lambdaP, const CVec& lambdaM) {
  checkGain(A, B, K);
  const Eigen::Index n = A.rows(), m = C.rows();
  if (C.cols() != n || !isStandardOutput(C))
    throwBadInput("the dynamic compensator (D.79) needs C = [I_m 0] (D.66): transform to the "
                  "observable form first");
  if (lambdaM.size() != m)
    throwBadInput("Lambda_m must hold m = " + std::to_string(m) + " eigenvalues");
  if (lambdaP.size() < 1) throwBadInput("Lambda_p must hold p >= 1 eigenvalues");
  FictitiousSystem f;
  const Mat F = A - B * K;
  CVec both(lambdaP.size() + lambdaM.size());
  both << lambdaP, lambdaM;
  (void)eigRealBasis(F, both);  // checks that Λ_p, Λ_m are disjoint eigenvalues of F
  f.p = eigRealBasis(F, lambdaP);
  f.m = eigRealBasis(F, lambdaM);
  const Mat U = f.p.X.topRows(m), V = f.p.X.bottomRows(n - m);
  const Mat Y = f.m.X.topRows(m), Z = f.m.X.bottomRows(n - m);
  const Eigen::FullPivLU<Mat> luY(Y);
  if (!luY.isInvertible()) throwBadInput("Y (D.86) is singular for the chosen Lambda_m");
  f.N = Z * luY.inverse();                                         // (D.96)
  f.A12 = A.topRightCorner(m, n - m);
  f.Ar = A.bottomRightCorner(n - m, n - m) - f.N * f.A12;          // (D.97)
  f.B0 = V - f.N * U;                                              // (D.98)
  return f;
}

DynamicCompensator dynamicProjectiveCompensator(const Mat& A, const Mat& B, const Mat& C,
                                                const Mat& K, const CVec& lambdaP,
                                                const CVec& lambdaM, const Mat& P0,
                                                const Mat& Wp0) {
  DynamicCompensator dc;
  dc.fictitious = projectiveFictitious(A, B, C, K, lambdaP, lambdaM);
  const FictitiousSystem& f = dc.fictitious;
  const Eigen::Index n = A.rows(), m = C.rows(), p = lambdaP.size();
  if (P0.rows() != p || P0.cols() != m)
    throwBadInput("P0 must be p x m = " + std::to_string(p) + "x" + std::to_string(m));
  const Mat Wp = Wp0.size() == 0 ? Mat(Mat::Identity(p, p)) : Wp0;
  if (Wp.rows() != p || Wp.cols() != p || !Wp.fullPivLu().isInvertible())
    throwBadInput("Wp must be an invertible p x p matrix");
  const Mat U = f.p.X.topRows(m), Y = f.m.X.topRows(m);
  const Mat& Lp = f.p.Lambda;
  const Mat& Lm = f.m.Lambda;
  const Mat IPU = Mat::Identity(p, p) + P0 * U;
  const Eigen::FullPivLU<Mat> luIPU(IPU);
  if (!luIPU.isInvertible()) throwBadInput("I + P0 U (D.103) is singular: choose another P0");
  dc.Lbold = luIPU.solve(P0 * Y);                                   // (D.103)
  const Mat YUL = Y - U * dc.Lbold;
  const Eigen::FullPivLU<Mat> luYUL(YUL);
  if (!luYUL.isInvertible()) throwBadInput("Y − U L (D.104) is singular: choose another P0");
  const Mat D0 = (dc.Lbold * Lm - Lp * dc.Lbold) * luYUL.inverse();  // (D.104)–(D.106)
  const Mat H0 = Lp - D0 * U;                                        // (D.107)
  const Mat WpInv = Wp.inverse();
  dc.H = Wp * H0 * WpInv;                                           // (D.108)
  dc.D = Wp * D0;                                                   // (D.109)
  dc.Nm = f.N - f.B0 * P0;                                          // (D.100)
  dc.Np = f.B0 * IPU * WpInv;                                       // (D.101)
  dc.Ar1 = f.Ar + f.B0 * P0 * f.A12;                                // (D.102)
  const Mat Km = K.leftCols(m), Knm = K.rightCols(n - m);
  dc.Kz = Knm * dc.Np;                                              // (D.110b)
  dc.Ky = Km + Knm * dc.Nm;
  dc.Acl = Mat::Zero(p + n, p + n);
  dc.Acl.topLeftCorner(p, p) = dc.H;
  dc.Acl.topRightCorner(p, n) = dc.D * C;
  dc.Acl.bottomLeftCorner(n, p) = -B * dc.Kz;
  dc.Acl.bottomRightCorner(n, n) = A - B * dc.Ky * C;
  dc.achieved = eigenvalues(dc.Acl);
  return dc;
}

namespace {
struct Augmented {
  Mat A1, B1;
};
Augmented augmentIntegrator(const Mat& A, const Mat& B, const Mat& C) {
  validatePair(A, B);
  const Eigen::Index n = A.rows(), m = C.rows(), r = B.cols();
  if (C.cols() != n) throwBadInput("C must have " + std::to_string(n) + " columns");
  Augmented a;
  a.A1 = Mat::Zero(m + n, m + n);  // (D.111) / corrected (D.115): [0 C; 0 A]
  a.A1.topRightCorner(m, n) = C;
  a.A1.bottomRightCorner(n, n) = A;
  a.B1 = Mat::Zero(m + n, r);
  a.B1.bottomRows(n) = B;
  return a;
}
}  // namespace

PIResult piProjective(const Mat& A, const Mat& B, const Mat& C, const Mat& K1, const CVec& keep) {
  const Augmented a = augmentIntegrator(A, B, C);
  const Eigen::Index n = A.rows(), m = C.rows();
  Mat C1 = Mat::Zero(2 * m, m + n);  // y_1 = [z; y]
  C1.topLeftCorner(m, m) = Mat::Identity(m, m);
  C1.bottomRightCorner(m, n) = C;
  const ProjectiveResult pr = projectiveControl(a.A1, a.B1, C1, K1, keep);
  PIResult res;
  res.AI = pr.Ky.leftCols(m);   // (D.114)
  res.AP = pr.Ky.rightCols(m);  // (D.113)
  res.Acl = pr.Acl;
  res.residual = pr.residual;
  return res;
}

PIDResult pidProjective(const Mat& A, const Mat& B, const Mat& C, const Mat& K1, const CVec& keep) {
  const Augmented a = augmentIntegrator(A, B, C);
  const Eigen::Index n = A.rows(), m = C.rows(), r = B.cols();
  if (n + m < 3 * m) throwBadInput("PID realisation needs n + m >= 3m (y, its integral and derivative)");
  if (keep.size() != 3 * m)
    throwBadInput("PID realisation keeps 3m = " + std::to_string(3 * m) + " eigenvalues");
  checkGain(a.A1, a.B1, K1);
  // y_1 = C_1 x_1 + D_1 u with C_1 = [I 0; 0 C; 0 CA], D_1 = [0; 0; CB] (D.115).
  Mat C1 = Mat::Zero(3 * m, m + n), D1 = Mat::Zero(3 * m, r);
  C1.topLeftCorner(m, m) = Mat::Identity(m, m);
  C1.block(m, m, m, n) = C;
  C1.block(2 * m, m, m, n) = C * A;
  D1.bottomRows(m) = C * B;
  const RealEigenBasis kb = eigRealBasis(a.A1 - a.B1 * K1, keep);
  const Mat C1X = C1 * kb.X;
  const Eigen::FullPivLU<Mat> lu(C1X);
  if (!lu.isInvertible()) throwBadInput("C_1 X is singular for the kept eigenvectors (D.120)");
  PIDResult res;
  res.Khat = K1 * kb.X * lu.inverse();  // (D.120): u = −K̂_1 C_1 x_1
  const Mat IDK = Mat::Identity(3 * m, 3 * m) - D1 * res.Khat;
  const Eigen::FullPivLU<Mat> lu2(IDK);
  if (!lu2.isInvertible()) throwBadInput("I − D_1 K̂_1 (D.121) is singular: no PID realisation");
  const Mat Kt = res.Khat * lu2.inverse();  // (D.121) [A_I A_P A_D]
  res.AI = Kt.leftCols(m);
  res.AP = Kt.middleCols(m, m);
  res.AD = Kt.rightCols(m);
  res.Acl = a.A1 - a.B1 * res.Khat * C1;
  res.residual = removeKept(eigenvalues(res.Acl), kb.Lambda);
  return res;
}

}  // namespace trajkit::control

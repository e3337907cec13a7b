#include "trajkit/control/pid_realisation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "trajkit/control/output_feedback.hpp"
#include "trajkit/control/state_space.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/core/format.hpp"

namespace trajkit::control {

namespace {

// `all` with the values `kept` removed (greedy nearest match).
CVec removeValues(const CVec& all, const CVec& kept) {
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

// eig(M) with the kept eigenvalues removed (greedy nearest match).
CVec removeKept(const CVec& all, const Mat& Lambda) { return removeValues(all, eigenvalues(Lambda)); }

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

// ---- generalised PID (D.122) ----------------------------------------------------------------

namespace {

bool isRealValue(Complex v) { return std::abs(v.imag()) <= 1e-9 * std::max(1.0, std::abs(v)); }

bool containsValue(const CVec& set, Complex v) {
  for (Eigen::Index i = 0; i < set.size(); ++i)
    if (std::abs(set(i) - v) <= 1e-9 * std::max(1.0, std::abs(v))) return true;
  return false;
}

bool conjugateClosed(const CVec& set) {
  for (Eigen::Index i = 0; i < set.size(); ++i)
    if (!isRealValue(set(i)) && !containsValue(set, std::conj(set(i)))) return false;
  return true;
}

std::string dimsOf(const Mat& M) { return std::to_string(M.rows()) + "x" + std::to_string(M.cols()); }

// The real bases (D.70) of Λ_p and Λ_m are formed separately, so a conjugate pair must lie
// wholly in one of the two sets.
void requireNoSplitPair(const CVec& lp, const CVec& lm) {
  const CVec* sets[2] = {&lp, &lm};
  for (int k = 0; k < 2; ++k) {
    const CVec& set = *sets[k];
    const CVec& other = *sets[1 - k];
    for (Eigen::Index i = 0; i < set.size(); ++i) {
      const Complex v = set(i);
      if (isRealValue(v) || containsValue(set, std::conj(v)) || !containsValue(other, std::conj(v)))
        continue;
      CVec pair(2);
      pair << v, std::conj(v);
      throwBadInput("generalised PID: the conjugate pair " + formatSpectrum(pair) +
                    " is split between Lambda_p and Lambda_m; put both members in the same set");
    }
  }
}

// PI-augmented plant (D.111): x_1 = [z; x], A_1 = [0 C; 0 A], B_1 = [0; B] and, because
// C = [I_m 0], y_1 = [z; y] = C_1 x_1 with C_1 = [I_2m 0] — the form (D.66) that the dynamic
// compensator needs.
struct PIPlant {
  Mat A1, B1, C1;
  Eigen::Index n = 0, m = 0, r = 0;
};

PIPlant piPlant(const Mat& A, const Mat& B, const Mat& C, const Mat& K1) {
  validatePair(A, B);
  PIPlant pl;
  pl.n = A.rows();
  pl.m = C.rows();
  pl.r = B.cols();
  if (C.cols() != pl.n)
    throwBadInput("C must have " + std::to_string(pl.n) + " columns, got " + dimsOf(C));
  if (pl.m == 0 || !isStandardOutput(C))
    throwBadInput("generalised PID (D.122) needs C = [I_m 0] (D.66), so that the PI-augmented "
                  "output is y_1 = [I_2m 0] x_1: transform to the observable form first");
  if (K1.rows() != pl.r || K1.cols() != pl.m + pl.n)
    throwBadInput("K1 must be r x (m + n) = " + std::to_string(pl.r) + "x" +
                  std::to_string(pl.m + pl.n) + " (gain of the PI-augmented state [z; x]), got " +
                  dimsOf(K1));
  requireFinite(K1, "K1");
  const Augmented a = augmentIntegrator(A, B, C);
  pl.A1 = a.A1;
  pl.B1 = a.B1;
  pl.C1 = Mat::Zero(2 * pl.m, pl.m + pl.n);
  pl.C1.leftCols(2 * pl.m) = Mat::Identity(2 * pl.m, 2 * pl.m);
  return pl;
}

void requireResidualDynamics(const PIPlant& pl) {
  if (pl.n == pl.m)
    throwBadInput("generalised PID: n = m, the PI realisation has no residual spectrum; use "
                  "piProjective");
}

void requireLambdaM(const PIPlant& pl, const CVec& lm) {
  if (lm.size() != 2 * pl.m)
    throwBadInput("generalised PID: Lambda_m must hold 2m = " + std::to_string(2 * pl.m) +
                  " eigenvalues (one per component of y_1 = [z; y]), got " +
                  std::to_string(lm.size()));
}

void checkSets(const PIPlant& pl, const CVec& lp, const CVec& lm) {
  requireResidualDynamics(pl);
  requireLambdaM(pl, lm);
  if (lp.size() < 1 || lp.size() > pl.n - pl.m)
    throwBadInput("generalised PID: Lambda_p must hold p = dim z_1 eigenvalues with 1 <= p <= "
                  "n - m = " + std::to_string(pl.n - pl.m) + ", got " +
                  std::to_string(lp.size()));
  requireNoSplitPair(lp, lm);
}

// Full-rank factors of the fictitious input and output matrices (SVD):
// B_0 = L Q_bᵀ (L: n_r × b), and the c leading directions of A_12: Q_cᵀ A_12 = R (c × n_r).
// D.6 assumes rank B = r and rank C = m, hence the compression; c is capped so that
// b + c − 1 ≤ n_r (D.6 cannot place more poles than there are).
struct Factors {
  int b = 0, rankA12 = 0, c = 0;
  Mat L, Qb, R, Qc;
};

Factors factorFictitious(const FictitiousSystem& f, double rankTol) {
  const Eigen::Index nr = f.Ar.rows();
  if (nr == 0 || f.Ar.cols() != nr)
    throwBadInput("P0 design: A_r is empty or not square: there is no residual spectrum to place");
  if (f.B0.rows() != nr || f.A12.cols() != nr)
    throwBadInput("P0 design: B_0 must have dim A_r = " + std::to_string(nr) +
                  " rows and A_12 as many columns, got B_0 " + dimsOf(f.B0) + ", A_12 " +
                  dimsOf(f.A12));
  const Eigen::JacobiSVD<Mat> sb(f.B0, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::JacobiSVD<Mat> sc(f.A12, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto rankOf = [&](const Vec& sv) {
    const double thr = rankTol * std::max(1.0, sv.size() > 0 ? sv(0) : 0.0);
    int k = 0;
    for (Eigen::Index i = 0; i < sv.size(); ++i)
      if (sv(i) > thr) ++k;
    return k;
  };
  Factors fa;
  fa.b = rankOf(sb.singularValues());
  fa.rankA12 = rankOf(sc.singularValues());
  if (fa.b == 0)
    throwNumerical("P0 design: B_0 = V - N U (D.98) is zero, so P_0 cannot move the residual "
                   "spectrum (D.102); choose other Lambda_p or a larger p");
  if (fa.rankA12 == 0)
    throwNumerical("P0 design: A_12 is zero, so the residual states do not reach the output and "
                   "P_0 cannot move the residual spectrum (D.102)");
  fa.c = std::min(fa.rankA12, static_cast<int>(nr) - fa.b + 1);
  fa.L = sb.matrixU().leftCols(fa.b) * sb.singularValues().head(fa.b).asDiagonal();
  fa.Qb = sb.matrixV().leftCols(fa.b);
  fa.R = sc.singularValues().head(fa.c).asDiagonal() * sc.matrixV().leftCols(fa.c).transpose();
  fa.Qc = sc.matrixU().leftCols(fa.c);
  return fa;
}

// Fills Seraji's level 1 (n1 poles) and level 2 (n2 poles) from the leading items of `t`
// (a conjugate pair is one item and stays within one level, [spec] D.6).
void splitLevels(const CVec& t, int n1, int n2, CVec& l1, CVec& l2) {
  std::vector<Complex> a, b;
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    if (static_cast<int>(a.size()) == n1 && static_cast<int>(b.size()) == n2) break;
    std::vector<Complex> item;
    if (isRealValue(t(i)))
      item = {Complex(t(i).real(), 0.0)};
    else if (t(i).imag() > 0)
      item = {t(i), std::conj(t(i))};
    else
      continue;  // the partner of an earlier (or later) λ with Im λ > 0
    const int sz = static_cast<int>(item.size());
    if (static_cast<int>(a.size()) + sz <= n1)
      a.insert(a.end(), item.begin(), item.end());
    else if (static_cast<int>(b.size()) + sz <= n2)
      b.insert(b.end(), item.begin(), item.end());
  }
  if (static_cast<int>(a.size()) != n1 || static_cast<int>(b.size()) != n2)
    throwBadInput("P0 design: " + std::to_string(n1 + n2) + " target poles are needed (" +
                  std::to_string(n1) + " for Seraji level 1 = rank B_0 - 1, " +
                  std::to_string(n2) + " for level 2, a conjugate pair within one level); the "
                  "targets " + formatSpectrum(t) + " do not provide them");
  l1 = CVec(static_cast<Eigen::Index>(a.size()));
  l2 = CVec(static_cast<Eigen::Index>(b.size()));
  for (size_t i = 0; i < a.size(); ++i) l1(static_cast<Eigen::Index>(i)) = a[i];
  for (size_t i = 0; i < b.size(); ++i) l2(static_cast<Eigen::Index>(i)) = b[i];
}

// Candidates for Seraji's free vector k_1 (c entries): all ones, the unit vectors, and three
// fixed pseudo-random vectors (deterministic, so the design is reproducible).
std::vector<Vec> k1Candidates(int c) {
  std::vector<Vec> out;
  out.push_back(Vec::Ones(c));
  if (c > 1)
    for (int j = 0; j < c; ++j) out.push_back(Vec::Unit(c, j));
  for (int t = 0; t < 3; ++t) {
    Vec v(c);
    for (int j = 0; j < c; ++j) v(j) = std::sin(0.7 * (j + 1) * (t + 1) + 0.3 * (t + 2));
    out.push_back(v);
  }
  return out;
}

}  // namespace

P0Design placeP0Seraji(const FictitiousSystem& f, const CVec& targets, const Vec& k1, int fix,
                       double rankTol) {
  requireConjugateClosed(targets, "P0 design targets");
  const Factors fa = factorFictitious(f, rankTol);
  P0Design d;
  d.rankB0 = fa.b;
  d.rankA12 = fa.rankA12;
  d.outputDirections = fa.c;
  d.placed = fa.b + fa.c - 1;  // D.6: r + m − 1 poles of (A_r, L, R)
  splitLevels(targets, fa.b - 1, fa.c, d.level1, d.level2);
  const Vec kv = k1.size() == 0 ? Vec(Vec::Ones(fa.c)) : k1;
  if (kv.size() != fa.c)
    throwBadInput("P0 design: k1 must have " + std::to_string(fa.c) +
                  " entries (the used directions of A_12), got " + std::to_string(kv.size()));
  if (fix < 0 || fix >= fa.b)
    throwBadInput("P0 design: the fixed coordinate must lie in 0..rank B_0 - 1 = " +
                  std::to_string(fa.b - 1) + ", got " + std::to_string(fix));
  SerajiOptions so;
  so.fix1 = so.fix2 = fix;
  const SerajiResult sr = outputFeedbackSeraji(f.Ar, fa.L, fa.R, d.level1, d.level2, kv, so);
  // D.6 closes A_r − L K R; the fictitious loop is A_r + B_0 P_0 A_12 (D.102) with
  // B_0 Q_b = L and Q_cᵀ A_12 = R, hence P_0 = −Q_b K Q_cᵀ (D.6 with K = −P_0).
  d.P0 = -fa.Qb * sr.K * fa.Qc.transpose();
  d.achieved = eigenvalues(f.Ar + f.B0 * d.P0 * f.A12);  // (D.102)
  CVec placed(d.level1.size() + d.level2.size());
  placed << d.level1, d.level2;
  for (Eigen::Index i = 0; i < placed.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < d.achieved.size(); ++j)
      best = std::min(best, std::abs(d.achieved(j) - placed(i)));
    if (!(best <= 1e-6 * std::max(1.0, std::abs(placed(i)))))
      throwNumerical("P0 design: the fictitious loop A_r + B_0 P_0 A_12 has eigenvalues " +
                     formatSpectrum(d.achieved) + ", which miss the placed pole " +
                     formatSpectrum(placed.segment(i, 1)) + " (ill-conditioned placement)");
  }
  return d;
}

FictitiousSystem generalisedPidFictitious(const Mat& A, const Mat& B, const Mat& C, const Mat& K1,
                                          const CVec& lambdaP, const CVec& lambdaM) {
  const PIPlant pl = piPlant(A, B, C, K1);
  checkSets(pl, lambdaP, lambdaM);
  return projectiveFictitious(pl.A1, pl.B1, pl.C1, K1, lambdaP, lambdaM);  // (D.96)–(D.98)
}

GeneralisedPIDResult generalisedPid(const Mat& A, const Mat& B, const Mat& C, const Mat& K1,
                                    const CVec& lambdaP, const CVec& lambdaM, const Mat& P0,
                                    const Mat& Wp) {
  const PIPlant pl = piPlant(A, B, C, K1);
  checkSets(pl, lambdaP, lambdaM);
  const Eigen::Index p = lambdaP.size(), m = pl.m;
  if (P0.rows() != p || P0.cols() != 2 * m)
    throwBadInput("generalised PID: P0 must be p x 2m = " + std::to_string(p) + "x" +
                  std::to_string(2 * m) + " (dim z_1 x dim y_1), got " + dimsOf(P0));
  requireFinite(P0, "P0");
  GeneralisedPIDResult res;
  // (D.122): the dynamic compensator (D.79)–(D.110) of the PI-augmented plant, x := x_1,
  // y := y_1, z := z_1.
  res.compensator = dynamicProjectiveCompensator(pl.A1, pl.B1, pl.C1, K1, lambdaP, lambdaM, P0, Wp);
  const DynamicCompensator& dc = res.compensator;
  // (D.110b) u = −K_z z_1 − K_y y_1 with y_1 = [∫y; y]: A_z = K_z, [A_I A_P] = K_y.
  res.Az = dc.Kz;
  res.AI = dc.Ky.leftCols(m);
  res.AP = dc.Ky.rightCols(m);
  // (D.110a) ż_1 = H z_1 + D y_1 with D = [D_z D_y].
  res.H = dc.H;
  res.Dz = dc.D.leftCols(m);
  res.Dy = dc.D.rightCols(m);
  res.Acl = dc.Acl;  // state [z_1; x_1] = [z_1; z; x]
  res.achieved = dc.achieved;
  res.residual = eigenvalues(dc.Ar1);  // (D.102)
  return res;
}

GeneralisedPIDDesign designGeneralisedPid(const Mat& A, const Mat& B, const Mat& C,
                                          const Mat& K1, const CVec& lambdaM, const CVec& poolP,
                                          const GeneralisedPIDOptions& opt) {
  const PIPlant pl = piPlant(A, B, C, K1);
  requireResidualDynamics(pl);
  requireLambdaM(pl, lambdaM);
  requireConjugateClosed(lambdaM, "Lambda_m");
  if (opt.maxOrder < 0)
    throwBadInput("generalised PID: maxOrder must be >= 0 (0: n - m), got " +
                  std::to_string(opt.maxOrder));
  if (!(opt.rankTol > 0.0)) throwBadInput("generalised PID: rankTol must be positive");
  if (std::isnan(opt.residualRealPartBound))
    throwBadInput("generalised PID: residualRealPartBound is NaN");
  const Eigen::Index nr = pl.n - pl.m;
  CVec pool = poolP;
  if (pool.size() == 0) {
    // The other eigenvalues of A_1 − B_1K_1, dominant (largest real part) first, pairs adjacent.
    const CVec rest = removeValues(eigenvalues(pl.A1 - pl.B1 * K1), lambdaM);
    std::vector<std::vector<Complex>> items;
    for (Eigen::Index i = 0; i < rest.size(); ++i) {
      if (isRealValue(rest(i)))
        items.push_back({Complex(rest(i).real(), 0.0)});
      else if (rest(i).imag() > 0)
        items.push_back({rest(i), std::conj(rest(i))});
    }
    std::stable_sort(items.begin(), items.end(), [](const auto& x, const auto& y) {
      return x[0].real() > y[0].real();
    });
    std::vector<Complex> flat;
    for (const auto& it : items) flat.insert(flat.end(), it.begin(), it.end());
    pool = CVec(static_cast<Eigen::Index>(flat.size()));
    for (size_t i = 0; i < flat.size(); ++i) pool(static_cast<Eigen::Index>(i)) = flat[i];
  }
  const Eigen::Index pmax =
      std::min<Eigen::Index>({opt.maxOrder > 0 ? opt.maxOrder : nr, nr, pool.size()});
  if (pmax < 1) throwBadInput("generalised PID: no candidate eigenvalues for Lambda_p");

  GeneralisedPIDDesign out;
  double bestRe = std::numeric_limits<double>::infinity();
  Eigen::Index bestP = 0;
  std::string ranks;
  for (Eigen::Index p = 1; p <= pmax; ++p) {
    GeneralisedPIDAttempt at;
    at.p = static_cast<int>(p);
    at.maxResidualRealPart = std::numeric_limits<double>::infinity();
    const CVec lp = pool.head(p);
    if (!conjugateClosed(lp)) {
      at.failure = "the first p candidates would split a conjugate pair";
      out.attempts.push_back(at);
      continue;
    }
    std::string lastFailure;
    bool accepted = false;
    try {
      const FictitiousSystem f = generalisedPidFictitious(A, B, C, K1, lp, lambdaM);
      const Factors fa = factorFictitious(f, opt.rankTol);
      at.rankB0 = fa.b;
      at.rankA12 = fa.rankA12;
      at.placed = fa.b + fa.c - 1;
      ranks += (ranks.empty() ? "" : ", ") + std::string("p = ") + std::to_string(p) + ": " +
               std::to_string(fa.b) + " + " + std::to_string(fa.rankA12) + " - 1";
      CVec targets = opt.residualTargets;
      if (targets.size() == 0) {
        double s = 0.0;
        for (Eigen::Index i = 0; i < lp.size(); ++i) s = std::max(s, std::abs(lp(i).real()));
        for (Eigen::Index i = 0; i < lambdaM.size(); ++i)
          s = std::max(s, std::abs(lambdaM(i).real()));
        if (s == 0.0) s = 1.0;
        targets = CVec(nr);
        for (Eigen::Index k = 0; k < nr; ++k) targets(k) = -s * (1.5 + 0.5 * static_cast<double>(k));
      }
      for (const Vec& kv : k1Candidates(fa.c)) {
        for (int fix = 0; fix < fa.b && !accepted; ++fix) {
          try {
            const P0Design d0 = placeP0Seraji(f, targets, kv, fix, opt.rankTol);
            GeneralisedPIDResult g = generalisedPid(A, B, C, K1, lp, lambdaM, d0.P0);
            const double re = g.residual.real().maxCoeff();
            at.maxResidualRealPart = std::min(at.maxResidualRealPart, re);
            if (re < 0.0 && re <= opt.residualRealPartBound) {
              out.pid = std::move(g);
              out.lambdaP = lp;
              out.p0 = d0;
              accepted = true;
            }
          } catch (const Error& e) {
            lastFailure = e.message();
          }
        }
        if (accepted) break;
      }
    } catch (const Error& e) {
      lastFailure = e.message();
    }
    if (at.maxResidualRealPart < bestRe) bestRe = at.maxResidualRealPart, bestP = p;
    if (!accepted)
      at.failure = std::isfinite(at.maxResidualRealPart)
                       ? "residual spectrum not acceptable (best max Re = " +
                             formatNumber(at.maxResidualRealPart) + ")"
                       : lastFailure;
    out.attempts.push_back(at);
    if (accepted) return out;
  }
  std::string msg = "generalised PID (D.122): no p = dim z_1 in 1.." + std::to_string(pmax) +
                    " gave a residual spectrum eig(A_r1) with Re < 0";
  if (opt.residualRealPartBound < 0.0) msg += " and Re <= " + formatNumber(opt.residualRealPartBound);
  if (std::isfinite(bestRe))
    msg += "; best max Re = " + formatNumber(bestRe) + " at p = " + std::to_string(bestP);
  else if (!out.attempts.empty())
    msg += "; last failure: " + out.attempts.back().failure;
  msg += "; through P_0 only rank B_0 + rank A_12 - 1 poles can be placed";
  if (!ranks.empty()) msg += " (" + ranks + ")";
  throwNumerical(msg);
}

}  // namespace trajkit::control

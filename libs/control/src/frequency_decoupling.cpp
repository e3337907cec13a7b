#include "trajkit/control/frequency_decoupling.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "trajkit/control/frequency_design.hpp"
#include "trajkit/core/error.hpp"

namespace trajkit::control {

namespace {

std::string num(int i) { return std::to_string(i); }

// Generic evaluation points: away from the real axis and from small integers, where test and
// design poles usually sit.
const Complex kSamplePoints[] = {{0.37, 1.13}, {-0.71, 0.43}, {1.9, -0.6}, {0.05, 2.7}};

int complexRank(const CMat& M, double tol) {
  if (M.size() == 0) return 0;
  const Eigen::JacobiSVD<CMat> svd(M);
  const Vec sv = svd.singularValues();
  int r = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv(i) > tol * std::max(1.0, sv(0))) ++r;
  return r;
}

bool allFinite(const CMat& M) {
  for (Eigen::Index i = 0; i < M.size(); ++i)
    if (!std::isfinite(M(i).real()) || !std::isfinite(M(i).imag())) return false;
  return true;
}

CMat evalGeneric(const TransferMatrix& W) {
  for (const Complex s : kSamplePoints) {
    const CMat V = W.eval(s);
    if (allFinite(V)) return V;
  }
  throwNumerical("transfer matrix has poles at every generic sample point");
}

TransferMatrix selectColumns(const TransferMatrix& W, const std::vector<int>& cols) {
  TransferMatrix S(W.rows(), static_cast<int>(cols.size()));
  for (int i = 0; i < W.rows(); ++i)
    for (size_t c = 0; c < cols.size(); ++c) S(i, static_cast<int>(c)) = W(i, cols[c]);
  return S;
}

// num/den with common factors cancelled (Euclid with relative tolerance) and den monic.
Rational reduced(Polynomial n, Polynomial d, double tol) {
  if (n.isZero()) return {Polynomial(), Polynomial::constant(1.0)};
  const Polynomial g = Polynomial::gcd(n, d, tol);
  if (g.degree() > 0) {
    n = n.divmod(g).first;
    d = d.divmod(g).first;
  }
  const double lead = d.leading();
  return {n * (1.0 / lead), d * (1.0 / lead)};
}

CVec closedRightHalfPlane(const CVec& z) {
  std::vector<Complex> u;
  for (Eigen::Index i = 0; i < z.size(); ++i)
    if (z(i).real() >= 0.0) u.push_back(z(i));
  CVec out(static_cast<Eigen::Index>(u.size()));
  for (size_t i = 0; i < u.size(); ++i) out(static_cast<Eigen::Index>(i)) = u[i];
  return out;
}

void rejectRankDeficientBstar(int rank, int p) {
  throwBadInput("rank B* = " + num(rank) + " < p = " + num(p) +
                ": W cannot be decoupled by state feedback (E.25)");
}

}  // namespace

RowGcdSplit splitRowGcd(const PolyMatrix& Rt, const CoprimeOptions& opt) {
  RowGcdSplit out{PolyMatrix(Rt.rows(), Rt.rows()), PolyMatrix(Rt.rows(), Rt.cols())};
  for (int i = 0; i < Rt.rows(); ++i) {
    Polynomial g;
    for (int j = 0; j < Rt.cols(); ++j) {
      if (Rt(i, j).isZero()) continue;
      g = g.isZero() ? Rt(i, j).monic() : Polynomial::gcd(g, Rt(i, j), opt.rankTol);
    }
    if (g.isZero()) throwBadInput("row " + num(i + 1) + " of R~ is zero: W~ is singular (E.22c)");
    out.Rdiag(i, i) = g;  // (E.22c) monic GCD of row i of R̃
    for (int j = 0; j < Rt.cols(); ++j) {
      if (Rt(i, j).isZero()) continue;
      auto [q, r] = Rt(i, j).divmod(g);
      if (r.maxAbsCoeff() > opt.divisionTol * std::max(1.0, Rt(i, j).maxAbsCoeff()))
        throwNumerical("row GCD of R~ does not divide entry (" + num(i + 1) + "," + num(j + 1) + ")");
      out.Rhat(i, j) = q.trimmed(opt.divisionTol);
    }
  }
  return out;
}

Mat columnSelector(int m, const std::vector<int>& columns) {
  Mat G = Mat::Zero(m, static_cast<Eigen::Index>(columns.size()));
  for (size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] < 0 || columns[i] >= m)
      throwBadInput("selected column " + num(columns[i] + 1) + " is out of range 1.." + num(m));
    G(columns[i], static_cast<Eigen::Index>(i)) = 1.0;  // (E.21) row j_i = e_i^T
  }
  return G;
}

SeriesDecoupler seriesDecoupler(const TransferMatrix& W, const std::vector<Polynomial>& Pd,
                                const SeriesDecouplerOptions& opt) {
  const int p = W.rows(), m = W.cols();
  if (p == 0 || m == 0) throwBadInput("transfer matrix must have at least one row and column");
  if (p > m)
    throwBadInput("series decoupling needs p <= m (E.3), got p = " + num(p) + ", m = " + num(m));
  if (static_cast<int>(Pd.size()) != p)
    throwBadInput("P_d needs p = " + num(p) + " diagonal entries, got " + num(static_cast<int>(Pd.size())));
  for (int i = 0; i < p; ++i)
    if (Pd[static_cast<size_t>(i)].isZero()) throwBadInput("P_d entry " + num(i + 1) + " is zero");
  SeriesDecoupler out;
  const CMat W0 = evalGeneric(W);
  const double rtol = opt.coprime.rankTol;
  if (!opt.columns.empty()) {
    if (static_cast<int>(opt.columns.size()) != p)
      throwBadInput("select exactly p = " + num(p) + " columns j_1..j_p (E.21), got " +
                    num(static_cast<int>(opt.columns.size())));
    for (int j : opt.columns) {
      if (j < 0 || j >= m) throwBadInput("selected column " + num(j + 1) + " is out of range 1.." + num(m));
      bool zero = true;
      for (int i = 0; i < p; ++i) zero = zero && W(i, j).num.isZero();
      if (zero) throwBadInput("column " + num(j + 1) + " of W is zero and cannot be selected (E.21)");
    }
    out.columns = opt.columns;
    CMat S(p, p);
    for (int c = 0; c < p; ++c) S.col(c) = W0.col(out.columns[static_cast<size_t>(c)]);
    if (complexRank(S, rtol) < p)
      throwBadInput("the selected columns of W are dependent: W G~ is singular (E.21)");
  } else {
    CMat S(p, 0);
    for (int j = 0; j < m && static_cast<int>(out.columns.size()) < p; ++j) {
      CMat T(p, S.cols() + 1);
      T << S, W0.col(j);
      if (complexRank(T, rtol) == T.cols()) {
        S = T;
        out.columns.push_back(j);
      }
    }
    if (static_cast<int>(out.columns.size()) < p)
      throwBadInput("rank W = " + num(static_cast<int>(out.columns.size())) + " < p = " + num(p) +
                    ": W cannot be decoupled (E.21)");
  }
  out.Gtilde = columnSelector(m, out.columns);
  // (E.22a) W G̃ = R̃ P̃^{-1}, minimal.
  out.factorization = minimalRightFactorization(selectColumns(W, out.columns), opt.coprime);
  const PolyMatrix& Rt = out.factorization.R;
  const PolyMatrix& Pt = out.factorization.P;
  // (E.22c) R̃ = R̃_diag R̂.
  const RowGcdSplit split = splitRowGcd(Rt, opt.coprime);
  out.Rdiag = split.Rdiag;
  out.Rhat = split.Rhat;
  // (E.22e) R_d = R̃_diag unless given.
  const bool defaultRd = opt.Rd.empty();
  if (!defaultRd && static_cast<int>(opt.Rd.size()) != p)
    throwBadInput("R_d needs p = " + num(p) + " diagonal entries, got " + num(static_cast<int>(opt.Rd.size())));
  for (int i = 0; i < p; ++i) out.Rd.push_back(defaultRd ? out.Rdiag(i, i) : opt.Rd[static_cast<size_t>(i)]);
  out.Pd = Pd;
  // (E.23) warning data.
  out.detRhat = out.Rhat.det().trimmed(opt.coprime.divisionTol);
  if (out.detRhat.isZero()) throwNumerical("det R^ vanishes although W G~ is nonsingular");
  out.decouplingZeros = out.detRhat.roots();
  out.unstableZeros = closedRightHalfPlane(out.decouplingZeros);
  // (E.22d) W_c = P̃ R̂^{-1} R̃_diag^{-1} R_d P_d^{-1}, R̂^{-1} = adj R̂ / det R̂; with the default
  // R_d the factor R̃_diag^{-1} R_d is exactly I.
  const PolyMatrix X = Pt * out.Rhat.adjugate();
  out.Wc = TransferMatrix(p, p);
  for (int i = 0; i < p; ++i)
    for (int j = 0; j < p; ++j) {
      Polynomial n = X(i, j), d = out.detRhat * Pd[static_cast<size_t>(j)];
      if (!defaultRd) {
        n = n * out.Rd[static_cast<size_t>(j)];
        d = d * out.Rdiag(j, j);
      }
      out.Wc(i, j) = reduced(n.trimmed(opt.coprime.divisionTol), d, opt.coprime.rankTol);
      if (out.Wc(i, j).num.degree() > out.Wc(i, j).den.degree()) out.proper = false;
    }
  out.precompensator = TransferMatrix(m, p);
  for (int i = 0; i < p; ++i)
    for (int j = 0; j < p; ++j) out.precompensator(out.columns[static_cast<size_t>(i)], j) = out.Wc(i, j);
  return out;
}

StateFeedbackDecouplingFD stateFeedbackDecoupleFD(const PolyMatrix& Rt, const PolyMatrix& Pt,
                                                  const std::vector<Polynomial>& Pd,
                                                  const FDDecouplingOptions& opt) {
  const int p = Pt.rows();
  const CoprimeOptions& co = opt.coprime;
  if (p == 0 || Pt.cols() != p)
    throwBadInput("P~ must be square (p x p), got " + num(Pt.rows()) + "x" + num(Pt.cols()));
  if (Rt.rows() != p || Rt.cols() != p)
    throwBadInput("R~ must be p x p = " + num(p) + "x" + num(p) + " (select p inputs with G~ first, E.25), got " +
                  num(Rt.rows()) + "x" + num(Rt.cols()));
  if (static_cast<int>(Pd.size()) != p)
    throwBadInput("P_d needs p = " + num(p) + " diagonal entries, got " + num(static_cast<int>(Pd.size())));
  if (!Pt.isColumnProper(co.rankTol)) throwBadInput("P~ must be column-proper (E.30)");
  StateFeedbackDecouplingFD out;
  const std::vector<int> d = Pt.colDegrees();
  const Mat GcP = Pt.leadingColCoeff();
  // (E.24) for W̃ = R̃ P̃^{-1} with P̃ column-proper: P̃^{-1} = diag(s^{−d}) Γ_c^{-1}(I + O(1/s)),
  // so f_i = min_j (d_j − ∂R̃_ij) and row i of B* is (coefficients of s^{d_j − f_i}) Γ_c^{-1}.
  Mat Bw(p, p);
  for (int i = 0; i < p; ++i) {
    int fi = -1;
    for (int j = 0; j < p; ++j)
      if (!Rt(i, j).isZero()) {
        const int rel = d[static_cast<size_t>(j)] - Rt(i, j).degree();
        fi = fi < 0 ? rel : std::min(fi, rel);
      }
    if (fi < 0) throwBadInput("row " + num(i + 1) + " of R~ is zero: B* is undefined (E.24)");
    out.f.push_back(fi);
    Eigen::RowVectorXd c(p);
    for (int j = 0; j < p; ++j) c(j) = Rt(i, j).coeff(d[static_cast<size_t>(j)] - fi);
    Bw.row(i) = (GcP.transpose().fullPivLu().solve(c.transpose())).transpose();
  }
  const int rB = rankTol(Bw, co.rankTol);
  if (rB < p) rejectRankDeficientBstar(rB, p);
  // (E.26) R̃ = R̃_diag R̂.
  const RowGcdSplit split = splitRowGcd(Rt, co);
  out.Rdiag = split.Rdiag;
  out.Rhat = split.Rhat;
  // (E.27b) ∂P_{d_i} = f_i + ∂c_i[R̃_diag].
  Mat Pdh = Mat::Zero(p, p);  // (E.28)
  for (int i = 0; i < p; ++i) {
    const int want = out.f[static_cast<size_t>(i)] + out.Rdiag(i, i).degree();
    const int got = Pd[static_cast<size_t>(i)].degree();
    if (got != want)
      throwBadInput("P_d," + num(i + 1) + " must have degree f_" + num(i + 1) + " + deg R~diag_" +
                    num(i + 1) + " = " + num(want) + " (E.27b), got " + num(got));
    Pdh(i, i) = Pd[static_cast<size_t>(i)].leading();
  }
  out.Pd = PolyMatrix::diagonal(Pd);
  // (E.30) P̃_d R̂ is column-proper with the column degrees of P̃.
  const PolyMatrix PdRhat = out.Pd * out.Rhat;
  if (PdRhat.colDegrees() != d)
    throwNumerical("column degrees of P_d R^ differ from those of P~ (E.30): B~* is not reliable");
  // (E.33) Γ_c[P̃_d R̂] = [P̃_d]_h B̃* Γ_c[P̃] ⇒ B̃*; G = B̃*^{-1} [P̃_d]_h^{-1}.
  const Mat GcPR = PdRhat.leadingColCoeff();
  out.Bstar = Pdh.inverse() * GcP.transpose().fullPivLu().solve(GcPR.transpose()).transpose();
  if ((out.Bstar - Bw).cwiseAbs().maxCoeff() > 1e-6 * std::max(1.0, Bw.cwiseAbs().maxCoeff()))
    throwNumerical("B~* of (E.29) and (E.33) disagree: the factorisation is numerically unreliable");
  const int rBt = rankTol(out.Bstar, co.rankTol);
  if (rBt < p) rejectRankDeficientBstar(rBt, p);
  out.G = out.Bstar.fullPivLu().solve(Pdh.inverse());
  // (E.34) F̃ = P̃ − G P̃_d R̂; its coefficients of s^{d_j} cancel (E.14): remove the residue.
  out.Ft = Pt - PolyMatrix::constant(out.G) * PdRhat;
  for (int j = 0; j < p; ++j) {
    const int dj = d[static_cast<size_t>(j)];
    double scale = 0.0, top = 0.0;
    for (int i = 0; i < p; ++i) {
      scale = std::max(scale, Pt(i, j).maxAbsCoeff());
      for (int t = dj; t <= out.Ft(i, j).degree(); ++t) top = std::max(top, std::abs(out.Ft(i, j).coeff(t)));
    }
    if (top > co.divisionTol * std::max(1.0, scale))
      throwNumerical("column " + num(j + 1) + " of F~ keeps the degree of P~ (E.14 fails numerically)");
    for (int i = 0; i < p; ++i) {
      std::vector<double> c = out.Ft(i, j).coeffs();
      if (static_cast<int>(c.size()) > dj) c.resize(static_cast<size_t>(dj));
      out.Ft(i, j) = Polynomial(std::move(c));
    }
  }
  // (E.32, corrected) R̃(P̃ − F̃)^{-1} G = R̃_diag P̃_d^{-1}, checked at generic points.
  const PolyMatrix Pcl = Pt - out.Ft;
  for (const Complex s : kSamplePoints) {
    const CMat T = Rt.eval(s) * Pcl.eval(s).fullPivLu().solve(out.G.cast<Complex>());
    CMat target = CMat::Zero(p, p);
    for (int i = 0; i < p; ++i) target(i, i) = out.Rdiag(i, i).eval(s) / Pd[static_cast<size_t>(i)].eval(s);
    const double rel = (T - target).cwiseAbs().maxCoeff() / std::max(1e-300, target.cwiseAbs().maxCoeff());
    out.closedLoopResidual = std::max(out.closedLoopResidual, rel);
  }
  if (!(out.closedLoopResidual <= opt.residualTol))
    throwNumerical("decoupled closed loop check (E.32) fails: relative residual " +
                   std::to_string(out.closedLoopResidual));
  out.detRhat = out.Rhat.det().trimmed(co.divisionTol);
  out.decouplingZeros = out.detRhat.roots();
  out.unstableDecouplingZeros = closedRightHalfPlane(out.decouplingZeros);
  out.closedLoopPoles = Pcl.det().trimmed(co.divisionTol).roots();
  return out;
}

FrequencyDecoupling decoupleByStateFeedbackFD(const TransferMatrix& W, const std::vector<Polynomial>& Pd,
                                              const FDDecouplingOptions& opt) {
  const int p = W.rows(), m = W.cols();
  if (p == 0 || m == 0) throwBadInput("transfer matrix must have at least one row and column");
  if (p > m)
    throwBadInput("decoupling by state feedback needs p <= m (E.3), got p = " + num(p) + ", m = " + num(m));
  FrequencyDecoupling out;
  out.BstarW = decouplingMatrixBstar(W).Bstar;  // (E.24)
  const int r = rankTol(out.BstarW, opt.coprime.rankTol);
  if (r < p) rejectRankDeficientBstar(r, p);
  // (E.25) G̃: p independent columns of B*, so that B* G̃ is invertible.
  const GramSchmidtSelection sel = gramSchmidtSelect(out.BstarW, opt.coprime.rankTol);
  out.columns.assign(sel.kept.begin(), sel.kept.begin() + p);
  out.Gtilde = columnSelector(m, out.columns);
  out.factorization = minimalRightFactorization(selectColumns(W, out.columns), opt.coprime);  // (E.26)
  out.design = stateFeedbackDecoupleFD(out.factorization.R, out.factorization.P, Pd, opt);
  return out;
}

}  // namespace trajkit::control

#include "trajkit/control/coprime_factorization.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include <Eigen/Dense>

#include "trajkit/core/error.hpp"

namespace trajkit::control {

namespace {

std::string idx(int i, int j) {
  std::string s(1, '(');
  s += std::to_string(i + 1);
  s += ',';
  s += std::to_string(j + 1);
  s += ')';
  return s;
}

void requireDN(const PolyMatrix& D, const PolyMatrix& N, const char* what) {
  if (D.rows() != D.cols() || D.rows() == 0)
    throwBadInput(std::string(what) + " needs a square, non-empty D (m x m), got " +
                  std::to_string(D.rows()) + "x" + std::to_string(D.cols()));
  if (N.cols() != D.cols())
    throwBadInput(std::string(what) + ": N must have m = " + std::to_string(D.cols()) +
                  " columns like D, got " + std::to_string(N.cols()));
}

// det D with the rounding residue of its leading coefficients removed; BadInput if singular.
Polynomial nonsingularDet(const PolyMatrix& D, double tol, const char* what) {
  const Polynomial d = D.det();
  double scale = 1.0;
  for (int i = 0; i < D.rows(); ++i) {
    double rmax = 0.0;
    for (int j = 0; j < D.cols(); ++j) rmax = std::max(rmax, D(i, j).maxAbsCoeff());
    scale *= rmax;
  }
  if (d.maxAbsCoeff() <= tol * scale)
    throwBadInput(std::string(what) + ": D is singular (det D = 0)");
  return d.trimmed(tol);
}

// Reduced row-echelon form of the rows of A in place, partial pivoting; entries ≤ thr are
// zero. Returns the pivot columns; rows [0, rank) are the non-zero rows, the rest are zero.
std::vector<int> rrefInPlace(Mat& A, double thr) {
  std::vector<int> piv;
  Eigen::Index r = 0;
  for (Eigen::Index c = 0; c < A.cols() && r < A.rows(); ++c) {
    Eigen::Index best;
    const double mx = A.col(c).segment(r, A.rows() - r).cwiseAbs().maxCoeff(&best);
    if (mx <= thr) {
      A.col(c).segment(r, A.rows() - r).setZero();
      continue;
    }
    best += r;
    A.row(r).swap(A.row(best));
    A.row(r) /= A(r, c);  // (row-echelon (i)): leading element 1
    for (Eigen::Index i = 0; i < A.rows(); ++i)
      if (i != r && A(i, c) != 0.0) {
        A.row(i) -= A(i, c) * A.row(r);
        A(i, c) = 0.0;  // (ii): zeros below (and, reduced, above) each leading 1
      }
    piv.push_back(static_cast<int>(c));
    ++r;
  }
  A.bottomRows(A.rows() - r).setZero();
  return piv;
}

int detDegreeBound(const PolyMatrix& D, double tol) {
  return std::max(0, nonsingularDet(D, tol, "Sylvester ranks").degree());
}

}  // namespace

Mat sylvesterMatrix(const PolyMatrix& D, const PolyMatrix& N, int k) {
  requireDN(D, N, "Sylvester matrix");
  if (k < 1) throwBadInput("Sylvester matrix S_k needs k >= 1");
  const int m = D.cols(), p = N.rows();
  const int L = std::max({D.degree(), N.degree(), 0});  // (E.9) L = max(∂N, ∂D)
  const std::vector<Mat> Nc = N.coeffsDesc(L), Dc = D.coeffsDesc(L);  // N_0 = coeff of s^L
  Mat S = Mat::Zero(k * (p + m), (L + k) * m);
  for (int j = 0; j < k; ++j) {
    const int r0 = j * (p + m);
    // block-row pair j: [0 .. 0 N_0 .. N_L 0 .. 0] over [0 .. 0 D_0 .. D_L 0 .. 0], shifted j
    for (int t = 0; t <= L; ++t) {
      if (p > 0) S.block(r0, (j + t) * m, p, m) = Nc[static_cast<size_t>(t)];
      S.block(r0 + p, (j + t) * m, m, m) = Dc[static_cast<size_t>(t)];
    }
  }
  return S;
}

SylvesterRanks sylvesterRanks(const PolyMatrix& D, const PolyMatrix& N, const CoprimeOptions& opt) {
  requireDN(D, N, "Sylvester ranks");
  const int m = D.cols(), p = N.rows();
  const int kmax = detDegreeBound(D, opt.divisionTol) + 2;  // ν ≤ n ≤ ∂det D
  SylvesterRanks out;
  out.alpha.push_back(m + p);  // (E.9d) α_0
  int prev = 0;                // (E.9c) r_0 = 0
  for (int k = 1; k <= kmax; ++k) {
    const int r = rankTol(sylvesterMatrix(D, N, k), opt.rankTol);
    out.ranks.push_back(r);
    out.alpha.push_back(r - prev);
    if (r - prev == m) {
      out.stopIndex = k;
      out.nu = k - 1;  // [book-gap] ν = k* − 1
      out.mcmillanDegree = (out.nu == 0 ? 0 : out.ranks[static_cast<size_t>(out.nu - 1)]) - m * out.nu;
      return out;  // fact (ii): n = r_ν − mν
    }
    prev = r;
  }
  throwNumerical("Sylvester ranks never increase by m = " + std::to_string(m) + " within k = " +
                 std::to_string(kmax) + " (fact ii); rank decisions are unreliable");
}

GcrdResult gcrdSylvester(const PolyMatrix& D, const PolyMatrix& N, const CoprimeOptions& opt) {
  requireDN(D, N, "GCRD");
  const int m = D.cols(), p = N.rows();
  const Polynomial detD = nonsingularDet(D, opt.divisionTol, "GCRD");
  const int L = std::max({D.degree(), N.degree(), 0});
  const int kmax = std::max(0, detD.degree()) + 2;
  GcrdResult out;
  out.alpha.push_back(m + p);

  // Step 1: 𝓔_1 = echelon(S_1).
  Mat E = sylvesterMatrix(D, N, 1);
  std::vector<int> piv = rrefInPlace(E, opt.rankTol * std::max(1.0, E.cwiseAbs().maxCoeff()));
  E.conservativeResize(static_cast<Eigen::Index>(piv.size()), Eigen::NoChange);
  const int r1 = static_cast<int>(piv.size());
  if (r1 < m)
    throwNumerical("rank S_1 = " + std::to_string(r1) + " < m = " + std::to_string(m) +
                   ": only a trivial GCRD of infinite degree exists (E.10 step 1)");
  Mat F = E;                     // 𝓕
  std::vector<int> Fpiv = piv;   // pivot column of each row of 𝓕
  out.ranks.push_back(r1);
  out.alpha.push_back(r1);
  int k = 1;
  while (out.alpha.back() != m) {
    if (++k > kmax)
      throwNumerical("GCRD: alpha_k never reaches m = " + std::to_string(m) + " (E.10)");
    // Step 2: m zero columns appended to 𝓕; the rows of 𝓔_{k−1} below it, shifted m columns
    // to the right ([spec]: the row space is then that of S_k).
    const Eigen::Index w = F.cols() + m;
    Mat Fp = Mat::Zero(F.rows(), w);
    Fp.leftCols(F.cols()) = F;
    Mat New = Mat::Zero(E.rows(), w);
    New.rightCols(E.cols()) = E;
    const double thr = opt.rankTol * std::max(1.0, New.cwiseAbs().maxCoeff());
    // Step 3a: eliminate, with the earlier rows, the new entries under their leading 1s.
    // Each earlier row is zero left of its pivot, so ascending pivot order clears them all.
    std::vector<size_t> order(Fpiv.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return Fpiv[a] < Fpiv[b]; });
    for (Eigen::Index i = 0; i < New.rows(); ++i)
      for (size_t o : order) {
        const int c = Fpiv[o];
        const double f = New(i, c);
        if (f == 0.0) continue;
        New.row(i) -= f * Fp.row(static_cast<Eigen::Index>(o));
        New(i, c) = 0.0;
      }
    // Step 3b: the new block alone to reduced echelon form 𝓔_k.
    std::vector<int> np = rrefInPlace(New, thr);
    New.conservativeResize(static_cast<Eigen::Index>(np.size()), Eigen::NoChange);
    F.resize(Fp.rows() + New.rows(), w);
    F.topRows(Fp.rows()) = Fp;
    F.bottomRows(New.rows()) = New;
    Fpiv.insert(Fpiv.end(), np.begin(), np.end());
    E = New;
    const int ak = static_cast<int>(np.size());  // α_k = r_k − r_{k−1}
    out.ranks.push_back(static_cast<int>(F.rows()));
    out.alpha.push_back(ak);
    if (ak < m)
      throwNumerical("GCRD: alpha_" + std::to_string(k) + " = " + std::to_string(ak) +
                     " < m = " + std::to_string(m) + " (fact i violated; rank decisions unreliable)");
  }
  out.stopIndex = k;
  out.nu = k - 1;  // [book-gap] ν = k* − 1
  out.mcmillanDegree = (out.nu == 0 ? 0 : out.ranks[static_cast<size_t>(out.nu - 1)]) - m * out.nu;

  // Step 4 (E.10): the m rows of 𝓔_{k*} read as polynomial rows, block column c ↔ s^{nb−1−c}.
  const int nb = L + k;
  out.G = PolyMatrix(m, m);
  for (int i = 0; i < m; ++i)
    for (int c = 0; c < m; ++c) {
      std::vector<double> a(static_cast<size_t>(nb), 0.0);
      for (int b = 0; b < nb; ++b) a[static_cast<size_t>(nb - 1 - b)] = E(i, b * m + c);
      out.G(i, c) = Polynomial(std::move(a));
    }
  out.G = out.G.trimmed(opt.rankTol);
  // §11.1 item 11: the GCRD divides both arguments exactly.
  out.Dbar = rightDivide(D, out.G, opt.divisionTol).trimmed(opt.divisionTol);
  out.Nbar = N.rows() > 0 ? rightDivide(N, out.G, opt.divisionTol).trimmed(opt.divisionTol)
                          : PolyMatrix(0, m);
  // ∂det G = ∂det D − n (§11.1 item 11).
  const int degG = nonsingularDet(out.G, opt.divisionTol, "GCRD").degree();
  if (degG != detD.degree() - out.mcmillanDegree)
    throwNumerical("GCRD: deg det G = " + std::to_string(degG) + " but deg det D - n = " +
                   std::to_string(detD.degree() - out.mcmillanDegree) + " (rank decisions unreliable)");
  return out;
}

CoprimenessTest rightCoprimeness(const PolyMatrix& D, const PolyMatrix& N, const CoprimeOptions& opt) {
  requireDN(D, N, "right-coprimeness test");
  const int m = D.cols(), p = N.rows();
  CoprimenessTest out;
  out.detRoots = nonsingularDet(D, opt.divisionTol, "right-coprimeness test").roots();
  std::vector<Complex> common;
  for (Eigen::Index r = 0; r < out.detRoots.size(); ++r) {
    const Complex s0 = out.detRoots(r);
    CMat S(m + p, m);
    S.topRows(m) = D.eval(s0);
    if (p > 0) S.bottomRows(p) = N.eval(s0);
    const Eigen::JacobiSVD<CMat> svd(S);
    const Vec sv = svd.singularValues();
    const double ratio = sv(0) > 0.0 ? sv(m - 1) / sv(0) : 0.0;
    out.sigmaRatio.push_back(ratio);
    if (ratio <= opt.coprimeTol) common.push_back(s0);  // rank [D; N](s0) < m
  }
  out.coprime = common.empty();
  out.commonRoots = CVec(static_cast<Eigen::Index>(common.size()));
  for (size_t i = 0; i < common.size(); ++i) out.commonRoots(static_cast<Eigen::Index>(i)) = common[i];
  return out;
}

ColumnReduction columnReduce(const PolyMatrix& P, const PolyMatrix& R, const CoprimeOptions& opt) {
  const int m = P.rows();
  if (P.cols() != m || m == 0) throwBadInput("column reduction needs a square, non-empty P");
  if (R.cols() != m)
    throwBadInput("column reduction: R must have as many columns as P (" + std::to_string(m) + ")");
  ColumnReduction out{P, R, PolyMatrix::identity(m), 0};
  int budget = m + 1;
  for (int j = 0; j < m; ++j) budget += std::max(0, P.colDegree(j));
  for (;;) {
    const std::vector<int> d = out.P.colDegrees();
    for (int j = 0; j < m; ++j)
      if (d[static_cast<size_t>(j)] < 0)
        throwBadInput("column " + std::to_string(j + 1) + " of P is zero: P is singular");
    const Mat Gc = out.P.leadingColCoeff();  // (E.2)
    if (rankTol(Gc, opt.rankTol) == m) return out;
    if (out.steps >= budget)
      throwNumerical("column reduction does not terminate: Gamma_c[P] stays rank deficient");
    const Vec a = nullSpace(Gc, opt.rankTol).col(0);
    const double amax = a.cwiseAbs().maxCoeff();
    int js = -1;
    for (int j = 0; j < m; ++j) {
      if (std::abs(a(j)) <= opt.rankTol * amax) continue;
      if (js < 0 || d[static_cast<size_t>(j)] > d[static_cast<size_t>(js)] ||
          (d[static_cast<size_t>(j)] == d[static_cast<size_t>(js)] && std::abs(a(j)) > std::abs(a(js))))
        js = j;
    }
    double pScale = 0.0, rScale = 0.0;
    for (int i = 0; i < m; ++i) pScale = std::max(pScale, out.P(i, js).maxAbsCoeff());
    for (int i = 0; i < R.rows(); ++i) rScale = std::max(rScale, out.R(i, js).maxAbsCoeff());
    for (int j = 0; j < m; ++j) {
      if (j == js || std::abs(a(j)) <= opt.rankTol * amax) continue;
      const Polynomial q = Polynomial::monomial(d[static_cast<size_t>(js)] - d[static_cast<size_t>(j)], a(j) / a(js));
      out.P.addColumnMultiple(js, j, q);
      out.R.addColumnMultiple(js, j, q);
      out.U.addColumnMultiple(js, j, q);
    }
    // Γ_c a = 0: the coefficients of s^{d_{j*}} of column j* cancel; remove their rounding
    // residue (and any further cancellation below the division tolerance).
    auto clean = [&](PolyMatrix& X, double scale, int dropDegree) {
      for (int i = 0; i < X.rows(); ++i) {
        std::vector<double> c = X(i, js).coeffs();
        for (size_t t = 0; t < c.size(); ++t)
          if (static_cast<int>(t) == dropDegree || std::abs(c[t]) <= opt.divisionTol * scale) c[t] = 0.0;
        X(i, js) = Polynomial(std::move(c));
      }
    };
    clean(out.P, pScale, d[static_cast<size_t>(js)]);
    clean(out.R, rScale, -1);
    ++out.steps;
  }
}

RightFactorization minimalRightFactorization(const TransferMatrix& W, const CoprimeOptions& opt) {
  const int p = W.rows(), m = W.cols();
  if (p == 0 || m == 0) throwBadInput("transfer matrix must have at least one row and column");
  RightFactorization out;
  out.P0 = PolyMatrix(m, m);
  out.R0 = PolyMatrix(p, m);
  for (int j = 0; j < m; ++j) {
    // Step 1: P_0 = diag(lcd of column j) (monic least common denominator).
    Polynomial lcd = Polynomial::constant(1.0);
    for (int i = 0; i < p; ++i) {
      const Rational& e = W(i, j);
      if (e.den.isZero()) throwBadInput("entry " + idx(i, j) + " of W has a zero denominator");
      if (e.num.isZero()) continue;
      const Polynomial den = e.den.monic();
      const Polynomial g = Polynomial::gcd(lcd, den, opt.rankTol);
      lcd = (lcd * den).divmod(g).first;
    }
    out.P0(j, j) = lcd;
    for (int i = 0; i < p; ++i) {  // R_0 = W P_0: num · (lcd / den), an exact division
      const Rational& e = W(i, j);
      if (e.num.isZero()) continue;
      auto [q, r] = lcd.divmod(e.den.monic());
      if (r.maxAbsCoeff() > opt.divisionTol * std::max(1.0, lcd.maxAbsCoeff()))
        throwNumerical("least common denominator of column " + std::to_string(j + 1) +
                       " is not divisible by the denominator of entry " + idx(i, j));
      out.R0(i, j) = e.num * (1.0 / e.den.leading()) * q;
    }
  }
  // Steps 2–3: G = GCRD(P_0, R_0); P = P_0 G^{-1}, R = R_0 G^{-1} (exact, verified).
  out.gcrd = gcrdSylvester(out.P0, out.R0, opt);
  // Step 4: Wolovich column reduction.
  const ColumnReduction cr = columnReduce(out.gcrd.Dbar, out.gcrd.Nbar, opt);
  out.P = cr.P;
  out.R = cr.R;
  out.U = cr.U;
  int n = 0;
  for (int dj : out.P.colDegrees()) n += dj;  // column-proper: ∂det P = Σ ∂c_j (E.4)
  const int degDet = out.P.det().trimmed(opt.divisionTol).degree();
  if (degDet != n || n != out.gcrd.mcmillanDegree)
    throwNumerical("minimal factorisation inconsistent: deg det P = " + std::to_string(degDet) +
                   ", sum of column degrees = " + std::to_string(n) +
                   ", McMillan degree from the Sylvester ranks = " +
                   std::to_string(out.gcrd.mcmillanDegree));
  out.mcmillanDegree = n;
  return out;
}

StateSpace controllableRealization(const PolyMatrix& R, const PolyMatrix& P, const CoprimeOptions& opt) {
  const int m = P.rows(), p = R.rows();
  if (P.cols() != m || R.cols() != m)
    throwBadInput("realisation of R P^{-1} needs P square (m x m) and R with m columns");
  if (!P.isColumnProper(opt.rankTol)) throwBadInput("realisation of R P^{-1} needs P column-proper (E.2)");
  const std::vector<int> d = P.colDegrees();
  std::vector<int> off(static_cast<size_t>(m) + 1, 0);
  for (int j = 0; j < m; ++j) {
    if (R.colDegree(j) >= d[static_cast<size_t>(j)])
      throwBadInput("column " + std::to_string(j + 1) + " of R must have lower degree than column " +
                    std::to_string(j + 1) + " of P (strictly proper W)");
    off[static_cast<size_t>(j) + 1] = off[static_cast<size_t>(j)] + d[static_cast<size_t>(j)];
  }
  const int n = off.back();
  Mat A0 = Mat::Zero(n, n), B0 = Mat::Zero(n, m), Pl = Mat::Zero(m, n), C = Mat::Zero(p, n);
  for (int j = 0; j < m; ++j) {
    const int o = off[static_cast<size_t>(j)], dj = d[static_cast<size_t>(j)];
    for (int k = 0; k + 1 < dj; ++k) A0(o + k, o + k + 1) = 1.0;  // d/dt s^kξ_j = s^{k+1}ξ_j
    if (dj > 0) B0(o + dj - 1, j) = 1.0;
    for (int k = 0; k < dj; ++k) {
      for (int i = 0; i < m; ++i) Pl(i, o + k) = P(i, j).coeff(k);
      for (int i = 0; i < p; ++i) C(i, o + k) = R(i, j).coeff(k);
    }
  }
  // u = Pξ = Γ_c diag(s^{d_j})ξ + P_l x  ⇒  diag(s^{d_j})ξ = Γ_c^{-1}(u − P_l x).
  const Eigen::FullPivLU<Mat> lu(P.leadingColCoeff());
  const Mat GinvPl = lu.solve(Pl), Ginv = lu.solve(Mat::Identity(m, m));
  return makeStateSpace(A0 - B0 * GinvPl, B0 * Ginv, C);
}

Mat partialStateGain(const PolyMatrix& F, const std::vector<int>& d) {
  if (static_cast<int>(d.size()) != F.cols())
    throwBadInput("partial-state gain: F must have one column per column degree of P");
  int n = 0;
  for (int dj : d) n += dj;
  Mat Fl = Mat::Zero(F.rows(), n);
  for (int j = 0, o = 0; j < F.cols(); ++j) {
    const int dj = d[static_cast<size_t>(j)];
    if (F.colDegree(j) >= dj)
      throwBadInput("column " + std::to_string(j + 1) + " of F must have lower degree than that of P (E.14)");
    for (int k = 0; k < dj; ++k)
      for (int i = 0; i < F.rows(); ++i) Fl(i, o + k) = F(i, j).coeff(k);
    o += dj;
  }
  return Fl;
}

}  // namespace trajkit::control

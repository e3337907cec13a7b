#include "trajkit/control/transfer.hpp"

#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "trajkit/control/canonical.hpp"
#include "trajkit/core/error.hpp"

namespace trajkit::control {

CMat TransferMatrix::eval(Complex s) const {
  CMat W(rows_, cols_);
  for (int i = 0; i < rows_; ++i)
    for (int j = 0; j < cols_; ++j) W(i, j) = (*this)(i, j).eval(s);
  return W;
}

TransferMatrix ss2tf(const StateSpace& sys, bool cancel, double tol) {
  validate(sys);
  const int n = sys.states(), m = sys.outputs(), r = sys.inputs();
  const LeverrierResult lev = charPolyLeverrier(sys.A);
  TransferMatrix W(m, r);
  // Numerator coefficients: s^{n−1−k} C R_k B, k = 0..n−1 (F.20).
  std::vector<Mat> CRB;
  for (int k = 0; k < n; ++k) CRB.push_back(sys.C * lev.R[static_cast<size_t>(k)] * sys.B);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < r; ++j) {
      std::vector<double> c(static_cast<size_t>(n), 0.0);
      for (int k = 0; k < n; ++k) c[static_cast<size_t>(n - 1 - k)] = CRB[static_cast<size_t>(k)](i, j);
      Polynomial num(c);
      num += lev.charPoly * sys.D(i, j);
      Polynomial den = lev.charPoly;
      if (cancel && !num.isZero()) {
        const Polynomial g = Polynomial::gcd(num, den, tol);
        if (g.degree() > 0) {
          num = num.divmod(g).first;
          den = den.divmod(g).first;
        }
      }
      if (num.isZero()) den = Polynomial::constant(1.0);
      const double lead = den.leading();
      W(i, j) = {num * (1.0 / lead), den * (1.0 / lead)};
    }
  return W;
}

StateSpace tf2ssMinimal(const TransferMatrix& W, double tol) {
  const int m = W.rows(), r = W.cols();
  if (m == 0 || r == 0) throwBadInput("transfer matrix must have at least one row and column");
  Mat D = Mat::Zero(m, r);
  std::vector<Mat> Aj, Bj, Cj;  // controllable part per column (F.16)
  for (int j = 0; j < r; ++j) {
    // (F.14)–(F.15): observable form of each entry of column j.
    std::vector<Mat> As, bs, cs;
    int nj = 0;
    for (int i = 0; i < m; ++i) {
      const Rational& e = W(i, j);
      if (e.den.isZero()) throwBadInput("entry (" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ") has a zero denominator");
      if (e.num.degree() > e.den.degree())
        throwBadInput("entry (" + std::to_string(i + 1) + "," + std::to_string(j + 1) +
                      ") is improper (numerator degree > denominator degree)");
      Polynomial den = e.den.monic(), num = e.num * (1.0 / e.den.leading());
      const int n = den.degree();
      if (num.degree() == n) {  // [spec] split off D = W(∞)
        D(i, j) = num.leading();
        num = num - den * D(i, j);
      }
      Mat A = Mat::Zero(n, n), b(n, 1), c = Mat::Zero(1, n);
      for (int k = 0; k + 1 < n; ++k) A(k + 1, k) = 1.0;
      for (int k = 0; k < n; ++k) A(k, n - 1) = -den.coeff(k), b(k, 0) = num.coeff(k);
      if (n > 0) c(0, n - 1) = 1.0;
      As.push_back(A), bs.push_back(b), cs.push_back(c);
      nj += n;
    }
    Mat A = Mat::Zero(nj, nj), b(nj, 1), C = Mat::Zero(m, nj);
    for (int i = 0, off = 0; i < m; ++i) {
      const int n = static_cast<int>(As[static_cast<size_t>(i)].rows());
      A.block(off, off, n, n) = As[static_cast<size_t>(i)];
      b.middleRows(off, n) = bs[static_cast<size_t>(i)];
      C.block(i, off, 1, n) = cs[static_cast<size_t>(i)];
      off += n;
    }
    if (nj == 0 || b.norm() == 0.0) {
      Aj.push_back(Mat(0, 0)), Bj.push_back(Mat(0, 1)), Cj.push_back(Mat(m, 0));
      continue;
    }
    const LuenbergerForm f = luenbergerControllable(A, b, tol);  // (F.16)
    const int s = f.sigma;
    Aj.push_back(f.At.topLeftCorner(s, s));
    Bj.push_back(f.Bt.topRows(s));
    Cj.push_back((C * f.Tinv).leftCols(s));
  }
  // (F.17) block-diagonal assembly (controllable).
  int n = 0;
  for (const Mat& a : Aj) n += static_cast<int>(a.rows());
  if (n == 0) return makeStateSpace(Mat::Zero(0, 0), Mat::Zero(0, r), Mat::Zero(m, 0), D);
  Mat A = Mat::Zero(n, n), B = Mat::Zero(n, r), C(m, n);
  for (int j = 0, off = 0; j < r; ++j) {
    const int nj = static_cast<int>(Aj[static_cast<size_t>(j)].rows());
    A.block(off, off, nj, nj) = Aj[static_cast<size_t>(j)];
    B.block(off, j, nj, 1) = Bj[static_cast<size_t>(j)];
    C.middleCols(off, nj) = Cj[static_cast<size_t>(j)];
    off += nj;
  }
  // (F.18) observable part through the Luenberger observable form (rank C may be < m: drop
  // dependent output rows for the form, then recover C in the new coordinates directly).
  const GramSchmidtSelection rowsSel = gramSchmidtSelect(C.transpose(), tol);
  Mat Cind(rowsSel.kept.size(), n);
  for (size_t k = 0; k < rowsSel.kept.size(); ++k) Cind.row(static_cast<Eigen::Index>(k)) = C.row(rowsSel.kept[k]);
  if (Cind.rows() == 0) return makeStateSpace(Mat::Zero(0, 0), Mat::Zero(0, r), Mat::Zero(m, 0), D);
  const LuenbergerObservableForm o = luenbergerObservable(A, B, Cind, tol);
  const int s = o.sigma;
  const Mat Cfull = C * o.fromObservable();
  StateSpace out = makeStateSpace(o.At.topLeftCorner(s, s), o.Bt.topRows(s), Cfull.leftCols(s), D);
  return out;
}

std::vector<double> eulerianRow(int k) {
  if (k < 1) throwBadInput("Eulerian row index must be >= 1");
  std::vector<double> a{1.0};  // α_{1,1} (= α_{0,1} = 1, F.8e)
  for (int kk = 1; kk < k; ++kk) {
    // (F.8c corrected) α_{k+1,j} = (k+2−j) α_{k,j−1} + j α_{k,j}, j = 1..k+1 (α_{k,0} = α_{k,k+1} = 0).
    std::vector<double> b(static_cast<size_t>(kk) + 1, 0.0);
    for (int j = 1; j <= kk + 1; ++j) {
      const double prev = j >= 2 ? a[static_cast<size_t>(j - 2)] : 0.0;
      const double same = j <= kk ? a[static_cast<size_t>(j - 1)] : 0.0;
      b[static_cast<size_t>(j - 1)] = (kk + 2 - j) * prev + j * same;
    }
    a = std::move(b);
  }
  return a;
}

namespace {
using CPoly = std::vector<Complex>;  // ascending
CPoly cmul(const CPoly& a, const CPoly& b) {
  CPoly r(a.size() + b.size() - 1, Complex(0.0));
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return r;
}
CPoly cadd(const CPoly& a, const CPoly& b) {
  CPoly r(std::max(a.size(), b.size()), Complex(0.0));
  for (size_t i = 0; i < a.size(); ++i) r[i] += a[i];
  for (size_t i = 0; i < b.size(); ++i) r[i] += b[i];
  return r;
}
CPoly cpow(const CPoly& a, int k) {
  CPoly r{Complex(1.0)};
  for (int i = 0; i < k; ++i) r = cmul(r, a);
  return r;
}
Complex cevalDeriv(const CPoly& p, int order, Complex s) {
  // order-th derivative at s.
  Complex v(0.0);
  for (size_t k = p.size(); k-- > static_cast<size_t>(order);) {
    double f = 1.0;
    for (int j = 0; j < order; ++j) f *= static_cast<double>(k - static_cast<size_t>(j));
    v = v * s + p[k] * f;
  }
  return v;
}
}  // namespace

Rational zohSISO(const Polynomial& num, const Polynomial& den, double tau, double clusterTol) {
  if (!(tau > 0.0) || !std::isfinite(tau)) throwBadInput("tau must be positive");
  if (den.isZero() || den.degree() < 1) throwBadInput("denominator must have degree >= 1");
  if (num.degree() > den.degree()) throwBadInput("W(s) must be proper (F.1)");
  const Polynomial dm = den.monic();
  const Polynomial nm = num * (1.0 / den.leading());
  // (F.1): W/s = B/A with A = s·den (monic).
  const Polynomial Apoly = dm * Polynomial::monomial(1);
  const CVec roots = Apoly.roots();
  // Group roots into distinct s_i with multiplicities ν_i (cluster, then average).
  std::vector<Complex> si;
  std::vector<int> nu;
  std::vector<bool> used(static_cast<size_t>(roots.size()), false);
  for (Eigen::Index i = 0; i < roots.size(); ++i) {
    if (used[static_cast<size_t>(i)]) continue;
    Complex sum = roots(i);
    int cnt = 1;
    used[static_cast<size_t>(i)] = true;
    for (Eigen::Index j = i + 1; j < roots.size(); ++j)
      if (!used[static_cast<size_t>(j)] &&
          std::abs(roots(j) - roots(i)) <= clusterTol * std::max(1.0, std::abs(roots(i)))) {
        used[static_cast<size_t>(j)] = true;
        sum += roots(j);
        ++cnt;
      }
    Complex c = sum / static_cast<double>(cnt);
    if (std::abs(c.imag()) <= 1e-12 * std::max(1.0, std::abs(c))) c = Complex(c.real(), 0.0);
    if (std::abs(c) <= 1e-12) c = Complex(0.0);
    si.push_back(c);
    nu.push_back(cnt);
  }
  CPoly Bc(nm.coeffs().begin(), nm.coeffs().end());
  if (Bc.empty()) Bc.push_back(Complex(0.0));
  const size_t q = si.size();
  CPoly Qz{Complex(0.0)}, Rz{Complex(1.0)};
  std::vector<Complex> w(q);
  for (size_t i = 0; i < q; ++i) w[i] = std::exp(si[i] * tau);
  for (size_t i = 0; i < q; ++i) Rz = cmul(Rz, cpow({-w[i], Complex(1.0)}, nu[i]));
  for (size_t i = 0; i < q; ++i) {
    // (F.3) A_i(s) = Π_{j≠i} (s − s_j)^{ν_j}.
    CPoly Ai{Complex(1.0)};
    for (size_t j = 0; j < q; ++j)
      if (j != i) Ai = cmul(Ai, cpow({-si[j], Complex(1.0)}, nu[j]));
    const int v = nu[i];
    // (F.5)–(F.6) φ^{(k)}(s_i) by the Leibniz recursion.
    std::vector<Complex> phi(static_cast<size_t>(v));
    const Complex Ai0 = cevalDeriv(Ai, 0, si[i]);
    for (int k = 0; k < v; ++k) {
      Complex acc = cevalDeriv(Bc, k, si[i]);
      double binom = 1.0;
      for (int j = 0; j < k; ++j) {
        if (j > 0) binom = binom * (k - j + 1) / j;
        acc -= binom * phi[static_cast<size_t>(j)] * cevalDeriv(Ai, k - j, si[i]);
      }
      phi[static_cast<size_t>(k)] = acc / Ai0;
    }
    // b_{i,−ν_i+k} = φ^{(k)}/k!  ⇒  b_{i,−kk} with kk = ν_i − k.
    std::vector<Complex> bneg(static_cast<size_t>(v) + 1);  // bneg[kk] = b_{i,−kk}
    double fact = 1.0;
    for (int k = 0; k < v; ++k) {
      if (k > 0) fact *= k;
      bneg[static_cast<size_t>(v - k)] = phi[static_cast<size_t>(k)] / fact;
    }
    // (F.10 corrected) B_i(z) = Σ_k b_{i,−k}/(k−1)! P_{k−1}(z) (z − w_i)^{ν_i−k}.
    CPoly Bi{Complex(0.0)};
    double fk = 1.0;
    for (int k = 1; k <= v; ++k) {
      if (k > 1) fk *= (k - 1);
      const int kk = k - 1;
      CPoly P(static_cast<size_t>(kk) + 2, Complex(0.0));  // (F.9)
      if (kk == 0) {
        P[1] = 1.0;
      } else {
        const std::vector<double> al = eulerianRow(kk);
        for (int j = 1; j <= kk; ++j)
          P[static_cast<size_t>(j)] = std::pow(tau, kk) * al[static_cast<size_t>(j - 1)] *
                                       std::pow(w[i], kk + 1 - j);
      }
      CPoly term = cmul(P, cpow({-w[i], Complex(1.0)}, v - k));
      for (Complex& c : term) c *= bneg[static_cast<size_t>(k)] / fk;
      Bi = cadd(Bi, term);
    }
    // (F.11): Q = Σ B_i Π_{j≠i} (z − w_j)^{ν_j}.
    CPoly others{Complex(1.0)};
    for (size_t j = 0; j < q; ++j)
      if (j != i) others = cmul(others, cpow({-w[j], Complex(1.0)}, nu[j]));
    Qz = cadd(Qz, cmul(Bi, others));
  }
  // (F.12): W(z) = (z − 1) Q(z)/z / R(z); Q(0) = 0; cancel one (z − 1) with R.
  std::vector<double> qn, rd;
  for (size_t k = 1; k < Qz.size(); ++k) qn.push_back(Qz[k].real());  // Q/z
  for (const Complex& c : Rz) rd.push_back(c.real());
  Polynomial numZ = Polynomial(qn) * Polynomial({-1.0, 1.0});
  Polynomial denZ(rd);
  const auto [dq, drem] = denZ.divmod(Polynomial({-1.0, 1.0}));
  const auto [nq, nrem] = numZ.divmod(Polynomial({-1.0, 1.0}));
  if (drem.maxAbsCoeff() > 1e-9 * denZ.maxAbsCoeff() || nrem.maxAbsCoeff() > 1e-9 * std::max(1.0, numZ.maxAbsCoeff()))
    throwNumerical("zohSISO: the factor (z - 1) did not cancel (F.12)");
  Rational out{nq.trimmed(1e-14), dq};
  const double lead = out.den.leading();
  out.num = out.num * (1.0 / lead);
  out.den = out.den * (1.0 / lead);
  return out;
}

}  // namespace trajkit::control

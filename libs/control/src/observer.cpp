#include "trajkit/control/observer.hpp"

#include <string>

#include <Eigen/Dense>

#include "trajkit/control/state_space.hpp"
#include "trajkit/core/error.hpp"

namespace trajkit::control {

FullOrderObserver fullOrderObserver(const Mat& A, const Mat& C, const CVec& poles,
                                    PlacementMethod method, double tol) {
  requireSquare(A, "A");
  if (C.cols() != A.rows())
    throwBadInput("C must have as many columns as A has rows (" + std::to_string(A.rows()) + ")");
  PolePlacementResult pp;
  try {
    pp = placePoles(A.transpose(), C.transpose(), poles, method, tol);  // (D.49) duality
  } catch (const Error& e) {
    std::string msg = e.message();
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"uncontrollable", "unobservable"},
                                   {"controllability", "observability"},
                                   {"input column", "output row"},
                                   {"rank B", "rank C"}}) {
      for (size_t p = msg.find(from); p != std::string::npos; p = msg.find(from, p + to.size()))
        msg.replace(p, from.size(), to);
    }
    throw Error(e.kind(), "observer (dual pole placement): " + msg);
  }
  if (pp.fixedModes.size() > 0) {
    // Luenberger route with an unobservable pair: refuse, the error would not converge to 0.
    throwBadInput("system is unobservable; unobservable modes " + formatSpectrum(pp.fixedModes));
  }
  FullOrderObserver o;
  o.G = pp.K.transpose();
  o.F = A - o.G * C;
  o.achieved = eigenvalues(o.F);
  return o;
}

std::vector<int> reducedObserverChainLengths(const Mat& A, const Mat& C, double tol) {
  return observabilityIndices(A, C, tol).d;
}

ReducedObserver reducedObserver(const Mat& A, const Mat& B, const Mat& C,
                                const std::vector<Polynomial>& polys, double tol) {
  validatePair(A, B);
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(C.rows());
  ReducedObserver ob;
  ob.form = luenbergerObservable(A, B, C, tol);
  const auto& f = ob.form;
  if (f.sigma < n) {
    const Eigen::Index nu = n - f.sigma;
    throwBadInput("(A, C) is unobservable (rank of the observability matrix " +
                  std::to_string(f.sigma) + " < n = " + std::to_string(n) +
                  "); unobservable modes " +
                  formatSpectrum(eigenvalues(f.At.bottomRightCorner(nu, nu))));
  }
  ob.d = f.d;
  if (static_cast<int>(polys.size()) != m)
    throwBadInput("reduced observer needs one polynomial per output (m = " + std::to_string(m) +
                  "), got " + std::to_string(polys.size()));
  for (int i = 0; i < m; ++i) {
    const int want = f.d[static_cast<size_t>(i)] - 1;
    const Polynomial& P = polys[static_cast<size_t>(i)];
    if (P.degree() != want || std::abs(P.leading() - 1.0) > 1e-12)
      throwBadInput("observer polynomial " + std::to_string(i + 1) + " must be monic of degree d_" +
                    std::to_string(i + 1) + " - 1 = " + std::to_string(want) + " (D.60b), got degree " +
                    std::to_string(P.degree()));
  }
  const int nz = n - m;
  // (D.58): partition in the x_o coordinates.
  const Mat A11 = f.At.topLeftCorner(m, m), A12 = f.At.topRightCorner(m, nz);
  const Mat A21 = f.At.bottomLeftCorner(nz, m), A22 = f.At.bottomRightCorner(nz, nz);
  const Mat B1 = f.Bt.topRows(m), B2 = f.Bt.bottomRows(nz);
  const Mat C1 = f.Ct.leftCols(m);
  // (D.60c): column i of 𝐋 holds (g_{i,0}, ..., g_{i,d_i−2}) in the rows of chain i. The chain
  // coordinates are the T-rows ρ(i,k) of the dual form, shifted by m (η comes first).
  ob.L = Mat::Zero(nz, m);
  for (int i = 0; i < m; ++i)
    for (int k = 0; k + 1 < f.d[static_cast<size_t>(i)]; ++k)
      ob.L(luenbergerRowIndex(f.d, i, k) - m, i) = polys[static_cast<size_t>(i)].coeff(k);
  const Eigen::FullPivLU<Mat> luC1(C1);
  if (!luC1.isInvertible()) throwNumerical("C_1 of the observable form is singular (D.58b)");
  const Mat C1inv = luC1.inverse();
  // (D.59a–f).
  ob.F = A22 - ob.L * A12;
  ob.G = (ob.F * ob.L + A21 - ob.L * A11) * C1inv;
  ob.H = B2 - ob.L * B1;
  // (D.59g): x̂ = T_LUE^T [C_1^{-1} 0; 𝐋C_1^{-1} I] [y; z].
  Mat R = Mat::Zero(n, n);
  R.topLeftCorner(m, m) = C1inv;
  R.bottomLeftCorner(nz, m) = ob.L * C1inv;
  R.bottomRightCorner(nz, nz) = Mat::Identity(nz, nz);
  ob.That = f.fromObservable() * R;
  // [spec] 𝒯_z = [−𝐋 I] T_LUE^{-T}.
  Mat LI(nz, n);
  LI << -ob.L, Mat::Identity(nz, nz);
  ob.Tz = LI * f.toObservable();
  return ob;
}

ReducedObserver reducedObserverFromPoles(const Mat& A, const Mat& B, const Mat& C,
                                         const CVec& poles, double tol) {
  const std::vector<int> d = reducedObserverChainLengths(A, C, tol);
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(C.rows());
  if (poles.size() != n - m)
    throwBadInput("reduced observer needs n - m = " + std::to_string(n - m) + " poles, got " +
                  std::to_string(poles.size()));
  std::vector<Polynomial> polys;
  int k = 0;
  for (int i = 0; i < static_cast<int>(d.size()); ++i) {
    const int len = d[static_cast<size_t>(i)] - 1;
    polys.push_back(Polynomial::fromRoots(poles.segment(k, std::max(len, 0))));
    k += std::max(len, 0);
  }
  return reducedObserver(A, B, C, polys, tol);
}

}  // namespace trajkit::control

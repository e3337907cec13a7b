#include "trajkit/underactuated/relative_degree.hpp"

#include <random>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "trajkit/core/error.hpp"
#include "trajkit/underactuated/taylor.hpp"

namespace trajkit::underactuated {

namespace {
constexpr int kDegree = kMaxLieOrder + 1;
using D1 = Dual<double>;
using TD = Taylor<D1, kDegree>;
}  // namespace

LieChain lieDerivatives(const PlanarFreeFloating2Link& model, const Vec3d& q, const Vec3d& qd, int input,
                        EeOutput output, double w, int max_order) {
  if (input != 1 && input != 2) throwBadInput("input must be 1 or 2, got " + std::to_string(input));
  if (max_order < 0 || max_order > kMaxLieOrder)
    throwBadInput("Lie-derivative order must be in 0.." + std::to_string(kMaxLieOrder));
  const SpaceRobotCoefficients& k = model.coefficients();
  // g_j = [0; M⁻¹ H e_j] (4.9): the dual seed of the velocities.
  const Vec3d g = model.massMatrix(q).llt().solve(Vec3d(model.inputMatrix().col(input - 1)));
  Arr3<TD> x, v;
  for (int i = 0; i < 3; ++i) {
    x[i] = TD(D1(q[i], 0.0));
    v[i] = TD(D1(qd[i], g[i]));
  }
  // f = f0 + g_other w: the other input is a constant inside the drift (spec/60 §6.1).
  Arr2<TD> u{TD(0.0), TD(0.0)};
  u[2 - input] = TD(w);
  // Taylor coefficients of the flow: x_{k+1} = v_k/(k+1), v_{k+1} = a_k/(k+1); the series
  // truncated after degree k gives a_k exactly.
  for (int n = 0; n < kDegree; ++n) {
    const Arr3<TD> a = forwardDynamicsT(k, x, v, u);
    for (int i = 0; i < 3; ++i) {
      x[i].c[n + 1] = v[i].c[n] / double(n + 1);
      v[i].c[n + 1] = a[i].c[n] / double(n + 1);
    }
  }
  const TD h = endEffectorT(k, x)[static_cast<int>(output)];
  LieChain chain;
  double factorial = 1;
  for (int n = 0; n <= max_order; ++n) {
    if (n > 0) factorial *= n;
    chain.Lf.push_back(factorial * h.c[n].v);   // L_f^n h = n! [t^n] h(Φ_t(x))
    chain.LgLf.push_back(factorial * h.c[n].d); // its derivative along g_j
  }
  return chain;
}

PairRelativeDegree pairwiseRelativeDegree(const PlanarFreeFloating2Link& model, const Vec3d& q, const Vec3d& qd,
                                          int input, EeOutput output, double w, double tol, int max_order) {
  PairRelativeDegree r;
  r.LgLf = lieDerivatives(model, q, qd, input, output, w, max_order).LgLf;
  for (int n = 0; n <= max_order; ++n)
    if (std::abs(r.LgLf[n]) > tol) {
      r.pointwise_order = n + 1;
      break;
    }
  // Strict notion: find the first order that does not vanish identically near x (sampled in a
  // small ball of states); r is defined only if that order is nonzero at x itself.
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> d(-1e-3, 1e-3);
  for (int n = 0; n <= max_order; ++n) {
    bool identically_zero = std::abs(r.LgLf[n]) <= tol;
    for (int s = 0; s < 8 && identically_zero; ++s) {
      const Vec3d dq(d(rng), d(rng), d(rng)), dv(d(rng), d(rng), d(rng));
      identically_zero = std::abs(lieDerivatives(model, q + dq, qd + dv, input, output, w, n).LgLf[n]) <= tol;
    }
    if (identically_zero) continue;
    r.well_defined = std::abs(r.LgLf[n]) > tol ? n + 1 : -1;
    break;
  }
  return r;
}

VectorRelativeDegree vectorRelativeDegree(const PlanarFreeFloating2Link& model, const Vec3d& q, double tol) {
  VectorRelativeDegree r;
  r.det_D = model.decouplingMatrix(q).determinant();
  r.defined = std::abs(r.det_D) > tol;
  if (r.defined) r.r[0] = r.r[1] = 2;
  return r;
}

SecondOrderForm secondOrderForm(const PlanarFreeFloating2Link& model, const Vec3d& q, int input, EeOutput output) {
  // L_g L_f² h is linear homogeneous in q̇ (§6.2): its values at the unit velocities are its
  // coefficients c_i; then substitute q̇0 = (L0 − M01 q̇1 − M02 q̇2)/M00.
  double c[3];
  for (int i = 0; i < 3; ++i) c[i] = lieDerivatives(model, q, Vec3d::Unit(i), input, output, 0.0, 2).LgLf[2];
  const Mat3d M = model.massMatrix(q);
  return {c[0] / M(0, 0), c[1] - c[0] * M(0, 1) / M(0, 0), c[2] - c[0] * M(0, 2) / M(0, 0)};
}

const char* toString(SingularFunction f) {
  switch (f) {
    case SingularFunction::U1X: return "u1,x";
    case SingularFunction::U1Y: return "u1,y";
    case SingularFunction::U2X: return "u2,x";
    case SingularFunction::U2Y: return "u2,y";
    case SingularFunction::DetD: return "det";
  }
  return "";
}

bool singularFunctionFromString(const std::string& s, SingularFunction& f) {
  for (SingularFunction c : {SingularFunction::U1X, SingularFunction::U1Y, SingularFunction::U2X, SingularFunction::U2Y,
                             SingularFunction::DetD})
    if (s == toString(c)) {
      f = c;
      return true;
    }
  return false;
}

double singularFunctionValue(const PlanarFreeFloating2Link& model, const Vec3d& q, SingularFunction f) {
  const Mat2 D = model.decouplingMatrix(q);  // φ_{u_j,c} = D_cj (§6.2, k = 1)
  switch (f) {
    case SingularFunction::U1X: return D(0, 0);
    case SingularFunction::U1Y: return D(1, 0);
    case SingularFunction::U2X: return D(0, 1);
    case SingularFunction::U2Y: return D(1, 1);
    case SingularFunction::DetD: return D.determinant();
  }
  return 0;
}

std::vector<double> zeroCurveRoots(const PlanarFreeFloating2Link& model, double q0, double q1, SingularFunction f,
                                   double q2_min, double q2_max, int samples) {
  if (!(q2_max > q2_min) || samples < 2) throwBadInput("zero curves need q2_max > q2_min and at least 2 samples");
  auto value = [&](double q2) { return singularFunctionValue(model, Vec3d(q0, q1, q2), f); };
  std::vector<double> roots;
  const double h = (q2_max - q2_min) / samples;
  double a = q2_min, fa = value(a);
  for (int i = 1; i <= samples; ++i) {
    const double b = q2_min + i * h;
    const double fb = value(b);
    if (fa == 0) {
      roots.push_back(a);
    } else if (fa * fb < 0) {
      // Bracketed refinement: secant steps alternating with bisection (so the bracket at least
      // halves every second step).
      double lo = a, hi = b, flo = fa, fhi = fb;
      for (int it = 0; it < 200 && hi - lo > 1e-14; ++it) {
        double m = lo - flo * (hi - lo) / (fhi - flo);
        if (it % 2 == 1 || !(m > lo && m < hi)) m = 0.5 * (lo + hi);
        const double fm = value(m);
        if (fm == 0) {
          lo = hi = m;
          break;
        }
        if ((fm < 0) == (flo < 0)) {
          lo = m;
          flo = fm;
        } else {
          hi = m;
          fhi = fm;
        }
      }
      roots.push_back(0.5 * (lo + hi));
    }
    a = b;
    fa = fb;
  }
  return roots;
}

}  // namespace trajkit::underactuated

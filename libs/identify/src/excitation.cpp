// Excitation design (spec/90 §4): criterion with exact gradient, feasibility scaling, and a
// log-barrier L-BFGS local solver from several seeded starts.
#include "trajkit/identify/excitation.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/jet.hpp"
#include "trajkit/identify/random.hpp"

namespace trajkit::identify {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The model of the criterion: the same columns with tanh Coulomb of width vs (§4.1 defaults).
Model criterionModel(const Model& m, double vs) {
  ModelOptions o = m.options;
  if (o.coulomb != CoulombShape::none) o.coulomb = CoulombShape::tanh;
  o.vs = VecX::Constant(1, vs);
  return makeModel(m.robot, o);
}

/// z = (q, q̇, q̈) as Jets seeded on their own slots 0..3n−1.
template <int N>
void seedState(const VecX& z, int n, VecXT<JetN<N>>& q, VecXT<JetN<N>>& qd, VecXT<JetN<N>>& qdd) {
  using J = JetN<N>;
  q.resize(n);
  qd.resize(n);
  qdd.resize(n);
  for (int i = 0; i < n; ++i) {
    q[i] = J(z[i], i);
    qd[i] = J(z[n + i], n + i);
    qdd[i] = J(z[2 * n + i], 2 * n + i);
  }
}

/// ∂(uᵀ Y_b(z) v)/∂z for z = (q, q̇, q̈) (3n) with Jet<N>, N ≥ 3n.
template <int N>
void bilinearGradient(const Model& cm, const BaseParameterMap& base, const VecX& z, const std::vector<VecX>& us,
                      const std::vector<VecX>& vs, std::vector<VecX>& out) {
  using J = JetN<N>;
  const int n = cm.n;
  VecXT<J> q, qd, qdd;
  seedState<N>(z, n, q, qd, qdd);
  const MatXT<J> Y = fullRegressor<J>(cm, q, qd, qdd);
  out.assign(us.size(), VecX());
  for (std::size_t m = 0; m < us.size(); ++m) {
    J acc(0.0);
    for (int b = 0; b < base.size(); ++b) {
      if (vs[m][b] == 0) continue;
      for (int j = 0; j < n; ++j) acc += J(us[m][j] * vs[m][b]) * Y(j, base.independent[b]);
    }
    out[m] = acc.v.head(3 * n);
  }
}

void bilinearGradientAny(const Model& cm, const BaseParameterMap& base, const VecX& z, const std::vector<VecX>& us,
                         const std::vector<VecX>& vs, std::vector<VecX>& out) {
  const int n = cm.n;
  if (n <= 2) bilinearGradient<6>(cm, base, z, us, vs, out);
  else if (n <= 4) bilinearGradient<12>(cm, base, z, us, vs, out);
  else if (n <= 6) bilinearGradient<18>(cm, base, z, us, vs, out);
  else if (n <= 7) bilinearGradient<21>(cm, base, z, us, vs, out);
  else throwBadInput("excitation design supports robots with up to 7 joints");
}

/// τ(z) and ∂τ/∂z (n × 3n) with the nominal parameters.
template <int N>
void torqueJacobian(const Model& cm, const VecX& p, const VecX& z, VecX& tau, MatX& dtau) {
  using J = JetN<N>;
  const int n = cm.n;
  VecXT<J> q, qd, qdd;
  seedState<N>(z, n, q, qd, qdd);
  const VecXT<J> t = fullRegressor<J>(cm, q, qd, qdd) * p.cast<J>();
  tau.resize(n);
  dtau.resize(n, 3 * n);
  for (int i = 0; i < n; ++i) {
    tau[i] = t[i].a;
    dtau.row(i) = t[i].v.head(3 * n).transpose();
  }
}

void torqueJacobianAny(const Model& cm, const VecX& p, const VecX& z, VecX& tau, MatX& dtau) {
  const int n = cm.n;
  if (n <= 2) torqueJacobian<6>(cm, p, z, tau, dtau);
  else if (n <= 4) torqueJacobian<12>(cm, p, z, tau, dtau);
  else if (n <= 6) torqueJacobian<18>(cm, p, z, tau, dtau);
  else if (n <= 7) torqueJacobian<21>(cm, p, z, tau, dtau);
  else throwBadInput("excitation design supports robots with up to 7 joints");
}

FourierExcitation shapeOf(const Model& m, const ExcitationOptions& o) {
  FourierExcitation f;
  f.period = o.period;
  f.harmonics = o.harmonics;
  f.q0 = VecX::Zero(m.n);
  f.a = f.b = MatX::Zero(m.n, o.harmonics);
  return f;
}

/// Linear constraint data on the grid: z_k = B_k x within [lo, hi] (3n per point).
struct Grid {
  std::vector<MatX> B;
  VecX lo, hi;  ///< 3n bounds (±∞ where absent)
};

Grid constraintGrid(const Model& m, const ExcitationOptions& o) {
  const int n = m.n;
  Grid g;
  const FourierExcitation f = shapeOf(m, o);
  for (int k = 0; k < o.constraintSamples; ++k) g.B.push_back(f.basis(k * o.period / o.constraintSamples));
  g.lo = VecX::Constant(3 * n, -kInf);
  g.hi = VecX::Constant(3 * n, kInf);
  const ExcitationLimits& L = o.limits;
  for (int i = 0; i < n; ++i) {
    const double lo = L.qMin.size() ? L.qMin[i] : -kInf, hi = L.qMax.size() ? L.qMax[i] : kInf;
    const double margin = std::isfinite(lo) && std::isfinite(hi) ? L.qMargin * (hi - lo) : 0.0;
    g.lo[i] = lo + margin;
    g.hi[i] = hi - margin;
    if (L.qdMax.size()) g.lo[n + i] = -L.qdMax[i], g.hi[n + i] = L.qdMax[i];
    if (L.qddMax.size()) g.lo[2 * n + i] = -L.qddMax[i], g.hi[2 * n + i] = L.qddMax[i];
  }
  return g;
}

/// Equalities of `start: rest` as A x = c.
void restEqualities(const Model& m, const ExcitationOptions& o, MatX& A, VecX& c) {
  const int n = m.n;
  const FourierExcitation f = shapeOf(m, o);
  const MatX B0 = f.basis(0);
  const int rows = o.qStart ? 3 * n : 2 * n;
  A.resize(rows, B0.cols());
  c = VecX::Zero(rows);
  A.topRows(2 * n) = B0.bottomRows(2 * n);  // q̇(0) = 0, q̈(0) = 0
  if (o.qStart) {
    A.bottomRows(n) = B0.topRows(n);
    c.tail(n) = *o.qStart;
  }
}

class Problem {
 public:
  Problem(const Model& model, const BaseParameterMap& base, const ExcitationOptions& o)
      : model_(model), base_(base), o_(o), grid_(constraintGrid(model, o)), cm_(criterionModel(model, o.vs)) {
    if (o.limits.tauMax) pNominal_ = standardFromRobot(cm_);
  }
  const Grid& grid() const { return grid_; }

  /// Barrier terms: −Σ log(slack), gradient; returns +∞ when a slack is not positive.
  double barrier(const VecX& x, VecX* grad) const {
    double phi = 0;
    if (grad) grad->setZero(x.size());
    const int n = model_.n;
    VecX tau;
    MatX dtau;
    for (const MatX& B : grid_.B) {
      const VecX z = B * x;
      VecX gz = VecX::Zero(3 * n);
      for (int r = 0; r < 3 * n; ++r) {
        if (std::isfinite(grid_.hi[r])) {
          const double s = grid_.hi[r] - z[r];
          if (!(s > 0)) return kInf;
          phi -= std::log(s);
          gz[r] += 1.0 / s;
        }
        if (std::isfinite(grid_.lo[r])) {
          const double s = z[r] - grid_.lo[r];
          if (!(s > 0)) return kInf;
          phi -= std::log(s);
          gz[r] -= 1.0 / s;
        }
      }
      if (o_.limits.tauMax) {
        torqueJacobianAny(cm_, pNominal_, z, tau, dtau);
        for (int j = 0; j < n; ++j) {
          const double su = (*o_.limits.tauMax)[j] - tau[j], sl = tau[j] + (*o_.limits.tauMax)[j];
          if (!(su > 0) || !(sl > 0)) return kInf;
          phi -= std::log(su) + std::log(sl);
          gz += dtau.row(j).transpose() * (1.0 / su - 1.0 / sl);
        }
      }
      if (grad) *grad += B.transpose() * gz;
    }
    return phi;
  }

  double maxTorqueViolation(const VecX& x, VecX* maxAbs) const {
    double worst = -kInf;
    VecX tau;
    MatX dtau;
    VecX m = VecX::Zero(model_.n);
    for (const MatX& B : grid_.B) {
      torqueJacobianAny(cm_, standardFromRobot(cm_), B * x, tau, dtau);
      m = m.cwiseMax(tau.cwiseAbs());
      if (o_.limits.tauMax) worst = std::max(worst, (tau.cwiseAbs() - *o_.limits.tauMax).maxCoeff());
    }
    if (maxAbs) *maxAbs = m;
    return worst;
  }

 private:
  const Model& model_;
  const BaseParameterMap& base_;
  const ExcitationOptions& o_;
  Grid grid_;
  Model cm_;
  VecX pNominal_;
};

double maxLinearViolation(const Grid& g, const VecX& x, VecX* maxQ = nullptr, VecX* maxQd = nullptr,
                          VecX* maxQdd = nullptr) {
  double worst = -kInf;
  const int n = static_cast<int>(g.lo.size()) / 3;
  VecX mq = VecX::Zero(n), mqd = VecX::Zero(n), mqdd = VecX::Zero(n);
  for (const MatX& B : g.B) {
    const VecX z = B * x;
    for (int r = 0; r < 3 * n; ++r) {
      if (std::isfinite(g.hi[r])) worst = std::max(worst, z[r] - g.hi[r]);
      if (std::isfinite(g.lo[r])) worst = std::max(worst, g.lo[r] - z[r]);
    }
    mq = mq.cwiseMax(z.head(n).cwiseAbs());
    mqd = mqd.cwiseMax(z.segment(n, n).cwiseAbs());
    mqdd = mqdd.cwiseMax(z.tail(n).cwiseAbs());
  }
  if (maxQ) *maxQ = mq;
  if (maxQd) *maxQd = mqd;
  if (maxQdd) *maxQdd = mqdd;
  return worst;
}

}  // namespace

const char* criterionName(ExcitationCriterion c) {
  switch (c) {
    case ExcitationCriterion::Cond: return "cond";
    case ExcitationCriterion::CondSigma: return "cond_sigma";
    case ExcitationCriterion::Birdy: return "birdy";
    case ExcitationCriterion::LogDet: return "logdet";
  }
  return "cond";
}

ExcitationLimits limitsFromRobot(const Robot& robot) {
  ExcitationLimits L;
  const int n = robot.dof();
  L.qMin.resize(n);
  L.qMax.resize(n);
  L.qdMax.resize(n);
  L.qddMax.resize(n);
  for (int i = 0; i < n; ++i) {
    const JointLimits& j = robot.joints[i].limits;
    L.qMin[i] = j.q_min;
    L.qMax[i] = j.q_max;
    L.qdMax[i] = j.qd_max;
    L.qddMax[i] = j.qdd_max;
  }
  return L;
}

double excitationCriterion(const Model& model, const BaseParameterMap& base, const VecX& x,
                           const ExcitationOptions& o, VecX* gradient, double* condOut, double* sigmaMinOut) {
  const int n = model.n, Pb = base.size(), Kc = o.criterionSamples;
  if (n * Kc < Pb) throwBadInput("criterion_samples: n K_c must be at least P_b");
  const Model cm = criterionModel(model, o.vs);
  const FourierExcitation f = FourierExcitation::unpack(x, n, o.harmonics, o.period);
  VecX scale = VecX::Ones(Pb);
  if (o.nominalScaling) {  // §4.3 scaling: nominal
    const VecX bh = base.toBase(standardFromRobot(cm));
    const double eps = 1e-3 * bh.cwiseAbs().maxCoeff();
    for (int i = 0; i < Pb; ++i) scale[i] = std::max(std::abs(bh[i]), eps);
  }
  MatX Wb(n * Kc, Pb);
  std::vector<VecX> zs(Kc);
  VecX q, qd, qdd;
  for (int k = 0; k < Kc; ++k) {
    f.eval(k * o.period / Kc, q, qd, qdd);
    zs[k].resize(3 * n);
    zs[k] << q, qd, qdd;
    const MatX Y = fullRegressor<double>(cm, q, qd, qdd);
    for (int b = 0; b < Pb; ++b) Wb.block(n * k, b, n, 1) = Y.col(base.independent[b]) * scale[b];
  }
  Eigen::BDCSVD<MatX> svd(Wb, gradient ? (Eigen::ComputeThinU | Eigen::ComputeThinV) : 0);
  const VecX s = svd.singularValues();
  const double s1 = s[0], sP = s[Pb - 1], kappa = s1 / sP;
  if (condOut) *condOut = kappa;
  if (sigmaMinOut) *sigmaMinOut = sP;
  double J = 0;
  switch (o.criterion) {
    case ExcitationCriterion::Cond: J = kappa; break;
    case ExcitationCriterion::CondSigma: J = kappa + o.k2 / sP; break;
    case ExcitationCriterion::Birdy: J = kappa * kappa + o.k2 / sP; break;
    case ExcitationCriterion::LogDet: J = -2 * s.array().log().sum(); break;
  }
  if (!gradient) return J;
  // dJ/dσ_m for the singular values involved (§4.3 "Gradient").
  std::vector<int> which;
  std::vector<double> weight;
  const double dk1 = 1 / sP, dkP = -kappa / sP;  // ∂κ/∂σ1, ∂κ/∂σP
  switch (o.criterion) {
    case ExcitationCriterion::Cond: which = {0, Pb - 1}, weight = {dk1, dkP}; break;
    case ExcitationCriterion::CondSigma: which = {0, Pb - 1}, weight = {dk1, dkP - o.k2 / (sP * sP)}; break;
    case ExcitationCriterion::Birdy:
      which = {0, Pb - 1}, weight = {2 * kappa * dk1, 2 * kappa * dkP - o.k2 / (sP * sP)};
      break;
    case ExcitationCriterion::LogDet:
      for (int m = 0; m < Pb; ++m) which.push_back(m), weight.push_back(-2 / s[m]);
      break;
  }
  const MatX& U = svd.matrixU();
  const MatX& V = svd.matrixV();
  std::vector<VecX> vs;
  for (int m : which) vs.push_back(V.col(m).cwiseProduct(scale));
  gradient->setZero(x.size());
  std::vector<VecX> us(which.size()), gz;
  for (int k = 0; k < Kc; ++k) {
    for (std::size_t m = 0; m < which.size(); ++m) us[m] = U.block(n * k, which[m], n, 1);
    bilinearGradientAny(cm, base, zs[k], us, vs, gz);
    VecX g = VecX::Zero(3 * n);
    for (std::size_t m = 0; m < which.size(); ++m) g += weight[m] * gz[m];
    *gradient += f.basis(k * o.period / Kc).transpose() * g;
  }
  return J;
}

double feasibilityScale(const Model& model, const VecX& x, const ExcitationOptions& o) {
  const Grid g = constraintGrid(model, o);
  const int n = model.n;
  const VecX q0 = x.head(n);
  for (int i = 0; i < n; ++i)
    if (!(q0[i] > g.lo[i]) || !(q0[i] < g.hi[i]))
      throwBadInput("excitation: q0 of joint " + std::to_string(i + 1) + " (" + std::to_string(q0[i]) +
                    ") is outside its position box [" + std::to_string(g.lo[i]) + ", " + std::to_string(g.hi[i]) +
                    "] (limits with the margin)");
  VecX dx = x;
  dx.head(n).setZero();
  double s = 1;
  for (const MatX& B : g.B) {
    const VecX dz = B * dx;
    for (int r = 0; r < 3 * n; ++r) {
      const double base = r < n ? q0[r] : 0.0;
      if (dz[r] > 0 && std::isfinite(g.hi[r])) s = std::min(s, (g.hi[r] - base) / dz[r]);
      if (dz[r] < 0 && std::isfinite(g.lo[r])) s = std::min(s, (g.lo[r] - base) / dz[r]);
    }
  }
  return s;
}

ExcitationResult optimizeExcitation(const Model& model, const BaseParameterMap& base, const ExcitationOptions& o) {
  const int n = model.n, Nh = o.harmonics, nx = n * (2 * Nh + 1);
  if (Nh < 1) throwBadInput("harmonics must be at least 1");
  if (o.criterionSamples * n < 4 * base.size())
    throwBadInput("criterion_samples must be at least 4 P_b / n = " + std::to_string((4 * base.size() + n - 1) / n));
  const Problem prob(model, base, o);
  // Null-space parameterisation x = xp + Z y of the rest equalities.
  MatX Z = MatX::Identity(nx, nx);
  VecX xp = VecX::Zero(nx);
  if (o.startAtRest) {
    MatX A;
    VecX c;
    restEqualities(model, o, A, c);
    Eigen::CompleteOrthogonalDecomposition<MatX> cod(A);
    xp = cod.solve(c);
    Eigen::FullPivLU<MatX> lu(A);
    Z = lu.kernel();
    // orthonormalise
    Z = Eigen::HouseholderQR<MatX>(Z).householderQ() * MatX::Identity(nx, Z.cols());
  }
  VecX qMid(n);
  for (int i = 0; i < n; ++i) {
    const double lo = o.limits.qMin.size() ? o.limits.qMin[i] : -kInf, hi = o.limits.qMax.size() ? o.limits.qMax[i] : kInf;
    qMid[i] = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : 0.0;
  }
  ExcitationResult result;
  result.value = kInf;
  for (int r = 0; r < std::max(1, o.starts); ++r) {
    VecX x0(nx);
    if (r == 0 && o.x0) {
      x0 = o.x0->pack();
    } else {
      SplitMix64 rng(o.seed + r);
      x0.head(n) = qMid;
      for (int i = n; i < nx; ++i) x0[i] = rng.uniform(-0.1, 0.1);  // 0.2 u − 0.1
    }
    // Feasibility: scale a, b (§4.2), strictly inside for the barrier.
    if (o.startAtRest) x0 = xp + Z * (Z.transpose() * (x0 - xp));
    double s = feasibilityScale(model, x0, o);
    VecX x = x0;
    x.tail(nx - n) *= 0.98 * s;
    if (o.startAtRest) {  // q0 moves with the scaling only through q(0); project again
      x = xp + Z * (Z.transpose() * (x - xp));
    }
    for (int shrink = 0; shrink < 60 && !std::isfinite(prob.barrier(x, nullptr)); ++shrink) {
      x.tail(nx - n) *= 0.5;
      if (o.startAtRest) x = xp + Z * (Z.transpose() * (x - xp));
    }
    if (!std::isfinite(prob.barrier(x, nullptr)))
      throwNumerical("excitation: no strictly feasible start (check the limits, tau_max and start.q)");
    ExcitationStart st;
    double c0 = 0;
    st.initialValue = excitationCriterion(model, base, x, o, nullptr, &c0);
    if (r == 0) result.initialCond = c0;
    // Log-barrier outer loop with L-BFGS inner iterations on y.
    VecX y = Z.transpose() * (x - xp);
    const int outer = 5;
    const int inner = std::max(1, o.maxIterations / outer);
    double mu = 1e-3 * std::abs(st.initialValue);
    bool converged = false;
    int iters = 0;
    for (int it = 0; it < outer; ++it, mu *= 0.1) {
      auto phi = [&](const VecX& yy, VecX* g) {
        const VecX xx = xp + Z * yy;
        VecX gb, gj;
        const double b = prob.barrier(xx, g ? &gb : nullptr);
        if (!std::isfinite(b)) return kInf;
        const double J = excitationCriterion(model, base, xx, o, g ? &gj : nullptr);
        if (g) *g = Z.transpose() * (gj + mu * gb);
        return J + mu * b;
      };
      VecX g;
      double f = phi(y, &g);
      std::deque<std::pair<VecX, VecX>> mem;
      converged = false;
      for (int k = 0; k < inner; ++k, ++iters) {
        if (g.norm() <= o.tol * (1 + std::abs(f))) {
          converged = true;
          break;
        }
        // two-loop recursion
        VecX d = -g;
        std::vector<double> alpha(mem.size());
        for (int i = static_cast<int>(mem.size()) - 1; i >= 0; --i) {
          alpha[i] = mem[i].first.dot(d) / mem[i].second.dot(mem[i].first);
          d -= alpha[i] * mem[i].second;
        }
        if (!mem.empty()) d *= mem.back().first.dot(mem.back().second) / mem.back().second.squaredNorm();
        else d *= 0.01 / std::max(g.norm(), 1e-300);
        for (std::size_t i = 0; i < mem.size(); ++i) {
          const double beta = mem[i].second.dot(d) / mem[i].second.dot(mem[i].first);
          d += (alpha[i] - beta) * mem[i].first;
        }
        if (g.dot(d) >= 0) {
          d = -g * (0.01 / std::max(g.norm(), 1e-300));
          mem.clear();
        }
        double step = 1;
        VecX yn, gn;
        double fn = kInf;
        for (int ls = 0; ls < 40; ++ls, step *= 0.5) {
          yn = y + step * d;
          fn = phi(yn, &gn);
          if (std::isfinite(fn) && fn <= f + 1e-4 * step * g.dot(d)) break;
          fn = kInf;
        }
        if (!std::isfinite(fn)) {
          converged = true;  // no descent possible along d: a stationary point to line-search precision
          break;
        }
        const VecX sv = yn - y, yv = gn - g;
        if (sv.dot(yv) > 1e-12 * sv.norm() * yv.norm()) {
          mem.emplace_back(sv, yv);
          if (mem.size() > 10) mem.pop_front();
        }
        const bool small = std::abs(f - fn) <= 1e-12 * (1 + std::abs(f));
        y = yn;
        f = fn;
        g = gn;
        if (small) {
          converged = true;
          break;
        }
      }
    }
    x = xp + Z * y;
    st.iterations = iters;
    st.value = excitationCriterion(model, base, x, o);
    st.status = converged ? "converged" : "max_iter_feasible";
    result.starts.push_back(st);
    if (st.value < result.value) {
      result.value = st.value;
      result.bestStart = r;
      result.best = FourierExcitation::unpack(x, n, Nh, o.period);
    }
  }
  const VecX xb = result.best.pack();
  excitationCriterion(model, base, xb, o, nullptr, &result.cond, &result.sigmaMin);
  // κ of the column-normalised base regressor (reported with every criterion).
  {
    const Model cm = criterionModel(model, o.vs);
    MatX Wb(n * o.criterionSamples, base.size());
    VecX q, qd, qdd;
    for (int k = 0; k < o.criterionSamples; ++k) {
      result.best.eval(k * o.period / o.criterionSamples, q, qd, qdd);
      Wb.middleRows(n * k, n) = base.reduce(fullRegressor<double>(cm, q, qd, qdd));
    }
    VecX c(base.size());
    for (int i = 0; i < base.size(); ++i) c[i] = Wb.col(i).norm() > 0 ? 1 / Wb.col(i).norm() : 1;
    const VecX sv = Eigen::BDCSVD<MatX>(Wb * c.asDiagonal()).singularValues();
    result.condNormalised = sv[0] / sv[sv.size() - 1];
  }
  result.maxViolation = maxLinearViolation(prob.grid(), xb, &result.maxAbsQ, &result.maxAbsQd, &result.maxAbsQdd);
  if (o.limits.tauMax) {
    VecX m;
    result.maxViolation = std::max(result.maxViolation, prob.maxTorqueViolation(xb, &m));
    result.maxAbsTau = m;
  }
  return result;
}

}  // namespace trajkit::identify

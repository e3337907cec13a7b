// Ceres adapter of the physically consistent fit (spec/90 §6.4).
#include "trajkit/identify/nls.hpp"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "trajkit/core/error.hpp"

namespace trajkit::identify {
namespace {

/// Where each parameter block lands in the standard vector p.
struct Layout {
  int n = 0, P = 0;
  bool hasIa = false;
  std::vector<std::vector<int>> frIndex;  ///< per joint: standard indices of its (fv, fc, off) block
  std::vector<std::vector<bool>> frBounded;
  std::vector<int> frBlockOfJoint;          ///< block number of fr[j], −1 if none
  int iaBlock = -1;
  std::vector<std::vector<int>> blockIndex;  ///< per block: standard indices it fills (θ: 10 s..)
  std::vector<bool> isTheta;
  int blocks() const { return static_cast<int>(blockIndex.size()); }
};

Layout makeLayout(const Model& m) {
  Layout L;
  L.n = m.n;
  L.P = m.P;
  for (int s = 0; s < m.n; ++s) {
    std::vector<int> idx(10);
    for (int k = 0; k < 10; ++k) idx[k] = 10 * s + k;
    L.blockIndex.push_back(idx);
    L.isTheta.push_back(true);
  }
  if (m.iaBegin >= 0) {
    L.hasIa = true;
    L.iaBlock = L.blocks();
    std::vector<int> idx(m.n);
    for (int j = 0; j < m.n; ++j) idx[j] = m.iaBegin + j;
    L.blockIndex.push_back(idx);
    L.isTheta.push_back(false);
  }
  L.frBlockOfJoint.assign(m.n, -1);
  L.frIndex.resize(m.n);
  L.frBounded.resize(m.n);
  for (int j = 0; j < m.n; ++j) {
    if (m.fvBegin >= 0) L.frIndex[j].push_back(m.fvBegin + j), L.frBounded[j].push_back(true);
    if (m.fcBegin >= 0) L.frIndex[j].push_back(m.fcBegin + j), L.frBounded[j].push_back(true);
    if (m.offBegin >= 0) L.frIndex[j].push_back(m.offBegin + j), L.frBounded[j].push_back(false);
    if (L.frIndex[j].empty()) continue;
    L.frBlockOfJoint[j] = L.blocks();
    L.blockIndex.push_back(L.frIndex[j]);
    L.isTheta.push_back(false);
  }
  return L;
}

/// The standard parameters filled by the given blocks (others untouched).
template <class T>
void assemble(const Layout& L, const std::vector<int>& used, T const* const* params, Eigen::Matrix<T, Eigen::Dynamic, 1>& p) {
  for (std::size_t u = 0; u < used.size(); ++u) {
    const int b = used[u];
    const std::vector<int>& idx = L.blockIndex[b];
    if (L.isTheta[b]) {
      Eigen::Matrix<T, 10, 1> th;
      for (int k = 0; k < 10; ++k) th[k] = params[u][k];
      const Eigen::Matrix<T, 10, 1> ps = logCholeskyToStandard(th);
      for (int k = 0; k < 10; ++k) p[idx[k]] = ps[k];
    } else {
      for (std::size_t k = 0; k < idx.size(); ++k) p[idx[k]] = params[u][k];
    }
  }
}

/// Mode A: r = R (P_β p(x) − β̂_WLS)   (§6.4.3)
struct BaseResidual {
  const Layout* L;
  std::vector<int> used;
  MatX RPbeta;  ///< R P_β
  VecX Rbeta;   ///< R β̂_WLS
  template <class T>
  bool operator()(T const* const* params, T* r) const {
    Eigen::Matrix<T, Eigen::Dynamic, 1> p = Eigen::Matrix<T, Eigen::Dynamic, 1>::Zero(L->P);
    assemble(*L, used, params, p);
    for (int i = 0; i < RPbeta.rows(); ++i) {
      T acc = T(-Rbeta[i]);
      for (int c = 0; c < L->P; ++c)
        if (RPbeta(i, c) != 0) acc += RPbeta(i, c) * p[c];
      r[i] = acc;
    }
    return true;
  }
};

/// Mode B: r_kj = (y_kj − w̃_kjᵀ p(x))/σ_j, w̃ = P_βᵀ w_b; one or n rows per block.
struct RowResidual {
  const Layout* L;
  std::vector<int> used;
  MatX rows;  ///< whitened w̃ᵀ, one per residual
  VecX y;     ///< whitened measurements
  template <class T>
  bool operator()(T const* const* params, T* r) const {
    Eigen::Matrix<T, Eigen::Dynamic, 1> p = Eigen::Matrix<T, Eigen::Dynamic, 1>::Zero(L->P);
    assemble(*L, used, params, p);
    for (int i = 0; i < rows.rows(); ++i) {
      T acc = T(y[i]);
      for (int c = 0; c < L->P; ++c)
        if (rows(i, c) != 0) acc -= rows(i, c) * p[c];
      r[i] = acc;
    }
    return true;
  }
};

/// The prior of link s (§6.4.3, replaced; see nls.hpp): ½‖r‖² = γ D(J_s ‖ J_s^prior), the log-det
/// (Bregman) divergence D(J‖J₀) = tr(J₀⁻¹J) − ln det(J₀⁻¹J) − 4 (Lee, Wensing & Park 2020).
/// With J = UUᵀ, J₀ = U₀U₀ᵀ (both upper triangular) and V = U₀⁻¹U (upper triangular),
/// D = Σ_{i<j} V_ij² + Σ_i (V_ii² − 1 − 2 ln V_ii): ten residuals, each smooth in θ.
struct PriorResidual {
  Eigen::Matrix4d U0inv;  ///< U₀⁻¹ of the prior
  Eigen::Vector4d lnU0;   ///< ln of U₀'s diagonal
  double scale;           ///< √(2γ)
  /// u·√q(u) = sign(v − 1)·√(v² − 1 − 2 ln v), u = v − 1; series for small u (q(0) = 2).
  template <class T>
  static T diagonalTerm(const T& v, const T& lnv) {
    const T u = v - T(1);
    using std::abs;
    using std::sqrt;
    if (abs(u) < 1e-3) return u * sqrt(T(2) + u * (T(-2.0 / 3) + u * (T(0.5) + u * (T(-0.4) + u * T(1.0 / 3)))));
    return u * sqrt((v * v - T(1) - T(2) * lnv) / (u * u));
  }
  template <class T>
  bool operator()(const T* th, T* r) const {
    using std::exp;
    const T ea = exp(th[0]);
    Eigen::Matrix<T, 4, 4> U = Eigen::Matrix<T, 4, 4>::Zero();
    U(0, 0) = ea * exp(th[1]), U(1, 1) = ea * exp(th[2]), U(2, 2) = ea * exp(th[3]), U(3, 3) = ea;
    U(0, 1) = ea * th[4], U(1, 2) = ea * th[5], U(0, 2) = ea * th[6];
    U(0, 3) = ea * th[7], U(1, 3) = ea * th[8], U(2, 3) = ea * th[9];
    const Eigen::Matrix<T, 4, 4> V = U0inv.cast<T>() * U;
    const T lnU[4] = {th[0] + th[1], th[0] + th[2], th[0] + th[3], th[0]};
    for (int i = 0; i < 4; ++i) r[i] = T(scale) * diagonalTerm(V(i, i), lnU[i] - T(lnU0[i]));
    r[4] = T(scale) * V(0, 1), r[5] = T(scale) * V(0, 2), r[6] = T(scale) * V(0, 3);
    r[7] = T(scale) * V(1, 2), r[8] = T(scale) * V(1, 3), r[9] = T(scale) * V(2, 3);
    return true;
  }
};

PriorResidual makePriorResidual(const Vec10& thetaPrior, double gamma) {
  Eigen::Matrix4d U0 = Eigen::Matrix4d::Zero();
  const double ea = std::exp(thetaPrior[0]);
  U0(0, 0) = ea * std::exp(thetaPrior[1]), U0(1, 1) = ea * std::exp(thetaPrior[2]), U0(2, 2) = ea * std::exp(thetaPrior[3]);
  U0(3, 3) = ea;
  U0(0, 1) = ea * thetaPrior[4], U0(1, 2) = ea * thetaPrior[5], U0(0, 2) = ea * thetaPrior[6];
  U0(0, 3) = ea * thetaPrior[7], U0(1, 3) = ea * thetaPrior[8], U0(2, 3) = ea * thetaPrior[9];
  PriorResidual pr;
  pr.U0inv = U0.triangularView<Eigen::Upper>().solve(Eigen::Matrix4d::Identity());
  pr.lnU0 << thetaPrior[0] + thetaPrior[1], thetaPrior[0] + thetaPrior[2], thetaPrior[0] + thetaPrior[3], thetaPrior[0];
  pr.scale = std::sqrt(2 * gamma);
  return pr;
}

/// The same cost as the Ceres problem (mode A, no bounds) written in the standard parameters p,
/// Φ(p) = ½‖A p − b‖² + γ Σ_s D(J_s(p) ‖ J_s^prior): a convex quadratic plus convex log-det terms
/// on the open cone J_s ≻ 0. Damped Newton with the exact Hessian, the step halved until every
/// J_s stays positive definite and Armijo holds (Boyd & Vandenberghe §9.5); stops when the
/// Newton decrement δ² = −gᵀΔ falls below 1e-15 Φ. In θ the same cost is a curved valley (LM
/// with the Gauss–Newton Hessian crawls along it); in p there is no valley.
/// Data term of the convex stage in p: ½‖A p − b‖² (huber = 0), or Σ_i ½ρ(r_i²) with Ceres'
/// HuberLoss(a) on r = A p − b, a = huber (convex too: ½ρ(r²) = a|r| − a²/2 outside |r| ≤ a).
struct DataTerm {
  MatX A;
  VecX b;
  double huber = 0;
  MatX AtA;  ///< AᵀA, quadratic case only
  double value(const VecX& p) const {
    const VecX r = A * p - b;
    if (huber <= 0) return 0.5 * r.squaredNorm();
    double f = 0;
    for (Eigen::Index i = 0; i < r.size(); ++i)
      f += std::abs(r[i]) <= huber ? 0.5 * r[i] * r[i] : huber * std::abs(r[i]) - 0.5 * huber * huber;
    return f;
  }
  void gradientHessian(const VecX& p, VecX& g, MatX& H) const {
    VecX r = A * p - b;
    if (huber <= 0) {
      g = A.transpose() * r;
      H = AtA;
      return;
    }
    VecX inlier(r.size());
    for (Eigen::Index i = 0; i < r.size(); ++i) {
      inlier[i] = std::abs(r[i]) <= huber;
      r[i] = std::clamp(r[i], -huber, huber);
    }
    g = A.transpose() * r;
    H = A.transpose() * inlier.asDiagonal() * A;
  }
};

struct ConvexStage {
  VecX p;
  int iterations = 0;
  double decrement2 = 0;
  bool converged = false;
};

ConvexStage newtonAtGamma(const DataTerm& data, int n, const std::vector<Vec10>& priorLinks, double gamma, VecX p,
                          double tolerance, int maxIterations) {
  const int P = static_cast<int>(p.size());
  std::array<Eigen::Matrix4d, 10> E;
  for (int k = 0; k < 10; ++k) E[k] = pseudoInertia(Vec10::Unit(k));
  std::vector<Eigen::Matrix4d> J0inv(n);
  std::vector<double> logDetJ0(n);
  for (int s = 0; s < n; ++s) {
    const Eigen::LLT<Eigen::Matrix4d> llt(pseudoInertia(priorLinks[s]));
    J0inv[s] = llt.solve(Eigen::Matrix4d::Identity());
    logDetJ0[s] = 2 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
  }
  // Φ(p), +∞ outside the cone.
  auto phi = [&](const VecX& q) {
    double f = data.value(q);
    for (int s = 0; s < n; ++s) {
      const Eigen::LLT<Eigen::Matrix4d> llt(pseudoInertia(q.segment<10>(10 * s)));
      if (llt.info() != Eigen::Success || !(llt.matrixL().toDenseMatrix().diagonal().minCoeff() > 0))
        return std::numeric_limits<double>::infinity();
      const double logDet = 2 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
      f += gamma * ((J0inv[s] * pseudoInertia(q.segment<10>(10 * s))).trace() - (logDet - logDetJ0[s]) - 4);
    }
    return f;
  };
  ConvexStage st;
  double f = phi(p);
  for (; st.iterations < maxIterations; ++st.iterations) {
    VecX g;
    MatX H;
    data.gradientHessian(p, g, H);
    for (int s = 0; s < n; ++s) {
      const Eigen::Matrix4d Jinv = pseudoInertia(p.segment<10>(10 * s)).inverse();
      std::array<Eigen::Matrix4d, 10> JE;
      for (int k = 0; k < 10; ++k) {
        JE[k] = Jinv * E[k];
        g[10 * s + k] += gamma * ((J0inv[s] - Jinv) * E[k]).trace();
      }
      for (int k = 0; k < 10; ++k)
        for (int l = 0; l < 10; ++l) H(10 * s + k, 10 * s + l) += gamma * (JE[k] * JE[l]).trace();
    }
    // Δ = −H⁺g on the Jacobi-scaled Hessian S H S (S = diag(H)^{-1/2}: the parameters span ten
    // decades, and near the cone's boundary so do the log-det curvatures); the pseudo-inverse
    // only matters for directions no term fixes (none in a full model).
    const VecX S = H.diagonal().cwiseMax(std::numeric_limits<double>::min()).cwiseSqrt().cwiseInverse();
    const Eigen::SelfAdjointEigenSolver<MatX> es(S.asDiagonal() * H * S.asDiagonal());
    const VecX lam = es.eigenvalues();
    const double floor = 1e-15 * lam.cwiseAbs().maxCoeff();
    const VecX vg = es.eigenvectors().transpose() * S.cwiseProduct(g);
    VecX d = VecX::Zero(P);
    for (int i = 0; i < P; ++i)
      if (lam[i] > floor) d -= (vg[i] / lam[i]) * es.eigenvectors().col(i);
    d = S.cwiseProduct(d);
    st.decrement2 = -g.dot(d);
    if (st.decrement2 <= tolerance * std::max(1.0, f)) {
      st.converged = true;
      break;
    }
    double t = 1, fn = phi(p + d);
    while (!(fn <= f - 0.25 * t * st.decrement2) && t > 1e-12) t *= 0.5, fn = phi(p + t * d);
    if (!(fn < f)) break;  // no decrease left at this precision: stop, not converged
    p += t * d;
    f = fn;
  }
  st.p = p;
  return st;
}

/// Continuation in γ (an interior-point path): at γ·10⁸ the optimum is next to the prior; each
/// tenfold decrease starts Newton near the next optimum, inside its quadratic region, instead of
/// the damped phase (whose decrease per step is only O(γ): thousands of steps at γ = 1e-4).
ConvexStage convexStage(const DataTerm& data, int n, const std::vector<Vec10>& priorLinks, double gamma, VecX p) {
  int total = 0;
  for (double g = gamma * 1e8; g > gamma * 1.5; g *= 0.1) {
    const ConvexStage st = newtonAtGamma(data, n, priorLinks, g, p, 1e-10, 50);
    p = st.p;
    total += st.iterations;
  }
  ConvexStage st = newtonAtGamma(data, n, priorLinks, gamma, p, 1e-15, 100);
  st.iterations += total;
  return st;
}

const char* terminationName(ceres::TerminationType t) { return ceres::TerminationTypeToString(t); }

}  // namespace

const char* lossName(Loss l) {
  switch (l) {
    case Loss::None: return "none";
    case Loss::Huber: return "huber";
    case Loss::Cauchy: return "cauchy";
  }
  return "none";
}

Vec10 priorTheta(const Vec10& link) {
  if (!(link[0] > 0)) {
    Vec10 th = Vec10::Zero();
    th[1] = th[2] = th[3] = std::log(0.1);
    return th;
  }
  return standardToLogCholesky(projectToConsistent(link));
}

NlsResult estimateConsistentNLS(const Model& model, const BaseParameterMap& base, const MatX& Wb, const VecX& y,
                                const LinearEstimate& wls, const NlsOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = model.n, P = model.P, Pb = base.size();
  const int N = static_cast<int>(Wb.rows()) / n;
  const Layout L = makeLayout(model);
  const VecX prior = options.prior ? *options.prior : standardFromRobot(model);
  if (prior.size() != P) throwBadInput("NLS prior: expected " + std::to_string(P) + " standard parameters");
  const bool rows = options.residuals == NlsOptions::Residuals::Rows ||
                    (options.residuals == NlsOptions::Residuals::Auto && options.loss != Loss::None);
  if (!rows && options.loss != Loss::None)
    throwBadInput("NLS: a robust loss needs residuals: rows (compressed residuals are exact only without a loss)");
  // Blocks and the initial point (§6.4.3 "Initial point").
  std::vector<std::vector<double>> x(L.blocks());
  std::vector<Vec10> thetaPrior(n);
  for (int s = 0; s < n; ++s) {
    thetaPrior[s] = priorTheta(prior.segment<10>(10 * s));
    x[s].assign(thetaPrior[s].data(), thetaPrior[s].data() + 10);
  }
  auto baseValueOf = [&](int stdIndex, double fallback) {
    for (int i = 0; i < Pb; ++i)
      if (base.independent[i] == stdIndex && base.terms[i].size() == 1) return wls.beta[i];
    return fallback;
  };
  for (int b = n; b < L.blocks(); ++b)
    for (int idx : L.blockIndex[b]) x[b].push_back(baseValueOf(idx, prior[idx]));
  auto bounded = [&](int b, int k) {
    if (L.isTheta[b]) return false;
    if (b == L.iaBlock) return true;
    for (int j = 0; j < n; ++j)
      if (L.frBlockOfJoint[j] == b) return static_cast<bool>(L.frBounded[j][k]);
    return false;
  };
  for (int b = n; b < L.blocks(); ++b)
    for (std::size_t k = 0; k < x[b].size(); ++k)
      if (bounded(b, static_cast<int>(k))) x[b][k] = std::max(0.0, x[b][k]);

  // Mode A's compressed data term (thin QR of the whitened base regressor), also the data term
  // of the convex stage in both modes.
  VecX w(n * N);
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < n; ++j) w[n * k + j] = 1.0 / wls.sigmaJoint[j];
  const MatX R = Eigen::HouseholderQR<MatX>(w.asDiagonal() * Wb).matrixQR().topRows(Pb).triangularView<Eigen::Upper>();
  ConvexStage convex;
  if (options.convexStart) {
    // Start Ceres at the optimum of the same cost without bounds (and, but for Huber, without
    // the loss); see ConvexStage.
    VecX p0 = VecX::Zero(P);
    std::vector<Vec10> priorLinks(n);
    for (int s = 0; s < n; ++s) priorLinks[s] = logCholeskyToStandard(thetaPrior[s]);
    for (int s = 0; s < n; ++s) p0.segment<10>(10 * s) = priorLinks[s];
    for (int b = n; b < L.blocks(); ++b)
      for (std::size_t k = 0; k < x[b].size(); ++k) p0[L.blockIndex[b][k]] = x[b][k];
    DataTerm data;
    if (rows && options.loss == Loss::Huber && !options.perSample) {
      data.A = w.asDiagonal() * (Wb * base.Pbeta);
      data.b = w.asDiagonal() * y;
      data.huber = options.lossScale > 0 ? options.lossScale : 1.345;
    } else {
      data.A = R * base.Pbeta;
      data.b = R * wls.beta;
      data.AtA = data.A.transpose() * data.A;
    }
    convex = convexStage(data, n, priorLinks, options.gamma, p0);
    for (int s = 0; s < n; ++s) {
      const Vec10 th = standardToLogCholesky(convex.p.segment<10>(10 * s));
      x[s].assign(th.data(), th.data() + 10);
    }
    for (int b = n; b < L.blocks(); ++b)
      for (std::size_t k = 0; k < x[b].size(); ++k) {
        const double v = convex.p[L.blockIndex[b][k]];
        x[b][k] = bounded(b, static_cast<int>(k)) ? std::max(0.0, v) : v;
      }
  }

  ceres::Problem problem;
  for (int b = 0; b < L.blocks(); ++b) problem.AddParameterBlock(x[b].data(), static_cast<int>(x[b].size()));
  std::vector<int> all(L.blocks());
  for (int b = 0; b < L.blocks(); ++b) all[b] = b;
  auto blockPtrs = [&](const std::vector<int>& used) {
    std::vector<double*> v;
    for (int b : used) v.push_back(x[b].data());
    return v;
  };
  double dataDof = static_cast<double>(n * N - Pb);
  if (!rows) {
    auto* f = new BaseResidual{&L, all, R * base.Pbeta, R * wls.beta};
    auto* cost = new ceres::DynamicAutoDiffCostFunction<BaseResidual, 10>(f);
    for (int b : all) cost->AddParameterBlock(static_cast<int>(x[b].size()));
    cost->SetNumResiduals(Pb);
    problem.AddResidualBlock(cost, nullptr, blockPtrs(all));
  } else {
    const MatX Wt = Wb * base.Pbeta;  // rows w̃ᵀ = w_bᵀ P_β
    const double a = options.lossScale > 0 ? options.lossScale : (options.loss == Loss::Cauchy ? 2.3849 : 1.345);
    auto loss = [&]() -> ceres::LossFunction* {
      switch (options.loss) {
        case Loss::Huber: return new ceres::HuberLoss(a);
        case Loss::Cauchy: return new ceres::CauchyLoss(a);
        case Loss::None: break;
      }
      return nullptr;
    };
    // Blocks that row j can depend on (non-zero segments of w̃ over joint j's rows).
    std::vector<std::vector<int>> usedOfJoint(n);
    for (int j = 0; j < n; ++j)
      for (int b = 0; b < L.blocks(); ++b) {
        bool nz = false;
        for (int k = 0; k < N && !nz; ++k)
          for (int idx : L.blockIndex[b])
            if (Wt(n * k + j, idx) != 0) nz = true;
        if (nz) usedOfJoint[j].push_back(b);
      }
    auto addBlock = [&](const std::vector<int>& rowsOf, const std::vector<int>& used) {
      if (used.empty()) return;
      auto* f = new RowResidual{&L, used, MatX(rowsOf.size(), P), VecX(rowsOf.size())};
      for (std::size_t i = 0; i < rowsOf.size(); ++i) {
        const double s = wls.sigmaJoint[rowsOf[i] % n];
        f->rows.row(i) = Wt.row(rowsOf[i]) / s;
        f->y[i] = y[rowsOf[i]] / s;
      }
      auto* cost = new ceres::DynamicAutoDiffCostFunction<RowResidual, 10>(f);
      for (int b : used) cost->AddParameterBlock(static_cast<int>(x[b].size()));
      cost->SetNumResiduals(static_cast<int>(rowsOf.size()));
      problem.AddResidualBlock(cost, loss(), blockPtrs(used));
    };
    for (int k = 0; k < N; ++k) {
      if (options.perSample) {
        std::vector<int> r(n), used;
        for (int j = 0; j < n; ++j) {
          r[j] = n * k + j;
          for (int b : usedOfJoint[j])
            if (std::find(used.begin(), used.end(), b) == used.end()) used.push_back(b);
        }
        std::sort(used.begin(), used.end());
        addBlock(r, used);
      } else {
        for (int j = 0; j < n; ++j) addBlock({n * k + j}, usedOfJoint[j]);
      }
    }
  }
  for (int s = 0; s < n; ++s)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PriorResidual, 10, 10>(new PriorResidual(makePriorResidual(thetaPrior[s], options.gamma))),
        nullptr, x[s].data());
  for (int b = n; b < L.blocks(); ++b)
    for (std::size_t k = 0; k < x[b].size(); ++k)
      if (bounded(b, static_cast<int>(k))) problem.SetParameterLowerBound(x[b].data(), static_cast<int>(k), 0.0);

  ceres::Solver::Options so;  // §6.4.4
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.maxIterations;
  so.function_tolerance = 1e-12;
  so.gradient_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  so.num_threads = std::max(1, options.numThreads);
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);

  NlsResult r;
  r.residuals = rows ? "rows" : "compressed";
  r.convexIterations = convex.iterations;
  r.convexConverged = convex.converged;
  r.termination = terminationName(summary.termination_type);
  r.iterations = static_cast<int>(summary.iterations.size()) - 1;
  r.initialCost = summary.initial_cost;
  r.finalCost = summary.final_cost;
  if (summary.termination_type == ceres::CONVERGENCE && summary.IsSolutionUsable()) r.status = "ok";
  else if (summary.termination_type == ceres::NO_CONVERGENCE && summary.IsSolutionUsable()) r.status = "max_iter";
  else throwNumerical("NLS (Ceres) failed: " + summary.BriefReport());

  // Standard parameters, β and the bound flags.
  r.p = VecX::Zero(P);
  {
    std::vector<const double*> ptrs;
    for (int b = 0; b < L.blocks(); ++b) ptrs.push_back(x[b].data());
    assemble(L, all, ptrs.data(), r.p);
  }
  r.beta = base.Pbeta * r.p;
  for (int s = 0; s < n; ++s) r.theta.push_back(Eigen::Map<const Vec10>(x[s].data()));
  r.atBound.assign(P, false);
  std::vector<std::vector<int>> fixedOf(L.blocks());
  for (int b = n; b < L.blocks(); ++b)
    for (std::size_t k = 0; k < x[b].size(); ++k) {
      const int idx = L.blockIndex[b][k];
      if (bounded(b, static_cast<int>(k)) && x[b][k] <= 1e-10 * std::max(1.0, std::abs(prior[idx]))) {
        r.atBound[idx] = true;
        fixedOf[b].push_back(static_cast<int>(k));
      }
    }

  // Covariance (§6.4.5): Σ_x by ceres::Covariance with the bound entries held fixed, then
  // Σ_β = G Σ_x Gᵀ, G = P_β ∂p/∂x.
  r.sdBeta = VecX::Constant(Pb, std::numeric_limits<double>::quiet_NaN());
  if (options.covariance) {
    for (int b = n; b < L.blocks(); ++b) {
      if (fixedOf[b].empty()) continue;
      if (fixedOf[b].size() == x[b].size()) problem.SetParameterBlockConstant(x[b].data());
      else problem.SetManifold(x[b].data(), new ceres::SubsetManifold(static_cast<int>(x[b].size()), fixedOf[b]));
    }
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;
    co.null_space_rank = -1;
    co.min_reciprocal_condition_number = 1e-14;
    co.apply_loss_function = true;
    co.num_threads = std::max(1, options.numThreads);
    ceres::Covariance cov(co);
    std::vector<const double*> cblocks;
    std::vector<int> offset;
    int nx = 0;
    for (int b = 0; b < L.blocks(); ++b) {
      if (problem.IsParameterBlockConstant(x[b].data())) continue;
      cblocks.push_back(x[b].data());
      offset.push_back(nx);
      nx += static_cast<int>(x[b].size());
    }
    if (!cov.Compute(cblocks, &problem)) throwNumerical("NLS: covariance failed");
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Sx(nx, nx);
    cov.GetCovarianceMatrix(cblocks, Sx.data());
    MatX dpdx = MatX::Zero(P, nx);
    int c = 0;
    for (int b = 0; b < L.blocks(); ++b) {
      if (problem.IsParameterBlockConstant(x[b].data())) continue;
      const int o = offset[c++];
      if (L.isTheta[b]) {
        using J10 = ceres::Jet<double, 10>;
        Eigen::Matrix<J10, 10, 1> th;
        for (int k = 0; k < 10; ++k) th[k] = J10(x[b][k], k);
        const Eigen::Matrix<J10, 10, 1> ps = logCholeskyToStandard(th);
        for (int i = 0; i < 10; ++i) dpdx.block(L.blockIndex[b][i], o, 1, 10) = ps[i].v.transpose();
      } else {
        for (std::size_t k = 0; k < x[b].size(); ++k) dpdx(L.blockIndex[b][k], o + k) = 1;
      }
    }
    r.covP = dpdx * MatX(Sx) * dpdx.transpose();
    r.covBeta = base.Pbeta * r.covP * base.Pbeta.transpose();
    if (options.scaleCovariance) {
      double dataCost = r.finalCost;
      for (int s = 0; s < n; ++s) {
        double rp[10];
        makePriorResidual(thetaPrior[s], options.gamma)(r.theta[s].data(), rp);
        dataCost -= 0.5 * Eigen::Map<const Vec10>(rp).squaredNorm();
      }
      const double s2 = 2 * dataCost / std::max(dataDof, 1.0);
      r.covBeta *= s2;
      r.covP *= s2;
    }
    r.sdBeta = r.covBeta.diagonal().cwiseMax(0).cwiseSqrt();
    // A base parameter that is itself a parameter at its bound has no meaningful sd (§6.4.5);
    // one that merely contains it keeps the sd conditional on the bound (block held fixed).
    for (int i = 0; i < Pb; ++i)
      if (base.terms[i].size() == 1 && r.atBound[base.independent[i]])
        r.sdBeta[i] = std::numeric_limits<double>::quiet_NaN();
  }
  // §6.4.6 realisability of the WLS estimate.
  const VecX d = r.beta - wls.beta;
  r.mahalanobisToWls = d.dot(wls.cov.ldlt().solve(d));
  r.wlsRealisable = r.mahalanobisToWls <= 1e-6;
  r.consistency = checkConsistency(model, r.p);
  r.consistency.wlsRealisable = r.wlsRealisable;
  r.timeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace trajkit::identify

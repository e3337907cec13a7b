// Ceres adapter of the physically consistent fit (spec/90 §6.4).
#include "trajkit/identify/nls.hpp"

#include <ceres/ceres.h>

#include <Eigen/QR>
#include <algorithm>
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

/// r = √γ (θ − θ_prior)
struct PriorResidual {
  Vec10 prior;
  double sqrtGamma;
  template <class T>
  bool operator()(const T* th, T* r) const {
    for (int k = 0; k < 10; ++k) r[k] = T(sqrtGamma) * (th[k] - T(prior[k]));
    return true;
  }
};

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
    // Mode A: thin QR of the whitened base regressor.
    VecX w(n * N);
    for (int k = 0; k < N; ++k)
      for (int j = 0; j < n; ++j) w[n * k + j] = 1.0 / wls.sigmaJoint[j];
    Eigen::HouseholderQR<MatX> qr(w.asDiagonal() * Wb);
    const MatX R = qr.matrixQR().topRows(Pb).triangularView<Eigen::Upper>();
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
  const double sqrtGamma = std::sqrt(options.gamma);
  for (int s = 0; s < n; ++s)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PriorResidual, 10, 10>(new PriorResidual{thetaPrior[s], sqrtGamma}),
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
      for (int s = 0; s < n; ++s) dataCost -= 0.5 * options.gamma * (r.theta[s] - thetaPrior[s]).squaredNorm();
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

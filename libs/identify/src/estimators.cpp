// OLS, WLS and diagnostics (spec/90 §6.1–§6.3), validation (§7.1).
#include "trajkit/identify/estimators.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "trajkit/core/error.hpp"

namespace trajkit::identify {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + m, v.end());
  double hi = v[m];
  if (v.size() % 2 == 1) return hi;
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + m));
}

/// Rows of joint j: W_j = W_b[j::n], y_j (§6.2 step 1).
void jointRows(const MatX& Wb, const VecX& y, int n, int j, MatX& Wj, VecX& yj) {
  const int N = static_cast<int>(Wb.rows()) / n;
  Wj.resize(N, Wb.cols());
  yj.resize(N);
  for (int k = 0; k < N; ++k) {
    Wj.row(k) = Wb.row(n * k + j);
    yj[k] = y[n * k + j];
  }
}

/// Least squares by column-scaled QR (§6.1 steps 1–3): β̂, (WᵀW)⁻¹, residual.
void solveScaled(const MatX& W, const VecX& y, const BaseParameterMap& base, VecX& beta, MatX& covUnit) {
  const int Pb = static_cast<int>(W.cols());
  VecX d(Pb);
  for (int i = 0; i < Pb; ++i) {
    const double c = W.col(i).norm();
    d[i] = c > 0 ? 1.0 / c : 1.0;
  }
  const MatX Wt = W * d.asDiagonal();
  Eigen::ColPivHouseholderQR<MatX> qr(Wt);
  qr.setThreshold(1e-12);
  if (qr.rank() < Pb) {
    std::string names;
    for (int k = qr.rank(); k < Pb; ++k) {
      const int col = qr.colsPermutation().indices()[k];
      names += (names.empty() ? "" : ", ") + (col < static_cast<int>(base.names.size()) ? base.names[col] : std::to_string(col));
    }
    const RegressorDiagnostics dg = diagnose(W);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", dg.cond);
    throwNumerical("insufficient excitation: rank(W_b) = " + std::to_string(qr.rank()) + " < P_b = " +
                   std::to_string(Pb) + "; not identifiable from these data: " + names + " (cond(W_b) = " + buf + ")");
  }
  beta = d.asDiagonal() * qr.solve(y);
  // (WᵀW)⁻¹ = D Π R⁻¹R⁻ᵀ Πᵀ D   (§6.1 step 4, by triangular solves)
  const MatX R = qr.matrixR().topLeftCorner(Pb, Pb).triangularView<Eigen::Upper>();
  const MatX Rinv = R.triangularView<Eigen::Upper>().solve(MatX::Identity(Pb, Pb));
  const MatX Cp = Rinv * Rinv.transpose();
  const MatX C = qr.colsPermutation() * Cp * qr.colsPermutation().transpose();
  covUnit = d.asDiagonal() * C * d.asDiagonal();
}

void finish(LinearEstimate& e, const MatX& Wb, const VecX& y, int n) {
  const int Pb = static_cast<int>(Wb.cols());
  e.sd = e.cov.diagonal().cwiseMax(0).cwiseSqrt();
  e.relSdPercent.resize(Pb);
  for (int i = 0; i < Pb; ++i) {
    e.relSdPercent[i] = e.beta[i] != 0 ? 100.0 * e.sd[i] / std::abs(e.beta[i]) : std::numeric_limits<double>::quiet_NaN();
    if (e.beta[i] != 0 && e.relSdPercent[i] > 30) e.poorlyIdentified.push_back(i);
  }
  perJointResiduals(VecX(y - Wb * e.beta), y, n, e.residualRms, e.residualRel);
}

}  // namespace

void perJointResiduals(const VecX& r, const VecX& y, int n, VecX& rms, VecX& rel) {
  const int N = static_cast<int>(r.size()) / n;
  rms = VecX::Zero(n);
  rel = VecX::Zero(n);
  VecX yy = VecX::Zero(n);
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < n; ++j) {
      rms[j] += r[n * k + j] * r[n * k + j];
      yy[j] += y[n * k + j] * y[n * k + j];
    }
  for (int j = 0; j < n; ++j) {
    rel[j] = yy[j] > 0 ? std::sqrt(rms[j] / yy[j]) : std::numeric_limits<double>::quiet_NaN();
    rms[j] = std::sqrt(rms[j] / std::max(N, 1));
  }
}

RegressorDiagnostics diagnose(const MatX& Wb) {
  RegressorDiagnostics d;
  Eigen::BDCSVD<MatX> svd(Wb);
  d.singularValues = svd.singularValues();
  d.sigmaMax = d.singularValues.size() ? d.singularValues[0] : 0;
  d.sigmaMin = d.singularValues.size() ? d.singularValues[d.singularValues.size() - 1] : 0;
  d.cond = d.sigmaMin > 0 ? d.sigmaMax / d.sigmaMin : std::numeric_limits<double>::infinity();
  VecX c(Wb.cols());
  for (int i = 0; i < Wb.cols(); ++i) c[i] = Wb.col(i).norm() > 0 ? 1.0 / Wb.col(i).norm() : 1.0;
  Eigen::BDCSVD<MatX> svdn(Wb * c.asDiagonal());
  const VecX s = svdn.singularValues();
  d.condNormalised = s.size() && s[s.size() - 1] > 0 ? s[0] / s[s.size() - 1] : std::numeric_limits<double>::infinity();
  return d;
}

LinearEstimate estimateOLS(const MatX& Wb, const VecX& y, int n, const BaseParameterMap& base) {
  LinearEstimate e;
  MatX cu;
  solveScaled(Wb, y, base, e.beta, cu);
  const int Pb = static_cast<int>(Wb.cols());
  e.dof = static_cast<int>(Wb.rows()) - Pb;
  if (e.dof < 5 * Pb) e.warnings.push_back("few degrees of freedom: nN - P_b = " + std::to_string(e.dof) + " < 5 P_b");
  const double s2 = (y - Wb * e.beta).squaredNorm() / std::max(e.dof, 1);
  e.sigmaPooled = std::sqrt(s2);
  e.cov = s2 * cu;
  finish(e, Wb, y, n);
  return e;
}

VecX jointSigmasGautier(const MatX& Wb, const VecX& y, int n) {
  const int N = static_cast<int>(Wb.rows()) / n;
  VecX sigma(n);
  for (int j = 0; j < n; ++j) {
    MatX Wj;
    VecX yj;
    jointRows(Wb, y, n, j, Wj, yj);
    std::vector<int> cols;
    for (int i = 0; i < Wb.cols(); ++i)
      if (Wj.col(i).norm() > 1e-12 * Wb.col(i).norm()) cols.push_back(i);
    MatX Wc(N, cols.size());
    for (std::size_t i = 0; i < cols.size(); ++i) Wc.col(i) = Wj.col(cols[i]);
    Eigen::ColPivHouseholderQR<MatX> qr(Wc);
    qr.setThreshold(1e-10);
    const VecX rho = cols.empty() ? yj : VecX(yj - Wc * qr.solve(yj));
    const int r = cols.empty() ? 0 : static_cast<int>(qr.rank());
    sigma[j] = std::sqrt(rho.squaredNorm() / std::max(N - r, 1));
  }
  return sigma;
}

VecX jointSigmasMAD(const MatX& Wb, const VecX& y, int n) {
  const int N = static_cast<int>(Wb.rows()) / n;
  VecX sigma(n);
  for (int j = 0; j < n; ++j) {
    MatX Wj;
    VecX yj;
    jointRows(Wb, y, n, j, Wj, yj);
    Eigen::ColPivHouseholderQR<MatX> qr(Wj);
    qr.setThreshold(1e-10);
    const VecX rho = yj - Wj * qr.solve(yj);
    std::vector<double> v(rho.data(), rho.data() + N);
    const double med = median(v);
    for (double& x : v) x = std::abs(x - med);
    sigma[j] = 1.4826 * median(v);
  }
  return sigma;
}

LinearEstimate estimateWLS(const MatX& Wb, const VecX& y, int n, const VecX& sigma,
                           const BaseParameterMap& base, bool scaleCovariance) {
  if (sigma.size() != n || (sigma.array() <= 0).any() || !sigma.allFinite())
    throwBadInput("WLS: the per-joint noise levels must be " + std::to_string(n) + " positive numbers");
  const int N = static_cast<int>(Wb.rows()) / n;
  VecX w(Wb.rows());
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < n; ++j) w[n * k + j] = 1.0 / sigma[j];
  const MatX Ww = w.asDiagonal() * Wb;
  const VecX yw = w.cwiseProduct(y);
  LinearEstimate e;
  MatX cu;
  solveScaled(Ww, yw, base, e.beta, cu);
  const int Pb = static_cast<int>(Wb.cols());
  e.dof = static_cast<int>(Wb.rows()) - Pb;
  if (e.dof < 5 * Pb) e.warnings.push_back("few degrees of freedom: nN - P_b = " + std::to_string(e.dof) + " < 5 P_b");
  e.s2w = (yw - Ww * e.beta).squaredNorm() / std::max(e.dof, 1);
  e.cov = scaleCovariance ? MatX(e.s2w * cu) : cu;
  e.sigmaJoint = sigma;
  finish(e, Wb, y, n);
  return e;
}

ValidationMetrics validate(const MatX& WbVal, const VecX& yVal, const VecX& beta, const MatX* covBeta, int n,
                           const VecX* yNoiseFree) {
  ValidationMetrics m;
  const VecX yhat = WbVal * beta;
  const VecX r = yVal - yhat;
  perJointResiduals(r, yVal, n, m.rms, m.relative);
  const int N = static_cast<int>(yVal.size()) / n;
  m.maxAbs = VecX::Zero(n);
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < n; ++j) m.maxAbs[j] = std::max(m.maxAbs[j], std::abs(r[n * k + j]));
  m.totalRelative = yVal.norm() > 0 ? r.norm() / yVal.norm() : 0;
  if (covBeta) {
    m.rmsPredicted = VecX::Zero(n);
    const MatX WS = WbVal * *covBeta;
    for (int k = 0; k < N; ++k)
      for (int j = 0; j < n; ++j) m.rmsPredicted[j] += WS.row(n * k + j).dot(WbVal.row(n * k + j));
    m.rmsPredicted = (m.rmsPredicted / std::max(N, 1)).cwiseSqrt();
  }
  if (yNoiseFree) perJointResiduals(VecX(*yNoiseFree - yhat), *yNoiseFree, n, m.rmsVsNoiseFree, m.relativeVsNoiseFree);
  return m;
}

}  // namespace trajkit::identify

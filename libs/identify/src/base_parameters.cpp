// Numerical base parameters (Gautier 1990), spec/90 §3.2.
#include "trajkit/identify/base_parameters.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "trajkit/core/error.hpp"
#include "trajkit/identify/random.hpp"

namespace trajkit::identify {
namespace {

std::string formatCoef(double c) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", c);
  return buf;
}

std::string definitionString(const std::string& name, const std::vector<BaseTerm>& terms) {
  std::string s = name + " =";
  bool first = true;
  for (const BaseTerm& t : terms) {
    const double a = std::abs(t.coef);
    std::string sign = t.coef < 0 ? "-" : "+";
    if (first) s += t.coef < 0 ? " -" : "";
    else s += " " + sign;
    s += " ";
    if (a != 1.0) s += formatCoef(a) + "*";
    s += t.param;
    first = false;
  }
  return s;
}

}  // namespace

MatX BaseParameterMap::reduce(const MatX& W) const {
  MatX Wb(W.rows(), size());
  for (int i = 0; i < size(); ++i) Wb.col(i) = W.col(independent[i]);
  return Wb;
}

std::vector<int> eliminationOrder(const Model& model) {
  static constexpr int kLinkOrder[10] = {4, 5, 6, 7, 8, 9, 1, 2, 3, 0};  // Kx..Kyz, mx, my, mz, m
  std::vector<int> order;
  for (int s = 0; s < model.n; ++s)
    for (int k : kLinkOrder) order.push_back(10 * s + k);
  for (int c = 10 * model.n; c < model.P; ++c) order.push_back(c);
  return order;
}

BaseParameterMap computeBaseParameters(const Model& model, const BaseOptions& options) {
  const int n = model.n, P = model.P;
  BaseParameterMap b;
  b.seed = options.seed;
  b.samples = options.samples > 0 ? options.samples
                                  : std::max(300, static_cast<int>(std::ceil(5.0 * P / n)));
  const int Nr = b.samples;
  // Step 1: random samples, sample-major, q_1..n then q̇_1..n then q̈_1..n.
  SplitMix64 rng(options.seed);
  MatX q(Nr, n), qd(Nr, n), qdd(Nr, n);
  for (int k = 0; k < Nr; ++k) {
    for (int j = 0; j < n; ++j) {
      const JointLimits& L = model.robot.joints[j].limits;
      const bool limited = std::isfinite(L.q_min) && std::isfinite(L.q_max);
      const double def = model.robot.joints[j].revolute() ? M_PI : 1.0;
      q(k, j) = limited ? rng.uniform(L.q_min, L.q_max) : rng.uniform(-def, def);
    }
    for (int j = 0; j < n; ++j) qd(k, j) = rng.uniform(-2, 2);
    for (int j = 0; j < n; ++j) qdd(k, j) = rng.uniform(-5, 5);
  }
  ModelOptions signOptions = model.options;  // the structure does not depend on the shape
  if (signOptions.coulomb == CoulombShape::tanh) signOptions.coulomb = CoulombShape::sign;
  const Model signModel = makeModel(model.robot, signOptions);
  const MatX Wr = observationMatrix(signModel, q, qd, qdd);
  // Steps 2–3: QR without pivoting in the elimination order.
  const std::vector<int> order = eliminationOrder(model);
  MatX Wp(Wr.rows(), P);
  for (int k = 0; k < P; ++k) Wp.col(k) = Wr.col(order[k]);
  Eigen::HouseholderQR<MatX> qr(Wp);
  const MatX R = qr.matrixQR().topRows(P).triangularView<Eigen::Upper>();
  const VecX diag = R.diagonal().cwiseAbs();
  const double eps = std::numeric_limits<double>::epsilon();
  b.rankTolerance = std::max<double>(n * Nr, P) * eps * diag.maxCoeff();
  double minKept = std::numeric_limits<double>::infinity(), maxDropped = 0;
  for (int k = 0; k < P; ++k) {
    if (diag[k] > b.rankTolerance) {
      b.independent.push_back(order[k]);
      minKept = std::min(minKept, diag[k]);
    } else {
      b.dependent.push_back(order[k]);
      maxDropped = std::max(maxDropped, diag[k]);
    }
  }
  b.rankGap = maxDropped > 0 ? minKept / maxDropped : std::numeric_limits<double>::infinity();
  // Step 4: cross-check with Eigen's rank-revealing QR.
  Eigen::ColPivHouseholderQR<MatX> cp(Wr);
  cp.setThreshold(std::max<double>(n * Nr, P) * eps);
  if (cp.rank() != b.size())
    b.warnings.push_back("base parameters: QR without pivoting gives " + std::to_string(b.size()) +
                         " independent columns, column-pivoting QR " + std::to_string(cp.rank()));
  if (b.rankGap < 1e6) b.warnings.push_back("ill-defined rank: increase N_r or check the model");
  // Step 5: K_d = R_1⁻¹ Q_1ᵀ W_2.
  const int Pb = b.size(), Pd = static_cast<int>(b.dependent.size());
  MatX W1(Wr.rows(), Pb), W2(Wr.rows(), Pd);
  for (int i = 0; i < Pb; ++i) W1.col(i) = Wr.col(b.independent[i]);
  for (int i = 0; i < Pd; ++i) W2.col(i) = Wr.col(b.dependent[i]);
  b.Kd = Pd > 0 ? MatX(W1.householderQr().solve(W2)) : MatX::Zero(Pb, 0);
  b.Kd = b.Kd.unaryExpr([](double v) { return std::abs(v) < 1e-10 ? 0.0 : v; });
  if (Pd > 0 && (W2 - W1 * b.Kd).norm() > 1e-9 * std::max(W2.norm(), 1e-300) && W2.norm() > 0)
    throwNumerical("base parameters: W_2 = W_1 K_d does not hold (relative residual " +
                   formatCoef((W2 - W1 * b.Kd).norm() / W2.norm()) + ")");
  // P_β and step 6: names, units and definitions.
  b.Pbeta = MatX::Zero(Pb, P);
  for (int i = 0; i < Pb; ++i) {
    b.Pbeta(i, b.independent[i]) = 1;
    for (int k = 0; k < Pd; ++k) b.Pbeta(i, b.dependent[k]) = b.Kd(i, k);
  }
  for (int i = 0; i < Pb; ++i) {
    const int col = b.independent[i];
    const bool regrouped = Pd > 0 && (b.Kd.row(i).array() != 0).any();
    b.names.push_back(model.names[col] + (regrouped ? "R" : ""));
    b.units.push_back(model.units[col]);
    std::vector<BaseTerm> terms;
    for (int c : order)
      if (b.Pbeta(i, c) != 0) terms.push_back({model.names[c], b.Pbeta(i, c)});
    b.definitions.push_back(definitionString(b.names.back(), terms));
    b.terms.push_back(std::move(terms));
  }
  return b;
}

}  // namespace trajkit::identify

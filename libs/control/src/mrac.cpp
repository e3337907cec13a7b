#include "trajkit/control/mrac.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/rnea.hpp"

namespace trajkit {

MatX mracLyapunovMatrix(const VecX& A_M1, const VecX& A_M2, const VecX& R1, const VecX& R4) {
  const Eigen::Index m = A_M1.size();
  if (A_M2.size() != m || R1.size() != m || R4.size() != m)
    throwBadInput("MRAC Lyapunov matrix (7.19): A_M1, A_M2, R1*, R4* need the same length");
  for (Eigen::Index i = 0; i < m; ++i)
    if (!(A_M1[i] < 0 && A_M2[i] < 0 && R1[i] > 0 && R4[i] > 0))
      throwBadInput("MRAC Lyapunov matrix (7.19): needs A_M1, A_M2 < 0 (a stable reference model) and R1*, R4* > 0");
  MatX P = MatX::Zero(2 * m, 2 * m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double a1 = A_M1[i], a2 = A_M2[i], r1 = R1[i], r4 = R4[i];
    const double J1 = 0.5 * (a2 / a1 - 1 / a2) * r1 + 0.5 * a1 / a2 * r4;  // (7.19b), corrected sign
    const double J2 = -0.5 * r1 / a1;                                      // (7.19c)
    const double J4 = -0.5 / a2 * (r4 - r1 / a1);                          // (7.19d)
    P(i, i) = J1;
    P(i, m + i) = P(m + i, i) = J2;
    P(m + i, m + i) = J4;
  }
  return P;
}

MracGainBounds mracGainBounds(const Robot& model, const std::vector<VecX>& configurations) {
  const int n = model.dof();
  if (configurations.empty()) throwBadInput("MRAC gain bounds (7.16): no configurations to bound over");
  DynamicsOptions velocityOnly;  // h's velocity part c(q, v) = Ĉ(q) ĥ(v): quadratic in v
  velocityOnly.gravity = false;
  velocityOnly.friction = false;
  MracGainBounds b;
  const int products = n * (n + 1) / 2;
  MatX L1(n, products + n);
  for (const VecX& q : configurations) {
    if (q.size() != n) throwBadInput("MRAC gain bounds: a configuration has the wrong length");
    const MatX H = crba<double>(model, q);
    const Eigen::LLT<MatX> llt(H);
    if (llt.info() != Eigen::Success) throwNumerical("MRAC gain bounds: H(q) is not positive definite");
    // Ĉ column of q̇_i q̇_j: c(e_i + e_j) − c(e_i) − c(e_j) for i < j, c(e_i) for i = j   (7.4), (7.5)
    std::vector<VecX> ci(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
      ci[static_cast<std::size_t>(i)] = nonLinearEffects<double>(model, q, VecX(VecX::Unit(n, i)), velocityOnly);
    int col = 0;
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j, ++col)
        L1.col(col) = i == j ? ci[static_cast<std::size_t>(i)]
                             : VecX(nonLinearEffects<double>(model, q, VecX(VecX::Unit(n, i) + VecX::Unit(n, j)), velocityOnly) -
                                    ci[static_cast<std::size_t>(i)] - ci[static_cast<std::size_t>(j)]);
    L1.rightCols(n).setZero();
    for (int i = 0; i < n; ++i) {
      const Actuator& a = model.actuators[static_cast<std::size_t>(i)];
      L1(i, products + i) = a.G * a.G * a.B;  // N of (7.3): the viscous friction
    }
    b.max_trace_H = std::max(b.max_trace_H, H.trace());
    b.max_B1L1 = std::max(b.max_B1L1, llt.solve(L1).norm());
    b.max_B1L2 = std::max(b.max_B1L2, llt.solve(computeGravity<double>(model, q)).norm());
  }
  const double p = 3.0 * n;
  b.k_u = p * b.max_trace_H * std::sqrt(p);  // (7.16a): k_u/p ≥ max tr H · ‖[I I I]‖_F
  b.k_d1 = b.max_trace_H * b.max_B1L1;       // (7.16b)
  b.k_d2 = 0;                                 // (7.16c): Ã1 = 0 in case (ii)
  b.k_d3 = b.max_trace_H * b.max_B1L2;       // (7.16d)
  return b;
}

double mracMagnitude(const MracGains& g, const VecX& e, const VecX& qdda, const VecX& q, const VecX& qd) {
  // ‖u_M − T x‖ with u_M = (q_a, q̇_a, q̈_a), T x = (q, q̇, 0)   (7.9d)
  const double uMinusTx = std::sqrt(e.squaredNorm() + qdda.squaredNorm());
  double Q2 = qd.squaredNorm();  // ‖Q‖² = ‖ĥ(q̇)‖² + ‖q̇‖²   (7.5), (7.7)
  const Eigen::Index n = qd.size();
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i; j < n; ++j) Q2 += (qd[i] * qd[j]) * (qd[i] * qd[j]);
  const double x = std::sqrt(q.squaredNorm() + qd.squaredNorm());
  return g.k_u * uMinusTx + g.k_d1 * std::sqrt(Q2) + g.k_d2 * x + g.k_d3;  // (7.10a) with P_u = k_u I, (7.10b)
}

MracSampledLayer mracSampledLayer(const Robot& model, const Reference& ref, const MracGains& g, double Ts, double t0,
                                  double duration, int samples) {
  const int n = model.dof();
  if (ref.dim() != n) throwBadInput("MRAC sampled layer: the reference has " + std::to_string(ref.dim()) + " joints, the robot " + std::to_string(n));
  if (g.P_L.rows() != 2 * n || g.P_L.cols() != 2 * n) throwBadInput("MRAC sampled layer: P_L must be " + std::to_string(2 * n) + "×" + std::to_string(2 * n));
  if (!(Ts > 0) || !(duration >= 0) || samples < 1) throwBadInput("MRAC sampled layer: needs Ts > 0, duration >= 0 and samples >= 1");
  MracSampledLayer layer;
  layer.min_eig_H = std::numeric_limits<double>::infinity();
  VecX qa(n), qda(n), qdda(n);
  const VecX e = VecX::Zero(2 * n);
  for (int k = 0; k <= samples; ++k) {
    ref.evaluate(t0 + duration * k / samples, qa, qda, qdda);
    layer.max_magnitude = std::max(layer.max_magnitude, mracMagnitude(g, e, qdda, qa, qda));
    const Eigen::SelfAdjointEigenSolver<MatX> eig(crba<double>(model, qa), Eigen::EigenvaluesOnly);
    layer.min_eig_H = std::min(layer.min_eig_H, eig.eigenvalues().minCoeff());
  }
  if (!(layer.min_eig_H > 0)) throwNumerical("MRAC sampled layer: H(q) is not positive definite along the reference");
  const double J4 = g.P_L.bottomRightCorner(n, n).diagonal().maxCoeff();  // ė's weight in y2 (7.9b)
  layer.delta_min = Ts * layer.max_magnitude * J4 / layer.min_eig_H;
  return layer;
}

MracNicosiaTomei::MracNicosiaTomei(int dof, Reference reference, MracGains gains)
    : n_(dof), ref_(std::move(reference)), g_(std::move(gains)) {
  if (ref_.dim() != n_) throwBadInput("MRAC: the reference has " + std::to_string(ref_.dim()) + " joints, the robot " + std::to_string(n_));
  if (g_.P_L.rows() != 2 * n_ || g_.P_L.cols() != 2 * n_)
    throwBadInput("MRAC: P_L must be " + std::to_string(2 * n_) + "×" + std::to_string(2 * n_));
  if (!(g_.k_u > 0) || g_.k_d1 < 0 || g_.k_d2 < 0 || g_.k_d3 < 0 || g_.k_i < 0)
    throwBadInput("MRAC: needs P_u = k_u > 0 and k_d1, k_d2, k_d3, k_i ≥ 0");
  if (!(g_.delta > 0)) throwBadInput("MRAC: delta must be > 0");
  qa_.resize(n_);
  qda_.resize(n_);
  qdda_.resize(n_);
  e_.resize(2 * n_);
  y2_.setZero(n_);
  integral_.setZero(n_);
}

void MracNicosiaTomei::reset() {
  integral_.setZero();
  y2_.setZero();
  err_ = 0;
  started_ = false;
}

void MracNicosiaTomei::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  ref_.evaluate(t, qa_, qda_, qdda_);
  e_.head(n_) = qa_ - q;  // (7.9a): e = x_M − x, x_M = (q_a, q̇_a) (7.20)
  e_.tail(n_) = qda_ - qd;
  y2_.noalias() = g_.P_L.bottomRows(n_) * e_;  // (7.9b)
  err_ = e_.norm();
  const double magnitude = mracMagnitude(g_, e_, qdda_, q, qd);  // (7.10)
  if (started_ && g_.k_i > 0) integral_ += (t - t_prev_) * y2_;  // (7.17), rectangle rule at the samples
  started_ = true;
  t_prev_ = t;
  tau = (magnitude / (y2_.norm() + g_.delta)) * y2_ + g_.k_i * integral_;  // (7.9c), R = I
}

std::vector<std::string> MracNicosiaTomei::signalNames() const {
  std::vector<std::string> names;
  for (int i = 0; i < n_; ++i) names.push_back("y2_" + std::to_string(i + 1));
  names.push_back("e_norm");
  for (int i = 0; i < n_; ++i) names.push_back("int_y2_" + std::to_string(i + 1));
  return names;
}

void MracNicosiaTomei::signals(VecX& out) const {
  out.resize(2 * n_ + 1);
  out << y2_, err_, integral_;
}

}  // namespace trajkit

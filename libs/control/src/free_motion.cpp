#include "trajkit/control/free_motion.hpp"

#include <cmath>

#include <Eigen/LU>

#include "trajkit/control/gain_checks.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/rnea.hpp"
#include "trajkit/kinematics/motion.hpp"

namespace trajkit {
SlidingRobot::SlidingRobot(const Robot& model, Reference reference, SlidingRobotGains gains, DynamicsOptions terms)
    : model_(model), ref_(std::move(reference)), g_(std::move(gains)), terms_(terms), ws_(model) {
  const int n = model_.dof();
  requireReferenceDim(ref_.dim(), n, "SlidingRobot", "joints");
  if (!(g_.lambda > 0) || !std::isfinite(g_.lambda)) throwBadInput("SlidingRobot: lambda must be > 0");
  requireGainVector(g_.k, n, "SlidingRobot", "k", false);
  requireGainVector(g_.phi, n, "SlidingRobot", "phi", true);
  G_ = VecX::Ones(n);
  if (g_.b_min.size() || g_.b_max.size()) {
    requireGainVector(g_.b_min, n, "SlidingRobot", "b_min", false);
    requireGainVector(g_.b_max, n, "SlidingRobot", "b_max", false);
    for (int i = 0; i < n; ++i) {
      if (g_.b_max[i] < g_.b_min[i]) throwBadInput("SlidingRobot: b_max must be >= b_min");
      G_[i] = 1 / std::sqrt(g_.b_min[i] * g_.b_max[i]);  // (5.161)
    }
  }
  H_ = MatX::Zero(n, n);
  qa_ = qda_ = qdda_ = e_ = ed_ = integral_ = s0_ = s_ = u_ = h_ = VecX::Zero(n);
}

VecX balancedLayer(const SlidingRobotGains& g) {
  VecX phi = g.k / g.lambda;
  if (g.b_min.size())
    for (Eigen::Index i = 0; i < phi.size(); ++i) phi[i] *= std::sqrt(g.b_max[i] / g.b_min[i]);  // β_i k_i/λ
  return phi;
}

void SlidingRobot::reset() {
  integral_.setZero();
  started_ = false;
}

void SlidingRobot::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  ref_.evaluate(t, qa_, qda_, qdda_);
  e_ = qa_ - q;     // q̃
  ed_ = qda_ - qd;  // q̃̇
  const double l = g_.lambda;
  if (started_) integral_ += (t - t_prev_) * e_;
  else s0_ = ed_ + 2 * l * e_;  // q̃̇(0) + 2λq̃(0), so that s(0) = 0
  started_ = true;
  t_prev_ = t;
  s_ = ed_ + 2 * l * e_ + l * l * integral_ - s0_;  // (5.162c)
  for (Eigen::Index i = 0; i < s_.size(); ++i)
    u_[i] = G_[i] * (qdda_[i] + 2 * l * ed_[i] + l * l * e_[i] + g_.k[i] * saturation(s_[i], g_.phi[i]));  // (5.162a,b)
  crba<double>(model_, q, ws_, H_, terms_);
  nonLinearEffects<double>(model_, q, qd, ws_, h_, terms_);
  tau.noalias() = H_ * u_;  // (5.158)
  tau += h_;
}

std::vector<std::string> SlidingRobot::signalNames() const {
  return indexedNames("s", s_.size());
}

Rmac::Rmac(const Robot& model, TaskSpace task, Reference reference, double k1, double k2, DynamicsOptions terms)
    : model_(model), task_(std::move(task)), ref_(std::move(reference)), k1_(k1), k2_(k2), terms_(terms), kin_(model), ws_(model) {
  const int n = model_.dof(), m = task_.dim();
  if (m != n) throwBadInput("Rmac: J^-1 needs as many task rows as joints (" + std::to_string(n) + "), got " + std::to_string(m));
  requireReferenceDim(ref_.dim(), m, "Rmac", "task rows");
  if (!(k1 > 0) || !(k2 > 0) || !std::isfinite(k1 + k2)) throwBadInput("Rmac: k1 and k2 must be > 0 (5.173)");
  xa_ = xda_ = xdda_ = rhs_ = VecX::Zero(m);
  qdd_ = VecX::Zero(n);
  lu_ = Eigen::PartialPivLU<MatX>(n);
}

void Rmac::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  ref_.evaluate(t, xa_, xda_, xdda_);
  for (int i = 0; i < task_.dim(); ++i)
    if (task_.rows[static_cast<std::size_t>(i)] >= 3) xda_[i] = xdda_[i] = 0;  // fixed orientation
  evaluateTask(model_, task_, kin_, q, qd, xa_, st_);
  const Vec6 jdqd = jacobianDotTimesQdot<double>(model_, q, qd, JacobianFrame::World);  // J̇q̇ (2.102)
  for (int i = 0; i < task_.dim(); ++i)
    rhs_[i] = xdda_[i] + k1_ * xda_[i] + k2_ * st_.e[i] - jdqd[task_.rows[static_cast<std::size_t>(i)]];
  lu_.compute(st_.J);
  qdd_ = lu_.solve(rhs_);
  qdd_ -= k1_ * qd;  // (5.175)
  rnea<double>(model_, q, qd, qdd_, ws_, tau, terms_);  // (5.176)
}

}  // namespace trajkit

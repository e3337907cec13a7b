#include "trajkit/control/slotine_li.hpp"

#include <algorithm>
#include <cmath>

#include "trajkit/control/gain_checks.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/regressor.hpp"

namespace trajkit {
void slotineLiRegressor(const Robot& robot, const VecX& q, const VecX& qd, const VecX& zd, const VecX& zdd,
                        DynamicsWorkspace& ws, RegressorScratch& scratch, MatX& Y, const DynamicsOptions& terms) {
  DynamicsOptions inertial = terms, quadratic = terms;
  inertial.friction = quadratic.friction = false;
  quadratic.gravity = false;
  if (scratch.zero.size() != q.size()) scratch.zero = VecX::Zero(q.size());
  regressor<double>(robot, q, scratch.zero, zdd, ws, Y, inertial);  // H z̈ + g
  scratch.v = qd + zd;
  regressor<double>(robot, q, scratch.v, scratch.zero, ws, scratch.Y, quadratic);  // c(q̇ + ż)
  Y += 0.25 * scratch.Y;
  scratch.v = qd - zd;
  regressor<double>(robot, q, scratch.v, scratch.zero, ws, scratch.Y, quadratic);  // c(q̇ − ż)
  Y -= 0.25 * scratch.Y;
}

SlotineLiJoint::SlotineLiJoint(const Robot& model, Reference reference, SlotineLiGains gains, DynamicsOptions terms)
    : model_(model), ref_(std::move(reference)), g_(std::move(gains)), terms_(terms), ws_(model) {
  const int n = model_.dof();
  const int p = parameterCount(model_);
  requireReferenceDim(ref_.dim(), n, "SlotineLiJoint", "joints");
  requireGainVector(g_.Lambda, n, "SlotineLiJoint", "Lambda", false);
  requireGainVector(g_.KP, n, "SlotineLiJoint", "KP", true);
  requireGainVector(g_.KD, n, "SlotineLiJoint", "KD", false);
  requireGainVector(g_.Gamma, p, "SlotineLiJoint", "Gamma", false);
  requireGainVector(g_.k, n, "SlotineLiJoint", "k", true, true);
  requireGainVector(g_.phi, n, "SlotineLiJoint", "phi", true, true);
  if (g_.dead_zone && g_.phi.size() == 0) throwBadInput("SlotineLiJoint: the dead zone needs the layer widths phi");
  theta0_ = dynamicParameters(model_);
  theta_ = theta0_;
  rate_ = VecX::Zero(p);
  Y_ = MatX::Zero(n, p);
  qa_ = qda_ = qdda_ = e_ = integral_ = qdr_ = qddr_ = s_ = sD_ = VecX::Zero(n);
}

void SlotineLiJoint::reset() {
  theta_ = theta0_;
  rate_.setZero();
  integral_.setZero();
  started_ = false;
}

void SlotineLiJoint::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  ref_.evaluate(t, qa_, qda_, qdda_);
  e_ = qa_ - q;
  if (started_) {
    const double dt = t - t_prev_;
    integral_ += dt * e_;     // q_r − q = ∫(q_a − q) dt scaled by Λ below   (7.38a)
    theta_ += dt * rate_;     // (7.39), explicit Euler at the control rate
  }
  started_ = true;
  t_prev_ = t;
  qdr_ = qda_ + g_.Lambda.cwiseProduct(e_);            // (7.38b)
  qddr_ = qdda_ + g_.Lambda.cwiseProduct(qda_ - qd);   // (7.38c)
  s_ = qdr_ - qd;                                       // (7.26)
  slotineLiRegressor(model_, q, qd, qdr_, qddr_, ws_, scratch_, Y_, terms_);
  tau.noalias() = Y_ * theta_;                                                        // Ĥq̈_r + Ĉq̇_r + D̂
  tau += g_.KP.cwiseProduct(g_.Lambda.cwiseProduct(integral_)) + g_.KD.cwiseProduct(s_);  // (7.38d)
  sD_ = s_;
  const int n = model_.dof();
  for (int i = 0; i < n; ++i) {
    const double phi = g_.phi.size() ? g_.phi[i] : 0.0;
    if (g_.k.size()) {
      const double sw = phi > 0 ? std::clamp(s_[i] / phi, -1.0, 1.0) : (s_[i] > 0) - (s_[i] < 0);  // (5.133)
      tau[i] += g_.k[i] * sw;  // (7.42b)
    }
    if (g_.dead_zone && std::abs(s_[i]) <= phi) sD_[i] = 0;  // (7.46): adaptation frozen in the layer
  }
  rate_.noalias() = Y_.transpose() * sD_;  // (7.39) Γ⁻¹ Yᵀ s
  rate_.array() /= g_.Gamma.array();
}

std::vector<std::string> SlotineLiJoint::signalNames() const {
  std::vector<std::string> names = indexedNames("s", model_.dof());
  for (const std::string& s : indexedNames("int_e", model_.dof())) names.push_back(s);
  for (const std::string& s : indexedNames("theta", theta_.size())) names.push_back(s);
  return names;
}

void SlotineLiJoint::signals(VecX& out) const {
  const Eigen::Index n = s_.size();
  out.resize(2 * n + theta_.size());
  out << s_, integral_, theta_;
}

}  // namespace trajkit

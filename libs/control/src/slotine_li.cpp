#include "trajkit/control/slotine_li.hpp"

#include <algorithm>
#include <cmath>
#include <string>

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

void requireSlotineLiGains(const SlotineLiGains& g, int n, int p, const char* who) {
  requireGainVector(g.KD, n, who, "KD", false);
  requireGainVector(g.Gamma, p, who, "Gamma", false);
  requireGainVector(g.k, n, who, "k", true, true);
  requireGainVector(g.phi, n, who, "phi", true, true);
  if (g.dead_zone && g.phi.size() == 0) throwBadInput(std::string(who) + ": the dead zone needs the layer widths phi");
}

void slotineLiLaw(const MatX& Y, const VecX& theta, const VecX& s, const VecX& p, const SlotineLiGains& g,
                  VecX& tau, VecX& sD, VecX& rate) {
  tau.noalias() = Y * theta;              // Ĥq̈_r + Ĉq̇_r + D̂
  tau += p + g.KD.cwiseProduct(s);        // (7.38d) / (7.50c)
  sD = s;
  const Eigen::Index n = s.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double phi = g.phi.size() ? g.phi[i] : 0.0;
    if (g.k.size()) {
      const double sw = phi > 0 ? std::clamp(s[i] / phi, -1.0, 1.0) : (s[i] > 0) - (s[i] < 0);  // (5.133)
      tau[i] += g.k[i] * sw;  // (7.42b)
    }
    if (g.dead_zone && std::abs(s[i]) <= phi) sD[i] = 0;  // (7.46): adaptation frozen in the layer
  }
  rate.noalias() = Y.transpose() * sD;  // (7.39) Γ⁻¹ Yᵀ s
  rate.array() /= g.Gamma.array();
}

SlotineLiJoint::SlotineLiJoint(const Robot& model, Reference reference, SlotineLiGains gains, DynamicsOptions terms)
    : model_(model), ref_(std::move(reference)), g_(std::move(gains)), terms_(terms), ws_(model) {
  const int n = model_.dof();
  const int p = parameterCount(model_);
  requireReferenceDim(ref_.dim(), n, "SlotineLiJoint", "joints");
  requireGainVector(g_.Lambda, n, "SlotineLiJoint", "Lambda", false);
  requireGainVector(g_.KP, n, "SlotineLiJoint", "KP", true);
  requireSlotineLiGains(g_, n, p, "SlotineLiJoint");
  theta0_ = dynamicParameters(model_);
  theta_ = theta0_;
  rate_ = VecX::Zero(p);
  Y_ = MatX::Zero(n, p);
  qa_ = qda_ = qdda_ = e_ = integral_ = qdr_ = qddr_ = s_ = sD_ = p_ = VecX::Zero(n);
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
  p_ = g_.KP.cwiseProduct(g_.Lambda.cwiseProduct(integral_));  // K_P(q_r − q)
  slotineLiLaw(Y_, theta_, s_, p_, g_, tau, sD_, rate_);        // (7.38d), (7.39)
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

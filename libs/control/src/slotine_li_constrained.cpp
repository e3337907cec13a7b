#include "trajkit/control/slotine_li_constrained.hpp"

#include <string>

#include "trajkit/control/gain_checks.hpp"
#include "trajkit/control/slotine_li_cartesian.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/regressor.hpp"

namespace trajkit {

SlotineLiConstrained::SlotineLiConstrained(const Robot& model, TaskSpace task, Reference reference,
                                           SlotineLiConstrainedGains gains, std::vector<ContactPlane> environment,
                                           DynamicsOptions terms)
    : model_(model), task_(std::move(task)), ref_(std::move(reference)), g_(std::move(gains)),
      env_(std::move(environment)), terms_(terms), kin_(model), ws_(model), jd_data_(model) {
  const char* who = "SlotineLiConstrained";
  const int n = model_.dof(), m = task_.dim(), p = parameterCount(model_);
  if (m != n)
    throwBadInput(std::string(who) + ": J^-1 needs as many task rows as joints (" + std::to_string(n) + "), got " +
                  std::to_string(m));
  for (int r : task_.rows)
    if (r < 0 || r > 5) throwBadInput(std::string(who) + ": task rows must be in 0..5");
  validate(env_);
  requireReferenceDim(ref_.dim(), m, who, "task rows");
  if (g_.S.size() != m) throwBadInput(std::string(who) + ": S needs " + std::to_string(m) + " entries");
  for (int i = 0; i < m; ++i)
    if (g_.S[i] != 0 && g_.S[i] != 1) throwBadInput(std::string(who) + ": S entries must be 0 (force) or 1 (position)");
  if (g_.KP.size() == 0) g_.KP = VecX::Zero(m);
  requireGainVector(g_.Lambda, m, who, "Lambda", false);
  requireGainVector(g_.KP, m, who, "KP", true);
  requireGainVector(g_.KD, m, who, "KD", false);
  requireGainVector(g_.Gamma, p, who, "Gamma", false);
  requireGainVector(g_.KPF, m, who, "KPF", true);
  requireGainVector(g_.Kvf, m, who, "Kvf", true);
  if (g_.F_a.size() != m || !g_.F_a.allFinite())
    throwBadInput(std::string(who) + ": F_a needs " + std::to_string(m) + " finite entries");
  theta0_ = dynamicParameters(model_);
  theta_ = theta0_;
  rate_ = VecX::Zero(p);
  Y_ = MatX::Zero(n, p);
  Jdot_ = MatX::Zero(m, n);
  Jd_ = Mat6X::Zero(6, n);
  lu_ = Eigen::PartialPivLU<MatX>(n);
  qdr_ = qddr_ = sq_ = tmp_ = VecX::Zero(n);
  xa_ = xda_ = xdda_ = xdr_ = xddr_ = integral_ = F_ = Fc_ = sx_ = VecX::Zero(m);
}

void SlotineLiConstrained::reset() {
  theta_ = theta0_;
  rate_.setZero();
  integral_.setZero();
  started_ = false;
}

void SlotineLiConstrained::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  const int m = task_.dim();
  ref_.evaluate(t, xa_, xda_, xdda_);
  for (int i = 0; i < m; ++i)
    if (task_.rows[static_cast<std::size_t>(i)] >= 3) xda_[i] = xdda_[i] = 0;  // fixed orientation R_a
  evaluateTask(model_, task_, kin_, q, qd, xa_, st_);
  if (started_) {
    const double dt = t - t_prev_;
    theta_ += dt * rate_;         // (7.62), explicit Euler at the control rate
    integral_ += dt * st_.e;      // ∫(x_a − x) of (7.61a)
  }
  started_ = true;
  t_prev_ = t;
  for (int i = 0; i < m; ++i) {
    const double s = g_.S[i], l = g_.Lambda[i];
    xdr_[i] = s * (xda_[i] + l * st_.e[i]);              // (7.61b); 0 in the force rows (7.58)
    xddr_[i] = s * (xdda_[i] + l * (xda_[i] - st_.xd[i]));  // (7.61c)
  }
  tcpJacobianDot(model_, q, qd, jd_data_, Jd_);
  for (int i = 0; i < m; ++i) Jdot_.row(i) = Jd_.row(task_.rows[static_cast<std::size_t>(i)]);
  lu_.compute(st_.J);
  qdr_ = lu_.solve(xdr_);          // q̇_r = J⁻¹ẋ_r
  tmp_.noalias() = Jdot_ * qdr_;
  xddr_ -= tmp_;
  qddr_ = lu_.solve(xddr_);        // q̈_r = J⁻¹(ẍ_r − J̇q̇_r)
  xddr_ += tmp_;
  slotineLiRegressor(model_, q, qd, qdr_, qddr_, ws_, scratch_, Y_, terms_);
  tau.noalias() = Y_ * theta_;     // Jᵀ(Ĥ*ẍ_r + Ĉ*ẋ_r + D̂*)
  sensedForce(model_, task_, env_, kin_, q, qd, F_);
  for (int i = 0; i < m; ++i) {
    if (g_.S[i] == 1) {
      sx_[i] = xdr_[i] - st_.xd[i];
      Fc_[i] = g_.KP[i] * (st_.e[i] + g_.Lambda[i] * integral_[i]) + g_.KD[i] * sx_[i];  // (7.61d), x_r − x by (7.61a)
    } else {
      sx_[i] = 0;
      Fc_[i] = g_.F_a[i] + g_.KPF[i] * (g_.F_a[i] - F_[i]) - g_.Kvf[i] * st_.xd[i];       // (7.63)
    }
  }
  tau.noalias() += st_.J.transpose() * Fc_;  // (7.66)
  sq_ = lu_.solve(sx_);                      // J⁻¹S(ẋ_r − ẋ)
  rate_.noalias() = Y_.transpose() * sq_;
  rate_.array() /= g_.Gamma.array();         // (7.62)
}

std::vector<std::string> SlotineLiConstrained::signalNames() const {
  std::vector<std::string> names = indexedNames("F", task_.dim());
  for (const std::string& s : indexedNames("theta", theta_.size())) names.push_back(s);
  return names;
}

void SlotineLiConstrained::signals(VecX& out) const {
  out.resize(F_.size() + theta_.size());
  out << F_, theta_;
}

}  // namespace trajkit

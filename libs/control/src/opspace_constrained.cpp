#include "trajkit/control/opspace_constrained.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "trajkit/control/gain_checks.hpp"
#include "trajkit/core/error.hpp"

namespace trajkit {

OpspaceConstrained::OpspaceConstrained(const Robot& model, TaskSpace task, Reference reference, OpspaceMotionGains gains,
                                       OpspaceForceGains force, std::vector<ContactPlane> environment,
                                       OpspaceSingularRegion singular, DynamicsOptions terms)
    : law_(model, std::move(task), std::move(reference), std::move(gains), singular, terms, "OpspaceConstrained"),
      f_(std::move(force)), env_(std::move(environment)), kin_(model) {
  const int m = law_.task().dim(), n = model.dof();
  if (m != n)
    throwBadInput("OpspaceConstrained: the non-redundant method needs as many task rows as joints (" + std::to_string(n) +
                  "), got " + std::to_string(m));
  validate(env_);
  if (f_.S.rows() != m || f_.S.cols() != m) throwBadInput("OpspaceConstrained: S must be m x m over the task rows");
  if (!f_.S.allFinite() || (f_.S - f_.S.transpose()).norm() > 1e-9 || (f_.S * f_.S - f_.S).norm() > 1e-9)
    throwBadInput("OpspaceConstrained: S must be a symmetric projector (S = S^T = S^2, (6.78))");
  St_ = MatX::Identity(m, m) - f_.S;
  requireGainVector(f_.Kvf, m, "OpspaceConstrained", "Kvf", true);
  requireGainVector(f_.KPF, m, "OpspaceConstrained", "KPF", true);
  requireGainVector(f_.KIF, m, "OpspaceConstrained", "KIF", true);
  if (f_.lim.size() == 0) f_.lim = VecX::Constant(m, std::numeric_limits<double>::infinity());
  requireGainVector(f_.lim, m, "OpspaceConstrained", "lim", false);
  if (f_.F_a.size() != m || !f_.F_a.allFinite()) throwBadInput("OpspaceConstrained: F_a needs one finite entry per task row");
  if (!(f_.impact_duration >= 0) || !std::isfinite(f_.impact_duration))
    throwBadInput("OpspaceConstrained: impact_duration must be >= 0");
  F_ = eF_ = iF_ = a_ = b_ = csill_ = aktiv_ = VecX::Zero(m);
}

void OpspaceConstrained::reset() {
  law_.reset();
  iF_.setZero();
  contact_ = impact_ = false;
}

void OpspaceConstrained::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  law_.evaluate(t, q, qd);
  sensedForce(law_.model(), law_.task(), env_, kin_, q, qd, F_);
  const int m = law_.task().dim();
  const bool touching = (St_ * F_).norm() > 0;  // a force in the force-controlled directions
  if (touching && !contact_) {
    contact_ = true;
    t_contact_ = t;
  }
  impact_ = contact_ && t - t_contact_ < f_.impact_duration;  // the impact transient (§3.6.3)
  const VecX& Fm = law_.motionCommand();
  const TaskState& st = law_.state();
  for (int i = 0; i < m; ++i) {
    eF_[i] = f_.F_a[i] - F_[i];
    if (!impact_) iF_[i] += law_.dt() * std::clamp(eF_[i], -f_.lim[i], f_.lim[i]);
    csill_[i] = -f_.Kvf[i] * st.xd[i];                                                 // (6.99)
    aktiv_[i] = impact_ ? 0.0 : f_.F_a[i] + f_.KPF[i] * eF_[i] + f_.KIF[i] * iF_[i];  // (6.100)
  }
  a_.noalias() = f_.S * Fm;
  a_.noalias() += St_ * csill_;   // S F*_mozg + S̃ F*_csill
  b_.noalias() = St_ * aktiv_;    // S̃ F*_aktiv
  law_.torque(qd, a_, b_, 0.0, tau);  // (6.101)
}

std::vector<std::string> OpspaceConstrained::signalNames() const {
  std::vector<std::string> names = indexedNames("F", law_.task().dim());
  for (std::string& s : OpspaceLaw::signalNames()) names.push_back(std::move(s));
  names.emplace_back("impact");
  return names;
}

void OpspaceConstrained::signals(VecX& out) const {
  const Eigen::Index m = F_.size();
  out.resize(m + 4);
  out.head(m) = F_;
  law_.writeSignals(out.segment(m, 3));
  out(m + 3) = impact_ ? 1.0 : 0.0;
}

}  // namespace trajkit

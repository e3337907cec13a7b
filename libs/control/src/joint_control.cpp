#include "trajkit/control/joint_control.hpp"

#include <cmath>
#include <string>

#include "trajkit/control/gain_checks.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/rnea.hpp"

namespace trajkit {
PidPolynomialGains pidFromPoles(double a, double b) {
  if (!(a > 0) || !(b > 0)) throwBadInput("pidFromPoles: the poles a, b must be > 0");
  return {a + 2 * b, 2 * a * b + b * b, a * b * b};  // (5.94)
}

bool pidStable(double kD, double kP, double kI) {
  if (kI == 0) return kD > 0 && kP > 0;
  return kD > 0 && kI > 0 && kD * kP > kI;  // Routh on (5.93)
}

ComputedTorque::ComputedTorque(const Robot& model, Reference reference, VecX kP, VecX kD, VecX kI,
                               double model_period, DynamicsOptions terms)
    : model_(model), ref_(std::move(reference)), kP_(std::move(kP)), kD_(std::move(kD)), kI_(std::move(kI)),
      model_stage_(model_period), terms_(terms), ws_(model) {
  const int n = model_.dof();
  requireReferenceDim(ref_.dim(), n, "ComputedTorque", "joints");
  requireGainVector(kP_, n, "ComputedTorque", "KP", false);
  requireGainVector(kD_, n, "ComputedTorque", "KD", false);
  requireGainVector(kI_, n, "ComputedTorque", "KI", true);
  for (int i = 0; i < n; ++i)
    if (!pidStable(kD_[i], kP_[i], kI_[i]))
      throwBadInput("ComputedTorque: joint " + std::to_string(i + 1) +
                    " violates the Routh condition KD*KP > KI of s^3 + KD s^2 + KP s + KI (5.93)");
  H_ = DoubleBuffer<MatX>(MatX::Zero(n, n));
  h_ = DoubleBuffer<VecX>(VecX::Zero(n));
  qa_ = qda_ = qdda_ = e_ = integral_ = u_ = VecX::Zero(n);
}

void ComputedTorque::reset() {
  integral_.setZero();
  model_stage_.reset();
  started_ = false;
}

void ComputedTorque::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  ref_.evaluate(t, qa_, qda_, qdda_);
  e_ = qa_ - q;
  if (started_) integral_ += (t - t_prev_) * e_;  // rectangle rule at the control rate
  started_ = true;
  t_prev_ = t;
  if (model_stage_.due(t)) {  // model stage (RT-8): Ĥ, ĥ at the measured state
    crba<double>(model_, q, ws_, H_.back(), terms_);
    nonLinearEffects<double>(model_, q, qd, ws_, h_.back(), terms_);
    H_.publish();
    h_.publish();
  }
  // Torque stage: multiply-add only.
  u_ = qdda_ + kP_.cwiseProduct(e_) + kI_.cwiseProduct(integral_) + kD_.cwiseProduct(qda_ - qd);  // (5.91)
  tau.noalias() = H_.front() * u_;  // (5.89)
  tau += h_.front();
}

JointPid::JointPid(const Robot& model, Reference reference, VecX a, VecX b, VecX c, bool gravity_feedforward)
    : model_(model), ref_(std::move(reference)), a_(std::move(a)), b_(std::move(b)), c_(std::move(c)),
      gravity_(gravity_feedforward), ws_(model) {
  const int n = model_.dof();
  requireReferenceDim(ref_.dim(), n, "JointPid", "joints");
  requireGainVector(a_, n, "JointPid", "KP", false);
  requireGainVector(b_, n, "JointPid", "KI", true);
  requireGainVector(c_, n, "JointPid", "KD", false);
  qa_ = qda_ = qdda_ = e_ = integral_ = g_ = VecX::Zero(n);
}

void JointPid::reset() {
  integral_.setZero();
  started_ = false;
}

void JointPid::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  ref_.evaluate(t, qa_, qda_, qdda_);
  e_ = qa_ - q;
  if (started_) integral_ += (t - t_prev_) * e_;
  started_ = true;
  t_prev_ = t;
  tau = a_.cwiseProduct(e_) + b_.cwiseProduct(integral_) + c_.cwiseProduct(qda_ - qd);  // (5.59)
  if (gravity_) {
    computeGravity<double>(model_, q, ws_, g_);  // (5.61)
    tau += g_;
  }
}

double arimotoRuleAlpha(const VecX& a, const VecX& b, const VecX& c, double lambda_max_H) {
  const double cmin = c.minCoeff();
  if (!(cmin > 0) || !(lambda_max_H > 0)) return 0;
  const double alpha = cmin / (2 * lambda_max_H + cmin);
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (!(a[i] > c[i]) || !(b[i] > 0) || !(b[i] < alpha * (a[i] - c[i]) / 2)) return 0;
  return alpha;
}

}  // namespace trajkit

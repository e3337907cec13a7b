// Timing rules: τ (4.18)/(4.41)/(4.44)/(4.55)/(4.87) and segment times (4.19)/(4.56)/(4.88).
#include "trajkit/planning/timing.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "trajkit/core/error.hpp"

namespace trajkit {
namespace {

bool positiveFinite(double x) { return std::isfinite(x) && x > 0; }

void checkPositive(double x, const std::string& name) {
  if (!positiveFinite(x))
    throwBadInput(name + " must be positive and finite, got " + std::to_string(x), {"", 0, 0, name});
}

void checkTau(double tau) { checkPositive(tau, "tau"); }

}  // namespace

double tauFactor(BlendKind kind) {
  // [FIX-E3]: factor 1 for the parabolic blend (4.18), 3/2 for the quartic blend (4.41).
  return kind == BlendKind::Parabolic ? 1.0 : 1.5;
}

double tauScalar(double velocityMax, double accelerationMax, BlendKind kind) {
  checkPositive(velocityMax, "velocity limit");
  checkPositive(accelerationMax, "acceleration limit");
  return tauFactor(kind) * velocityMax / accelerationMax;  // (4.18) / (4.41)
}

double tauJoint(const VecX& qdMax, const VecX& qddMax, BlendKind kind,
                std::optional<double> factorOverride) {
  if (qdMax.size() == 0 || qdMax.size() != qddMax.size())
    throwBadInput("qd_max and qdd_max must be non-empty and of equal length (got " +
                  std::to_string(qdMax.size()) + " and " + std::to_string(qddMax.size()) + ")");
  double ratio = 0;
  for (Eigen::Index i = 0; i < qdMax.size(); ++i) {
    checkPositive(qdMax[i], "qd_max[" + std::to_string(i) + "]");
    checkPositive(qddMax[i], "qdd_max[" + std::to_string(i) + "]");
    ratio = std::max(ratio, qdMax[i] / qddMax[i]);
  }
  double factor = tauFactor(kind);
  if (factorOverride) {
    checkPositive(*factorOverride, "tau_factor");
    factor = *factorOverride;
  }
  return factor * ratio;  // (4.44) [FIX-E3]
}

double tauCartesian(double vMax, double aMax, double wMax, double eMax, BlendKind kind) {
  checkPositive(vMax, "v_max");
  checkPositive(aMax, "a_max");
  checkPositive(wMax, "w_max");
  checkPositive(eMax, "e_max");
  return tauFactor(kind) * std::max(vMax / aMax, wMax / eMax);  // (4.55) / (4.87)
}

double segmentTimeScalar(double B, double C, double velocityMax, double tau, double Tmin) {
  checkPositive(velocityMax, "velocity limit");
  checkTau(tau);
  return std::max({std::abs(C - B) / velocityMax, 2 * tau, Tmin});  // (4.19), §4.4 rule
}

double segmentTimeJoint(const VecX& qB, const VecX& qC, const VecX& qdMax, double tau,
                        double Tmin, int* criticalJoint) {
  if (qB.size() != qC.size() || qB.size() != qdMax.size())
    throwBadInput("segmentTimeJoint: q_B, q_C and qd_max must have equal length");
  checkTau(tau);
  double T = 0;
  int critical = -1;
  for (Eigen::Index i = 0; i < qB.size(); ++i) {
    checkPositive(qdMax[i], "qd_max[" + std::to_string(i) + "]");
    const double Ti = std::abs(qC[i] - qB[i]) / qdMax[i];  // T_i := |q_Ci − q_Bi|/q′_i,max
    if (Ti > T) {
      T = Ti;
      critical = static_cast<int>(i);
    }
  }
  if (2 * tau >= T) critical = -1;
  if (Tmin > std::max(T, 2 * tau)) critical = -1;
  if (criticalJoint) *criticalJoint = critical;
  return std::max({T, 2 * tau, Tmin});  // T := max{max_i T_i, 2τ} (§4.4.1 step 1), S2.5 T_min
}

double segmentTimeCartesian(double distance, double angle, double vMax, double wMax, double tau,
                            double Tmin) {
  checkPositive(vMax, "v_max");
  checkPositive(wMax, "w_max");
  checkTau(tau);
  // (4.56)/(4.69)/(4.88) with the norm (E5) and the distance instead of |v_CB| (E7)
  return std::max({std::abs(distance) / vMax, std::abs(angle) / wMax, 2 * tau, Tmin});
}

}  // namespace trajkit

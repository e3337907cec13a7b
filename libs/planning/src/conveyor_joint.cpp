// §4.4.2 joint-space planning with a moving conveyor (spec/30 §S5.3), corrected step 1′
// [FIX-E4] by default, the book's literal step 1 as ConveyorJointPolicy::Book.
#include "trajkit/planning/conveyor_joint.hpp"

#include <algorithm>
#include <cmath>

#include "trajkit/core/error.hpp"
#include "trajkit/planning/joint_planner.hpp"
#include "trajkit/planning/timing.hpp"

namespace trajkit {
namespace {

std::string viaName(const ConveyorJointInput& in, int i) {
  std::string s = "via point " + std::to_string(i);
  if (i >= 0 && i < static_cast<int>(in.labels.size()) && !in.labels[i].empty())
    s += " ('" + in.labels[i] + "')";
  return s;
}

void validate(const ConveyorJointInput& in) {
  const auto n = in.q_start.size();
  if (n == 0) throwBadInput("q_start is empty", {"", 0, 0, "q_start"});
  if (!in.q_start.allFinite()) throwBadInput("q_start is not finite", {"", 0, 0, "q_start"});
  if (in.via_count <= 0) throwBadInput("no via points: need at least the final point", {"", 0, 0, "via"});
  if (!in.goal) throwBadInput("conveyor planner: no goal (IK) function given");
  if (!in.conveyor) throwBadInput("conveyor planner: no conveyor signal given", {"", 0, 0, "conveyor"});
  if (!in.labels.empty() && static_cast<int>(in.labels.size()) != in.via_count)
    throwBadInput("labels must be empty or one per via point");
  if (!in.exact.empty() && static_cast<int>(in.exact.size()) != in.via_count)
    throwBadInput("exact must be empty or one flag per via point");
  checkJointLimits(in.qd_max, in.qdd_max, static_cast<int>(n));
  if (in.tau && !(std::isfinite(*in.tau) && *in.tau > 0))
    throwBadInput("tau must be positive", {"", 0, 0, "tau"});
  if (!(in.velocity_derating > 0 && in.velocity_derating <= 1))
    throwBadInput("velocity_derating must be in (0, 1]", {"", 0, 0, "velocity_derating"});
  if (in.estimator.window < 2 || !(in.estimator.dt > 0))
    throwBadInput("conveyor estimator needs window >= 2 and dt > 0", {"", 0, 0, "estimator"});
  if (!(in.k_epsilon >= 0)) throwBadInput("k_epsilon must be >= 0");
  if (in.check_velocity && !(in.check_dt > 0)) throwBadInput("check_dt must be positive");
}

VecX callGoal(const ConveyorJointInput& in, int via, double s, const VecX& seed) {
  VecX q = in.goal(via, s, seed);
  if (q.size() != in.q_start.size() || !q.allFinite())
    throwNumerical("conveyor planner: no valid joint goal for " + viaName(in, via) +
                   " at conveyor travel s = " + std::to_string(s) +
                   " (inverse kinematics failed or returned the wrong size)",
                   {"", 0, 0, "via[" + std::to_string(via) + "]"});
  return q;
}

}  // namespace

ConveyorJointPlan planConveyorJoint(const ConveyorJointInput& in) {
  validate(in);
  const int n = static_cast<int>(in.q_start.size());
  ConveyorJointPlan out;
  out.tau = in.tau ? *in.tau : tauJoint(in.qd_max, in.qdd_max, in.blend, in.tau_factor);  // (4.44)
  const double tau = out.tau;
  const VecX qdPlan = in.qd_max * in.velocity_derating;  // §S5.3 [BOOK]: formally reduced q′max

  // ṡ_est at the replanning instant: backward difference over the last window samples.
  const double h = (in.estimator.window - 1) * in.estimator.dt;
  auto travel = [&](double t) {
    const double s = in.conveyor(t).s;
    if (!std::isfinite(s)) throwNumerical("conveyor signal is not finite at t = " + std::to_string(t));
    return s;
  };
  auto sdEstimate = [&](double t3) { return (travel(t3) - travel(t3 - h)) / h; };

  std::vector<std::pair<int, bool>> goals;  // (via, is stop copy)
  for (int i = 0; i < in.via_count; ++i) {
    goals.push_back({i, false});
    const bool exact = !in.exact.empty() && in.exact[i];
    if (exact || i + 1 == in.via_count) goals.push_back({i, true});  // (4.22), §S3.2
  }

  std::vector<TrajectorySegment> segs;
  // First segment: from rest, k_old := 0, s1_old := s(0), q_C := q(T−τ) := q_start.
  double t = 0;
  VecX qC = in.q_start, kOld = VecX::Zero(n);
  double s1Old = travel(0.0);
  VecX qCurrent = in.q_start;

  for (const auto& [via, duplicate] : goals) {
    (void)duplicate;  // a stop copy is planned like any unit: its goal is the same point
    ConveyorSegmentReport rep;
    rep.via_index = via;
    rep.start = t;
    const double s3 = travel(t);              // s3 := s(t), measured now
    const VecX qBprime = qCurrent;                   // q_B′ := q(t), includes the k-term
    const double sd = sdEstimate(t);
    const double sHat0 = s3 + sd * tau;              // ŝ0 := ŝ(0) = s3 + ṡ_est·τ
    VecX qB;
    if (in.policy == ConveyorJointPolicy::Corrected)
      qB = qC + kOld * (sHat0 - s1Old);              // step 1′ [FIX-E4]
    else
      qB = qC + kOld * (s3 - s1Old);                 // book step 1 (velocity jumps ≈ k_old·ṡ)
    const VecX qCn = callGoal(in, via, s3, qC);      // q_C := solve{COORD(s3)·POS·TOOL⁻¹}_D
    const double T = segmentTimeJoint(qB, qCn, qdPlan, tau);  // max{max_i |Δq_i|/q′_i, 2τ}
    const double s1 = s3;
    const double sHat2 = s3 + sd * (T + tau);        // ŝ2 := ŝ(T)
    VecX k = VecX::Zero(n), qCHat2 = qCn;
    if (std::abs(sHat2 - s1) >= in.k_epsilon && std::abs(sHat2 - s1) > 0) {
      qCHat2 = callGoal(in, via, sHat2, qCn);        // q_{C,ŝ2}
      k = (qCHat2 - qCn) / (sHat2 - s1);             // the secant dq/ds
    }                                                // else k := 0: reduces to §4.4.1
    qB -= k * (sHat0 - s1);                          // q_B := q_B − k(ŝ0 − s1)
    BlendSegmentX plan = BlendSegmentX::fromPoints(in.blend, qBprime, qB, qCn, tau, T);

    rep.s1 = s1;
    rep.s_hat0 = sHat0;
    rep.s_hat2 = sHat2;
    rep.sd_est = sd;
    rep.qBprime = qBprime;
    rep.qB = qB;
    rep.qC = qCn;
    rep.qC_hat2 = qCHat2;
    rep.k = k;
    rep.T = T;
    out.segments.push_back(rep);

    segs.push_back({t, plan, k, s1});
    t += T;
    // Step 2 at the next replanning instant: q = P(T−τ) + k(s(t) − s1).
    qCurrent = plan.pos(T - tau) + k * (travel(t) - s1);
    qC = qCn;
    kOld = k;
    s1Old = s1;
  }
  out.duration = t;
  out.trajectory = Trajectory(std::move(segs), in.conveyor);

  out.velocity_ratio = VecX::Zero(n);
  if (in.check_velocity) {
    // §S5.3 [IMPL]: the optional check that flags |q̇_i| > q′_{i,max} (T was planned for a
    // frozen conveyor).
    const long K = static_cast<long>(std::ceil(out.duration / in.check_dt));
    for (long j = 0; j <= K; ++j) {
      const double tj = std::min(j * in.check_dt, out.duration);
      const VecX qd = out.trajectory.velocity(tj);
      out.velocity_ratio = out.velocity_ratio.cwiseMax(qd.cwiseAbs().cwiseQuotient(in.qd_max));
    }
    out.velocity_limit_exceeded = (out.velocity_ratio.array() > 1 + 1e-9).any();
  }
  return out;
}

}  // namespace trajkit

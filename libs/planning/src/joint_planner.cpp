// §4.4.1 joint-space planner (spec/30 §S5.2): coordinated joints, universal τ, start and stop
// at rest (§S3.2), exact passage by duplication (4.22).
#include "trajkit/planning/joint_planner.hpp"

#include <algorithm>
#include <cmath>

#include "trajkit/core/format.hpp"
#include "trajkit/planning/timing.hpp"

namespace trajkit {
namespace {

/// Internal failure carrying the status; converted to Error or to a JointPlan.
struct PlanFailure {
  JointPlanStatus status;
  std::string message;
  int via;
  std::string key;
};

std::string viaName(const JointPlannerInput& in, int i) {
  std::string s = "via point " + std::to_string(i);
  if (i >= 0 && i < static_cast<int>(in.via.size()) && !in.via[i].label.empty())
    s += " ('" + in.via[i].label + "')";
  return s;
}

[[noreturn]] void fail(JointPlanStatus st, const std::string& msg, int via, std::string key) {
  throw PlanFailure{st, msg, via, std::move(key)};
}

/// One entry of the goal sequence: a via point, or the stop copy of an exact/final one.
struct Goal {
  int via;
  bool duplicate;
};

void validate(const JointPlannerInput& in) {
  const Eigen::Index n = in.q_start.size();
  if (n == 0) fail(JointPlanStatus::InvalidInput, "q_start is empty", -1, "q_start");
  if (!in.q_start.allFinite())
    fail(JointPlanStatus::InvalidInput, "q_start is not finite", -1, "q_start");
  if (in.via.empty())
    fail(JointPlanStatus::InvalidInput, "no via points: need at least the final point", -1, "via");
  try {
    checkJointLimits(in.qd_max, in.qdd_max, static_cast<int>(n));
  } catch (const Error& e) {
    fail(JointPlanStatus::InvalidInput, e.message(), -1, e.where().key);
  }
  if (in.tau && !(std::isfinite(*in.tau) && *in.tau > 0))
    fail(JointPlanStatus::InvalidInput, "tau must be positive, got " + formatNumber(*in.tau, 10), -1, "tau");
  if (in.tau_factor && !(std::isfinite(*in.tau_factor) && *in.tau_factor > 0))
    fail(JointPlanStatus::InvalidInput, "tau_factor must be positive", -1, "tau_factor");
  for (int i = 0; i < static_cast<int>(in.via.size()); ++i) {
    const JointViaPoint& v = in.via[i];
    const std::string key = "via[" + std::to_string(i) + "]";
    if (v.q.size() != n)
      fail(JointPlanStatus::InvalidInput,
           viaName(in, i) + " has " + std::to_string(v.q.size()) + " joints, expected " +
               std::to_string(n),
           i, key + ".q");
    if (!v.q.allFinite())
      fail(JointPlanStatus::InvalidInput, viaName(in, i) + " is not finite", i, key + ".q");
    if (!(std::isfinite(v.T_min) && v.T_min >= 0))
      fail(JointPlanStatus::InvalidInput, viaName(in, i) + ": T_min must be >= 0", i,
           key + ".T_min");
    if (v.duration && v.time)
      fail(JointPlanStatus::InvalidInput,
           viaName(in, i) + ": give either a duration or a time, not both", i, key + ".time");
    if (v.duration && !(std::isfinite(*v.duration) && *v.duration > 0))
      fail(JointPlanStatus::InvalidInput,
           viaName(in, i) + ": duration must be positive, got " + formatNumber(*v.duration, 10), i,
           key + ".duration");
    if (v.time && !std::isfinite(*v.time))
      fail(JointPlanStatus::InvalidInput, viaName(in, i) + ": time is not finite", i,
           key + ".time");
    if (v.duration && v.T_min > *v.duration)
      fail(JointPlanStatus::InvalidInput,
           viaName(in, i) + ": T_min exceeds the prescribed duration", i, key + ".T_min");
  }
}

JointPlan planOrThrowFailure(const JointPlannerInput& in) {
  validate(in);
  const int n = static_cast<int>(in.q_start.size());
  JointPlan out;
  out.tau = in.tau ? *in.tau : tauJoint(in.qd_max, in.qdd_max, in.blend, in.tau_factor);  // (4.44)
  const double tau = out.tau;

  std::vector<Goal> goals;
  for (int i = 0; i < static_cast<int>(in.via.size()); ++i) {
    goals.push_back({i, false});
    // (4.22) exact passage, and §S3.2: the final point is appended a second time.
    if (in.via[i].exact || i + 1 == static_cast<int>(in.via.size())) goals.push_back({i, true});
  }

  // §S3.2 first point: the virtual previous state is q_C := q(T−τ) := q_start.
  VecX qC = in.q_start;
  VecX qCurrent = in.q_start;  // q(T − τ) of the previous unit: the next q_B′
  double start = 0;            // absolute time of relative −τ
  double lastTime = 0;         // last user-visible passage time (for the order check)
  int prevVia = -1;
  std::vector<TrajectorySegment> segs;
  out.max_velocity = VecX::Zero(n);
  out.max_acceleration = VecX::Zero(n);

  for (const Goal& g : goals) {
    const JointViaPoint& v = in.via[g.via];
    const VecX qBprime = qCurrent;  // Step 1: q_B′ := q(T − τ)
    const VecX qB = qC;             //         q_B  := q_C
    const VecX qCn = v.q;           //         q_C  := next via point
    int critical = -1;
    double T = 2 * tau;  // the stop copy: C = B, T = max(0, 2τ) = 2τ (§S3.2 [DER])
    if (!g.duplicate) {
      const std::string key = "via[" + std::to_string(g.via) + "]";
      const double Trule = segmentTimeJoint(qB, qCn, in.qd_max, tau, 0.0, &critical);
      std::optional<double> prescribed;
      std::string what;
      if (v.duration) {
        prescribed = *v.duration;
        what = "duration";
      } else if (v.time) {
        // Nominal passage at B of this unit is `start` on the user's clock (start point: 0).
        if (!(*v.time > lastTime))
          fail(JointPlanStatus::TimesOutOfOrder,
               viaName(in, g.via) + ": time " + formatNumber(*v.time, 10) + " s is not after the " +
                   (prevVia < 0 ? std::string("start point's passage time ")
                                : viaName(in, prevVia) + "'s passage time ") +
                   formatNumber(lastTime, 10) + " s",
               g.via, key + ".time");
        prescribed = *v.time - start;
        what = "time";
      }
      if (prescribed) {
        if (*prescribed < Trule * (1 - 1e-12)) {
          std::string why;
          if (critical >= 0)
            why = "joint " + std::to_string(critical) + " needs " + formatNumber(Trule, 10) +
                  " s at qd_max = " + formatNumber(in.qd_max[critical], 10) + " (|dq| = " +
                  formatNumber(std::abs(qCn[critical] - qB[critical]), 10) + ")";
          else
            why = "a segment lasts at least 2*tau = " + formatNumber(2 * tau, 10) + " s";
          fail(JointPlanStatus::InfeasibleTiming,
               viaName(in, g.via) + ": prescribed " + what + " gives a segment of " +
                   formatNumber(*prescribed, 10) + " s, too short: " + why,
               g.via, key + "." + what);
        }
        T = *prescribed;
        critical = -1;
      } else {
        T = std::max(Trule, v.T_min);  // S2.5: T := max(book T, T_min)
        if (v.T_min > Trule) critical = -1;
      }
      if (v.time) lastTime = *v.time;
      else lastTime = start + T;
      prevVia = g.via;
    }  // the stop copy keeps lastTime: the next prescribed time is compared with the point

    // v_BB′ := (q_B − q_B′)/τ, v_CB := (q_C − q_B)/T, then the §4.2/§4.3 blend.
    BlendSegmentX plan = BlendSegmentX::fromPoints(in.blend, qBprime, qB, qCn, tau, T);
    VecX vmax = VecX::Zero(n), amax = VecX::Zero(n);
    accumulateSegmentMaxima(plan, vmax, amax);
    if (in.check_limits) {
      // Only reachable with a τ override: the rule τ of (4.44) keeps |q̈| ≤ q″max (T-J2).
      for (int i = 0; i < n; ++i) {
        if (amax[i] > in.qdd_max[i] * (1 + 1e-9)) {
          const std::string at = segs.empty() ? "the start point"
                                 : viaName(in, goals[segs.size() - 1].via);
          const int bVia = segs.empty() ? -1 : goals[segs.size() - 1].via;
          fail(JointPlanStatus::InfeasibleTiming,
               "blend at " + at + ": joint " + std::to_string(i) + " acceleration " +
                   formatNumber(amax[i], 10) + " exceeds qdd_max = " + formatNumber(in.qdd_max[i], 10) +
                   " (tau = " + formatNumber(tau, 10) + " s is too short)",
               bVia, "tau");
        }
        if (vmax[i] > in.qd_max[i] * (1 + 1e-9))
          fail(JointPlanStatus::InfeasibleTiming,
               viaName(in, g.via) + ": joint " + std::to_string(i) + " velocity " + formatNumber(vmax[i], 10) +
                   " exceeds qd_max = " + formatNumber(in.qd_max[i], 10),
               g.via, "via[" + std::to_string(g.via) + "]");
      }
    }
    out.max_velocity = out.max_velocity.cwiseMax(vmax);
    out.max_acceleration = out.max_acceleration.cwiseMax(amax);

    ViaPointReport rep;
    rep.via_index = segs.empty() ? -1 : goals[segs.size() - 1].via;
    rep.duplicate = segs.empty() ? false : goals[segs.size() - 1].duplicate;
    rep.nominal_time = start + tau;
    rep.deviation = plan.deviation();  // (4.20) / (4.43)
    rep.distance_nominal = rep.deviation.norm();
    rep.distance_min = minDistanceToVia(plan);
    out.via_reports.push_back(rep);
    out.segment_times.push_back(T);
    out.segment_starts.push_back(start);
    out.critical_joint.push_back(critical);
    out.segment_goal.push_back(g.via);
    out.segment_stops.push_back(g.duplicate);

    segs.push_back({start, plan, VecX(), 0.0});
    qCurrent = plan.pos(T - tau);  // the command at the next replanning instant
    qC = qCn;
    start += T;
  }
  out.duration = start;
  out.trajectory = Trajectory(std::move(segs));
  return out;
}

}  // namespace

const char* toString(JointPlanStatus status) {
  switch (status) {
    case JointPlanStatus::Ok: return "ok";
    case JointPlanStatus::InvalidInput: return "invalid input";
    case JointPlanStatus::TimesOutOfOrder: return "times out of order";
    case JointPlanStatus::InfeasibleTiming: return "infeasible timing";
  }
  return "?";
}

void checkJointLimits(const VecX& qdMax, const VecX& qddMax, int dof) {
  if (qdMax.size() != dof)
    throwBadInput("qd_max has " + std::to_string(qdMax.size()) + " entries, expected " +
                      std::to_string(dof),
                  {"", 0, 0, "qd_max"});
  if (qddMax.size() != dof)
    throwBadInput("qdd_max has " + std::to_string(qddMax.size()) + " entries, expected " +
                      std::to_string(dof),
                  {"", 0, 0, "qdd_max"});
  for (int i = 0; i < dof; ++i) {
    if (!(std::isfinite(qdMax[i]) && qdMax[i] > 0))
      throwBadInput("qd_max[" + std::to_string(i) + "] must be positive and finite, got " +
                        formatNumber(qdMax[i], 10),
                    {"", 0, 0, "qd_max[" + std::to_string(i) + "]"});
    if (!(std::isfinite(qddMax[i]) && qddMax[i] > 0))
      throwBadInput("qdd_max[" + std::to_string(i) + "] must be positive and finite, got " +
                        formatNumber(qddMax[i], 10),
                    {"", 0, 0, "qdd_max[" + std::to_string(i) + "]"});
  }
}

void accumulateSegmentMaxima(const BlendSegmentX& seg, VecX& vmax, VecX& amax) {
  // T-B5: y′ is monotone on the blend, constant v_CB after it, so max|y′| = max(|v_BB′|,|v_CB|).
  vmax = vmax.cwiseMax(seg.vBB.cwiseAbs().cwiseMax(seg.vCB.cwiseAbs()));
  // Parabolic: |a₀| = |Δv|/(2τ) (4.15); quartic: max at t = 0, |a₂| = (3/4)|Δv|/τ (4.40).
  const VecX dv = (seg.vCB - seg.vBB).cwiseAbs();
  const double c = seg.kind == BlendKind::Parabolic ? 0.5 : 0.75;
  amax = amax.cwiseMax(dv * (c / seg.tau));
}

double minDistanceToVia(const BlendSegmentX& seg) {
  auto dist = [&](double t) { return (seg.pos(t) - seg.B).norm(); };
  // Dense scan, then golden-section refinement around the best sample (the distance along a
  // blend is smooth with at most a few local minima; 64 cells resolve them).
  const int N = 64;
  const double a = -seg.tau, h = 2 * seg.tau / N;
  int best = 0;
  double bestD = dist(a);
  for (int k = 1; k <= N; ++k) {
    const double d = dist(a + k * h);
    if (d < bestD) {
      bestD = d;
      best = k;
    }
  }
  double lo = a + std::max(0, best - 1) * h, hi = a + std::min(N, best + 1) * h;
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = dist(x1), f2 = dist(x2);
  for (int it = 0; it < 100 && hi - lo > 1e-13 * std::max(1.0, seg.tau); ++it) {
    if (f1 < f2) {
      hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = dist(x1);
    } else {
      lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = dist(x2);
    }
  }
  return std::min({bestD, f1, f2});
}

JointPlan tryPlanJoint(const JointPlannerInput& input) {
  try {
    return planOrThrowFailure(input);
  } catch (const PlanFailure& f) {
    JointPlan out;
    out.status = f.status;
    out.message = f.message;
    out.failed_via = f.via;
    return out;
  } catch (const Error& e) {
    JointPlan out;
    out.status = JointPlanStatus::InvalidInput;
    out.message = e.message();
    return out;
  }
}

JointPlan planJoint(const JointPlannerInput& input) {
  try {
    return planOrThrowFailure(input);
  } catch (const PlanFailure& f) {
    SourceLocation where{"", 0, 0, f.key};
    if (f.status == JointPlanStatus::InfeasibleTiming) throwNumerical(f.message, where);
    throwBadInput(f.message, where);
  }
}

}  // namespace trajkit

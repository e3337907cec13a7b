#include "trajkit/planning/cartesian_planner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "trajkit/core/angle.hpp"
#include "trajkit/core/axis_angle.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/core/progress.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/inverse.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/kinematics/motion.hpp"
#include "trajkit/planning/timing.hpp"

namespace trajkit {

// ---------------------------------------------------------------------------------------------
// One segment

CartesianSegment::CartesianSegment(OrientationMode mode, BlendKind kind, const Frame& posBprime,
                                   const Frame& posB, const Frame& posC, double tau, double T)
    : tau_(tau), T_(T), posBp_(posBprime), posB_(posB), posC_(posC) {
  if (mode == OrientationMode::RotVecQuartic) kind = BlendKind::Quartic;  // (4.80) is quartic
  // (4.53) / (4.80): B′ := p_{B′C}, B := p_{BC}, C := p_{CC}, v from (4.78)
  position_ = BlendSegment<Vec3>::fromPoints(kind, posBprime.p, posB.p, posC.p, tau, T);
  orientation_ = OrientationSegment(mode, kind, posBprime.R, posB.R, posC.R, tau, T);
}

RelativeMotion CartesianSegment::relative(double t) const {
  RelativeMotion m;
  const OrientationSample o = orientation_.evaluate(t);
  m.pos = Frame(o.R, position_.pos(t));  // (4.57), (4.83)
  m.dp = position_.vel(t);
  m.ddp = position_.acc(t);
  m.omega = o.omega;
  m.epsilon = o.epsilon;
  return m;
}

double CartesianSegment::segmentTime(OrientationMode mode, const Frame& posBprime,
                                     const Frame& posB, const Frame& posC,
                                     const CartesianLimits& limits, double tau, double Tmin) {
  const double distance = (posC.p - posB.p).norm();
  const double angle = OrientationSegment::travelAngle(mode, posBprime.R, posB.R, posC.R);
  // (4.56) [FIX-E5] / (4.88) [FIX-E7]; Paul and Euler angles per OrientationSegment::travelAngle
  return segmentTimeCartesian(distance, angle, limits.v_max, limits.w_max, tau, Tmin);
}

// ---------------------------------------------------------------------------------------------
// The plan over all via points

namespace {

struct Goal {
  CoordFrame coord;
  Frame pos;
  Frame tool;
};

void checkLimits(const CartesianLimits& l) {
  for (double v : {l.v_max, l.a_max, l.w_max, l.e_max})
    if (!(v > 0) || !std::isfinite(v))
      throwBadInput("Cartesian limits v_max, a_max, w_max, e_max must be positive and finite");
}

}  // namespace

std::vector<GoalVisit> goalSequence(const std::vector<CartesianViaPoint>& vias, bool haveConveyor) {
  std::vector<GoalVisit> sequence;
  for (int i = 0; i < static_cast<int>(vias.size()); ++i) {
    if (vias[i].coord.moving() && !haveConveyor)
      throwBadInput("via point " + std::to_string(i) + " ('" + vias[i].label +
                    "') rides on a conveyor, but no conveyor signal s(t) was given");
    sequence.push_back({i, false, vias[i].Tmin});
    if (vias[i].exact || i + 1 == static_cast<int>(vias.size())) sequence.push_back({i, true, 0.0});
  }
  return sequence;
}

CartesianPlan CartesianPlan::build(const Frame& T0mStart,
                                   const std::vector<CartesianViaPoint>& vias,
                                   const CartesianPlannerOptions& options,
                                   const ConveyorSignal& conveyor) {
  if (vias.empty()) throwBadInput("Cartesian planning needs at least one via point");
  checkLimits(options.limits);
  CartesianPlan plan;
  plan.conveyor_ = conveyor;
  const BlendKind kind =
      options.orientation == OrientationMode::RotVecQuartic ? BlendKind::Quartic : options.blend;
  // (4.55) / (4.87), or the user's τ
  plan.tau_ = options.tau ? *options.tau
                          : tauCartesian(options.limits.v_max, options.limits.a_max,
                                         options.limits.w_max, options.limits.e_max, kind);
  if (!(plan.tau_ > 0)) throwBadInput("Cartesian planning: τ must be positive");
  const double tau = plan.tau_;


  // The start is the virtual previous goal: COORD = I, POS = T_{0,m}(start), TOOL = I (S3.2).
  Goal prev{CoordFrame::stationary(Frame()), T0mStart, Frame()};
  Frame current = T0mStart;
  double tAbs = 0.0;
  for (const GoalVisit& visit : goalSequence(vias, static_cast<bool>(conveyor))) {
    const CartesianViaPoint& via = vias[visit.via];
    const double s = conveyor ? conveyor(tAbs).s : 0.0;  // s(−τ), measured at the switch
    const Frame coordC = via.coord.at(s);
    // S8.1: POS_{B′C} from the current commanded pose (= (4.71)), POS_{BC} (4.72) [E6], POS_{CC} (4.73)
    const Frame posBp = coordC.inverse() * current * via.tool;
    const Frame posB = reexpress(prev.coord.at(s), prev.pos, prev.tool, coordC, via.tool);
    const Frame& posC = via.pos;
    const double T = CartesianSegment::segmentTime(options.orientation, posBp, posB, posC,
                                                   options.limits, tau, visit.Tmin);
    PlannedSegment ps;
    ps.segment = CartesianSegment(options.orientation, kind, posBp, posB, posC, tau, T);
    ps.coord = via.coord;
    ps.tool = via.tool;
    ps.start = tAbs;
    ps.via = visit.via;
    ps.label = via.label;
    ps.duplicate = visit.stop;
    plan.segments_.push_back(ps);
    // the pose at the switch instant T − τ becomes the next B′
    current = plan.atSegment(static_cast<int>(plan.segments_.size()) - 1, T - tau).T0m;
    tAbs += T;
    prev = Goal{via.coord, via.pos, via.tool};
  }
  return plan;
}

CartesianState CartesianPlan::atSegment(int k, double tRelative) const {
  const PlannedSegment& ps = segments_.at(k);
  CartesianState out;
  out.segment = k;
  out.t = ps.start + tRelative + tau_;
  const ConveyorState cs = conveyor_ ? conveyor_(out.t) : ConveyorState{};
  out.s = cs.s;
  const Frame coord = ps.coord.at(cs.s);
  const RelativeMotion rel = ps.segment.relative(tRelative);
  out.T0m = coord * rel.pos * ps.tool.inverse();  // (4.84)
  // (4.124)–(4.127) with A⋆ = A_COORD (rel is expressed in COORD_C, R_rel = A_POS(t))
  out.rates = flangeRates(ps.coord.originVelocity(cs.sd), ps.coord.originAcceleration(cs.sdd),
                          coord.R, rel.pos.R, rel.dp, rel.ddp, rel.omega, rel.epsilon, ps.tool);
  return out;
}

std::vector<double> CartesianPlan::switchTimes() const {
  std::vector<double> out;
  for (const PlannedSegment& ps : segments_) out.push_back(ps.start);
  if (!segments_.empty()) out.push_back(duration());
  return out;
}

CartesianState CartesianPlan::at(double t) const {
  if (segments_.empty()) throwBadInput("CartesianPlan::at on an empty plan");
  // the segment whose [start, end) holds t; before 0 the first, after the end the last (held)
  int k = 0;
  for (int i = 0; i < static_cast<int>(segments_.size()); ++i)
    if (segments_[i].start <= t) k = i;
  return atSegment(k, t - segments_[k].start - tau_);
}

// ---------------------------------------------------------------------------------------------
// Inverse geometry per sample

namespace {

std::string describeFrame(const Frame& T) {
  std::ostringstream os;
  os.precision(6);
  const Vec3 r = rotationVector(T.R);
  os << "T_0m p = (" << T.p.x() << ", " << T.p.y() << ", " << T.p.z() << ") m, rotation vector = ("
     << r.x() << ", " << r.y() << ", " << r.z() << ") rad";
  return os.str();
}

std::string where(double t, const std::string& label, const Frame& T0m) {
  std::ostringstream os;
  os.precision(6);
  os << "at t = " << t << " s (segment toward via point '" << label << "'), "
     << describeFrame(T0m);
  return os.str();
}

}  // namespace

VecX continueSolution(const Robot& robot, const Frame& T0m, const VecX& q_prev,
                      const std::string& branch_prev, const CartesianPlannerOptions& options,
                      double t, const std::string& label) {
  const Frame T_BE = robot.base * T0m * robot.tool;
  IkResult res;
  if (options.ik) {
    res = options.ik(robot, T_BE, q_prev);
  } else {
    InverseGeometryOptions io = options.inverse;
    io.seed = q_prev;
    io.analytic.q_ref = q_prev;
    res = inverseGeometry(robot, T_BE, io);
  }
  if (res.solutions.empty())
    throwNumerical("Cartesian path unreachable " + where(t, label, T0m) + ": inverse geometry " +
                   toString(res.status) + (res.message.empty() ? "" : " (" + res.message + ")"));
  const auto branchOf = [&](const IkSolution& sol, const VecX& q) {
    if (!sol.branch.empty()) return sol.branch;
    return options.indicator ? options.indicator(robot, q) : std::string();
  };
  VecX best, nearestAny;
  double bestDist = INFINITY, anyDist = INFINITY;
  std::string seen, nearestAnyBranch;
  for (const IkSolution& sol : res.solutions) {
    VecX q = sol.q;
    // revolute angles: the 2π representative next to the previous sample
    for (int i = 0; i < robot.dof(); ++i)
      if (robot.joints[i].revolute()) q[i] = q_prev[i] + angleDiff(q[i], q_prev[i]);
    const std::string b = branchOf(sol, q);
    if ((q - q_prev).norm() < anyDist) {
      anyDist = (q - q_prev).norm();
      nearestAny = q;
      nearestAnyBranch = b;
    }
    if (options.keep_branch && !branch_prev.empty() && !b.empty() && b != branch_prev) {
      seen += (seen.empty() ? "" : ", ") + b;
      continue;
    }
    const double d = (q - q_prev).norm();
    if (d < bestDist) {
      bestDist = d;
      best = q;
    }
  }
  if (best.size() == 0)
    throwNumerical("Cartesian path would change the configuration branch " + where(t, label, T0m) +
                   ": previous branch '" + branch_prev + "', reachable branches: " + seen);
  const double step = (best - q_prev).cwiseAbs().maxCoeff();
  if (step > options.max_joint_step && nearestAnyBranch != branch_prev &&
      (nearestAny - q_prev).cwiseAbs().maxCoeff() <= options.max_joint_step)
    throwNumerical("Cartesian path crosses a configuration singularity " + where(t, label, T0m) +
                   ": staying on branch '" + branch_prev + "' needs a joint step of " +
                   std::to_string(step) + "; the continuous solution is on branch '" +
                   nearestAnyBranch + "' (a branch change)");
  if (step > options.max_joint_step)
    throwNumerical("Cartesian path: joint step of " + std::to_string(step) + " in one sample " +
                   where(t, label, T0m) + " exceeds max_joint_step = " +
                   std::to_string(options.max_joint_step) + " (lost branch continuity)");
  if (options.check_joint_limits)
    for (int i = 0; i < robot.dof(); ++i) {
      const JointLimits& l = robot.joints[i].limits;
      if (best[i] < l.q_min - 1e-12 || best[i] > l.q_max + 1e-12)
        throwNumerical("Cartesian path leaves the limits of joint " + std::to_string(i + 1) + " (q = " +
                       std::to_string(best[i]) + ", limits [" + std::to_string(l.q_min) + ", " +
                       std::to_string(l.q_max) + "]) " + where(t, label, T0m));
    }
  return best;
}

CartesianTrajectory planCartesian(const Robot& robot, const VecX& q_start,
                                  const std::vector<CartesianViaPoint>& vias,
                                  const CartesianPlannerOptions& options,
                                  const ConveyorSignal& conveyor) {
  checkJointVector(robot, q_start.size());
  if (!(options.dt > 0)) throwBadInput("Cartesian planning: the sampling period dt must be positive");
  if (options.joint_rates == JointRateMethod::Jacobian && robot.dof() != 6)
    throwBadInput("JointRateMethod::Jacobian needs a 6-joint robot ('" + robot.name + "' has " +
                  std::to_string(robot.dof()) + "); use JointRateMethod::FiniteDifference");
  CartesianTrajectory out;
  out.joint_rates = options.joint_rates;
  out.plan = CartesianPlan::build(flangeFrame(robot, q_start), vias, options, conveyor);
  const CartesianPlan& plan = out.plan;
  const auto branchOf = [&](const VecX& q) {
    return options.indicator ? options.indicator(robot, q) : indicators(robot, q);
  };

  const double tEnd = plan.duration() + options.hold_time;
  std::vector<double> times;
  if (options.sampling == SamplingMode::Book) {
    // §S5.2 [IMPL] Book: every replanning instant exactly, Δt inside, the last step shortened;
    // the hold is one more interval [duration, tEnd] sampled the same way.
    std::vector<double> switches = plan.switchTimes();
    if (tEnd > switches.back()) switches.push_back(tEnd);
    times = bookSampleTimes(switches, options.dt);
  } else {
    // FixedRate sampling: t_k = kΔt, plus the end time if it is not a multiple of Δt.
    for (long k = 0;; ++k) {
      const double t = k * options.dt;
      if (t > tEnd + 1e-9 * options.dt) break;
      times.push_back(t);
    }
    if (tEnd - times.back() > 1e-9 * options.dt) times.push_back(tEnd);
  }

  VecX qPrev = q_start;
  std::string branch = branchOf(q_start);
  out.samples.reserve(times.size());
  for (double t : times) {
    reportProgress(static_cast<double>(out.samples.size()) / static_cast<double>(times.size()));
    const CartesianState st = plan.at(t);
    const std::string& label = plan.segments()[st.segment].label;
    CartesianSample smp;
    smp.t = t;
    smp.segment = st.segment;
    smp.T0m = st.T0m;
    smp.rates = st.rates;
    smp.q = continueSolution(robot, st.T0m, qPrev, branch, options, t, label);
    if (options.joint_rates == JointRateMethod::Jacobian) {
      // [v; ω] = ^0J_m q̇ (2.30); [a; ε] = ^0J_m q̈ + ^0J′_m q̇ (2.102)
      const Mat6X J = jacobian(robot, smp.q, JacobianFrame::Reference);
      const Eigen::JacobiSVD<MatX> svd(J);
      const double sigmaMin = svd.singularValues().minCoeff();
      if (sigmaMin < options.min_singular_value)
        throwNumerical("Cartesian path passes a singular configuration " + where(t, label, st.T0m) +
                       ": smallest singular value of J = " + std::to_string(sigmaMin));
      const Eigen::FullPivLU<MatX> lu(J);
      Vec6 vw, ae;
      vw << st.rates.v, st.rates.omega;
      ae << st.rates.a, st.rates.epsilon;
      smp.qd = lu.solve(vw);
      smp.qdd = lu.solve(VecX(ae - jacobianDotTimesQdot(robot, smp.q, smp.qd)));
    } else {
      // consistent differentiation of the same IK along the plan, on the same branch
      const double h = options.fd_step;
      const VecX qp = continueSolution(robot, plan.at(t + h).T0m, smp.q, branch, options, t + h, label);
      const VecX qm = continueSolution(robot, plan.at(t - h).T0m, smp.q, branch, options, t - h, label);
      smp.qd = (qp - qm) / (2 * h);
      smp.qdd = (qp - 2 * smp.q + qm) / (h * h);
    }
    smp.branch = branchOf(smp.q);
    if (!branch.empty() && options.keep_branch && smp.branch != branch)
      throwNumerical("Cartesian path changes the configuration branch from '" + branch + "' to '" +
                     smp.branch + "' " + where(t, label, st.T0m));
    if (branch.empty()) branch = smp.branch;
    qPrev = smp.q;
    out.samples.push_back(std::move(smp));
  }
  return out;
}

}  // namespace trajkit

// OMPL glue, the planning pipeline of spec/80 §S3 and OMPL benchmarks (§S5).
#include "trajkit/collision/plan.hpp"

#include "trajkit/collision/benchmark.hpp"

#include "planner_injection.hpp"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/config.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <sstream>

#include "trajkit/core/angle.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/inverse.hpp"

namespace trajkit::collision {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// q of an OMPL state: the RealVector values, or (a chain with continuous joints, §S3.1) the
/// compound state's reals in joint order, SO(2) coordinates wrapped to [−π, π).
VecX toVec(const ob::StateSpace* space, const ob::State* s, int n) {
  VecX q(n);
  if (space->getType() == ob::STATE_SPACE_REAL_VECTOR) {
    const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
    for (int i = 0; i < n; ++i) q[i] = r->values[i];
    return q;
  }
  std::vector<double> v;
  space->copyToReals(v, s);
  for (int i = 0; i < n; ++i) q[i] = v[static_cast<std::size_t>(i)];
  return q;
}
/// The inverse; SO(2) coordinates are wrapped (toOmpl of §S3.1).
void fromVec(const ob::StateSpace* space, const VecX& q, ob::State* s) {
  if (space->getType() == ob::STATE_SPACE_REAL_VECTOR) {
    auto* r = s->as<ob::RealVectorStateSpace::StateType>();
    for (int i = 0; i < q.size(); ++i) r->values[i] = q[i];
    return;
  }
  space->copyFromReals(s, std::vector<double>(q.data(), q.data() + q.size()));
  space->enforceBounds(s);
}

/// fromOmpl of §S3.1: the continuous joints' coordinates unwrapped along the path, each state
/// the wrapped value plus the multiple of 2π nearest to the previous state's, so that blends
/// and TOPP move the short way OMPL checked (the same multiple gives bitwise the same value).
void unwrapContinuous(const Robot& robot, std::vector<VecX>& path) {
  for (int i = 0; i < robot.dof(); ++i) {
    if (!robot.joints[static_cast<std::size_t>(i)].limits.continuous) continue;
    for (std::size_t k = 1; k < path.size(); ++k)
      path[k][i] += 2 * M_PI * std::round((path[k - 1][i] - path[k][i]) / (2 * M_PI));
  }
}

/// §S3.2: bounds and the (padded) collision check; clearance() overridden (unpadded).
class FclValidityChecker final : public ob::StateValidityChecker {
 public:
  FclValidityChecker(const ob::SpaceInformationPtr& si, const CollisionWorld& w)
      : ob::StateValidityChecker(si), world_(w), n_(w.robot().dof()) {}
  bool isValid(const ob::State* s) const override {
    return si_->satisfiesBounds(s) && !world_.inCollision(toVec(si_->getStateSpace().get(), s, n_), world_.options().robotPadding > 0);
  }
  double clearance(const ob::State* s) const override { return world_.clearance(toVec(si_->getStateSpace().get(), s, n_)).d; }

 private:
  const CollisionWorld& world_;
  int n_;
};

/// Both checkMotion overloads (§S3.3) from one segment test that returns whether the segment
/// is free and, if not, the largest t up to which it is; counts valid/invalid motions.
class SegmentMotionValidator : public ob::MotionValidator {
 public:
  SegmentMotionValidator(const ob::SpaceInformationPtr& si, const CollisionWorld& w)
      : ob::MotionValidator(si), world_(w), n_(w.robot().dof()) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const ob::StateSpace* sp = si_->getStateSpace().get();
    const bool ok = si_->satisfiesBounds(s2) && check(toVec(sp, s1, n_), unwrappedNext(sp, s1, s2)).first;
    count(ok);
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& lastValid) const override {
    const ob::StateSpace* sp = si_->getStateSpace().get();
    const auto [free, t] = check(toVec(sp, s1, n_), unwrappedNext(sp, s1, s2));
    const bool ok = free && si_->satisfiesBounds(s2);
    if (!ok) {
      lastValid.second = free ? 0.0 : t;
      if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
    }
    count(ok);
    return ok;
  }

 protected:
  virtual std::pair<bool, double> check(const VecX& q0, const VecX& q1) const = 0;
  /// q of s2 with its continuous joints within π of s1's: the segment OMPL interpolates.
  VecX unwrappedNext(const ob::StateSpace* sp, const ob::State* s1, const ob::State* s2) const {
    std::vector<VecX> two{toVec(sp, s1, n_), toVec(sp, s2, n_)};
    unwrapContinuous(world_.robot(), two);
    return two[1];
  }
  const CollisionWorld& world_;

 private:
  void count(bool ok) const {
    std::lock_guard<std::mutex> lock(mutex_);
    (ok ? valid_ : invalid_)++;
  }
  int n_;
  mutable std::mutex mutex_;
};

/// §S3.3: conservative advancement (§S3.4); it checks s1 too.
class CertifiedMotionValidator final : public SegmentMotionValidator {
 public:
  CertifiedMotionValidator(const ob::SpaceInformationPtr& si, const CollisionWorld& w, const CertifyOptions& o)
      : SegmentMotionValidator(si, w), options_(o) {}

 private:
  std::pair<bool, double> check(const VecX& q0, const VecX& q1) const override {
    const SegmentCertificate c = certifySegment(world_, q0, q1, 0, options_);
    return {c.ok, std::max(0.0, c.failT - 1e-9)};  // the states before failT are free
  }
  CertifyOptions options_;
};

/// §S3.4 padded-discrete rule: steps with D ≤ 2p, every state (s1 too) free of padded contact.
class PaddedMotionValidator final : public SegmentMotionValidator {
 public:
  using SegmentMotionValidator::SegmentMotionValidator;

 private:
  std::pair<bool, double> check(const VecX& q0, const VecX& q1) const override {
    const PaddedMotion m = checkPaddedMotion(world_, q0, q1);
    return {m.ok, m.lastValid};
  }
};

/// KPIECE1's projection (§S3.5): the world position of the wrist centre (origin of K_{n−2}).
class WristCentreProjection final : public ob::ProjectionEvaluator {
 public:
  WristCentreProjection(const ob::StateSpacePtr& space, const Robot& robot) : ob::ProjectionEvaluator(space), robot_(robot) {}
  unsigned int getDimension() const override { return 3; }
  void defaultCellSizes() override { cellSizes_.assign(3, 0.05); }
  void project(const ob::State* s, Eigen::Ref<Eigen::VectorXd> out) const override {
    const std::vector<Frame> f = linkFrames(robot_, toVec(space_, s, robot_.dof()));
    out = robot_.base * f[std::max(1, robot_.dof() - 2)].p;
  }

 private:
  const Robot& robot_;
};

/// Collects OMPL's warnings and errors (§S3.10) instead of printing them.
class OmplLog final : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override {
    if (level < ompl::msg::LOG_WARN) return;
    if (text.find("Random number generation already started") != std::string::npos) return;  // §S3.9 re-seed notice
    std::lock_guard<std::mutex> lock(mutex_);
    messages.push_back("OMPL: " + text);
  }
  std::vector<std::string> messages;

 private:
  std::mutex mutex_;
};

struct LogScope {
  OmplLog handler;
  LogScope() {
    ompl::msg::useOutputHandler(&handler);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  }
  ~LogScope() { ompl::msg::restorePreviousOutputHandler(); }
};

ob::PlannerPtr makePlannerObject(const std::string& name, const ob::SpaceInformationPtr& si) {
  if (name == "RRTConnect") return std::make_shared<og::RRTConnect>(si);
  if (name == "RRTstar") {
    auto p = std::make_shared<og::RRTstar>(si);
    p->setRange(1.0);  // §S3.5: long edges × rewiring are slow
    p->setGoalBias(0.05);
    p->setRewireFactor(1.1);
    return p;
  }
  if (name == "InformedRRTstar") {
    auto p = std::make_shared<og::InformedRRTstar>(si);
    p->setRange(1.0);
    return p;
  }
  if (name == "PRMstar") return std::make_shared<og::PRMstar>(si);
  if (name == "LazyPRM") return std::make_shared<og::LazyPRM>(si);
  if (name == "BITstar") {
    auto p = std::make_shared<og::BITstar>(si);
    p->setUseKNearest(false);  // r-disc, name "BITstar" (§S3.5)
    p->setSamplesPerBatch(100);
    return p;
  }
  if (name == "KPIECE1") return std::make_shared<og::KPIECE1>(si);
  std::string list;
  for (const std::string& n : plannerNames()) list += (list.empty() ? "" : ", ") + n;
  throwBadInput("unknown planner '" + name + "' (expected one of: " + list + ")");
}

struct Setup {
  ob::StateSpacePtr space;
  ob::SpaceInformationPtr si;
};

Setup makeSetup(const CollisionWorld& world, const PlanRequest& req, bool certified, bool padded = false) {
  const Robot& robot = world.robot();
  const int n = robot.dof();
  Setup s;
  bool anyContinuous = false;
  for (int i = 0; i < n; ++i) {
    const JointLimits& l = robot.joints[i].limits;
    anyContinuous = anyContinuous || l.continuous;
    if (!l.continuous && (!std::isfinite(l.q_min) || !std::isfinite(l.q_max)))
      throwBadInput("joint " + std::to_string(i + 1) + " has no finite position limits; collision-free planning needs them");
  }
  // §S3.1: a RealVector space of the limits; with continuous joints a compound space in joint
  // order, SO(2) per continuous joint and consecutive limited joints grouped, weights 1.
  const auto realGroup = [&](int from, int to) {
    auto g = std::make_shared<ob::RealVectorStateSpace>(to - from);
    ob::RealVectorBounds b(to - from);
    for (int i = from; i < to; ++i) b.setLow(i - from, robot.joints[i].limits.q_min), b.setHigh(i - from, robot.joints[i].limits.q_max);
    g->setBounds(b);
    return g;
  };
  if (!anyContinuous) {
    s.space = realGroup(0, n);
  } else {
    auto c = std::make_shared<ob::CompoundStateSpace>();
    for (int i = 0; i < n;) {
      if (robot.joints[i].limits.continuous) {
        c->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
        ++i;
        continue;
      }
      int j = i;
      while (j < n && !robot.joints[j].limits.continuous) ++j;
      c->addSubspace(realGroup(i, j), 1.0);
      i = j;
    }
    s.space = c;
  }
  s.space->registerDefaultProjection(std::make_shared<WristCentreProjection>(s.space, world.robot()));
  s.si = std::make_shared<ob::SpaceInformation>(s.space);
  s.si->setStateValidityChecker(std::make_shared<FclValidityChecker>(s.si, world));
  // §S3.3: the resolution is absolute (rad); OMPL's fraction is relative to the extent.
  s.si->setStateValidityCheckingResolution(std::min(0.5, req.resolution / s.space->getMaximumExtent()));
  if (certified) s.si->setMotionValidator(std::make_shared<CertifiedMotionValidator>(s.si, world, req.certify));
  else if (padded) s.si->setMotionValidator(std::make_shared<PaddedMotionValidator>(s.si, world));
  s.si->setup();
  return s;
}

std::vector<VecX> statesOf(const og::PathGeometric& p, const Robot& robot) {
  std::vector<VecX> out;
  const ob::StateSpace* space = p.getSpaceInformation()->getStateSpace().get();
  for (std::size_t k = 0; k < p.getStateCount(); ++k) out.push_back(toVec(space, p.getState(k), robot.dof()));
  unwrapContinuous(robot, out);
  return out;
}

og::PathGeometric pathOn(const ob::SpaceInformationPtr& si, const std::vector<VecX>& states) {
  og::PathGeometric p(si);
  ob::State* s = si->allocState();
  for (const VecX& q : states) {
    fromVec(si->getStateSpace().get(), q, s);
    p.append(s);
  }
  si->freeState(s);
  return p;
}

const char* omplStatusName(ob::PlannerStatus::StatusType t) {
  switch (t) {
    case ob::PlannerStatus::UNKNOWN: return "Unknown status";
    case ob::PlannerStatus::INVALID_START: return "Invalid start";
    case ob::PlannerStatus::INVALID_GOAL: return "Invalid goal";
    case ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE: return "Unrecognized goal type";
    case ob::PlannerStatus::TIMEOUT: return "Timeout";
    case ob::PlannerStatus::APPROXIMATE_SOLUTION: return "Approximate solution";
    case ob::PlannerStatus::EXACT_SOLUTION: return "Exact solution";
    case ob::PlannerStatus::CRASH: return "Crash";
    case ob::PlannerStatus::ABORT: return "Abort";
    default: return "Unknown status";
  }
}

std::string vecText(const VecX& q) {
  std::ostringstream os;
  os.precision(6);
  os << "(";
  for (int i = 0; i < q.size(); ++i) os << (i ? ", " : "") << q[i];
  os << ")";
  return os.str();
}

/// §S3.7 pre-check of a start or goal state: limits, collision, clearance.
std::string stateProblem(const CollisionWorld& world, const VecX& q, const CertifyOptions& o, Clearance& clr) {
  const Robot& robot = world.robot();
  for (int i = 0; i < robot.dof(); ++i) {
    const JointLimits& l = robot.joints[i].limits;
    if (q[i] < l.q_min || q[i] > l.q_max) {
      std::ostringstream os;
      os << "joint " << i + 1 << " = " << q[i] << " is outside its limits [" << l.q_min << ", " << l.q_max << "]";
      return os.str();
    }
  }
  CollisionReport rep;
  if (world.inCollision(q, false, &rep)) {
    std::ostringstream os;
    os << "in collision: " << rep.a << "|" << rep.b << " (depth " << rep.depth << " m)";
    return os.str();
  }
  clr = world.clearance(q);
  if (clr.certified < o.minDistance) {
    std::ostringstream os;
    os << "touches " << world.pairName(clr.pair) << " (certified clearance " << clr.certified << " m < min_distance "
       << o.minDistance << " m)";
    return os.str();
  }
  return "";
}

/// §S3.8 step 1: re-plan a failing segment with the certified validator.
std::optional<std::vector<VecX>> repairSegment(const CollisionWorld& world, const PlanRequest& req, const VecX& a,
                                               const VecX& b, std::uint32_t seed) {
  ompl::RNG::setSeed(seed);
  PlanRequest sub = req;
  Setup s = makeSetup(world, sub, true);
  auto pdef = std::make_shared<ob::ProblemDefinition>(s.si);
  ob::State* st = s.si->allocState();
  ob::State* gl = s.si->allocState();
  fromVec(s.space.get(), a, st);
  fromVec(s.space.get(), b, gl);
  pdef->setStartAndGoalStates(st, gl, 1e-9);
  s.si->freeState(st);
  s.si->freeState(gl);
  auto planner = std::make_shared<og::RRTConnect>(s.si);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(ob::plannerOrTerminationCondition(
      ob::timedPlannerTerminationCondition(0.25 * req.timeLimit), ob::exactSolnPlannerTerminationCondition(pdef)));
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) return std::nullopt;
  return statesOf(*pdef->getSolutionPath()->as<og::PathGeometric>(), world.robot());
}

}  // namespace

const char* toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::Solved: return "solved";
    case PlanStatus::NoSolution: return "no_solution";
    case PlanStatus::InvalidStart: return "invalid_start";
    case PlanStatus::InvalidGoal: return "invalid_goal";
    case PlanStatus::IkFailed: return "ik_failed";
    case PlanStatus::ValidationFailed: return "validation_failed";
    case PlanStatus::Error: return "error";
  }
  return "error";
}

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names = {"RRTConnect", "RRTstar", "InformedRRTstar", "PRMstar",
                                                 "LazyPRM", "BITstar", "KPIECE1"};
  return names;
}

bool plannerOptimizing(const std::string& name) { return name != "RRTConnect" && name != "KPIECE1"; }

std::vector<std::string> plannerParameterNames(const std::string& name) {
  LogScope log;
  auto space = std::make_shared<ob::RealVectorStateSpace>(1);
  space->setBounds(0, 1);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  std::vector<std::string> names;
  makePlannerObject(name, si)->params().getParamNames(names);
  return names;
}

double pathLength(const std::vector<VecX>& path) {
  double l = 0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) l += (path[k + 1] - path[k]).norm();
  return l;
}

std::vector<IkCandidate> goalCandidates(const CollisionWorld& world, const Frame& T_BE, const CertifyOptions& o) {
  const Robot& robot = world.robot();
  const int n = robot.dof();
  const IkResult ik = inverseGeometry(robot, T_BE);
  std::vector<IkCandidate> out;
  if (ik.status == IkStatus::Unreachable || ik.status == IkStatus::NotConverged) return out;
  for (const IkSolution& s : ik.solutions) {
    // ±2π variants of every revolute joint whose limits allow them (PUMA joint 6: ±266°).
    std::vector<std::vector<double>> options(n);
    for (int i = 0; i < n; ++i) {
      options[i].push_back(s.q[i]);
      if (!robot.joints[i].revolute()) continue;
      for (double shift : {-2 * M_PI, 2 * M_PI}) {
        const double v = s.q[i] + shift;
        if (v >= robot.joints[i].limits.q_min && v <= robot.joints[i].limits.q_max) options[i].push_back(v);
      }
    }
    std::vector<int> idx(n, 0);
    for (;;) {
      IkCandidate c;
      c.q.resize(n);
      for (int i = 0; i < n; ++i) c.q[i] = options[i][idx[i]];
      c.branch = s.branch;
      Clearance clr;
      bool inLimits = true;
      for (int i = 0; i < n; ++i)
        inLimits = inLimits && c.q[i] >= robot.joints[i].limits.q_min && c.q[i] <= robot.joints[i].limits.q_max;
      if (!inLimits) {
        c.reason = "limits";
      } else {
        CollisionReport rep;
        if (world.inCollision(c.q, false, &rep)) {
          c.reason = "collision: " + rep.a + "|" + rep.b;
        } else {
          clr = world.clearance(c.q);
          c.clearance = clr.certified;
          if (clr.certified < o.minDistance) c.reason = "clearance below min_distance: " + world.pairName(clr.pair);
        }
      }
      c.valid = c.reason.empty();
      out.push_back(c);
      int i = 0;
      while (i < n && ++idx[i] == static_cast<int>(options[i].size())) idx[i++] = 0;
      if (i == n) break;
    }
  }
  return out;
}

PlanResult planCollisionFree(const CollisionWorld& world, const PlanRequest& req) {
  return planCollisionFreeWith(world, req,
                               [&](const ob::SpaceInformationPtr& si) { return makePlannerObject(req.planner, si); });
}

PlanResult planCollisionFreeWith(const CollisionWorld& world, const PlanRequest& req, const PlannerFactory& makePlanner) {
  PlanResult res;
  const Robot& robot = world.robot();
  const int n = robot.dof();
  LogScope log;
  world.resetCounters();
  auto finish = [&](PlanStatus status, std::string message) -> PlanResult {
    res.status = status;
    res.message = std::move(message);
    res.warnings.insert(res.warnings.end(), log.handler.messages.begin(), log.handler.messages.end());
    const Counters c = world.counters();
    res.stateChecks = c.state_checks;
    res.distanceQueries = c.distance_queries;
    if (c.fcl_exceptions > 0)
      res.warnings.push_back(std::to_string(c.fcl_exceptions) + " FCL exceptions, each counted as a collision (fcl#319)");
    return res;
  };
  if (req.start.size() != n) throwBadInput("start has " + std::to_string(req.start.size()) + " entries, expected " + std::to_string(n));
  if (req.seed == 0) throwBadInput("seed must be >= 1");

  // ---- start and goal (§S3.7), goal frames by IK
  if (std::string why = stateProblem(world, req.start, req.certify, res.startClearance); !why.empty())
    return finish(PlanStatus::InvalidStart, "invalid start " + vecText(req.start) + ": " + why);
  std::vector<VecX> goals;
  const auto tIk = Clock::now();
  if (req.goal.q) {
    if (std::string why = stateProblem(world, *req.goal.q, req.certify, res.goalClearance); !why.empty())
      return finish(PlanStatus::InvalidGoal, "invalid goal " + vecText(*req.goal.q) + ": " + why);
    goals.push_back(*req.goal.q);
  } else if (req.goal.frame) {
    res.ikCandidates = goalCandidates(world, *req.goal.frame, req.certify);
    std::vector<int> valid;
    for (std::size_t k = 0; k < res.ikCandidates.size(); ++k) {
      const IkCandidate& c = res.ikCandidates[k];
      if (!c.valid) continue;
      if (req.goal.branch == IkBranchRule::Indicators && c.branch != req.goal.indicators) continue;
      valid.push_back(static_cast<int>(k));
    }
    res.ikTime = since(tIk);
    if (valid.empty()) {
      std::string reasons;
      for (const IkCandidate& c : res.ikCandidates) reasons += (reasons.empty() ? "" : "; ") + c.branch + ": " + (c.valid ? "not the requested branch" : c.reason);
      return finish(PlanStatus::IkFailed, "no valid inverse-geometry solution of the goal frame" +
                                               (reasons.empty() ? std::string(" (unreachable)") : " (" + reasons + ")"));
    }
    if (req.goal.branch == IkBranchRule::Any) {
      for (int k : valid) goals.push_back(res.ikCandidates[k].q);
    } else {
      int best = valid[0];
      for (int k : valid)
        if ((res.ikCandidates[k].q - req.start).norm() < (res.ikCandidates[best].q - req.start).norm()) best = k;
      goals.push_back(res.ikCandidates[best].q);
    }
  } else {
    throwBadInput("the goal needs a joint vector or a frame");
  }
  if (goals.size() == 1) res.goalClearance = world.clearance(goals[0]);

  // ---- OMPL (§S3.5, §S3.6, §S3.9): seed first, then every object afresh
  ompl::RNG::setSeed(req.seed);
  Setup s = makeSetup(world, req, req.motionCheck == MotionCheck::Certified, req.motionCheck == MotionCheck::Padded);
  res.maxExtent = s.space->getMaximumExtent();
  res.validSegmentFraction = s.si->getStateValidityCheckingResolution();
  auto pdef = std::make_shared<ob::ProblemDefinition>(s.si);
  {
    ob::State* st = s.si->allocState();
    fromVec(s.space.get(), req.start, st);
    pdef->addStartState(st);
    if (goals.size() == 1) {
      auto g = std::make_shared<ob::GoalState>(s.si);
      fromVec(s.space.get(), goals[0], st);
      g->setState(st);
      g->setThreshold(1e-9);
      pdef->setGoal(g);
    } else {
      auto g = std::make_shared<ob::GoalStates>(s.si);
      for (const VecX& q : goals) {
        fromVec(s.space.get(), q, st);
        g->addState(st);
      }
      g->setThreshold(1e-9);
      pdef->setGoal(g);
    }
    s.si->freeState(st);
  }
  ob::OptimizationObjectivePtr objective;
  if (req.objective == "clearance") objective = std::make_shared<ob::MaximizeMinClearanceObjective>(s.si);
  else objective = std::make_shared<ob::PathLengthOptimizationObjective>(s.si);
  if (!req.optimize) objective->setCostThreshold(objective->infiniteCost());
  pdef->setOptimizationObjective(objective);

  ob::PlannerPtr planner = makePlanner(s.si);
  for (const auto& [key, value] : req.params) {
    if (!planner->params().hasParam(key)) {
      std::vector<std::string> names;
      planner->params().getParamNames(names);
      std::string list;
      for (const std::string& x : names) list += (list.empty() ? "" : ", ") + x;
      throwBadInput("planner " + req.planner + " has no parameter '" + key + "' (expected one of: " + list + ")");
    }
    if (!planner->params().setParam(key, value)) throwBadInput("planner " + req.planner + ": cannot set " + key + " = " + value);
  }
  planner->setProblemDefinition(pdef);
  planner->setup();
  planner->params().getParams(res.plannerParams);
  res.omplName = planner->getName();

  std::optional<ob::IterationTerminationCondition> iterations;
  ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(req.timeLimit);
  if (req.iterations) {
    iterations.emplace(*req.iterations);  // must outlive solve(): its PTC captures `this`
    ptc = ob::plannerOrTerminationCondition(ptc, *iterations);
  }
  if (!req.optimize) ptc = ob::plannerOrTerminationCondition(ptc, ob::exactSolnPlannerTerminationCondition(pdef));
  const auto tPlan = Clock::now();
  ob::PlannerStatus status;
  try {
    status = planner->solve(ptc);
  } catch (const std::exception& e) {
    return finish(PlanStatus::Error, std::string("OMPL failed: ") + e.what());
  }
  res.planTime = since(tPlan);
  res.omplStatus = omplStatusName(status);
  res.omplStatusCode = static_cast<int>(ob::PlannerStatus::StatusType(status));
  {
    ob::PlannerData pd(s.si);
    planner->getPlannerData(pd);
    res.graphStates = static_cast<long>(pd.numVertices());
  }
  if (const auto* mv = s.si->getMotionValidator().get()) {
    res.motionChecks = static_cast<long long>(mv->getValidMotionCount() + mv->getInvalidMotionCount());
    res.validMotionFraction = mv->getValidMotionFraction();
  }
  const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION && pdef->hasExactSolution();  // never `if (status)` (§S3.7)
  if (exact && !req.optimize) res.terminatedBy = "solution";
  else if (iterations && iterations->getTimesCalled() >= *req.iterations) res.terminatedBy = "iterations";
  else res.terminatedBy = "time";
  const bool deterministicPlanner = req.planner != "PRMstar";
  const bool needsBudget = req.planner == "RRTstar" || req.planner == "InformedRRTstar" || req.planner == "BITstar";
  res.reproducible = deterministicPlanner && res.terminatedBy != "time" && !(needsBudget && res.terminatedBy == "solution" && req.optimize);

  if (!exact) {
    if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION || status == ob::PlannerStatus::TIMEOUT) {
      if (pdef->hasSolution()) {
        res.approximate = statesOf(*pdef->getSolutionPath()->as<og::PathGeometric>(), world.robot());
        res.approximateDistance = pdef->getSolutionDifference();
      }
      std::ostringstream os;
      os << "no solution within the " << (res.terminatedBy == "iterations" ? "iteration budget (" + std::to_string(*req.iterations) + " iterations)" : "time limit (" + [&] { std::ostringstream t; t << req.timeLimit; return t.str(); }() + " s)");
      if (!res.approximate.empty()) os << "; OMPL's approximate path ends " << res.approximateDistance << " rad from the goal";
      return finish(PlanStatus::NoSolution, os.str());
    }
    return finish(PlanStatus::Error, std::string("OMPL returned ") + res.omplStatus);
  }
  res.raw = statesOf(*pdef->getSolutionPath()->as<og::PathGeometric>(), world.robot());
  // The endpoint identity (§S3.8 step 4): the planners copy start and goal states.
  res.raw.front() = req.start;
  res.goal = res.raw.back();
  for (std::size_t k = 0; k < res.ikCandidates.size(); ++k)
    if (res.ikCandidates[k].valid && (res.ikCandidates[k].q - res.goal).norm() <= 1e-9) {
      res.goal = res.ikCandidates[k].q;
      res.goalBranch = res.ikCandidates[k].branch;
    }
  res.raw.back() = res.goal;
  if (goals.size() > 1) res.goalClearance = world.clearance(res.goal);

  // ---- §S3.8: certify the raw path, repair failing segments
  const auto tRepair = Clock::now();
  for (std::size_t k = 0; k + 1 < res.raw.size();) {
    const SegmentCertificate c = certifySegment(world, res.raw[k], res.raw[k + 1], 0, req.certify);
    if (c.ok) {
      ++k;
      continue;
    }
    if (!req.repair) return finish(PlanStatus::ValidationFailed, "raw segment " + std::to_string(k) + " is not certified (" + c.pair + ") and repair is off");
    const auto piece = repairSegment(world, req, res.raw[k], res.raw[k + 1], req.seed + 1 + static_cast<std::uint32_t>(k));
    if (!piece) return finish(PlanStatus::ValidationFailed, "raw segment " + std::to_string(k) + " is not certified (" + c.pair + ") and its repair failed");
    ++res.repairedSegments;
    std::vector<VecX> mid(piece->begin() + 1, piece->end() - 1);
    res.raw.insert(res.raw.begin() + static_cast<long>(k) + 1, mid.begin(), mid.end());
    k += piece->size() - 1;
  }
  res.repairTime = since(tRepair);
  res.rawLength = pathLength(res.raw);

  // ---- simplify on a certified SpaceInformation (never simplify()/simplifySolution())
  const auto tSimplify = Clock::now();
  std::vector<VecX> finalPath = res.raw;
  if (req.simplify.enabled && res.raw.size() > 2) {
    Setup cert = makeSetup(world, req, true);
    og::PathGeometric path = pathOn(cert.si, res.raw);
    og::PathSimplifier ps(cert.si, pdef->getGoal());
    const double limit = req.simplify.maxTime;
    auto timeLeft = [&] { return since(tSimplify) < limit; };
    ps.reduceVertices(path, 0, 0, 0.33);
    if (timeLeft()) ps.shortcutPath(path, 0, 0, 0.33, 0.005);
    if (timeLeft()) ps.collapseCloseVertices(path, 0, 0);
    if (timeLeft()) ps.reduceVertices(path, 0, 0, 0.33);
    if (req.simplify.bsplineSteps > 0 && timeLeft()) ps.smoothBSpline(path, req.simplify.bsplineSteps, path.length() / 100.0);
    std::vector<VecX> simplified = statesOf(path, world.robot());
    if ((simplified.front() - req.start).norm() == 0 && (simplified.back() - res.goal).norm() == 0) {
      simplified.front() = req.start;
      simplified.back() = res.goal;
      finalPath = simplified;
    } else {
      res.warnings.push_back("simplification moved an endpoint; the repaired raw path is used");
    }
  }
  res.simplifyTime = since(tSimplify);

  // ---- certify the final path (a failure reverts to the certified raw path)
  const auto tCert = Clock::now();
  res.certificate = certifyPath(world, finalPath, req.certify);
  if (!res.certificate.ok && finalPath != res.raw) {
    res.warnings.push_back("the simplified path failed certification; the certified raw path is used");
    finalPath = res.raw;
    res.certificate = certifyPath(world, finalPath, req.certify);
  }
  res.certifyTime = since(tCert);
  if (!res.certificate.ok)
    return finish(PlanStatus::ValidationFailed, "the path is not certified: segment " + std::to_string(res.certificate.failedSegment) +
                                                    " fails at t = " + std::to_string(res.certificate.failT) + " (" + res.certificate.minPair + ")");
  res.path = finalPath;
  res.length = pathLength(res.path);
  return finish(PlanStatus::Solved, "exact solution, path certified");
}

}  // namespace trajkit::collision

// ---- benchmarks (§S5.1–§S5.3) ---------------------------------------------------------------
namespace trajkit::collision {

BenchmarkResult runBenchmark(const CollisionWorld& world, const PlanRequest& base, const BenchmarkRequest& request) {
  if (!base.goal.q) throwBadInput("a benchmark needs a joint-vector goal");
  LogScope log;
  ompl::RNG::setSeed(base.seed);
  const int n = world.robot().dof();
  Setup s = makeSetup(world, base, false);
  og::SimpleSetup ss(s.si);
  {
    ob::ScopedState<> start(s.space), goal(s.space);
    for (int i = 0; i < n; ++i) start[i] = base.start[i], goal[i] = (*base.goal.q)[i];
    ss.setStartAndGoalStates(start, goal, 1e-9);
  }
  ss.setup();
  ompl::tools::Benchmark bm(ss, request.name);
  bm.addExperimentParameter("scene", "VARCHAR", request.scene);
  bm.addExperimentParameter("resolution_rad", "REAL", std::to_string(base.resolution));
  for (const auto& [name, params] : request.planners) {
    ob::PlannerPtr p = makePlannerObject(name, s.si);
    for (const auto& [k, v] : params)
      if (!p->params().hasParam(k) || !p->params().setParam(k, v))
        throwBadInput("planner " + name + ": cannot set parameter '" + k + "' = " + v);
    bm.addPlanner(p);
  }
  bm.setPostRunEvent([&](const ob::PlannerPtr& planner, ompl::tools::Benchmark::RunProperties& run) {
    const ob::ProblemDefinitionPtr pdef = planner->getProblemDefinition();
    bool certified = false;
    double clearance = 0;
    if (pdef->hasExactSolution()) {
      const std::vector<VecX> path = statesOf(*pdef->getSolutionPath()->as<og::PathGeometric>(), world.robot());
      const PathCertificate c = certifyPath(world, path, base.certify);
      certified = c.ok;
      clearance = c.minClearance;
    }
    run["trajkit certified BOOLEAN"] = certified ? "1" : "0";
    run["trajkit min clearance REAL"] = std::to_string(clearance);
  });
  // timeBetweenUpdates > maxTime: BIT*'s progress properties crash the collector (ompl#779).
  ompl::tools::Benchmark::Request req(request.timeLimit, request.maxMemMB, static_cast<unsigned>(request.runs),
                                      request.timeLimit + 1.0, false, false, true);
  bm.benchmark(req);
  std::ostringstream os;
  bm.saveResultsToStream(os);
  BenchmarkResult out;
  std::string text = os.str();
  const std::size_t eol = text.find('\n');
  out.log = "OMPL version " + std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
            std::to_string(OMPL_PATCH_VERSION) + text.substr(eol);
  auto get = [](const ompl::tools::Benchmark::RunProperties& r, const std::string& key) -> std::string {
    const auto it = r.find(key);
    return it == r.end() ? std::string() : it->second;
  };
  auto num = [](const std::string& v) { return v.empty() ? 0.0 : std::stod(v); };
  const auto& data = bm.getRecordedExperimentData();
  for (std::size_t p = 0; p < data.planners.size(); ++p) {
    PlannerSummary sum;
    sum.planner = request.planners[p].first;
    std::vector<double> times, lengths;
    for (std::size_t r = 0; r < data.planners[p].runs.size(); ++r) {
      const auto& run = data.planners[p].runs[r];
      BenchmarkRow row;
      row.planner = sum.planner;
      row.run = static_cast<int>(r);
      row.status = static_cast<int>(num(get(run, "status ENUM")));
      row.solved = get(run, "solved BOOLEAN") == "1";
      row.certified = get(run, "trajkit certified BOOLEAN") == "1";
      row.time = num(get(run, "time REAL"));
      row.length = num(get(run, "simplified solution length REAL").empty() ? get(run, "solution length REAL") : get(run, "simplified solution length REAL"));
      row.minClearance = num(get(run, "trajkit min clearance REAL"));
      out.rows.push_back(row);
      ++sum.runs;
      times.push_back(row.time);
      sum.maxTime = std::max(sum.maxTime, row.time);
      if (row.status == 6 && row.certified) {
        ++sum.successes;
        lengths.push_back(row.length);
      }
    }
    std::sort(times.begin(), times.end());
    std::sort(lengths.begin(), lengths.end());
    sum.successRate = sum.runs ? static_cast<double>(sum.successes) / sum.runs : 0.0;
    sum.medianTime = times.empty() ? 0.0 : times[times.size() / 2];
    sum.medianLength = lengths.empty() ? 0.0 : lengths[lengths.size() / 2];
    out.summary.push_back(sum);
  }
  return out;
}

}  // namespace trajkit::collision

#pragma once
// Collision-free joint-space planning with OMPL 1.5.2 (spec/80 §S3): start and goal checked by
// trajkit first (§S3.7), a seeded planner (§S3.5, §S3.9) under a time and iteration budget
// (§S3.6), then certification, repair and simplification on a certified motion validator
// (§S3.8). Success is an exact solution whose final path is certified; an uncertified path is
// never returned as `path`.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "trajkit/collision/certify.hpp"
#include "trajkit/collision/world.hpp"

namespace trajkit::collision {

enum class PlanStatus { Solved, NoSolution, InvalidStart, InvalidGoal, IkFailed, ValidationFailed, Error };
const char* toString(PlanStatus status);

/// How OMPL checks motions while planning (§S3.3): at the resolution (OMPL's discrete
/// validator), by conservative advancement, or by the padded-discrete rule (§S3.4).
enum class MotionCheck { Discrete, Certified, Padded };
enum class IkBranchRule { Nearest, Any, Indicators };

struct GoalSpec {
  std::optional<VecX> q;
  std::optional<Frame> frame;    ///< T_BE (tool frame in K_B)
  IkBranchRule branch = IkBranchRule::Nearest;
  std::string indicators;        ///< Indicators: the branch string, e.g. "d1=+1,d23=-1,d5=+1"
};

/// One inverse-geometry solution of a goal frame (a branch, or a ±2π variant of one).
struct IkCandidate {
  VecX q;
  std::string branch;
  bool valid = false;
  std::string reason;            ///< "" when valid; "limits", "collision: a|b", "clearance"
  double clearance = 0;          ///< certified clearance (m) when within limits
};

struct SimplifyOptions {
  bool enabled = true;
  double maxTime = 1.0;          ///< s, checked between the steps
  int bsplineSteps = 0;
};

struct PlanRequest {
  VecX start;
  GoalSpec goal;
  std::string planner = "RRTConnect";
  std::map<std::string, std::string> params;  ///< OMPL ParamSet names and values
  std::string objective = "path_length";      ///< path_length | clearance
  bool optimize = false;         ///< false: stop at the first exact solution
  double timeLimit = 10;         ///< s, hard
  std::optional<unsigned> iterations;  ///< ptc evaluations (deterministic budget)
  std::uint32_t seed = 42;       ///< >= 1
  double resolution = 0.01;      ///< rad, absolute discrete checking resolution (§S3.3)
  MotionCheck motionCheck = MotionCheck::Discrete;
  SimplifyOptions simplify;
  bool repair = true;
  CertifyOptions certify;
};

struct PlanResult {
  PlanStatus status = PlanStatus::Error;
  std::string message;
  std::string omplStatus;        ///< "Exact solution", "Timeout", ...; "" when OMPL was not called
  int omplStatusCode = -1;
  std::string terminatedBy;      ///< solution | iterations | time | ""
  bool reproducible = false;
  std::string omplName;
  std::map<std::string, std::string> plannerParams;  ///< every parameter after configuration
  long graphStates = 0;
  double maxExtent = 0, validSegmentFraction = 0;
  std::vector<VecX> raw, path;   ///< raw OMPL path (after repair), final certified path
  double rawLength = 0, length = 0;  ///< joint-space Euclidean length, rad
  PathCertificate certificate;   ///< of `path`
  int repairedSegments = 0;
  std::vector<VecX> approximate;
  double approximateDistance = 0;
  VecX goal;                     ///< the goal reached (the selected IK branch for frames)
  std::string goalBranch;
  std::vector<IkCandidate> ikCandidates;
  Clearance startClearance, goalClearance;
  long long stateChecks = 0, motionChecks = 0, distanceQueries = 0;
  double validMotionFraction = 0;
  double ikTime = 0, planTime = 0, repairTime = 0, simplifyTime = 0, certifyTime = 0;
  std::vector<std::string> warnings;
};

PlanResult planCollisionFree(const CollisionWorld& world, const PlanRequest& request);

/// Every IK solution of T_BE (analytic branches, extended by ±2π where the limits allow),
/// each marked valid or with its reason (§S6 "Goal from a frame").
std::vector<IkCandidate> goalCandidates(const CollisionWorld& world, const Frame& T_BE, const CertifyOptions& options);

/// RRTConnect, RRTstar, InformedRRTstar, PRMstar, LazyPRM, BITstar, KPIECE1.
const std::vector<std::string>& plannerNames();
bool plannerOptimizing(const std::string& name);
/// The OMPL parameter names of a planner (its ParamSet), for validating problem files.
std::vector<std::string> plannerParameterNames(const std::string& name);

/// Σ ‖q_{k+1} − q_k‖
double pathLength(const std::vector<VecX>& path);

}  // namespace trajkit::collision

#pragma once
// Inverse geometry for any robot (spec/10 §5): the closed-form solver of the robot's
// ik_family with every branch (analytic_ik.hpp), otherwise the numeric solver (numeric_ik.hpp)
// from a seed plus deterministic restarts.
#include <string>

#include "trajkit/core/frame.hpp"
#include "trajkit/kinematics/analytic_ik.hpp"
#include "trajkit/kinematics/ik_types.hpp"
#include "trajkit/kinematics/numeric_ik.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

struct InverseGeometryOptions {
  /// Start of the numeric solver and, for the analytic solvers, the reference configuration of
  /// singular poses (unless analytic.q_ref is set) and of the ordering below. Empty: zeros.
  VecX seed;
  /// Analytic families: order the solutions by their joint-space distance to `seed` (angles
  /// compared modulo 2π), nearest first, when a seed is given. Default true. Without a seed the
  /// order is the solver's fixed branch order.
  bool sort_by_seed = true;
  /// Use the numeric solver even when the robot has an analytic family. Default false.
  bool force_numeric = false;
  /// Numeric solver: extra deterministic starts (NumericIkOptions::restarts, fixed random_seed)
  /// when the seed does not converge. Default 8. Overrides numeric.restarts when larger.
  int restarts = 8;
  AnalyticIkOptions analytic;
  NumericIkOptions numeric;
};

/// Every closed-form solution of FK(q) = T_BE for robots with an ik_family ("puma_book",
/// "puma560", "elbow", "stanford", "scara"), else the numeric solution from the seed
/// (solutions[0], branch ""). BadInput for an unknown ik_family, a robot whose rows do not fit
/// its family, or a seed of the wrong length.
IkResult inverseGeometry(const Robot& robot, const Frame& T_BE, const InverseGeometryOptions& options = {});

/// The branch string (configuration indicators) of q for the robot's family, the same string
/// the analytic solver attaches to the solution equal to q: IK(FK(q)) contains q under
/// indicators(robot, q). "" for robots without an analytic family.
std::string indicators(const Robot& robot, const VecX& q);

}  // namespace trajkit

#pragma once
// Input/output types shared by the analytic and numeric inverse geometry solvers.
#include <string>
#include <vector>

#include "trajkit/core/types.hpp"

namespace trajkit {

enum class IkStatus {
  Ok,           ///< every returned solution reproduces the target within the tolerance
  Singular,     ///< solutions returned, but the pose is singular (a joint is free); flagged
  Unreachable,  ///< no solution: the target is outside the workspace (or the joint limits)
  NotConverged, ///< numeric solver stopped without reaching the tolerance
};

const char* toString(IkStatus status);

struct IkSolution {
  VecX q;              ///< joint vector, angles wrapped to (−π, π]
  std::string branch;  ///< configuration indicators, e.g. "d1=+1,d23=-1,d5=+1"; "" for numeric
  double residual = 0; ///< ‖FK(q) − T‖: position error (m) + orientation error (rad)
  bool singular = false;  ///< this solution lies on a singular set (free joint chosen as 0 or kept)
  bool within_limits = true;
};

struct IkResult {
  IkStatus status = IkStatus::Unreachable;
  std::vector<IkSolution> solutions;  ///< all branches for analytic solvers
  std::string message;                ///< why, when status is not Ok
};

}  // namespace trajkit

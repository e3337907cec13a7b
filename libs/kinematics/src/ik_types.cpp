#include "trajkit/kinematics/ik_types.hpp"

namespace trajkit {

const char* toString(IkStatus status) {
  switch (status) {
    case IkStatus::Ok: return "ok";
    case IkStatus::Singular: return "singular";
    case IkStatus::Unreachable: return "unreachable";
    case IkStatus::NotConverged: return "not_converged";
  }
  return "unknown";
}

}  // namespace trajkit

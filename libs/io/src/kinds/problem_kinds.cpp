#include "kinds.hpp"

namespace trajkit::io {

std::vector<ProblemKind> allProblemKinds() {
  return {
      kinematicsFkKind(),
      kinematicsIkKind(),
      dynamicsInverseKind(),
      dynamicsSimulateKind(),
      planJointKind(),
      planCartesianKind(),
  };
}

}  // namespace trajkit::io

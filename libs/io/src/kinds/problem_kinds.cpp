#include "kinds.hpp"

namespace trajkit::io {

std::vector<ProblemKind> allProblemKinds() {
  return {
      kinematicsFkKind(),
      kinematicsIkKind(),
  };
}

}  // namespace trajkit::io

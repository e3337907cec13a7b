#include "kinds.hpp"

namespace trajkit::io {

std::vector<ProblemKind> allProblemKinds() {
  return {
      kinematicsFkKind(),
  };
}

}  // namespace trajkit::io

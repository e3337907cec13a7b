// identify.excitation: an optimised Fourier excitation for parameter identification (spec/90 §4).
#include "identify_problem.hpp"
#include "kinds.hpp"

namespace trajkit::io {

ProblemKind identifyExcitationKind() {
  ProblemKind kind;
  kind.name = "identify.excitation";
  kind.summary = "identification: optimised Fourier excitation (cond(W_b) and other criteria) under joint limits";
  kind.keys = {"robot", "model", "base", "excitation", "parameters", "outputs"};
  kind.parse = [](const Value& root, const ProblemContext& context) {
    return parseIdentifyProblem(root, context, "excitation");
  };
  return kind;
}

}  // namespace trajkit::io

// identify.parameters: base parameters, OLS / WLS / physically consistent NLS from measured or
// simulated data, validation and Monte Carlo (spec/90 §3, §5–§7).
#include "identify_problem.hpp"
#include "kinds.hpp"

namespace trajkit::io {

ProblemKind identifyParametersKind() {
  ProblemKind kind;
  kind.name = "identify.parameters";
  kind.summary = "identification: inertial and friction parameters (base parameters, OLS, WLS, consistent NLS)";
  kind.keys = {"robot", "model", "base", "excitation", "parameters", "outputs"};
  kind.parse = [](const Value& root, const ProblemContext& context) {
    return parseIdentifyProblem(root, context, "parameters");
  };
  return kind;
}

}  // namespace trajkit::io

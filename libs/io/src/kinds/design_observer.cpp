// design.observer: a linear model and observer poles -> a full-order observer (D.49, pole
// placement on the dual pair) or Luenberger's minimal-order observer (D.58)–(D.60), spec/50 D.3.
#include "design_common.hpp"
#include "kinds.hpp"
#include "trajkit/control/observer.hpp"

namespace trajkit::io {

ProblemKind designObserverKind() {
  ProblemKind kind;
  kind.name = "design.observer";
  kind.summary = "state observer with prescribed poles: full order (gain L) or Luenberger's reduced order";
  kind.keys = {"system", "poles", "type", "method"};
  kind.parse = [](const Value& root, const ProblemContext&) -> Job {
    const bool reduced = root.has("type") && root.at("type", "").choice({"full", "reduced"}) == "reduced";
    const SystemSpec spec = readSystem(root, reduced, true);
    const control::StateSpace sys = spec.sys;
    const Value polesValue = root.at("poles", "the observer poles: numbers and {re, im} pairs");
    const control::CVec poles = readPoles(polesValue);
    control::PlacementMethod method = control::PlacementMethod::Auto;
    std::string methodName = "auto";
    if (auto m = root.find("method")) {
      if (reduced) m->fail("method applies to the full-order observer only (type: full)");
      methodName = m->choice({"auto", "luenberger", "ackermann", "robust"});
      if (methodName == "luenberger") method = control::PlacementMethod::Luenberger;
      if (methodName == "ackermann") method = control::PlacementMethod::Ackermann;
      if (methodName == "robust") method = control::PlacementMethod::Robust;
      if (methodName == "ackermann" && sys.C.rows() != 1)
        m->fail("method ackermann needs a single output (C with one row), got " + std::to_string(sys.C.rows()) +
                " rows; use luenberger, robust or auto");
    }
    control::FullOrderObserver full;
    control::ReducedObserver red;
    const std::optional<std::string> failure = runDesign(polesValue.where(), [&] {
      if (reduced) red = control::reducedObserverFromPoles(sys.A, sys.B, sys.C, poles);
      else full = control::fullOrderObserver(sys.A, sys.C, poles, method);
    });
    // Auto picks the robust method when its preconditions hold on the dual pair (A^T, C^T);
    // only its result carries an eigenvector condition number.
    std::string used = methodName;
    if (!failure && !reduced && method == control::PlacementMethod::Auto)
      used = control::placePoles(sys.A.transpose(), sys.C.transpose(), poles).conditionX > 0 ? "robust" : "luenberger";
    return [full, red, reduced, failure, poles, used, discrete = sys.isDiscrete()](Output& out) {
      if (failure) throwNumerical(*failure);
      nlohmann::json& j = out.result();
      j["time"] = discrete ? "discrete" : "continuous";
      j["type"] = reduced ? "reduced" : "full";
      j["requested_poles"] = spectrumJson(poles);
      if (reduced) {
        j["method"] = "luenberger_observable_form";
        j["F"] = toJson(red.F);
        j["G"] = toJson(red.G);
        j["H"] = toJson(red.H);
        j["T_hat"] = toJson(red.That);
        j["T_z"] = toJson(red.Tz);
        j["L_chain"] = toJson(red.L);
        j["observability_indices"] = red.d;
        j["poles"] = spectrumJson(control::eigenvalues(red.F));
        j["convention"] = "z' = F z + G y + H u (D.38), estimate x = T_hat [y; z] (D.59g), z -> T_z x (D.48); "
                          "L_chain is the book's bold L of (D.60c)";
      } else {
        j["method"] = used;
        j["L"] = toJson(full.G);
        j["F"] = toJson(full.F);
        j["poles"] = spectrumJson(full.achieved);
        j["convention"] = "x' = A x + B u + L (y - C x), error dynamics F = A - L C; the book's (D.49) gain G is L";
      }
    };
  };
  return kind;
}

}  // namespace trajkit::io

// design.c2d: zero-order-hold discretisation of a continuous model (spec/50 F.4, (F.24) by the
// augmented exponential, valid for singular A), or the inverse d2c (F.25, augmented
// logarithm) for a model that already has a sample time.
#include "design_common.hpp"
#include "kinds.hpp"
#include "trajkit/control/c2d.hpp"

namespace trajkit::io {

ProblemKind designC2dKind() {
  ProblemKind kind;
  kind.name = "design.c2d";
  kind.summary = "zero-order-hold discretisation Phi, Gamma of a continuous model (or the inverse d2c)";
  kind.keys = {"system", "dt"};
  kind.parse = [](const Value& root, const ProblemContext&) -> Job {
    const SystemSpec spec = readSystem(root, true, false);
    const control::StateSpace sys = spec.sys;
    const std::optional<Value> dtValue = root.find("dt");
    if (sys.isDiscrete() && dtValue)
      dtValue->fail("the system already has a sample time (system.dt): give dt only for a continuous system (c2d), "
                    "or drop it to convert the sampled system back (d2c)");
    if (!sys.isDiscrete() && !dtValue)
      root.at("dt", "the sample time in s (or a sampled system with system.dt, for d2c)");
    const bool toDiscrete = !sys.isDiscrete();
    const double tau = toDiscrete ? dtValue->positive() : sys.Ts;
    control::Discretization d;
    control::ContinuousPair c;
    const std::optional<std::string> failure = runDesign(spec.where, [&] {
      if (toDiscrete) d = control::c2d(sys.A, sys.B, tau);
      else c = control::d2c(sys.A, sys.B, tau);
    });
    return [sys, d, c, tau, toDiscrete, failure, hasC = spec.hasC](Output& out) {
      if (failure) throwNumerical(*failure);
      nlohmann::json& j = out.result();
      j["direction"] = toDiscrete ? "c2d" : "d2c";
      j["method"] = toDiscrete ? "zero-order hold, augmented exponential exp([A B; 0 0] dt) = [Phi Gamma; 0 I] (F.24)"
                               : "augmented principal logarithm ln([Phi Gamma; 0 I]) / dt = [A B; 0 0] (F.25)";
      j["dt"] = tau;
      if (toDiscrete) {
        j["Phi"] = toJson(d.Phi);
        j["Gamma"] = toJson(d.Gamma);
        j["poles"] = spectrumJson(control::eigenvalues(d.Phi));
      } else {
        j["A"] = toJson(c.A);
        j["B"] = toJson(c.B);
        j["poles"] = spectrumJson(control::eigenvalues(c.A));
      }
      if (hasC) {  // C and D are unchanged by the conversion (F.24c), (F.25c)
        j["C"] = toJson(sys.C);
        j["D"] = toJson(sys.D);
      }
    };
  };
  return kind;
}

}  // namespace trajkit::io

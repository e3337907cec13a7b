// design.decouple: a square linear model (as many inputs as outputs) and poles per channel ->
// Gilbert's decoupling state feedback u = −Kx + Lv with a diagonal closed-loop transfer
// matrix (spec/50 D.4, (D.61)–(D.65)), including the fixed decoupling modes.
#include "design_common.hpp"
#include "kinds.hpp"
#include "trajkit/control/decoupling.hpp"

namespace trajkit::io {

ProblemKind designDecoupleKind() {
  ProblemKind kind;
  kind.name = "design.decouple";
  kind.summary = "Gilbert decoupling: state feedback u = -Kx + Lv giving a diagonal closed-loop transfer matrix";
  kind.keys = {"system", "channel_poles", "static_gain"};
  kind.parse = [](const Value& root, const ProblemContext&) -> Job {
    const SystemSpec spec = readSystem(root, true, true);
    const control::StateSpace sys = spec.sys;
    const Value cp = root.at("channel_poles", "one pole list per output: the roots of psi_i, p_i poles each");
    std::vector<control::CVec> channelPoles;
    for (const Value& c : cp.list(1)) channelPoles.push_back(readPoles(c));
    control::Vec lambda;
    std::optional<SourceLocation> lambdaWhere;
    if (auto l = root.find("static_gain")) {
      lambda = l->vector();
      lambdaWhere = l->where();
    }
    control::GilbertResult res;
    const SourceLocation polesWhere = cp.where();
    const std::optional<std::string> failure = runDesign(spec.where, [&] {
      try {
        res = control::gilbertDecouple(sys.A, sys.B, sys.C, channelPoles, lambda);
      } catch (const Error& e) {
        // Messages about the channels' poles belong to `channel_poles`, about the gains λ to
        // `static_gain`; the rest (m ≠ r, singular Gilbert matrix, ...) to `system`.
        const std::string& msg = e.message();
        if (e.kind() == ErrorKind::BadInput && e.where().file.empty()) {
          if (lambdaWhere && msg.rfind("lambda", 0) == 0) throwBadInput(msg, *lambdaWhere);
          if (msg.rfind("channel", 0) == 0 || msg.find("pole set") != std::string::npos) throwBadInput(msg, polesWhere);
        }
        throw;
      }
    });
    return [res, failure, channelPoles](Output& out) {
      if (failure) throwNumerical(*failure);
      nlohmann::json& j = out.result();
      j["method"] = "gilbert";
      j["K"] = toJson(res.K);
      j["K_book"] = toJson(res.K_book);
      j["reference_gain"] = toJson(res.L);
      j["convention"] = "u = -K x + L v with L = reference_gain (D.65b); the book's (D.65a) writes u = K_book x + L v with K_book = -K";
      j["poles"] = spectrumJson(res.achieved);
      j["fixed_modes"] = spectrumJson(res.s.fixedModes);
      j["static_gain"] = toJson(res.lambda);
      j["relative_orders"] = res.s.d;  // d_i of (D.61a)
      j["block_sizes"] = res.s.p;      // p_1..p_m, p_{m+1} (D.63)
      j["gilbert_matrix"] = toJson(res.s.Dg);
      nlohmann::json channels = nlohmann::json::array();
      for (std::size_t i = 0; i < res.s.alpha.size() && i < channelPoles.size(); ++i)
        channels.push_back({{"poles", spectrumJson(channelPoles[i])}, {"zeros", spectrumJson(res.s.alpha[i].roots())}});
      j["channels"] = channels;  // W_ii(s) = λ_i α_i(s) / ψ_i(s) (D.64l)
    };
  };
  return kind;
}

}  // namespace trajkit::io

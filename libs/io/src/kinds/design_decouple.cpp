// design.decouple: a linear model and poles per channel -> a diagonal closed-loop transfer
// matrix, by one of
//   gilbert    Gilbert's state feedback u = −Kx + Lv (spec/50 D.4, (D.61)–(D.65)), fixed modes;
//   frequency  Wolovich's partial-state feedback u = G̃(F̃(s)x̃ + Gv) on W = C(sI − A)⁻¹B
//              (E.24)–(E.34), with the decoupling zeros (roots of det R̂) reported;
//   series     the cascade precompensator G̃W_c with W G̃ W_c = R_d P_d⁻¹ (E.21)–(E.23).
#include "design_common.hpp"
#include "kinds.hpp"
#include "trajkit/control/decoupling.hpp"
#include "trajkit/control/frequency_decoupling.hpp"

namespace trajkit::io {
namespace {

nlohmann::json polynomialJson(const control::Polynomial& p) { return p.coeffs(); }  // ascending

nlohmann::json polyMatrixJson(const control::PolyMatrix& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < M.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < M.cols(); ++j) row.push_back(polynomialJson(M(i, j)));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json transferJson(const control::TransferMatrix& W) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < W.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < W.cols(); ++j) row.push_back({{"num", polynomialJson(W(i, j).num)}, {"den", polynomialJson(W(i, j).den)}});
    rows.push_back(row);
  }
  return rows;
}

std::vector<control::Polynomial> channelPolynomials(const std::vector<control::CVec>& channelPoles) {
  std::vector<control::Polynomial> pd;
  for (const control::CVec& c : channelPoles) pd.push_back(control::Polynomial::fromRoots(c));
  return pd;
}

constexpr const char* kPolynomialNote =
    "polynomials are ascending coefficient lists [c0, c1, ...] = c0 + c1 s + ...; transfer entries {num, den}";

/// E.24–E.34 on W = C(sI − A)^{-1}B.
Job frequencyJob(const control::StateSpace& sys, const SourceLocation& systemWhere, const Value& cp,
                 const std::vector<control::CVec>& channelPoles) {
  control::FrequencyDecoupling res;
  const std::optional<std::string> failure = runDesign(systemWhere, [&] {
    try {
      res = control::decoupleByStateFeedbackFD(control::ss2tf(sys), channelPolynomials(channelPoles));
    } catch (const Error& e) {
      // A wrong degree of P_d,i is about `channel_poles`; the rest (rank B* < p, ...) about `system`.
      if (e.kind() == ErrorKind::BadInput && e.where().file.empty() && e.message().find("P_d") != std::string::npos)
        throwBadInput(e.message(), cp.where());
      throw;
    }
  });
  return [res, failure](Output& out) {
    if (failure) throwNumerical(*failure);
    const control::StateFeedbackDecouplingFD& d = res.design;
    nlohmann::json& j = out.result();
    j["method"] = "frequency";
    j["convention"] = std::string("u = Gtilde (F(s) x~ + G v), the book's sign, with the partial state x~ = P(s)^-1 u~ of W Gtilde = R P^-1 (E.26)-(E.34); ") +
                      kPolynomialNote;
    j["B_star"] = toJson(res.BstarW);
    j["relative_degrees"] = d.f;
    j["inputs"] = res.columns;  // j_1..j_p (0-based) selected by G~ (E.25)
    j["G_tilde"] = toJson(res.Gtilde);
    j["R"] = polyMatrixJson(res.factorization.R);
    j["P"] = polyMatrixJson(res.factorization.P);
    j["mcmillan_degree"] = res.factorization.mcmillanDegree;
    j["F"] = polyMatrixJson(d.Ft);
    j["G"] = toJson(d.G);
    j["R_diag"] = polyMatrixJson(d.Rdiag);
    j["P_d"] = polyMatrixJson(d.Pd);
    j["poles"] = spectrumJson(d.closedLoopPoles);
    j["decoupling_zeros"] = spectrumJson(d.decouplingZeros);
    j["unstable_decoupling_zeros"] = spectrumJson(d.unstableDecouplingZeros);
    j["closed_loop_residual"] = d.closedLoopResidual;  // (E.32) check
  };
}

/// E.21–E.23: the cascade precompensator.
Job seriesJob(const control::StateSpace& sys, const SourceLocation& systemWhere,
              const std::vector<control::CVec>& channelPoles) {
  control::SeriesDecoupler res;
  const std::optional<std::string> failure = runDesign(systemWhere, [&] {
    res = control::seriesDecoupler(control::ss2tf(sys), channelPolynomials(channelPoles));
  });
  return [res, failure](Output& out) {
    if (failure) throwNumerical(*failure);
    nlohmann::json& j = out.result();
    j["method"] = "series";
    j["convention"] = std::string("precompensator Gtilde W_c in series with the plant: W Gtilde W_c = R_d P_d^-1 (E.22); ") +
                      kPolynomialNote;
    j["inputs"] = res.columns;
    j["G_tilde"] = toJson(res.Gtilde);
    j["precompensator"] = transferJson(res.precompensator);
    j["proper"] = res.proper;
    j["R_d"] = nlohmann::json::array();
    for (const auto& p : res.Rd) j["R_d"].push_back(polynomialJson(p));
    j["P_d"] = nlohmann::json::array();
    for (const auto& p : res.Pd) j["P_d"].push_back(polynomialJson(p));
    // (E.23): exact cancellation of det R̂ cannot be relied on.
    j["decoupling_zeros"] = spectrumJson(res.decouplingZeros);
    j["unstable_decoupling_zeros"] = spectrumJson(res.unstableZeros);
  };
}

}  // namespace

ProblemKind designDecoupleKind() {
  ProblemKind kind;
  kind.name = "design.decouple";
  kind.summary = "decoupling: a diagonal closed-loop transfer matrix (Gilbert, Wolovich partial-state feedback, series)";
  kind.keys = {"system", "channel_poles", "static_gain", "method"};
  kind.parse = [](const Value& root, const ProblemContext&) -> Job {
    const SystemSpec spec = readSystem(root, true, true);
    const control::StateSpace sys = spec.sys;
    const Value cp = root.at("channel_poles", "one pole list per output: the roots of psi_i, p_i poles each");
    std::vector<control::CVec> channelPoles;
    for (const Value& c : cp.list(1)) channelPoles.push_back(readPoles(c));
    std::string method = "gilbert";
    if (auto m = root.find("method")) method = m->choice({"gilbert", "frequency", "series"});
    if (method != "gilbert") {
      if (auto l = root.find("static_gain")) l->fail("static_gain applies to method gilbert only; the " + method + " design sets each channel by its P_d");
      return method == "frequency" ? frequencyJob(sys, spec.where, cp, channelPoles) : seriesJob(sys, spec.where, channelPoles);
    }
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

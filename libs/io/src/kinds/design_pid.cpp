// design.pid: realise a state feedback u = −Kx by output feedback (spec/50 D.5, Medanic):
// projective (static output) control (D.71)–(D.78), the dynamic compensator (D.79)–(D.110),
// PI (D.111)–(D.114), PID (D.115)–(D.121) and the generalised PID (D.122). The plant is
// continuous with y = [I_m 0]x (D.66); the state feedback is placed, LQ-optimal or given.
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "design_common.hpp"
#include "kinds.hpp"
#include "trajkit/control/lqr.hpp"
#include "trajkit/control/pid_realisation.hpp"
#include "trajkit/control/pole_placement.hpp"

namespace trajkit::io {
namespace {

enum class Structure { Projective, Pi, Pid, Dynamic, Generalised };

const char* structureName(Structure s) {
  switch (s) {
    case Structure::Projective: return "projective";
    case Structure::Pi: return "pi";
    case Structure::Pid: return "pid";
    case Structure::Dynamic: return "dynamic";
    case Structure::Generalised: return "generalised";
  }
  return "";
}

// The spellings people write for the five structures, so that a near miss gets a suggestion.
Structure readStructure(const Value& v) {
  static const std::pair<const char*, const char*> aliases[] = {
      {"generalized", "generalised"}, {"generalised_pid", "generalised"}, {"generalized_pid", "generalised"},
      {"gpid", "generalised"},        {"static", "projective"},           {"output", "projective"},
      {"p", "projective"},            {"proportional", "projective"},     {"PI", "pi"},
      {"PID", "pid"},                 {"compensator", "dynamic"},         {"dynamic_compensator", "dynamic"},
  };
  const std::string s = v.isScalar() ? v.string() : std::string();
  for (const auto& [alias, name] : aliases)
    if (s == alias)
      v.fail("unknown structure '" + s + "' (did you mean '" + name +
             "'? expected one of: projective, pi, pid, dynamic, generalised)");
  const std::string c = v.choice({"projective", "pi", "pid", "dynamic", "generalised"});
  if (c == "pi") return Structure::Pi;
  if (c == "pid") return Structure::Pid;
  if (c == "dynamic") return Structure::Dynamic;
  if (c == "generalised") return Structure::Generalised;
  return Structure::Projective;
}

bool augmented(Structure s) { return s == Structure::Pi || s == Structure::Pid || s == Structure::Generalised; }

bool isReal(control::Complex v) { return std::abs(v.imag()) <= 1e-9 * std::max(1.0, std::abs(v)); }

// The library's match tolerance for a requested eigenvalue (eigRealBasis, D.69).
bool sameEigenvalue(control::Complex a, control::Complex b) { return std::abs(a - b) <= 1e-8 * std::max(1.0, std::abs(b)); }

// The state feedback u = −Kx of (D.67) / (D.112) for the pair (A, B): `poles` (placed),
// `weights: {Q, R}` (continuous LQ) or `K` directly; exactly one of them.
struct StateFeedback {
  MatX K;
  std::string source;
  control::CVec poles;  ///< eig(A − BK)
};

StateFeedback readStateFeedback(const Value& root, const MatX& A, const MatX& B, const std::string& stateText) {
  const Eigen::Index n = A.rows(), r = B.cols();
  int given = 0;
  for (const char* k : {"poles", "weights", "K"}) given += root.has(k) ? 1 : 0;
  if (given != 1) {
    const std::string what = "the state feedback u = -Kx for " + stateText + ": exactly one of poles (placed), weights {Q, R} (LQ) or K";
    if (given == 0) root.at("poles", what);
    (root.has("K") ? root.at("K", "") : root.at("weights", "")).fail("give only one of poles, weights and K (" + what + ")");
  }
  StateFeedback fb;
  if (auto pv = root.find("poles")) {
    fb.source = "poles";
    const control::CVec poles = readPoles(*pv);
    if (poles.size() != n)
      pv->fail("expected " + std::to_string(n) + " poles, one per component of " + stateText + ", got " +
               std::to_string(poles.size()));
    control::PolePlacementResult res;
    if (auto failure = runDesign(pv->where(), [&] { res = control::placePoles(A, B, poles); })) throwNumerical(*failure);
    fb.K = res.K;
  } else if (auto w = root.find("weights")) {
    fb.source = "weights";
    w->allowKeys({"Q", "R"});
    const Value q = w->at("Q", "the state weight (one row and column per component of " + stateText + ")");
    const Value rv = w->at("R", "the r x r input weight");
    const MatX Q = readDesignMatrix(q), R = readDesignMatrix(rv);
    requireShape(q, Q, n, n, "the state weight Q on " + stateText);
    requireShape(rv, R, r, r, "the input weight R");
    requirePositiveSemidefinite(q, Q, "the state weight Q");
    requirePositiveDefinite(rv, R, "the input weight R");
    control::LqrResult res;
    if (auto failure = runDesign(w->where(), [&] { res = control::lqr(A, B, Q, R); })) throwNumerical(*failure);
    fb.K = res.K;
  } else {
    fb.source = "K";
    const Value kv = root.at("K", "");
    fb.K = readDesignMatrix(kv);
    requireShape(kv, fb.K, r, n, "the state feedback K of u = -Kx (one row per input, one column per component of " + stateText + ")");
  }
  fb.poles = control::eigenvalues(A - B * fb.K);
  return fb;
}

// `count` eigenvalues of the closed loop F (spectrum `eig`): a list written to ~9 digits, or
// `dominant` (the slowest ones, largest real part first, a conjugate pair never split).
// Entries already taken by an earlier selection (`taken`) are not available again.
control::CVec readSelection(const Value& v, const control::CVec& eig, Eigen::Index count, bool exactCount,
                            const std::string& what, const std::string& countText, const std::string& loopText,
                            std::vector<bool>& taken) {
  std::vector<Eigen::Index> chosen;
  if (v.isScalar() && v.string() == "dominant") {
    std::vector<Eigen::Index> order;
    for (Eigen::Index i = 0; i < eig.size(); ++i)
      if (!taken[static_cast<std::size_t>(i)]) order.push_back(i);
    std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return eig(a).real() > eig(b).real(); });
    if (static_cast<Eigen::Index>(order.size()) < count)
      v.fail(what + ": only " + std::to_string(order.size()) + " eigenvalues of " + loopText + " are left, " +
             std::to_string(count) + " are needed");
    chosen.assign(order.begin(), order.begin() + count);
    if (count > 0 && count < static_cast<Eigen::Index>(order.size()) && !isReal(eig(order[count - 1])) &&
        sameEigenvalue(eig(order[count]), std::conj(eig(order[count - 1]))))
    {
      control::CVec pair(2);
      pair << eig(order[count - 1]), eig(order[count]);
      v.fail(what + ": the " + std::to_string(count) + " dominant eigenvalues of " + loopText +
             " would split the conjugate pair " + control::formatSpectrum(pair) + "; list the eigenvalues explicitly");
    }
  } else {
    if (!v.isSequence()) v.fail("expected a list of eigenvalues (numbers and {re, im} pairs) or 'dominant'");
    const control::CVec want = readPoles(v);
    const std::vector<Value> items = v.list();
    if (exactCount && want.size() != count)
      v.fail(what + " must hold exactly " + std::to_string(count) + " eigenvalues of " + loopText + " (" + countText + "), got " +
             std::to_string(want.size()));
    for (Eigen::Index i = 0; i < want.size(); ++i) {
      Eigen::Index best = -1;
      for (Eigen::Index j = 0; j < eig.size(); ++j)
        if (!taken[static_cast<std::size_t>(j)] && std::find(chosen.begin(), chosen.end(), j) == chosen.end() &&
            (best < 0 || std::abs(eig(j) - want(i)) < std::abs(eig(best) - want(i))))
          best = j;
      if (best < 0 || !sameEigenvalue(want(i), eig(best))) {
        control::CVec one(1);
        one(0) = want(i);
        const std::string text = control::formatSpectrum(one);  // "{x}"
        bool usedAlready = false;
        for (Eigen::Index j = 0; j < eig.size(); ++j) usedAlready = usedAlready || sameEigenvalue(want(i), eig(j));
        if (usedAlready)
          items[static_cast<std::size_t>(i)].fail(text.substr(1, text.size() - 2) + " is selected twice (in " + what +
                                                  " or an earlier selection); the eigenvalues of " + loopText + " are " +
                                                  control::formatSpectrum(eig));
        items[static_cast<std::size_t>(i)].fail(
            text.substr(1, text.size() - 2) + " is not an eigenvalue of " + loopText + " " + control::formatSpectrum(eig) +
            " (within 1e-8 relative; write it to 9 or more digits, or use 'dominant')");
      }
      chosen.push_back(best);
    }
  }
  control::CVec out(static_cast<Eigen::Index>(chosen.size()));
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    out(static_cast<Eigen::Index>(i)) = eig(chosen[i]);
    taken[static_cast<std::size_t>(chosen[i])] = true;
  }
  return out;
}

// The basis of the compensator state (D.108): the book leaves W_p free; the result uses the
// Λ_p eigenvectors of a real eigenvalue scaled so that the largest entry of their output part
// U (D.86) is 1 (REF-D5c: (1, λ, λ²)), i.e. W_p = diag(those entries) relative to the
// library's unit eigenvectors; a complex pair keeps its (D.70) basis. The same scaling of the
// Λ_m eigenvectors (output part Y) fixes 𝐋 = W_p⁻¹W_m (D.92), the only other basis-dependent
// quantity reported.
MatX outputScaling(const control::RealEigenBasis& b, Eigen::Index outputs) {
  const Eigen::Index p = b.X.cols();
  MatX W = MatX::Identity(p, p);
  const MatX U = b.X.topRows(outputs);
  for (Eigen::Index i = 0; i < p; ++i) {
    const bool paired = (i + 1 < p && b.Lambda(i, i + 1) != 0.0) || (i > 0 && b.Lambda(i, i - 1) != 0.0);
    if (paired) continue;
    Eigen::Index k;
    U.col(i).cwiseAbs().maxCoeff(&k);
    if (std::abs(U(k, i)) > 1e-12 * std::max(1.0, b.X.col(i).norm())) W(i, i) = U(k, i);
  }
  return W;
}

double maxRealPart(const control::CVec& v) {
  return v.size() == 0 ? -std::numeric_limits<double>::infinity() : v.real().maxCoeff();
}

nlohmann::json p0DesignJson(const control::P0Design& d) {
  return {{"rank_B0", d.rankB0},           {"rank_A12", d.rankA12},
          {"output_directions", d.outputDirections}, {"placed", d.placed},
          {"level1", spectrumJson(d.level1)}, {"level2", spectrumJson(d.level2)}};
}

}  // namespace

ProblemKind designPidKind() {
  ProblemKind kind;
  kind.name = "design.pid";
  kind.summary = "state feedback realised by output feedback (Medanic): projective, dynamic compensator, PI, PID, generalised PID";
  kind.keys = {"system", "structure", "poles", "weights", "K", "keep", "compensator_poles", "P0",
               "residual_targets", "residual_bound", "max_order"};
  kind.parse = [](const Value& root, const ProblemContext&) -> Job {
    const SystemSpec spec = readSystem(root, true, true);
    const Value sv = root.at("system", "");
    if (auto dt = sv.find("dt"))
      dt->fail("design.pid is for a continuous model (D.66; the PI integrator is z' = y): remove dt");
    if (auto d = sv.find("D"))
      if (spec.sys.D.cwiseAbs().maxCoeff() != 0.0)
        d->fail("design.pid needs a strictly proper plant, y = [I_m 0] x (D.66): D must be zero");
    const MatX A = spec.sys.A, B = spec.sys.B, C = spec.sys.C;
    const Eigen::Index n = A.rows(), m = C.rows();
    {
      const Value cv = sv.at("C", "");
      MatX standard = MatX::Zero(m, n);
      if (m >= 1 && m <= n) standard.leftCols(m) = MatX::Identity(m, m);
      if (m < 1 || m > n || C != standard)
        cv.fail("expected C = [I_m 0] (D.66: the outputs are the first m = " + std::to_string(m) +
                " states, n = " + std::to_string(n) + "); transform the model to the observable form first");
    }
    const Value structureValue = root.at("structure", "projective | pi | pid | dynamic | generalised");
    const Structure structure = readStructure(structureValue);
    const bool compensated = structure == Structure::Dynamic || structure == Structure::Generalised;
    for (const char* k : {"compensator_poles", "P0", "residual_targets"})
      if (!compensated && root.has(k))
        root.at(k, "").fail(std::string("key '") + k + "' applies to structure dynamic or generalised only");
    for (const char* k : {"residual_bound", "max_order"})
      if (structure != Structure::Generalised && root.has(k))
        root.at(k, "").fail(std::string("key '") + k + "' applies to structure generalised only");
    if (structure == Structure::Pid && n < 2 * m)
      structureValue.fail("structure pid needs n >= 2m (y, its integral and its derivative are 3m outputs of the n + m "
                          "augmented states), got n = " + std::to_string(n) + ", m = " + std::to_string(m));
    if (compensated && n == m)
      structureValue.fail(std::string("structure ") + structureName(structure) +
                          " needs n > m: with n = m there is no residual spectrum to move; use " +
                          (structure == Structure::Dynamic ? "projective" : "pi"));

    // The plant the state feedback is designed for: x, or x_1 = [∫y; x] with (D.111)
    // A_1 = [0 C; 0 A], B_1 = [0; B].
    MatX Af = A, Bf = B;
    if (augmented(structure)) {
      Af = MatX::Zero(n + m, n + m);
      Af.topRightCorner(m, n) = C;
      Af.bottomRightCorner(n, n) = A;
      Bf = MatX::Zero(n + m, B.cols());
      Bf.bottomRows(n) = B;
    }
    const std::string stateText = augmented(structure) ? "the PI-augmented state x_1 = [integral of y; x] (n + m = " +
                                                             std::to_string(n + m) + " states)"
                                                       : "the plant state x (n = " + std::to_string(n) + " states)";
    const std::string loopText = augmented(structure) ? "A_1 - B_1 K_1" : "A - B K";
    const StateFeedback fb = readStateFeedback(root, Af, Bf, stateText);

    std::vector<bool> taken(static_cast<std::size_t>(fb.poles.size()), false);
    // Kept eigenpairs: m (projective, dynamic's Λ_m), 2m (PI, generalised), 3m (PID).
    const int multiple = structure == Structure::Pid ? 3 : augmented(structure) ? 2 : 1;
    const Eigen::Index keepCount = multiple * m;
    const std::string countText = (multiple == 1 ? std::string("m") : std::to_string(multiple) + "m") + " for structure " +
                                  structureName(structure) + ", m = " + std::to_string(m);
    const Value keepValue = root.at("keep", "the " + std::to_string(keepCount) + " eigenvalues of " + loopText +
                                                " to preserve (a list, or 'dominant')");
    const control::CVec keep = readSelection(keepValue, fb.poles, keepCount, true, "keep", countText, loopText, taken);

    control::CVec lambdaP;
    std::optional<Value> lpValue = root.find("compensator_poles");
    if (lpValue) {
      // Dynamic: Λ_p exactly; generalised with a given P0: Λ_p exactly; automatic: candidates.
      const bool automatic = structure == Structure::Generalised && !root.has("P0");
      if (!automatic) {
        if (lpValue->isScalar() && lpValue->string() == "dominant")
          lpValue->fail("with an explicit P0 (or for structure dynamic) list the compensator poles Lambda_p; 'dominant' needs their number");
      }
      const Eigen::Index count = lpValue->isSequence() ? static_cast<Eigen::Index>(lpValue->list().size()) : 0;
      if (lpValue->isSequence() && (count < 1 || count > n - m) && !automatic)
        lpValue->fail("expected 1 to n - m = " + std::to_string(n - m) + " compensator poles Lambda_p (p = dim z), got " +
                      std::to_string(count));
      lambdaP = readSelection(*lpValue, fb.poles, count, false, "compensator_poles", "p = dim z", loopText, taken);
    } else if (structure == Structure::Dynamic || (structure == Structure::Generalised && root.has("P0"))) {
      root.at("compensator_poles", "Lambda_p: the p eigenvalues of " + loopText + " that the compensator state z keeps (D.83)");
    }
    const Eigen::Index p = lambdaP.size();
    const Eigen::Index y1 = structure == Structure::Generalised ? 2 * m : m;  // compensator input dimension

    std::optional<MatX> P0given;
    std::optional<Value> p0Value = root.find("P0");
    if (p0Value) {
      P0given = readDesignMatrix(*p0Value);
      requireShape(*p0Value, *P0given, p, y1, "P0 (the fictitious-loop gain, u_hat = P0 y_hat (D.102): p x " +
                                                   std::string(structure == Structure::Generalised ? "2m" : "m") + ")");
    }
    control::CVec targets;
    std::optional<Value> targetValue = root.find("residual_targets");
    if (targetValue) {
      if (p0Value) targetValue->fail("give either P0 or residual_targets (the poles P0 is designed to place), not both");
      targets = readPoles(*targetValue);
    }
    if (structure == Structure::Dynamic && !p0Value && !targetValue)
      root.at("residual_targets", "the residual poles to place through P0 (Seraji, D.6), or P0 itself");
    control::GeneralisedPIDOptions gopt;
    if (auto b = root.find("residual_bound")) {
      if (p0Value) b->fail("residual_bound applies to the automatic design (without P0)");
      gopt.residualRealPartBound = b->number();
    }
    if (auto mo = root.find("max_order")) {
      if (p0Value) mo->fail("max_order applies to the automatic design (without P0)");
      const int k = mo->integer();
      if (k < 1 || k > n - m) mo->fail("expected a largest order p between 1 and n - m = " + std::to_string(n - m) + ", got " + std::to_string(k));
      gopt.maxOrder = k;
    }
    gopt.residualTargets = targets;

    // Library messages about P0 go to its key (or to residual_targets for the P0 design),
    // the rest (singular C X_m, Y, a split conjugate pair, ...) to `keep`.
    const SourceLocation keepWhere = keepValue.where();
    const std::optional<SourceLocation> p0Where = p0Value ? std::optional(p0Value->where()) : std::nullopt;
    const std::optional<SourceLocation> targetWhere = targetValue ? std::optional(targetValue->where()) : std::nullopt;
    const SourceLocation structureWhere = structureValue.where();
    auto route = [&](auto&& f) {
      return runDesign(keepWhere, [&] {
        try {
          f();
        } catch (const Error& e) {
          const std::string& msg = e.message();
          if (e.kind() == ErrorKind::BadInput && e.where().file.empty()) {
            if (msg.rfind("P0 design", 0) == 0) throwBadInput(msg, targetWhere ? *targetWhere : structureWhere);
            if (msg.find("P0") != std::string::npos)
              throwBadInput(msg, p0Where ? *p0Where : targetWhere ? *targetWhere : structureWhere);
            if (msg.find("D_1") != std::string::npos || msg.find("n + m") != std::string::npos) throwBadInput(msg, structureWhere);
          }
          throw;
        }
      });
    };

    nlohmann::json j;
    j["time"] = "continuous";
    j["structure"] = structureName(structure);
    j["state_feedback"] = {{"source", fb.source}, {"state", augmented(structure) ? "x_1 = [integral of y; x]" : "x"},
                           {"K", toJson(fb.K)}, {"poles", spectrumJson(fb.poles)}};
    j["keep"] = spectrumJson(keep);
    control::CVec poles, residual, preserved = keep;  // preserved: Λ_m, and Λ_p for a compensator
    std::optional<std::string> failure;
    switch (structure) {
      case Structure::Projective: {
        control::ProjectiveResult res;
        failure = route([&] { res = control::projectiveControl(A, B, C, fb.K, keep); });
        if (failure) break;
        j["convention"] = "u = -A_P y (D.71), A_P = K X_m (C X_m)^-1; library sign u = -K x (D.67)";
        j["A_P"] = toJson(res.Ky);
        j["N"] = toJson(res.N);    // (D.76)
        j["A_r"] = toJson(res.Ar);  // (D.77)
        poles = control::eigenvalues(res.Acl);
        residual = res.residual;
        break;
      }
      case Structure::Pi: {
        control::PIResult res;
        failure = route([&] { res = control::piProjective(A, B, C, fb.K, keep); });
        if (failure) break;
        j["convention"] = "u = -A_P y - A_I integral(y) (D.111)-(D.114); K_1 = [K_z K_y K_(n-m)] for x_1 = [integral of y; x]; library sign u = -K x";
        j["A_P"] = toJson(res.AP);
        j["A_I"] = toJson(res.AI);
        poles = control::eigenvalues(res.Acl);
        residual = res.residual;
        break;
      }
      case Structure::Pid: {
        control::PIDResult res;
        failure = route([&] { res = control::pidProjective(A, B, C, fb.K, keep); });
        if (failure) break;
        j["convention"] = "u = -A_P y - A_I integral(y) - A_D dy/dt (D.115)-(D.121), [A_I A_P A_D] = K_hat (I - D_1 K_hat)^-1; "
                          "library sign u = -K x";
        j["A_P"] = toJson(res.AP);
        j["A_I"] = toJson(res.AI);
        j["A_D"] = toJson(res.AD);
        j["K_hat"] = toJson(res.Khat);  // (D.120) u = −K̂_1 [∫y; y; CAx]
        poles = control::eigenvalues(res.Acl);
        residual = res.residual;
        break;
      }
      case Structure::Dynamic: {
        control::DynamicCompensator dc;
        std::optional<control::P0Design> p0d;
        MatX W, P0lib;
        failure = route([&] {
          const control::FictitiousSystem f = control::projectiveFictitious(A, B, C, fb.K, lambdaP, keep);
          W = outputScaling(f.p, m);
          if (P0given) {
            P0lib = W.inverse() * *P0given;  // P0 is written in the result's basis
          } else {
            p0d = control::placeP0Seraji(f, targets);
            P0lib = p0d->P0;
          }
          dc = control::dynamicProjectiveCompensator(A, B, C, fb.K, lambdaP, keep, P0lib, W);
        });
        if (failure) break;
        const control::FictitiousSystem& f = dc.fictitious;
        const MatX Winv = W.inverse();
        j["convention"] = "z' = H z + D y, u = -K_z z - K_y y (D.110); fictitious loop u_hat = P0 y_hat, A_r1 = A_r + B0 P0 A_12 "
                          "(D.102, positive sign); library sign u = -K x";
        j["compensator_basis"] = "eigenvectors of real eigenvalues in Lambda_p and Lambda_m scaled so that the largest entry of their output part is 1 (W_p of D.108)";
        j["compensator_poles"] = spectrumJson(lambdaP);
        j["H"] = toJson(dc.H);
        j["D"] = toJson(dc.D);
        j["K_z"] = toJson(dc.Kz);
        j["K_y"] = toJson(dc.Ky);
        j["P0"] = toJson(MatX(W * P0lib));
        j["L_bold"] = toJson(MatX(W * dc.Lbold * outputScaling(f.m, m).inverse()));  // (D.103)
        j["N"] = toJson(f.N);                      // (D.96)
        j["N_m"] = toJson(dc.Nm);                  // (D.100)
        j["N_p"] = toJson(dc.Np);                  // (D.101)
        j["A_r"] = toJson(f.Ar);                   // (D.97)
        j["B0"] = toJson(MatX(f.B0 * Winv));       // (D.98)
        j["A_12"] = toJson(f.A12);
        j["A_r1"] = toJson(dc.Ar1);                // (D.102)
        j["static_residual"] = spectrumJson(control::eigenvalues(f.Ar));
        if (p0d) j["p0_design"] = p0DesignJson(*p0d);
        poles = dc.achieved;
        residual = control::eigenvalues(dc.Ar1);
        preserved = control::CVec(keep.size() + lambdaP.size());
        preserved << keep, lambdaP;
        break;
      }
      case Structure::Generalised: {
        control::GeneralisedPIDResult g;
        std::optional<control::GeneralisedPIDDesign> design;
        control::FictitiousSystem f;
        MatX W, P0lib;
        failure = route([&] {
          control::CVec lp = lambdaP;
          if (P0given) {
            f = control::generalisedPidFictitious(A, B, C, fb.K, lp, keep);
            W = outputScaling(f.p, 2 * m);
            P0lib = W.inverse() * *P0given;
          } else {
            design = control::designGeneralisedPid(A, B, C, fb.K, keep, lambdaP, gopt);
            lp = design->lambdaP;
            P0lib = design->p0.P0;
            f = control::generalisedPidFictitious(A, B, C, fb.K, lp, keep);
            W = outputScaling(f.p, 2 * m);
          }
          g = control::generalisedPid(A, B, C, fb.K, lp, keep, P0lib, W);
        });
        if (failure) break;
        const MatX Winv = W.inverse();
        const control::CVec lp = design ? design->lambdaP : lambdaP;
        j["convention"] = "u = -A_P y - A_I integral(y) - A_z z_1, z_1' = H z_1 + D_z integral(y) + D_y y (D.122), D = [D_z D_y]; "
                          "fictitious loop u_hat = P0 y_hat (D.102, positive sign); library sign u = -K x";
        j["compensator_basis"] = "eigenvectors of real eigenvalues in Lambda_p and Lambda_m scaled so that the largest entry of their output part is 1 (W_p of D.108)";
        j["order"] = lp.size();
        j["compensator_poles"] = spectrumJson(lp);
        j["A_P"] = toJson(g.AP);
        j["A_I"] = toJson(g.AI);
        j["A_z"] = toJson(g.Az);
        j["H"] = toJson(g.H);
        MatX D(g.Dz.rows(), g.Dz.cols() + g.Dy.cols());
        D << g.Dz, g.Dy;
        j["D"] = toJson(D);
        j["D_z"] = toJson(g.Dz);
        j["D_y"] = toJson(g.Dy);
        j["P0"] = toJson(MatX(W * P0lib));
        j["A_r"] = toJson(f.Ar);
        j["B0"] = toJson(MatX(f.B0 * Winv));
        j["A_12"] = toJson(f.A12);
        j["static_residual"] = spectrumJson(control::eigenvalues(f.Ar));  // the plain PI residual
        if (design) {
          j["p0_design"] = p0DesignJson(design->p0);
          nlohmann::json attempts = nlohmann::json::array();
          for (const control::GeneralisedPIDAttempt& a : design->attempts) {
            nlohmann::json aj = {{"p", a.p}, {"rank_B0", a.rankB0}, {"rank_A12", a.rankA12}, {"placed", a.placed}};
            aj["max_residual_real_part"] = std::isfinite(a.maxResidualRealPart) ? nlohmann::json(a.maxResidualRealPart) : nlohmann::json(nullptr);
            aj["result"] = a.failure.empty() ? std::string("accepted") : a.failure;
            attempts.push_back(aj);
          }
          j["attempts"] = attempts;
        }
        poles = g.achieved;
        residual = g.residual;
        preserved = control::CVec(keep.size() + lp.size());
        preserved << keep, lp;
        break;
      }
    }
    if (!failure) {
      j["poles"] = spectrumJson(poles);
      j["residual"] = spectrumJson(residual);
      j["stable"] = maxRealPart(poles) < 0.0;
      // (D.78): acceptable only if the residual spectrum is stable and non-dominant.
      j["residual_stable"] = maxRealPart(residual) < 0.0;
      double slowestKept = std::numeric_limits<double>::infinity();
      for (Eigen::Index i = 0; i < preserved.size(); ++i) slowestKept = std::min(slowestKept, preserved(i).real());
      j["residual_non_dominant"] = residual.size() == 0 || maxRealPart(residual) < slowestKept;
    }
    return [j, failure](Output& out) {
      if (failure) throwNumerical(*failure);
      out.result() = j;
    };
  };
  return kind;
}

}  // namespace trajkit::io

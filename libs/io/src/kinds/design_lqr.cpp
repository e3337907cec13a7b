// design.lqr: a linear model and LQ weights -> the optimal state feedback u = −Kx (CARE for a
// continuous model, DARE when the model has a sample time), spec/50 G.
#include "design_common.hpp"
#include "kinds.hpp"
#include "trajkit/control/lqr.hpp"

#include <Eigen/Eigenvalues>

namespace trajkit::io {

ProblemKind designLqrKind() {
  ProblemKind kind;
  kind.name = "design.lqr";
  kind.summary = "LQ regulator: gain K (u = -Kx) and Riccati solution S, continuous (CARE) or discrete (DARE)";
  kind.keys = {"system", "weights", "method"};
  kind.parse = [](const Value& root, const ProblemContext&) -> Job {
    const SystemSpec spec = readSystem(root, true, false);
    const control::StateSpace& sys = spec.sys;
    const Eigen::Index n = sys.A.rows(), r = sys.B.cols();
    const Value w = root.at("weights", "the LQ weights {Q: n x n, R: r x r, N: n x r (optional)}");
    w.allowKeys({"Q", "R", "N"});
    const Value q = w.at("Q", "the n x n state weight"), rv = w.at("R", "the r x r input weight");
    const MatX Q = readDesignMatrix(q), R = readDesignMatrix(rv);
    requireShape(q, Q, n, n, "the state weight Q");
    requireShape(rv, R, r, r, "the input weight R");
    requirePositiveSemidefinite(q, Q, "the state weight Q");
    requirePositiveDefinite(rv, R, "the input weight R");
    MatX N;
    if (auto nv = w.find("N")) {
      N = readDesignMatrix(*nv);
      requireShape(*nv, N, n, r, "the cross weight N");
      // The cost is convex only when [Q N; Nᵀ R] ⪰ 0, i.e. Q − NR⁻¹Nᵀ ⪰ 0.
      MatX J(n + r, n + r);
      J << Q, N, N.transpose(), R;
      const Eigen::SelfAdjointEigenSolver<MatX> es(0.5 * (J + J.transpose()), Eigen::EigenvaluesOnly);
      if (es.eigenvalues()(0) < -1e-10 * std::max(1.0, es.eigenvalues().cwiseAbs().maxCoeff()))
        nv->fail("expected a cross weight N with [Q N; N^T R] positive semidefinite (a convex cost), but its smallest eigenvalue is " +
                 formatNumber(es.eigenvalues()(0), 10));
    }
    control::RiccatiOptions options;
    options.method = readRiccatiMethod(root.find("method"), sys.isDiscrete());
    control::LqrResult res;
    const std::optional<std::string> failure =
        runDesign(w.where(), [&] { res = control::lqr(sys, Q, R, N, options); });
    return [res, failure, discrete = sys.isDiscrete()](Output& out) {
      if (failure) throwNumerical(*failure);
      nlohmann::json& j = out.result();
      j["time"] = discrete ? "discrete" : "continuous";
      j["equation"] = discrete ? "DARE" : "CARE";
      j["K"] = toJson(res.K);
      j["S"] = toJson(res.S);
      j["K_book"] = toJson(res.Kbook);
      j["convention"] = discrete
          ? "u = -K x, closed loop A - B K; the book's (G.38) uses the same form, K_book = K"
          : "u = -K x, closed loop A - B K; the book's (G.14) writes u = K_book x with K_book = -R^-1 B^T S = -K";
      j["poles"] = spectrumJson(res.poles);
      addRiccatiSummary(j, res.summary);
    };
  };
  return kind;
}

}  // namespace trajkit::io

// design.kalman: a linear model and noise covariances -> the steady-state Kalman estimator.
// Discrete model (dt given): the one-step predictor of spec/50 H (H.22) at steady state, from
// the dual DARE; continuous model: the Kalman–Bucy filter from the dual CARE
//   AP + PAᵀ − (PCᵀ + S)R⁻¹(CP + Sᵀ) + Q = 0,  L = (PCᵀ + S)R⁻¹,
// the same duality as H (the LQ Riccati equation of (Aᵀ, Cᵀ, Q, R) with cross term S).
// Noise model: x⁺ (or ẋ) = Ax + Bu + Gw, y = Cx + Du + v, E wwᵀ = Qn, E vvᵀ = Rn, E wvᵀ = Nn,
// so the library's covariances are Q = G Qn Gᵀ and S = G Nn.
#include <Eigen/Eigenvalues>

#include "design_common.hpp"
#include "kinds.hpp"
#include "trajkit/control/kalman.hpp"
#include "trajkit/control/riccati.hpp"

namespace trajkit::io {

ProblemKind designKalmanKind() {
  ProblemKind kind;
  kind.name = "design.kalman";
  kind.summary = "steady-state Kalman estimator: gain L and error covariance P (discrete predictor or Kalman-Bucy)";
  kind.keys = {"system", "noise", "method"};
  kind.parse = [](const Value& root, const ProblemContext&) -> Job {
    const SystemSpec spec = readSystem(root, false, true);
    const control::StateSpace& sys = spec.sys;
    const Eigen::Index n = sys.A.rows(), m = sys.C.rows();
    const Value noise = root.at("noise", "the noise model {G: n x q (default I), Qn: q x q, Rn: m x m, Nn: q x m (optional)}");
    noise.allowKeys({"G", "Qn", "Rn", "Nn"});
    MatX G = MatX::Identity(n, n);
    if (auto g = noise.find("G")) {
      G = readDesignMatrix(*g);
      if (G.rows() != n)
        g->fail("expected G with one row per state (n = " + std::to_string(n) + "), got " + std::to_string(G.rows()) + "x" +
                std::to_string(G.cols()));
    }
    const Eigen::Index q = G.cols();
    const Value qv = noise.at("Qn", "the process-noise covariance E w w^T"), rv = noise.at("Rn", "the measurement-noise covariance E v v^T");
    const MatX Qn = readDesignMatrix(qv), Rn = readDesignMatrix(rv);
    requireShape(qv, Qn, q, q, "the process-noise covariance Qn");
    requireShape(rv, Rn, m, m, "the measurement-noise covariance Rn");
    requirePositiveSemidefinite(qv, Qn, "the process-noise covariance Qn");
    requirePositiveDefinite(rv, Rn, "the measurement-noise covariance Rn");
    MatX Nn = MatX::Zero(q, m);
    if (auto nv = noise.find("Nn")) {
      Nn = readDesignMatrix(*nv);
      requireShape(*nv, Nn, q, m, "the cross-covariance Nn");
      MatX J(q + m, q + m);  // the joint covariance of (w, v) must be ⪰ 0
      J << Qn, Nn, Nn.transpose(), Rn;
      const Eigen::SelfAdjointEigenSolver<MatX> es(0.5 * (J + J.transpose()), Eigen::EigenvaluesOnly);
      if (es.eigenvalues()(0) < -1e-10 * std::max(1.0, es.eigenvalues().cwiseAbs().maxCoeff()))
        nv->fail("expected a cross-covariance Nn with the joint covariance [Qn Nn; Nn^T Rn] positive semidefinite, but its smallest eigenvalue is " +
                 formatNumber(es.eigenvalues()(0), 10));
    }
    const MatX Q = 0.5 * (G * Qn * G.transpose() + (G * Qn * G.transpose()).transpose()), S = G * Nn;
    control::RiccatiOptions options;
    options.method = readRiccatiMethod(root.find("method"), sys.isDiscrete());
    const bool discrete = sys.isDiscrete();
    control::KalmanSteadyState res;
    const std::optional<std::string> failure = runDesign(noise.where(), [&] {
      if (discrete) {
        res = control::steadyStateKalman(sys.A, sys.C, Q, Rn, S, options);
      } else {
        control::RiccatiSolution dual = control::care(sys.A.transpose(), sys.C.transpose(), Q, Rn, S, options);
        res.Sigma = dual.P;
        res.G = dual.K.transpose();  // L = (PCᵀ + S)R⁻¹ = K_dualᵀ
        res.poles = dual.summary.closedLoopPoles;  // eig(Aᵀ − CᵀK_dual) = eig(A − LC)
        res.summary = dual.summary;
      }
    });
    return [res, failure, discrete](Output& out) {
      if (failure) throwNumerical(*failure);
      nlohmann::json& j = out.result();
      j["time"] = discrete ? "discrete" : "continuous";
      j["equation"] = discrete ? "dual DARE (A^T, C^T, G Qn G^T, Rn, G Nn)" : "dual CARE (A^T, C^T, G Qn G^T, Rn, G Nn)";
      j["L"] = toJson(res.G);
      j["P"] = toJson(res.Sigma);
      if (discrete) {
        j["L_filter"] = toJson(res.Kf);
        j["P_filter"] = toJson(res.SigmaFiltered);
        j["convention"] = "one-step predictor x_{k+1} = A x_k + B u_k + L (y_k - C x_k) (H.22); the book's G_k is L, its Sigma is P; "
                          "filtered form x_{k|k} = x_k + L_filter (y_k - C x_k) with covariance P_filter";
      } else {
        j["convention"] = "Kalman-Bucy filter dx/dt = A x + B u + L (y - C x); P is the steady error covariance";
      }
      j["poles"] = spectrumJson(res.poles);
      addRiccatiSummary(j, res.summary);
    };
  };
  return kind;
}

}  // namespace trajkit::io

// The exact Hessian of the collocation Lagrangian (§O2.10): against central differences of the
// exact gradient of the Lagrangian (σ∇f + Jᵀλ, both checked against finite differences in
// test_transcription.cpp), Ipopt's own second-order derivative test, and the §O2.10 table's
// behaviour (minimum energy at fixed T: few iterations with the exact Hessian, the same optimum
// as L-BFGS).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "collocation_fixtures.hpp"
#include "trajkit/optimize/collocation_functions.hpp"
#include "trajkit/optimize/collocation_hessian.hpp"

namespace trajkit::optimize {
namespace {

void checkHessian(const Transcription& tr, const Robot& robot, const ObjectiveWeights& w, unsigned seed) {
  const int n = tr.dof();
  const DynamicsOptions dyn{};
  ObjectiveScales sc{VecX::Constant(n, 0.3), VecX::Constant(n, 0.7), VecX::Constant(n, 1.3)};
  CollocationFunctions fn(tr, robot, dyn, w, sc);
  CollocationHessian hess(tr, robot, dyn, w, sc);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), T(0.5, 2);
  const int nv = tr.numVariables(), m = tr.numConstraints();
  std::vector<double> z(static_cast<std::size_t>(nv)), lambda(static_cast<std::size_t>(m));
  for (int i = 0; i < nv; ++i) z[i] = i < tr.numPhases() ? T(rng) : u(rng);
  for (double& l : lambda) l = u(rng);
  const double sigma = 0.7;
  // ∇L(z) = σ ∇f + Jᵀλ
  std::vector<double> J(static_cast<std::size_t>(tr.jacobianNonzeros())), grad(z.size());
  const auto gradL = [&](std::vector<double> x) {
    fn.jacobian(x.data(), J.data());
    fn.gradient(x.data(), grad.data());
    VecX g(nv);
    for (int i = 0; i < nv; ++i) g[i] = sigma * grad[i];
    for (int k = 0; k < tr.jacobianNonzeros(); ++k) g[tr.jacobianCols()[k]] += J[k] * lambda[tr.jacobianRows()[k]];
    return g;
  };
  std::vector<double> H(static_cast<std::size_t>(hess.nonzeros()));
  hess.values(z.data(), sigma, lambda.data(), H.data());
  MatX dense = MatX::Zero(nv, nv);
  std::set<std::pair<int, int>> seen;
  for (int k = 0; k < hess.nonzeros(); ++k) {
    const int r = hess.rows()[k], c = hess.cols()[k];
    ASSERT_GE(r, c);
    ASSERT_TRUE(seen.insert({r, c}).second) << "pair (" << r << ", " << c << ") given twice";
    dense(r, c) = dense(c, r) = H[k];
  }
  const double step = 1e-6;
  double worst = 0;
  for (int j = 0; j < nv; ++j) {
    if (j < tr.numPhases() && !tr.phaseTimeFree(j)) continue;  // a fixed T_φ: Ipopt removes it
    std::vector<double> zp = z, zm = z;
    zp[j] += step, zm[j] -= step;
    const VecX col = (gradL(zp) - gradL(zm)) / (2 * step);
    for (int i = 0; i < nv; ++i) {
      if (i < tr.numPhases() && !tr.phaseTimeFree(i)) continue;
      const double err = std::abs(dense(i, j) - col[i]) / std::max(1.0, std::abs(col[i]));
      worst = std::max(worst, err);
      ASSERT_LE(err, 2e-6) << "entry (" << i << ", " << j << "): exact " << dense(i, j) << ", differences " << col[i];
    }
  }
  EXPECT_LT(worst, 2e-6);
}

TEST(CollocationHessian, LagrangianHessianMatchesCentralDifferences) {
  const Robot puma = loadRobot("puma560");
  ObjectiveWeights w;
  w.time = 1, w.energy = 0.5, w.jerk = 0.2, w.acceleration = 0.3, w.reg_torque = 0.1, w.reg_jerk = 0.05;
  for (Scheme s : {Scheme::Trapezoidal, Scheme::HermiteSimpson, Scheme::LinearAcceleration}) {
    SCOPED_TRACE(static_cast<int>(s));
    checkHessian(Transcription(6, s, {2, 1}, {true, true}, {1}, true), puma, w, 11);  // free T_φ, a timed via
    checkHessian(Transcription(6, s, {3}, {false}, {}, false), puma, w, 12);          // fixed T
  }
  const Robot arm2 = loadRobot("ref_arm2");
  checkHessian(Transcription(2, Scheme::Trapezoidal, {4}, {true}, {}, false), arm2, w, 13);
}

TEST(CollocationHessian, StructureIsTheLowerTriangleOfEachPointBlockPlusTheExactTerms) {
  const Robot puma = loadRobot("puma560");
  ObjectiveWeights w;
  w.time = 0, w.energy = 1;
  const int N = 100;
  const Transcription fixed(6, Scheme::Trapezoidal, {N}, {false}, {}, false);
  ObjectiveScales sc{VecX::Ones(6), VecX::Ones(6), VecX::Ones(6)};
  // 3n(3n+1)/2 = 171 per point, plus the energy diagonal on the 6 tau of each point
  EXPECT_EQ(CollocationHessian(fixed, puma, {}, w, sc).nonzeros(), (N + 1) * (171 + 6));
  // free T: + (q̇, T) and (q̈, T) per node and joint (shared nodes once), + (tau, T)
  const Transcription free(6, Scheme::Trapezoidal, {N}, {true}, {}, false);
  EXPECT_EQ(CollocationHessian(free, puma, {}, w, sc).nonzeros(), (N + 1) * (171 + 6 + 3 * 6));
  EXPECT_FALSE(CollocationHessian::supports(Transcription(6, Scheme::Trapezoidal, {N}, {false}, {}, false, {},
                                                          DynamicsForm::Forward)));
  EXPECT_FALSE(CollocationHessian::supports(Transcription(6, Scheme::Trapezoidal, {N}, {false}, {}, false, {{N, 3, -1}})));
}

// R-M1's minimum-energy variant (T = 1.2 s fixed, §O7): Puma 560 from q_A to q_B at rest.
CollocationProblem pumaMinEnergy(const Robot& robot, int N) {
  const double d = std::acos(-1.0) / 180;  // q_A → q_B in degrees
  const VecX qa = d * (VecX(6) << -60, -30, 30, -45, 45, -90).finished();
  CollocationProblem p = testing::restToRest(robot, qa, -qa + d * (VecX(6) << 0, 0, -30, 0, 0, 0).finished());
  p.limits.qd_max = (VecX(6) << 3, 3, 3, 6, 6, 6).finished();
  p.limits.tau_max = (VecX(6) << 97.6, 186.4, 89.4, 24.2, 20.1, 21.3).finished();
  p.limits.tau_min = -p.limits.tau_max;
  p.dynamics.friction = false;
  p.objective.time = 0, p.objective.energy = 1;
  p.time.fixed = true, p.time.T = 1.2;
  p.intervals = N;
  return p;
}

TEST(CollocationHessian, IpoptSecondOrderDerivativeTestPasses) {
  const Robot puma = loadRobot("puma560");
  CollocationProblem p = pumaMinEnergy(puma, 4);
  p.time.fixed = false, p.time.T_max = 3, p.time.T_max_given = true;  // free T: the (x, T) terms too
  p.objective.time = 0.1;
  p.objective.jerk = 1e-4;
  const auto log = std::filesystem::temp_directory_path() / "trajkit_hessian_derivative_test.log";
  SolverOptions o;
  o.hessian = Hessian::Exact;
  o.derivative_test = DerivativeTest::SecondOrder;
  o.max_iter = 0;
  o.log_file = log.string();
  const CollocationResult r = solveTrajectory(p, o, straight(p));
  EXPECT_TRUE(r.exact_hessian);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(log);
  EXPECT_NE(text.str().find("Starting derivative checker for second derivatives"), std::string::npos);
  EXPECT_NE(text.str().find("No errors detected by derivative checker"), std::string::npos) << text.str().substr(0, 4000);
}

TEST(CollocationHessian, MinimumEnergyTakesFewIterationsAndMatchesLbfgs) {  // §O2.10 table
  const Robot puma = loadRobot("puma560");
  const CollocationProblem p = pumaMinEnergy(puma, 50);
  checkWellPosed(p);
  SolverOptions exact, lbfgs;
  exact.hessian = Hessian::Auto;  // no time term: auto is exact
  lbfgs.hessian = Hessian::LimitedMemory;
  const InitialGuess g = fromPlanner(p, BlendKind::Quartic);
  const CollocationResult a = solveTrajectory(p, exact, g), b = solveTrajectory(p, lbfgs, g);
  ASSERT_EQ(a.summary.status, Status::Optimal) << a.summary.message;
  ASSERT_EQ(b.summary.status, Status::Optimal) << b.summary.message;
  EXPECT_TRUE(a.exact_hessian);
  EXPECT_FALSE(b.exact_hessian);
  EXPECT_GT(a.transcription.hessian_nonzeros, 0);
  EXPECT_LE(a.summary.iterations, 25);  // spec: 12; L-BFGS 68
  EXPECT_GT(b.summary.iterations, 2 * a.summary.iterations);
  EXPECT_NEAR(a.objective.energy_integral, b.objective.energy_integral, 1e-6 * b.objective.energy_integral);
  for (int k = 0; k < a.q.rows(); ++k)
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(a.q(k, i), b.q(k, i), 1e-4);
  std::printf("min energy N = 50: exact %d iterations, L-BFGS %d; J = %.9f / %.9f\n", a.summary.iterations,
              b.summary.iterations, a.objective.energy_integral, b.objective.energy_integral);
}

}  // namespace
}  // namespace trajkit::optimize

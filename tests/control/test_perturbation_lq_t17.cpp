// T-17 (spec/40 §7.4): LQ of REF-ARM2 linearised (5.179) at rest at q0 = (0.5, 0.8) with torque
// input (H δq̈ + H_P δq = δτ), Q = diag(1e3, 1e3, 1, 1), R = 0.01 I: the closed-loop real parts
// are (−71.72, −35.09, −8.248, −8.248), and on the nonlinear arm (τ = g(q0) − Kδx) the start
// δq(0) = (0.05, −0.05) decays below 1e-4 within 1 s (first below at 0.321 s, the spec's value). The CARE residual and the
// backward iteration of T-17 are in test_riccati.cpp (Care.*, BookHamiltonianIterationAgreesWithSchur).
#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "control_test_helpers.hpp"
#include "trajkit/control/linearise.hpp"
#include "trajkit/control/lqr.hpp"
#include "trajkit/dynamics/dynamics.hpp"
#include "trajkit/io/robot_file.hpp"

namespace trajkit::control {
namespace {

TEST(PerturbationLq, RefArm2ClosedLoopPolesAndNonlinearDecayT17) {
  const Robot arm = loadRobot("ref_arm2");
  VecX q0(2);
  q0 << 0.5, 0.8;
  const auto lin = lineariseAtRest(arm, q0);
  Mat Q = Mat::Zero(4, 4);
  Q.diagonal() << 1e3, 1e3, 1, 1;
  const Mat K = lqr(lin.sys, Q, 0.01 * Mat::Identity(2, 2)).K;
  Eigen::VectorXd re = Eigen::EigenSolver<Mat>(lin.sys.A - lin.sys.B * K).eigenvalues().real();
  std::sort(re.data(), re.data() + re.size());
  EXPECT_NEAR(re[0], -71.72, 0.005);
  EXPECT_NEAR(re[1], -35.09, 0.005);
  EXPECT_NEAR(re[2], -8.248, 0.0005);
  EXPECT_NEAR(re[3], -8.248, 0.0005);
  // The nonlinear plant under τ = u0 − K(x − x0), RK4 1 ms.
  Vec x = lin.x0;
  x(0) += 0.05;
  x(1) -= 0.05;
  auto f = [&](const Vec& s) {
    const VecX tau = lin.u0 - K * (s - lin.x0);
    Vec d(4);
    d << s.tail(2), forwardDynamics(arm, VecX(s.head(2)), VecX(s.tail(2)), tau);
    return d;
  };
  const double h = 1e-3;
  double below = -1, first = -1, firstNorm = -1;  // |δq|∞ < 1e-4 for good; first crossings (∞, 2-norm)
  for (int k = 1; k <= 1000; ++k) {
    const Vec k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    const double e = (x.head(2) - lin.x0.head(2)).cwiseAbs().maxCoeff();
    if (e < 1e-4 && first < 0) first = k * h;
    if ((x.head(2) - lin.x0.head(2)).norm() < 1e-4 && firstNorm < 0) firstNorm = k * h;
    if (e < 1e-4 && below < 0) below = k * h;
    if (e >= 1e-4) below = -1;
  }
  ASSERT_GT(below, 0);
  EXPECT_LE(below, 1.0);
  // The spec's [0.321 s] is the first crossing (the error rings through zero); it stays below
  // from 0.672 s on.
  EXPECT_NEAR(first, 0.321, 2e-3);
  EXPECT_NEAR(firstNorm, 0.321, 2e-3);
  EXPECT_NEAR(below, 0.672, 2e-3);
}

}  // namespace
}  // namespace trajkit::control

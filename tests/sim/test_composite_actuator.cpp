// T-02 (spec/40 §7.1): the composite actuator + robot model (5.14) with the corrected selector τ2
// equals the direct augmented form of §1.4 for random states and voltages (relative 1e-10); with
// the printed τ1 in (5.12)–(5.14) it does not.
#include <gtest/gtest.h>

#include <random>

#include "control_test_setup.hpp"
#include "trajkit/control/composite_actuator.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/rnea.hpp"

#include <Eigen/LU>

namespace trajkit {
namespace {

TEST(CompositeActuator, Equation514EqualsTheDirectAugmentedFormT02) {
  const Robot arm = ctltest::refArm2();
  std::mt19937 rng(202);
  std::uniform_real_distribution<double> U(-1, 1);
  // REF-SERVO drives (§7.2); joint 2 with a rotor inductance, so both forms (5.31), (5.35) occur.
  const DcMotorParams servo{2e-4, 50, 1e-4, 0.05, 0.05, 0.05, 1};
  const std::vector<CompositeDrive> drives = {{servo, 0.0}, {servo, 2e-3}};
  const CompositeActuatorModel m = compositeActuatorModel(drives);
  ASSERT_EQ(m.A.rows(), 5);
  double worst = 0, printed = 1e300;
  for (int trial = 0; trial < 100; ++trial) {
    VecX x(5), N(2);
    x << U(rng), 2 * U(rng), U(rng), 2 * U(rng), 3 * U(rng);
    N << 10 * U(rng), 10 * U(rng);
    const VecX direct = directAugmentedDerivative(arm, drives, x, N);
    const VecX composite = compositeActuatorDerivative(arm, m, x, N);
    worst = std::max(worst, (composite - direct).norm() / direct.norm());
    // (5.12)–(5.13) as printed: the acceleration selected by τ1 (h keeps q̇ = τ2 x).
    DynamicsOptions links;
    links.armature = Armature::none;
    links.friction = false;
    const VecX q = m.tau1 * x, qd = m.tau2 * x;
    const MatX H = crba<double>(arm, q, links);
    const VecX h = nonLinearEffects<double>(arm, q, qd, links);
    const VecX free = m.A * x + m.B * N;
    const VecX F = (MatX::Identity(2, 2) - H * m.tau1 * m.D).lu().solve(VecX(H * m.tau1 * free + h));
    const VecX wrong = free + m.D * F;
    printed = std::min(printed, (wrong - direct).norm() / direct.norm());
  }
  EXPECT_LE(worst, 1e-10);
  EXPECT_GT(printed, 1e-5);  // every trial differs far beyond the 1e-10 agreement [min 3.5e-4]
  EXPECT_THROW(compositeActuatorModel({{DcMotorParams{}, -1.0}}), Error);
}

}  // namespace
}  // namespace trajkit

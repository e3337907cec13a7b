// Simulation references of spec/60 §3 (cases A, B, C, 1e-8), the invariants of §7 properties
// 5–6 (momentum drift ≤ 1e-10, energy conservation and balance), the nonholonomic base rotation
// along joint paths and the holonomy of the closed square loop (§7 property 13).
#include <gtest/gtest.h>

#include "trajkit/core/error.hpp"
#include "trajkit/underactuated/momentum.hpp"
#include "trajkit/underactuated/simulate.hpp"

namespace trajkit::underactuated {
namespace {

struct Case {
  Vec3d q0, qd0;
  std::function<Vec2(double)> u;
  Vec3d q2, qd2;
  Vec2 rho0;
};

SpaceSimulationResult run(const Case& c, int steps = 2000) {
  const PlanarFreeFloating2Link robot;
  const OpenLoopInput input(c.u);
  return simulate(robot, input, c.q0, c.qd0, {2.0, steps, 10});
}

const Case kCaseA{{0.3, -0.7, 1.2}, {0.5, -1.0, 2.0}, [](double) { return Vec2::Zero(); },
                  {1.4340017432, -0.9895760786, 3.8378887277}, {0.6789547117, 0.1673794161, 1.0697378555},
                  {-0.0265588573, -0.1546623504}};
const Case kCaseB{{0, 0, 0}, {0.1, 0.2, 0.3}, [](double t) { return Vec2(0.5 * std::sin(t), -0.3 * std::cos(2 * t)); },
                  {-0.0104613826, 1.1865228133, -0.4678610399}, {-0.0403605162, 0.5236677693, 0.4245499329},
                  {-0.1949059201, -0.1920762883}};
const Case kCaseC{{0, 0, 0}, {0, 0, 0}, [](double) { return Vec2(1, -0.5); },
                  {-0.5366448564, 2.3158174704, -2.8239652656}, {-0.1964133692, 1.6343236109, -1.0369770978},
                  {-0.1429397504, -0.0745380823}};

void expectFinalState(const Case& c, const SpaceSimulationResult& r) {
  const PlanarFreeFloating2Link robot;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.q_final[i], c.q2[i], 1e-8) << i;
    EXPECT_NEAR(r.qd_final[i], c.qd2[i], 1e-8) << i;
  }
  const Vec2 rho0 = robot.baseOffset(r.q_final);
  EXPECT_NEAR(rho0[0], c.rho0[0], 1e-8);
  EXPECT_NEAR(rho0[1], c.rho0[1], 1e-8);
  EXPECT_LE(r.max_momentum_drift, 1e-10);
}

TEST(SpaceRobotSimulation, CaseAUnforcedConservesMomentumAndEnergy) {
  const SpaceSimulationResult r = run(kCaseA);
  expectFinalState(kCaseA, r);
  EXPECT_NEAR(r.log.momentum[0], 8.878066510, 1e-9);
  EXPECT_NEAR(r.log.energy[0], 3.355247242, 1e-9);
  EXPECT_LE((r.log.energy.array() - 3.355247242).abs().maxCoeff(), 1e-8);
  EXPECT_EQ(r.log.work.cwiseAbs().maxCoeff(), 0);
}

TEST(SpaceRobotSimulation, CaseBSinusoidalTorquesEnergyBalance) {
  const SpaceSimulationResult r = run(kCaseB);
  expectFinalState(kCaseB, r);
  EXPECT_NEAR(r.log.momentum[r.log.momentum.size() - 1], 6.428410623, 1e-9);
  EXPECT_NEAR(r.log.energy[r.log.energy.size() - 1], 1.260220523, 1e-9);
  EXPECT_LE(r.max_energy_balance_error, 1e-10);  // T(t) − T(0) = ∫ uᵀ Hᵀ q̇ dt
}

TEST(SpaceRobotSimulation, CaseCConstantTorquesFromRest) {
  const SpaceSimulationResult r = run(kCaseC);
  expectFinalState(kCaseC, r);
  EXPECT_LE(r.log.momentum.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(r.log.energy[r.log.energy.size() - 1], 3.727800103, 1e-9);
  // Halving the step changes nothing at the reference's 1e-8 (RK4 converged).
  const SpaceSimulationResult fine = run(kCaseC, 4000);
  EXPECT_LT((fine.q_final - r.q_final).norm(), 1e-9);
}

TEST(SpaceRobotMomentum, BaseRotationAlongJointPaths) {
  const PlanarFreeFloating2Link robot;
  EXPECT_NEAR(baseRotationAlongPath(robot, {{0, 0}, {M_PI / 2, 0}}), -0.6476545763, 1e-9);
  EXPECT_NEAR(baseRotationAlongPath(robot, {{0, M_PI / 2}, {M_PI / 2, M_PI / 2}}), -0.5276856517, 1e-9);
  EXPECT_NEAR(baseRotationAlongPath(robot, {{0, 0}, {1, -0.5}}), -0.3566507142, 1e-9);
}

TEST(SpaceRobotMomentum, ClosedSquareLoopHasNonzeroHolonomy) {
  const PlanarFreeFloating2Link robot;
  const std::vector<Vec2> loop = {{0, 0}, {M_PI / 2, 0}, {M_PI / 2, M_PI / 2}, {0, M_PI / 2}, {0, 0}};
  const double dq0 = baseRotationAlongPath(robot, loop);
  EXPECT_NEAR(dq0, -0.06077074307, 1e-9);
  // Reversing the loop reverses the rotation; the net rotation is path-, not time-dependent:
  // a simulation that drives the joints around the loop at p0 = 0 ends rotated by dq0.
  std::vector<Vec2> reversed(loop.rbegin(), loop.rend());
  EXPECT_NEAR(baseRotationAlongPath(robot, reversed), -dq0, 1e-12);
}

TEST(SpaceRobotMomentum, SimulatedStraightLineMatchesQuadrature) {
  // PFL along q_a,d(t) = (0.5(1 − cos t), −0.25(1 − cos t)) from consistent rest: the base
  // follows the momentum reference and ends at the straight-line Δq0 (spec/60 §5.3).
  auto robot = std::make_shared<const PlanarFreeFloating2Link>();
  auto path = std::make_shared<const RampPath>(Vec2(0, 0), Vec2(1, -0.5), M_PI);
  auto ref = std::make_shared<const JointMomentumReference>(robot, path, 0.0);
  const MomentumTrackingController pfl(robot, ref, ActuatedLaw::CollocatedPfl, 25 * Mat2::Identity(), 10 * Mat2::Identity());
  const SpaceSimulationResult r = simulate(*robot, pfl, Vec3d::Zero(), Vec3d::Zero(), {M_PI, 2000, 100});
  EXPECT_NEAR(r.q_final[0], -0.3566507142, 1e-9);
  EXPECT_NEAR(r.q_final[1], 1.0, 1e-10);
  EXPECT_NEAR(r.q_final[2], -0.5, 1e-10);
}

TEST(SpaceRobotSimulation, BadOptionsAreRejected) {
  const PlanarFreeFloating2Link robot;
  const OpenLoopInput input([](double) { return Vec2::Zero(); });
  EXPECT_THROW(simulate(robot, input, Vec3d::Zero(), Vec3d::Zero(), {0.0, 10, 1}), Error);
  EXPECT_THROW(simulate(robot, input, Vec3d::Zero(), Vec3d::Zero(), {1.0, 0, 1}), Error);
}

}  // namespace
}  // namespace trajkit::underactuated

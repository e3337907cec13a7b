// Energy invariants of the unforced plant (spec/20 §13 item 17): without friction the total
// energy ½ q̇ᵀ(H + H^R)q̇ + P(q) is conserved, with friction it never increases.
#include <gtest/gtest.h>

#include "sim_test_robots.hpp"
#include "trajkit/sim/simulate.hpp"

namespace trajkit {
namespace {

using simtest::ZeroTorque;

VecX pumaVelocity() {
  VecX qd(6);
  qd << 0.8, -0.5, 0.7, 1.5, -1.2, 2.0;
  return qd;
}

/// Energy scale for relative checks: the energy is only defined up to a constant, so measure
/// the drift against the larger of |E0| and the kinetic energy that is actually exchanged.
double energyScale(const SimulationLog& log) {
  return std::max(std::abs(log.energy[0]), log.kinetic.maxCoeff());
}

struct ConservationCase {
  bool armature;
  double duration;
};

class PumaEnergy : public ::testing::TestWithParam<ConservationCase> {};

TEST_P(PumaEnergy, UnforcedFrictionlessMotionConservesEnergy) {
  const ConservationCase c = GetParam();
  const Robot robot = simtest::puma560();
  SimulationOptions o;
  o.duration = c.duration;
  o.integrator = Integrator::DormandPrince;
  o.abs_tol = o.rel_tol = 1e-11;
  o.control_period = 0.01;
  o.log_period = 0.05;
  o.log_energy = true;
  o.dynamics.friction = false;
  o.dynamics.armature = c.armature ? Armature::full : Armature::none;
  ZeroTorque zero;
  const SimulationResult r = simulate(robot, zero, {simtest::pumaPose(), pumaVelocity()}, o);
  ASSERT_TRUE(r.ok()) << r.briefReport();
  ASSERT_EQ(r.log.size(), static_cast<Eigen::Index>(std::lround(c.duration / 0.05)) + 1);
  const double scale = energyScale(r.log);
  ASSERT_GT(scale, 1.0);  // a real motion: J, not numerical noise
  const double drift = (r.log.energy.array() - r.log.energy[0]).abs().maxCoeff();
  EXPECT_LT(drift, 1e-6 * scale) << "drift " << drift << " J of " << scale << " J; " << r.briefReport();
  // The motion is not trivial: kinetic and potential energy trade a lot.
  EXPECT_GT(r.log.kinetic.maxCoeff() - r.log.kinetic.minCoeff(), 0.1);
  std::cout << "[ energy ] puma560 armature=" << c.armature << " relative drift " << drift / scale
            << "; " << r.briefReport() << "\n";
}

INSTANTIATE_TEST_SUITE_P(Armature, PumaEnergy,
                         ::testing::Values(ConservationCase{true, 10.0}, ConservationCase{false, 2.0}),
                         [](const ::testing::TestParamInfo<ConservationCase>& info) {
                           return std::string(info.param.armature ? "WithArmature10s" : "WithoutArmature2s");
                         });

TEST(PumaEnergy, Rk4ConservesEnergyToTheSpecBound) {
  // spec/20 §13 item 17: RK4 with dt = 1e-3 over 2 s conserves E to about 1e-8·|E0|.
  const Robot robot = simtest::puma560();
  SimulationOptions o;
  o.duration = 2.0;
  o.integrator = Integrator::RK4;
  o.step = 1e-3;
  o.control_period = 0.01;
  o.log_period = 0.01;
  o.log_energy = true;
  o.dynamics.friction = false;
  ZeroTorque zero;
  const SimulationResult r = simulate(robot, zero, {simtest::pumaPose(), pumaVelocity()}, o);
  ASSERT_TRUE(r.ok()) << r.briefReport();
  const double drift = (r.log.energy.array() - r.log.energy[0]).abs().maxCoeff();
  EXPECT_LT(drift, 1e-7 * energyScale(r.log));
  EXPECT_EQ(r.summary.steps, 2000);
  EXPECT_EQ(r.summary.rhs_evaluations, 4 * 2000);
  EXPECT_EQ(r.summary.rejected_steps, 0);
}

/// Friction: RK4 with the full model (viscous and Coulomb), and Dormand–Prince with viscous
/// friction only. (With Coulomb friction a joint that sticks makes q̇ chatter around 0, where the
/// friction torque jumps; the error control then shrinks the steps to the chattering scale and
/// the adaptive run becomes very slow, so the adaptive case leaves the exact Coulomb model out;
/// test_regularised_friction.cpp covers Dormand–Prince with regularised Coulomb friction.)
class PumaFriction : public ::testing::TestWithParam<Integrator> {};

TEST_P(PumaFriction, EnergyDecreasesMonotonically) {
  Robot robot = simtest::puma560();
  SimulationOptions o;
  o.duration = 3.0;
  o.integrator = GetParam();
  o.step = 1e-4;
  o.abs_tol = o.rel_tol = 1e-10;
  o.control_period = 0.01;
  o.log_period = 0.01;
  o.log_energy = true;  // friction on: the DynamicsOptions default
  if (GetParam() == Integrator::DormandPrince)
    for (Actuator& a : robot.actuators) a.Tc_pos = a.Tc_neg = 0;
  ZeroTorque zero;
  const SimulationResult r = simulate(robot, zero, {simtest::pumaPose(), pumaVelocity()}, o);
  ASSERT_TRUE(r.ok()) << r.briefReport();
  const double scale = energyScale(r.log);
  for (Eigen::Index k = 1; k < r.log.size(); ++k)
    ASSERT_LE(r.log.energy[k], r.log.energy[k - 1] + 1e-9 * scale) << "at t = " << r.log.t[k];
  // And friction really dissipates: a clear loss over the run.
  EXPECT_LT(r.log.energy[r.log.size() - 1], r.log.energy[0] - 0.01 * scale);
  std::cout << "[ energy ] puma560 with friction: E " << r.log.energy[0] << " -> "
            << r.log.energy[r.log.size() - 1] << " J; " << r.briefReport() << "\n";
}

INSTANTIATE_TEST_SUITE_P(Integrators, PumaFriction,
                         ::testing::Values(Integrator::RK4, Integrator::DormandPrince),
                         [](const ::testing::TestParamInfo<Integrator>& info) {
                           return std::string(info.param == Integrator::RK4 ? "Rk4ViscousAndCoulomb"
                                                                            : "DormandPrinceViscous");
                         });

}  // namespace
}  // namespace trajkit

// The general joint form (origin + axis, as URDF) against the DH rows it re-expresses: a chain
// written both ways is one mechanism, so forward kinematics, Jacobians, inverse dynamics, the
// inertia matrix, the Jet derivatives and the regressor (as Y·p) agree to rounding.
#include "../kinematics/kin_test_robots.hpp"
#include "fixtures.hpp"
#include "trajkit/dynamics/jet.hpp"
#include "trajkit/dynamics/lagrange.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/model/joint_form.hpp"

namespace trajkit::test {
namespace {

std::vector<Robot> dhRobots() {
  std::vector<Robot> out = {puma560(), Planar2R().robot()};
  RandomChainOptions o;
  o.xJoints = true;
  o.randomBase = true;
  for (unsigned seed = 4100; seed < 4106; ++seed) {
    Robot r = randomChain(seed, 3 + static_cast<int>(seed % 5), o);
    r.tool = Frame(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix(), Vec3(0.05, -0.02, 0.1));
    out.push_back(r);
  }
  return out;
}

}  // namespace

TEST(GeneralJoints, ConversionMakesEveryJointGeneral) {
  for (const Robot& r : dhRobots()) {
    const Robot g = toGeneralJoints(r);
    ASSERT_EQ(g.dof(), r.dof());
    for (int i = 0; i < g.dof(); ++i) {
      EXPECT_TRUE(g.joints[i].general());
      EXPECT_EQ(g.joints[i].revolute(), r.joints[i].revolute());
    }
    EXPECT_NO_THROW(validate(g));
    // converting a second time changes nothing
    const Robot gg = toGeneralJoints(g);
    for (int i = 0; i < g.dof(); ++i) EXPECT_LT((gg.joints[i].origin.matrix() - g.joints[i].origin.matrix()).norm(), 1e-15);
  }
}

TEST(GeneralJoints, KinematicsEqualDH) {
  std::mt19937 rng(4200);
  for (const Robot& r : dhRobots()) {
    const Robot g = toGeneralJoints(r);
    for (int k = 0; k < 5; ++k) {
      const VecX q = randomVector(rng, r.dof(), kPi);
      EXPECT_TRUE(near(forwardKinematics(g, q).matrix(), forwardKinematics(r, q).matrix(), 1e-12)) << r.name;
      for (JacobianFrame f : {JacobianFrame::World, JacobianFrame::Tool})
        EXPECT_TRUE(near(jacobian(g, q, f), jacobian(r, q, f), 1e-12)) << r.name;
      // the Jacobian of the general form is the derivative of its own forward kinematics
      EXPECT_TRUE(near(jacobian(g, q, JacobianFrame::Reference), kintest::finiteDifferenceJacobian(g, q), 1e-7));
    }
  }
}

TEST(GeneralJoints, DynamicsEqualDH) {
  std::mt19937 rng(4300);
  const DynamicsOptions all{true, Armature::full, true};
  for (const Robot& r : dhRobots()) {
    const Robot g = toGeneralJoints(r);
    const int n = r.dof();
    for (int k = 0; k < 5; ++k) {
      const VecX q = randomVector(rng, n, kPi), qd = randomVector(rng, n, 2), qdd = randomVector(rng, n, 3);
      EXPECT_TRUE(near(rnea(g, q, qd, qdd, all), rnea(r, q, qd, qdd, all), 1e-12)) << r.name;
      EXPECT_TRUE(near(crba(g, q, all), crba(r, q, all), 1e-12)) << r.name;
      EXPECT_TRUE(near(computeGravity(g, q), computeGravity(r, q), 1e-12)) << r.name;
      EXPECT_TRUE(near(forwardDynamics(g, q, qd, rnea(r, q, qd, qdd, all), all), qdd, 1e-10)) << r.name;
      EXPECT_NEAR(kineticEnergy(g, q, qd, all), kineticEnergy(r, q, qd, all), 1e-12 * (1 + kineticEnergy(r, q, qd, all)));
      // The regressor's link parameters live in the link frames, which differ (L_i vs K_i), so
      // the matrices differ; the torques they predict do not: Y_g p_g = Y_dh p_dh = τ.
      const VecX tau = rnea(r, q, qd, qdd, all);
      EXPECT_TRUE(near(VecX(regressor(g, q, qd, qdd, all) * dynamicParameters(g)), tau, 1e-12)) << r.name;
      EXPECT_TRUE(near(VecX(regressor(r, q, qd, qdd, all) * dynamicParameters(r)), tau, 1e-12)) << r.name;
      // ... and the actuator block, which has no frame, is the same column for column
      const MatX Yg = regressor(g, q, qd, qdd, all), Yr = regressor(r, q, qd, qdd, all);
      EXPECT_TRUE(near(MatX(Yg.rightCols(4 * n)), MatX(Yr.rightCols(4 * n)), 1e-12)) << r.name;
    }
  }
}

TEST(GeneralJoints, LagrangeFormsEqualDH) {
  std::mt19937 rng(4350);
  const DynamicsOptions all{true, Armature::full, true};
  for (const Robot& r : dhRobots()) {
    const Robot g = toGeneralJoints(r);
    const VecX q = randomVector(rng, r.dof(), kPi), qd = randomVector(rng, r.dof(), 2);
    const JointSpaceModel a = recursiveLagrange(g, q, qd, all), b = recursiveLagrange(r, q, qd, all);
    EXPECT_TRUE(near(a.H, b.H, 1e-12)) << r.name;
    EXPECT_TRUE(near(a.h, b.h, 1e-12)) << r.name;
    const DirectModel d = directLagrange(g, q, qd, all);
    EXPECT_TRUE(near(d.h, b.h, 1e-12)) << r.name;
  }
}

TEST(GeneralJoints, JetDerivativesEqualDH) {
  const Robot r = puma560(), g = toGeneralJoints(r);
  std::mt19937 rng(4400);
  const DynamicsOptions all{true, Armature::full, true};
  const VecX q = randomVector(rng, 6, kPi), qd = randomVector(rng, 6, 2), qdd = randomVector(rng, 6, 3);
  VecXT<Jet18> jq(6), jqd(6), jqdd(6);
  for (int i = 0; i < 6; ++i) {
    jq[i] = Jet18(q[i], i);
    jqd[i] = Jet18(qd[i], 6 + i);
    jqdd[i] = Jet18(qdd[i], 12 + i);
  }
  const VecXT<Jet18> tg = rnea(g, jq, jqd, jqdd, all), tr = rnea(r, jq, jqd, jqdd, all);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(tg[i].a, tr[i].a, 1e-12 * (1 + std::abs(tr[i].a)));
    EXPECT_LT((tg[i].v - tr[i].v).cwiseAbs().maxCoeff(), 1e-11 * (1 + tr[i].v.cwiseAbs().maxCoeff()));
  }
}

TEST(GeneralJoints, ValidateRejectsBadAxisAndOrigin) {
  Robot g = toGeneralJoints(puma560());
  g.joints[2].axis = Vec3(0, 0, 2);
  EXPECT_THROW(validate(g), Error);
  g = toGeneralJoints(puma560());
  g.joints[1].origin.R(0, 0) = 2;
  EXPECT_THROW(validate(g), Error);
}

}  // namespace trajkit::test

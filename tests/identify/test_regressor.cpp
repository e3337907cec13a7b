// spec/90 §9 A: the regressor against inverse dynamics for the three armature models.
#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "trajkit/dynamics/jet.hpp"
#include "trajkit/dynamics/lagrange.hpp"
#include "trajkit/identify/model.hpp"
#include "trajkit/identify/random.hpp"

namespace trajkit::identify {
namespace {

VecX randomVec(SplitMix64& r, int n, double a) {
  VecX v(n);
  for (int i = 0; i < n; ++i) v[i] = r.uniform(-a, a);
  return v;
}

/// PUMA with symmetric Coulomb friction (the identification model has one fc per joint).
Robot symmetricPuma() {
  Robot r = test::robotFile("puma560_ident");
  for (Actuator& a : r.actuators) a.Tc_neg = -a.Tc_pos;
  return r;
}

TEST(Random, SplitMix64GoldenValues) {  // §7.4
  SplitMix64 a(42);
  EXPECT_EQ(a.next(), 0xbdd732262feb6e95ull);
  EXPECT_EQ(a.next(), 0x28efe333b266f103ull);
  EXPECT_EQ(a.next(), 0x47526757130f9f52ull);
  SplitMix64 u(42);
  const double gu[4] = {0.7415648787718234, 0.15991039287692016, 0.2786011302551387, 0.3441907165236376};
  for (double g : gu) EXPECT_DOUBLE_EQ(u.uniform(), g);
  SplitMix64 z(42);
  const double gz[6] = {0.414719750432, 0.652681222152, -0.891886213628, 1.326833562814, 1.729593087937, -1.883416788903};
  for (double g : gz) EXPECT_NEAR(z.normal(), g, 1e-12);
}

/// Inverse dynamics with the given rotor model: full and none are dynamics::rnea with the
/// armature term full and none; reflected adds diag(G²Jm) q̈ to the rigid-body torques by hand
/// (independent of rnea's own reflected model).
template <class S>
VecXT<S> inverseDynamics(const Robot& r, MotorInertia a, const VecXT<S>& q, const VecXT<S>& qd, const VecXT<S>& qdd) {
  VecXT<S> tau = rnea(r, q, qd, qdd, DynamicsOptions{true, a == MotorInertia::reflected ? Armature::none : a, true});
  if (a == MotorInertia::reflected)
    for (int i = 0; i < r.dof(); ++i) tau[i] += S(r.actuators[i].Jm * r.actuators[i].G * r.actuators[i].G) * qdd[i];
  return tau;
}

TEST(Regressor, TimesParametersIsInverseDynamicsForEveryArmatureModel) {
  const Robot robot = symmetricPuma();
  SplitMix64 rng(7);
  for (MotorInertia a : {MotorInertia::none, MotorInertia::reflected, MotorInertia::full}) {
    ModelOptions mo;
    mo.motorInertia = a;
    const Model m = makeModel(robot, mo);
    EXPECT_EQ(m.P, a == MotorInertia::none ? 72 : 78);
    const VecX p = standardFromRobot(m);
    for (int trial = 0; trial < 10; ++trial) {
      const VecX q = randomVec(rng, 6, 3), qd = randomVec(rng, 6, 2), qdd = randomVec(rng, 6, 5);
      const VecX tau = inverseDynamics<double>(robot, a, q, qd, qdd);
      const VecX Yp = fullRegressor<double>(m, q, qd, qdd) * p;
      EXPECT_LT((Yp - tau).norm(), 1e-12 * tau.norm()) << armatureName(a);
    }
  }
}

TEST(Regressor, JetDerivativesAreThoseOfInverseDynamics) {
  // Y(z) p with z = (q, q̇, q̈) as Jet<6> on the 2R: value and ∂/∂z equal those of rnea<Jet>.
  const Robot robot = test::robotFile("planar2r_ident");
  SplitMix64 rng(11);
  for (MotorInertia a : {MotorInertia::none, MotorInertia::reflected, MotorInertia::full}) {
    ModelOptions mo;
    mo.motorInertia = a;
    const Model m = makeModel(robot, mo);
    const VecX p = standardFromRobot(m);
    using J = Jet6;
    VecXT<J> q(2), qd(2), qdd(2);
    for (int i = 0; i < 2; ++i) {
      q[i] = J(rng.uniform(-2, 2), i);
      qd[i] = J(rng.uniform(-2, 2), 2 + i);
      qdd[i] = J(rng.uniform(-5, 5), 4 + i);
    }
    const VecXT<J> tau = inverseDynamics<J>(robot, a, q, qd, qdd);
    const VecXT<J> Yp = fullRegressor<J>(m, q, qd, qdd) * p.cast<J>();
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(Yp[i].a, tau[i].a, 1e-12 * (1 + std::abs(tau[i].a)));
      EXPECT_LT((Yp[i].v - tau[i].v).norm(), 1e-11 * (1 + tau[i].v.norm()));
    }
  }
}

TEST(Regressor, ReflectedAndFullDifferExactlyByTheGyroscopicTerms) {
  // Y_full p − Y_reflected p = H^R q̈ + h^R − diag(H^R) q̈   (spec/20 (3.131), (3.132a))
  const Robot robot = symmetricPuma();
  const auto rotors = rotorsFromRobot(robot);
  SplitMix64 rng(3);
  ModelOptions full, refl;
  full.motorInertia = MotorInertia::full;
  refl.motorInertia = MotorInertia::reflected;
  const Model mf = makeModel(robot, full), mr = makeModel(robot, refl);
  const VecX p = standardFromRobot(mf);
  for (int trial = 0; trial < 5; ++trial) {
    const VecX q = randomVec(rng, 6, 3), qd = randomVec(rng, 6, 2), qdd = randomVec(rng, 6, 5);
    const MatX HR = rotorInertiaMatrix(robot, rotors, q);
    const VecX hR = rotorBias(robot, rotors, q, qd);
    const VecX gyro = HR * qdd + hR - VecX(HR.diagonal().cwiseProduct(qdd));
    EXPECT_GT(gyro.norm(), 1e-3);  // the couplings are not negligible for the PUMA
    const MatX Yf = fullRegressor<double>(mf, q, qd, qdd), Yr = fullRegressor<double>(mr, q, qd, qdd);
    // The regressors differ only in the Ia columns, by the gyroscopic terms per unit Ia.
    MatX diffOther = Yf - Yr;
    diffOther.middleCols(mf.iaBegin, 6).setZero();
    EXPECT_EQ(diffOther.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_LT(((Yf - Yr) * p - gyro).norm(), 1e-12 * (1 + gyro.norm()));
    // Reflected columns are diag(q̈) (§1.2).
    EXPECT_EQ((Yr.middleCols(mr.iaBegin, 6) - MatX(qdd.asDiagonal())).cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(Regressor, SpecTwentyGoldenTorques) {  // §9 A.3: Y_L p on the spec/20 §7.4 inputs
  const Robot robot = loadRobot(std::string(TRAJKIT_SOURCE_DIR) + "/data/robots/planar2r.yaml");
  ModelOptions mo;
  mo.motorInertia = MotorInertia::none;
  mo.viscous = false;
  mo.coulomb = CoulombShape::none;
  const Model m = makeModel(robot, mo);
  ASSERT_EQ(m.P, 20);
  const VecX q = (VecX(2) << 0.3, 0.6).finished(), qd = (VecX(2) << 1.0, -0.5).finished(),
             qdd = (VecX(2) << 0.2, 0.4).finished();
  const VecX tau = fullRegressor<double>(m, q, qd, qdd) * standardFromRobot(m);
  EXPECT_NEAR(tau[0], 28.3826738772, 1e-10 * 28.4);
  EXPECT_NEAR(tau[1], 4.30062203107, 1e-10 * 4.3);
}

TEST(Regressor, LinearInTheParametersWithoutDivisionByMass) {  // §9 A.4, A.5
  const Robot robot = symmetricPuma();
  const Model m = makeModel(robot);
  SplitMix64 rng(5);
  const VecX q = randomVec(rng, 6, 3), qd = randomVec(rng, 6, 2), qdd = randomVec(rng, 6, 5);
  const MatX Y = fullRegressor<double>(m, q, qd, qdd);
  VecX p = VecX::Zero(m.P);
  p[1] = 0.7;  // m1 = 0 with a non-zero first moment is accepted
  EXPECT_TRUE((Y * p).allFinite());
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(Y(j, m.fvBegin + j), qd[j]);
    EXPECT_EQ(Y(j, m.fcBegin + j), qd[j] > 0 ? 1.0 : -1.0);
  }
  // Upper block structure: link s does not act on joints after it... rows j > s of block s are zero.
  for (int s = 0; s < 6; ++s)
    for (int j = s + 1; j < 6; ++j) EXPECT_EQ(Y.block(j, 10 * s, 1, 10).cwiseAbs().maxCoeff(), 0.0);
  ModelOptions th;
  th.coulomb = CoulombShape::tanh;
  const Model mt = makeModel(robot, th);
  const MatX Yt = fullRegressor<double>(mt, q, qd, qdd);
  for (int j = 0; j < 6; ++j)
    if (std::abs(qd[j]) >= 10 * mt.vs[j]) EXPECT_NEAR(Yt(j, mt.fcBegin + j), Y(j, m.fcBegin + j), 1 - std::tanh(10.0));
}

}  // namespace
}  // namespace trajkit::identify

// Linear parameterisation τ = Y p (spec/20 §11, §13 E.21) and the parameter helpers.
#include "fixtures.hpp"

namespace trajkit::test {

TEST(Regressor, TimesParametersIsInverseDynamics) {
  const DynamicsOptions opts[] = {{true, Armature::full, true}, {true, Armature::none, false}, {false, Armature::full, true},
                                  {true, Armature::reflected, true}};
  for (unsigned seed = 2000; seed < 2014; ++seed) {
    const int n = 1 + static_cast<int>(seed % 7);
    const Robot r = randomChain(seed, n, {true, seed % 2 == 0, true});
    std::mt19937 rng(seed);
    // q̇ with both signs and an exact zero, to exercise both Coulomb columns and q̇ = 0
    VecX q = randomVector(rng, n, kPi), qd = randomVector(rng, n, 2), qdd = randomVector(rng, n, 3);
    qd[0] = 0;
    const VecX p = dynamicParameters(r);
    ASSERT_EQ(p.size(), 14 * n);
    for (const DynamicsOptions& o : opts) {
      const MatX Y = regressor(r, q, qd, qdd, o);
      ASSERT_EQ(Y.rows(), n);
      ASSERT_EQ(Y.cols(), 14 * n);
      EXPECT_TRUE(near(VecX(Y * p), rnea(r, q, qd, qdd, o), 1e-10)) << "seed " << seed;
    }
  }
}

TEST(Regressor, SuperpositionAndNonPhysicalParameters) {
  // τ(p1 + p2) = τ(p1) + τ(p2); Y does not depend on p; columns are τ for unit parameters,
  // including non-physical ones (m = 0 with a first moment) — never a division by m.
  const int n = 4;
  const Robot r1 = randomChain(2100, n), r2 = randomChain(2101, n);
  Robot r2geo = r2;
  r2geo.joints = r1.joints;
  r2geo.gravity = r1.gravity;
  for (int i = 0; i < n; ++i) r2geo.actuators[i].G = r1.actuators[i].G;  // same transmissions
  std::mt19937 rng(2100);
  const VecX q = randomVector(rng, n, kPi), qd = randomVector(rng, n, 2), qdd = randomVector(rng, n, 3);
  const MatX Y1 = regressor(r1, q, qd, qdd);
  const MatX Y2 = regressor(withDynamicParameters(r1, dynamicParameters(r2geo)), q, qd, qdd);
  EXPECT_TRUE(near(Y1, Y2, 1e-15));
  const VecX p1 = dynamicParameters(r1), p2 = dynamicParameters(r2geo);
  const VecX tauSum = rnea(withDynamicParameters(r1, VecX(p1 + p2)), q, qd, qdd);
  EXPECT_TRUE(near(VecX(Y1 * (p1 + p2)), tauSum, 1e-10));
  EXPECT_TRUE(near(tauSum, VecX(rnea(r1, q, qd, qdd) + rnea(r2geo, q, qd, qdd)), 1e-10));
  // The m·r_x column of link 2 alone is physically a "massless first moment".
  VecX e = VecX::Zero(14 * n);
  e[10 + 1] = 1;
  EXPECT_THROW(withDynamicParameters(r1, e), trajkit::Error);
  EXPECT_TRUE(Y1.col(11).allFinite());
}

TEST(Regressor, ParameterRoundTripAndOrder) {
  const Robot r = randomChain(2200, 5);
  const Robot back = withDynamicParameters(r, dynamicParameters(r));
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(back.links[i].mass, r.links[i].mass, 1e-15);
    EXPECT_TRUE(near(back.links[i].com, r.links[i].com, 1e-14));
    EXPECT_TRUE(near(back.links[i].inertia, r.links[i].inertia, 1e-13));
    EXPECT_EQ(back.actuators[i].Jm, r.actuators[i].Jm);
    EXPECT_EQ(back.actuators[i].Tc_neg, r.actuators[i].Tc_neg);
  }
  // Documented order for one link: [m, m r, I_O(xx, xy, xz, yy, yz, zz)], I_O by (3.7).
  LinkInertia L;
  L.mass = 2;
  L.com = Vec3(0.1, -0.2, 0.3);
  L.inertia << 0.5, 0.01, 0.02, 0.01, 0.6, 0.03, 0.02, 0.03, 0.7;
  const LinkParameters p = linkParameters(L);
  EXPECT_DOUBLE_EQ(p[0], 2);
  EXPECT_DOUBLE_EQ(p[2], -0.4);
  EXPECT_NEAR(p[4], 0.5 + 2 * (0.04 + 0.09), 1e-15);  // I_xx + m (y² + z²)
  EXPECT_NEAR(p[5], 0.01 - 2 * (0.1 * -0.2), 1e-15);  // I_xy − m x y
  EXPECT_NEAR(p[8], 0.03 - 2 * (-0.2 * 0.3), 1e-15);  // I_yz − m y z
  EXPECT_NEAR(p[9], 0.7 + 2 * (0.01 + 0.04), 1e-15);  // I_zz + m (x² + y²)
  // A rod of mass m, length l along x about its end: I_yy = m l²/3 (spec/20 §13 A.2)
  LinkInertia rod;
  rod.mass = 3;
  rod.com = Vec3(0.25, 0, 0);
  rod.inertia = Vec3(0, 3 * 0.25 / 12, 3 * 0.25 / 12).asDiagonal();
  EXPECT_NEAR(linkParameters(rod)[7], 3 * 0.25 / 3, 1e-15);
}

TEST(Regressor, LeastSquaresReproducesTorqueOnHeldOutSamples) {
  // §13 E.21: noise-free identification recovers τ exactly on held-out samples (the
  // parameters themselves only up to base combinations).
  const int n = 3;
  const Robot r = randomChain(2300, n);
  std::mt19937 rng(2300);
  const int N = 60;
  MatX Ys(N * n, 14 * n);
  VecX taus(N * n);
  for (int k = 0; k < N; ++k) {
    const VecX q = randomVector(rng, n, kPi), qd = randomVector(rng, n, 2), qdd = randomVector(rng, n, 3);
    Ys.middleRows(k * n, n) = regressor(r, q, qd, qdd);
    taus.segment(k * n, n) = rnea(r, q, qd, qdd);
  }
  const VecX pHat = Ys.completeOrthogonalDecomposition().solve(taus);
  for (int k = 0; k < 5; ++k) {
    const VecX q = randomVector(rng, n, kPi), qd = randomVector(rng, n, 2), qdd = randomVector(rng, n, 3);
    EXPECT_TRUE(near(VecX(regressor(r, q, qd, qdd) * pHat), rnea(r, q, qd, qdd), 1e-8));
  }
}

}  // namespace trajkit::test

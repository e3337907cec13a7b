// Regularised Coulomb friction (Actuator::Tc_velocity, friction.hpp): the shape s(x), equality
// with the exact model outside the band bit for bit, Jet derivatives against finite differences
// inside it, the regressor with regularised joints, the direct equations, validation.
#include <limits>

#include "fixtures.hpp"
#include "trajkit/dynamics/jet.hpp"

namespace trajkit::test {
namespace {

using J1 = ceres::Jet<double, 1>;

template <int N>
VecXT<JetN<N>> seedN(const VecX& x, int offset) {
  VecXT<JetN<N>> j(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) j[i] = JetN<N>(x[i], static_cast<int>(offset + i));
  return j;
}
VecXT<Jet18> seed18(const VecX& x, int offset) { return seedN<18>(x, offset); }
/// Seeded from `offset` on; offset < 0: constants.
VecXT<Jet6> seed6(const VecX& x, int offset = 0) {
  if (offset >= 0) return seedN<6>(x, offset);
  VecXT<Jet6> j(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) j[i] = Jet6(x[i]);
  return j;
}

double sPrime(double x) {  // s'(x) through a Jet (regularisedSign is a template)
  return regularisedSign(J1(x, 0)).v[0];
}

/// A random chain whose joints are all regularised with widths of order 0.1–0.5.
Robot regularisedChain(unsigned seed, int n) {
  Robot r = randomChain(seed, n);
  std::mt19937 rng(seed + 77);
  std::uniform_real_distribution<double> u(0.1, 0.5);
  for (Actuator& a : r.actuators) {
    a.Tc_velocity = u(rng);
    a.Tc_pos = 0.01 + a.Tc_pos;  // clearly non-zero Coulomb terms
    a.Tc_neg = -0.01 + a.Tc_neg;
  }
  return r;
}

}  // namespace

TEST(RegularisedSign, EndpointsContinuityAndFirstDerivative) {
  EXPECT_EQ(regularisedSign(1.0), 1.0);
  EXPECT_EQ(regularisedSign(-1.0), -1.0);
  EXPECT_EQ(regularisedSign(0.0), 0.0);
  EXPECT_EQ(regularisedSign(3.5), 1.0);
  EXPECT_EQ(regularisedSign(-1e9), -1.0);
  // Continuous at ±1: |s(1 − h) − 1| = 3h²/2 − h³/2 → 0 quadratically (the C¹ signature).
  for (double h : {1e-2, 1e-4, 1e-6}) {
    EXPECT_NEAR(1 - regularisedSign(1 - h), 1.5 * h * h - 0.5 * h * h * h, 1e-15);
    EXPECT_NEAR(-1 - regularisedSign(-1 + h), -(1.5 * h * h - 0.5 * h * h * h), 1e-15);
    // s' → 0 = the slope outside, from inside, linearly: s'(1 − h) = 3h(2 − h)/2.
    EXPECT_NEAR(sPrime(1 - h), 1.5 * h * (2 - h), 1e-15);
    EXPECT_NEAR(sPrime(-1 + h), 1.5 * h * (2 - h), 1e-15);
  }
  EXPECT_EQ(sPrime(1.0), 0.0);
  EXPECT_EQ(sPrime(-1.0), 0.0);
  EXPECT_EQ(sPrime(2.0), 0.0);
  EXPECT_DOUBLE_EQ(sPrime(0.0), 1.5);  // the stiction damping slope at rest
}

TEST(RegularisedSign, OddMonotoneAndJetEqualsFiniteDifferences) {
  double prev = -2;
  for (int k = -20000; k <= 20000; ++k) {
    const double x = k * 6e-5;  // covers [−1.2, 1.2]
    const double s = regularisedSign(x);
    EXPECT_EQ(regularisedSign(-x), -s) << x;  // odd, bit for bit
    EXPECT_GE(s, prev) << x;                  // monotone
    EXPECT_GE(sPrime(x), 0.0) << x;
    EXPECT_LE(std::abs(s), 1.0);
    prev = s;
  }
  const double h = 1e-6;
  for (double x : {-0.97, -0.5, -0.1, 0.0, 0.3, 0.8, 0.999}) {
    const double fd = (regularisedSign(x + h) - regularisedSign(x - h)) / (2 * h);
    EXPECT_NEAR(sPrime(x), fd, 1e-8) << x;
    EXPECT_NEAR(sPrime(x), 1.5 * (1 - x * x), 1e-15) << x;
  }
}

TEST(RegularisedFriction, EqualsExactModelOutsideTheBandBitForBit) {
  for (unsigned seed = 4000; seed < 4008; ++seed) {
    const int n = 2 + static_cast<int>(seed % 5);
    const Robot reg = regularisedChain(seed, n);
    Robot exact = reg;
    for (Actuator& a : exact.actuators) a.Tc_velocity = 0;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> mag(1, 4), u(-1, 1);
    VecX qd(n);
    for (int i = 0; i < n; ++i) {
      const double vs = reg.actuators[i].Tc_velocity;
      // exactly ±v_s on the first two joints, then random speeds beyond the band
      qd[i] = i == 0 ? vs : i == 1 ? -vs : (u(rng) < 0 ? -1 : 1) * vs * mag(rng);
    }
    const VecX q = randomVector(rng, n, kPi), qdd = randomVector(rng, n, 3);
    const VecX fr = frictionTorques(reg, qd), fe = frictionTorques(exact, qd);
    for (int i = 0; i < n; ++i) EXPECT_EQ(fr[i], fe[i]) << "seed " << seed << " joint " << i;
    const VecX tr = rnea(reg, q, qd, qdd), te = rnea(exact, q, qd, qdd);
    for (int i = 0; i < n; ++i) EXPECT_EQ(tr[i], te[i]);
    const MatX Yr = regressor(reg, q, qd, qdd), Ye = regressor(exact, q, qd, qdd);
    EXPECT_TRUE((Yr.array() == Ye.array()).all());
    const VecX ar = forwardDynamics(reg, q, qd, tr), ae = forwardDynamics(exact, q, qd, te);
    for (int i = 0; i < n; ++i) EXPECT_EQ(ar[i], ae[i]);
  }
}

TEST(RegularisedFriction, ShapeInsideTheBandContinuityDissipationAndOddness) {
  Actuator a;
  a.G = -40;
  a.B = 2e-4;
  a.Tc_pos = 0.3;
  a.Tc_neg = -0.45;  // asymmetric
  a.Tc_velocity = 0.05;
  Robot r;  // one joint; only the actuator matters for frictionTorques
  r.joints = {DHJoint{}};
  r.links = {LinkInertia{}};
  r.actuators = {a};
  auto f = [&](double v) { return frictionTorques(r, VecX(VecX::Constant(1, v)))[0]; };
  const double viscous = a.G * a.G * a.B, vs = a.Tc_velocity;
  // Formula inside: |G|·Tc_±·|s(q̇/v_s)|·sign plus the viscous part.
  for (double x : {0.1, 0.5, 0.9}) {
    EXPECT_NEAR(f(x * vs), viscous * x * vs + 40 * 0.3 * x * (3 - x * x) / 2, 1e-14);
    EXPECT_NEAR(f(-x * vs), -viscous * x * vs - 40 * 0.45 * x * (3 - x * x) / 2, 1e-14);
  }
  EXPECT_EQ(f(0.0), 0.0);
  // Continuous at ±v_s and at 0 (the exact model jumps by |G|·Tc there).
  const double eps = 1e-9;
  EXPECT_NEAR(f(vs * (1 - eps)), f(vs), 1e-7);
  EXPECT_NEAR(f(-vs * (1 - eps)), f(-vs), 1e-7);
  EXPECT_NEAR(f(1e-12), 0.0, 1e-9);
  EXPECT_NEAR(f(-1e-12), 0.0, 1e-9);
  // Monotone and dissipative over the whole range; odd when the friction is symmetric.
  Robot sym = r;
  sym.actuators[0].Tc_neg = -sym.actuators[0].Tc_pos;
  double prev = -std::numeric_limits<double>::infinity();
  for (int k = -3000; k <= 3000; ++k) {
    const double v = k * 2.5e-5;  // [−0.075, 0.075] = 1.5 band widths
    const double t = f(v);
    EXPECT_GE(t, prev) << v;
    EXPECT_GE(t * v, 0.0) << v;
    prev = t;
    const double ts = frictionTorques(sym, VecX(VecX::Constant(1, v)))[0];
    EXPECT_EQ(frictionTorques(sym, VecX(VecX::Constant(1, -v)))[0], -ts) << v;
  }
  // C¹ at ±v_s: the Coulomb slope from inside tends to 0 (only viscous slope remains).
  auto slope = [&](double v) {
    return frictionTorques<Jet6>(r, VecXT<Jet6>(VecXT<Jet6>::Constant(1, Jet6(v, 0))))[0].v[0];
  };
  EXPECT_NEAR(slope(vs * (1 - 1e-8)), viscous, 1e-4);
  EXPECT_NEAR(slope(-vs * (1 - 1e-8)), viscous, 1e-4);
  EXPECT_DOUBLE_EQ(slope(vs), viscous);
  EXPECT_DOUBLE_EQ(slope(2 * vs), viscous);
  // At rest the Jet carries the mean of the one-sided Coulomb slopes 1.5|G|Tc_±/v_s.
  EXPECT_NEAR(slope(0.0), viscous + 1.5 * 40 * (0.3 + 0.45) / 2 / vs, 1e-9);
  EXPECT_NEAR(slope(1e-9), viscous + 1.5 * 40 * 0.3 / vs, 1e-4);
  EXPECT_NEAR(slope(-1e-9), viscous + 1.5 * 40 * 0.45 / vs, 1e-4);
}

TEST(RegularisedFriction, JetDerivativesOfInverseDynamicsEqualFiniteDifferencesInsideTheBand) {
  const Robot r = regularisedChain(4100, 6);
  std::mt19937 rng(4100);
  const VecX q = randomVector(rng, 6, kPi), qdd = randomVector(rng, 6, 3);
  VecX qd(6);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  for (int i = 0; i < 6; ++i) qd[i] = u(rng) * r.actuators[i].Tc_velocity;  // all inside the band
  qd[2] = 0;  // and one exactly at rest
  Robot sym = r;  // at q̇ = 0 the derivative is two-sided only for symmetric friction
  sym.actuators[2].Tc_neg = -sym.actuators[2].Tc_pos;
  const DynamicsOptions o{true, Armature::full, true};
  const VecXT<Jet18> tau = rnea(sym, seed18(q, 0), seed18(qd, 6), seed18(qdd, 12), o);
  const double h = 1e-7;
  for (int k = 0; k < 18; ++k) {
    VecX xp[3] = {q, qd, qdd}, xm[3] = {q, qd, qdd};
    xp[k / 6][k % 6] += h;
    xm[k / 6][k % 6] -= h;
    const VecX fd = (rnea(sym, xp[0], xp[1], xp[2], o) - rnea(sym, xm[0], xm[1], xm[2], o)) / (2 * h);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(tau[i].v[k], fd[i], 2e-6 * (1 + std::abs(fd[i]))) << "i " << i << " k " << k;
  }
  // The friction part alone: diagonal, |G|·Tc·s'(q̇/v_s)/v_s + G²B.
  const VecXT<Jet6> tf = frictionTorques(sym, seed6(qd));
  for (int i = 0; i < 6; ++i) {
    const Actuator& a = sym.actuators[i];
    const double tc = qd[i] >= 0 ? a.Tc_pos : -a.Tc_neg;
    EXPECT_NEAR(tf[i].v[i], a.G * a.G * a.B + std::abs(a.G) * tc * 1.5 * (1 - std::pow(qd[i] / a.Tc_velocity, 2)) / a.Tc_velocity, 1e-12);
  }
}

TEST(RegularisedFriction, RegressorTimesParametersIsInverseDynamics) {
  for (unsigned seed = 4200; seed < 4210; ++seed) {
    const int n = 1 + static_cast<int>(seed % 7);
    const Robot r = regularisedChain(seed, n);
    std::mt19937 rng(seed);
    const VecX q = randomVector(rng, n, kPi), qdd = randomVector(rng, n, 3);
    VecX qd(n);
    std::uniform_real_distribution<double> u(-1.6, 1.6);
    for (int i = 0; i < n; ++i) qd[i] = u(rng) * r.actuators[i].Tc_velocity;  // inside and outside
    qd[0] = 0;
    const VecX p = dynamicParameters(r);
    const MatX Y = regressor(r, q, qd, qdd);
    EXPECT_TRUE(near(VecX(Y * p), rnea(r, q, qd, qdd), 1e-10)) << "seed " << seed;
    // The Coulomb columns are |G|·w± with w = s(q̇/v_s) on the side of q̇.
    for (int i = 0; i < n; ++i) {
      const Actuator& a = r.actuators[i];
      const int col = 10 * n + 4 * i;
      const double s = regularisedSign(qd[i] / a.Tc_velocity);
      EXPECT_DOUBLE_EQ(Y(i, col + 2), qd[i] > 0 ? std::abs(a.G) * s : 0.0);
      EXPECT_DOUBLE_EQ(Y(i, col + 3), qd[i] < 0 ? -std::abs(a.G) * s : 0.0);
    }
    // Linear in p: friction parameters scaled by 3 scale the friction torque by 3.
    Robot r3 = r;
    for (Actuator& a : r3.actuators) { a.B *= 3; a.Tc_pos *= 3; a.Tc_neg *= 3; }
    EXPECT_TRUE(near(VecX(regressor(r3, q, qd, qdd) * dynamicParameters(r3)), rnea(r3, q, qd, qdd), 1e-10));
    EXPECT_TRUE(near(frictionTorques(r3, qd), VecX(3 * frictionTorques(r, qd)), 1e-14));
  }
  // Jet regressor: its Coulomb columns' q̇ derivative matches finite differences in the band.
  const Robot r = regularisedChain(4250, 3);
  std::mt19937 rng(4250);
  const VecX q = randomVector(rng, 3, kPi), qdd = randomVector(rng, 3, 3);
  const VecX qd = (VecX(3) << 0.4 * r.actuators[0].Tc_velocity, -0.7 * r.actuators[1].Tc_velocity,
                   0.95 * r.actuators[2].Tc_velocity).finished();
  const MatXT<Jet6> YJ = regressor<Jet6>(r, seed6(q, -1), seed6(qd, 3), seed6(qdd, -1));
  const double h = 1e-7;
  for (int k = 0; k < 3; ++k) {
    VecX qp = qd, qm = qd;
    qp[k] += h;
    qm[k] -= h;
    const MatX dY = (regressor(r, q, qp, qdd) - regressor(r, q, qm, qdd)) / (2 * h);
    for (int c = 30; c < 42; ++c)
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(YJ(i, c).v[3 + k], dY(i, c), 1e-5 * (1 + std::abs(dY(i, c))));
  }
}

TEST(RegularisedFriction, DirectAndRecursiveLagrangeUseTheSameModel) {
  const Robot r = regularisedChain(4300, 4);
  std::mt19937 rng(4300);
  const VecX q = randomVector(rng, 4, kPi);
  VecX qd(4);
  for (int i = 0; i < 4; ++i) qd[i] = (i % 2 ? -0.6 : 0.3) * r.actuators[i].Tc_velocity;
  const VecX f = frictionTorques(r, qd);
  EXPECT_TRUE(near(directLagrange(r, q, qd).friction, f, 1e-15));
  EXPECT_TRUE(near(recursiveLagrange(r, q, qd).friction, f, 1e-15));
  const VecX qdd = randomVector(rng, 4, 2);
  const DirectModel d = directLagrange(r, q, qd);
  EXPECT_TRUE(near(VecX(d.H * qdd + d.h), rnea(r, q, qd, qdd), 1e-10));
}

TEST(RegularisedFriction, ValidateRejectsNegativeOrNonFiniteWidth) {
  Robot r = randomChain(4400, 3);
  EXPECT_NO_THROW(validate(r));
  for (double bad : {-1e-3, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Robot b = r;
    b.actuators[1].Tc_velocity = bad;
    try {
      validate(b);
      ADD_FAILURE() << "no error for Tc_velocity = " << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      EXPECT_NE(e.where().key.find("actuator.Tc_velocity"), std::string::npos) << e.where().key;
      EXPECT_NE(std::string(e.what()).find("Tc_velocity >= 0"), std::string::npos) << e.what();
    }
  }
  r.actuators[1].Tc_velocity = 0.02;
  EXPECT_NO_THROW(validate(r));
}

}  // namespace trajkit::test

// spec/20 reference cases: Example 3.2 (2-DOF arm, §7) and Example 3.3 (rotor corrections, §8.3).
#include "fixtures.hpp"

namespace trajkit::test {
namespace {

const DynamicsOptions kNoActuators{true, Armature::none, false};

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

}  // namespace

TEST(Example32, GoldenNumbers) {
  const Planar2R ex;
  const Robot r = ex.robot();
  const VecX q = Vec2(0.3, 0.6), qd = Vec2(1.0, -0.5), qdd = Vec2(0.2, 0.4);
  Mat2 Hg;
  Hg << 3.53040273789, 0.835201368946, 0.835201368946, 0.34;
  const Vec2 hKg(0.254089113028, 0.338785484037), hPg(27.088423669, 3.65879627324);
  const Vec2 taug(28.3826738772, 4.30062203107);
  const double tol = 1e-10;

  const JointSpaceModel rec = recursiveLagrange(r, q, qd, kNoActuators);
  EXPECT_TRUE(near(rec.H, Hg, tol));
  EXPECT_TRUE(near(rec.hK, hKg, tol));
  EXPECT_TRUE(near(rec.hP, hPg, tol));
  EXPECT_TRUE(near(VecX(rec.H * qdd + rec.h), taug, tol));

  const DirectModel dir = directLagrange(r, q, qd, kNoActuators);
  EXPECT_TRUE(near(dir.H, Hg, tol));
  EXPECT_TRUE(near(dir.hK, hKg, tol));
  EXPECT_TRUE(near(dir.hP, hPg, tol));
  EXPECT_NEAR(dir.christoffel[0](0, 1), -0.338785484037, tol);  // D_112
  EXPECT_NEAR(dir.christoffel[1](0, 0), 0.338785484037, tol);   // D_211

  EXPECT_TRUE(near(rnea(r, q, qd, qdd, kNoActuators), taug, tol));
  EXPECT_TRUE(near(crba(r, q, kNoActuators), Hg, tol));
  EXPECT_TRUE(near(computeGravity(r, q), hPg, tol));
  EXPECT_TRUE(near(nonLinearEffects(r, q, qd, kNoActuators), VecX(hKg + hPg), tol));
}

TEST(Example32, ClosedFormsAtRandomStates) {
  const Planar2R ex;
  const Robot r = ex.robot();
  std::mt19937 rng(32);
  for (int trial = 0; trial < 20; ++trial) {
    const VecX q = randomVector(rng, 2, kPi), qd = randomVector(rng, 2, 2), qdd = randomVector(rng, 2, 2);
    const double C1 = std::cos(q[0]), S2 = std::sin(q[1]), C2 = std::cos(q[1]), C12 = std::cos(q[0] + q[1]);
    const double l1 = ex.l1, lc1 = ex.lc1, lc2 = ex.lc2, m1 = ex.m1, m2 = ex.m2, g = ex.g;
    Mat2 H;
    H(0, 0) = m1 * lc1 * lc1 + m2 * (l1 * l1 + 2 * l1 * lc2 * C2 + lc2 * lc2) + ex.I1 + ex.I2;  // (3.71)
    H(0, 1) = H(1, 0) = m2 * (lc2 * lc2 + l1 * lc2 * C2) + ex.I2;                               // (3.72)
    H(1, 1) = m2 * lc2 * lc2 + ex.I2;                                                           // (3.73)
    const Vec2 hK(-2 * m2 * l1 * lc2 * S2 * qd[0] * qd[1] - m2 * l1 * lc2 * S2 * qd[1] * qd[1],  // (3.74)
                  m2 * l1 * lc2 * S2 * qd[0] * qd[0]);                                        // (3.75)
    const Vec2 hP(g * (m1 * lc1 * C1 + m2 * (l1 * C1 + lc2 * C12)), g * m2 * lc2 * C12);       // (3.83), (3.84)
    const double a2 = m2 * l1 * lc2;
    Mat2 C, N;
    C << -qd[1], -(qd[0] + qd[1]), qd[0], 0;
    C *= a2 * S2;
    N << 0, 2 * qd[0] + qd[1], -(2 * qd[0] + qd[1]), 0;
    N *= a2 * S2;

    const JointSpaceModel rec = recursiveLagrange(r, q, qd, kNoActuators);
    EXPECT_TRUE(near(rec.H, H, 1e-12));
    EXPECT_TRUE(near(rec.hK, hK, 1e-12));
    EXPECT_TRUE(near(rec.hP, hP, 1e-12));
    const DirectModel dir = directLagrange(r, q, qd, kNoActuators);
    EXPECT_TRUE(near(dir.H, H, 1e-12));
    EXPECT_TRUE(near(dir.hK, hK, 1e-12));
    EXPECT_TRUE(near(dir.hP, hP, 1e-12));
    EXPECT_TRUE(near(crba(r, q, kNoActuators), H, 1e-12));
    EXPECT_TRUE(near(rnea(r, q, qd, qdd, kNoActuators), VecX(H * qdd + hK + hP), 1e-12));
    const MatX Cm = computeCoriolisMatrix(r, q, qd, kNoActuators);
    EXPECT_TRUE(near(Cm, C, 1e-12));
    // Ḣ from the closed form: dH/dt = ∂H/∂q2 q̇2
    Mat2 Hd;
    Hd << -2 * a2 * S2 * qd[1], -a2 * S2 * qd[1], -a2 * S2 * qd[1], 0;
    EXPECT_TRUE(near(Mat2(Hd - 2 * Cm), N, 1e-12));
  }
}

TEST(Example32, Regressor723) {
  // (7.21)–(7.25): τ = Y(q, q̇, q̇, q̈) α with the 5 base parameters, compared with rnea.
  const Planar2R ex;
  const Robot r = ex.robot();
  const double alpha[5] = {ex.m1 * ex.lc1 * ex.lc1 + ex.m2 * (ex.l1 * ex.l1 + ex.lc2 * ex.lc2) + ex.I1 + ex.I2,
                           ex.m2 * ex.l1 * ex.lc2, ex.m2 * ex.lc2 * ex.lc2 + ex.I2,
                           ex.g * (ex.m1 * ex.lc1 + ex.m2 * ex.l1), ex.g * ex.m2 * ex.lc2};
  std::mt19937 rng(723);
  for (int trial = 0; trial < 10; ++trial) {
    const VecX q = randomVector(rng, 2, kPi), qd = randomVector(rng, 2, 2), qdd = randomVector(rng, 2, 2);
    const double C1 = std::cos(q[0]), S2 = std::sin(q[1]), C2 = std::cos(q[1]), C12 = std::cos(q[0] + q[1]);
    Eigen::Matrix<double, 2, 5> Y;
    Y << qdd[0], C2 * (2 * qdd[0] + qdd[1]) - S2 * (qd[1] * qd[0] + (qd[0] + qd[1]) * qd[1]), qdd[1], C1, C12,
        0, C2 * qdd[0] + S2 * qd[0] * qd[0], qdd[0] + qdd[1], 0, C12;
    const Vec2 tau = Y * Eigen::Map<const Eigen::Matrix<double, 5, 1>>(alpha);
    EXPECT_TRUE(near(rnea(r, q, qd, qdd, kNoActuators), tau, 1e-12));
  }
}

TEST(Example32, PrintedSignOf343Fails) {
  // Regression guard for the erratum: with the printed −g·l_{0,i−1} the second gravity row
  // would be [C1 g, +S1 g, 0, 0] and h_P2 = g m2 lc2 (C1 C2 + S1 S2) = g m2 lc2 cos(q1 − q2),
  // which must differ from the implemented (3.84) and from ∂P/∂q2.
  const Planar2R ex;
  const Robot r = ex.robot();
  const VecX q = Vec2(0.3, 0.6);
  const double printed = ex.g * ex.m2 * ex.lc2 * std::cos(q[0] - q[1]);
  const VecX hP = recursiveLagrange(r, q, VecX::Zero(2)).hP;
  const double h = 1e-6;
  VecX qp = q, qm = q;
  qp[1] += h;
  qm[1] -= h;
  const double dP = (potentialEnergy(r, qp) - potentialEnergy(r, qm)) / (2 * h);
  EXPECT_NEAR(hP[1], dP, 1e-7);
  EXPECT_GT(std::abs(printed - dP), 0.1);
}

TEST(Example33, GoldenNumbers) {
  // 3-DOF arm of Fig. 3.5 with general rotor axes (§8.3).
  const double e = 0.1, l1 = 0.2, l2 = 0.5, l3 = 0.4;
  Robot r;
  r.name = "example33";
  const double a[3] = {l1, l2, l3}, d[3] = {0, e, 0}, al[3] = {kPi / 2, 0, 0};
  for (int i = 0; i < 3; ++i) {
    DHJoint j;
    j.a = a[i];
    j.d = d[i];
    j.alpha = al[i];
    r.joints.push_back(j);
    r.links.push_back(LinkInertia{});
    r.actuators.push_back(Actuator{});
  }
  std::vector<RotorParameters> rotors(3);
  rotors[0] = {0.01, 50, Vec3::UnitZ()};
  rotors[1] = {0.02, 80, Vec3(0, 0.6, 0.8)};
  rotors[2] = {0.005, 30, Vec3(0.6, 0, 0.8)};
  const VecX q = Vec3(0.3, -0.7, 0.5), qd = Vec3(0.4, -0.9, 1.3);
  Mat3 HRg;
  HRg << 25, 0.96, -0.0579795918514, 0.96, 128, 0.12, -0.0579795918514, 0.12, 4.5;
  const Vec3 hRg(-0.0805378823211, -0.0357946143649, -0.024780886868);
  EXPECT_TRUE(near(rotorInertiaMatrix(r, rotors, q), HRg, 1e-10));
  EXPECT_TRUE(near(rotorBias(r, rotors, q, qd), hRg, 1e-10));
  const std::vector<MatX> DR = rotorChristoffel(r, rotors, q);
  VecX hR(3);
  for (int i = 0; i < 3; ++i) hR[i] = qd.dot(DR[i] * qd);  // (3.130)
  EXPECT_TRUE(near(hR, hRg, 1e-10));

  // Closed forms (3.143)–(3.152) at random states and random unit rotor axes.
  std::mt19937 rng(33);
  for (int trial = 0; trial < 10; ++trial) {
    rotors[1].axis = randomVector(rng, 3).normalized();
    rotors[2].axis = randomVector(rng, 3).normalized();
    const VecX qq = randomVector(rng, 3, kPi), qqd = randomVector(rng, 3, 2);
    const double S2 = std::sin(qq[1]), C2 = std::cos(qq[1]);
    const Vec3 t1 = rotors[1].axis, t2 = rotors[2].axis;
    const double K0 = rotors[0].K_R, K1 = rotors[1].K_R, K2 = rotors[2].K_R;
    const double n1 = rotors[0].nu, n2 = rotors[1].nu, n3 = rotors[2].nu;
    Mat3 HR;
    HR(0, 0) = K0 * n1 * n1;
    HR(0, 1) = HR(1, 0) = K1 * n2 * t1.y();
    HR(0, 2) = HR(2, 0) = K2 * n3 * (t2.x() * S2 + t2.y() * C2);
    HR(1, 1) = K1 * n2 * n2;
    HR(1, 2) = HR(2, 1) = K2 * n3 * t2.z();
    HR(2, 2) = K2 * n3 * n3;
    const double X = t2.x() * C2 - t2.y() * S2;
    const Vec3 hRc(K2 * n3 * X * qqd[1] * qqd[2], -K2 * n3 * X * qqd[0] * qqd[2], K2 * n3 * X * qqd[0] * qqd[1]);
    EXPECT_TRUE(near(rotorInertiaMatrix(r, rotors, qq), HR, 1e-12));
    EXPECT_TRUE(near(rotorBias(r, rotors, qq, qqd), hRc, 1e-12));
  }
}

TEST(Puma560, GravityAndInertiaSanity) {
  // Independent figures for the puma560 at q = 0 (arm stretched horizontally along x_0):
  // joint 1 axis is vertical, so gravity cannot load it; H is symmetric positive definite.
  const Robot r = puma560();
  const VecX q = VecX::Zero(6);
  const VecX g = computeGravity(r, q);
  EXPECT_NEAR(g[0], 0.0, 1e-12);
  const MatX H = crba(r, q);
  EXPECT_TRUE(near(H, MatX(H.transpose()), 1e-14));
  EXPECT_EQ(Eigen::LLT<MatX>(H).info(), Eigen::Success);
  // Reflected rotor inertia G²Jm on the diagonal (the dominant actuator term, §8.2).
  const MatX H0 = crba(r, q, DynamicsOptions{true, Armature::none, true});
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(H(i, i) - H0(i, i), r.actuators[i].Jm * r.actuators[i].G * r.actuators[i].G, 1e-12);
}

}  // namespace trajkit::test

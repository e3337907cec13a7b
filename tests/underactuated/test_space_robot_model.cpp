// The space-robot model against spec/60 §3 (held-out reference values, 1e-9) and §7 properties
// 1–4, 8, 9, 11: symmetry and definiteness of M, the Christoffel form, M from the kinetic
// energy of the bodies by finite differences, C from Lagrange's equations.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Eigenvalues>

#include "trajkit/core/error.hpp"
#include "trajkit/underactuated/space_robot.hpp"
#include "trajkit/underactuated/taylor.hpp"

namespace trajkit::underactuated {
namespace {

struct State {
  Vec3d q, qd;
};
const State S1{{0, 0, 0}, {0.1, 0.2, 0.3}};
const State S2{{0.3, -0.7, 1.2}, {0.5, -1.0, 2.0}};
const State S3{{-1.0, 2.0, -2.5}, {-0.3, 0.8, -1.5}};
const State kStates[3] = {S1, S2, S3};
constexpr double kTol = 1e-9;
/// The spec's 1e-9, widened to half a unit of the 10th significant digit the table prints
/// (29.64006830 is known to ±5e-9 only).
double tableTol(double v) { return std::max(kTol, 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(v))) - 9)); }

TEST(SpaceRobotModel, CoefficientsOfTable31) {
  const SpaceRobotCoefficients k = coefficients(SpaceRobotParams{});
  EXPECT_NEAR(k.A0, 593349.0 / 47000, 1e-12);
  EXPECT_NEAR(k.A1, 178651.0 / 47000, 1e-12);
  EXPECT_NEAR(k.A2, 179.0 / 188, 1e-12);
  EXPECT_NEAR(k.B01, 200.0 / 47, 1e-12);
  EXPECT_NEAR(k.B02, 60.0 / 47, 1e-12);
  EXPECT_NEAR(k.B12, 63.0 / 47, 1e-12);
}

TEST(SpaceRobotModel, ReferenceValuesOfSection3) {
  const PlanarFreeFloating2Link robot;
  const double M00[3] = {29.64006830, 23.79743048, 17.36049829}, M01[3] = {12.22484266, 8.448811806, 3.670758768},
               M02[3] = {3.398117537, 2.714081537, 0.5424619918}, M11[3] = {7.434063830, 5.724639938, 2.605466052},
               M12[3] = {2.292553191, 1.437841245, -0.1217456974}, C0[3] = {0.3936170213, -2.438411374, 0.9159128567},
               C1[3] = {-0.02765957447, -3.506539839, 0.8848117052}, C2[3] = {-0.006382978723, 0.3048014218, -0.2986693733},
               det[3] = {16.35232241, 36.31883650, 28.72853608}, T[3] = {0.8237209335, 3.355247242, 2.195335806},
               p0[3] = {6.428410623, 8.878066510, -3.085235461}, xE[3] = {2.598745024, 2.075917865, 1.307601705},
               yE[3] = {0.4255319149, 0.9708081233, -0.6039915827}, Dxu1[3] = {0.1001678429, 0.1806393271, 0.1838786305},
               Dxu2[3] = {-0.07193406968, -1.041742505, 1.058905466}, Dyu1[3] = {-0.2769290739, 0.1841998098, 0.1592533093},
               Dyu2[3] = {1.629907623, 0.5452257447, 0.06980050533};
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("S" + std::to_string(i + 1));
    const State& s = kStates[i];
    const Mat3d M = robot.massMatrix(s.q);
    EXPECT_NEAR(M(0, 0), M00[i], tableTol(M00[i]));
    EXPECT_NEAR(M(0, 1), M01[i], tableTol(M01[i]));
    EXPECT_NEAR(M(0, 2), M02[i], kTol);
    EXPECT_NEAR(M(1, 1), M11[i], kTol);
    EXPECT_NEAR(M(1, 2), M12[i], kTol);
    EXPECT_NEAR(M(2, 2), 0.9521276596, kTol);
    const Vec3d C = robot.coriolisVector(s.q, s.qd);
    EXPECT_NEAR(C[0], C0[i], kTol);
    EXPECT_NEAR(C[1], C1[i], kTol);
    EXPECT_NEAR(C[2], C2[i], kTol);
    EXPECT_NEAR(M.determinant(), det[i], tableTol(det[i]));
    EXPECT_NEAR(robot.kineticEnergy(s.q, s.qd), T[i], kTol);
    EXPECT_NEAR(robot.angularMomentum(s.q, s.qd), p0[i], kTol);
    const Vec2 p = robot.endEffector(s.q);
    EXPECT_NEAR(p[0], xE[i], kTol);
    EXPECT_NEAR(p[1], yE[i], kTol);
    const Mat2 D = robot.decouplingMatrix(s.q);
    EXPECT_NEAR(D(0, 0), Dxu1[i], kTol);
    EXPECT_NEAR(D(0, 1), Dxu2[i], kTol);
    EXPECT_NEAR(D(1, 0), Dyu1[i], kTol);
    EXPECT_NEAR(D(1, 1), Dyu2[i], kTol);
  }
}

TEST(SpaceRobotModel, EigenvaluesAndForwardDynamicsAndReducedInertia) {
  const PlanarFreeFloating2Link robot;
  const double eig[3][3] = {{0.1998147777, 2.303810026, 35.52263498},
                            {0.538921617, 2.452107559, 27.4831689},
                            {0.8702326888, 1.810118763, 18.23774055}};
  for (int i = 0; i < 3; ++i) {
    const Vec3d e = Eigen::SelfAdjointEigenSolver<Mat3d>(robot.massMatrix(kStates[i].q)).eigenvalues();
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(e[j], eig[i][j], 1e-7) << i << "," << j;
  }
  const Vec3d a0 = robot.forwardDynamics(S1.q, S1.qd, Vec2::Zero());
  EXPECT_NEAR(a0[0], -0.0492983813, 1e-9);
  EXPECT_NEAR(a0[1], 0.110549921, 1e-9);
  EXPECT_NEAR(a0[2], -0.08353596347, 1e-9);
  const Vec3d a1 = robot.forwardDynamics(S1.q, S1.qd, Vec2(1, -0.5));
  EXPECT_NEAR(a1[0], -0.3692153439, 1e-9);
  EXPECT_NEAR(a1[1], 1.937747048, 1e-9);
  EXPECT_NEAR(a1[2], -3.866464784, 1e-9);
  const Mat2 Mbar = robot.reducedDynamics(Vec3d::Zero(), Vec3d::Zero()).M_bar;
  EXPECT_NEAR(Mbar(0, 0), 2.392011411, 1e-9);
  EXPECT_NEAR(Mbar(0, 1), 0.8910229451, 1e-9);
  EXPECT_NEAR(Mbar(1, 0), 0.8910229451, 1e-9);
  EXPECT_NEAR(Mbar(1, 1), 0.5625468166, 1e-9);
  // The generic-scalar template agrees with the double path (Dual numbers carry value + slope).
  const Arr3<double> fd = forwardDynamicsT(robot.coefficients(), toArray(S1.q), toArray(S1.qd), Arr2<double>{1, -0.5});
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(fd[i], a1[i], 1e-13);
}

TEST(SpaceRobotModel, InputMatrixAndReducedIdentities) {
  const Mat32 H = PlanarFreeFloating2Link::inputMatrix();
  EXPECT_EQ(H.rows(), 3);
  EXPECT_EQ(H.cols(), 2);
  EXPECT_TRUE((H.transpose() * H).isApprox(Mat2::Identity()));
  EXPECT_EQ(H(0, 0), 0);
  EXPECT_EQ(H(0, 1), 0);
  const PlanarFreeFloating2Link robot;
  const Vec3d q(0, 0.4, 0.7);
  const Mat3d M = robot.massMatrix(q);
  const ReducedDynamics rd = robot.reducedDynamics(q, Vec3d(0.3, -0.2, 0.5));
  // (H^T M⁻¹ H)⁻¹ = M̄ and D = J* M̄⁻¹ (spec/60 §1.6, §5.3)
  EXPECT_LT((Mat2((H.transpose() * M.inverse() * H).inverse()) - rd.M_bar).norm(), 1e-12);
  EXPECT_LT((robot.decouplingMatrix(q) - robot.generalizedJacobian(q) * rd.M_bar.inverse()).norm(), 1e-12);
  EXPECT_NEAR(robot.decouplingMatrix(q).determinant() / robot.generalizedJacobian(q).determinant(), 1.474585487, 1e-8);
  // M̄ q̈_a + c̄ = u reproduces the full forward dynamics
  const Vec3d qd(0.3, -0.2, 0.5);
  const Vec2 u(0.7, -0.4);
  const Vec3d qdd = robot.forwardDynamics(q, qd, u);
  const ReducedDynamics r2 = robot.reducedDynamics(q, qd);
  EXPECT_LT((r2.M_bar * qdd.tail<2>() + r2.c_bar - u).norm(), 1e-12);
  EXPECT_LT((robot.inverseDynamicsActuated(q, qd, qdd) - u).norm(), 1e-12);
  EXPECT_THROW(robot.inverseDynamicsActuated(q, qd, qdd + Vec3d(0.1, 0, 0)), Error);
}

TEST(SpaceRobotModel, SymmetricPositiveDefiniteAndCyclicBaseAngle) {
  const PlanarFreeFloating2Link robot;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-M_PI, M_PI);
  for (int i = 0; i < 200; ++i) {
    const Vec3d q(d(rng), d(rng), d(rng));
    const Mat3d M = robot.massMatrix(q);
    EXPECT_EQ((M - M.transpose()).norm(), 0);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat3d>(M).eigenvalues()[0], 0);
    EXPECT_LT((M - robot.massMatrix(Vec3d(q[0] + 1.3, q[1], q[2]))).norm(), 1e-14);  // ∂M/∂q0 = 0
  }
}

TEST(SpaceRobotModel, ChristoffelMatrixIsConsistentAndSkew) {
  const PlanarFreeFloating2Link robot;
  const auto dM = massMatrixDerivativesT(robot.coefficients(), toArray(S2.q));
  const double h = 1e-6;
  for (int j = 0; j < 3; ++j) {  // the analytic ∂M/∂q_j against central differences
    const Vec3d e = Vec3d::Unit(j) * h;
    const Mat3d fd = (robot.massMatrix(S2.q + e) - robot.massMatrix(S2.q - e)) / (2 * h);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(dM[j][r][c], fd(r, c), 1e-8);
  }
  for (const State& s : kStates) {
    const Mat3d Cm = robot.coriolisMatrix(s.q, s.qd);
    EXPECT_LT((Cm * s.qd - robot.coriolisVector(s.q, s.qd)).norm(), 1e-12);
    Mat3d Mdot = Mat3d::Zero();
    const auto d = massMatrixDerivativesT(robot.coefficients(), toArray(s.q));
    for (int k = 0; k < 3; ++k)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) Mdot(r, c) += d[k][r][c] * s.qd[k];
    const Mat3d N = Mdot - 2 * Cm;
    EXPECT_LT((N + N.transpose()).norm(), 1e-12);
  }
}

/// T from the bodies directly: Σ ½ m_i |ρ̇_i|² + ½ θ_i ω_i², the velocities by a dual number
/// along q̇ (independent of the M(q) formulas).
double bodyKineticEnergy(const SpaceRobotParams& p, const Vec3d& q, const Vec3d& qd) {
  using D = Dual<double>;
  const Arr3<D> qq{D(q[0], qd[0]), D(q[1], qd[1]), D(q[2], qd[2])};
  const auto rho = bodyPositionsT(p, qq);
  const double w[3] = {qd[0], qd[0] + qd[1], qd[0] + qd[1] + qd[2]};
  double T = 0;
  for (int i = 0; i < 3; ++i)
    T += 0.5 * p.m[i] * (rho[i][0].d * rho[i][0].d + rho[i][1].d * rho[i][1].d) + 0.5 * p.theta[i] * w[i] * w[i];
  return T;
}

TEST(SpaceRobotModel, MassMatrixIsTheHessianOfTheBodiesKineticEnergy) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> par(0.3, 3.0), ang(-3.5, 3.5);
  for (int trial = 0; trial < 6; ++trial) {
    SpaceRobotParams p;
    p.phi0 = par(rng);
    for (int i = 0; i < 3; ++i) {
      p.m[i] = par(rng);
      p.theta[i] = par(rng);
      p.l[i] = par(rng);
    }
    const PlanarFreeFloating2Link robot(p);
    const Vec3d q(ang(rng), ang(rng), ang(rng)), qd(ang(rng), ang(rng), ang(rng));
    // T is quadratic in q̇: the second difference with step h is exact up to rounding.
    const double h = 1e-2;
    Mat3d Mfd;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const Vec3d ei = Vec3d::Unit(i) * h, ej = Vec3d::Unit(j) * h;
        Mfd(i, j) = (bodyKineticEnergy(p, q, qd + ei + ej) - bodyKineticEnergy(p, q, qd + ei - ej) -
                     bodyKineticEnergy(p, q, qd - ei + ej) + bodyKineticEnergy(p, q, qd - ei - ej)) / (4 * h * h);
      }
    const Mat3d M = robot.massMatrix(q);
    EXPECT_LT((Mfd - M).norm(), 1e-6 * M.norm()) << trial;
    EXPECT_NEAR(bodyKineticEnergy(p, q, qd), robot.kineticEnergy(q, qd), 1e-12 * (1 + robot.kineticEnergy(q, qd)));
    // Lagrange: C_i = Σ_k ∂p_i/∂q_k q̇_k − ∂T/∂q_i, p = M q̇, by central differences in q.
    const double e = 1e-6;
    Vec3d C;
    for (int i = 0; i < 3; ++i) {
      double dp = 0;
      for (int k = 0; k < 3; ++k) {
        const Vec3d ek = Vec3d::Unit(k) * e;
        dp += ((robot.massMatrix(q + ek) * qd)[i] - (robot.massMatrix(q - ek) * qd)[i]) / (2 * e) * qd[k];
      }
      const Vec3d ei = Vec3d::Unit(i) * e;
      C[i] = dp - (bodyKineticEnergy(p, q + ei, qd) - bodyKineticEnergy(p, q - ei, qd)) / (2 * e);
    }
    EXPECT_LT((C - robot.coriolisVector(q, qd)).norm(), 1e-6 * (1 + C.norm())) << trial;
    // Σ m_i ρ_i = 0, and the end effector is ρ2 + (l2/2) e(α2)
    const Mat23 rho = robot.bodyPositionsCoM(q);
    EXPECT_LT((p.m[0] * rho.col(0) + p.m[1] * rho.col(1) + p.m[2] * rho.col(2)).norm(), 1e-12);
    const double a2 = q.sum();
    EXPECT_LT((robot.endEffector(q) - rho.col(2) - 0.5 * p.l[2] * Vec2(std::cos(a2), std::sin(a2))).norm(), 1e-12);
    // the momentum p0 equals Σ m_i (ρ_i × ρ̇_i) + Σ θ_i ω_i
    using D = Dual<double>;
    const auto r = bodyPositionsT(p, Arr3<D>{D(q[0], qd[0]), D(q[1], qd[1]), D(q[2], qd[2])});
    const double w[3] = {qd[0], qd[0] + qd[1], qd[0] + qd[1] + qd[2]};
    double L = 0;
    for (int i = 0; i < 3; ++i) L += p.m[i] * (r[i][0].v * r[i][1].d - r[i][1].v * r[i][0].d) + p.theta[i] * w[i];
    EXPECT_NEAR(L, robot.angularMomentum(q, qd), 1e-11 * (1 + std::abs(L)));
  }
}

TEST(SpaceRobotModel, JacobiansAgainstDifferences) {
  const PlanarFreeFloating2Link robot;
  const double h = 1e-6;
  Mat23 fd;
  for (int j = 0; j < 3; ++j) {
    const Vec3d e = Vec3d::Unit(j) * h;
    fd.col(j) = (robot.endEffector(S2.q + e) - robot.endEffector(S2.q - e)) / (2 * h);
  }
  EXPECT_LT((fd - robot.endEffectorJacobian(S2.q)).norm(), 1e-8);
  // J̇ q̇ = d/dt (J q̇) at fixed q̇ along q + t q̇
  const Vec2 jdqd = (robot.endEffectorJacobian(S2.q + h * S2.qd) * S2.qd - robot.endEffectorJacobian(S2.q - h * S2.qd) * S2.qd) / (2 * h);
  EXPECT_LT((jdqd - robot.jacobianDotTimesQd(S2.q, S2.qd)).norm(), 1e-7);
}

TEST(SpaceRobotModel, NonPhysicalParametersAreRejected) {
  SpaceRobotParams p;
  p.m[1] = 0;
  EXPECT_THROW(PlanarFreeFloating2Link{p}, Error);
  p = {};
  p.theta[0] = -1;
  EXPECT_THROW(PlanarFreeFloating2Link{p}, Error);
  p = {};
  p.l[2] = std::nan("");
  EXPECT_THROW(PlanarFreeFloating2Link{p}, Error);
  try {
    p = {};
    p.m[2] = -3;
    PlanarFreeFloating2Link robot(p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("m2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace trajkit::underactuated

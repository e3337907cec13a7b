// ceres::Jet instantiations give exact derivatives: compared with central finite differences
// and with the analytic identities ∂P/∂q = g(q), ∂K/∂q̇ = H q̇, Ḣ − 2C skew (exact Ḣ).
#include "fixtures.hpp"
#include "trajkit/dynamics/jet.hpp"

namespace trajkit::test {
namespace {

template <int N>
VecXT<JetN<N>> seed(const VecX& x, int offset) {
  VecXT<JetN<N>> j(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) j[i] = JetN<N>(x[i], static_cast<int>(offset + i));
  return j;
}

template <int N>
VecXT<JetN<N>> constant(const VecX& x) {
  VecXT<JetN<N>> j(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) j[i] = JetN<N>(x[i]);
  return j;
}

}  // namespace

TEST(Jet, InverseDynamicsDerivativesEqualFiniteDifferences) {
  const Robot r = puma560();
  std::mt19937 rng(3000);
  const VecX q = randomVector(rng, 6, kPi), qd = randomVector(rng, 6, 2), qdd = randomVector(rng, 6, 3);
  const DynamicsOptions o{true, Armature::full, true};
  const VecXT<Jet18> tau = rnea(r, seed<18>(q, 0), seed<18>(qd, 6), seed<18>(qdd, 12), o);
  const VecX tau0 = rnea(r, q, qd, qdd, o);
  MatX J(6, 18), Jfd(6, 18);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(tau[i].a, tau0[i], 1e-12 * (1 + std::abs(tau0[i])));
    J.row(i) = tau[i].v.transpose();
  }
  const double h = 1e-6;
  for (int k = 0; k < 18; ++k) {
    VecX xp[3] = {q, qd, qdd}, xm[3] = {q, qd, qdd};
    xp[k / 6][k % 6] += h;
    xm[k / 6][k % 6] -= h;
    Jfd.col(k) = (rnea(r, xp[0], xp[1], xp[2], o) - rnea(r, xm[0], xm[1], xm[2], o)) / (2 * h);
  }
  EXPECT_TRUE(near(J, Jfd, 1e-7));
  // ∂τ/∂q̈ = H exactly
  EXPECT_TRUE(near(MatX(J.rightCols(6)), crba(r, q, o), 1e-12));
}

TEST(Jet, ForwardDynamicsAndInertiaDerivatives) {
  const Robot r = randomChain(3100, 6);
  std::mt19937 rng(3100);
  const VecX q = randomVector(rng, 6, kPi), qd = randomVector(rng, 6, 2), tau = randomVector(rng, 6, 3);
  const VecXT<Jet18> qdd = forwardDynamics(r, seed<18>(q, 0), seed<18>(qd, 6), seed<18>(tau, 12));
  const double h = 1e-6;
  for (int k = 0; k < 18; ++k) {
    VecX xp[3] = {q, qd, tau}, xm[3] = {q, qd, tau};
    xp[k / 6][k % 6] += h;
    xm[k / 6][k % 6] -= h;
    const VecX fd = (forwardDynamics(r, xp[0], xp[1], xp[2]) - forwardDynamics(r, xm[0], xm[1], xm[2])) / (2 * h);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(qdd[i].v[k], fd[i], 1e-6 * (1 + std::abs(fd[i])));
  }
  // ∂H/∂q_k from crba<Jet6> against finite differences
  const MatXT<Jet6> HJ = crba(r, seed<6>(q, 0));
  for (int k = 0; k < 6; ++k) {
    const VecX e = h * VecX::Unit(6, k);
    const MatX fd = (crba(r, VecX(q + e)) - crba(r, VecX(q - e))) / (2 * h);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) EXPECT_NEAR(HJ(i, j).v[k], fd(i, j), 1e-7);
  }
}

// At an equilibrium (τ = g(q), q̇ = 0) every q̈ is exactly zero; its derivatives must still be
// right (Eigen 3.4's triangular solve would drop them: see forward_dynamics.hxx).
TEST(Jet, ForwardDynamicsDerivativesAtAnEquilibrium) {
  const Robot r = randomChain(3150, 6);
  std::mt19937 rng(3150);
  const VecX q = randomVector(rng, 6, kPi), zero = VecX::Zero(6);
  DynamicsOptions noCoulomb;
  noCoulomb.friction = false;
  // τ from the same Jet kernel that forms forwardDynamics' bias, so that q̈ is exactly zero.
  const VecXT<Jet12> tauJ = rnea(r, constant<12>(q), constant<12>(zero), constant<12>(zero), noCoulomb);
  VecX tau(6);
  for (int i = 0; i < 6; ++i) tau[i] = tauJ[i].a;
  const VecXT<Jet12> qdd = forwardDynamics(r, seed<12>(q, 0), seed<12>(zero, 6), constant<12>(tau), noCoulomb);
  for (int i = 0; i < 6; ++i) ASSERT_EQ(qdd[i].a, 0.0);
  const double h = 1e-6;
  for (int k = 0; k < 12; ++k) {
    VecX xp[2] = {q, zero}, xm[2] = {q, zero};
    xp[k / 6][k % 6] += h;
    xm[k / 6][k % 6] -= h;
    const VecX fd = (forwardDynamics(r, xp[0], xp[1], tau, noCoulomb) - forwardDynamics(r, xm[0], xm[1], tau, noCoulomb)) / (2 * h);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(qdd[i].v[k], fd[i], 1e-6 * (1 + std::abs(fd[i]))) << i << " " << k;
  }
}

TEST(Jet, AnalyticIdentities) {
  for (unsigned s = 3200; s < 3206; ++s) {
    const int n = 2 + static_cast<int>(s % 5);
    const Robot r = randomChain(s, n, {true, s % 2 == 0, true, true});
    std::mt19937 rng(s);
    const VecX q = randomVector(rng, n, kPi), qd = randomVector(rng, n, 2);
    // ∂P/∂q = g(q)
    const Jet6 P = potentialEnergy(r, seed<6>(q, 0));
    const VecX g = computeGravity(r, q);
    for (int i = 0; i < n; ++i) EXPECT_NEAR(P.v[i], g[i], 1e-12 * (1 + g.cwiseAbs().maxCoeff()));
    // ∂K/∂q̇ = H q̇ (with rotors)
    const Jet6 K = kineticEnergy(r, constant<6>(q), seed<6>(qd, 0));
    const VecX Hqd = crba(r, q) * qd;
    for (int i = 0; i < n; ++i) EXPECT_NEAR(K.v[i], Hqd[i], 1e-12 * (1 + Hqd.cwiseAbs().maxCoeff()));
    // Ḣ exactly (directional derivative along q̇) ⇒ Ḣ − 2C skew to round-off (J.12)
    VecXT<Jet6> qj = constant<6>(q);
    for (int i = 0; i < n; ++i) qj[i].v[0] = qd[i];
    const MatXT<Jet6> HJ = crba(r, qj);
    MatX Hdot(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) Hdot(i, j) = HJ(i, j).v[0];
    const MatX N = Hdot - 2 * computeCoriolisMatrix(r, q, qd);
    EXPECT_LT((N + N.transpose()).cwiseAbs().maxCoeff(), 1e-12 * (1 + N.cwiseAbs().maxCoeff()));
  }
}

TEST(Jet, RegressorAndGravityInstantiated) {
  const Robot r = randomChain(3300, 7);
  std::mt19937 rng(3300);
  const VecX q = randomVector(rng, 7, kPi), qd = randomVector(rng, 7, 2), qdd = randomVector(rng, 7, 2);
  const MatXT<Jet21> Y = regressor(r, seed<21>(q, 0), seed<21>(qd, 7), seed<21>(qdd, 14));
  const VecXT<Jet21> tau = rnea(r, seed<21>(q, 0), seed<21>(qd, 7), seed<21>(qdd, 14));
  const VecX p = dynamicParameters(r);
  for (int i = 0; i < 7; ++i) {
    Jet21 s(0);
    for (int k = 0; k < p.size(); ++k) s += Y(i, k) * p[k];
    EXPECT_NEAR(s.a, tau[i].a, 1e-10 * (1 + std::abs(tau[i].a)));
    EXPECT_LT((s.v - tau[i].v).cwiseAbs().maxCoeff(), 1e-9 * (1 + tau[i].v.cwiseAbs().maxCoeff()));
  }
  const VecXT<Jet12> gj = computeGravity(r, seed<12>(q, 0));
  EXPECT_NEAR(gj[3].a, computeGravity(r, q)[3], 1e-13);
}

}  // namespace trajkit::test

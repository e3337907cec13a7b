// rneaDerivatives (analytic ∂τ/∂q, ∂τ/∂q̇, ∂τ/∂q̈ of the Newton–Euler inverse dynamics) against
// two independent derivatives of rnea: the ceres::Jet forward-mode derivatives (to 1e-10) and
// central finite differences (to the truncation error), for the puma560, the planar 2R, the
// puma in the general joint form (origin + axis), and random chains with prismatic and
// x-type joints, and the puma with regularised Coulomb friction; every armature model, with and without gravity and friction.
#include "fixtures.hpp"
#include "trajkit/dynamics/jet.hpp"
#include "trajkit/dynamics/rnea_derivatives.hpp"
#include "trajkit/model/joint_form.hpp"

namespace trajkit::test {
namespace {

const DynamicsOptions kOptions[] = {
    {true, Armature::full, true},       {true, Armature::reflected, true}, {true, Armature::none, true},
    {false, Armature::full, false},     {true, Armature::reflected, false}, {false, Armature::none, false}};

std::vector<Robot> robots() {
  std::vector<Robot> out = {puma560(), Planar2R().robot(), toGeneralJoints(puma560())};
  Robot band = puma560();  // regularised Coulomb friction: |q̇| < 3 rad/s is inside the band
  band.name = "puma560 (Coulomb band)";
  for (Actuator& a : band.actuators) a.Tc_velocity = 3;
  out.push_back(band);
  RandomChainOptions o;
  o.xJoints = true;
  o.randomBase = true;
  for (unsigned seed = 7100; seed < 7108; ++seed) {
    Robot r = randomChain(seed, 1 + static_cast<int>(seed % 7), o);
    if (seed % 2) r = toGeneralJoints(r);
    out.push_back(r);
  }
  return out;
}

/// (∂τ/∂q, ∂τ/∂q̇, ∂τ/∂q̈) from one rnea pass with Jets of size 3n, n ≤ 7 (Jet21).
std::array<MatX, 3> jetDerivatives(const Robot& r, const VecX& q, const VecX& qd, const VecX& qdd,
                                   const DynamicsOptions& o) {
  const int n = r.dof();
  VecXT<Jet21> jq(n), jqd(n), jqdd(n);
  for (int i = 0; i < n; ++i) {
    jq[i] = Jet21(q[i], i);
    jqd[i] = Jet21(qd[i], n + i);
    jqdd[i] = Jet21(qdd[i], 2 * n + i);
  }
  const VecXT<Jet21> tau = rnea(r, jq, jqd, jqdd, o);
  std::array<MatX, 3> d = {MatX(n, n), MatX(n, n), MatX(n, n)};
  for (int i = 0; i < n; ++i)
    for (int b = 0; b < 3; ++b) d[b].row(i) = tau[i].v.segment(b * n, n).transpose();
  return d;
}

}  // namespace

TEST(RneaDerivatives, EqualJetDerivatives) {
  std::mt19937 rng(7000);
  RneaDerivativesWorkspace ws;
  MatX dq, dqd, dqdd;
  int compared = 0;
  const std::vector<Robot> all = robots();
  for (const Robot& r : all) {
    const int n = r.dof();
    for (const DynamicsOptions& o : kOptions)
      for (int k = 0; k < 3; ++k) {
        const VecX q = randomVector(rng, n, kPi), qd = randomVector(rng, n, 2), qdd = randomVector(rng, n, 3);
        rneaDerivatives(r, q, qd, qdd, ws, dq, dqd, dqdd, o);
        const std::array<MatX, 3> jet = jetDerivatives(r, q, qd, qdd, o);
        const std::string what = r.name + " armature " + armatureName(o.armature) + (o.friction ? " friction" : "");
        EXPECT_TRUE(near(dq, jet[0], 1e-10)) << what;
        EXPECT_TRUE(near(dqd, jet[1], 1e-10)) << what;
        EXPECT_TRUE(near(dqdd, jet[2], 1e-10)) << what;
        EXPECT_TRUE(near(ws.tau, rnea(r, q, qd, qdd, o), 1e-13)) << what;
        ++compared;
      }
  }
  EXPECT_EQ(compared, static_cast<int>(all.size()) * 6 * 3);
}

TEST(RneaDerivatives, EqualFiniteDifferences) {
  // Central differences of the double rnea (step 1e-6: truncation and rounding ~1e-9 relative),
  // away from q̇ = 0 so that the Coulomb sign does not switch within the step.
  std::mt19937 rng(7200);
  RneaDerivativesWorkspace ws;
  MatX dq, dqd, dqdd;
  const double h = 1e-6;
  for (const Robot& r : robots()) {
    const int n = r.dof();
    for (const DynamicsOptions& o : kOptions) {
      const VecX q = randomVector(rng, n, kPi), qdd = randomVector(rng, n, 3);
      VecX qd = randomVector(rng, n, 2);
      for (int i = 0; i < n; ++i) qd[i] += qd[i] >= 0 ? 0.1 : -0.1;
      rneaDerivatives(r, q, qd, qdd, ws, dq, dqd, dqdd, o);
      MatX fq(n, n), fqd(n, n), fqdd(n, n);
      for (int k = 0; k < n; ++k) {
        const VecX e = VecX::Unit(n, k) * h;
        fq.col(k) = (rnea(r, VecX(q + e), qd, qdd, o) - rnea(r, VecX(q - e), qd, qdd, o)) / (2 * h);
        fqd.col(k) = (rnea(r, q, VecX(qd + e), qdd, o) - rnea(r, q, VecX(qd - e), qdd, o)) / (2 * h);
        fqdd.col(k) = (rnea(r, q, qd, VecX(qdd + e), o) - rnea(r, q, qd, VecX(qdd - e), o)) / (2 * h);
      }
      const std::string what = r.name + " armature " + armatureName(o.armature);
      EXPECT_TRUE(near(dq, fq, 1e-7)) << what;
      EXPECT_TRUE(near(dqd, fqd, 1e-7)) << what;
      EXPECT_TRUE(near(dqdd, fqdd, 1e-7)) << what;
    }
  }
}

TEST(RneaDerivatives, ArmatureModelsDifferAsExpected) {
  // ∂τ/∂q̈ is H (+ H^R): reflected adds exactly diag(G²Jm) to none; full differs from reflected
  // off the diagonal (the rotor couplings), and only full has rotor terms in ∂τ/∂q̇.
  const Robot r = puma560();
  std::mt19937 rng(7300);
  const VecX q = randomVector(rng, 6, kPi), qd = randomVector(rng, 6, 2), qdd = randomVector(rng, 6, 3);
  RneaDerivativesWorkspace ws(r);
  std::array<MatX, 3> none, refl, full;
  for (auto [a, out] : {std::pair{Armature::none, &none}, std::pair{Armature::reflected, &refl}, std::pair{Armature::full, &full}})
    rneaDerivatives(r, q, qd, qdd, ws, (*out)[0], (*out)[1], (*out)[2], DynamicsOptions{true, a, false});
  VecX G2Jm(6);
  for (int i = 0; i < 6; ++i) G2Jm[i] = r.actuators[i].G * r.actuators[i].G * r.actuators[i].Jm;
  EXPECT_TRUE(near(refl[2], MatX(none[2] + MatX(G2Jm.asDiagonal())), 1e-14));
  EXPECT_TRUE(near(refl[0], none[0], 1e-14));
  EXPECT_TRUE(near(refl[1], none[1], 1e-14));
  EXPECT_GT((full[2] - refl[2]).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_GT((full[1] - refl[1]).cwiseAbs().maxCoeff(), 1e-4);
}

}  // namespace trajkit::test

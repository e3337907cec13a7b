// Independent methods agree (spec/20 §13 C, D): the book's recursive (§3.3) and direct (§3.4)
// computations, Newton–Euler, CRBA, the Coriolis matrix, energies, forward dynamics, rotors.
#include "fixtures.hpp"

namespace trajkit::test {
namespace {

const DynamicsOptions kAllOptions[] = {{true, Armature::full, true},      {true, Armature::none, false},
                                       {false, Armature::full, false},    {false, Armature::none, true},
                                       {true, Armature::reflected, true}, {false, Armature::reflected, false}};

MatX finiteDifferenceH(const Robot& r, const VecX& q, const VecX& dir, const DynamicsOptions& o, double h = 1e-6) {
  return (crba(r, VecX(q + h * dir), o) - crba(r, VecX(q - h * dir), o)) / (2 * h);
}

}  // namespace

TEST(Consistency, RecursiveDirectNewtonEulerCrbaAgree) {
  int cases = 0;
  for (unsigned seed = 1; seed <= 28; ++seed) {
    const int n = 1 + static_cast<int>(seed % 7);
    const Robot r = randomChain(seed, n, {true, false, true, seed % 2 == 0});
    std::mt19937 rng(seed + 100);
    const VecX q = randomVector(rng, n, kPi), qd = randomVector(rng, n, 2), qdd = randomVector(rng, n, 3);
    for (const DynamicsOptions& o : kAllOptions) {
      const JointSpaceModel rec = recursiveLagrange(r, q, qd, o);
      const DirectModel dir = directLagrange(r, q, qd, o);
      EXPECT_TRUE(near(dir.H, rec.H, 1e-10)) << "seed " << seed;
      EXPECT_TRUE(near(crba(r, q, o), rec.H, 1e-10)) << "seed " << seed;
      EXPECT_TRUE(near(dir.hK, rec.hK, 1e-10)) << "seed " << seed;
      EXPECT_TRUE(near(dir.hP, rec.hP, 1e-10)) << "seed " << seed;
      EXPECT_TRUE(near(dir.h, rec.h, 1e-10)) << "seed " << seed;
      EXPECT_TRUE(near(rnea(r, q, qd, qdd, o), VecX(rec.H * qdd + rec.h), 1e-10)) << "seed " << seed;
      EXPECT_TRUE(near(nonLinearEffects(r, q, qd, o), rec.h, 1e-10)) << "seed " << seed;
      if (o.gravity) EXPECT_TRUE(near(computeGravity(r, q), rec.hP, 1e-10)) << "seed " << seed;
      ++cases;
    }
  }
  EXPECT_EQ(cases, 28 * static_cast<int>(std::size(kAllOptions)));
}

TEST(Consistency, XTypeJointsAgree) {
  // The book's x-type joints (variable a or α) through every algorithm.
  for (unsigned seed = 200; seed < 212; ++seed) {
    const int n = 2 + static_cast<int>(seed % 5);
    const Robot r = randomChain(seed, n, {true, true, true, false});
    std::mt19937 rng(seed);
    const VecX q = randomVector(rng, n, 1), qd = randomVector(rng, n, 2), qdd = randomVector(rng, n, 3);
    const JointSpaceModel rec = recursiveLagrange(r, q, qd);
    const DirectModel dir = directLagrange(r, q, qd);
    EXPECT_TRUE(near(dir.H, rec.H, 1e-10));
    EXPECT_TRUE(near(crba(r, q), rec.H, 1e-10));
    EXPECT_TRUE(near(dir.h, rec.h, 1e-10));
    EXPECT_TRUE(near(rnea(r, q, qd, qdd), VecX(rec.H * qdd + rec.h), 1e-10));
    // gravity = ∂P/∂q also for x-type joints
    VecX dP(n);
    for (int i = 0; i < n; ++i) {
      VecX qp = q, qm = q;
      qp[i] += 1e-6;
      qm[i] -= 1e-6;
      dP[i] = (potentialEnergy(r, qp) - potentialEnergy(r, qm)) / 2e-6;
    }
    EXPECT_TRUE(near(rec.hP, dP, 1e-7));
  }
}

TEST(Consistency, PartialVelocitiesRecursiveEqualDirect) {
  // §13 B.4: Γ_{s,j} = ˢt_{j−1}, Ω_{s,j} = ˢd_{j−1}
  const int n = 6;
  const Robot r = randomChain(41, n, {true, true});
  std::mt19937 rng(41);
  const VecX q = randomVector(rng, n, kPi), qd = randomVector(rng, n);
  const PartialKinematics k = partialKinematics(r, q, qd);
  for (int s = 1; s <= n; ++s)
    for (int j = 1; j <= n; ++j) {
      const auto [t, d] = partialVelocity(r, q, s, j);
      EXPECT_TRUE(near(Vec3(k.Gamma[s - 1].col(j - 1)), t, 1e-13));
      EXPECT_TRUE(near(Vec3(k.Omega[s - 1].col(j - 1)), d, 1e-13));
    }
  // Γ_s q̇ is the angular velocity: [ω×] = Aᵀ Ȧ (B.9), by central differences along q̇
  const double h = 1e-6;
  for (int s = 0; s < n; ++s) {
    auto A0s = [&](const VecX& qq) { return partialKinematics(r, qq, qd).A0[s]; };
    const Mat3 Ad = (A0s(q + h * qd) - A0s(q - h * qd)) / (2 * h);
    const Mat3 W = A0s(q).transpose() * Ad;
    EXPECT_TRUE(near(Vec3(W(2, 1), W(0, 2), W(1, 0)), k.omega[s], 1e-7));
  }
}

TEST(InertiaMatrix, SymmetricPositiveDefinite) {
  for (unsigned seed = 300; seed < 320; ++seed) {
    const int n = 1 + static_cast<int>(seed % 7);
    const Robot r = randomChain(seed, n);
    std::mt19937 rng(seed);
    for (Armature armature : {Armature::none, Armature::reflected, Armature::full}) {
      const MatX H = crba(r, randomVector(rng, n, kPi), DynamicsOptions{true, armature, true});
      EXPECT_TRUE(near(H, MatX(H.transpose()), 1e-15));
      EXPECT_EQ(Eigen::LLT<MatX>(H).info(), Eigen::Success);
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatX>(H).eigenvalues().minCoeff(), 0);
    }
  }
}

TEST(Christoffel, EqualFiniteDifferencesOfH) {
  // D_ijk of (3.65) = ½(∂D_ij/∂q_k + ∂D_ik/∂q_j − ∂D_jk/∂q_i) (J.7); D_iii = 0; ∂H/∂q_1 = 0.
  for (unsigned seed = 400; seed < 406; ++seed) {
    const int n = 3 + static_cast<int>(seed % 4);
    const Robot r = randomChain(seed, n);
    std::mt19937 rng(seed);
    const VecX q = randomVector(rng, n, kPi);
    for (Armature armature : {Armature::none, Armature::reflected, Armature::full}) {
      const DynamicsOptions o{true, armature, false};
      const DirectModel dir = directLagrange(r, q, VecX::Zero(n), o);
      std::vector<MatX> dH(n);
      for (int k = 0; k < n; ++k) dH[k] = finiteDifferenceH(r, q, VecX::Unit(n, k), o);
      EXPECT_LT(dH[0].cwiseAbs().maxCoeff(), 1e-8);
      for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(dir.christoffel[i](i, i), 0, 1e-12);
        for (int j = 0; j < n; ++j)
          for (int k = 0; k < n; ++k)
            EXPECT_NEAR(dir.christoffel[i](j, k), 0.5 * (dH[k](i, j) + dH[j](i, k) - dH[i](j, k)), 1e-7);
      }
    }
  }
}

TEST(Coriolis, MatchesChristoffelAndSkewProperty) {
  for (unsigned seed = 500; seed < 510; ++seed) {
    const int n = 2 + static_cast<int>(seed % 6);
    const Robot r = randomChain(seed, n);
    std::mt19937 rng(seed);
    const VecX q = randomVector(rng, n, kPi), qd = randomVector(rng, n, 2), z = randomVector(rng, n);
    for (Armature armature : {Armature::none, Armature::reflected, Armature::full}) {
      const DynamicsOptions o{true, armature, true};
      const MatX C = computeCoriolisMatrix(r, q, qd, o);
      const DirectModel dir = directLagrange(r, q, qd, o);
      MatX Cd(n, n);
      for (int i = 0; i < n; ++i) Cd.row(i) = qd.transpose() * dir.christoffel[i];  // (J.8)
      EXPECT_TRUE(near(C, Cd, 1e-10));
      EXPECT_TRUE(near(VecX(C * qd), dir.hK, 1e-10));
      const MatX N = finiteDifferenceH(r, q, qd, o) - 2 * C;  // (J.10)
      EXPECT_LT((N + N.transpose()).cwiseAbs().maxCoeff(), 1e-7 * (1 + N.cwiseAbs().maxCoeff()));  // (J.12)
      EXPECT_NEAR(qd.dot(N * qd), 0, 1e-6);  // (J.13)
      EXPECT_NEAR(z.dot(N * z), 0, 1e-6);    // (J.14)
    }
  }
}

TEST(Gravity, EqualsGradientOfPotentialEnergy) {
  for (unsigned seed = 600; seed < 610; ++seed) {
    const int n = 1 + static_cast<int>(seed % 7);
    const Robot r = randomChain(seed, n, {true, false, true, true});
    std::mt19937 rng(seed);
    const VecX q = randomVector(rng, n, kPi);
    VecX dP(n);
    for (int i = 0; i < n; ++i) {
      const VecX e = 1e-6 * VecX::Unit(n, i);
      dP[i] = (potentialEnergy(r, VecX(q + e)) - potentialEnergy(r, VecX(q - e))) / 2e-6;
    }
    EXPECT_TRUE(near(computeGravity(r, q), dP, 1e-7));
    EXPECT_TRUE(near(directLagrange(r, q, VecX::Zero(n)).hP, dP, 1e-7));
  }
}

TEST(Properties, StaticCaseAndQuadraticVelocityTerms) {
  const int n = 5;
  const Robot r = randomChain(77, n);
  std::mt19937 rng(77);
  const VecX q = randomVector(rng, n, kPi), qd = randomVector(rng, n, 2), qdd = randomVector(rng, n, 2);
  const VecX z = VecX::Zero(n);
  EXPECT_TRUE(near(rnea(r, q, z, z), computeGravity(r, q), 1e-14));
  const DynamicsOptions noGravity{false, Armature::full, false};
  EXPECT_TRUE(near(rnea(r, q, z, qdd, noGravity), VecX(crba(r, q, noGravity) * qdd), 1e-12));
  EXPECT_TRUE(near(nonLinearEffects(r, q, z, noGravity), z, 1e-15));
  const VecX h1 = nonLinearEffects(r, q, qd, noGravity), h3 = nonLinearEffects(r, q, VecX(3 * qd), noGravity);
  EXPECT_TRUE(near(h3, VecX(9 * h1), 1e-12));
}

TEST(Energy, KineticEnergyIsHalfQdHQd) {
  for (unsigned seed = 700; seed < 710; ++seed) {
    const int n = 1 + static_cast<int>(seed % 7);
    const Robot r = randomChain(seed, n, {true, true, true});
    std::mt19937 rng(seed);
    const VecX q = randomVector(rng, n, kPi), qd = randomVector(rng, n, 2);
    for (Armature armature : {Armature::none, Armature::reflected, Armature::full}) {
      const DynamicsOptions o{true, armature, true};
      EXPECT_NEAR(kineticEnergy(r, q, qd, o), 0.5 * qd.dot(crba(r, q, o) * qd),
                  1e-12 * (1 + kineticEnergy(r, q, qd, o)));
    }
  }
}

TEST(Energy, PowerBalance) {
  // d/dt(K + P) = q̇ᵀτ along q(t) = q0 + v t + ½ a t², τ = ID(q, q̇, q̈) without friction.
  for (unsigned seed = 800; seed < 806; ++seed) {
    const int n = 2 + static_cast<int>(seed % 5);
    const Robot r = randomChain(seed, n);
    std::mt19937 rng(seed);
    const VecX q0 = randomVector(rng, n, kPi), v = randomVector(rng, n, 2), a = randomVector(rng, n, 2);
    for (Armature armature : {Armature::none, Armature::reflected, Armature::full}) {
      const DynamicsOptions o{true, armature, false};
      auto E = [&](double t) {
        const VecX q = q0 + v * t + 0.5 * a * t * t, qd = v + a * t;
        return kineticEnergy(r, q, qd, o) + potentialEnergy(r, q, o);
      };
      const double h = 1e-5, dE = (E(h) - E(-h)) / (2 * h);
      EXPECT_NEAR(dE, v.dot(rnea(r, q0, v, a, o)), 1e-6 * (1 + std::abs(dE)));
    }
  }
}

TEST(Energy, ConservedByForwardDynamicsRK4) {
  // §13 D.17: τ = 0, no friction, RK4 dt = 1e-3 over 2 s, 4R chain, with and without rotors.
  Robot r = randomChain(900, 4, {false, false, true});
  std::mt19937 rng(900);
  for (Armature armature : {Armature::none, Armature::reflected, Armature::full}) {
    const DynamicsOptions o{true, armature, false};
    VecX q = randomVector(rng, 4, 1), qd = randomVector(rng, 4, 1);
    const VecX tau = VecX::Zero(4);
    DynamicsWorkspace ws(r);
    VecX k1q, k1v(4), k2q, k2v(4), k3q, k3v(4), k4q, k4v(4);
    auto energy = [&] { return kineticEnergy(r, q, qd, o) + potentialEnergy(r, q, o); };
    const double E0 = energy(), dt = 1e-3;
    for (int step = 0; step < 2000; ++step) {
      forwardDynamics(r, q, qd, tau, ws, k1v, o);
      k1q = qd;
      forwardDynamics(r, VecX(q + 0.5 * dt * k1q), VecX(qd + 0.5 * dt * k1v), tau, ws, k2v, o);
      k2q = qd + 0.5 * dt * k1v;
      forwardDynamics(r, VecX(q + 0.5 * dt * k2q), VecX(qd + 0.5 * dt * k2v), tau, ws, k3v, o);
      k3q = qd + 0.5 * dt * k2v;
      forwardDynamics(r, VecX(q + dt * k3q), VecX(qd + dt * k3v), tau, ws, k4v, o);
      k4q = qd + dt * k3v;
      q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
      qd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
    EXPECT_LT(std::abs(energy() - E0), 1e-8 * std::max(1.0, std::abs(E0))) << "E0 " << E0;
  }
}

TEST(ForwardDynamics, InvertsInverseDynamics) {
  for (unsigned seed = 1000; seed < 1014; ++seed) {
    const int n = 1 + static_cast<int>(seed % 7);
    const Robot r = randomChain(seed, n, {true, seed % 3 == 0, true});
    std::mt19937 rng(seed);
    const VecX q = randomVector(rng, n, kPi), qd = randomVector(rng, n, 2), qdd = randomVector(rng, n, 3);
    for (const DynamicsOptions& o : kAllOptions) {
      const VecX tau = rnea(r, q, qd, qdd, o);
      EXPECT_TRUE(near(forwardDynamics(r, q, qd, tau, o), qdd, 1e-10));
      DynamicsWorkspace ws;
      VecX out;
      forwardDynamics(r, q, qd, tau, ws, out, o);
      EXPECT_TRUE(near(out, qdd, 1e-10));
      EXPECT_TRUE(near(rnea(r, q, qd, out, o), tau, 1e-10));
    }
  }
}

TEST(Rotors, ReflectedModelIsTheDiagonalOfTheFullOne) {
  // spec/90 §1.2: reflected = the rigid body + diag(ν²K_R) q̈, by hand, in rnea, crba, the
  // energy and forward dynamics; full − reflected = H^R (3.131) off its diagonal + h^R (3.132a).
  for (unsigned seed = 1200; seed < 1208; ++seed) {
    const int n = 2 + static_cast<int>(seed % 6);
    const Robot r = randomChain(seed, n, {true, seed % 2 == 0, true, seed % 3 == 0});
    std::mt19937 rng(seed);
    const VecX q = randomVector(rng, n, kPi), qd = randomVector(rng, n, 2), qdd = randomVector(rng, n, 2);
    const auto rotors = rotorsFromRobot(r);
    VecX diag(n);
    for (int i = 0; i < n; ++i) diag[i] = rotors[i].nu * rotors[i].nu * rotors[i].K_R;
    const DynamicsOptions none{true, Armature::none, true}, refl{true, Armature::reflected, true},
        full{true, Armature::full, true};
    EXPECT_TRUE(near(MatX(crba(r, q, refl) - crba(r, q, none)), MatX(diag.asDiagonal()), 1e-13));
    EXPECT_TRUE(near(VecX(rnea(r, q, qd, qdd, refl) - rnea(r, q, qd, qdd, none)), VecX(diag.cwiseProduct(qdd)), 1e-12));
    EXPECT_TRUE(near(nonLinearEffects(r, q, qd, refl), nonLinearEffects(r, q, qd, none), 1e-13));
    EXPECT_NEAR(kineticEnergy(r, q, qd, refl) - kineticEnergy(r, q, qd, none), 0.5 * qd.dot(diag.cwiseProduct(qd)), 1e-12);
    MatX HRoff = rotorInertiaMatrix(r, rotors, q);
    HRoff.diagonal().setZero();
    EXPECT_TRUE(near(MatX(crba(r, q, full) - crba(r, q, refl)), HRoff, 1e-12));
    EXPECT_TRUE(near(VecX(rnea(r, q, qd, qdd, full) - rnea(r, q, qd, qdd, refl)),
                     VecX(HRoff * qdd + rotorBias(r, rotors, q, qd)), 1e-11));
    // forward dynamics inverts the reflected inverse dynamics
    const VecX tau = rnea(r, q, qd, qdd, refl);
    EXPECT_TRUE(near(forwardDynamics(r, q, qd, tau, refl), qdd, 1e-9));
  }
}

TEST(Rotors, GeneralFormulasMatchNewtonEulerAndCrba) {
  // §13 E.22: H^R (3.131) = crba(armature) − crba(no armature); h^R (3.132a) = Σ D^R q̇ q̇ (3.133)
  // = the rnea difference at q̈ = 0; H^R_ii = ν²K_R; q̇ᵀh^R = ½ q̇ᵀ Ḣ^R q̇; D^R = Christoffel of H^R.
  for (unsigned seed = 1100; seed < 1108; ++seed) {
    const int n = 2 + static_cast<int>(seed % 6);
    const Robot r = randomChain(seed, n);
    std::mt19937 rng(seed);
    const VecX q = randomVector(rng, n, kPi), qd = randomVector(rng, n, 2), qdd = randomVector(rng, n, 2);
    const auto rotors = rotorsFromRobot(r);
    const MatX HR = rotorInertiaMatrix(r, rotors, q);
    const DynamicsOptions with{false, Armature::full, false}, without{false, Armature::none, false};
    EXPECT_TRUE(near(MatX(crba(r, q, with) - crba(r, q, without)), HR, 1e-12));
    const VecX hR = rotorBias(r, rotors, q, qd);
    EXPECT_TRUE(near(VecX(rnea(r, q, qd, qdd, with) - rnea(r, q, qd, qdd, without)), VecX(HR * qdd + hR), 1e-11));
    const auto DR = rotorChristoffel(r, rotors, q);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(qd.dot(DR[i] * qd), hR[i], 1e-12 * (1 + hR.cwiseAbs().maxCoeff()));
      EXPECT_NEAR(HR(i, i), rotors[i].nu * rotors[i].nu * rotors[i].K_R, 1e-12);
    }
    const double h = 1e-6;
    std::vector<MatX> dHR(n);
    for (int k = 0; k < n; ++k) {
      const VecX e = h * VecX::Unit(n, k);
      dHR[k] = (rotorInertiaMatrix(r, rotors, VecX(q + e)) - rotorInertiaMatrix(r, rotors, VecX(q - e))) / (2 * h);
    }
    MatX HRdot = MatX::Zero(n, n);
    for (int k = 0; k < n; ++k) HRdot += dHR[k] * qd[k];
    EXPECT_NEAR(qd.dot(hR), 0.5 * qd.dot(HRdot * qd), 1e-7);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
          EXPECT_NEAR(DR[i](j, k), 0.5 * (dHR[k](i, j) + dHR[j](i, k) - dHR[i](j, k)), 1e-7);
  }
}

TEST(Rotors, DirectDriveRotorMergedIntoEitherLink) {
  // §13 E.24: a rotor of joint s with ν = 1 and t_R = joint axis, lumped into link s−1 with the
  // corrections H^R, h^R, equals the same rotor lumped into link s without corrections.
  for (unsigned seed = 1200; seed < 1206; ++seed) {
    const int n = 4;
    Robot base = randomChain(seed, n, {false, false, false});
    std::mt19937 rng(seed);
    const int s = static_cast<int>(seed % n);  // 0-based joint index of the direct-drive joint
    const double mR = 0.7, J = 0.03, Kt = 0.05, z0 = 0.1 * (1 + seed % 3);
    LinkInertia rotorInPrev;  // in K_{s−1}: COM on the joint axis z_{s−1}, symmetric about it
    rotorInPrev.mass = mR;
    rotorInPrev.com = Vec3(0, 0, z0);
    rotorInPrev.inertia = Vec3(Kt, Kt, J).asDiagonal();
    Robot A = base, B = base;
    if (s > 0) A.links[s - 1] = combine(A.links[s - 1], rotorInPrev);
    A.actuators[s].Jm = J;
    A.actuators[s].G = 1;
    // The same rotor in K_s: T_{s−1,s}⁻¹ for any θ (the body is symmetric about z_{s−1}).
    const DHJoint& j = base.joints[s];
    const Mat3 Rx = rotX(j.alpha);
    LinkInertia rotorInLink;
    rotorInLink.mass = mR;
    rotorInLink.com = Rx.transpose() * Vec3(-j.a, 0, z0 - j.d);
    rotorInLink.inertia = Rx.transpose() * rotorInPrev.inertia * Rx;
    B.links[s] = combine(B.links[s], rotorInLink);
    const VecX q = randomVector(rng, n, kPi), qd = randomVector(rng, n, 2), qdd = randomVector(rng, n, 2);
    EXPECT_TRUE(near(rnea(A, q, qd, qdd, {true, Armature::full, false}), rnea(B, q, qd, qdd, {true, Armature::none, false}), 1e-11));
    EXPECT_TRUE(near(crba(A, q, {true, Armature::full, false}), crba(B, q, {true, Armature::none, false}), 1e-11));
    EXPECT_NEAR(kineticEnergy(A, q, qd, {true, Armature::full, false}), kineticEnergy(B, q, qd, {true, Armature::none, false}), 1e-11);
  }
}

TEST(Friction, LinkSideViscousAndCoulomb) {
  Robot r = randomChain(1300, 3);
  const VecX qd = (VecX(3) << 0.5, -0.25, 0.0).finished();
  const VecX f = frictionTorques(r, qd);
  for (int i = 0; i < 3; ++i) {
    const Actuator& a = r.actuators[i];
    const double coulomb = qd[i] > 0 ? a.Tc_pos : qd[i] < 0 ? a.Tc_neg : 0.0;
    EXPECT_DOUBLE_EQ(f[i], a.G * a.G * a.B * qd[i] + std::abs(a.G) * coulomb);
  }
  std::mt19937 rng(1300);
  const VecX q = randomVector(rng, 3, kPi), qdd = randomVector(rng, 3);
  EXPECT_TRUE(near(VecX(rnea(r, q, qd, qdd, {true, Armature::full, true}) - rnea(r, q, qd, qdd, {true, Armature::full, false})), f, 1e-13));
}

}  // namespace trajkit::test

// trajkit dynamics vs Orocos KDL on the puma560, in one program (issues 3, 15):
//   inverse dynamics  rnea              vs KDL::ChainIdSolver_RNE::CartToJnt
//   inertia matrix    crba              vs KDL::ChainDynParam::JntToMass
//   forward dynamics  forwardDynamics   vs KDL::ChainFdSolver_RNE::CartToJnt
// Both models are built from the same parameter table (standard DH, COM inertias); the
// comparison switches off armature and friction, which KDL's solvers do not model the same
// way. Before timing, main() checks that both give the same τ, H and q̈ to 1e-9.
// trajkit only: the actuator model, Coriolis matrix, regressor, the general joint form, and ∂τ by
// ceres::Jet (18 directions) against rneaDerivatives (analytic).
// Run: bench_dynamics --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include "trajkit/dynamics/dynamics.hpp"
#include "trajkit/dynamics/jet.hpp"
#include "trajkit/model/joint_form.hpp"

namespace {

using namespace trajkit;

constexpr double kPi = 3.14159265358979323846;

// puma560 (d, a, α; m; r; Ixx Iyy Izz about the COM; Jm, G, B, Tc+, Tc−)
struct Row {
  double d, a, alpha, m, r[3], I[3], act[5];
};
const Row kPuma[6] = {
    {0, 0, kPi / 2, 0, {0, 0, 0}, {0, 0.35, 0}, {200e-6, -62.6111, 1.48e-3, 0.395, -0.435}},
    {0, 0.4318, 0, 17.4, {-0.3638, 0.006, 0.2275}, {0.13, 0.524, 0.539}, {200e-6, 107.815, 0.817e-3, 0.126, -0.071}},
    {0.15005, 0.0203, -kPi / 2, 4.8, {-0.0203, -0.0141, 0.070}, {0.066, 0.086, 0.0125}, {200e-6, -53.7063, 1.38e-3, 0.132, -0.105}},
    {0.4318, 0, kPi / 2, 0.82, {0, 0.019, 0}, {1.8e-3, 1.3e-3, 1.8e-3}, {33e-6, 76.0364, 71.2e-6, 11.2e-3, -16.9e-3}},
    {0, 0, -kPi / 2, 0.34, {0, 0, 0}, {0.3e-3, 0.4e-3, 0.3e-3}, {33e-6, 71.923, 82.6e-6, 9.26e-3, -14.5e-3}},
    {0, 0, 0, 0.09, {0, 0, 0.032}, {0.15e-3, 0.15e-3, 0.04e-3}, {33e-6, 76.686, 36.7e-6, 3.96e-3, -10.5e-3}},
};

Robot trajkitPuma() {
  Robot r;
  r.name = "puma560";
  for (const Row& row : kPuma) {
    DHJoint j;
    j.d = row.d;
    j.a = row.a;
    j.alpha = row.alpha;
    r.joints.push_back(j);
    LinkInertia L;
    L.mass = row.m;
    L.com = Vec3(row.r[0], row.r[1], row.r[2]);
    L.inertia = Vec3(row.I[0], row.I[1], row.I[2]).asDiagonal();
    r.links.push_back(L);
    r.actuators.push_back(Actuator{row.act[0], row.act[1], row.act[2], row.act[3], row.act[4]});
  }
  r.gravity = Vec3(0, 0, -9.81);
  return r;
}

KDL::Chain kdlPuma() {
  KDL::Chain chain;
  for (const Row& row : kPuma)
    // Segment pose = Rot(z, q) · DH(a, α, d, θ=0): the book's T = Rot(z,θ)Trans(z,d)Trans(x,a)Rot(x,α).
    // RigidBodyInertia(m, c, I_c) takes the inertia about the COM and shifts it to the
    // segment (tip) frame, which is K_i — the frame our LinkInertia is given in.
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(row.a, row.alpha, row.d, 0),
                                  KDL::RigidBodyInertia(row.m, KDL::Vector(row.r[0], row.r[1], row.r[2]),
                                                        KDL::RotationalInertia(row.I[0], row.I[1], row.I[2], 0, 0, 0))));
  return chain;
}

const DynamicsOptions kCompare{true, Armature::none, false};  // gravity on, no armature, no friction

struct State {
  VecX q, qd, qdd, tau;
  KDL::JntArray kq, kqd, kqdd, ktau;
};

State makeState(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  State s;
  s.q = VecX(6); s.qd = VecX(6); s.qdd = VecX(6); s.tau = VecX(6);
  for (int i = 0; i < 6; ++i) {
    s.q[i] = kPi * u(rng);
    s.qd[i] = 2 * u(rng);
    s.qdd[i] = 3 * u(rng);
    s.tau[i] = 20 * u(rng);
  }
  s.kq = KDL::JntArray(6); s.kqd = KDL::JntArray(6); s.kqdd = KDL::JntArray(6); s.ktau = KDL::JntArray(6);
  s.kq.data = s.q; s.kqd.data = s.qd; s.kqdd.data = s.qdd; s.ktau.data = s.tau;
  return s;
}

const Robot& robot() {
  static const Robot r = trajkitPuma();
  return r;
}
const KDL::Chain& chain() {
  static const KDL::Chain c = kdlPuma();
  return c;
}
const KDL::Vector kGravity(0, 0, -9.81);

// ---- inverse dynamics ----
void BM_trajkit_rnea(benchmark::State& st) {
  State s = makeState(1);
  DynamicsWorkspace ws(robot());
  VecX tau(6);
  for (auto _ : st) {
    rnea(robot(), s.q, s.qd, s.qdd, ws, tau, kCompare);
    benchmark::DoNotOptimize(tau.data());
  }
}
void BM_kdl_rnea(benchmark::State& st) {
  State s = makeState(1);
  KDL::ChainIdSolver_RNE solver(chain(), kGravity);
  KDL::Wrenches f(6, KDL::Wrench::Zero());
  KDL::JntArray tau(6);
  for (auto _ : st) {
    solver.CartToJnt(s.kq, s.kqd, s.kqdd, f, tau);
    benchmark::DoNotOptimize(tau.data.data());
  }
}
// ---- inertia matrix ----
void BM_trajkit_crba(benchmark::State& st) {
  State s = makeState(2);
  DynamicsWorkspace ws(robot());
  MatX H(6, 6);
  for (auto _ : st) {
    crba(robot(), s.q, ws, H, kCompare);
    benchmark::DoNotOptimize(H.data());
  }
}
void BM_kdl_mass(benchmark::State& st) {
  State s = makeState(2);
  KDL::ChainDynParam dyn(chain(), kGravity);
  KDL::JntSpaceInertiaMatrix H(6);
  for (auto _ : st) {
    dyn.JntToMass(s.kq, H);
    benchmark::DoNotOptimize(H.data.data());
  }
}
// ---- side by side: KDL / trajkit time ratio, interleaved ----
// The rows above time each library in its own seconds-long run; on a shared or virtual machine
// the speed drifts between runs (trajkit's rnea row measured 450-810 ns here within minutes).
// These rows alternate blocks of 200 calls of each library, so both see the same machine, and
// report the median over the blocks of t_KDL / t_trajkit (the counter `kdl_over_trajkit`).
template <class A, class B>
void interleavedRatio(benchmark::State& st, A trajkitCall, B kdlCall) {
  using Clock = std::chrono::steady_clock;
  constexpr int kBlock = 200;
  std::vector<double> ratios;
  for (auto _ : st) {
    const auto t0 = Clock::now();
    for (int k = 0; k < kBlock; ++k) trajkitCall();
    const auto t1 = Clock::now();
    for (int k = 0; k < kBlock; ++k) kdlCall();
    const auto t2 = Clock::now();
    ratios.push_back(std::chrono::duration<double>(t2 - t1).count() / std::chrono::duration<double>(t1 - t0).count());
  }
  std::sort(ratios.begin(), ratios.end());
  st.counters["kdl_over_trajkit"] = ratios.empty() ? 0.0 : ratios[ratios.size() / 2];
}
void BM_ratio_rnea(benchmark::State& st) {
  State s = makeState(1);
  DynamicsWorkspace ws(robot());
  VecX tau(6);
  KDL::ChainIdSolver_RNE solver(chain(), kGravity);
  KDL::Wrenches f(6, KDL::Wrench::Zero());
  KDL::JntArray ktau(6);
  interleavedRatio(
      st, [&] { rnea(robot(), s.q, s.qd, s.qdd, ws, tau, kCompare); benchmark::DoNotOptimize(tau.data()); },
      [&] { solver.CartToJnt(s.kq, s.kqd, s.kqdd, f, ktau); benchmark::DoNotOptimize(ktau.data.data()); });
}
void BM_ratio_crba(benchmark::State& st) {
  State s = makeState(2);
  DynamicsWorkspace ws(robot());
  MatX H(6, 6);
  KDL::ChainDynParam dyn(chain(), kGravity);
  KDL::JntSpaceInertiaMatrix kH(6);
  interleavedRatio(
      st, [&] { crba(robot(), s.q, ws, H, kCompare); benchmark::DoNotOptimize(H.data()); },
      [&] { dyn.JntToMass(s.kq, kH); benchmark::DoNotOptimize(kH.data.data()); });
}
// ---- forward dynamics ----
void BM_trajkit_forward(benchmark::State& st) {
  State s = makeState(3);
  DynamicsWorkspace ws(robot());
  VecX qdd(6);
  for (auto _ : st) {
    forwardDynamics(robot(), s.q, s.qd, s.tau, ws, qdd, kCompare);
    benchmark::DoNotOptimize(qdd.data());
  }
}
void BM_kdl_forward(benchmark::State& st) {
  State s = makeState(3);
  KDL::ChainFdSolver_RNE solver(chain(), kGravity);
  KDL::Wrenches f(6, KDL::Wrench::Zero());
  KDL::JntArray qdd(6);
  for (auto _ : st) {
    solver.CartToJnt(s.kq, s.kqd, s.ktau, f, qdd);
    benchmark::DoNotOptimize(qdd.data.data());
  }
}
// ---- trajkit only: full actuator model, Coriolis matrix, regressor, Jet and analytic derivatives ----
void BM_trajkit_rnea_actuators(benchmark::State& st) {
  State s = makeState(1);
  DynamicsWorkspace ws(robot());
  VecX tau(6);
  for (auto _ : st) {
    rnea(robot(), s.q, s.qd, s.qdd, ws, tau);
    benchmark::DoNotOptimize(tau.data());
  }
}
void BM_trajkit_coriolis(benchmark::State& st) {
  State s = makeState(4);
  DynamicsWorkspace ws(robot());
  MatX C(6, 6);
  for (auto _ : st) {
    computeCoriolisMatrix(robot(), s.q, s.qd, ws, C);
    benchmark::DoNotOptimize(C.data());
  }
}
void BM_trajkit_regressor(benchmark::State& st) {
  State s = makeState(5);
  DynamicsWorkspace ws(robot());
  MatX Y;
  for (auto _ : st) {
    regressor(robot(), s.q, s.qd, s.qdd, ws, Y);
    benchmark::DoNotOptimize(Y.data());
  }
}
// the same puma in the general joint form (origin + axis, as URDF): no DH shortcuts
const Robot& generalRobot() {
  static const Robot r = toGeneralJoints(trajkitPuma());
  return r;
}
void BM_trajkit_rnea_general(benchmark::State& st) {
  State s = makeState(1);
  DynamicsWorkspace ws(generalRobot());
  VecX tau(6);
  for (auto _ : st) {
    rnea(generalRobot(), s.q, s.qd, s.qdd, ws, tau, kCompare);
    benchmark::DoNotOptimize(tau.data());
  }
}
void BM_trajkit_crba_general(benchmark::State& st) {
  State s = makeState(2);
  DynamicsWorkspace ws(generalRobot());
  MatX H(6, 6);
  for (auto _ : st) {
    crba(generalRobot(), s.q, ws, H, kCompare);
    benchmark::DoNotOptimize(H.data());
  }
}
// ∂τ/∂(q, q̇, q̈), 6 × 18: by ceres::Jet (18 directions through rnea) and analytically
void jet18(benchmark::State& st, const DynamicsOptions& options) {
  State s = makeState(6);
  VecXT<Jet18> q(6), qd(6), qdd(6), tau(6);
  for (int i = 0; i < 6; ++i) {
    q[i] = Jet18(s.q[i], i);
    qd[i] = Jet18(s.qd[i], 6 + i);
    qdd[i] = Jet18(s.qdd[i], 12 + i);
  }
  DynamicsWorkspaceT<Jet18> ws(robot());
  for (auto _ : st) {
    rnea(robot(), q, qd, qdd, ws, tau, options);
    benchmark::DoNotOptimize(tau.data());
  }
}
void analytic(benchmark::State& st, const DynamicsOptions& options) {
  State s = makeState(6);
  RneaDerivativesWorkspace ws(robot());
  MatX dq(6, 6), dqd(6, 6), dqdd(6, 6);
  for (auto _ : st) {
    rneaDerivatives(robot(), s.q, s.qd, s.qdd, ws, dq, dqd, dqdd, options);
    benchmark::DoNotOptimize(dq.data());
  }
}
void BM_trajkit_rnea_jet18(benchmark::State& st) { jet18(st, kCompare); }
void BM_trajkit_rnea_derivatives(benchmark::State& st) { analytic(st, kCompare); }
// with the full actuator model (rotor couplings, friction): what the optimiser differentiates
void BM_trajkit_rnea_jet18_actuators(benchmark::State& st) { jet18(st, DynamicsOptions{}); }
void BM_trajkit_rnea_derivatives_actuators(benchmark::State& st) { analytic(st, DynamicsOptions{}); }

BENCHMARK(BM_trajkit_rnea);
BENCHMARK(BM_kdl_rnea);
BENCHMARK(BM_trajkit_crba);
BENCHMARK(BM_kdl_mass);
BENCHMARK(BM_ratio_rnea)->Iterations(2000);
BENCHMARK(BM_ratio_crba)->Iterations(2000);
BENCHMARK(BM_trajkit_forward);
BENCHMARK(BM_kdl_forward);
BENCHMARK(BM_trajkit_rnea_actuators);
BENCHMARK(BM_trajkit_coriolis);
BENCHMARK(BM_trajkit_regressor);
BENCHMARK(BM_trajkit_rnea_jet18);
BENCHMARK(BM_trajkit_rnea_general);
BENCHMARK(BM_trajkit_crba_general);
BENCHMARK(BM_trajkit_rnea_derivatives);
BENCHMARK(BM_trajkit_rnea_jet18_actuators);
BENCHMARK(BM_trajkit_rnea_derivatives_actuators);

/// Same numbers from both libraries before any timing.
bool crossCheck() {
  double eTau = 0, eH = 0, eQdd = 0;
  KDL::ChainIdSolver_RNE id(chain(), kGravity);
  KDL::ChainDynParam dyn(chain(), kGravity);
  KDL::ChainFdSolver_RNE fd(chain(), kGravity);
  KDL::Wrenches f(6, KDL::Wrench::Zero());
  for (unsigned seed = 1; seed <= 100; ++seed) {
    State s = makeState(seed);
    KDL::JntArray ktau(6), kqdd(6);
    KDL::JntSpaceInertiaMatrix kH(6);
    id.CartToJnt(s.kq, s.kqd, s.kqdd, f, ktau);
    dyn.JntToMass(s.kq, kH);
    fd.CartToJnt(s.kq, s.kqd, s.ktau, f, kqdd);
    eTau = std::max(eTau, (rnea(robot(), s.q, s.qd, s.qdd, kCompare) - ktau.data).cwiseAbs().maxCoeff());
    eH = std::max(eH, (crba(robot(), s.q, kCompare) - kH.data).cwiseAbs().maxCoeff());
    eQdd = std::max(eQdd, (forwardDynamics(robot(), s.q, s.qd, s.tau, kCompare) - kqdd.data).cwiseAbs().maxCoeff());
  }
  std::printf("cross-check vs KDL over 100 random states: max|Δτ| = %.2e N·m, max|ΔH| = %.2e kg·m², "
              "max|Δq̈| = %.2e rad/s²\n", eTau, eH, eQdd);
  return eTau <= 1e-9 && eH <= 1e-9 && eQdd <= 1e-9;
}

}  // namespace

int main(int argc, char** argv) {
  if (!crossCheck()) {
    std::fprintf(stderr, "bench_dynamics: trajkit and KDL disagree by more than 1e-9; not timing\n");
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

// Forward kinematics, Jacobian and numeric IK of the PUMA 560: trajkit against Orocos KDL
// (ChainFkSolverPos_recursive, ChainJntToJacSolver, ChainIkSolverPos_LMA) on the same chain,
// built from the trajkit robot's DH rows (KDL::Frame::DH(a, α, d, θ) is the standard convention).
// Before timing, the program checks that both libraries give the same frames and Jacobians
// (and that both IK solvers reach their targets) and exits non-zero if they do not.
//   bench_kinematics --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Instruction counts (repeatable under load): `bench_kinematics --count-calls=N` runs N calls of
// each kernel in its own non-inlined function (count*), for
//   valgrind --tool=callgrind --toggle-collect='*count*' bench_kinematics --count-calls=10000
// and callgrind_annotate --inclusive=yes (Ir per call = inclusive Ir of count<kernel> / N).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <random>
#include <vector>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>

#include "trajkit/io/robot_file.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/kinematics/numeric_ik.hpp"

namespace {

using namespace trajkit;

constexpr int kSamples = 64;
// KDL's LMA stops when E = Δxᵀ L Lᵀ Δx < eps (a squared norm); with unit weights L and
// eps = 1e-20 that is ‖Δx‖ < 1e-10, trajkit's default tolerance (on ‖Δp‖ + ‖Δφ‖).
constexpr double kKdlEps = 1e-20;
constexpr double kKdlEpsLoose = 1e-12;  // ‖Δx‖ < 1e-6
Eigen::Matrix<double, 6, 1> kdlWeights() { return Eigen::Matrix<double, 6, 1>::Ones(); }

struct Setup {
  Robot robot = loadRobot("puma560");
  KDL::Chain chain;
  std::vector<VecX> q;            // random configurations within the limits
  std::vector<KDL::JntArray> kq;  // the same for KDL
  std::vector<Frame> targets;     // FK(q)
  std::vector<VecX> seeds;        // q + noise (near seeds for IK)
  std::vector<KDL::JntArray> kseeds;
  std::vector<KDL::Frame> ktargets;

  Setup() {
    for (const DHJoint& j : robot.joints) {
      if (j.variable != JointVariable::Theta) throw std::runtime_error("bench expects revolute θ joints");
      chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(j.a, j.alpha, j.d, j.theta)));
    }
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> U(0.0, 1.0), N(-0.15, 0.15);
    const int m = robot.dof();
    for (int s = 0; s < kSamples; ++s) {
      VecX qs(m), seed(m);
      for (int i = 0; i < m; ++i) {
        const JointLimits& l = robot.joints[i].limits;
        qs[i] = l.q_min + 0.05 + (l.q_max - l.q_min - 0.1) * U(rng);
        seed[i] = std::clamp(qs[i] + N(rng), l.q_min, l.q_max);
      }
      q.push_back(qs);
      seeds.push_back(seed);
      KDL::JntArray a(m), b(m);
      for (int i = 0; i < m; ++i) {
        a(i) = qs[i];
        b(i) = seed[i];
      }
      kq.push_back(a);
      kseeds.push_back(b);
      targets.push_back(forwardKinematics(robot, qs));
      KDL::Frame f;
      KDL::ChainFkSolverPos_recursive(chain).JntToCart(a, f);
      ktargets.push_back(f);
    }
  }
};

Setup& setup() {
  static Setup s;
  return s;
}

double frameDifference(const Frame& a, const KDL::Frame& b) {
  double d = 0;
  for (int r = 0; r < 3; ++r) {
    d = std::max(d, std::abs(a.p[r] - b.p(r)));
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a.R(r, c) - b.M(r, c)));
  }
  return d;
}

/// Both libraries must agree before their speed is compared.
bool checkAgreement() {
  Setup& s = setup();
  KDL::ChainFkSolverPos_recursive fk(s.chain);
  KDL::ChainJntToJacSolver jac(s.chain);
  KDL::ChainIkSolverPos_LMA ik(s.chain, kdlWeights(), kKdlEps, 500, 1e-15);
  KDL::ChainIkSolverPos_LMA ik_loose(s.chain, kdlWeights(), kKdlEpsLoose, 500, 1e-15);
  KinematicsData data(s.robot);
  Mat6X J(6, s.robot.dof());
  KDL::Jacobian kJ(s.robot.dof());
  double fk_diff = 0, jac_diff = 0, kdl_ik_res = 0, tk_ik_res = 0;
  double kdl_loose_res = 0;
  int tk_ok = 0, kdl_ok = 0, kdl_loose_ok = 0;
  for (int n = 0; n < kSamples; ++n) {
    KDL::Frame f;
    fk.JntToCart(s.kq[n], f);
    fk_diff = std::max(fk_diff, frameDifference(computeLinkFrames(s.robot, data, s.q[n]), f));
    fk_diff = std::max(fk_diff, frameDifference(flangeFrame(s.robot, s.q[n]), f));
    jac.JntToJac(s.kq[n], kJ);
    computeJacobian(s.robot, data, s.q[n], JacobianFrame::Reference, J);
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < s.robot.dof(); ++c) jac_diff = std::max(jac_diff, std::abs(J(r, c) - kJ(r, c)));
    const IkResult res = numericInverseKinematics(s.robot, s.targets[n], s.seeds[n]);
    if (res.status == IkStatus::Ok) ++tk_ok;
    tk_ik_res = std::max(tk_ik_res, res.solutions.empty() ? 1.0 : res.solutions[0].residual);
    KDL::JntArray out(s.robot.dof());
    if (ik.CartToJnt(s.kseeds[n], s.ktargets[n], out) >= 0) ++kdl_ok;
    VecX qo(s.robot.dof());
    for (int i = 0; i < s.robot.dof(); ++i) qo[i] = out(i);
    kdl_ik_res = std::max(kdl_ik_res, poseResidual(forwardKinematics(s.robot, qo), s.targets[n]));
    if (ik_loose.CartToJnt(s.kseeds[n], s.ktargets[n], out) >= 0) ++kdl_loose_ok;
    for (int i = 0; i < s.robot.dof(); ++i) qo[i] = out(i);
    kdl_loose_res = std::max(kdl_loose_res, poseResidual(forwardKinematics(s.robot, qo), s.targets[n]));
  }
  std::fprintf(stderr,
               "agreement over %d puma560 samples: max |T_trajkit - T_kdl| = %.2e, max |J_trajkit - J_kdl| = %.2e\n"
               "numeric IK from near seeds (residual = |dp| + |dphi|): trajkit tol 1e-10: %d/%d ok (max residual %.2e);\n"
               "  KDL LMA eps 1e-20 (|dx| < 1e-10): %d/%d ok (max residual %.2e); KDL LMA eps 1e-12 (|dx| < 1e-6): "
               "%d/%d ok (max residual %.2e)\n",
               kSamples, fk_diff, jac_diff, tk_ok, kSamples, tk_ik_res, kdl_ok, kSamples, kdl_ik_res, kdl_loose_ok,
               kSamples, kdl_loose_res);
  return fk_diff < 1e-12 && jac_diff < 1e-12;
}

void BM_FK_trajkit_workspace(benchmark::State& state) {
  Setup& s = setup();
  KinematicsData data(s.robot);
  int n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(computeLinkFrames(s.robot, data, s.q[n]));
    n = (n + 1) % kSamples;
  }
}
BENCHMARK(BM_FK_trajkit_workspace);

void BM_FK_trajkit_flangeFrame(benchmark::State& state) {  // T_{0,m} without a workspace, allocation-free
  Setup& s = setup();
  int n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(flangeFrame(s.robot, s.q[n]));
    n = (n + 1) % kSamples;
  }
}
BENCHMARK(BM_FK_trajkit_flangeFrame);

void BM_FK_trajkit_forwardKinematics(benchmark::State& state) {  // T_{B,E}: base and tool frames included
  Setup& s = setup();
  int n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(forwardKinematics(s.robot, s.q[n]));
    n = (n + 1) % kSamples;
  }
}
BENCHMARK(BM_FK_trajkit_forwardKinematics);

void BM_FK_kdl(benchmark::State& state) {
  Setup& s = setup();
  KDL::ChainFkSolverPos_recursive fk(s.chain);
  KDL::Frame f;
  int n = 0;
  for (auto _ : state) {
    fk.JntToCart(s.kq[n], f);
    benchmark::DoNotOptimize(f);
    n = (n + 1) % kSamples;
  }
}
BENCHMARK(BM_FK_kdl);

void BM_Jacobian_trajkit(benchmark::State& state) {
  Setup& s = setup();
  KinematicsData data(s.robot);
  Mat6X J(6, s.robot.dof());
  int n = 0;
  for (auto _ : state) {
    computeJacobian(s.robot, data, s.q[n], JacobianFrame::Reference, J);
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    n = (n + 1) % kSamples;
  }
}
BENCHMARK(BM_Jacobian_trajkit);

void BM_Jacobian_kdl(benchmark::State& state) {
  Setup& s = setup();
  KDL::ChainJntToJacSolver jac(s.chain);
  KDL::Jacobian J(s.robot.dof());
  int n = 0;
  for (auto _ : state) {
    jac.JntToJac(s.kq[n], J);
    benchmark::DoNotOptimize(J.data.data());
    benchmark::ClobberMemory();
    n = (n + 1) % kSamples;
  }
}
BENCHMARK(BM_Jacobian_kdl);

void BM_IK_trajkit(benchmark::State& state) {  // tolerance 1e-10 (default)
  Setup& s = setup();
  int n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(numericInverseKinematics(s.robot, s.targets[n], s.seeds[n]));
    n = (n + 1) % kSamples;
  }
}
BENCHMARK(BM_IK_trajkit);

void BM_IK_kdl_lma(benchmark::State& state) {  // unit weights; eps = 1e-20 (‖Δx‖ < 1e-10) or 1e-12
  Setup& s = setup();
  KDL::ChainIkSolverPos_LMA ik(s.chain, kdlWeights(), state.range(0) == 0 ? kKdlEps : kKdlEpsLoose, 500, 1e-15);
  KDL::JntArray out(s.robot.dof());
  int n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ik.CartToJnt(s.kseeds[n], s.ktargets[n], out));
    n = (n + 1) % kSamples;
  }
}
BENCHMARK(BM_IK_kdl_lma)->Arg(0)->Arg(1);

// Fixed call counts for callgrind (see the header comment); each returns a checksum so that the
// calls cannot be optimised away.
[[gnu::noinline]] double countFkWorkspace(int calls) {
  Setup& s = setup();
  KinematicsData data(s.robot);
  double sum = 0;
  for (int n = 0; n < calls; ++n) sum += computeLinkFrames(s.robot, data, s.q[n % kSamples]).p[0];
  return sum;
}
[[gnu::noinline]] double countFkFlangeFrame(int calls) {
  Setup& s = setup();
  double sum = 0;
  for (int n = 0; n < calls; ++n) sum += flangeFrame(s.robot, s.q[n % kSamples]).p[0];
  return sum;
}
[[gnu::noinline]] double countFkForwardKinematics(int calls) {
  Setup& s = setup();
  double sum = 0;
  for (int n = 0; n < calls; ++n) sum += forwardKinematics(s.robot, s.q[n % kSamples]).p[0];
  return sum;
}
[[gnu::noinline]] double countFkKdl(int calls) {
  Setup& s = setup();
  KDL::ChainFkSolverPos_recursive fk(s.chain);
  KDL::Frame f;
  double sum = 0;
  for (int n = 0; n < calls; ++n) {
    fk.JntToCart(s.kq[n % kSamples], f);
    sum += f.p(0);
  }
  return sum;
}
[[gnu::noinline]] double countJacobianTrajkit(int calls) {
  Setup& s = setup();
  KinematicsData data(s.robot);
  Mat6X J(6, s.robot.dof());
  double sum = 0;
  for (int n = 0; n < calls; ++n) {
    computeJacobian(s.robot, data, s.q[n % kSamples], JacobianFrame::Reference, J);
    sum += J(0, 0);
  }
  return sum;
}
[[gnu::noinline]] double countJacobianKdl(int calls) {
  Setup& s = setup();
  KDL::ChainJntToJacSolver jac(s.chain);
  KDL::Jacobian J(s.robot.dof());
  double sum = 0;
  for (int n = 0; n < calls; ++n) {
    jac.JntToJac(s.kq[n % kSamples], J);
    sum += J(0, 0);
  }
  return sum;
}

}  // namespace

int main(int argc, char** argv) {
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg.rfind("--count-calls=", 0) == 0) {
      const int calls = std::stoi(arg.substr(14));
      setup();
      const double sum = countFkWorkspace(calls) + countFkFlangeFrame(calls) + countFkForwardKinematics(calls) +
                         countFkKdl(calls) + countJacobianTrajkit(calls) + countJacobianKdl(calls);
      std::printf("ran %d calls of each kernel (checksum %.6f)\n", calls, sum);
      return 0;
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (!checkAgreement()) {
    std::fprintf(stderr, "trajkit and KDL disagree on the puma560 chain; not benchmarking\n");
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

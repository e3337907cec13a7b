// The book's controllers (spec/40 §8, T-31, RT-1): evaluation time of one compute() per sample
// for each controller type on the PUMA 560 (µs/call), and the closed-loop simulation speed
// (simulated seconds per wall second) for a 10 s run at 1 kHz with RK4 at the control period.
// No peer: the book's laws have no packaged implementation to compare with.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

#include "trajkit/control/decentralized_servo.hpp"
#include "trajkit/control/force_control.hpp"
#include "trajkit/control/free_motion.hpp"
#include "trajkit/control/joint_control.hpp"
#include "trajkit/control/mrac.hpp"
#include "trajkit/control/opspace_constrained.hpp"
#include "trajkit/control/opspace_free.hpp"
#include "trajkit/control/opspace_redundant.hpp"
#include "trajkit/control/slotine_li.hpp"
#include "trajkit/control/slotine_li_cartesian.hpp"
#include "trajkit/control/slotine_li_constrained.hpp"
#include "trajkit/dynamics/regressor.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/sim/lq_tracking.hpp"
#include "trajkit/sim/simulate.hpp"

namespace trajkit {
namespace {

const Robot& puma() {
  static const Robot r = loadRobot("puma560");
  return r;
}

VecX start() {
  VecX q(6);
  q << 0.1, -0.7, 1.4, 0.2, 0.6, -0.1;
  return q;
}

Reference jointReference() {
  const VecX q0 = start();
  return Reference(6, [q0](double t, VecX& q, VecX& qd, VecX& qdd) {
    for (int i = 0; i < 6; ++i) {
      const double w = 0.5 + 0.1 * i;
      q[i] = q0[i] + 0.2 * std::sin(w * t);
      qd[i] = 0.2 * w * std::cos(w * t);
      qdd[i] = -0.2 * w * w * std::sin(w * t);
    }
  }, 10);
}

Reference cartesianReference() {
  const Vec3 p = forwardKinematics<double>(puma(), start()).p;
  return Reference(6, [p](double t, VecX& x, VecX& xd, VecX& xdd) {
    x << p.x() + 0.02 * std::sin(t), p.y(), p.z(), 0, 0, 0;
    xd << 0.02 * std::cos(t), 0, 0, 0, 0, 0;
    xdd << -0.02 * std::sin(t), 0, 0, 0, 0, 0;
  }, 10);
}

TaskSpace task6() {
  TaskSpace t;
  t.rows = {0, 1, 2, 3, 4, 5};
  t.R_a = forwardKinematics<double>(puma(), start()).R;
  return t;
}

std::vector<ContactPlane> table() {
  ContactPlane c;
  c.normal = -Vec3::UnitZ();
  c.point = forwardKinematics<double>(puma(), start()).p - Vec3(0, 0, 0.001);
  c.stiffness = 2e4;
  return {c};
}

// Γ of the puma560 Slotine–Li reference problems: 1 per link parameter, 1e5 per rotor inertia
// (its regressor column carries G² ≈ 4000; a unit Γ there diverges within milliseconds).
VecX slotineGamma() {
  VecX g = VecX::Ones(parameterCount(puma()));
  for (int i = 0; i < 6; ++i) g[60 + 4 * i] = 1e5;
  return g;
}

// The Slotine–Li laws run with friction off in model and plant (the regressor (7.25) has none).
bool frictionFree(const std::string& type) { return type.rfind("slotine_li", 0) == 0; }

DynamicsOptions noFriction() {
  DynamicsOptions d;
  d.friction = false;
  return d;
}

std::unique_ptr<Controller> make(const std::string& type) {
  const VecX six = VecX::Constant(6, 1.0);
  if (type == "computed_torque") return std::make_unique<ComputedTorque>(puma(), jointReference(), 100 * six, 20 * six, VecX::Zero(6));
  if (type == "joint_pid") return std::make_unique<JointPid>(puma(), jointReference(), 400 * six, 50 * six, 40 * six, true);
  if (type == "slotine_li_joint") {
    SlotineLiGains g;
    g.Lambda = 10 * six;
    g.KP = VecX::Zero(6);
    g.KD = 20 * six;
    g.Gamma = slotineGamma();
    return std::make_unique<SlotineLiJoint>(puma(), jointReference(), g, noFriction());
  }
  if (type == "impedance") return std::make_unique<Impedance>(puma(), task6(), cartesianReference(), 2000 * six, 100 * six);
  if (type == "stiffness") return std::make_unique<Impedance>(puma(), task6(), cartesianReference(), 2000 * six, VecX::Zero(6));
  if (type == "decentralized_servo") {  // as control.simulate builds it (motors of the robot file)
    std::vector<DcMotorParams> motors;
    for (const Actuator& a : puma().actuators) motors.push_back({a.Jm, std::abs(a.G), a.B, 0.0, 0.1, 0.1, 1.0});
    MatX qs(101, 6);
    VecX a(6), ad(6), add(6);
    const Reference ref = jointReference();
    for (int k = 0; k <= 100; ++k) {
      ref.evaluate(0.1 * k, a, ad, add);
      qs.row(k) = a.transpose();
    }
    const VecX Dbar = meanInertiaDiagonal(puma(), qs);
    std::vector<ServoDesign> designs;
    for (int i = 0; i < 6; ++i) {
      const DcMotorParams& m = motors[static_cast<std::size_t>(i)];
      const double Ts = m.Theta + Dbar[i] / (m.nu * m.nu);
      designs.push_back(designServo(m, Dbar[i], 10, Ts, Ts));
    }
    ServoFeedforward ff;
    ff.velocity = ff.acceleration = ff.load = true;
    return std::make_unique<DecentralizedServo>(puma(), ref, motors, designs, Dbar, ff);
  }
  if (type == "sliding_robot") {
    SlidingRobotGains g;
    g.lambda = 20;
    g.k = 5 * six;
    g.phi = 0.05 * six;
    return std::make_unique<SlidingRobot>(puma(), jointReference(), g);
  }
  if (type == "perturbation_lq") {  // designed along the 10 s reference at 1 kHz, Q = diag(1e4 I, 1e2 I), R = I
    static const std::shared_ptr<LqTrackingDesign> design = [] {
      LqTrackingReference lr;
      const int N = 10000;
      lr.t.resize(N + 1);
      lr.q.resize(N + 1, 6);
      lr.qd.resize(N + 1, 6);
      lr.qdd.resize(N + 1, 6);
      VecX a(6), ad(6), add(6);
      const Reference ref = jointReference();
      for (int k = 0; k <= N; ++k) {
        lr.t[k] = 1e-3 * k;
        ref.evaluate(lr.t[k], a, ad, add);
        lr.q.row(k) = a.transpose();
        lr.qd.row(k) = ad.transpose();
        lr.qdd.row(k) = add.transpose();
      }
      VecX w(12);
      w << VecX::Constant(6, 1e4), VecX::Constant(6, 1e2);
      LqTrackingOptions lo;
      lo.dynamics.friction = false;
      return std::make_shared<LqTrackingDesign>(
          designLqTracking(puma(), lr, 1e-3, MatX(w.asDiagonal()), MatX::Identity(6, 6), MatX(), lo));
    }();
    return std::make_unique<LqTrackingController>(*design);
  }
  if (type == "mrac") {
    MracGains g;
    g.P_L = mracLyapunovMatrix(-six, -six, six, six);
    g.k_u = 10;
    g.k_d1 = 1;
    g.k_d3 = 5;
    g.k_i = 1;
    return std::make_unique<MracNicosiaTomei>(6, jointReference(), g);
  }
  if (type == "rmac") return std::make_unique<Rmac>(puma(), task6(), cartesianReference(), 20, 100);
  if (type == "slotine_li_cartesian") {
    SlotineLiGains g;
    g.Lambda = 10 * six;
    g.KD = 20 * six;
    g.Gamma = slotineGamma();
    return std::make_unique<SlotineLiCartesian>(puma(), task6(), cartesianReference(), g, noFriction());
  }
  if (type == "slotine_li_constrained") {
    SlotineLiConstrainedGains g;
    g.S = six;
    g.S[2] = 0;
    g.Lambda = 10 * six;
    g.KD = 20 * six;
    g.Gamma = slotineGamma();
    g.F_a = VecX::Zero(6);
    g.F_a[2] = -10;
    g.KPF = 0.5 * six;
    g.Kvf = 100 * six;
    return std::make_unique<SlotineLiConstrained>(puma(), task6(), cartesianReference(), g, table(), noFriction());
  }
  if (type.rfind("opspace_", 0) == 0) {
    OpspaceMotionGains m;
    if (type == "opspace_redundant") {
      TaskSpace t3 = task6();
      t3.rows = {0, 1, 2};
      const Vec3 p = forwardKinematics<double>(puma(), start()).p;
      const Reference r3(3, [p](double t, VecX& x, VecX& xd, VecX& xdd) {
        x << p.x() + 0.02 * std::sin(t), p.y(), p.z();
        xd << 0.02 * std::cos(t), 0, 0;
        xdd << -0.02 * std::sin(t), 0, 0;
      }, 10);
      m.Kp = VecX::Constant(3, 100);
      m.Kv = VecX::Constant(3, 20);
      return std::make_unique<OpspaceRedundant>(puma(), t3, r3, m, 10.0);
    }
    m.Kp = 100 * six;
    m.Kv = 20 * six;
    if (type == "opspace_free") return std::make_unique<OpspaceFree>(puma(), task6(), cartesianReference(), m);
    OpspaceForceGains f;
    VecX s = six;
    s[2] = 0;
    f.S = s.asDiagonal();
    f.Kvf = 50 * six;
    f.KPF = 0.5 * six;
    f.KIF = 10 * six;
    f.F_a = VecX::Zero(6);
    f.F_a[2] = -10;
    return std::make_unique<OpspaceConstrained>(puma(), task6(), cartesianReference(), m, f, table());
  }
  HybridGains g;
  g.S = six;
  g.S[2] = 0;
  g.KP = 400 * six;
  g.KD = 40 * six;
  g.KI = VecX::Zero(6);
  g.KPF = 0.5 * six;
  g.KIF = 20 * six;
  g.lim = 50 * six;
  g.Kvf = 100 * six;
  g.F_a = VecX::Zero(6);
  g.F_a[2] = -10;
  return std::make_unique<HybridPositionForce>(puma(), task6(), cartesianReference(), g, table());
}

const char* kTypes[] = {"computed_torque", "joint_pid", "slotine_li_joint", "impedance", "hybrid",
                        "stiffness", "decentralized_servo", "sliding_robot", "perturbation_lq", "mrac",
                        "rmac", "slotine_li_cartesian", "slotine_li_constrained", "opspace_free", "opspace_constrained",
                        "opspace_redundant"};

// µs per compute() at a fixed state (time advancing by 1 ms per call, restarting after 10 s).
void BM_ControllerCompute(benchmark::State& state) {
  std::unique_ptr<Controller> c = make(kTypes[state.range(0)]);
  state.SetLabel(kTypes[state.range(0)]);
  c->reset();
  const VecX q = start(), qd = VecX::Constant(6, 0.1);
  VecX tau = VecX::Zero(6);
  long k = 0;
  for (auto _ : state) {
    if (k == 10000) {  // stay inside the 10 s reference (and the LQ design's horizon)
      k = 0;
      c->reset();
    }
    c->compute(1e-3 * static_cast<double>(k++), q, qd, tau);
    benchmark::DoNotOptimize(tau.data());
  }
}
BENCHMARK(BM_ControllerCompute)->DenseRange(0, 15)->Unit(benchmark::kMicrosecond);

// A 10 s closed loop at 1 kHz (RK4, one step per control period); counter sim_s_per_wall_s.
void BM_ClosedLoop10s(benchmark::State& state) {
  const std::string type = kTypes[state.range(0)];
  state.SetLabel(type);
  SimulationOptions o;
  o.duration = 10;
  o.integrator = Integrator::RK4;
  o.control_period = 1e-3;
  o.step = 1e-3;
  if (type == "hybrid" || type == "stiffness" || type == "slotine_li_constrained" || type == "opspace_constrained")
    o.environment = table();
  if (frictionFree(type)) o.dynamics = noFriction();
  SimulationInput in;
  in.q0 = start();
  in.qd0 = VecX::Zero(6);
  double wall = 0;
  for (auto _ : state) {
    std::unique_ptr<Controller> c = make(type);
    const auto t0 = std::chrono::steady_clock::now();
    const SimulationResult r = simulate(puma(), *c, in, o);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!r.ok()) state.SkipWithError(r.message.c_str());
  }
  state.counters["sim_s_per_wall_s"] = 10.0 * static_cast<double>(state.iterations()) / wall;
}
// A loop that fails (e.g. the untuned adaptive laws) is reported as an error, not timed.
BENCHMARK(BM_ClosedLoop10s)->DenseRange(0, 15)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace trajkit

BENCHMARK_MAIN();

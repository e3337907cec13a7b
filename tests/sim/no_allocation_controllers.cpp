// T-31 (spec/40 §7.8, RT-1): every controller's compute() performs no heap allocation once
// constructed and warmed up, and is deterministic (the same inputs after reset() give bit-identical
// torques). malloc is interposed (glibc) to count allocations in this binary, as in
// tests/dynamics/test_no_allocation.cpp. The controllers that need J̇ of the TCP use the workspace
// forms computeJacobianDot / tcpJacobianDot and the storage-free jacobianDotTimesQdot.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <memory>

#include "control_test_setup.hpp"
#include "sim_test_robots.hpp"
#include "trajkit/control/decentralized_servo.hpp"
#include "trajkit/control/force_control.hpp"
#include "trajkit/control/free_motion.hpp"
#include "trajkit/control/joint_control.hpp"
#include "trajkit/control/mrac.hpp"
#include "trajkit/control/sliding_siso.hpp"
#include "trajkit/control/slotine_li.hpp"
#include "trajkit/control/slotine_li_cartesian.hpp"
#include "trajkit/control/slotine_li_constrained.hpp"
#include "trajkit/dynamics/regressor.hpp"

extern "C" void* __libc_malloc(std::size_t);
static std::atomic<long> g_allocations{0};
static std::atomic<bool> g_counting{false};

extern "C" void* malloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}

namespace trajkit {
namespace {

// A sampled reference (as read from a trajectory.csv): q_a = a sin(t) + b cos(2t) per coordinate.
Reference sampledReference(const VecX& a, const VecX& b) {
  const int n = static_cast<int>(a.size()), N = 301;
  VecX t(N);
  MatX x(N, n), xd(N, n), xdd(N, n);
  for (int k = 0; k < N; ++k) {
    t[k] = 0.01 * k;
    for (int i = 0; i < n; ++i) {
      x(k, i) = a[i] + 0.05 * std::sin(t[k]) + b[i] * std::cos(2 * t[k]);
      xd(k, i) = 0.05 * std::cos(t[k]) - 2 * b[i] * std::sin(2 * t[k]);
      xdd(k, i) = -0.05 * std::sin(t[k]) - 4 * b[i] * std::cos(2 * t[k]);
    }
  }
  return Reference(t, x, xd, xdd);
}

struct Case {
  const char* name;
  int dof;
  std::function<std::unique_ptr<Controller>()> make;
  VecX q0;
};

std::vector<Case> controllers() {
  const Robot arm = ctltest::refArm2();
  const Robot servoArm = loadRobot("ref_arm2_servo");
  const Robot pendulum = simtest::Pendulum().robot();
  const Eigen::Vector2d q0(-0.384223, 1.730221);  // TCP at (1.15, 0.6), the wall tasks of §7.6
  const Reference joint = sampledReference(q0, Eigen::Vector2d(0.02, -0.03));
  const Reference cart = sampledReference(Eigen::Vector2d(1.15, 0.6), Eigen::Vector2d(0.01, 0.02));
  const Reference one = sampledReference(VecX::Constant(1, -1.0), VecX::Constant(1, 0.1));
  TaskSpace task;
  task.rows = {0, 1};
  ContactPlane wall;
  wall.normal = Vec3::UnitX();
  wall.point = Vec3(1.15, 0, 0);
  wall.stiffness = 5000;
  const std::vector<ContactPlane> env = {wall};
  const VecX two = VecX::Constant(2, 1.0);
  std::vector<Case> cases;
  cases.push_back({"computed_torque", 2, [=] { return std::make_unique<ComputedTorque>(arm, joint, 100 * two, 20 * two, 10 * two); }, q0});
  cases.push_back({"computed_torque_multirate", 2, [=] { return std::make_unique<ComputedTorque>(arm, joint, 100 * two, 20 * two, 0 * two, 0.01); }, q0});
  cases.push_back({"joint_pid", 2, [=] { return std::make_unique<JointPid>(arm, joint, 100 * two, 20 * two, 10 * two, true); }, q0});
  cases.push_back({"decentralized_servo", 2, [=] {
                     std::vector<DcMotorParams> motors(2, DcMotorParams{2e-4, 50, 1e-4, 0, 0.05, 0.05, 1});
                     std::vector<ServoDesign> designs;
                     const Eigen::Vector2d Dbar(1.5, 0.3333);
                     for (int i = 0; i < 2; ++i) {
                       const double Ts = 2e-4 + Dbar[i] / 2500;
                       designs.push_back(designServo(motors[static_cast<std::size_t>(i)], Dbar[i], 10, Ts, Ts));
                     }
                     ServoFeedforward ff;
                     ff.velocity = ff.acceleration = ff.load = true;
                     return std::make_unique<DecentralizedServo>(servoArm, joint, motors, designs, Dbar, ff);
                   }, q0});
  cases.push_back({"sliding_robot", 2, [=] {
                     SlidingRobotGains g;
                     g.lambda = 10;
                     g.k = 30 * two;
                     g.phi = 0.5 * two;
                     return std::make_unique<SlidingRobot>(arm, joint, g);
                   }, q0});
  cases.push_back({"sliding_siso", 1, [=] {
                     SisoSlidingOptions o;
                     o.lambda = 20;
                     o.eta = 1;
                     o.phi_mode = BoundaryLayerMode::Balance;
                     o.surface = SlidingSurface::Integral;
                     return std::make_unique<SlidingSiso>(pendulum, one, o, SlidingSisoBounds{3, 1, 4});
                   }, VecX::Constant(1, -1.0)});
  cases.push_back({"slotine_li_joint", 2, [=] {
                     SlotineLiGains g;
                     g.Lambda = 5 * two;
                     g.KP = 2 * two;
                     g.KD = 20 * two;
                     g.Gamma = VecX::Constant(parameterCount(arm), 0.2);
                     g.k = two;
                     g.phi = 0.1 * two;
                     g.dead_zone = true;
                     return std::make_unique<SlotineLiJoint>(arm, joint, g);
                   }, q0});
  cases.push_back({"mrac", 2, [=] {
                     MracGains g;
                     g.P_L = mracLyapunovMatrix(-two, -two, two, two);
                     g.k_u = 10;
                     g.k_d1 = 1;
                     g.k_d3 = 5;
                     g.k_i = 1;
                     return std::make_unique<MracNicosiaTomei>(2, joint, g);
                   }, q0});
  cases.push_back({"rmac", 2, [=] { return std::make_unique<Rmac>(arm, task, cart, 20, 100); }, q0});
  cases.push_back({"slotine_li_cartesian", 2, [=] {
                     SlotineLiGains g;
                     g.Lambda = 10 * two;
                     g.KD = 20 * two;
                     g.Gamma = VecX::Constant(parameterCount(arm), 0.2);
                     return std::make_unique<SlotineLiCartesian>(arm, task, cart, g);
                   }, q0});
  cases.push_back({"slotine_li_constrained", 2, [=] {
                     SlotineLiConstrainedGains g;
                     g.S = Eigen::Vector2d(0, 1);
                     g.Lambda = 10 * two;
                     g.KD = 40 * two;
                     g.Gamma = VecX::Constant(parameterCount(arm), 0.2);
                     g.F_a = Eigen::Vector2d(20, 0);
                     g.KPF = 0.5 * two;
                     g.Kvf = 30 * two;
                     return std::make_unique<SlotineLiConstrained>(arm, task, cart, g, env);
                   }, q0});
  cases.push_back({"impedance", 2, [=] { return std::make_unique<Impedance>(arm, task, cart, 500 * two, 50 * two); }, q0});
  cases.push_back({"hybrid", 2, [=] {
                     HybridGains g;
                     g.S = Eigen::Vector2d(0, 1);
                     g.KP = 400 * two;
                     g.KD = 40 * two;
                     g.KI = 0 * two;
                     g.KPF = 0.5 * two;
                     g.KIF = 20 * two;
                     g.lim = 50 * two;
                     g.Kvf = 50 * two;
                     g.F_a = Eigen::Vector2d(20, 0);
                     return std::make_unique<HybridPositionForce>(arm, task, cart, g, env);
                   }, q0});
  return cases;
}

// The states of a short run: q drifts past the wall (x > 1.15 in contact) and back.
void state(const VecX& q0, int k, VecX& q, VecX& qd) {
  for (Eigen::Index i = 0; i < q0.size(); ++i) {
    q[i] = q0[i] + 0.02 * std::sin(0.3 * k + static_cast<double>(i));
    qd[i] = 0.3 * std::cos(0.2 * k - static_cast<double>(i));
  }
}

TEST(ControllerNoAllocation, ComputeIsAllocationFreeAndDeterministicT31) {
  // The counter works:
  g_counting = true;
  void* probe = std::malloc(16);
  g_counting = false;
  std::free(probe);
  ASSERT_EQ(g_allocations.exchange(0), 1);

  const int steps = 40;
  for (const Case& c : controllers()) {
    std::unique_ptr<Controller> ctl = c.make();
    VecX q(c.dof), qd(c.dof), tau = VecX::Zero(c.dof), signals;
    MatX first(steps, c.dof), second(steps, c.dof);
    long allocations = 0;
    for (int run = 0; run < 2; ++run) {
      ctl->reset();
      for (int k = 0; k < steps; ++k) {
        state(c.q0, k, q, qd);
        tau.setZero();
        // The first instant may size lazily-built scratch; every later one is counted.
        g_allocations = 0;
        g_counting = k > 0;
        ctl->compute(1e-3 * k, q, qd, tau);
        g_counting = false;
        allocations += g_allocations.load();
        (run == 0 ? first : second).row(k) = tau.transpose();
      }
    }
    EXPECT_EQ(allocations, 0) << c.name << ": " << allocations / (2.0 * (steps - 1)) << " per compute()";
    EXPECT_TRUE(first.allFinite()) << c.name;
    EXPECT_EQ((first - second).cwiseAbs().maxCoeff(), 0.0) << c.name << ": not deterministic after reset()";
    // A second instance gives the same torques too.
    std::unique_ptr<Controller> other = c.make();
    other->reset();
    for (int k = 0; k < steps; ++k) {
      state(c.q0, k, q, qd);
      tau.setZero();
      other->compute(1e-3 * k, q, qd, tau);
      EXPECT_EQ((tau - first.row(k).transpose()).cwiseAbs().maxCoeff(), 0.0) << c.name << " at step " << k;
    }
  }
}

}  // namespace
}  // namespace trajkit

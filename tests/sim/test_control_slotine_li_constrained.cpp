// Slotine–Li adaptive control of constrained motion (spec/40 §4.5, (7.51)–(7.66); T-30's second
// part) on the contact task of §7.6: REF-ARM2 with gravity, wall x = 1.2 m (normal +x),
// K_E = 5000 N/m, start at the TCP (1.15, 0.6), x force-controlled (S = 0, F_a = 20 N), y
// position-controlled along y_a = 0.6 + 0.05 sin t, RK4 0.2 ms, sampled at 1 ms.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/LU>

#include "control_test_setup.hpp"
#include "trajkit/control/slotine_li_constrained.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/regressor.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/jacobian.hpp"
#include "trajkit/sim/signal_recorder.hpp"

namespace trajkit {
namespace {

struct ConstrainedTask : ctltest::Wall {
  SlotineLiConstrainedGains g;
  Reference ref = ctltest::alongTheWall();
  ConstrainedTask() {
    g.S = Eigen::Vector2d(0, 1);
    g.Lambda = VecX::Constant(2, 10);
    g.KD = VecX::Constant(2, 40);
    g.Gamma = VecX::Constant(parameterCount(arm), 0.2);
    g.F_a = Eigen::Vector2d(20, 0);
    g.KPF = VecX::Constant(2, 0.5);
    g.Kvf = VecX::Constant(2, 30);
  }
  SimulationOptions options(double duration) const { return Wall::options(duration, true); }
  // |F_x − F_a| and |y_a − y| at the end of a run.
  std::pair<double, double> finalErrors(const SimulationResult& r) const {
    const Eigen::Index last = r.log.size() - 1;
    const Frame T = forwardKinematics<double>(arm, r.q_final);
    VecX x(2), xd(2), xdd(2);
    ref.evaluate(r.final_time, x, xd, xdd);
    return {std::abs(r.log.force(last, 0) - 20), std::abs(x[1] - T.p.y())};
  }
};

// T-30 (second part), the static property of §4.5 [S]: with the exact model (adaptation off,
// Γ⁻¹ → 0) and a constant position reference the force settles at F_a (relative 1e-3); along the
// moving y_a the force stays at F_a too, and y tracks.
TEST(SlotineLiConstrained, ExactModelReachesTheForceT30) {
  for (double amplitude : {0.0, 0.05}) {
    ConstrainedTask w;
    w.g.Gamma.setConstant(1e12);
    w.ref = Reference(2, [amplitude](double t, VecX& x, VecX& xd, VecX& xdd) {
      x << 1.2, 0.6 + amplitude * std::sin(t);
      xd << 0, amplitude * std::cos(t);
      xdd << 0, -amplitude * std::sin(t);
    }, 6);
    SlotineLiConstrained c(w.arm, w.task, w.ref, w.g, w.planes);
    const SimulationResult r = simulate(w.arm, c, w.in, w.options(6));
    ASSERT_TRUE(r.ok()) << r.message;
    const auto [eF, ey] = w.finalErrors(r);
    EXPECT_LE(eF, 1e-3 * 20) << amplitude;
    EXPECT_LE(ey, 1e-3) << amplitude;
    EXPECT_GT(r.log.force.col(0).maxCoeff(), 10.0);  // in contact
  }
}

// Payload mismatch (0.5 kg at the tip of the plant, the nominal arm as α̂(0), Γ = 0.2): the
// position error along the free direction y shrinks as the estimates adapt. The estimates move
// only through the position rows (7.62), so the force row keeps a model error; (7.63) divides it
// by 1 + K_P2: quasi-statically F_a − F_meas = [J⁻ᵀY(α − α̂)]_x/(1 + K_P2), checked at the end
// for K_P2 = 0.5 and 5.
TEST(SlotineLiConstrained, PayloadMismatchConverges) {
  const Robot plant = loadRobot("ref_arm2_payload");
  double previous = 1e9;
  for (double kpf : {0.5, 5.0}) {
    ConstrainedTask w;
    w.g.KPF.setConstant(kpf);
    SlotineLiConstrained c(w.arm, w.task, w.ref, w.g, w.planes);
    SignalRecorder rec(c);
    const SimulationResult r = simulate(plant, rec, w.in, w.options(12));
    ASSERT_TRUE(r.ok()) << r.message;
    // The largest |y_a − y| over [2, 4] s and [10, 12] s.
    auto windowMax = [&](double t0, double t1) {
      double ey = 0;
      VecX x(2), xd(2), xdd(2);
      for (Eigen::Index k = 0; k < r.log.size(); ++k) {
        if (r.log.t[k] < t0 || r.log.t[k] > t1) continue;
        const Frame T = forwardKinematics<double>(plant, VecX(r.log.q.row(k).transpose()));
        w.ref.evaluate(r.log.t[k], x, xd, xdd);
        ey = std::max(ey, std::abs(x[1] - T.p.y()));
      }
      return ey;
    };
    const double ey1 = windowMax(2, 4), ey2 = windowMax(10, 12);
    EXPECT_LT(ey2, 0.5 * ey1) << kpf;
    EXPECT_LE(ey2, 2e-3) << kpf;
    EXPECT_GT((c.estimate() - dynamicParameters(w.arm)).norm(), 1e-3);  // adapted
    // The measured force logged as the first signal equals the simulator's contact force.
    const Eigen::Index last = r.log.size() - 1, mid = last / 2;  // log rows are the control instants
    EXPECT_NEAR(rec.rows()[static_cast<std::size_t>(mid)][0], r.log.force(mid, 0), 1e-9 * 20);
    // The quasi-static force error predicted from the final estimate.
    VecX tau = VecX::Zero(2);
    c.compute(r.final_time, r.q_final, r.qd_final, tau);
    const MatX J = jacobian<double>(plant, r.q_final, JacobianFrame::World).topRows(2);
    const VecX model_error = c.regressorMatrix() * (dynamicParameters(plant) - c.estimate());
    const double predicted = VecX(J.transpose().lu().solve(model_error))[0] / (1 + kpf);
    const double eF = 20 - r.log.force(last, 0);
    EXPECT_NEAR(eF, predicted, 2e-3) << kpf;
    EXPECT_LE(std::abs(eF), 0.2) << kpf;
    EXPECT_LT(std::abs(eF), previous) << kpf;  // a larger K_P2 leaves less
    previous = std::abs(eF);
  }
}

// The joint torque is Jᵀ of the task force of (7.61d)/(7.63) with the model part J⁻ᵀYα̂
// = Ĥ*ẍ_r + Ĉ*ẋ_r + D̂* (J.16): checked against H, C, g built independently from the
// regressor at a state in contact.
TEST(SlotineLiConstrained, TorqueIsJTransposeOfTheTaskForce) {
  const ConstrainedTask w;
  SlotineLiConstrained c(w.arm, w.task, w.ref, w.g, w.planes);
  const VecX q = Eigen::Vector2d(-0.38, 1.72), qd = Eigen::Vector2d(0.1, -0.2);
  VecX tau = VecX::Zero(2);
  c.compute(0.3, q, qd, tau);
  // Independent: H q̈_r + C q̇_r + g by the regressor with the nominal parameters.
  const VecX model = c.regressorMatrix() * dynamicParameters(w.arm);
  const Mat6X J6 = jacobian<double>(w.arm, q, JacobianFrame::World);
  const MatX J = J6.topRows(2);
  const Frame T = forwardKinematics<double>(w.arm, q);
  const Eigen::Vector2d xd = J * qd;
  VecX x(2), xda(2), xdda(2);
  w.ref.evaluate(0.3, x, xda, xdda);
  const double ey = x[1] - T.p.y();
  const double delta = std::max(0.0, T.p.x() - 1.2);
  const double Fx = 5000 * delta;  // D_E = 0: robot on environment
  Eigen::Vector2d Fc;
  Fc << 20 + 0.5 * (20 - Fx) - 30 * xd[0], 40 * ((xda[1] + 10 * ey) - xd[1]);
  EXPECT_LE((tau - model - J.transpose() * Fc).norm(), 1e-10);
  // q̇_r maps to ẋ_r = (0, ẏ_a + Λe_y) (7.61b), (7.58).
  const Eigen::Vector2d xdr = J * c.qdRef();
  EXPECT_NEAR(xdr[0], 0, 1e-12);
  EXPECT_NEAR(xdr[1], xda[1] + 10 * ey, 1e-12);
}

TEST(SlotineLiConstrained, RejectsBadGains) {
  ConstrainedTask w;
  w.g.S = Eigen::Vector2d(0.5, 1);
  EXPECT_THROW(SlotineLiConstrained(w.arm, w.task, w.ref, w.g, w.planes), Error);
  w.g.S = Eigen::Vector2d(0, 1);
  w.g.KD = VecX::Constant(2, -1);
  EXPECT_THROW(SlotineLiConstrained(w.arm, w.task, w.ref, w.g, w.planes), Error);
}

}  // namespace
}  // namespace trajkit

#include "trajkit/underactuated/simulate.hpp"

#include <sstream>
#include <vector>

#include "trajkit/core/error.hpp"

namespace trajkit::underactuated {

namespace {

struct Stage {
  VecX xdot;
  Vec2 u;
  Vec3d qdd;
};

// x = [q (3), q̇ (3), z (nz), W (1)]
Stage derivative(const PlanarFreeFloating2Link& model, const SpaceController& c, double t, const VecX& x, int nz) {
  const Vec3d q = x.head<3>(), qd = x.segment<3>(3);
  const VecX z = x.segment(6, nz);
  Stage s;
  VecX zdot;
  c.evaluate(t, q, qd, z, s.u, zdot);
  if (zdot.size() != nz) throw std::logic_error("controller returned a state derivative of the wrong size");
  s.qdd = model.forwardDynamics(q, qd, s.u);
  s.xdot.resize(x.size());
  s.xdot << qd, s.qdd, zdot, s.u.dot(qd.tail<2>());  // dW/dt = uᵀ Hᵀ q̇
  return s;
}

}  // namespace

SpaceSimulationResult simulate(const PlanarFreeFloating2Link& model, const SpaceController& controller, const Vec3d& q0,
                               const Vec3d& qd0, const SpaceSimulationOptions& o) {
  if (!(o.duration > 0)) throwBadInput("the simulated duration must be positive");
  if (o.steps < 1) throwBadInput("the simulation needs at least one step");
  if (o.log_every < 1) throwBadInput("log_every must be at least 1");
  const int nz = controller.stateCount();
  VecX x(7 + nz);
  x << q0, qd0, controller.initialState(q0, qd0), 0.0;
  const double h = o.duration / o.steps;
  const int samples = o.steps / o.log_every + 1 + (o.steps % o.log_every ? 1 : 0);
  SpaceSimulationResult result;
  SpaceSimulationLog& L = result.log;
  L.t.resize(samples);
  L.q.resize(samples, 3);
  L.qd.resize(samples, 3);
  L.qdd.resize(samples, 3);
  L.u.resize(samples, 2);
  L.z.resize(samples, nz);
  L.energy.resize(samples);
  L.momentum.resize(samples);
  L.work.resize(samples);
  L.ee.resize(samples, 2);
  Vec3d qd_probe, q_probe;
  Vec2 p_probe;
  const bool has_q_d = controller.desired(0, x.segment(6, nz), q_probe, qd_probe);
  const bool has_ee_d = controller.desiredEndEffector(0, x.segment(6, nz), p_probe);
  L.q_desired.resize(samples, has_q_d ? 3 : 0);
  L.ee_desired.resize(samples, has_ee_d ? 2 : 0);
  int row = 0;
  auto record = [&](double t, const Stage& s) {
    const Vec3d q = x.head<3>(), qd = x.segment<3>(3);
    L.t[row] = t;
    L.q.row(row) = q.transpose();
    L.qd.row(row) = qd.transpose();
    L.qdd.row(row) = s.qdd.transpose();
    L.u.row(row) = s.u.transpose();
    L.z.row(row) = x.segment(6, nz).transpose();
    L.energy[row] = model.kineticEnergy(q, qd);
    L.momentum[row] = model.angularMomentum(q, qd);
    L.work[row] = x[6 + nz];
    L.ee.row(row) = model.endEffector(q).transpose();
    if (has_q_d) {
      Vec3d qdes, qddes;
      controller.desired(t, x.segment(6, nz), qdes, qddes);
      L.q_desired.row(row) = qdes.transpose();
    }
    if (has_ee_d) {
      Vec2 p;
      controller.desiredEndEffector(t, x.segment(6, nz), p);
      L.ee_desired.row(row) = p.transpose();
    }
    ++row;
  };
  Stage k1 = derivative(model, controller, 0, x, nz);
  record(0, k1);
  for (int step = 1; step <= o.steps; ++step) {
    // stage times from the step index, so that the last stage is exactly at the duration
    const double t = o.duration * (step - 1) / o.steps, tn = o.duration * step / o.steps;
    const Stage k2 = derivative(model, controller, t + h / 2, x + h / 2 * k1.xdot, nz);
    const Stage k3 = derivative(model, controller, t + h / 2, x + h / 2 * k2.xdot, nz);
    const Stage k4 = derivative(model, controller, tn, x + h * k3.xdot, nz);
    x += h / 6 * (k1.xdot + 2 * k2.xdot + 2 * k3.xdot + k4.xdot);
    if (!x.allFinite()) {
      std::ostringstream s;
      s << "the simulation diverged at t = " << tn << " s (state not finite)";
      throwNumerical(s.str());
    }
    k1 = derivative(model, controller, tn, x, nz);
    if (step % o.log_every == 0 || step == o.steps) record(tn, k1);
  }
  result.q_final = x.head<3>();
  result.qd_final = x.segment<3>(3);
  result.max_momentum_drift = (L.momentum.array() - L.momentum[0]).abs().maxCoeff();
  result.max_energy_balance_error = (L.energy.array() - L.energy[0] - L.work.array()).abs().maxCoeff();
  return result;
}

}  // namespace trajkit::underactuated

#pragma once
// The interface of every sampled torque-level control law (spec/40 §5, §8, RT-1, RT-5). The
// simulator (trajkit/sim) calls compute() at every control instant t_k = t0 + k·T_s with the
// measured state and holds the returned joint torque constant until t_{k+1} (zero-order hold).
#include <string>
#include <vector>

#include "trajkit/core/types.hpp"

namespace trajkit {

class Controller {
 public:
  virtual ~Controller() = default;

  /// Called once at the start of every simulation, before the first compute(): clears any
  /// internal state (integrators, filters, adaptation) so that runs are reproducible.
  virtual void reset() {}

  /// τ(t_k) from the sampled state. `tau` arrives sized to the number of joints (and set to
  /// zero), so an implementation that writes into it need not allocate (RT-1). Link-side
  /// joint torques in N·m (revolute) or N (prismatic).
  virtual void compute(double t, const VecX& q, const VecX& qd, VecX& tau) = 0;

  /// Names of the internal signals a controller exposes for logging (sliding variables,
  /// parameter estimates, Lyapunov function, measured force, ...); empty by default.
  virtual std::vector<std::string> signalNames() const { return {}; }
  /// The values of signalNames() after the last compute(), in the same order.
  virtual void signals(VecX& out) const { out.resize(0); }
};

}  // namespace trajkit

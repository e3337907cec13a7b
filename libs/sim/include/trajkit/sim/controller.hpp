#pragma once
// The controller interface of the simulator (spec/40 §5, RT-1, RT-5): a sampled, torque-level
// control law. The simulator calls compute() at every control instant t_k = t0 + k·T_s with the
// measured state and holds the returned joint torque constant until t_{k+1} (zero-order hold).
#include <functional>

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
};

/// Adapts any callable τ = law(t, q, q̇) to the Controller interface (for quick experiments
/// and for the book's controllers before they get their own classes in the control module).
class FunctionController final : public Controller {
 public:
  using Law = std::function<VecX(double t, const VecX& q, const VecX& qd)>;
  using Reset = std::function<void()>;

  /// `law` must be callable; `on_reset` (optional) is called from reset().
  explicit FunctionController(Law law, Reset on_reset = {});

  void reset() override;
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;

 private:
  Law law_;
  Reset on_reset_;
};

}  // namespace trajkit

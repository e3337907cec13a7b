#pragma once
// The controller interface of the simulator: the Controller of trajkit/control (spec/40 §5,
// RT-1, RT-5), and an adapter for plain callables.
#include <functional>

#include "trajkit/control/controller.hpp"
#include "trajkit/core/types.hpp"

namespace trajkit {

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

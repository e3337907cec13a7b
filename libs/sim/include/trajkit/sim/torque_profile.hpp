#pragma once
// Open-loop torque input τ(t): from a function of time, or from a table of samples with
// zero-order or linear interpolation. The state is ignored; the simulator still samples the
// profile at the control instants and holds each value for one control period.
#include <functional>

#include "trajkit/core/types.hpp"
#include "trajkit/sim/controller.hpp"

namespace trajkit {

enum class Interpolation {
  ZeroOrder,  ///< τ(t) = τ_i for t_i ≤ t < t_{i+1} (value of the last sample at or before t)
  Linear,     ///< straight line between neighbouring samples
};

class TorqueProfile final : public Controller {
 public:
  using Function = std::function<VecX(double t)>;

  /// τ(t) = f(t); f must return one value per joint.
  explicit TorqueProfile(Function f);

  /// Table: times strictly increasing and finite, values one row per time and one column per
  /// joint, all finite. Before the first time the first row holds, after the last time the last
  /// row holds (the table is never extrapolated).
  TorqueProfile(VecX times, MatX values, Interpolation interpolation);

  /// τ(t) without the Controller plumbing.
  VecX at(double t) const;

  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;

 private:
  void evaluateTable(double t, VecX& tau) const;

  Function function_;
  VecX times_;
  MatX values_;
  Interpolation interpolation_ = Interpolation::Linear;
};

}  // namespace trajkit

#pragma once
// The model stage of a controller at its own rate (spec/40 §5 RT-2, RT-8, RT-9; T-32): the
// slow quantities (H, h, g, J, ...) are recomputed at t0 + k·T_model and held in between
// (zero-order hold), while the torque stage runs at every control instant. A period of 0 (or
// one not longer than the control period) recomputes at every control instant, so the
// multi-rate controller then gives bit-identical results to the single-rate one.
#include <cmath>

namespace trajkit {

class RateGroup {
 public:
  /// period ≥ 0, s.
  explicit RateGroup(double period = 0) : period_(period) {}
  double period() const { return period_; }
  void reset() { next_ = -INFINITY; }
  /// True when the stage is due at t (and schedules the next update).
  bool due(double t) {
    if (period_ <= 0) return true;
    if (t + 1e-9 * period_ < next_) return false;
    next_ = (std::isfinite(next_) ? next_ : t) + period_;
    while (next_ <= t + 1e-9 * period_) next_ += period_;
    return true;
  }

 private:
  double period_ = 0;
  double next_ = -INFINITY;
};

/// A double-buffered model snapshot (RT-9): the model stage writes `back()`, publish() swaps it
/// into `front()`, which the torque stage reads; a torque tick never sees a half-written model.
template <class T>
class DoubleBuffer {
 public:
  DoubleBuffer() = default;
  explicit DoubleBuffer(const T& init) : buf_{init, init} {}
  const T& front() const { return buf_[i_]; }
  T& back() { return buf_[1 - i_]; }
  void publish() { i_ = 1 - i_; }

 private:
  T buf_[2];
  int i_ = 0;
};

}  // namespace trajkit

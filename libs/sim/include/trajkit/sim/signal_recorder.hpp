#pragma once
// A Controller wrapper that records the wrapped controller's signals() at every control
// instant, so a closed-loop run can log sliding variables, integrals and estimates.
#include <vector>

#include "trajkit/control/controller.hpp"
#include "trajkit/core/types.hpp"

namespace trajkit {

class SignalRecorder final : public Controller {
 public:
  explicit SignalRecorder(Controller& inner) : inner_(inner) {}
  void reset() override {
    inner_.reset();
    rows_.clear();
  }
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override {
    inner_.compute(t, q, qd, tau);
    inner_.signals(buf_);
    rows_.push_back(buf_);
  }
  /// One row per compute() call since the last reset(), in call order.
  const std::vector<VecX>& rows() const { return rows_; }

 private:
  Controller& inner_;
  VecX buf_;
  std::vector<VecX> rows_;
};

}  // namespace trajkit

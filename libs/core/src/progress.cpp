#include "trajkit/core/progress.hpp"

#include <algorithm>
#include <atomic>

namespace trajkit {
namespace {
std::atomic<double> progress{-1.0};
}  // namespace

void reportProgress(double fraction) {
  if (!(fraction >= 0)) fraction = 0;  // NaN too
  progress.store(std::min(fraction, 1.0), std::memory_order_relaxed);
}

double currentProgress() { return progress.load(std::memory_order_relaxed); }

void resetProgress() { progress.store(-1.0, std::memory_order_relaxed); }

}  // namespace trajkit

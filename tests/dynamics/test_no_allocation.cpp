// The workspace overloads of the hot-path functions do not touch the heap once the workspace
// and the outputs are sized. malloc is interposed (glibc) to count allocations in this binary.
#include <dlfcn.h>

#include <atomic>
#include <cstdlib>

#include "fixtures.hpp"

extern "C" void* __libc_malloc(std::size_t);
static std::atomic<long> g_allocations{0};
static std::atomic<bool> g_counting{false};

extern "C" void* malloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}

namespace trajkit::test {

TEST(NoAllocation, WorkspaceOverloads) {
  const Robot r = puma560();
  std::mt19937 rng(5000);
  const VecX q = randomVector(rng, 6, kPi), qd = randomVector(rng, 6, 2), qdd = randomVector(rng, 6, 3);
  DynamicsWorkspace ws(r);
  VecX tau(6), g(6), h(6), out(6);
  MatX H(6, 6), C(6, 6);
  rnea(r, q, qd, qdd, ws, tau);  // warm-up: fills the joint-constant cache
  // The counter works:
  g_counting = true;
  void* probe = std::malloc(16);
  g_counting = false;
  std::free(probe);
  ASSERT_EQ(g_allocations.exchange(0), 1);

  g_counting = true;
  for (int k = 0; k < 10; ++k) {
    rnea(r, q, qd, qdd, ws, tau);
    crba(r, q, ws, H);
    nonLinearEffects(r, q, qd, ws, h);
    computeGravity(r, q, ws, g);
    forwardDynamics(r, q, qd, tau, ws, out);
    computeCoriolisMatrix(r, q, qd, ws, C);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(near(out, qdd, 1e-10));
}

}  // namespace trajkit::test

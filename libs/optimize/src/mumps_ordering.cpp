// Ipopt 3.11.9 hands MUMPS ICNTL(6), (7) and (8) (mumps_permuting_scaling, mumps_pivot_order,
// mumps_scaling) but not ICNTL(12), the ordering strategy for symmetric indefinite matrices, and
// MUMPS 5.5's automatic choice there is the usual ordering of the graph. On a collocation KKT
// system that ordering (AMF, which MUMPS picks for it) eliminates the defect rows — zero diagonal,
// degree 4 — before their variables, so their pivots are delayed: at §O8.1 C1, N = 100 (4207 rows),
// 1412 delayed pivots, 172k factor entries against the analysis' 90k, 5.6 Mflop per factorization.
// The compressed ordering (ICNTL(12) = 2) pairs rows with variables by the matching of ICNTL(6)
// and orders the 2×2 blocks: 535 delayed pivots, 135k entries, 3.0 Mflop, and factorizations and
// solves ~35 % / ~25 % cheaper for the same iterations [measured here, 2026-12-21].
//
// Ipopt calls dmumps_c through the dynamic linker; this definition, linked into the executable,
// comes first, sets ICNTL(12) at the analysis (job 1) when a CompressedOrderingScope is alive in
// the calling thread, and forwards every call to the library's dmumps_c (RTLD_NEXT).
#include "mumps_ordering.hpp"

#include <dlfcn.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>

#include "dmumps_c.h"

namespace trajkit::optimize {
namespace {
thread_local bool compressed = false;
std::atomic<long> compressedAnalyses{0};
}  // namespace

CompressedOrderingScope::CompressedOrderingScope() : previous_(compressed) { compressed = true; }
CompressedOrderingScope::~CompressedOrderingScope() { compressed = previous_; }
long CompressedOrderingScope::analyses() { return compressedAnalyses.load(); }

}  // namespace trajkit::optimize

// Default visibility: the dynamic linker must see this definition even under -fvisibility=hidden
// (tests/optimize/test_mumps_ordering.cpp fails when the hook is not reached).
extern "C" __attribute__((visibility("default"))) void dmumps_c(DMUMPS_STRUC_C* id) {
  using Fn = void (*)(DMUMPS_STRUC_C*);
  static const Fn next = reinterpret_cast<Fn>(dlsym(RTLD_NEXT, "dmumps_c"));
  if (!next) {
    std::fputs("trajkit: dmumps_c not found behind the MUMPS ordering hook\n", stderr);
    std::abort();
  }
  constexpr int kJobAnalysis = 1;
  // ICNTL(6) is icntl[5], ICNTL(12) icntl[11] (C arrays from 0).
  if (id->job == kJobAnalysis && trajkit::optimize::compressed && id->icntl[5] != 0) {
    id->icntl[11] = 2;
    ++trajkit::optimize::compressedAnalyses;
  }
  next(id);
}

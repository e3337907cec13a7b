#pragma once
// MUMPS's compressed ordering for the collocation KKT systems (see mumps_ordering.cpp).

namespace trajkit::optimize {

/// While an instance lives, MUMPS analyses started in this thread use the ordering on the
/// compressed graph (ICNTL(12) = 2) when a maximum-weight matching is on (ICNTL(6) ≠ 0, Ipopt's
/// mumps_permuting_scaling); otherwise MUMPS's own default. The flag is thread-local (Ipopt calls
/// MUMPS in the solving thread); without effect where MUMPS is not reached through the dynamic
/// linker (a static Ipopt).
class CompressedOrderingScope {
 public:
  CompressedOrderingScope();
  ~CompressedOrderingScope();
  CompressedOrderingScope(const CompressedOrderingScope&) = delete;
  CompressedOrderingScope& operator=(const CompressedOrderingScope&) = delete;

  /// MUMPS analyses given the compressed ordering so far, in this process (for the tests).
  static long analyses();

 private:
  bool previous_;
};

}  // namespace trajkit::optimize

// MUMPS's compressed ordering for collocation with a time objective (mumps_ordering.cpp,
// trajectory_optimizer.cpp): taken by default, off with mumps_permuting_scaling 0 from the
// options, and the same optimum either way (R-D1: T = 2N/√(N² − 2), trapezoidal).
#include <gtest/gtest.h>

#include <cmath>

#include "collocation_fixtures.hpp"
#include "mumps_ordering.hpp"

namespace trajkit::optimize {
namespace {

using testing::doubleIntegrator;
using testing::restToRest;
using testing::vec1;

struct OrderingRun {
  double T = 0;
  long analyses = 0;  ///< compressed-ordering analyses during the solve
};

OrderingRun minimumTime(const Robot& robot, double time_weight, const SolverOptions& options) {
  CollocationProblem p = restToRest(robot, vec1(0), vec1(1));
  p.limits.tau_max = vec1(1), p.limits.tau_min = vec1(-1);
  p.objective.time = time_weight;
  if (time_weight == 0) p.objective.energy = 1, p.time.fixed = true, p.time.T = 3;
  p.intervals = 20;
  const long before = CompressedOrderingScope::analyses();
  const CollocationResult r = solveTrajectory(p, options, straight(p));
  EXPECT_EQ(r.summary.status, Status::Optimal) << r.summary.message;
  return {r.duration, CompressedOrderingScope::analyses() - before};
}

TEST(MumpsOrdering, CompressedByDefaultWithTimeObjectiveAndOverridable) {
  const Robot robot = doubleIntegrator();
  const double exact = 2.0 * 20 / std::sqrt(20.0 * 20 - 2);
  const OrderingRun compressed = minimumTime(robot, 1, SolverOptions{});
  EXPECT_EQ(compressed.analyses, 1);  // one analysis per solve (the structure is fixed)
  EXPECT_NEAR(compressed.T, exact, 1e-7 * exact);

  SolverOptions usual;
  usual.extra["mumps_permuting_scaling"] = 0;  // as solver.options in a problem file
  const OrderingRun plain = minimumTime(robot, 1, usual);
  EXPECT_EQ(plain.analyses, 0);
  EXPECT_NEAR(plain.T, exact, 1e-7 * exact);
}

TEST(MumpsOrdering, NotWithoutTimeObjective) {  // minimum energy, fixed T: exact Hessian, usual ordering
  const Robot robot = doubleIntegrator();
  EXPECT_EQ(minimumTime(robot, 0, SolverOptions{}).analyses, 0);
}

}  // namespace
}  // namespace trajkit::optimize

// Pre-solve checks (spec/70 §O3.2, §O5.3) and the Hollerbach time scaling (T-O18).
#include <gtest/gtest.h>

#include <cmath>

#include "collocation_fixtures.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/rnea.hpp"

namespace trajkit::optimize {
namespace {

using testing::doubleIntegrator;
using testing::pendulum;
using testing::restToRest;
using testing::vec1;

std::string keyOfError(const CollocationProblem& p) {
  try {
    checkWellPosed(p);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    return e.where().key;
  }
  return "";
}

TEST(WellPosed, RejectsIllPosedObjectivesAndInfeasibleStates) {
  const Robot di = doubleIntegrator();
  CollocationProblem p = restToRest(di, vec1(0), vec1(1));
  EXPECT_EQ(keyOfError(p), "objective.time");  // min time, no limit on the moving joint
  p.time.T_min = 0.5;
  EXPECT_EQ(keyOfError(p), "");  // a lower bound on T makes it well posed
  p = restToRest(di, vec1(0), vec1(1));
  p.objective.time = 0, p.objective.energy = 1;
  EXPECT_EQ(keyOfError(p), "time.mode");  // free T, energy only: T → ∞
  p.time.T_max = 5, p.time.T_max_given = true;
  const std::vector<std::string> w = checkWellPosed(p);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("T = T_max"), std::string::npos);
  p = restToRest(di, vec1(0), vec1(1));
  p.objective.time = 0;
  EXPECT_EQ(keyOfError(p), "objective");  // no positive weight
  p = restToRest(di, vec1(0), vec1(1));
  p.limits.qd_max = vec1(1), p.limits.qdd_max = vec1(1);
  p.goal.qd = vec1(2);
  EXPECT_EQ(keyOfError(p), "goal.qd");  // boundary velocity above its limit
  p.goal.qd = vec1(0);
  p.time.fixed = true, p.time.T = 1.5;  // T_kin = 2√(1/1) = 2 s
  EXPECT_EQ(keyOfError(p), "time.T");
  EXPECT_DOUBLE_EQ(kinematicMinimumTime(p), 2.0);
  p.time.T = 2.5;
  Via v;
  v.q = vec1(0.5), v.time = 3.0;
  p.vias = {v};
  EXPECT_EQ(keyOfError(p), "vias[0].time");
  p.limits.q_max = vec1(0.9);
  EXPECT_EQ(keyOfError(p), "goal.q");  // goal outside the joint limits
  p = restToRest(di, vec1(0), vec1(1));
  p.limits.tau_max = vec1(-1);
  EXPECT_EQ(keyOfError(p), "limits.tau_max");  // wrong sign
  p = restToRest(di, vec1(0), vec1(1));
  p.limits.qd_max = vec1(-2);
  EXPECT_EQ(keyOfError(p), "limits.qd_max");
  p.limits.qd_max = VecX::Constant(2, 1.0);
  EXPECT_EQ(keyOfError(p), "limits.qd_max");  // wrong length
}

TEST(WellPosed, StaticGravityBeyondTheTorqueLimitAtARestState) {  // §O5.3 item 1
  const Robot pend = pendulum();
  CollocationProblem p = restToRest(pend, vec1(0), vec1(-std::acos(-1.0) / 2));
  p.limits.tau_max = vec1(4), p.limits.tau_min = vec1(-4);  // holding q = 0 needs 4.905 N·m
  EXPECT_EQ(keyOfError(p), "start.q");
}

TEST(InitialGuess, HollerbachScaleHalvesThePeakDynamicTorque) {  // T-O18
  const Robot di = doubleIntegrator();
  CollocationProblem p = restToRest(di, vec1(0), vec1(1));
  p.limits.tau_max = vec1(1), p.limits.tau_min = vec1(-1);
  InitialGuess g = straight(p);  // no q̇/q̈ limits: T = 1 s, peak q̈ = 10/√3 at σ = ½ ± 1/(2√3)
  g = withDuration(g, std::sqrt(10 / std::sqrt(3.0) / 4));  // peak dynamic torque 4× the margin
  const double c = hollerbachScale(di, DynamicsOptions{}, g, p.limits);
  EXPECT_NEAR(c, 2.0, 1e-4);  // the samples straddle the exact peak
  const InitialGuess s = scaleTime(g, c);
  double peak = 0;
  for (int k = 0; k < static_cast<int>(s.t.size()); ++k) {
    const VecX tau = rnea(di, VecX(s.q.row(k).transpose()), VecX(s.qd.row(k).transpose()), VecX(s.qdd.row(k).transpose()));
    peak = std::max(peak, std::abs(tau[0]) / 1.0);
  }
  EXPECT_NEAR(peak, 1.0, 1e-12);
  EXPECT_NEAR(s.duration(), c * g.duration(), 1e-12);
  // Gravity beyond the limit is static infeasibility, not a scale.
  const Robot pend = pendulum();
  CollocationProblem q = restToRest(pend, vec1(0), vec1(0.1));
  q.limits.tau_max = vec1(4), q.limits.tau_min = vec1(-4);
  EXPECT_THROW(hollerbachScale(pend, DynamicsOptions{}, straight(q), q.limits), Error);
}

}  // namespace
}  // namespace trajkit::optimize

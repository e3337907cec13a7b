// spec/90 §9 C: the excitation criterion, its gradient, feasibility scaling and the optimiser.
#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/identify/excitation.hpp"
#include "trajkit/identify/random.hpp"

namespace trajkit::identify {
namespace {

struct ExcitationCase {
  Model model;
  BaseParameterMap base;
  ExcitationOptions options;
};

ExcitationCase twoR() {
  ExcitationCase s{makeModel(test::robotFile("planar2r_ident")), {}, {}};
  s.base = computeBaseParameters(s.model);
  s.options.limits = limitsFromRobot(s.model.robot);
  s.options.limits.qMargin = 0;
  s.options.constraintSamples = 400;
  return s;
}

ExcitationCase puma() {
  ExcitationCase s{makeModel(test::robotFile("puma560_ident")), {}, {}};
  s.base = computeBaseParameters(s.model);
  s.options.limits = limitsFromRobot(s.model.robot);
  return s;
}

TEST(Excitation, CriterionReferenceValues) {  // §4.4, §7.5, §7.6 (tanh Coulomb, 200 samples)
  const ExcitationCase s = twoR();
  double cond = 0;
  excitationCriterion(s.model, s.base, test::heldOut2R().pack(), s.options, nullptr, &cond);
  EXPECT_NEAR(cond, 77.37, 0.005);
  excitationCriterion(s.model, s.base, test::excitation2R().pack(), s.options, nullptr, &cond);
  EXPECT_NEAR(cond, 17.82, 0.05);
  const ExcitationCase p = puma();
  VecX x(66);
  const VecX qmid = (VecX(6) << 0, 90, -90, 30, 0, 0).finished() * M_PI / 180;
  x.head(6) = qmid;
  SplitMix64 rng(2024);
  for (int i = 6; i < 66; ++i) x[i] = 0.2 * rng.uniform() - 0.1;
  EXPECT_NEAR(x[6], 0.024553107329, 1e-12);
  excitationCriterion(p.model, p.base, x, p.options, nullptr, &cond);
  EXPECT_NEAR(cond / 14782, 1, 1e-4);
}

TEST(Excitation, GradientMatchesCentralDifferencesForEveryCriterion) {  // §9 C.14
  ExcitationCase s = twoR();
  // A wider tanh band than the default 0.01 rad/s: with it central differences of step 1e-6 are
  // accurate at every grid sample (the formula does not depend on v_s).
  s.options.vs = 0.2;
  const VecX x = test::excitation2R().pack();
  for (ExcitationCriterion c : {ExcitationCriterion::Cond, ExcitationCriterion::CondSigma, ExcitationCriterion::Birdy,
                                ExcitationCriterion::LogDet}) {
    s.options.criterion = c;
    VecX g;
    excitationCriterion(s.model, s.base, x, s.options, &g);
    for (int i = 0; i < x.size(); ++i) {
      VecX a = x, b = x;
      a[i] += 1e-6;
      b[i] -= 1e-6;
      const double fd = (excitationCriterion(s.model, s.base, a, s.options) - excitationCriterion(s.model, s.base, b, s.options)) / 2e-6;
      EXPECT_NEAR(g[i], fd, 1e-5 * std::max(1.0, g.cwiseAbs().maxCoeff())) << criterionName(c) << " " << i;
    }
  }
  s.options.criterion = ExcitationCriterion::Birdy;
  double cond = 0, smin = 0;
  const double J = excitationCriterion(s.model, s.base, x, s.options, nullptr, &cond, &smin);
  EXPECT_NEAR(J, cond * cond + 100 / smin, 1e-9 * J);
}

TEST(Excitation, FeasibilityScaling) {  // §9 C.15
  const ExcitationCase s = twoR();
  VecX x = test::heldOut2R().pack();
  x.tail(20) *= 3;  // far outside the velocity limits
  const double k = feasibilityScale(s.model, x, s.options);
  EXPECT_LT(k, 1);
  VecX scaled = x;
  scaled.tail(20) *= k;
  // after scaling, the largest violation over the grid is at round-off level
  FourierExcitation f = FourierExcitation::unpack(scaled, 2, 5, 10);
  double worst = -1;
  VecX q, qd, qdd;
  for (int i = 0; i < 400; ++i) {
    f.eval(i * 10.0 / 400, q, qd, qdd);
    worst = std::max({worst, q.cwiseAbs().maxCoeff() - 2, qd.cwiseAbs().maxCoeff() - 2, qdd.cwiseAbs().maxCoeff() - 6});
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_GT(worst, -1e-9);  // one constraint is active
  EXPECT_NEAR(feasibilityScale(s.model, scaled, s.options), 1.0, 1e-12);  // a feasible x stays as it is
  VecX out = x;
  out[1] = 2.5;  // q0 of joint 2 outside [−2, 2]
  try {
    feasibilityScale(s.model, out, s.options);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("joint 2"), std::string::npos) << e.what();
  }
}

/// Largest excess of |q| - 2, |q̇| - 2, |q̈| - 6 (the 2R limits) over a grid of K points.
double worstExcess2R(const FourierExcitation& f, int K) {
  double worst = -1e300;
  VecX q, qd, qdd;
  for (int i = 0; i < K; ++i) {
    f.eval(i * f.period / K, q, qd, qdd);
    worst = std::max({worst, q.cwiseAbs().maxCoeff() - 2, qd.cwiseAbs().maxCoeff() - 2, qdd.cwiseAbs().maxCoeff() - 6});
  }
  return worst;
}

TEST(Excitation, TwoRIpoptFromTheHandChosenStartAndASeededOne) {  // §9 C.16
  ExcitationCase s = twoR();
  s.options.constraintSamples = 400;  // feasible on the 400-point grid (§9 C.16)
  s.options.x0 = test::heldOut2R();
  s.options.starts = 2;    // start 0: x0; start 1: SplitMix64(seed + 1)
  s.options.seed = 2025;
  s.options.maxIterations = 60;
  const ExcitationResult r = optimizeExcitation(s.model, s.base, s.options);
  EXPECT_NEAR(r.initialCond, 77.37, 0.005);  // x0 is feasible: the scaling leaves it as it is
  ASSERT_EQ(r.starts.size(), 2u);
  for (const ExcitationStart& st : r.starts) {
    EXPECT_TRUE(st.feasible);
    EXPECT_LT(st.value, st.initialValue);
    EXPECT_FALSE(st.message.empty());
    std::cout << "[ excitation ] 2R start cond " << st.initialValue << " -> " << st.value << " in " << st.iterations
              << " Ipopt iterations (" << st.status << ")\n";
  }
  // Measured: x0 stalls near 22 (its local optimum is 20.25 after 700 iterations, a kink of
  // σ_min); the seeded start passes 20 after 40 iterations.
  EXPECT_LE(r.cond, 20) << "reference 17.82";
  EXPECT_EQ(r.bestStart, 1);
  EXPECT_NEAR(r.value, r.cond, 1e-12);
  EXPECT_LE(r.maxViolation, 1e-9);
  EXPECT_LE(worstExcess2R(r.best, 400), 1e-9);  // on the constraint grid
  EXPECT_NEAR(std::max(0.0, worstExcess2R(r.best, 3200)), r.maxViolationBetween, 1e-12);  // and between its samples
  std::cout << "[ excitation ] limits exceeded between the 400 samples by " << r.maxViolationBetween << "\n";
}

TEST(Excitation, TwoRStartAtRest) {  // §9 C.16, §4.2 optional equalities
  ExcitationCase s = twoR();
  s.options.constraintSamples = 200;
  s.options.x0 = test::heldOut2R();
  s.options.starts = 1;
  s.options.startAtRest = true;
  s.options.maxIterations = 30;
  const ExcitationResult rest = optimizeExcitation(s.model, s.base, s.options);
  VecX q, qd, qdd;
  rest.best.eval(0, q, qd, qdd);
  EXPECT_LT(qd.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(qdd.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE(rest.maxViolation, 1e-9);
  EXPECT_LT(rest.cond, rest.starts[0].initialValue);
}

TEST(Excitation, TwoRTorqueLimitsAsNonlinearRows) {  // §4.2 optional torque rows
  ExcitationCase s = twoR();
  s.options.constraintSamples = 200;
  s.options.x0 = test::heldOut2R();
  s.options.starts = 1;
  s.options.maxIterations = 15;
  s.options.limits.tauMax = (VecX(2) << 25.0, 6.0).finished();
  const SampleSet x0 = test::heldOut2R().sample(20, 1);  // 200 samples
  const MatX tau0 = torquesOf(s.model, standardFromRobot(s.model), x0.q, x0.qd, x0.qdd);
  EXPECT_GT(tau0.col(0).cwiseAbs().maxCoeff(), 28);  // the start violates the joint-1 limit
  const ExcitationResult r = optimizeExcitation(s.model, s.base, s.options);
  ASSERT_TRUE(r.maxAbsTau.has_value());
  EXPECT_TRUE(r.starts[0].feasible) << r.starts[0].status << ": " << r.starts[0].message;
  EXPECT_LE((*r.maxAbsTau - *s.options.limits.tauMax).maxCoeff(), 1e-6);
  EXPECT_LE(r.maxViolation, 1e-6);
  std::cout << "[ excitation ] 2R with torque rows: cond " << r.starts[0].initialValue << " -> " << r.cond << ", max |tau| "
            << r.maxAbsTau->transpose() << "\n";
}

TEST(Excitation, PumaIpoptFromTheSeededStart) {  // §9 C.17 at CI size
  ExcitationCase p = puma();
  p.options.constraintSamples = 200;  // 40 N_h; see README: 400 makes each Ipopt iteration ~8x dearer
  p.options.starts = 1;
  p.options.maxIterations = 15;
  const ExcitationResult r = optimizeExcitation(p.model, p.base, p.options);
  EXPECT_NEAR(r.initialCond / 14782, 1, 1e-4);  // the §7.6 start is feasible
  EXPECT_LE(r.cond, 100) << "reference 32.15 after 300 SLSQP iterations";
  EXPECT_TRUE(r.starts[0].feasible);
  EXPECT_LE(r.maxViolation, 1e-9);
  std::cout << "[ excitation ] PUMA cond " << r.initialCond << " -> " << r.cond << " in " << r.starts[0].iterations
            << " Ipopt iterations (" << r.starts[0].status << ")\n";
}

}  // namespace
}  // namespace trajkit::identify

// Randomised property tests at scale: each solver on ≥ 10⁴ random problems against the
// invariants of its spec. Every test prints its count and worst residuals ("stress: ...").
//  * dynamics (spec/20): random physical chains (1–7 joints, revolute/prismatic, random DH,
//    point-mass bodies, random drives with friction): FD(RNEA(q̈)) = q̈; CRBA's H with
//    h = RNEA(q, q̇, 0) reproduces τ = H q̈ + h (3.131); the recursive Lagrange algorithm (§3.3)
//    gives the same H and h; H is symmetric positive definite.
//  * kinematics (spec/10): FK∘IK on the analytic families (every solution reproduces T, and the
//    solution on q's branch, indicators(q), is q mod 2π away from singular poses); the numeric
//    solver on random chains of all four joint types from a seed near q.
//  * joint planner (spec/30 §S5, §S10): random via points, limits, exact points and blends: the
//    limits hold (analytic maxima and every sample), the plan stops at rest on the last point,
//    q and q̇ are continuous across every switch of the pieces, q̈ too for quartic blends, and
//    the sampled continuity report stays within what a continuous q̇ can show.
//  * Riccati (spec/50): random stabilisable (A, B) with Q ≻ 0, R ≻ 0: CARE and DARE residuals,
//    stable closed loops, P symmetric positive semi-definite, and the two DARE methods
//    (doubling, Schur) agree.
//  * pole placement (spec/50 §D): random controllable (A, B), random real and complex poles:
//    the robust (KNV) and the Luenberger methods both place them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <Eigen/Eigenvalues>

#include "dynamics/fixtures.hpp"
#include "kinematics/kin_test_robots.hpp"
#include "trajkit/control/pole_placement.hpp"
#include "trajkit/control/riccati.hpp"
#include "trajkit/core/angle.hpp"
#include "trajkit/dynamics/lagrange.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/kinematics/inverse.hpp"
#include "trajkit/planning/continuity.hpp"
#include "trajkit/planning/joint_planner.hpp"
#include "trajkit/planning/sampling.hpp"

using namespace trajkit;

namespace {

constexpr int kCases = 10000;

double uniform(std::mt19937& g, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); }
int uniformInt(std::mt19937& g, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(g); }

VecX randomVec(std::mt19937& g, int n, double lo, double hi) {
  VecX v(n);
  for (int i = 0; i < n; ++i) v[i] = uniform(g, lo, hi);
  return v;
}

control::Mat gaussian(std::mt19937& g, int r, int c) {
  std::normal_distribution<double> d(0.0, 1.0);
  control::Mat X(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) X(i, j) = d(g);
  return X;
}

double poseError(const Frame& a, const Frame& b) { return (a.p - b.p).norm() + (a.R - b.R).norm(); }

}  // namespace

TEST(Stress, DynamicsRoundTripsOnRandomChains) {
  std::mt19937 g(20261221);
  double worstFd = 0, worstH = 0, worstLagrangeH = 0, worstLagrangeh = 0, worstSymmetry = 0;
  int cases = 0, notPositive = 0;
  for (; cases < kCases; ++cases) {
    const int n = uniformInt(g, 1, 7);
    const Robot r = test::randomChain(static_cast<unsigned>(g()), n);
    const VecX q = randomVec(g, n, -M_PI, M_PI), qd = randomVec(g, n, -2, 2), qdd = randomVec(g, n, -5, 5);
    const VecX tau = rnea(r, q, qd, qdd);
    const VecX back = forwardDynamics(r, q, qd, tau);
    worstFd = std::max(worstFd, (back - qdd).norm() / (1 + qdd.norm()));
    const MatX H = crba(r, q);
    const VecX h = rnea(r, q, qd, VecX(VecX::Zero(n)));
    worstH = std::max(worstH, (H * qdd + h - tau).norm() / (1 + tau.norm()));
    worstSymmetry = std::max(worstSymmetry, (H - H.transpose()).norm() / H.norm());
    if (Eigen::SelfAdjointEigenSolver<MatX>(H).eigenvalues().minCoeff() <= 0) ++notPositive;
    const JointSpaceModel L = recursiveLagrange(r, q, qd);
    worstLagrangeH = std::max(worstLagrangeH, (L.H - H).norm() / (1 + H.norm()));
    worstLagrangeh = std::max(worstLagrangeh, (L.h - h).norm() / (1 + h.norm()));
  }
  std::printf("stress: dynamics, %d random chains: max |FD(RNEA(qdd)) - qdd|/(1+|qdd|) = %.3g, "
              "max |H qdd + h - tau|/(1+|tau|) = %.3g, max |H_Lagrange - H_CRBA|/(1+|H|) = %.3g, "
              "max |h_Lagrange - h_RNEA|/(1+|h|) = %.3g, max |H - H^T|/|H| = %.3g, H not positive definite: %d\n",
              cases, worstFd, worstH, worstLagrangeH, worstLagrangeh, worstSymmetry, notPositive);
  EXPECT_LT(worstFd, 1e-9);
  EXPECT_LT(worstH, 1e-12);
  EXPECT_LT(worstLagrangeH, 1e-12);
  EXPECT_LT(worstLagrangeh, 1e-12);
  EXPECT_EQ(notPositive, 0);
}

TEST(Stress, ForwardThenInverseGeometryOnTheAnalyticFamilies) {
  std::mt19937 g(11);
  std::vector<Robot> robots;
  for (const char* name : {"puma560", "puma_book", "elbow", "stanford", "scara"}) robots.push_back(loadRobot(name));
  double worstResidual = 0, worstMatch = 0;
  int cases = 0, unreachable = 0, singular = 0, noMatch = 0;
  for (; cases < kCases; ++cases) {
    const Robot& r = robots[static_cast<std::size_t>(cases) % robots.size()];
    const int n = r.dof();
    VecX q(n);
    for (int i = 0; i < n; ++i) {
      const JointLimits& l = r.joints[static_cast<std::size_t>(i)].limits;
      const bool rev = r.joints[static_cast<std::size_t>(i)].revolute();
      q[i] = uniform(g, std::isfinite(l.q_min) ? l.q_min : (rev ? -M_PI : -1.0), std::isfinite(l.q_max) ? l.q_max : (rev ? M_PI : 1.0));
    }
    const Frame T = forwardKinematics(r, q);
    const IkResult ik = inverseGeometry(r, T);
    if (ik.solutions.empty()) {
      ++unreachable;
      continue;
    }
    for (const IkSolution& s : ik.solutions) worstResidual = std::max(worstResidual, poseError(forwardKinematics(r, s.q), T));
    if (ik.status == IkStatus::Singular) {
      ++singular;
      continue;
    }
    const std::string branch = indicators(r, q);
    double match = INFINITY;
    for (const IkSolution& s : ik.solutions) {
      if (s.branch != branch) continue;
      double d = 0;
      for (int i = 0; i < n; ++i)
        d = std::max(d, std::abs(r.joints[static_cast<std::size_t>(i)].revolute() ? angleDiff(s.q[i], q[i]) : s.q[i] - q[i]));
      match = std::min(match, d);
    }
    if (!(match < 1e-6)) ++noMatch;
    else worstMatch = std::max(worstMatch, match);
  }
  std::printf("stress: FK∘IK, %d random poses of %zu analytic-family robots: %d unreachable, %d singular, %d without "
              "q on its branch; max FK residual of a solution %.3g, max |q_branch - q| %.3g\n",
              cases, robots.size(), unreachable, singular, noMatch, worstResidual, worstMatch);
  EXPECT_LT(worstResidual, 1e-9);
  EXPECT_EQ(unreachable, 0);
  EXPECT_EQ(noMatch, 0);
  EXPECT_LT(worstMatch, 1e-6);
}

TEST(Stress, NumericInverseGeometryOnRandomChains) {
  std::mt19937 g(12);
  double worstResidual = 0;
  int cases = 0, notConverged = 0;
  for (; cases < kCases; ++cases) {
    const Robot r = kintest::randomChain(g, 6);
    const VecX q = randomVec(g, 6, -2, 2);
    const Frame T = forwardKinematics(r, q);
    InverseGeometryOptions o;
    o.force_numeric = true;
    o.seed = q + randomVec(g, 6, -0.1, 0.1);
    const IkResult ik = inverseGeometry(r, T, o);
    if (ik.solutions.empty() || ik.status == IkStatus::NotConverged || ik.status == IkStatus::Unreachable) {
      ++notConverged;
      continue;
    }
    worstResidual = std::max(worstResidual, poseError(forwardKinematics(r, ik.solutions[0].q), T));
  }
  std::printf("stress: numeric IK, %d random 6-joint chains (seed within 0.1 of q): %d not converged, max FK residual %.3g\n",
              cases, notConverged, worstResidual);
  EXPECT_LT(worstResidual, 1e-8);
  EXPECT_LE(notConverged, cases / 1000);
}

TEST(Stress, JointPlannerLimitsRestAndContinuity) {
  std::mt19937 g(3);
  double worstLimit = 0, worstSampledLimit = 0, worstFinal = 0, worstPosStep = 0, worstVelStep = 0, worstQuarticAccStep = 0,
         worstSampledVelJump = 0;
  int cases = 0, quartic = 0, switches = 0;
  for (; cases < kCases; ++cases) {
    JointPlannerInput in;
    const int n = uniformInt(g, 1, 6);
    in.q_start = randomVec(g, n, -2, 2);
    const int vias = uniformInt(g, 1, 5);
    for (int k = 0; k < vias; ++k) {
      JointViaPoint v;
      v.q = randomVec(g, n, -2, 2);
      v.exact = uniform(g, 0, 1) < 0.2;
      in.via.push_back(v);
    }
    in.qd_max = randomVec(g, n, 0.2, 3);
    in.qdd_max = randomVec(g, n, 0.5, 10);
    in.blend = uniform(g, 0, 1) < 0.5 ? BlendKind::Parabolic : BlendKind::Quartic;
    const JointPlan p = planJoint(in);
    for (int i = 0; i < n; ++i) {
      worstLimit = std::max(worstLimit, p.max_velocity[i] / in.qd_max[i] - 1);
      worstLimit = std::max(worstLimit, p.max_acceleration[i] / in.qdd_max[i] - 1);
    }
    const JointState end = p.trajectory.state(p.duration);
    worstFinal = std::max(worstFinal, (end.q - in.via.back().q).norm() + end.qd.norm() +
                                          (in.blend == BlendKind::Quartic ? end.qdd.norm() : 0.0));
    // Continuity where the pieces meet (§S10): every unit switches at its start (relative −τ)
    // and at the blend end (+τ). Across t ± ε, q may change by 2ε·q̇max, q̇ by 2ε·q̈max; q̈
    // (quartic) by 2ε·jerk, jerk ≤ 3·q̈max/τ for the quartic of (4.40) — far below 1e-6·q̈max.
    const double eps = 1e-9;
    const VecX vScale = in.qd_max, aScale = in.qdd_max;
    for (double s0 : p.segment_starts) {
      for (double ts : {s0, s0 + 2 * p.tau}) {
        if (ts - eps <= 0 || ts + eps >= p.duration) continue;
        ++switches;
        const JointState a = p.trajectory.state(ts - eps), b = p.trajectory.state(ts + eps);
        for (int i = 0; i < n; ++i) {
          worstPosStep = std::max(worstPosStep, std::abs(b.q[i] - a.q[i]) / (2 * eps * vScale[i]));
          worstVelStep = std::max(worstVelStep, std::abs(b.qd[i] - a.qd[i]) / (2 * eps * aScale[i]));
          if (in.blend == BlendKind::Quartic)
            worstQuarticAccStep = std::max(worstQuarticAccStep, std::abs(b.qdd[i] - a.qdd[i]) / aScale[i]);
        }
      }
    }
    if (in.blend == BlendKind::Quartic) ++quartic;
    // The sampled report (what result.json shows): for a continuous q̇ with |q̈| ≤ q̈max its
    // unexplained velocity jump is below 2·Δt·q̈max (q̈ may turn inside an interval).
    const double dt = std::max(0.01, p.duration / 200);
    const SampledTrajectory s = sampleFixedRate(stateFunction(p.trajectory), n, 0.0, p.duration, dt);
    for (int i = 0; i < n; ++i) {
      worstSampledLimit = std::max(worstSampledLimit, s.qd.col(i).cwiseAbs().maxCoeff() / in.qd_max[i] - 1);
      worstSampledLimit = std::max(worstSampledLimit, s.qdd.col(i).cwiseAbs().maxCoeff() / in.qdd_max[i] - 1);
    }
    const ContinuityReport c = continuityReport(s.t, s.q, s.qd, s.qdd, {ContinuityGuarantee{}});
    worstSampledVelJump = std::max(worstSampledVelJump, c.velocity.max_jump / (dt * in.qdd_max.maxCoeff()));
  }
  std::printf("stress: plan.joint, %d random plans (%d quartic), %d piece switches: max limit excess (analytic) %.3g, "
              "(samples) %.3g; max final |q - q_N| + |qd| (+ |qdd|) %.3g; across a switch: max |dq|/(2 eps qd_max) %.3g, "
              "max |dqd|/(2 eps qdd_max) %.3g, quartic max |dqdd|/qdd_max %.3g; sampled report: max velocity jump / "
              "(dt qdd_max) %.3g\n",
              cases, quartic, switches, worstLimit, worstSampledLimit, worstFinal, worstPosStep, worstVelStep,
              worstQuarticAccStep, worstSampledVelJump);
  EXPECT_LT(worstLimit, 1e-9);
  EXPECT_LT(worstSampledLimit, 1e-9);
  EXPECT_LT(worstFinal, 1e-9);
  EXPECT_LT(worstPosStep, 1 + 1e-3);
  EXPECT_LT(worstVelStep, 1 + 1e-3);
  EXPECT_LT(worstQuarticAccStep, 1e-6);
  EXPECT_LT(worstSampledVelJump, 2.0);
}

TEST(Stress, RiccatiOnRandomStabilisableSystems) {
  using namespace control;
  std::mt19937 g(5);
  double worstCare = 0, worstDare = 0, worstStable = -INFINITY, worstDiscrete = 0, worstSymmetry = 0, worstPsd = 0,
         worstMethods = 0;
  int cases = 0, refused = 0;
  std::string firstRefusal;
  for (; cases < kCases; ++cases) {
    const int n = uniformInt(g, 1, 6), m = uniformInt(g, 1, 3);
    const Mat A = gaussian(g, n, n), B = gaussian(g, n, m), C = gaussian(g, n, n), D = gaussian(g, m, m);
    const Mat Q = C.transpose() * C + 1e-2 * Mat::Identity(n, n);
    const Mat R = D.transpose() * D + 1e-1 * Mat::Identity(m, m);
    try {
      const RiccatiSolution c = care(A, B, Q, R);
      worstCare = std::max(worstCare, c.summary.relativeResidual);
      worstStable = std::max(worstStable, c.summary.stabilityIndicator);
      worstSymmetry = std::max(worstSymmetry, (c.P - c.P.transpose()).norm() / c.P.norm());
      worstPsd = std::max(worstPsd, -Eigen::SelfAdjointEigenSolver<Mat>(c.P).eigenvalues().minCoeff() / c.P.norm());
      const RiccatiSolution d = dare(A, B, Q, R);  // doubling
      worstDare = std::max(worstDare, d.summary.relativeResidual);
      worstDiscrete = std::max(worstDiscrete, d.summary.stabilityIndicator);
      RiccatiOptions schur;
      schur.method = RiccatiMethod::Schur;
      const RiccatiSolution ds = dare(A, B, Q, R, Mat(), schur);
      worstMethods = std::max(worstMethods, (ds.P - d.P).norm() / d.P.norm());
    } catch (const Error& e) {
      // The solvers verify their answer (relative residual ≤ 1e-8, stability) and refuse an
      // ill-conditioned case explicitly rather than return it.
      if (refused++ == 0) firstRefusal = e.message();
    }
  }
  std::printf("stress: riccati, %d random systems (%d refused): max CARE relative residual %.3g, max Re λ(A - BK) %.3g, "
              "max |P - P^T|/|P| %.3g, max -λmin(P)/|P| %.3g; max DARE relative residual %.3g, max |λ(A - BK)| %.3g, "
              "max |P_Schur - P_doubling|/|P| %.3g; first refusal: %s\n",
              cases, refused, worstCare, worstStable, worstSymmetry, worstPsd, worstDare, worstDiscrete, worstMethods,
              firstRefusal.c_str());
  EXPECT_LT(worstCare, 1e-8);
  EXPECT_LT(worstDare, 1e-8);
  EXPECT_LT(worstStable, 0.0);
  EXPECT_LT(worstDiscrete, 1.0);
  EXPECT_LT(worstSymmetry, 1e-12);
  EXPECT_LT(worstPsd, 1e-9);
  EXPECT_LT(worstMethods, 1e-6);
  EXPECT_LE(refused, cases / 100);
}

TEST(Stress, PolePlacementOnRandomControllableSystems) {
  using namespace control;
  std::mt19937 g(6);
  double worstRobust = 0, worstLuenberger = 0;
  int cases = 0, refused = 0, robustAbove = 0, luenbergerAbove = 0;
  for (; cases < kCases; ++cases) {
    const int n = uniformInt(g, 1, 6), m = uniformInt(g, 1, std::min(n, 3));
    const Mat A = gaussian(g, n, n), B = gaussian(g, n, m);
    CVec poles(n);
    for (int i = 0; i < n; ++i) {
      if (i + 1 < n && uniform(g, 0, 1) < 0.4) {
        const Complex p(uniform(g, -3, -0.5), uniform(g, 0.1, 2));
        poles[i] = p;
        poles[++i] = std::conj(p);
      } else {
        poles[i] = Complex(uniform(g, -3, -0.5), 0);
      }
    }
    try {
      const double r = placeRobust(A, B, poles).poleError, l = placeLuenberger(A, B, poles).poleError;
      worstRobust = std::max(worstRobust, r);
      worstLuenberger = std::max(worstLuenberger, l);
      robustAbove += r > 1e-6;
      luenbergerAbove += l > 1e-6;
    } catch (const Error&) {
      ++refused;  // (numerically) uncontrollable: refused with the fixed modes named
    }
  }
  // Random systems include nearly uncontrollable ones whose poles are ill-conditioned (the
  // error grows with the eigenvector condition number): the bar is 1e-6 for 99 % of them.
  std::printf("stress: pole placement, %d random systems (%d refused): pole error above 1e-6: robust %d, Luenberger %d; "
              "max pole error robust %.3g, Luenberger %.3g\n",
              cases, refused, robustAbove, luenbergerAbove, worstRobust, worstLuenberger);
  EXPECT_LE(robustAbove, cases / 100);
  EXPECT_LE(luenbergerAbove, cases / 100);
  EXPECT_LE(refused, cases / 100);
}

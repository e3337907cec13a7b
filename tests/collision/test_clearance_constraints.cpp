// Clearance constraints for the optimiser (spec/80 §S10 E: O1–O4): witness-point gradients of
// the signed distance against central differences of the §S2.8 recipe, their structural zeros,
// self pairs and penetrating pairs.
#include <gtest/gtest.h>

#include "collision_fixture.hpp"
#include "trajkit/collision/clearance_constraints.hpp"

namespace trajkit::test {
namespace {

using namespace collision;

int pairIndex(const CollisionWorld& w, const std::string& name) {
  for (int k = 0; k < static_cast<int>(w.pairs().size()); ++k)
    if (w.pairName(k) == name) return k;
  ADD_FAILURE() << "no pair " << name;
  return 0;
}

double distance(const CollisionWorld& w, int pair, const VecX& q) {
  const CheckedPair& c = w.pairs()[static_cast<std::size_t>(pair)];
  return w.signedDistance(c.a, c.b, w.shapePoses(q), kGradientDistanceTolerance).d;
}

/// Central differences of the recipe's d, h = 1e-5 (§S10 O1).
Eigen::RowVectorXd centralDifference(const CollisionWorld& w, int pair, const VecX& q, double h = 1e-5) {
  Eigen::RowVectorXd g(q.size());
  for (int j = 0; j < q.size(); ++j) {
    VecX qp = q, qm = q;
    qp[j] += h, qm[j] -= h;
    g[j] = (distance(w, pair, qp) - distance(w, pair, qm)) / (2 * h);
  }
  return g;
}

optimize::ClearanceSample sampleOf(const CollisionWorld& w, int pair, const VecX& q) {
  const ClearanceConstraints c(w, {pair});
  std::vector<optimize::ClearanceSample> out;
  c.evaluate(q, out);
  EXPECT_EQ(out.size(), 1u);
  return out.at(0);
}

/// §S10 O1: q_goal(A) + (0, −3°, 0, 0, 5°, 0), with q6 = π/2 exactly (the IK value): the
/// 6-decimal 1.570796 tilts the gripper's front edge 3.3e-7 rad off parallel to the target's
/// face, which puts a kink of d (the end of the closest-point segment changes) within the
/// difference step.
VecX nearShelfGoal() {
  const VecX d = (VecX(6) << 0, -3, 0, 0, 5, 0).finished() * deg;
  VecX q = referenceProblem("shelf").goal + d;
  q[5] = M_PI / 2;
  return q;
}

TEST(ClearanceGradients, O1WitnessAgainstCentralDifferences) {
  const auto w = referenceWorld("shelf");
  const VecX q = nearShelfGoal();
  struct Case {
    const char* pair;
    double d, tolerance;
  };
  // §S10 O1: distances 0.148373, 0.261246, 0.068595, 0.024466 m; [VER] 9.4e-6, 1.3e-5, 2.1e-11, 1.5e-11
  for (const Case& c : {Case{"forearm|board_1", 0.148373, 5e-5}, Case{"upper_arm|board_2", 0.261246, 5e-5},
                        Case{"wrist|board_1", 0.068595, 1e-8}, Case{"gripper|target", 0.024466, 1e-8}}) {
    const int k = pairIndex(*w, c.pair);
    const optimize::ClearanceSample s = sampleOf(*w, k, q);
    // q_goal is given to 1e-6 rad in §S5.4, hence 2e-6 m on the distances
    EXPECT_NEAR(s.d, c.d, 2e-6) << c.pair;
    const Eigen::RowVectorXd fd = centralDifference(*w, k, q);
    EXPECT_LE((s.grad - fd).cwiseAbs().maxCoeff(), c.tolerance) << c.pair << "\n witness " << s.grad << "\n FD      " << fd;
    EXPECT_GT(s.grad.norm(), 0.01) << c.pair;
  }
}

TEST(ClearanceGradients, O2StructuralZerosBeyondTheLinks) {
  const auto w = referenceWorld("shelf");
  const VecX q = nearShelfGoal();
  const int k = pairIndex(*w, "upper_arm|board_2");
  const ClearanceConstraints c(*w, {k});
  EXPECT_EQ(c.jacobianColumns(0), (std::vector<int>{0, 1}));  // upper arm = link 2: joints 1–2
  const optimize::ClearanceSample s = sampleOf(*w, k, q);
  for (int j = 2; j < 6; ++j) EXPECT_EQ(s.grad[j], 0.0) << "joint " << j + 1;
  EXPECT_NE(s.grad[1], 0.0);
  // the gripper (link 6) against a shelf board depends on every joint
  const ClearanceConstraints g(*w, {pairIndex(*w, "gripper|target")});
  EXPECT_EQ(g.jacobianColumns(0).size(), 6u);
}

TEST(ClearanceGradients, O3SelfPairs) {
  const auto w = referenceWorld("shelf");
  std::uint64_t state = 11;
  const Robot& r = pumaCell();
  for (const char* name : {"pedestal|forearm", "shoulder|gripper"}) {
    const int k = pairIndex(*w, name);
    int checked = 0;
    while (checked < 20) {
      VecX q(6);
      for (int i = 0; i < 6; ++i) {
        const JointLimits& l = r.joints[static_cast<std::size_t>(i)].limits;
        q[i] = l.q_min + (l.q_max - l.q_min) * portableUniform(state);
      }
      const optimize::ClearanceSample s = sampleOf(*w, k, q);
      if (!(s.d > 0.01)) continue;
      ++checked;
      const Eigen::RowVectorXd fd = centralDifference(*w, k, q);
      EXPECT_LE((s.grad - fd).cwiseAbs().maxCoeff(), 5e-5) << name << " at " << q.transpose() << "\n witness " << s.grad
                                                           << "\n FD      " << fd;
    }
  }
}

TEST(ClearanceGradients, O4PenetrationUsesTheContactNormal) {
  const auto w = referenceWorld("shelf");
  // §S10 P7: q_goal,2 + 8° puts the wrist into board_1
  VecX q = referenceProblem("shelf").goal;
  q[1] += 8 * deg;
  const int k = pairIndex(*w, "wrist|board_1");
  const optimize::ClearanceSample s = sampleOf(*w, k, q);
  ASSERT_LT(s.d, -1e-3);
  const Eigen::RowVectorXd fd = centralDifference(*w, k, q);
  EXPECT_LE((s.grad - fd).cwiseAbs().maxCoeff(), 1e-6) << "\n contact " << s.grad << "\n FD      " << fd;
  EXPECT_GT(s.grad.norm(), 0.01);
}

TEST(ClearanceGradients, PointJacobianMatchesDifferencesOfForwardKinematics) {
  // J_ℓ(q, p) of §S4.5 for a point fixed on link 4: the motion of that point under q ± h e_j.
  const Robot& r = pumaCell();
  const VecX q = nearShelfGoal();
  const auto w = referenceWorld("shelf");
  const std::vector<Frame> T = w->shapePoses(q);
  int forearm = 0;
  while (w->shapeName(forearm) != "forearm") ++forearm;
  const Vec3 local(0.01, -0.02, 0.03);
  const MatX J = pointJacobian(r, q, 3, T[static_cast<std::size_t>(forearm)] * local);
  for (int j = 0; j < 6; ++j) {
    VecX qp = q, qm = q;
    qp[j] += 1e-6, qm[j] -= 1e-6;
    const Vec3 fd = (w->shapePoses(qp)[static_cast<std::size_t>(forearm)] * local -
                     w->shapePoses(qm)[static_cast<std::size_t>(forearm)] * local) / 2e-6;
    EXPECT_LE((J.col(j) - fd).cwiseAbs().maxCoeff(), 1e-8) << "joint " << j + 1;
  }
}

}  // namespace
}  // namespace trajkit::test

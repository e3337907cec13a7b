// Relative degree of spec/60 §6 (§7 property 10): the Lie-derivative chain at S2, the k = 2
// forms and k = 3, 4 chain values of the reference table, the root tables of the singular
// curves, the base-rotation structure D(q0, ·) = R(q0) D(0, ·), and the exact π-shift of the u1 pairs.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "trajkit/underactuated/relative_degree.hpp"

namespace trajkit::underactuated {
namespace {

TEST(RelativeDegree, GenericChainAtS2) {
  const PlanarFreeFloating2Link robot;
  const LieChain c = lieDerivatives(robot, Vec3d(0.3, -0.7, 1.2), Vec3d(0.5, -1.0, 2.0), 1, EeOutput::X, 0.4, 4);
  EXPECT_EQ(c.LgLf[0], 0);
  EXPECT_NEAR(c.LgLf[1], 0.1806393271, 1e-9);
  EXPECT_NEAR(c.LgLf[2], -0.07024918838, 1e-9);
  EXPECT_NEAR(c.LgLf[3], -0.7094843513, 1e-9);
  EXPECT_NEAR(c.LgLf[4], 8.784542406, 1e-8);
  // L_f h = J_E q̇ and L_f² h = J̇q̇ + J_E q̈ (u1 = 0, u2 = w)
  const Vec3d q(0.3, -0.7, 1.2), qd(0.5, -1.0, 2.0);
  EXPECT_NEAR(c.Lf[0], robot.endEffector(q)[0], 1e-14);
  EXPECT_NEAR(c.Lf[1], (robot.endEffectorJacobian(q) * qd)[0], 1e-13);
  const Vec3d qdd = robot.forwardDynamics(q, qd, Vec2(0, 0.4));
  EXPECT_NEAR(c.Lf[2], (robot.jacobianDotTimesQd(q, qd) + robot.endEffectorJacobian(q) * qdd)[0], 1e-12);
}

TEST(RelativeDegree, RelativeDegreeTwoAtTheReferenceStates) {
  const PlanarFreeFloating2Link robot;
  const Vec3d qs[3] = {{0, 0, 0}, {0.3, -0.7, 1.2}, {-1.0, 2.0, -2.5}};
  for (const Vec3d& q : qs) {
    for (int j : {1, 2})
      for (EeOutput c : {EeOutput::X, EeOutput::Y}) {
        const PairRelativeDegree r = pairwiseRelativeDegree(robot, q, Vec3d(0.1, 0.2, 0.3), j, c, 0.4);
        EXPECT_EQ(r.well_defined, 2);
        EXPECT_EQ(r.pointwise_order, 2);
        EXPECT_NEAR(r.LgLf[1], robot.decouplingMatrix(q)(static_cast<int>(c), j - 1), 1e-12);
      }
    const VectorRelativeDegree v = vectorRelativeDegree(robot, q);
    EXPECT_TRUE(v.defined);
    EXPECT_EQ(v.r[0], 2);
  }
}

struct ChainRow {
  int input;
  EeOutput out;
  double q2, a1, a2, alpha, beta, wstar, k4;
};

TEST(RelativeDegree, ReferenceChainTable) {
  const PlanarFreeFloating2Link robot;
  const ChainRow rows[4] = {
      {1, EeOutput::X, -0.125447387231, 0.07520122726, 1.503066542, -322.7935633, 9.569588993, 33.7311836, 8828.841744},
      {1, EeOutput::Y, -0.765746508669, 0.1370798723, -0.674918274, 20.88692259, -3.471090723, 6.017394606, 291.6051449},
      {2, EeOutput::X, -0.0265005062807, -1.743819918, -5.050409355, 19.5173601, 9.628219736, -2.027099571, 193.7526138},
      {2, EeOutput::Y, 1.25994594959, -0.8373269082, -1.430383266, 5.603359826, 0.19114971, -29.3139855, 232.6776977}};
  for (const ChainRow& r : rows) {
    SCOPED_TRACE(r.q2);
    const Vec3d q(0, 0, r.q2);
    // φ = 0 there: the k = 1 derivative vanishes, the relative degree is undefined, the order > 2
    EXPECT_NEAR(lieDerivatives(robot, q, Vec3d(0.1, 0.2, 0.3), r.input, r.out, 0, 1).LgLf[1], 0, 1e-10);
    const SecondOrderForm f = secondOrderForm(robot, q, r.input, r.out);
    EXPECT_NEAR(f.a1, r.a1, 1e-8);
    EXPECT_NEAR(f.a2, r.a2, 1e-8);
    // on the k = 2 zero set with L0 = 0, q̇2 = 1: L_g L_f³ h = α + β w
    const double qd1 = -f.a2 / f.a1;
    const Vec3d qd(robot.baseRateFromMomentum(q, Vec2(qd1, 1), 0), qd1, 1);
    const LieChain c0 = lieDerivatives(robot, q, qd, r.input, r.out, 0.0, 4);
    const LieChain c1 = lieDerivatives(robot, q, qd, r.input, r.out, 1.0, 4);
    EXPECT_NEAR(c0.LgLf[2], 0, 1e-10);
    const double alpha = c0.LgLf[3], beta = c1.LgLf[3] - c0.LgLf[3];
    EXPECT_NEAR(alpha, r.alpha, 1e-6 * std::abs(r.alpha));
    EXPECT_NEAR(beta, r.beta, 1e-6 * std::abs(r.beta));
    const double wstar = -alpha / beta;
    EXPECT_NEAR(wstar, r.wstar, 1e-6 * std::abs(r.wstar));
    const PairRelativeDegree p = pairwiseRelativeDegree(robot, q, qd, r.input, r.out, wstar);
    EXPECT_NEAR(p.LgLf[4], r.k4, 1e-6 * std::abs(r.k4));
    EXPECT_EQ(p.pointwise_order, 5);  // the paper's maximal order (§6.2, k = 4)
    EXPECT_EQ(p.well_defined, -1);    // strictly undefined: φ vanishes at x but not near it
  }
  const SecondOrderForm f = secondOrderForm(robot, Vec3d(0, 0, -0.125447387231), 1, EeOutput::X);
  EXPECT_NEAR(-f.offset / f.a1, -0.29969983, 1e-8);  // offset a of q̇1 = a + b q̇2 with L0 = 1
}

TEST(RelativeDegree, RootTables) {
  const PlanarFreeFloating2Link robot;
  struct Row {
    double q1;
    SingularFunction f;
    std::vector<double> roots;
  };
  const std::vector<Row> rows = {
      {0, SingularFunction::U1X, {-1.692820736, -0.1254473872, 1.448771918, 3.016145266}},
      {0, SingularFunction::U1Y, {-2.623317941, -0.7657465087, 0.5182747122, 2.375846145}},
      {0, SingularFunction::U2X, {-3.114487892, -0.02650050628}},
      {0, SingularFunction::U2Y, {-1.272119491, 1.259945950}},
      {1, SingularFunction::U1X, {-2.077084612, -0.2607557818, 1.064508042, 2.880836872}},
      {1, SingularFunction::U1Y, {-2.816073124, -1.092563597, 0.3255195299, 2.049029057}},
      {1, SingularFunction::U2X, {-0.6589323718, 2.015682521}},
      {1, SingularFunction::U2Y, {-2.618809290, 0.3794024729}},
      {0, SingularFunction::DetD, {-0.269096566, 2.915745627}},
      {1, SingularFunction::DetD, {-2.928748811, 0.2530680244}}};
  for (const Row& r : rows) {
    SCOPED_TRACE(std::string(toString(r.f)) + " at q1 = " + std::to_string(r.q1));
    const std::vector<double> roots = zeroCurveRoots(robot, 0, r.q1, r.f);
    ASSERT_EQ(roots.size(), r.roots.size());
    for (std::size_t i = 0; i < roots.size(); ++i) EXPECT_NEAR(roots[i], r.roots[i], 1e-8);
  }
}

TEST(RelativeDegree, BaseRotationStructureAndPiShift) {
  const PlanarFreeFloating2Link robot;
  for (double q0 : {0.5, -1.3, 2.9}) {
    const Vec3d q(q0, 0.7, -0.4);
    const Mat2 D = robot.decouplingMatrix(q), Dhat = robot.decouplingMatrix(Vec3d(0, 0.7, -0.4));
    EXPECT_LT((D - Eigen::Rotation2Dd(q0).toRotationMatrix() * Dhat).norm(), 1e-14);
  }
  // the u1 roots move with q0: at q1 = 0 from −0.1254 (q0 = 0) to −0.3072 (q0 = 0.5)
  bool moved = false;
  for (double r : zeroCurveRoots(robot, 0.5, 0, SingularFunction::U1X)) moved = moved || std::abs(r + 0.3072) < 1e-4;
  EXPECT_TRUE(moved);
  for (double q1 : {0.0, 0.8, -2.1})
    for (double q2 : {0.3, -1.7}) {
      const Mat2 a = robot.decouplingMatrix(Vec3d(0, q1, q2)), b = robot.decouplingMatrix(Vec3d(0, q1, q2 + M_PI));
      EXPECT_NEAR(a(0, 0), b(0, 0), 1e-13);
      EXPECT_NEAR(a(1, 0), b(1, 0), 1e-13);
    }
}

}  // namespace
}  // namespace trajkit::underactuated

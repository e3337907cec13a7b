// Geometric paths (spec/70 §O4.1, §O11): the issue's clamped-spline check values, boundary
// conditions, interpolation, derivatives against central differences, corners.
#include <gtest/gtest.h>

#include <cmath>

#include "trajkit/core/error.hpp"
#include "trajkit/optimize/geometric_path.hpp"
#include "topp_cases.hpp"

using namespace trajkit;
using namespace trajkit::optimize;

namespace {

MatX issueWaypoints() { return topp_cases::issueSplineWaypoints(); }

/// q′ and q″ of `path` against central differences of q and q′ (step 1e-6).
void expectDerivatives(const GeometricPath& path, double s, double tol) {
  VecX q, dq, ddq, qp, dqp, ddqp, qm, dqm, ddqm;
  const double h = 1e-6;
  path.eval(s, q, dq, ddq);
  path.eval(s + h, qp, dqp, ddqp);
  path.eval(s - h, qm, dqm, ddqm);
  EXPECT_LT(((qp - qm) / (2 * h) - dq).cwiseAbs().maxCoeff(), tol) << "q' at s = " << s;
  EXPECT_LT(((dqp - dqm) / (2 * h) - ddq).cwiseAbs().maxCoeff(), tol) << "q'' at s = " << s;
}

}  // namespace

TEST(CubicSplinePath, IssueClampedCheckValues) {
  const CubicSplinePath path(issueWaypoints(), {0, 1, 2, 3, 4}, SplineBc::Clamped);
  VecX q, dq, ddq;
  path.eval(2.5, q, dq, ddq);
  VecX qExp(6), dqExp(6);
  qExp << 0.805804, 0.577902, -0.372991, 0.170089, 0.432143, 0.241071;
  dqExp << -0.666964, 0.566518, -1.142411, 1.775893, -0.428571, -1.639286;
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(q[i], qExp[i], 1e-6) << i;
    EXPECT_NEAR(dq[i], dqExp[i], 1e-6) << i;
  }
  path.eval(0, q, dq, ddq);
  EXPECT_LT(dq.cwiseAbs().maxCoeff(), 1e-14);
  path.eval(4, q, dq, ddq);
  EXPECT_LT(dq.cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((q - issueWaypoints().row(4).transpose()).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(CubicSplinePath, InterpolatesAndIsC2ForEveryBoundaryCondition) {
  const MatX w = issueWaypoints();
  const std::vector<double> knots = {0, 0.7, 1.5, 3.0, 3.4};
  for (SplineBc bc : {SplineBc::Natural, SplineBc::Clamped, SplineBc::NotAKnot}) {
    const CubicSplinePath path(w, knots, bc);
    VecX q, dq, ddq, ql, dql, ddql;
    for (int j = 0; j < 5; ++j) {
      path.eval(knots[j], q, dq, ddq);
      EXPECT_LT((q - w.row(j).transpose()).cwiseAbs().maxCoeff(), 1e-14);
      if (j > 0 && j < 4) {  // C² at the interior knots: the left piece ends where the right one starts
        path.eval(knots[j] - 1e-9, ql, dql, ddql);
        EXPECT_LT((dql - dq).cwiseAbs().maxCoeff(), 1e-7);
        EXPECT_LT((ddql - ddq).cwiseAbs().maxCoeff(), 1e-7);
      }
    }
    for (double s : {0.3, 1.1, 2.2, 3.2}) expectDerivatives(path, s, 1e-6);
    path.eval(0, q, dq, ddq);
    if (bc == SplineBc::Natural) {
      EXPECT_LT(ddq.cwiseAbs().maxCoeff(), 1e-13);
    }
  }
}

TEST(CubicSplinePath, NotAKnotReproducesACubic) {
  // not-a-knot is exact for a cubic; natural is not
  std::vector<double> s = {0, 0.4, 1.0, 1.3, 2.0, 2.5};
  MatX w(6, 1);
  auto f = [](double x) { return 1 - 2 * x + 0.5 * x * x + 0.3 * x * x * x; };
  for (int j = 0; j < 6; ++j) w(j, 0) = f(s[j]);
  const CubicSplinePath path(w, s, SplineBc::NotAKnot);
  VecX q, dq, ddq;
  for (double x : {0.1, 0.9, 1.77, 2.4}) {
    path.eval(x, q, dq, ddq);
    EXPECT_NEAR(q[0], f(x), 1e-13);
    EXPECT_NEAR(dq[0], -2 + x + 0.9 * x * x, 1e-12);
    EXPECT_NEAR(ddq[0], 1 + 1.8 * x, 1e-12);
  }
}

TEST(PolylinePath, CornersAndOneSidedDerivatives) {
  MatX w(3, 2);
  w << 0, 0, 1, 0, 1, 2;
  const PolylinePath path(w, {0, 0.5, 1});
  ASSERT_EQ(path.corners().size(), 1u);
  EXPECT_EQ(path.corners()[0], 0.5);
  VecX q, dq, ddq;
  path.eval(0.5, q, dq, ddq);  // the piece that starts at the corner
  EXPECT_DOUBLE_EQ(dq[0], 0);
  EXPECT_DOUBLE_EQ(dq[1], 4);
  path.evalBefore(0.5, q, dq, ddq);  // the piece that ends there
  EXPECT_DOUBLE_EQ(dq[0], 2);
  EXPECT_DOUBLE_EQ(dq[1], 0);
  EXPECT_DOUBLE_EQ(q[0], 1);
  path.eval(0.75, q, dq, ddq);
  EXPECT_DOUBLE_EQ(q[1], 1);
}

TEST(HermitePath, ReproducesAQuinticAndTheSamples) {
  auto f = [](double x) { return 0.2 - x + 3 * x * x - x * x * x * x + 0.5 * std::pow(x, 5); };
  auto df = [](double x) { return -1 + 6 * x - 4 * x * x * x + 2.5 * std::pow(x, 4); };
  auto ddf = [](double x) { return 6 - 12 * x * x + 10 * x * x * x; };
  std::vector<double> s = {0, 0.3, 1.0};
  MatX q(3, 1), dq(3, 1), ddq(3, 1);
  for (int j = 0; j < 3; ++j) {
    q(j, 0) = f(s[j]);
    dq(j, 0) = df(s[j]);
    ddq(j, 0) = ddf(s[j]);
  }
  const HermitePath path(s, q, dq, ddq);
  VecX a, b, c;
  for (double x : {0.0, 0.1, 0.3, 0.65, 1.0}) {
    path.eval(x, a, b, c);
    EXPECT_NEAR(a[0], f(x), 1e-13);
    EXPECT_NEAR(b[0], df(x), 1e-12);
    EXPECT_NEAR(c[0], ddf(x), 1e-11);
  }
}

TEST(TimedTrajectoryPath, ScalesTimeDerivativesAndDropsRestAtTheEnds) {
  // q(t) = t² on [1, 2] after a rest at q = 1 on [0, 1], then held
  SampledTrajectory tr;
  const int K = 31;
  tr.t.resize(K);
  tr.q.resize(K, 1);
  tr.qd.resize(K, 1);
  tr.qdd.resize(K, 1);
  for (int k = 0; k < K; ++k) {
    const double t = 0.1 * k;
    tr.t[k] = t;
    const double u = std::clamp(t - 1.0, 0.0, 1.0);
    tr.q(k, 0) = 1 + u * u * (3 - 2 * u);  // smoothstep from rest to rest
    tr.qd(k, 0) = (t > 1 && t < 2) ? 6 * u * (1 - u) : 0;
    tr.qdd(k, 0) = (t > 1 && t < 2) ? 6 - 12 * u : 0;
  }
  const TimedTrajectoryPath path(tr);
  EXPECT_NEAR(path.timeStart(), 1.0, 1e-12);
  EXPECT_NEAR(path.timeSpan(), 1.0, 1e-12);
  EXPECT_EQ(path.samplesUsed(), 11);
  VecX q, dq, ddq;
  path.eval(0.5, q, dq, ddq);  // a cubic: Hermite-exact
  EXPECT_NEAR(q[0], 1.5, 1e-13);
  EXPECT_NEAR(dq[0], 1.5, 1e-12);
  EXPECT_NEAR(ddq[0], 0.0, 1e-11);
}

TEST(GeometricPath, BadKnots) {
  MatX w(3, 1);
  w << 0, 1, 2;
  EXPECT_THROW(CubicSplinePath(w, {0, 1, 1}, SplineBc::Natural), Error);
  EXPECT_THROW(PolylinePath(w, {0, 1}), Error);
  MatX same(2, 1);
  same << 1, 1;
  EXPECT_THROW(makeKnots(same, KnotSpacing::Chord), Error);
}

TEST(GeometricPath, EvalManyEqualsEvalAtEveryPoint) {
  // evalMany moves its piece index along the parameters instead of searching: the values must
  // be eval()'s to the bit, at knots, between them, beyond the ends and out of order.
  const MatX w = issueWaypoints();
  const std::vector<double> knots{0, 1, 2, 3, 4};
  const CubicSplinePath spline(w, knots, SplineBc::Clamped);
  MatX dqs = MatX::Zero(5, 6), ddqs = MatX::Zero(5, 6);
  dqs.row(2).setConstant(0.3);
  ddqs.row(3).setConstant(-1.0);
  const HermitePath hermite(knots, w, dqs, ddqs);
  const PolylinePath polyline(w, knots);
  const LinePath line(w.row(1).transpose(), w.row(2).transpose());
  const std::vector<double> s{-0.5, 0, 0.3, 1, 1, 1.7, 2, 2.999999, 3, 3.5, 4, 1.2, 0.1, 4.5};
  for (const GeometricPath* path : std::initializer_list<const GeometricPath*>{&spline, &hermite, &polyline, &line}) {
    MatX q, dq, ddq;
    path->evalMany(s, q, dq, ddq);
    ASSERT_EQ(q.cols(), static_cast<Eigen::Index>(s.size()));
    VecX a, b, c;
    for (std::size_t k = 0; k < s.size(); ++k) {
      path->eval(s[k], a, b, c);
      const auto j = static_cast<Eigen::Index>(k);
      EXPECT_EQ(q.col(j), a) << "s = " << s[k];
      EXPECT_EQ(dq.col(j), b) << "s = " << s[k];
      EXPECT_EQ(ddq.col(j), c) << "s = " << s[k];
    }
  }
}

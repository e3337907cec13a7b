// Transcription structure and derivatives without a solver (spec/70 §O10 A: T-O1..T-O4).
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "collocation_fixtures.hpp"
#include "trajkit/core/rotation.hpp"
#include "trajkit/optimize/collocation_functions.hpp"

namespace trajkit::optimize {
namespace {

TEST(Transcription, PumaTrapezoidalSizes) {  // T-O1: the §O2.8 example
  const Transcription tr(6, Scheme::Trapezoidal, {100}, {true}, {}, false);
  EXPECT_EQ(tr.numVariables(), 2425);
  EXPECT_EQ(tr.numConstraints(), 1806);
  EXPECT_EQ(tr.jacobianNonzeros(), 17514);
}

TEST(Transcription, SizesMatchTheFormulas) {  // T-O1
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 7), N = 2 + static_cast<int>(rng() % 39);
    for (Scheme s : {Scheme::Trapezoidal, Scheme::HermiteSimpson, Scheme::LinearAcceleration}) {
      const Transcription tr(n, s, {N}, {true}, {}, false);
      const int pts = s == Scheme::HermiteSimpson ? 2 * N + 1 : N + 1;
      EXPECT_EQ(tr.numVariables(), 1 + 4 * n * pts);
      const int dyn = pts * n * (3 * n + 1);
      switch (s) {
        case Scheme::Trapezoidal:
          EXPECT_EQ(tr.jacobianNonzeros(), dyn + N * 2 * n * 5);
          EXPECT_EQ(tr.numConstraints(), (N + 1) * n + N * 2 * n);
          break;
        case Scheme::HermiteSimpson:
          EXPECT_EQ(tr.jacobianNonzeros(), dyn + N * 4 * n * 6);
          EXPECT_EQ(tr.numConstraints(), (2 * N + 1) * n + N * 4 * n);
          break;
        case Scheme::LinearAcceleration:
          EXPECT_EQ(tr.jacobianNonzeros(), dyn + N * n * (6 + 5));
          EXPECT_EQ(tr.numConstraints(), (N + 1) * n + N * 2 * n);
          break;
      }
    }
  }
}

TEST(Transcription, ForwardFormSizes) {  // T-O1, §O2.8 FD form: (T) ζ^qd rows 6n + f, q̈ rows 3n
  const int n = 6, N = 10;
  const Transcription tr(n, Scheme::Trapezoidal, {N}, {true}, {}, false, {}, DynamicsForm::Forward, true);
  EXPECT_EQ(tr.numVariables(), 1 + 3 * n * (N + 1));
  EXPECT_EQ(tr.numConstraints(), (N + 1) * n + N * 2 * n);
  EXPECT_EQ(tr.jacobianNonzeros(), (N + 1) * n * 3 * n + N * n * 5 + N * n * (6 * n + 1));
  const Transcription plain(n, Scheme::Trapezoidal, {N}, {true}, {}, false, {}, DynamicsForm::Forward, false);
  EXPECT_EQ(plain.numConstraints(), N * 2 * n);
  EXPECT_NE(plain.structureHash(), tr.structureHash());
}

TEST(Transcription, PatternHasNoDuplicatesAndHashTracksStructure) {  // T-O2
  for (Scheme s : {Scheme::Trapezoidal, Scheme::HermiteSimpson, Scheme::LinearAcceleration})
  for (DynamicsForm form : {DynamicsForm::Inverse, DynamicsForm::Forward}) {
    const Transcription tr(3, s, {4, 3, 5}, {true, false, true}, {1}, true, {{12, 2, -1}}, form, true);
    std::set<std::pair<int, int>> seen;
    for (int k = 0; k < tr.jacobianNonzeros(); ++k) {
      const int r = tr.jacobianRows()[static_cast<std::size_t>(k)], c = tr.jacobianCols()[static_cast<std::size_t>(k)];
      EXPECT_TRUE(seen.insert({r, c}).second) << r << "," << c;
      EXPECT_GE(r, 0);
      EXPECT_LT(r, tr.numConstraints());
      EXPECT_GE(c, 0);
      EXPECT_LT(c, tr.numVariables());
    }
  }
  const auto hash = [](int N, Scheme s, std::vector<bool> f) { return Transcription(2, s, {N}, f, {}, false).structureHash(); };
  EXPECT_EQ(hash(10, Scheme::Trapezoidal, {true}), hash(10, Scheme::Trapezoidal, {true}));
  EXPECT_NE(hash(10, Scheme::Trapezoidal, {true}), hash(11, Scheme::Trapezoidal, {true}));
  EXPECT_NE(hash(10, Scheme::Trapezoidal, {true}), hash(10, Scheme::HermiteSimpson, {true}));
  EXPECT_NE(hash(10, Scheme::Trapezoidal, {true}), hash(10, Scheme::Trapezoidal, {false}));
}

Robot twoLink() {
  return parseRobot(R"(name: two_link
gravity: [0, -9.81, 0]
joints:
  - dh: {theta: 0, d: 0, a: 1, alpha: 0}
    link: {mass: 1, com: [-0.5, 0, 0], inertia: [0.001, 0.0833, 0.0833]}
    actuator: {Jm: 1.0e-4, G: 50, B: 1.0e-4}
  - dh: {theta: 0, d: 0, a: 1, alpha: 0}
    link: {mass: 1, com: [-0.5, 0, 0], inertia: [0.001, 0.0833, 0.0833]}
)", "two_link.yaml");
}

// Central differences of g and f against the Jacobian from Jets and the analytic gradient.
void checkDerivatives(const Transcription& tr, const Robot& robot, const ObjectiveWeights& w,
                      std::vector<FrameTarget> targets = {}) {
  ObjectiveScales sc{VecX::Constant(tr.dof(), 0.3), VecX::Constant(tr.dof(), 0.7), VecX::Constant(tr.dof(), 1.3)};
  CollocationFunctions fn(tr, robot, DynamicsOptions{}, w, sc);
  fn.setFrameTargets(std::move(targets));
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1, 1), T(0.5, 2);
  std::vector<double> z(static_cast<std::size_t>(tr.numVariables()));
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = static_cast<int>(i) < tr.numPhases() ? T(rng) : u(rng);
  const int m = tr.numConstraints();
  std::vector<double> J(static_cast<std::size_t>(tr.jacobianNonzeros()));
  fn.jacobian(z.data(), J.data());
  MatX dense = MatX::Zero(m, tr.numVariables());
  for (int k = 0; k < tr.jacobianNonzeros(); ++k)
    dense(tr.jacobianRows()[static_cast<std::size_t>(k)], tr.jacobianCols()[static_cast<std::size_t>(k)]) = J[static_cast<std::size_t>(k)];
  std::vector<double> grad(z.size());
  fn.gradient(z.data(), grad.data());
  std::vector<double> gp(static_cast<std::size_t>(m)), gm(gp.size());
  const double step = 1e-6;
  for (int j = 0; j < tr.numVariables(); ++j) {
    std::vector<double> zp = z, zm = z;
    zp[static_cast<std::size_t>(j)] += step, zm[static_cast<std::size_t>(j)] -= step;
    fn.constraints(zp.data(), gp.data());
    fn.constraints(zm.data(), gm.data());
    const bool fixedTime = j < tr.numPhases() && !tr.phaseTimeFree(j);  // a fixed T_φ has no column
    for (int r = 0; r < m && !fixedTime; ++r) {
      const double fd = (gp[static_cast<std::size_t>(r)] - gm[static_cast<std::size_t>(r)]) / (2 * step);
      ASSERT_NEAR(dense(r, j), fd, 1e-6 * std::max(1.0, std::abs(fd))) << "row " << r << " col " << j;
    }
    const double fdf = (fn.objective(zp.data()) - fn.objective(zm.data())) / (2 * step);
    ASSERT_NEAR(grad[static_cast<std::size_t>(j)], fdf, 1e-6 * std::max(1.0, std::abs(fdf))) << "col " << j;
  }
}

TEST(CollocationFunctions, JacobianAndGradientMatchCentralDifferences) {  // T-O3
  const Robot robot = twoLink();
  ObjectiveWeights w;
  w.time = 1, w.energy = 0.5, w.jerk = 0.2, w.acceleration = 0.3, w.reg_torque = 0.1, w.reg_jerk = 0.05;
  for (Scheme s : {Scheme::Trapezoidal, Scheme::HermiteSimpson, Scheme::LinearAcceleration}) {
    SCOPED_TRACE(static_cast<int>(s));
    checkDerivatives(Transcription(2, s, {3, 2}, {true, true}, {1}, true), robot, w);
    checkDerivatives(Transcription(2, s, {4}, {false}, {}, false), robot, w);
    // frame rows (§O2.6): a position goal (x, y) on node 5 and a z-axis + x via on node 3
    FrameTarget goal, via;
    goal.target.p = Vec3(0.4, 1.1, 0), goal.position = {true, true, false}, goal.orientation = FrameTarget::Orientation::None;
    via.target.R = rotX(0.3), via.position = {true, false, false}, via.orientation = FrameTarget::Orientation::ZAxis;
    checkDerivatives(Transcription(2, s, {3, 2}, {true, true}, {1}, true, {{5, 2, -1}, {3, 4, 0}}), robot, w, {goal, via});
    // FD form (§O2.4): q̈ = FD(q, qd, tau) inside the defects, with and without q̈-limit rows
    ObjectiveWeights wf = w;
    wf.jerk = wf.acceleration = wf.reg_jerk = 0;
    checkDerivatives(Transcription(2, s, {3, 2}, {true, true}, {1}, true, {}, DynamicsForm::Forward, true), robot, wf);
    checkDerivatives(Transcription(2, s, {4}, {false}, {}, false, {}, DynamicsForm::Forward, false), robot, wf);
  }
}

TEST(InverseDynamicsJacobian, ChunkingDoesNotChangeTheJacobian) {  // T-O4
  const Robot robot = twoLink();
  const double q[2] = {0.3, -0.7}, qd[2] = {1.1, -0.4}, qdd[2] = {2.0, 0.5};
  std::vector<double> ref(12), tau(2), tau0(2);
  InverseDynamicsJacobian single(robot, DynamicsOptions{}, 6);
  EXPECT_EQ(single.passes(), 1);
  single.evaluate(q, qd, qdd, tau0.data(), ref.data());
  single.value(q, qd, qdd, tau.data());
  EXPECT_NEAR(tau[0], tau0[0], 1e-14);
      EXPECT_NEAR(tau[1], tau0[1], 1e-14);
  for (int size : {12, 18, 21}) {
    InverseDynamicsJacobian other(robot, DynamicsOptions{}, size);
    std::vector<double> d(12);
    other.evaluate(q, qd, qdd, tau.data(), d.data());
    for (int k = 0; k < 12; ++k) EXPECT_NEAR(d[static_cast<std::size_t>(k)], ref[static_cast<std::size_t>(k)], 1e-14);
  }
  // The 6-DOF Puma needs 18 directions: one Jet<18> pass, or three Jet<6> passes.
  const Robot puma = loadRobot("puma560");
  InverseDynamicsJacobian a(puma, DynamicsOptions{}, 18), b(puma, DynamicsOptions{}, 6);
  EXPECT_EQ(a.jetSize(), 18);
  EXPECT_EQ(a.passes(), 1);
  EXPECT_EQ(b.passes(), 3);
  const double pq[6] = {0.1, -0.5, 0.3, 0.2, -0.4, 0.6}, pv[6] = {1, -1, 0.5, 2, -2, 1}, pa[6] = {3, 2, -1, 0, 1, -2};
  std::vector<double> da(108), db(108), ta(6), tb(6);
  a.evaluate(pq, pv, pa, ta.data(), da.data());
  b.evaluate(pq, pv, pa, tb.data(), db.data());
  for (int k = 0; k < 108; ++k) EXPECT_NEAR(da[static_cast<std::size_t>(k)], db[static_cast<std::size_t>(k)], 1e-12);
}

// The default (analytic, rneaDerivatives) derivatives equal the Jet derivatives to 1e-10, for
// the ID form τ = ID(q, q̇, q̈) and the FD form q̈ = FD(q, q̇, τ), on the Puma 560 (friction,
// the three armature models) and REF-ARM2, at states with q̇ ≠ 0 (Coulomb sign fixed).
TEST(InverseDynamicsJacobian, AnalyticEqualsJets) {
  const DynamicsOptions options[] = {{true, Armature::full, true}, {true, Armature::reflected, true},
                                     {true, Armature::none, false}, {false, Armature::full, true}};
  std::mt19937 rng(909);
  std::uniform_real_distribution<double> u(-1, 1);
  int compared = 0;
  for (const char* name : {"puma560", "ref_arm2"}) {
    const Robot robot = loadRobot(name);
    const int n = robot.dof(), w = 3 * n;
    for (const DynamicsOptions& o : options)
      for (bool forward : {false, true}) {
        InverseDynamicsJacobian analytic(robot, o, 0, forward), jets(robot, o, 21, forward);
        EXPECT_EQ(analytic.jetSize(), 0);
        for (int trial = 0; trial < 3; ++trial) {
          std::vector<double> q(n), qd(n), x(n), ta(n), tj(n), da(n * w), dj(n * w);
          for (int i = 0; i < n; ++i) q[i] = 2 * u(rng), qd[i] = (u(rng) > 0 ? 1 : -1) * (0.2 + std::abs(u(rng))), x[i] = 3 * u(rng);
          analytic.evaluate(q.data(), qd.data(), x.data(), ta.data(), da.data());
          jets.evaluate(q.data(), qd.data(), x.data(), tj.data(), dj.data());
          double scale = 1;
          for (double v : dj) scale = std::max(scale, std::abs(v));
          for (int i = 0; i < n; ++i) EXPECT_NEAR(ta[i], tj[i], 1e-12 * (1 + std::abs(tj[i])));
          for (int k = 0; k < n * w; ++k) EXPECT_NEAR(da[k], dj[k], 1e-10 * scale) << name << " entry " << k;
          ++compared;
        }
      }
  }
  EXPECT_EQ(compared, 2 * 4 * 2 * 3);
}

// The collocation Jacobian with the analytic derivatives equals the one from Jets to 1e-10
// (relative to its largest entry), ID and FD forms, on the Puma 560 and REF-ARM2.
TEST(CollocationFunctions, AnalyticJacobianEqualsJetJacobian) {
  ObjectiveWeights w;
  w.energy = 0.5, w.reg_torque = 0.1;
  for (const char* name : {"puma560", "ref_arm2"}) {
    const Robot robot = loadRobot(name);
    const int n = robot.dof();
    const ObjectiveScales sc{VecX::Ones(n), VecX::Ones(n), VecX::Ones(n)};
    for (DynamicsForm form : {DynamicsForm::Inverse, DynamicsForm::Forward}) {
      const Transcription tr(n, Scheme::HermiteSimpson, {3, 2}, {true, true}, {1}, true, {}, form, true);
      CollocationFunctions analytic(tr, robot, DynamicsOptions{}, w, sc), jets(tr, robot, DynamicsOptions{}, w, sc, 21);
      std::mt19937 rng(5);
      std::uniform_real_distribution<double> u(-1, 1);
      std::vector<double> z(static_cast<std::size_t>(tr.numVariables()));
      for (std::size_t i = 0; i < z.size(); ++i) z[i] = static_cast<int>(i) < tr.numPhases() ? 0.7 : u(rng);
      std::vector<double> a(static_cast<std::size_t>(tr.jacobianNonzeros())), b(a.size());
      analytic.jacobian(z.data(), a.data());
      jets.jacobian(z.data(), b.data());
      double scale = 1;
      for (double v : b) scale = std::max(scale, std::abs(v));
      for (std::size_t k = 0; k < a.size(); ++k) ASSERT_NEAR(a[k], b[k], 1e-10 * scale) << name << " entry " << k;
    }
  }
}

TEST(CollocationFunctions, DefectsVanishOnExactTrajectories) {  // T-O5 (cubic for LA and HS)
  const Robot robot = testing::doubleIntegrator();
  for (Scheme s : {Scheme::LinearAcceleration, Scheme::HermiteSimpson}) {
    const int N = 6;
    const Transcription tr(1, s, {N}, {false}, {}, false);
    CollocationFunctions fn(tr, robot, DynamicsOptions{}, ObjectiveWeights{}, {VecX::Ones(1), VecX::Ones(1), VecX::Ones(1)});
    std::vector<double> z(static_cast<std::size_t>(tr.numVariables()), 0.0);
    const double T = 1.7;
    z[0] = T;
    for (int pt = 0; pt < tr.numPoints(); ++pt) {  // q = 1 + t − 2t² + 0.5t³
      const double t = T * pt / (tr.numPoints() - 1.0);
      double* b = z.data() + tr.offset(pt);
      b[0] = 1 + t - 2 * t * t + 0.5 * t * t * t, b[1] = 1 - 4 * t + 1.5 * t * t, b[2] = -4 + 3 * t, b[3] = b[2];
    }
    std::vector<double> g(static_cast<std::size_t>(tr.numConstraints()));
    fn.constraints(z.data(), g.data());
    for (double x : g) EXPECT_LE(std::abs(x), 1e-12);
  }
}

}  // namespace
}  // namespace trajkit::optimize

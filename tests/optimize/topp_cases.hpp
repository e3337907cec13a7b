#pragma once
// The TOPP reference cases of spec/70 §O7 (R-P1, R-P2, R-P3, R-M1) as problems, shared by the
// reachability and convex tests.
#include <memory>
#include <numbers>

#include "trajkit/io/robot_file.hpp"
#include "trajkit/optimize/topp.hpp"

namespace topp_cases {

using namespace trajkit;
using namespace trajkit::optimize;

/// A TOPP problem that owns its robot and path.
struct Case {
  std::shared_ptr<Robot> robot;
  std::shared_ptr<GeometricPath> path;
  ToppProblem problem;

  ToppProblem with(int N, ToppScheme scheme) const {
    ToppProblem p = problem;
    p.grid = uniformGrid(*path, N);
    p.scheme = scheme;
    return p;
  }
};

/// R-P2: uniform rod m = 1, L = 1 about a horizontal axis, τ = I q̈ + G cos q, I = 1/3, G = 4.905.
inline std::shared_ptr<Robot> pendulum() {
  return std::make_shared<Robot>(parseRobot(
      "name: pendulum\ngravity: [0, -9.81, 0]\njoints:\n"
      "  - dh: {theta: 0, d: 0, a: 1, alpha: 0}\n"
      "    link: {mass: 1, com: [-0.5, 0, 0], inertia: [0, 0.0833333333333333333, 0.0833333333333333333]}\n",
      "pendulum.yaml"));
}

/// REF-ARM2 (spec/40 §1.2): m = 1, l = 1, l_c = 0.5, I = 1/12, gravity −y.
inline std::shared_ptr<Robot> refArm2() {
  const char* link = "    link: {mass: 1, com: [-0.5, 0, 0], inertia: [0, 0.0833333333333333333, 0.0833333333333333333]}\n";
  return std::make_shared<Robot>(parseRobot(std::string("name: ref_arm2\ngravity: [0, -9.81, 0]\njoints:\n") +
                                                "  - dh: {theta: 0, d: 0, a: 1, alpha: 0}\n" + link +
                                                "  - dh: {theta: 0, d: 0, a: 1, alpha: 0}\n" + link,
                                            "ref_arm2.yaml"));
}

inline VecX vec(std::initializer_list<double> v) {
  VecX x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double e : v) x[i++] = e;
  return x;
}

/// R-P1: straight line Δq = (1, −0.6), q̇max = (1, 1), q̈max = (2, 2): T* = 1.5.
inline Case lineVa() {
  Case c;
  c.path = std::make_shared<LinePath>(vec({0.2, 0.3}), vec({1.2, -0.3}));
  c.problem.path = c.path.get();
  c.problem.limits.qd_max = vec({1, 1});
  c.problem.limits.qdd_max = vec({2, 2});
  return c;
}

/// R-P2: pendulum −π/2 → π/2, |τ| ≤ 10.
inline Case pendulumTopp(double tau_max = 10) {
  Case c;
  c.robot = pendulum();
  c.path = std::make_shared<LinePath>(vec({-std::numbers::pi / 2}), vec({std::numbers::pi / 2}));
  c.problem.robot = c.robot.get();
  c.problem.path = c.path.get();
  c.problem.dynamics = {true, Armature::none, false};
  c.problem.limits.tau_max = vec({tau_max});
  return c;
}

/// R-P3: REF-ARM2 (−π/2, 0) → (0, π/2), τmax = (40, 15), q̇max = (3, 3).
inline Case refArm2Topp() {
  Case c;
  c.robot = refArm2();
  c.path = std::make_shared<LinePath>(vec({-std::numbers::pi / 2, 0}), vec({0, std::numbers::pi / 2}));
  c.problem.robot = c.robot.get();
  c.problem.path = c.path.get();
  c.problem.dynamics = {true, Armature::none, false};
  c.problem.limits.tau_max = vec({40, 15});
  c.problem.limits.qd_max = vec({3, 3});
  return c;
}

inline VecX pumaA() {
  const double pi = std::numbers::pi;
  return vec({-pi / 3, -pi / 6, pi / 6, -pi / 4, pi / 4, -pi / 2});
}
inline VecX pumaB() {
  const double pi = std::numbers::pi;
  return vec({pi / 3, pi / 6, -pi / 3, pi / 4, -pi / 4, pi / 2});
}

/// R-M1 limits on a Puma path: armature G²Jm on the diagonal (the model of the references), friction off.
inline Case puma(std::shared_ptr<GeometricPath> path) {
  Case c;
  c.robot = std::make_shared<Robot>(loadRobot("puma560"));
  c.path = std::move(path);
  c.problem.robot = c.robot.get();
  c.problem.path = c.path.get();
  c.problem.dynamics = {true, Armature::reflected, false};
  c.problem.limits.tau_max = vec({97.6, 186.4, 89.4, 24.2, 20.1, 21.3});
  c.problem.limits.qd_max = vec({3, 3, 3, 6, 6, 6});
  return c;
}

/// P1 of §O8.2: the straight line q_A → q_B.
/// The issue's clamped 6-DOF spline (knots s = 0..4), |q̇| ≤ (2, 2, 2.5, 3, 3, 4),
/// |q̈| ≤ (5, 5, 6, 8, 8, 10), rest to rest: the benchmark case against TOPP-RA.
inline MatX issueSplineWaypoints() {
  MatX w(5, 6);
  w << 0, 0, 0, 0, 0, 0,
       0.5, -0.4, 0.8, 0.3, -0.6, 0.2,
       1.0, 0.2, 0.3, -0.5, 0.4, 0.9,
       0.4, 0.7, -0.6, 0.8, 0.1, -0.3,
       -0.2, 0.3, 0.5, 0, -0.4, 0.6;
  return w;
}
inline Case issueSpline() {
  Case c;
  const MatX w = issueSplineWaypoints();
  c.path = std::make_shared<CubicSplinePath>(w, std::vector<double>{0, 1, 2, 3, 4}, SplineBc::Clamped);
  c.problem.path = c.path.get();
  c.problem.limits.qd_max = vec({2, 2, 2.5, 3, 3, 4});
  c.problem.limits.qdd_max = vec({5, 5, 6, 8, 8, 10});
  return c;
}

inline Case pumaLine() { return puma(std::make_shared<LinePath>(pumaA(), pumaB())); }

/// P2 of §O8.2: the natural spline through q_A, two via points and q_B at s = 0, 1/3, 2/3, 1.
inline Case pumaSpline() {
  MatX w(4, 6);
  w.row(0) = pumaA().transpose();
  w.row(1) = vec({-0.3, 0.2, -0.2, 0.3, -0.2, -0.5}).transpose();
  w.row(2) = vec({0.4, 0.5, -0.6, 0.5, 0.1, 0.6}).transpose();
  w.row(3) = pumaB().transpose();
  return puma(std::make_shared<CubicSplinePath>(w, std::vector<double>{0, 1.0 / 3, 2.0 / 3, 1}, SplineBc::Natural));
}

}  // namespace topp_cases

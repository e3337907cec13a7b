#pragma once
// Checks shared by the analytic inverse-geometry tests: FK∘IK = identity on every branch,
// recovery of q from its own branch, random frames and angle comparison modulo 2π.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <string>

#include "closed_forms.hpp"
#include "trajkit/core/angle.hpp"
#include "trajkit/core/rotation.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/inverse.hpp"

namespace trajkit::iktest {

struct Rng {
  explicit Rng(unsigned seed) : g(seed) {}
  std::mt19937 g;
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); }
  double angle() { return uniform(-kPi, kPi); }
  int sign() { return uniform(0, 1) < 0.5 ? -1 : +1; }
  Vec3 unit() {
    std::normal_distribution<double> n(0.0, 1.0);
    Vec3 v(n(g), n(g), n(g));
    return v.normalized();
  }
  Frame frame(double reach = 0.5) {
    return Frame(rotAxis(unit(), uniform(0, kPi)), Vec3(uniform(-reach, reach), uniform(-reach, reach), uniform(-reach, reach)));
  }
  VecX angles(int n) {
    VecX q(n);
    for (int i = 0; i < n; ++i) q[i] = angle();
    return q;
  }
};

inline double frameDiff(const Frame& a, const Frame& b) { return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff(); }

/// max_i |q_i − p_i|, revolute joints compared modulo 2π.
inline double jointDiff(const Robot& r, const VecX& q, const VecX& p) {
  double m = 0;
  for (int i = 0; i < r.dof(); ++i)
    m = std::max(m, std::abs(r.joints[i].revolute() ? angleDiff(q[i], p[i]) : q[i] - p[i]));
  return m;
}

inline const IkSolution* findBranch(const IkResult& res, const std::string& branch) {
  for (const IkSolution& s : res.solutions)
    if (s.branch == branch) return &s;
  return nullptr;
}

/// Every solution is finite, wrapped to (−π, π] (unless moved into the limits), reproduces the
/// target element-wise to tol, and the branch strings are distinct. Returns the worst FK error.
inline double checkSolutions(const Robot& r, const Frame& T_BE, const IkResult& res, double tol,
                             bool distinct_branches = true) {
  double worst = 0;
  std::set<std::string> branches;
  for (const IkSolution& s : res.solutions) {
    EXPECT_TRUE(s.q.allFinite()) << s.branch;
    EXPECT_EQ(s.q.size(), r.dof());
    for (int i = 0; i < r.dof(); ++i)
      if (r.joints[i].revolute() && s.within_limits && !std::isfinite(r.joints[i].limits.q_min)) {
        EXPECT_TRUE(s.q[i] > -kPi && s.q[i] <= kPi) << s.branch << " q" << i + 1 << " = " << s.q[i];
      }
    const double err = frameDiff(forwardKinematics(r, s.q), T_BE);
    worst = std::max(worst, err);
    EXPECT_LE(err, tol) << r.name << " branch " << s.branch;
    EXPECT_LE(s.residual, tol);
    if (distinct_branches) {
      EXPECT_TRUE(branches.insert(s.branch).second) << "duplicate branch " << s.branch;
    }
  }
  return worst;
}

/// IK(FK(q), δ(q)) ≡ q (mod 2π): the solution labelled indicators(q) equals q.
inline double checkRecovers(const Robot& r, const IkResult& res, const VecX& q, double tol) {
  const std::string b = indicators(r, q);
  const IkSolution* s = findBranch(res, b);
  EXPECT_NE(s, nullptr) << r.name << ": no solution with branch " << b << " (status " << toString(res.status)
                        << ", " << res.solutions.size() << " solutions, " << res.message << ")";
  if (!s) return 1e9;
  const double d = jointDiff(r, s->q, q);
  EXPECT_LE(d, tol) << r.name << " branch " << b << "\nq   = " << q.transpose() << "\nsol = " << s->q.transpose();
  return d;
}

inline VecX deg(std::initializer_list<double> v) {
  VecX q(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (double x : v) q[i++] = deg2rad(x);
  return q;
}

}  // namespace trajkit::iktest

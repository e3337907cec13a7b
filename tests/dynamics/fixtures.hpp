#pragma once
// Shared fixtures for the dynamics tests: random physical chains, the book's example arms,
// the puma560, and comparison helpers.
#include <cmath>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <gtest/gtest.h>

#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/dynamics.hpp"

namespace trajkit::test {

inline constexpr double kPi = 3.14159265358979323846;

/// Relative-to-scale closeness: ‖a − b‖_max ≤ tol·(1 + ‖b‖_max).
template <class A, class B>
::testing::AssertionResult near(const A& a, const B& b, double tol) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return ::testing::AssertionFailure() << "size mismatch";
  const double err = (a - b).cwiseAbs().maxCoeff();
  const double scale = 1 + b.cwiseAbs().maxCoeff();
  if (err <= tol * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max error " << err << " > " << tol << " * " << scale << "\n a =\n"
                                       << a << "\n b =\n" << b;
}

/// Rigid body from point masses: PSD, triangle inequality by construction.
inline LinkInertia pointMassBody(std::mt19937& rng, double scale = 0.3) {
  std::uniform_real_distribution<double> u(-scale, scale), um(0.2, 1.5);
  LinkInertia L;
  Vec3 h = Vec3::Zero();
  std::vector<std::pair<double, Vec3>> pts;
  for (int k = 0; k < 4; ++k) {
    pts.push_back({um(rng), Vec3(u(rng), u(rng), u(rng))});
    L.mass += pts.back().first;
    h += pts.back().first * pts.back().second;
  }
  L.com = h / L.mass;
  for (auto& [m, r] : pts) {
    const Vec3 x = r - L.com;
    L.inertia += m * (Mat3::Identity() * x.squaredNorm() - x * x.transpose());
  }
  return L;
}

/// (3.8): two bodies given in the same frame combined into one.
inline LinkInertia combine(const LinkInertia& a, const LinkInertia& b) {
  LinkInertia c;
  c.mass = a.mass + b.mass;
  c.com = (a.mass * a.com + b.mass * b.com) / c.mass;
  for (const LinkInertia* x : {&a, &b}) {
    const Vec3 d = x->com - c.com;
    c.inertia += x->inertia + x->mass * (Mat3::Identity() * d.squaredNorm() - d * d.transpose());
  }
  return c;
}

struct RandomChainOptions {
  bool prismatic = true;  ///< mix in D joints
  bool xJoints = false;   ///< mix in the book's x-type joints (Alpha, A)
  bool actuators = true;  ///< random Jm, G, B, Tc
  bool randomBase = false;
};

/// Random chain per spec/20 §13: random DH (twists in {0, ±π/2} ∪ random), point-mass bodies,
/// random gravity direction.
inline Robot randomChain(unsigned seed, int n, RandomChainOptions o = {}) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), u01(0, 1);
  Robot r;
  r.name = "random" + std::to_string(seed);
  for (int i = 0; i < n; ++i) {
    DHJoint j;
    j.theta = kPi * u(rng);
    j.d = 0.4 * u(rng);
    j.a = 0.4 * u(rng);
    const double pick = u01(rng);
    j.alpha = pick < 0.2 ? 0.0 : pick < 0.4 ? kPi / 2 : pick < 0.6 ? -kPi / 2 : kPi * u(rng);
    const double tp = u01(rng);
    if (o.xJoints && tp < 0.2) j.variable = JointVariable::Alpha;
    else if (o.xJoints && tp < 0.35) j.variable = JointVariable::A;
    else if (o.prismatic && tp > 0.7) j.variable = JointVariable::D;
    else j.variable = JointVariable::Theta;
    r.joints.push_back(j);
    r.links.push_back(pointMassBody(rng));
    Actuator a;
    if (o.actuators) {
      a.Jm = 1e-4 * (1 + 9 * u01(rng));
      a.G = (u01(rng) < 0.5 ? -1 : 1) * (5 + 60 * u01(rng));
      a.B = 1e-4 * u01(rng);
      a.Tc_pos = 0.02 * u01(rng);
      a.Tc_neg = -0.02 * u01(rng);
    }
    r.actuators.push_back(a);
  }
  r.gravity = Vec3(u(rng), u(rng), u(rng)).normalized() * 9.81;
  if (o.randomBase) {
    r.base.R = Eigen::AngleAxisd(kPi * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    r.base.p = Vec3(u(rng), u(rng), u(rng));
  }
  return r;
}

inline VecX randomVector(std::mt19937& rng, int n, double scale = 1) {
  std::uniform_real_distribution<double> u(-scale, scale);
  VecX v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

/// Example 3.2 (Fig. 2.3): planar 2R arm, COM at l_ci from joint i along the link.
struct Planar2R {
  double l1 = 1.0, l2 = 0.8, lc1 = 0.5, lc2 = 0.4, m1 = 2.0, m2 = 1.5, I1 = 0.2, I2 = 0.1, g = 9.81;

  Robot robot() const {
    Robot r;
    r.name = "planar2r";
    const double l[2] = {l1, l2}, lc[2] = {lc1, lc2}, m[2] = {m1, m2}, I[2] = {I1, I2};
    for (int i = 0; i < 2; ++i) {
      DHJoint j;
      j.a = l[i];
      r.joints.push_back(j);
      LinkInertia L;
      L.mass = m[i];
      L.com = Vec3(-(l[i] - lc[i]), 0, 0);
      L.inertia = Eigen::Vector3d(0.05 + i, 0.07 + i, I[i]).asDiagonal();  // xx, yy do not enter
      r.links.push_back(L);
      r.actuators.push_back(Actuator{});
    }
    r.gravity = Vec3(0, -g, 0);  // y_0 up (3.80)
    return r;
  }
};

/// puma560 (standard DH, Corke's parameters), built by hand.
inline Robot puma560() {
  Robot r;
  r.name = "puma560";
  const double P = kPi / 2;
  const double dh[6][3] = {{0, 0, P}, {0, 0.4318, 0}, {0.15005, 0.0203, -P},
                           {0.4318, 0, P}, {0, 0, -P}, {0, 0, 0}};
  const double m[6] = {0, 17.4, 4.8, 0.82, 0.34, 0.09};
  const double com[6][3] = {{0, 0, 0}, {-0.3638, 0.006, 0.2275}, {-0.0203, -0.0141, 0.070},
                            {0, 0.019, 0}, {0, 0, 0}, {0, 0, 0.032}};
  const double I[6][3] = {{0, 0.35, 0}, {0.13, 0.524, 0.539}, {0.066, 0.086, 0.0125},
                          {1.8e-3, 1.3e-3, 1.8e-3}, {0.3e-3, 0.4e-3, 0.3e-3}, {0.15e-3, 0.15e-3, 0.04e-3}};
  const double act[6][5] = {{200e-6, -62.6111, 1.48e-3, 0.395, -0.435},
                            {200e-6, 107.815, 0.817e-3, 0.126, -0.071},
                            {200e-6, -53.7063, 1.38e-3, 0.132, -0.105},
                            {33e-6, 76.0364, 71.2e-6, 11.2e-3, -16.9e-3},
                            {33e-6, 71.923, 82.6e-6, 9.26e-3, -14.5e-3},
                            {33e-6, 76.686, 36.7e-6, 3.96e-3, -10.5e-3}};
  for (int i = 0; i < 6; ++i) {
    DHJoint j;
    j.d = dh[i][0];
    j.a = dh[i][1];
    j.alpha = dh[i][2];
    r.joints.push_back(j);
    LinkInertia L;
    L.mass = m[i];
    L.com = Vec3(com[i][0], com[i][1], com[i][2]);
    L.inertia = Vec3(I[i][0], I[i][1], I[i][2]).asDiagonal();
    r.links.push_back(L);
    r.actuators.push_back(Actuator{act[i][0], act[i][1], act[i][2], act[i][3], act[i][4]});
  }
  r.gravity = Vec3(0, 0, -9.81);
  return r;
}

}  // namespace trajkit::test

#pragma once
// Hand-built chains and finite-difference oracles for the differential-kinematics and numeric-IK
// tests (the catalogue robots are used as well when the io module is built).
#include <cmath>
#include <initializer_list>
#include <random>
#include <string>
#include <vector>

#include "trajkit/kinematics/forward.hpp"
#include "trajkit/model/robot.hpp"

#ifdef TRAJKIT_HAVE_IO_MODEL
#include "trajkit/io/robot_file.hpp"
#endif

namespace trajkit::kintest {

constexpr double kPi = 3.14159265358979323846;

inline DHJoint row(double theta, double d, double a, double alpha, JointVariable v = JointVariable::Theta) {
  DHJoint j;
  j.theta = theta;
  j.d = d;
  j.a = a;
  j.alpha = alpha;
  j.variable = v;
  return j;
}

inline Robot chain(const std::string& name, std::vector<DHJoint> joints) {
  Robot r;
  r.name = name;
  r.joints = std::move(joints);
  r.links.resize(r.joints.size());
  r.actuators.resize(r.joints.size());
  return r;
}

/// The real PUMA 560 (standard DH; d, a, α per link as in the task brief).
inline Robot puma560() {
  const double h = kPi / 2;
  return chain("puma560", {row(0, 0, 0, h), row(0, 0, 0.4318, 0), row(0, 0.15005, 0.0203, -h),
                           row(0, 0.4318, 0, h), row(0, 0, 0, -h), row(0, 0, 0, 0)});
}

inline Robot planar2r(double l1 = 1, double l2 = 1) { return chain("planar2r", {row(0, 0, l1, 0), row(0, 0, l2, 0)}); }

/// Stanford arm (Table 1.1, d2 = 0.154) + Euler wrist (Table 1.2): R R T R R R.
inline Robot stanfordEuler() {
  const double h = kPi / 2;
  return chain("stanford+euler", {row(0, 0, 0, -h), row(0, 0.154, 0, h), row(0, 0.3, 0, 0, JointVariable::D),
                                  row(0, 0, 0, -h), row(0, 0, 0, h), row(0, 0, 0, 0)});
}

/// IBM RS-7565 (q1 = a1, an x-type prismatic joint) + RPY wrist (q6 = α6, an x-type revolute
/// joint), with a tool offset: both special joints of §3.4 in one chain.
inline Robot ibmRpy() {
  const double h = kPi / 2;
  Robot r = chain("ibm+rpy", {row(0, 0, 0.2, -h, JointVariable::A), row(0, 0.1, 0, h, JointVariable::D),
                              row(0, 0.3, 0, 0, JointVariable::D), row(0, 0, 0, -h), row(0, 0, 0, h),
                              row(0, 0, 0, 0, JointVariable::Alpha)});
  r.tool = Frame(rotX(0.3) * rotZ(-0.2), Vec3(0.02, -0.01, 0.12));
  return r;
}

/// A 7-joint redundant arm (LBR-iiwa-like DH, a = 0).
inline Robot sevenJoint() {
  const double h = kPi / 2;
  Robot r = chain("seven", {row(0, 0.34, 0, -h), row(0, 0, 0, h), row(0, 0.4, 0, h), row(0, 0, 0, -h),
                            row(0, 0.4, 0, -h), row(0, 0, 0, h), row(0, 0.126, 0, 0)});
  for (auto& j : r.joints) {
    j.limits.q_min = -2.9;
    j.limits.q_max = 2.9;
  }
  return r;
}

/// A random chain mixing all four joint variables with random DH constants, base and tool frames.
inline Robot randomChain(std::mt19937& rng, int m) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::uniform_int_distribution<int> type(0, 3);
  std::vector<DHJoint> joints;
  for (int i = 0; i < m; ++i)
    joints.push_back(row(kPi * U(rng), 0.5 * U(rng), 0.5 * U(rng), kPi * U(rng), static_cast<JointVariable>(type(rng))));
  Robot r = chain("random", joints);
  const Vec3 axis1 = Vec3(U(rng), U(rng), U(rng)).normalized(), axis2 = Vec3(U(rng), U(rng), U(rng)).normalized();
  r.base = Frame(rotAxis(axis1, 2.0 * U(rng)), Vec3(U(rng), U(rng), U(rng)));
  r.tool = Frame(rotAxis(axis2, 2.0 * U(rng)), 0.2 * Vec3(U(rng), U(rng), U(rng)));
  return r;
}

/// Hand-built chains, plus every catalogue robot when the io module is available.
inline std::vector<Robot> testRobots() {
  std::vector<Robot> robots = {puma560(), planar2r(0.7, 0.4), stanfordEuler(), ibmRpy(), sevenJoint()};
  std::mt19937 rng(7);
  for (int m : {1, 3, 6, 8}) robots.push_back(randomChain(rng, m));
#ifdef TRAJKIT_HAVE_IO_MODEL
  for (const CatalogueEntry& e : catalogue()) robots.push_back(loadRobot(e.name));
#endif
  return robots;
}

inline VecX vec(std::initializer_list<double> values) {
  VecX v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

/// Random joint vector: angles in (−π, π], prismatic values in [−0.5, 0.5] m.
inline VecX randomQ(const Robot& r, std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  VecX q(r.dof());
  for (int i = 0; i < r.dof(); ++i) q[i] = (r.joints[i].revolute() ? kPi : 0.5) * scale * U(rng);
  return q;
}

inline VecX randomVec(int n, std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  VecX v(n);
  for (int i = 0; i < n; ++i) v[i] = scale * U(rng);
  return v;
}

/// Central-difference Jacobian of FK (point/axes: flange origin in K_0): linear part from p,
/// angular part from vex(∂A/∂q_i Aᵀ)   (spec/10 §15.2 item 16).
inline Mat6X finiteDifferenceJacobian(const Robot& r, const VecX& q, double h = 1e-6) {
  Mat6X J(6, r.dof());
  const Frame T = flangeFrame(r, q);
  for (int i = 0; i < r.dof(); ++i) {
    VecX qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Frame Tp = flangeFrame(r, qp), Tm = flangeFrame(r, qm);
    const Mat3 dA = (Tp.R - Tm.R) / (2 * h);
    J.col(i) << (Tp.p - Tm.p) / (2 * h), vex(Mat3(dA * T.R.transpose()));
  }
  return J;
}

}  // namespace trajkit::kintest

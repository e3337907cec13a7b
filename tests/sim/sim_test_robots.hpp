#pragma once
// Small models and controllers shared by the simulation tests.
#include <cmath>
#include <vector>

#include "trajkit/core/error.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/model/robot.hpp"
#include "trajkit/sim/controller.hpp"

namespace trajkit::simtest {

/// A physical pendulum: a uniform rod of mass m and length l hinged at one end, swinging in
/// the x–y plane (joint axis z0) with gravity −9.81 along y. The DH origin K_1 is at the rod's
/// tip, so its centre of mass is at (−l/2, 0, 0) in K_1. q = −π/2 hangs straight down.
struct Pendulum {
  double m = 1.5, l = 0.8;  // kg, m
  double Jm = 0, G = 1, B = 0;  // actuator: rotor inertia, gear ratio, viscous friction

  double pivotInertia() const { return m * l * l / 3; }  // m l²/12 + m (l/2)²
  double armature() const { return G * G * Jm; }
  double gravityMoment() const { return m * 9.81 * l / 2; }  // m g l_c

  Robot robot() const {
    Robot r;
    r.name = "pendulum";
    r.gravity = Vec3(0, -9.81, 0);
    DHJoint j;
    j.a = l;
    r.joints = {j};
    LinkInertia link;
    link.mass = m;
    link.com = Vec3(-l / 2, 0, 0);
    link.inertia = Vec3(0, m * l * l / 12, m * l * l / 12).asDiagonal();
    r.links = {link};
    Actuator a;
    a.Jm = Jm;
    a.G = G;
    a.B = B;
    r.actuators = {a};
    return r;
  }
};

/// τ = 0 at every control instant.
class ZeroTorque final : public Controller {
 public:
  void compute(double, const VecX&, const VecX&, VecX& tau) override { tau.setZero(); }
};

inline Robot puma560() { return loadRobot("puma560"); }
inline Robot planar2r() { return loadRobot("planar2r"); }

/// A well-conditioned puma560 configuration away from the wrist singularity (q5 ≠ 0).
inline VecX pumaPose() {
  VecX q(6);
  q << 0.2, -0.6, 0.9, 0.3, 0.8, -0.4;
  return q;
}

}  // namespace trajkit::simtest

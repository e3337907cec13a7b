#include "trajkit/planning/task_frames.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "trajkit/core/error.hpp"
#include "trajkit/core/rotation.hpp"

namespace trajkit {

ConveyorModel ConveyorModel::planar(double phiConv, const Vec3& bConv) {
  ConveyorModel c;
  c.A_B_CONV = rotZ(phiConv);                                      // (4.119)
  c.e_CONV = Vec3(std::cos(phiConv), std::sin(phiConv), 0.0);      // (4.120)
  c.b_CONV = bConv;
  return c;
}

Frame ConveyorModel::T_B_CONV(double s) const { return Frame(A_B_CONV, b_CONV + e_CONV * s); }

void ConveyorModel::validate() const {
  if (std::abs(e_CONV.norm() - 1.0) > 1e-9)
    throwBadInput("conveyor direction e_CONV must be a unit vector (norm " +
                  std::to_string(e_CONV.norm()) + ")");
  if ((A_B_CONV.transpose() * A_B_CONV - Mat3::Identity()).norm() > 1e-9 ||
      A_B_CONV.determinant() < 0)
    throwBadInput("conveyor orientation A_B_CONV must be a rotation matrix");
}

ConveyorSignal conveyorProfile(double s0, double v, double a) {
  return [=](double t) { return ConveyorState{s0 + v * t + 0.5 * a * t * t, v + a * t, a}; };
}

ConveyorSignal conveyorStopping(double s0, double v, double tStop, double decel) {
  if (!(decel > 0)) throwBadInput("conveyorStopping: the deceleration must be positive");
  const double tRest = tStop + std::abs(v) / decel;
  const double a = v > 0 ? -decel : decel;
  return [=](double t) {
    if (t <= tStop) return ConveyorState{s0 + v * t, v, 0.0};
    const double u = std::min(t, tRest) - tStop;
    const double s = s0 + v * tStop + v * u + 0.5 * a * u * u;
    if (t >= tRest) return ConveyorState{s, 0.0, 0.0};
    return ConveyorState{s, v + a * u, a};
  };
}

CoordFrame CoordFrame::stationary(const Frame& T_0_coord) {
  CoordFrame c;
  c.fixed = T_0_coord;
  return c;
}

CoordFrame CoordFrame::onConveyor(const Frame& T_B_0, const ConveyorModel& conveyor,
                                  const Frame& T_CONV_X) {
  conveyor.validate();
  CoordFrame c;
  c.conveyor = conveyor;
  c.T_B_0 = T_B_0;
  c.T_CONV_X = T_CONV_X;
  return c;
}

Frame CoordFrame::at(double s) const {
  if (!conveyor) return fixed;
  return T_B_0.inverse() * conveyor->T_B_CONV(s) * T_CONV_X;  // (4.2) [FIX-E1]
}

Vec3 CoordFrame::originVelocity(double sd) const {
  if (!conveyor) return Vec3::Zero();
  return T_B_0.R.transpose() * conveyor->e_CONV * sd;  // first term of (4.124), (4.121)
}

Vec3 CoordFrame::originAcceleration(double sdd) const {
  if (!conveyor) return Vec3::Zero();
  return T_B_0.R.transpose() * conveyor->e_CONV * sdd;  // first term of (4.125), (4.122)
}

CoordFrame TaskGraph::coord() const {
  return CoordFrame::onConveyor(T_B_0, conveyor, T_CONV_BLOCK * T_BLOCK_HOLE);
}

Frame TaskGraph::T0mChain(double s) const {
  return T_B_0.inverse() * conveyor.T_B_CONV(s) * T_CONV_BLOCK * T_BLOCK_HOLE * T_HOLE_OBJ *
         T_E_OBJ.inverse() * T_m_E.inverse();  // (4.1)
}

Frame TaskGraph::T0mCompact(double s) const {
  return flangeGoal(coord().at(s), pos(), tool(true));  // (4.5)
}

Frame reexpress(const Frame& coordSrc, const Frame& pos, const Frame& toolSrc,
                const Frame& coordDst, const Frame& toolDst) {
  return coordDst.inverse() * coordSrc * pos * toolSrc.inverse() * toolDst;  // (4.71)
}

Frame conveyorTransfer(const Frame& coordS2, const Frame& coordS1, const Frame& T0mS1) {
  return coordS2 * coordS1.inverse() * T0mS1;  // (4.6)
}

}  // namespace trajkit

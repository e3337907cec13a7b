#include "trajkit/core/axis_angle.hxx"

namespace trajkit {

const char* toString(AxisAngleStatus status) {
  switch (status) {
    case AxisAngleStatus::Ok: return "ok";
    case AxisAngleStatus::AnyAxis: return "any axis (phi = 0)";
    case AxisAngleStatus::HalfTurn: return "half turn (phi = pi, t and -t)";
  }
  return "?";
}

template AxisAngleT<double> axisAngle(const Mat3T<double>&, const AxisAngleOptions&);
template Vec3T<double> rotationVector(const Mat3T<double>&);
template Mat3T<double> rotationFromVector(const Vec3T<double>&);

}  // namespace trajkit

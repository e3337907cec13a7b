#include "trajkit/underactuated/references.hpp"

#include <Eigen/Geometry>

#include "trajkit/core/error.hpp"

namespace trajkit::underactuated {

void CosineRamp::evaluate(double t, double& s, double& sd, double& sdd) const {
  if (t > T) {  // at t = T itself the ramp formula (its s̈ jumps there; the end belongs to the ramp)
    s = 1;
    sd = sdd = 0;
    return;
  }
  if (t <= 0) {
    s = sd = 0;
    sdd = M_PI * M_PI / (2 * T * T);
    return;
  }
  const double w = M_PI / T;
  s = 0.5 * (1 - std::cos(w * t));
  sd = 0.5 * w * std::sin(w * t);
  sdd = 0.5 * w * w * std::cos(w * t);
}

RampPath::RampPath(const Vec2& from, const Vec2& to, double T) : from_(from), to_(to), ramp_{T} {
  if (!(T > 0)) throwBadInput("a ramp needs a positive duration");
}

void RampPath::evaluate(double t, Vec2& p, Vec2& v, Vec2& a) const {
  double s, sd, sdd;
  ramp_.evaluate(t, s, sd, sdd);
  const Vec2 d = to_ - from_;
  p = from_ + s * d;
  v = sd * d;
  a = sdd * d;
}

ArcPath::ArcPath(const Vec2& start, const Vec2& centre, double angle, double T)
    : start_(start), centre_(centre), angle_(angle), ramp_{T} {
  if (!(T > 0)) throwBadInput("an arc needs a positive duration");
}

void ArcPath::evaluate(double t, Vec2& p, Vec2& v, Vec2& a) const {
  double s, sd, sdd;
  ramp_.evaluate(t, s, sd, sdd);
  const double phi = angle_ * s, phid = angle_ * sd, phidd = angle_ * sdd;
  const Vec2 r = Eigen::Rotation2Dd(phi) * (start_ - centre_);
  const Vec2 Er(-r[1], r[0]);  // E r, d/dφ of R(φ) r0
  p = centre_ + r;
  v = phid * Er;
  a = phidd * Er - phid * phid * r;
}

}  // namespace trajkit::underactuated

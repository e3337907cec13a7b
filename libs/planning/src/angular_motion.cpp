#include "trajkit/planning/angular_motion.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "trajkit/core/euler.hpp"
#include "trajkit/core/rotation.hpp"

namespace trajkit {

Vec3 axisAngleOmega(const Vec3& t, const Vec3& td, double theta, double thetad) {
  // (4.109)
  return t * thetad + (1.0 - std::cos(theta)) * t.cross(td) + std::sin(theta) * td;
}

Vec3 axisAngleEpsilon(const Vec3& t, const Vec3& td, const Vec3& tdd, double theta,
                      double thetad, double thetadd) {
  // d/dt (4.109), S9 [DER]
  const double c = std::cos(theta), s = std::sin(theta);
  return t * thetadd + td * thetad + s * thetad * t.cross(td) + (1.0 - c) * t.cross(tdd) +
         c * thetad * td + s * tdd;
}

namespace {

// Coefficients of J_l(r) = I + a[r×] + b[r×]² and a′(φ)/φ, b′(φ)/φ (for ȧ = (a′/φ)·rᵀr′).
struct JlCoefficients {
  double a, b, ap, bp;
};

JlCoefficients jlCoefficients(double phi, double smallAngle) {
  const double p2 = phi * phi;
  if (phi < smallAngle) {  // Taylor series; truncation error O(φ⁴) relative
    return {0.5 - p2 / 24.0 + p2 * p2 / 720.0, 1.0 / 6.0 - p2 / 120.0 + p2 * p2 / 5040.0,
            -1.0 / 12.0 + p2 / 180.0, -1.0 / 60.0 + p2 / 1260.0};
  }
  const double c = std::cos(phi), s = std::sin(phi), p3 = p2 * phi, p4 = p2 * p2;
  const double a = (1.0 - c) / p2, b = (phi - s) / p3;
  const double da = (phi * s - 2.0 * (1.0 - c)) / p3;
  const double db = (1.0 - c) / p3 - 3.0 * (phi - s) / p4;
  return {a, b, da / phi, db / phi};
}

}  // namespace

AngularMotion rotationVectorMotionJl(const Vec3& r, const Vec3& rd, const Vec3& rdd,
                                     double smallAngle) {
  const JlCoefficients k = jlCoefficients(r.norm(), smallAngle);
  const Vec3 rxrd = r.cross(rd);
  const Vec3 rxrxrd = r.cross(rxrd);
  AngularMotion m;
  m.omega = rd + k.a * rxrd + k.b * rxrxrd;
  const double rdotrd = r.dot(rd);
  m.epsilon = rdd + k.a * r.cross(rdd) + k.b * r.cross(r.cross(rdd)) + k.ap * rdotrd * rxrd +
              k.bp * rdotrd * rxrxrd + k.b * rd.cross(rxrd);
  return m;
}

AngularMotion rotationVectorMotion(const Vec3& r, const Vec3& rd, const Vec3& rdd,
                                   double smallAngle) {
  const double phi = r.norm();
  if (phi < smallAngle) return rotationVectorMotionJl(r, rd, rdd, smallAngle);
  // S9 [DER]: r = tφ with ‖t‖ = 1
  const Vec3 t = r / phi;
  const double phid = t.dot(rd);
  const Vec3 td = (rd - t * phid) / phi;
  const double phidd = td.dot(rd) + t.dot(rdd);
  const Vec3 tdd = (rdd - 2.0 * td * phid - t * phidd) / phi;
  return {axisAngleOmega(t, td, phi, phid), axisAngleEpsilon(t, td, tdd, phi, phid, phidd)};
}

Mat3 eulerZYZRateMatrixDot(double phi, double theta, double phid, double thetad) {
  // S1.3, rows 4–6 of (2.100)
  const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta);
  Mat3 j;
  j << 0, -cf * phid, -sf * st * phid + cf * ct * thetad,  //
      0, -sf * phid, cf * st * phid + sf * ct * thetad,    //
      0, 0, -st * thetad;
  return j;
}

AngularMotion eulerZYZMotion(const Vec3& e, const Vec3& ed, const Vec3& edd) {
  const Mat3 j = eulerRatesMatrix(e[0], e[1]);  // S1.3, (2.91)
  const Mat3 jd = eulerZYZRateMatrixDot(e[0], e[1], ed[0], ed[1]);
  return {j * ed, j * edd + jd * ed};
}

Mat3 paulRateMatrix(double phi, double theta) {
  // (4.114)
  const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta);
  Mat3 m;
  m << -cf * st, -sf, cf * st,  //
      -sf * st, cf, sf * st,    //
      1.0 - ct, 0, ct;
  return m;
}

Mat3 paulRateMatrixDot(double phi, double theta, double phid, double thetad) {
  // (4.115)
  const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta);
  Mat3 m;
  m << sf * st * phid - cf * ct * thetad, -cf * phid, -sf * st * phid + cf * ct * thetad,  //
      -cf * st * phid - sf * ct * thetad, -sf * phid, cf * st * phid + sf * ct * thetad,   //
      st * thetad, 0, -st * thetad;
  return m;
}

AngularMotion paulDriveMotion(const Vec3& ang, const Vec3& angd, const Vec3& angdd) {
  const Mat3 m = paulRateMatrix(ang[0], ang[1]);
  const Mat3 md = paulRateMatrixDot(ang[0], ang[1], angd[0], angd[1]);
  return {m * angd, m * angdd + md * angd};
}

FrameRates flangeRates(const Vec3& coordOriginVel, const Vec3& coordOriginAcc,
                       const Mat3& Astar, const Mat3& Rrel, const Vec3& dp, const Vec3& ddp,
                       const Vec3& omega1, const Vec3& epsilon1, const Frame& tool) {
  const Vec3 p1 = Rrel * (-(tool.R.transpose() * tool.p));  // (4.123)
  FrameRates out;
  out.v = coordOriginVel + Astar * (dp + omega1.cross(p1));                        // (4.124)
  out.a = coordOriginAcc +
          Astar * (ddp + epsilon1.cross(p1) + omega1.cross(omega1.cross(p1)));    // (4.125)
  out.omega = Astar * omega1;                                                     // (4.126)
  out.epsilon = Astar * epsilon1;                                                 // (4.127)
  return out;
}

}  // namespace trajkit

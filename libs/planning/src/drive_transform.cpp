#include "trajkit/planning/drive_transform.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "trajkit/core/angle.hpp"
#include "trajkit/core/rotation.hpp"

namespace trajkit {

Vec3 driveAxis(double phi) { return Vec3(-std::sin(phi), std::cos(phi), 0.0); }

Mat3 driveAxisRotation(double phi, double theta) {
  // Columns R_{·1}, R_{·2}, R_{·3} of Rot(t, ϑ), t = (−S_φ, C_φ, 0), V = V_ϑ   (4.95)
  const double sf = std::sin(phi), cf = std::cos(phi), st = std::sin(theta),
               ct = std::cos(theta), v = 1.0 - ct;
  Mat3 r;
  r << sf * sf * v + ct, -sf * cf * v, cf * st,  //
      -sf * cf * v, cf * cf * v + ct, sf * st,   //
      -cf * st, -sf * st, ct;
  return r;
}

Mat3 driveRotation(double phi, double theta, double psi) {
  // (4.96): columns C_ψR₁ + S_ψR₂, −S_ψR₁ + C_ψR₂, R₃
  const Mat3 r = driveAxisRotation(phi, theta);
  const double cp = std::cos(psi), sp = std::sin(psi);
  Mat3 d;
  d.col(0) = cp * r.col(0) + sp * r.col(1);
  d.col(1) = -sp * r.col(0) + cp * r.col(1);
  d.col(2) = r.col(2);
  return d;
}

Frame driveMatrix(const DriveParams& d) {
  return Frame(driveRotation(d.phi, d.theta, d.psi), d.position());  // (4.91), (4.96)
}

DriveParams driveFromFrames(const Frame& P1, const Frame& P2, double degenerateTol) {
  // (4.97): the entries of P₁⁻¹P₂ are the dot products of the columns l, m, n.
  const Vec3 l1 = P1.R.col(0), m1 = P1.R.col(1), n1 = P1.R.col(2);
  const Vec3 l2 = P2.R.col(0), m2 = P2.R.col(1), n2 = P2.R.col(2);
  const Vec3 dp = P2.p - P1.p;
  DriveParams d;
  d.x = l1.dot(dp);  // (4.98)
  d.y = m1.dot(dp);  // (4.99)
  d.z = n1.dot(dp);  // (4.100)
  const double ln = l1.dot(n2), mn = m1.dot(n2), nn = n1.dot(n2);
  if (std::hypot(ln, mn) < degenerateTol) {
    d.phi = 0.0;  // atan2(0, 0): the axis is undefined, Rot(t, 0) = I for any t
    d.axisDefined = false;
  } else {
    d.phi = std::atan2(mn, ln);  // (4.101) [E10]
  }
  const double cf = std::cos(d.phi), sf = std::sin(d.phi);
  const double st = cf * ln + sf * mn;  // (4.102a)
  d.theta = std::atan2(st, nn);         // (4.102b)
  const double ct = std::cos(d.theta), stt = std::sin(d.theta), v = 1.0 - ct;
  const double a = -sf * cf * v, b = cf * cf * v + ct, c = -sf * stt;  // R_{·2}
  const double sp = a * l1.dot(l2) + b * m1.dot(l2) + c * n1.dot(l2);  // (4.103a)
  const double cp = a * l1.dot(m2) + b * m1.dot(m2) + c * n1.dot(m2);  // (4.103b)
  d.psi = std::atan2(sp, cp);
  return d;
}

bool applyAxisFlip(DriveParams& Bprime, DriveParams& C) {
  if (!Bprime.axisDefined && C.axisDefined) Bprime.phi = C.phi;
  if (!C.axisDefined && Bprime.axisDefined) C.phi = Bprime.phi;
  if (!Bprime.axisDefined && !C.axisDefined) Bprime.phi = C.phi = 0.0;
  // Step 1: d ∈ (−π, π] by shifting φ_B′ by a multiple of 2π (t unchanged).
  const double d = wrapAngle(C.phi - Bprime.phi);
  Bprime.phi = C.phi - d;
  // Step 2: the flip of fig. 4.9.
  if (std::abs(d) > kPi / 2) {
    Bprime.phi += d > 0 ? kPi : -kPi;
    Bprime.theta = -Bprime.theta;
    return true;
  }
  return false;
}

}  // namespace trajkit

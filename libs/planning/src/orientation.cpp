#include "trajkit/planning/orientation.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "trajkit/core/angle.hpp"
#include "trajkit/core/axis_angle.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/core/euler.hpp"
#include "trajkit/core/rotation.hpp"
#include "trajkit/planning/angular_motion.hpp"

namespace trajkit {

const char* toString(OrientationMode mode) {
  switch (mode) {
    case OrientationMode::EulerZYZ: return "euler_zyz";
    case OrientationMode::SingleAxis: return "single_axis";
    case OrientationMode::TwoAxis: return "two_axis";
    case OrientationMode::RotVecQuartic: return "rotvec_quartic";
    case OrientationMode::PaulDrive: return "paul";
  }
  return "?";
}

OrientationMode orientationModeFromString(const std::string& name) {
  for (OrientationMode m : {OrientationMode::EulerZYZ, OrientationMode::SingleAxis,
                            OrientationMode::TwoAxis, OrientationMode::RotVecQuartic,
                            OrientationMode::PaulDrive})
    if (name == toString(m)) return m;
  throwBadInput("unknown orientation mode '" + name +
                "' (expected euler_zyz, single_axis, two_axis, rotvec_quartic or paul)");
}

namespace {

// a + 2πk closest to ref
double unwrapNear(double a, double ref) { return ref + angleDiff(a, ref); }

Vec3 unwrapNear(const Vec3& e, const Vec3& ref) {
  return Vec3(unwrapNear(e[0], ref[0]), unwrapNear(e[1], ref[1]), unwrapNear(e[2], ref[2]));
}

}  // namespace

Vec3 eulerZYZNear(const Mat3& R, const Vec3& reference) {
  const std::optional<Vec3> prev = reference;
  Vec3 best = Vec3::Zero();
  double bestDist = INFINITY;
  for (AngleBranch b : {AngleBranch::Positive, AngleBranch::Negative}) {
    const Vec3 e = unwrapNear(eulerZYZInverse(R, b, prev).angles, reference);
    const double d = (e - reference).norm();
    if (d < bestDist) {
      bestDist = d;
      best = e;
    }
  }
  return best;
}

OrientationSegment::OrientationSegment(OrientationMode mode, BlendKind kind,
                                       const Mat3& A_Bprime, const Mat3& A_B, const Mat3& A_C,
                                       double tau, double T)
    : mode_(mode), kind_(mode == OrientationMode::RotVecQuartic ? BlendKind::Quartic : kind),
      tau_(tau), T_(T), A_B_(A_B) {
  if (!(tau > 0) || !(T >= 2 * tau))
    throwBadInput("orientation segment needs τ > 0 and T ≥ 2τ (τ = " + std::to_string(tau) +
                  ", T = " + std::to_string(T) + ")");
  aAlpha_ = rotationVector(Mat3(A_B.transpose() * A_Bprime));  // (4.50), (4.75)
  bBeta_ = rotationVector(Mat3(A_B.transpose() * A_C));        // (4.51), (4.76)
  switch (mode_) {
    case OrientationMode::SingleAxis:
    case OrientationMode::RotVecQuartic:
      // (4.54)/(4.81): the blend with B′ := aα, B := 0, C := bβ
      vec_ = BlendSegment<Vec3>::fromPoints(kind_, aAlpha_, Vec3::Zero(), bBeta_, tau, T);
      break;
    case OrientationMode::TwoAxis: {
      // (4.58b): α(t) from α → 0 → 0, β(t) from 0 → 0 → β (the same blend, split by axis)
      const double alpha = aAlpha_.norm(), beta = bBeta_.norm();
      if (alpha > 0) axisA_ = aAlpha_ / alpha;
      if (beta > 0) axisB_ = bBeta_ / beta;
      s1_ = BlendSegment<double>::fromPoints(kind_, alpha, 0.0, 0.0, tau, T);
      s2_ = BlendSegment<double>::fromPoints(kind_, 0.0, 0.0, beta, tau, T);
      break;
    }
    case OrientationMode::EulerZYZ: {
      // §4.5 (i): the fictitious joints φ, ϑ, ψ, each representation chosen next to the previous
      const Vec3 eBp = eulerZYZInverse(A_Bprime).angles;
      const Vec3 eB = eulerZYZNear(A_B, eBp);
      const Vec3 eC = eulerZYZNear(A_C, eB);
      vec_ = BlendSegment<Vec3>::fromPoints(kind_, eBp, eB, eC, tau, T);
      break;
    }
    case OrientationMode::PaulDrive: {
      // (4.92), (4.94): D(−τ) = A_B⁻¹A_B′, D(T) = A_B⁻¹A_C (rotational parts; the position is
      // the ordinary blend, see cartesian_planner.hpp), then S8.3's axis rules
      driveBp_ = driveFromFrames(Frame::Rot(A_B), Frame::Rot(A_Bprime));
      driveC_ = driveFromFrames(Frame::Rot(A_B), Frame::Rot(A_C));
      flipped_ = applyAxisFlip(driveBp_, driveC_);
      // Table 4.1: ϑ, ψ go value_B′ → 0 → value_C
      s1_ = BlendSegment<double>::fromPoints(kind_, driveBp_.theta, 0.0, driveC_.theta, tau, T);
      s2_ = BlendSegment<double>::fromPoints(kind_, driveBp_.psi, 0.0, driveC_.psi, tau, T);
      break;
    }
  }
}

OrientationSample OrientationSegment::evaluate(double t) const {
  OrientationSample out;
  switch (mode_) {
    case OrientationMode::SingleAxis:
    case OrientationMode::RotVecQuartic: {
      const Vec3 r = vec_.pos(t), rd = vec_.vel(t), rdd = vec_.acc(t);
      const AngularMotion m = rotationVectorMotion(r, rd, rdd);  // S9 Ex. 4.2 [DER]
      out.R = A_B_ * rotationFromVector(r);                      // (4.58a), (4.82)
      out.omega = A_B_ * m.omega;
      out.epsilon = A_B_ * m.epsilon;
      break;
    }
    case OrientationMode::TwoAxis: {
      const double al = s1_.pos(t), ald = s1_.vel(t), aldd = s1_.acc(t);
      const double be = s2_.pos(t), bed = s2_.vel(t), bedd = s2_.acc(t);
      const Mat3 Ra = rotAxis(axisA_, al);
      const Vec3 bRot = Ra * axisB_;  // b in the fixed frame after the first rotation
      out.R = A_B_ * Ra * rotAxis(axisB_, be);  // (4.58b)
      // composition rule ω = ω_{R1} + R1 ω_{R2} (Ex. 4.3), and its derivative
      const Vec3 w1 = axisA_ * ald, w2 = bRot * bed;
      out.omega = A_B_ * (w1 + w2);
      out.epsilon = A_B_ * (axisA_ * aldd + bRot * bedd + w1.cross(w2));
      break;
    }
    case OrientationMode::EulerZYZ: {
      const Vec3 e = vec_.pos(t), ed = vec_.vel(t), edd = vec_.acc(t);
      const AngularMotion m = eulerZYZMotion(e, ed, edd);  // Ex. 4.1, S1.3
      out.R = eulerZYZ(e[0], e[1], e[2]);                  // (1.65)
      out.omega = m.omega;
      out.epsilon = m.epsilon;
      break;
    }
    case OrientationMode::PaulDrive: {
      // (4.104): φ linear on [−τ, τ), then held at φ_C (φ̇ switches off at τ)
      double phi = driveC_.phi, phid = 0.0;
      if (t < tau_) {
        phid = (driveC_.phi - driveBp_.phi) / (2 * tau_);
        phi = driveBp_.phi + phid * (t + tau_);
      }
      const Vec3 ang(phi, s1_.pos(t), s2_.pos(t));
      const Vec3 angd(phid, s1_.vel(t), s2_.vel(t));
      const Vec3 angdd(0.0, s1_.acc(t), s2_.acc(t));
      const AngularMotion m = paulDriveMotion(ang, angd, angdd);  // (4.114), (4.115)
      out.R = A_B_ * driveRotation(ang[0], ang[1], ang[2]);      // (4.89), (4.96)
      out.omega = A_B_ * m.omega;
      out.epsilon = A_B_ * m.epsilon;
      break;
    }
  }
  return out;
}

double OrientationSegment::travelAngle(OrientationMode mode, const Mat3& A_Bprime,
                                       const Mat3& A_B, const Mat3& A_C) {
  switch (mode) {
    case OrientationMode::SingleAxis:
    case OrientationMode::RotVecQuartic:
    case OrientationMode::TwoAxis:
      return axisAngle(Mat3(A_B.transpose() * A_C)).phi;  // β of (4.51)
    case OrientationMode::EulerZYZ: {
      const Vec3 eB = eulerZYZNear(A_B, eulerZYZInverse(A_Bprime).angles);
      const Vec3 eC = eulerZYZNear(A_C, eB);
      return (eC - eB).cwiseAbs().sum();
    }
    case OrientationMode::PaulDrive: {
      const DriveParams c = driveFromFrames(Frame::Rot(A_B), Frame::Rot(A_C));
      return std::hypot(c.theta, c.psi);  // S8.3 timing rule
    }
  }
  return 0.0;
}

}  // namespace trajkit

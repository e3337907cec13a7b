// SCARA: the T R R arm of Table 1.1 (Ex. 1.14) plus a tool roll joint about z, 4 DOF.
// With C4 = Trans(z,d4)·Trans(x,a4)·Rot(x,α4), the constant part of the roll row, and the
// constant θ of the prismatic row removed, T' = Rot(z,−θ1)·T_{0,4}·C4⁻¹ = T_{0,3}·Rot(z,θ4), and by
// (1.149) T' = [[Rot(z, θ2+θ3+θ4), (a2 C2 + a3 C23, a2 S2 + a3 S23, d1 + d2 + d3)], [0, 1]].
// So the target's orientation must be a rotation about z0; the planar 2R part is the law of
// cosines with two elbow branches.
#include <cmath>
#include <vector>

#include "analytic_ik_common.hpp"
#include "trajkit/core/angle.hpp"
#include "trajkit/kinematics/forward.hpp"

namespace trajkit {
namespace analytic_ik {

void checkScara(const Context& ctx) {
  ctx.requireDof(4);
  ctx.requireVariable(0, JointVariable::D);
  ctx.requireVariable(1, JointVariable::Theta);
  ctx.requireVariable(2, JointVariable::Theta);
  ctx.requireVariable(3, JointVariable::Theta);
  ctx.requireAlpha(0, 0);
  ctx.requireAlpha(1, 0);
  ctx.requireAlpha(2, 0);
  ctx.requireZero(0, "a");
  ctx.requireNonZero(1, "a");
  ctx.requireNonZero(2, "a");
}

std::string scaraIndicators(const Context& ctx, const VecX& q) {
  checkScara(ctx);
  const double t3 = q[2] + offsetOf(ctx.robot.joints[2]);
  return branchString({{"d3", signOf(std::sin(t3))}});
}

}  // namespace analytic_ik

using namespace analytic_ik;

IkResult scaraInverse(const Robot& robot, const Frame& T_BE, const AnalyticIkOptions& options) {
  Context ctx(robot, options, "scara");
  checkScara(ctx);
  const std::vector<DHJoint>& J = robot.joints;
  const double a2 = J[1].a, a3 = J[2].a, dz = J[1].d + J[2].d;

  const Frame C4 = dhRaw(J[3], 0.0);  // Rot(z,0)·Trans(z,d4)·Trans(x,a4)·Rot(x,α4)
  const Frame T = Frame::Rot(rotZ(-J[0].theta)) * ctx.flange(T_BE) * C4.inverse();

  std::vector<Candidate> out;
  // The orientation must be Rot(z, φ): its z column must be z0.
  const Vec3 z = T.R.col(2);
  const double tilt = std::atan2(std::hypot(z.x(), z.y()), z.z());
  if (tilt > ctx.options.angle_tol) {
    ctx.notes.push_back("the target orientation is not a rotation about z0 (its z axis is tilted by " +
                        std::to_string(rad2deg(tilt)) + " deg); a SCARA cannot reach it");
    return finishSolutions(ctx, T_BE, std::move(out));
  }
  const double phi = std::atan2(T.R(1, 0), T.R(0, 0));  // θ2 + θ3 + θ4
  const double x = T.p.x(), y = T.p.y();
  const double d1 = T.p.z() - dz;
  const double r2 = x * x + y * y;
  double C3 = (r2 - a2 * a2 - a3 * a3) / (2 * a2 * a3);
  const double band = ctx.options.reach_tol * std::max(1.0, (r2 + a2 * a2 + a3 * a3) / std::abs(2 * a2 * a3));
  if (std::abs(C3) > 1 + band) {
    ctx.notes.push_back("the target is out of the arm's planar reach (|C3| = " + std::to_string(std::abs(C3)) +
                        " > 1)");
    return finishSolutions(ctx, T_BE, std::move(out));
  }
  const bool straight = std::abs(C3) >= 1 - band;
  if (straight) C3 = C3 > 0 ? 1.0 : -1.0;
  for (int d3 : {+1, -1}) {
    const double S3 = straight ? 0.0 : d3 * std::sqrt(1 - C3 * C3);
    const double q3 = std::atan2(S3, C3);
    // [x; y] = [[u, −v], [v, u]] [C2; S2] with u = a2 + a3 C3, v = a3 S3
    const double u = a2 + a3 * C3, v = a3 * S3;
    bool singular = straight;
    double q2;
    if (r2 <= ctx.eps_len * ctx.eps_len) {  // flange on the joint-2 axis (|a2| = |a3|): θ2 free
      singular = true;
      q2 = ctx.freeRaw(1);
    } else {
      q2 = std::atan2(u * y - v * x, u * x + v * y);
    }
    Candidate c;
    c.raw.resize(4);
    c.raw << d1, q2, q3, wrapAngle(phi - q2 - q3);
    c.branch = branchString({{"d3", d3}});
    c.singular = singular;
    out.push_back(std::move(c));
  }
  return finishSolutions(ctx, T_BE, std::move(out));
}

}  // namespace trajkit

// Stanford arm (R R T, Ex. 1.8) + Euler wrist: inverse geometry by decomposition (1.172)–(1.173)
// (spec/10 §5.1). The wrist centre is the origin of K_3, p_{0,3} of (1.125):
//   w = (C1 S2 d3 − S1 d2,  S1 S2 d3 + C1 d2,  C2 d3).
// So −S1 w_x + C1 w_y = d2 (Appendix A, as (1.177)), e = C1 w_x + S1 w_y = S2 d3 and w_z = C2 d3:
//   d3 = δ3 √(e² + w_z²),  θ2 = atan2(δ3 e, δ3 w_z).
#include <cmath>
#include <vector>

#include "analytic_ik_common.hpp"
#include "trajkit/core/angle.hpp"
#include "trajkit/kinematics/forward.hpp"

namespace trajkit {
namespace analytic_ik {

int checkStanford(const Context& ctx) {
  ctx.requireDof(6);
  ctx.requireVariable(0, JointVariable::Theta);
  ctx.requireVariable(1, JointVariable::Theta);
  ctx.requireVariable(2, JointVariable::D);
  for (int i = 3; i < 6; ++i) ctx.requireVariable(i, JointVariable::Theta);
  ctx.requireAlpha(0, -kPi / 2);
  ctx.requireAlpha(1, kPi / 2);
  ctx.requireZero(0, "a");
  ctx.requireZero(1, "a");
  ctx.requireZero(2, "a");  // θ3 and α3 are constants that only turn the wrist's base frame
  const int s4 = ctx.requireRightAngle(3);
  ctx.requireAlpha(4, -s4 * kPi / 2);
  ctx.requireAlpha(5, 0);
  ctx.requireZero(3, "d");
  ctx.requireZero(3, "a");
  ctx.requireZero(4, "d");
  ctx.requireZero(4, "a");
  ctx.requireZero(5, "a");
  return -s4;
}

std::string stanfordIndicators(const Context& ctx, const VecX& q) {
  checkStanford(ctx);
  const std::vector<Frame> F = linkFrames(ctx.robot, q);
  const Vec3 w = F[3].p;  // wrist centre = origin of K_3
  double t[6];
  for (int i = 0; i < 6; ++i) t[i] = q[i] + offsetOf(ctx.robot.joints[i]);
  const double e = std::cos(t[0]) * w.x() + std::sin(t[0]) * w.y();
  return branchString({{"d1", signOf(e)}, {"d3", signOf(t[2])}, {"d5", signOf(std::sin(t[4]))}});
}

}  // namespace analytic_ik

using namespace analytic_ik;

IkResult stanfordInverse(const Robot& robot, const Frame& T_BE, const AnalyticIkOptions& options) {
  Context ctx(robot, options, "stanford");
  const int sigma = checkStanford(ctx);
  const std::vector<DHJoint>& J = robot.joints;
  const double d1 = J[0].d, d2 = J[1].d, d6 = J[5].d;

  const Frame T06 = ctx.flange(T_BE);  // (1.119)
  const Mat3& A06 = T06.R;
  Vec3 w = T06.p - d6 * A06.col(2);  // (1.172)
  w.z() -= d1;

  struct Root { double angle; int label; bool singular; };
  std::vector<Root> q1s;
  // −S1 w_x + C1 w_y = d2: A = w_y, B = −w_x, D = d2; A S1 − B C1 = e, so d1 = δ.
  const TrigSolution s1 = solveTrigLinear(w.y(), -w.x(), d2, ctx.trigOptions(1));
  if (s1.status == TrigStatus::AnyAngle) {
    const double f = ctx.freeRaw(0);
    q1s = {{f, +1, true}, {f + kPi, -1, true}};
  } else if (s1.status == TrigStatus::NoSolution) {
    ctx.notes.push_back("the wrist centre is closer than |d2| to the z0 axis");
  } else {
    for (int d : {+1, -1}) q1s.push_back({s1.branch(d)->alpha, d, s1.status == TrigStatus::DoubleRoot});
  }

  std::vector<Candidate> out;
  for (const Root& r1 : q1s) {
    const double C1 = std::cos(r1.angle), S1 = std::sin(r1.angle);
    const double e = C1 * w.x() + S1 * w.y();
    const double rho = std::hypot(e, w.z());
    for (int d3 : {+1, -1}) {
      double q2, ext;
      bool singular = r1.singular;
      if (rho <= ctx.eps_len) {  // wrist centre at the shoulder: θ2 is free, d3 = 0
        singular = true;
        ext = 0;
        q2 = d3 > 0 ? ctx.freeRaw(1) : ctx.freeRaw(1) + kPi;
      } else {
        ext = d3 * rho;
        q2 = std::atan2(d3 * e, d3 * w.z());
      }
      const Mat3 A03 = (dhRaw(J[0], r1.angle) * dhRaw(J[1], q2) * dhRaw(J[2], ext)).R;
      const Mat3 A36 = A03.transpose() * A06;  // (1.173)
      for (int d5 : {+1, -1}) {
        const WristAngles wr = solveEulerWrist(A36, sigma, d5, ctx, 3);
        Candidate c;
        c.raw.resize(6);
        c.raw << r1.angle, q2, ext, wr.t4, wr.t5, wr.t6;
        c.branch = branchString({{"d1", r1.label}, {"d3", d3}, {"d5", d5}});
        c.singular = singular || wr.singular;
        out.push_back(std::move(c));
      }
    }
  }
  return finishSolutions(ctx, T_BE, std::move(out));
}

}  // namespace trajkit

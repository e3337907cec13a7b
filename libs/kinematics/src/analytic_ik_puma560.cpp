// The real PUMA 560 (standard DH with the a3 and d3 forearm offsets): the Paul/Lee closed form
// written for this DH table, by decomposition (1.172)–(1.173) and Appendix A (spec/10 §5.1–§5.2).
//
// Derivation (σ_i = sin α_i = ±1 for the ±90° twists; raw DH angles θ_i):
// the wrist centre (origin of K_4 = K_5) in K_1 is
//   x1 = a2 C2 + a3 C23 + σ3 d4 S23,   y1 = a2 S2 + a3 S23 − σ3 d4 C23,   z1 = d2 + d3,
// and in K_0 (after removing d1 and d6)
//   w = (C1 (a1 + x1) + σ1 S1 z1,  S1 (a1 + x1) − σ1 C1 z1,  σ1 y1).
// Hence  S1 w_x − C1 w_y = σ1 z1                         (the analogue of (1.177))
//        x1 = C1 w_x + S1 w_y − a1,  y1 = σ1 w_z          (the analogue of (1.178))
//        a3 C3 + σ3 d4 S3 = (x1² + y1² − a2² − a3² − d4²)/(2 a2)   (law of cosines)
//        [x1; y1] = [[u, −v], [v, u]] [C2; S2],  u = a2 + a3 C3 + σ3 d4 S3,  v = a3 S3 − σ3 d4 C3.
// The wrist rows give A_{3,6} = Rz(θ4) Ry(σ θ5) Rz(θ6) with σ = −σ4: the Euler inverse (1.163).
#include <cmath>
#include <vector>

#include "analytic_ik_common.hpp"
#include "trajkit/core/angle.hpp"
#include "trajkit/kinematics/forward.hpp"

namespace trajkit {
namespace analytic_ik {

Puma560Signs checkPuma560(const Context& ctx) {
  ctx.requireDof(6);
  for (int i = 0; i < 6; ++i) ctx.requireVariable(i, JointVariable::Theta);
  Puma560Signs s{};
  s.s1 = ctx.requireRightAngle(0);
  ctx.requireAlpha(1, 0);
  s.s3 = ctx.requireRightAngle(2);
  s.s4 = ctx.requireRightAngle(3);
  ctx.requireAlpha(4, -s.s4 * kPi / 2);
  ctx.requireAlpha(5, 0);
  ctx.requireNonZero(1, "a");
  ctx.requireZero(3, "a");
  ctx.requireZero(4, "d");
  ctx.requireZero(4, "a");
  ctx.requireZero(5, "a");
  const DHJoint& j3 = ctx.robot.joints[2];
  const DHJoint& j4 = ctx.robot.joints[3];
  if (std::hypot(j3.a, j4.d) <= ctx.eps_len)
    throwBadInput("puma560 inverse: robot '" + ctx.robot.name +
                  "' has a3 = d4 = 0 (no forearm), the closed form needs a3 or d4 non-zero");
  return s;
}

std::string puma560Indicators(const Context& ctx, const VecX& q) {
  const Puma560Signs s = checkPuma560(ctx);
  const std::vector<Frame> F = linkFrames(ctx.robot, q);
  const Vec3 w = F[4].p;  // wrist centre
  double t[6];
  for (int i = 0; i < 6; ++i) t[i] = q[i] + offsetOf(ctx.robot.joints[i]);
  const double a3 = ctx.robot.joints[2].a, d4 = ctx.robot.joints[3].d;
  const double reach = std::cos(t[0]) * w.x() + std::sin(t[0]) * w.y();
  const double elbow = d4 * std::cos(t[2]) - s.s3 * a3 * std::sin(t[2]);
  return branchString({{"d1", signOf(reach)}, {"d23", signOf(elbow)}, {"d5", signOf(std::sin(t[4]))}});
}

}  // namespace analytic_ik

using namespace analytic_ik;

IkResult puma560Inverse(const Robot& robot, const Frame& T_BE, const AnalyticIkOptions& options) {
  Context ctx(robot, options, "puma560");
  const Puma560Signs sg = checkPuma560(ctx);
  const std::vector<DHJoint>& J = robot.joints;
  const double d1 = J[0].d, a1 = J[0].a, d2 = J[1].d, a2 = J[1].a, d3 = J[2].d, a3 = J[2].a;
  const double d4 = J[3].d, d6 = J[5].d;
  const double z1 = d2 + d3;  // lateral (shoulder) offset along z1

  const Frame T06 = ctx.flange(T_BE);  // (1.119)
  const Mat3& A06 = T06.R;
  Vec3 w = T06.p - d6 * A06.col(2);  // wrist centre (1.172)
  w.z() -= d1;

  struct Root { double angle; int label; bool singular; };
  std::vector<Root> q1s;
  // S1 w_x − C1 w_y = σ1 z1: Appendix A with A = −w_y, B = w_x, D = σ1 z1.
  // A S1 − B C1 = −(C1 w_x + S1 w_y), so the shoulder indicator d1 = sign(C1 w_x + S1 w_y) = −δ.
  const TrigSolution s1 = solveTrigLinear(-w.y(), w.x(), sg.s1 * z1, ctx.trigOptions(1));
  if (s1.status == TrigStatus::AnyAngle) {
    const double f = ctx.freeRaw(0);
    q1s = {{f, +1, true}, {f + kPi, -1, true}};
  } else if (s1.status == TrigStatus::NoSolution) {
    ctx.notes.push_back("the wrist centre is closer than |d2 + d3| to the z0 axis");
  } else {
    for (int d : {+1, -1}) q1s.push_back({s1.branch(d)->alpha, -d, s1.status == TrigStatus::DoubleRoot});
  }

  std::vector<Candidate> out;
  for (const Root& r1 : q1s) {
    const double C1 = std::cos(r1.angle), S1 = std::sin(r1.angle);
    const double x1 = C1 * w.x() + S1 * w.y() - a1, y1 = sg.s1 * w.z();
    // a3 C3 + σ3 d4 S3 = K: Appendix A with A = a3, B = σ3 d4. A S3 − B C3 = a3 S3 − σ3 d4 C3
    // = −σ3 (d4 C3 − σ3 a3 S3), so d23 = sign(d4 C3 − σ3 a3 S3) = −σ3 δ.
    const double K = (x1 * x1 + y1 * y1 - a2 * a2 - a3 * a3 - d4 * d4) / (2 * a2);
    const TrigSolution s3 = solveTrigLinear(a3, sg.s3 * d4, K, ctx.trigOptions(1));
    if (s3.status == TrigStatus::NoSolution || s3.status == TrigStatus::AnyAngle) {
      ctx.notes.push_back(std::string("branches d1=") + (r1.label > 0 ? "+1" : "-1") +
                          ": the wrist centre is out of the arm's reach");
      continue;
    }
    for (int d : {+1, -1}) {
      const double q3 = s3.branch(d)->alpha;
      const double C3 = std::cos(q3), S3 = std::sin(q3);
      const double u = a2 + a3 * C3 + sg.s3 * d4 * S3, v = a3 * S3 - sg.s3 * d4 * C3;
      bool singular = r1.singular || s3.status == TrigStatus::DoubleRoot;
      double q2;
      if (x1 * x1 + y1 * y1 <= ctx.eps_len * ctx.eps_len) {  // wrist centre on the joint-2 axis
        q2 = ctx.freeRaw(1);
        singular = true;
      } else {
        q2 = std::atan2(u * y1 - v * x1, u * x1 + v * y1);
      }
      const Mat3 A03 = (dhRaw(J[0], r1.angle) * dhRaw(J[1], q2) * dhRaw(J[2], q3)).R;
      const Mat3 A36 = A03.transpose() * A06;  // (1.173)
      for (int d5 : {+1, -1}) {
        const WristAngles wr = solveEulerWrist(A36, -sg.s4, d5, ctx, 3);
        Candidate c;
        c.raw.resize(6);
        c.raw << r1.angle, q2, q3, wr.t4, wr.t5, wr.t6;
        c.branch = branchString({{"d1", r1.label}, {"d23", -sg.s3 * d}, {"d5", d5}});
        c.singular = singular || wr.singular;
        out.push_back(std::move(c));
      }
    }
  }
  return finishSolutions(ctx, T_BE, std::move(out));
}

}  // namespace trajkit

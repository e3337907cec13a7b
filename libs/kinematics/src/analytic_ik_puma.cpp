// The book's simplified Puma-560: inverse geometry by decomposition, Ex. 1.20 (spec/10 §5.3),
// with the corrected (1.180) (spec §13 #18).
#include <cmath>
#include <vector>

#include "analytic_ik_common.hpp"
#include "trajkit/core/angle.hpp"
#include "trajkit/kinematics/forward.hpp"

namespace trajkit {
namespace analytic_ik {

void checkPumaBook(const Context& ctx) {
  ctx.requireDof(6);
  for (int i = 0; i < 6; ++i) ctx.requireVariable(i, JointVariable::Theta);
  // Table 1.1 Puma arm and Table 1.2 Puma wrist with the optional d6 (spec §4.1, §5.1)
  const double alpha[6] = {-kPi / 2, 0, kPi / 2, -kPi / 2, kPi / 2, 0};
  for (int i = 0; i < 6; ++i) ctx.requireAlpha(i, alpha[i]);
  ctx.requireZero(0, "a");
  ctx.requireNonZero(1, "a");
  ctx.requireZero(2, "d");
  ctx.requireZero(2, "a");
  ctx.requireNonZero(3, "d");
  ctx.requireZero(3, "a");
  ctx.requireZero(4, "d");  // d5 = 0: implicit in the book's decomposition (§13 #16)
  ctx.requireZero(4, "a");
  ctx.requireZero(5, "a");
}

std::string pumaBookIndicators(const Context& ctx, const VecX& q) {
  checkPumaBook(ctx);
  const std::vector<Frame> F = linkFrames(ctx.robot, q);
  const Vec3 w = F[4].p;  // wrist centre p* = p_{0,3} + d4 n_{0,3}   (1.172)
  double t[6];
  for (int i = 0; i < 6; ++i) t[i] = q[i] + offsetOf(ctx.robot.joints[i]);
  const double e = std::cos(t[0]) * w.x() + std::sin(t[0]) * w.y();  // (1.178)
  return branchString({{"d1", signOf(e)}, {"d23", signOf(std::cos(t[2]))}, {"d5", signOf(std::sin(t[4]))}});
}

}  // namespace analytic_ik

using namespace analytic_ik;

IkResult pumaBookInverse(const Robot& robot, const Frame& T_BE, const AnalyticIkOptions& options) {
  Context ctx(robot, options, "puma_book");
  checkPumaBook(ctx);
  const std::vector<DHJoint>& J = robot.joints;
  const double d1 = J[0].d, d2 = J[1].d, a2 = J[1].a, d4 = J[3].d, d6 = J[5].d;
  const int sign_a2d4 = signOf(a2 * d4);

  const Frame T06 = ctx.flange(T_BE);  // (1.119)
  const Mat3& A06 = T06.R;                  // [l m n]
  // Step 0: wrist centre p* = p − d6 n   (1.172); the base height d1 (not in the book) is
  // removed as Trans(z, −d1)·T_{0,6}, because Rot(z,θ1) and Trans(z,d1) commute.
  Vec3 ps = T06.p - d6 * A06.col(2);
  ps.z() -= d1;

  std::vector<Candidate> out;
  // Step 1: −S1 p*_x + C1 p*_y = d2   (1.177), Appendix A with A = p*_y, B = −p*_x, D = d2.
  // δ1 = sign(e): A S1 − B C1 = C1 p*_x + S1 p*_y = e.
  struct Root { double angle; int delta; bool singular; };
  std::vector<Root> q1s;
  const TrigSolution s1 = solveTrigLinear(ps.y(), -ps.x(), d2, ctx.trigOptions(1));
  if (s1.status == TrigStatus::AnyAngle) {  // wrist centre on z0 and d2 = 0: q1 is free
    const double f = ctx.freeRaw(0);
    q1s = {{f, +1, true}, {f + kPi, -1, true}};
  } else if (s1.status == TrigStatus::NoSolution) {
    ctx.notes.push_back("the wrist centre is closer than |d2| to the z0 axis (1.177 has no solution)");
  } else {
    for (int d : {+1, -1}) q1s.push_back({s1.branch(d)->alpha, d, s1.status == TrigStatus::DoubleRoot});
  }

  for (const Root& r1 : q1s) {
    const double C1 = std::cos(r1.angle), S1 = std::sin(r1.angle);
    const double e = C1 * ps.x() + S1 * ps.y();  // (1.178)
    // Step 3: (−2p*_z d4) C23 + (−2e d4) S23 = a2² − p*_z² − e² − d4²   (1.182), Appendix A.
    // A S23 − B C23 = 2 a2 d4 C3, so d23 = sign(C3) = δ23 · sign(a2 d4).
    const double A = -2 * ps.z() * d4, B = -2 * e * d4;
    const double D = a2 * a2 - ps.z() * ps.z() - e * e - d4 * d4;
    const TrigSolution s23 = solveTrigLinear(A, B, D, ctx.trigOptions(2));
    std::vector<Root> q23s;
    if (s23.status == TrigStatus::AnyAngle) {  // e = p*_z = 0, |a2| = |d4|: wrist centre on joint-2 axis
      const double f = ctx.ref_raw ? (*ctx.ref_raw)[1] + (*ctx.ref_raw)[2] : 0.0;
      q23s = {{f, 0, true}};
    } else if (s23.status == TrigStatus::NoSolution) {
      ctx.notes.push_back(std::string("branches d1=") + (r1.delta > 0 ? "+1" : "-1") +
                          ": the wrist centre is out of the arm's reach (1.182 has no solution)");
    } else {
      for (int d : {+1, -1})
        q23s.push_back({s23.branch(d)->alpha, d * sign_a2d4, s23.status == TrigStatus::DoubleRoot});
    }
    for (const Root& r23 : q23s) {
      const double C23 = std::cos(r23.angle), S23 = std::sin(r23.angle);
      // Step 4: S2 = (−p*_z + d4 C23)/a2 (1.179), C2 = (e − d4 S23)/a2 (1.180) [corrected, #18]
      const double S2 = (-ps.z() + d4 * C23) / a2, C2 = (e - d4 * S23) / a2;
      const double q2 = std::atan2(S2, C2);
      const double q3 = wrapAngle(r23.angle - q2);
      const int d23 = r23.delta != 0 ? r23.delta : signOf(std::cos(q3));
      // Step 5: A_{3,6} = A_{0,3}ᵀ [l m n]   (1.173), Euler inverse (1.163)
      const Mat3 A03 = (dhRaw(J[0], r1.angle) * dhRaw(J[1], q2) * dhRaw(J[2], q3)).R;
      const Mat3 A36 = A03.transpose() * A06;
      for (int d5 : {+1, -1}) {
        const WristAngles w = solveEulerWrist(A36, +1, d5, ctx, 3);
        Candidate c;
        c.raw.resize(6);
        c.raw << r1.angle, q2, q3, w.t4, w.t5, w.t6;
        c.branch = branchString({{"d1", r1.delta}, {"d23", d23}, {"d5", d5}});
        c.singular = r1.singular || r23.singular || w.singular;
        out.push_back(std::move(c));
      }
    }
  }
  return finishSolutions(ctx, T_BE, std::move(out));
}

}  // namespace trajkit

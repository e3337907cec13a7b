// The Elbow manipulator (Elbow arm + Elbow wrist with the a4 offset): inverse geometry by
// equations with a single unknown, Ex. 1.21 (spec/10 §5.5), completed per spec §13 #19–#21.
#include <cmath>
#include <vector>

#include "analytic_ik_common.hpp"
#include "trajkit/core/angle.hpp"
#include "trajkit/kinematics/forward.hpp"

namespace trajkit {
namespace analytic_ik {

void checkElbow(const Context& ctx) {
  ctx.requireDof(6);
  for (int i = 0; i < 6; ++i) ctx.requireVariable(i, JointVariable::Theta);
  // Table 1.1 Elbow arm and Table 1.2 Elbow wrist (optional flange distance d6, base height d1)
  const double alpha[6] = {kPi / 2, 0, 0, -kPi / 2, kPi / 2, 0};
  for (int i = 0; i < 6; ++i) ctx.requireAlpha(i, alpha[i]);
  ctx.requireZero(0, "a");
  ctx.requireZero(1, "d");
  ctx.requireNonZero(1, "a");
  ctx.requireZero(2, "d");
  ctx.requireNonZero(2, "a");
  ctx.requireZero(3, "d");
  ctx.requireZero(4, "d");
  ctx.requireZero(4, "a");
  ctx.requireZero(5, "a");
}

std::string elbowIndicators(const Context& ctx, const VecX& q) {
  checkElbow(ctx);
  const std::vector<Frame> F = linkFrames(ctx.robot, q);
  const Vec3 p = F[5].p;  // origin of K_5 = p − d6 n (= p of T_{0,6} when d6 = 0)
  double t[6];
  for (int i = 0; i < 6; ++i) t[i] = q[i] + offsetOf(ctx.robot.joints[i]);
  const double h = std::cos(t[0]) * p.x() + std::sin(t[0]) * p.y();
  return branchString({{"d1", signOf(h)}, {"d234", signOf(std::sin(t[4]))}, {"d3", signOf(std::sin(t[2]))}});
}

}  // namespace analytic_ik

using namespace analytic_ik;

IkResult elbowInverse(const Robot& robot, const Frame& T_BE, const AnalyticIkOptions& options) {
  Context ctx(robot, options, "elbow");
  checkElbow(ctx);
  const std::vector<DHJoint>& J = robot.joints;
  const double d1 = J[0].d, a2 = J[1].a, a3 = J[2].a, a4 = J[3].a, d6 = J[5].d;

  const Frame T06 = ctx.flange(T_BE);  // (1.119)
  // The book's T_{0,6} has d1 = d6 = 0: use Trans(z,−d1)·T_{0,6}·Trans(z,−d6).
  const Vec3 l = T06.R.col(0), n = T06.R.col(2);
  Vec3 p = T06.p - d6 * n;
  p.z() -= d1;
  const double eps2 = ctx.eps_len * ctx.eps_len;

  struct Root { double angle; int label; bool singular; };
  // Step 1: S1 p_x − C1 p_y = 0 (1.187): q1 = atan2(p_y, p_x) (1.188) and q1 + π (fix #20);
  // d1 = sign(C1 p_x + S1 p_y).
  std::vector<Root> q1s;
  if (p.x() * p.x() + p.y() * p.y() <= eps2) {  // p on z0: q1 undetermined
    const double f = ctx.freeRaw(0);
    q1s = {{f, +1, true}, {f + kPi, -1, true}};
  } else {
    const double q1 = std::atan2(p.y(), p.x());
    q1s = {{q1, +1, false}, {q1 + kPi, -1, false}};
  }

  std::vector<Candidate> out;
  for (const Root& r1 : q1s) {
    const double C1 = std::cos(r1.angle), S1 = std::sin(r1.angle);
    const double h = C1 * p.x() + S1 * p.y();   // first row of (1.186), column p
    const double cn = C1 * n.x() + S1 * n.y();  // first row of (1.186), column n
    const double cl = C1 * l.x() + S1 * l.y();
    // Step 2: n*_z = −(C1 n_x + S1 n_y) S234 + C234 n_z = 0 (1.198) ⇒ q234 = atan2(n_z, ·) [+π]
    // (1.199); then S5 = +√(·) on the first root (1.211), so d234 = sign(S5).
    std::vector<Root> q234s;
    if (cn * cn + n.z() * n.z() <= ctx.options.singular_tol * ctx.options.singular_tol) {
      // S5 = 0: z5 ∥ z3, joints 2, 3, 4, 6 are parallel and q234 is free. Take the reference's
      // value if it reaches, else the direction that puts the elbow at C3 = 0 when possible:
      // h C234 + p_z S234 = (|P|² + a4² − a2² − a3²)/(2 a4) (Appendix A).
      double f = 0;
      bool have = false;
      if (ctx.ref_raw) {
        f = (*ctx.ref_raw)[1] + (*ctx.ref_raw)[2] + (*ctx.ref_raw)[3];
        const double px = h * std::cos(f) + p.z() * std::sin(f) - a4, pz = h * std::sin(f) - p.z() * std::cos(f);
        have = std::abs((px * px + pz * pz - a2 * a2 - a3 * a3) / (2 * a2 * a3)) <= 1;
      }
      if (!have && std::abs(a4) > ctx.eps_len) {
        const double P2 = h * h + p.z() * p.z();
        const double D = (P2 + a4 * a4 - a2 * a2 - a3 * a3) / (2 * a4);
        const TrigSolution s = solveTrigLinear(h, p.z(), D, ctx.trigOptions(1));
        if (s.count > 0) f = s.roots[0].alpha;
        else if (s.status == TrigStatus::NoSolution) f = std::atan2(p.z(), h) + (D > 0 ? 0.0 : kPi);
      }
      q234s = {{f, +1, true}};
    } else {
      const double q234 = std::atan2(n.z(), cn);
      q234s = {{q234, +1, false}, {q234 + kPi, -1, false}};
    }

    for (const Root& r234 : q234s) {
      const double C234 = std::cos(r234.angle), S234 = std::sin(r234.angle);
      // Step 3: (1.200)–(1.206)
      const double pxx = h * C234 + S234 * p.z() - a4;  // (1.200)
      const double pzz = h * S234 - C234 * p.z();       // (1.201)
      const double r2 = pxx * pxx + pzz * pzz;
      double C3 = (r2 - a2 * a2 - a3 * a3) / (2 * a2 * a3);  // (1.205)
      const double band = ctx.options.reach_tol * std::max(1.0, (r2 + a2 * a2 + a3 * a3) / std::abs(2 * a2 * a3));
      if (std::abs(C3) > 1 + band) {
        ctx.notes.push_back("branches " +
                            branchString({{"d1", r1.label}, {"d234", r234.label}}) +
                            " unreachable (|C3| = " + std::to_string(std::abs(C3)) + " > 1)");
        continue;
      }
      const bool straight = std::abs(C3) >= 1 - band;  // elbow stretched or folded: S3 = 0
      if (straight) C3 = C3 > 0 ? 1.0 : -1.0;
      for (int d3 : {+1, -1}) {
        const double S3 = straight ? 0.0 : d3 * std::sqrt(1 - C3 * C3);  // (1.206)
        const double q3 = std::atan2(S3, C3);
        bool singular = r1.singular || r234.singular || straight;
        // Step 4: (1.207)–(1.210); the determinant is (C3 a2 + a3)² + S3² a2² = p**_x² + p**_z².
        const double g = C3 * a2 + a3, hh = S3 * a2;
        const double det = g * g + hh * hh;
        double q2, q4;
        if (det <= eps2) {  // K_4's origin on the joint-2 axis: q2 is free
          singular = true;
          q2 = ctx.freeRaw(1);
          q4 = r234.angle - q2 - q3;
        } else {
          const double S4 = (-hh * pxx + g * pzz) / det;  // (1.209)
          const double C4 = (g * pxx + hh * pzz) / det;   // (1.210)
          q4 = std::atan2(S4, C4);
          q2 = r234.angle - q3 - q4;  // Step 5 [the book omits it, #19]
        }
        // Step 6: (1.211)–(1.212)
        const double S5 = cn * C234 + S234 * n.z();
        const double C5 = S1 * n.x() - C1 * n.y();
        const double q5 = std::atan2(S5, C5);
        // Step 7: (1.214) [corrected first form, #21] and (1.215)
        const double S6 = -cl * S234 + C234 * l.z();
        const double C6 = C5 * (C234 * cl + S234 * l.z()) + S5 * (-S1 * l.x() + C1 * l.y());
        const double q6 = std::atan2(S6, C6);
        Candidate c;
        c.raw.resize(6);
        c.raw << r1.angle, q2, q3, q4, q5, q6;
        c.branch = branchString({{"d1", r1.label}, {"d234", r234.label}, {"d3", d3}});
        c.singular = singular;
        out.push_back(std::move(c));
      }
    }
  }
  return finishSolutions(ctx, T_BE, std::move(out));
}

}  // namespace trajkit

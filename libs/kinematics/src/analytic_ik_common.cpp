#include "analytic_ik_common.hpp"

#include <Eigen/LU>  // determinant()
#include <cmath>

#include "trajkit/core/angle.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/core/euler.hpp"
#include "trajkit/core/format.hpp"
#include "trajkit/kinematics/forward.hpp"

namespace trajkit::analytic_ik {
namespace {

std::string jointName(int i) { return "joint " + std::to_string(i + 1); }

double field(const DHJoint& j, const char* name) {
  const std::string f(name);
  if (f == "d") return j.d;
  if (f == "a") return j.a;
  if (f == "theta") return j.theta;
  return j.alpha;
}

bool isVariable(const DHJoint& j, const char* name) {
  const std::string f(name);
  return (f == "d" && j.variable == JointVariable::D) || (f == "a" && j.variable == JointVariable::A) ||
         (f == "theta" && j.variable == JointVariable::Theta) ||
         (f == "alpha" && j.variable == JointVariable::Alpha);
}

/// Rotation angle of R_aᵀ R_b, robust at small and large angles: atan2(sin, cos).
double rotationDistance(const Mat3& Ra, const Mat3& Rb) {
  const Mat3 M = Ra.transpose() * Rb;
  const double s = 0.5 * Vec3(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1)).norm();
  const double c = 0.5 * (M.trace() - 1.0);
  return std::atan2(s, c);
}

}  // namespace

Context::Context(const Robot& r, const AnalyticIkOptions& o, const char* fam)
    : robot(r), options(o), family(fam) {
  double L = 0;
  for (const DHJoint& j : robot.joints) {
    if (j.variable != JointVariable::D) L += std::abs(j.d);
    if (j.variable != JointVariable::A) L += std::abs(j.a);
  }
  length_scale = L > 0 ? L : 1.0;
  eps_len = options.singular_tol * length_scale;
  if (options.q_ref.size() != 0) {
    if (options.q_ref.size() != robot.dof())
      throwBadInput(family + " inverse: q_ref has " + std::to_string(options.q_ref.size()) +
                    " entries, the robot has " + std::to_string(robot.dof()) + " joints");
    VecX raw(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) raw[i] = options.q_ref[i] + offsetOf(robot.joints[i]);
    ref_raw = raw;
  }
}

Frame Context::flange(const Frame& T_BE) const {
  if (!T_BE.R.allFinite() || !T_BE.p.allFinite()) throwBadInput(family + " inverse: the target pose is not finite");
  if ((T_BE.R.transpose() * T_BE.R - Mat3::Identity()).norm() > 1e-6 || std::abs(T_BE.R.determinant() - 1) > 1e-6)
    throwBadInput(family + " inverse: the target rotation is not orthonormal with determinant +1");
  return toFlange(robot, T_BE);
}

double Context::freeRaw(int i) const {
  return ref_raw ? (*ref_raw)[i] : offsetOf(robot.joints[i]);
}

TrigEquationOptions Context::trigOptions(int power) const {
  TrigEquationOptions t;
  t.tangency_tol = options.reach_tol;
  t.zero_tol = options.singular_tol * std::pow(length_scale, power);
  return t;
}

void Context::requireDof(int n) const {
  if (robot.dof() != n)
    throwBadInput(family + " inverse: robot '" + robot.name + "' has " + std::to_string(robot.dof()) +
                  " joints, the " + family + " solver needs " + std::to_string(n));
}

void Context::requireVariable(int i, JointVariable v) const {
  if (robot.joints[i].variable != v)
    throwBadInput(family + " inverse: " + jointName(i) + " of '" + robot.name + "' must be " +
                  (v == JointVariable::Theta ? "revolute about z (variable theta)"
                                             : "prismatic along z (variable d)"));
}

void Context::requireAlpha(int i, double alpha) const {
  if (std::abs(angleDiff(robot.joints[i].alpha, alpha)) > options.angle_tol)
    throwBadInput(family + " inverse: " + jointName(i) + " of '" + robot.name + "' must have alpha = " +
                  formatNumber(rad2deg(alpha), 9) + " deg, got " + formatNumber(rad2deg(robot.joints[i].alpha), 9));
}

void Context::requireZero(int i, const char* name) const {
  const DHJoint& j = robot.joints[i];
  if (isVariable(j, name) || std::abs(field(j, name)) > eps_len)
    throwBadInput(family + " inverse: " + jointName(i) + " of '" + robot.name + "' must have " + name +
                  " = 0 (constant), got " + (isVariable(j, name) ? std::string("a joint variable") : formatNumber(field(j, name), 9)));
}

void Context::requireNonZero(int i, const char* name) const {
  const DHJoint& j = robot.joints[i];
  if (isVariable(j, name) || std::abs(field(j, name)) <= eps_len)
    throwBadInput(family + " inverse: " + jointName(i) + " of '" + robot.name + "' needs a non-zero constant " +
                  name);
}

int Context::requireRightAngle(int i) const {
  const double a = robot.joints[i].alpha;
  if (std::abs(angleDiff(a, kPi / 2)) <= options.angle_tol) return +1;
  if (std::abs(angleDiff(a, -kPi / 2)) <= options.angle_tol) return -1;
  throwBadInput(family + " inverse: " + jointName(i) + " of '" + robot.name +
                "' must have alpha = +90 or -90 deg, got " + formatNumber(rad2deg(a), 9));
}

double offsetOf(const DHJoint& j) {
  switch (j.variable) {
    case JointVariable::Theta: return j.theta;
    case JointVariable::D: return j.d;
    case JointVariable::A: return j.a;
    case JointVariable::Alpha: return j.alpha;
    default: return 0;  // general form: no offset (the families require DH rows)
  }
}

std::string branchString(std::initializer_list<std::pair<const char*, int>> indicators) {
  std::string s;
  for (const auto& [name, value] : indicators) {
    if (!s.empty()) s += ',';
    s += name;
    s += value < 0 ? "=-1" : "=+1";
  }
  return s;
}

Frame dhRaw(const DHJoint& joint, double raw) { return dhTransform(joint, raw - offsetOf(joint)); }

WristAngles solveEulerWrist(const Mat3& A36, int sigma, int d5, const Context& ctx, int first) {
  std::optional<Vec3> previous;
  if (ctx.ref_raw)
    previous = Vec3((*ctx.ref_raw)[first], sigma * (*ctx.ref_raw)[first + 1], (*ctx.ref_raw)[first + 2]);
  AngleSetOptions eo;
  eo.degeneracy_tol = ctx.options.singular_tol;
  // S5 = σ S_θ, so branch d5 is the Euler branch σ·d5   (1.74)–(1.80)
  const AngleBranch branch = sigma * d5 > 0 ? AngleBranch::Positive : AngleBranch::Negative;
  const AngleSetSolution e = eulerZYZInverse(A36, branch, previous, eo);
  Vec3 a = e.angles;
  WristAngles w;
  if (e.degenerate) {
    w.singular = true;
    // (φ, θ, ψ) and (φ+π, −θ, ψ+π) give the same matrix; the second is the "flipped" label.
    if (d5 < 0) a = Vec3(wrapAngle(a(0) + kPi), wrapAngle(-a(1)), wrapAngle(a(2) + kPi));
  }
  w.t4 = a(0);
  w.t5 = sigma * a(1);
  w.t6 = a(2);
  return w;
}

IkResult finishSolutions(const Context& ctx, const Frame& T_BE, std::vector<Candidate> candidates) {
  const Robot& robot = ctx.robot;
  IkResult result;
  std::vector<std::string> notes = ctx.notes;
  int dropped = 0;
  bool any_singular = false, any_within = false;
  for (Candidate& c : candidates) {
    IkSolution s;
    s.q.resize(robot.dof());
    s.branch = c.branch;
    s.singular = c.singular;
    bool within = true;
    for (int i = 0; i < robot.dof(); ++i) {
      const DHJoint& j = robot.joints[i];
      double q = c.raw[i] - offsetOf(j);
      const JointLimits& lim = j.limits;
      if (j.revolute()) {
        q = wrapAngle(q);
        // Prefer the representative in (−π, π]; move by 2π only to get inside the limits.
        if (!(q >= lim.q_min && q <= lim.q_max)) {
          for (int k = 1; k <= 2; ++k) {
            if (q + k * kTwoPi >= lim.q_min && q + k * kTwoPi <= lim.q_max) { q += k * kTwoPi; break; }
            if (q - k * kTwoPi >= lim.q_min && q - k * kTwoPi <= lim.q_max) { q -= k * kTwoPi; break; }
          }
        }
      }
      if (!(q >= lim.q_min && q <= lim.q_max)) within = false;
      s.q[i] = q;
    }
    s.within_limits = within;
    if (!s.q.allFinite()) {  // cannot happen with atan2-only formulas; never return NaN
      ++dropped;
      continue;
    }
    const Frame T = forwardKinematics(robot, s.q);
    s.residual = (T.p - T_BE.p).norm() + rotationDistance(T.R, T_BE.R);
    if (!(s.residual <= ctx.options.residual_tol)) {
      ++dropped;
      notes.push_back("branch " + c.branch + " failed the FK check (residual " + formatNumber(s.residual, 9) + ")");
      continue;
    }
    any_singular = any_singular || s.singular;
    any_within = any_within || within;
    result.solutions.push_back(std::move(s));
  }
  if (result.solutions.empty()) {
    result.status = dropped > 0 ? IkStatus::NotConverged : IkStatus::Unreachable;
    if (notes.empty()) notes.push_back("no branch reaches the target");
  } else if (!any_within) {
    result.status = IkStatus::Unreachable;
    notes.push_back("all " + std::to_string(result.solutions.size()) +
                    " solutions violate the joint limits (returned, flagged within_limits = false)");
  } else {
    result.status = any_singular ? IkStatus::Singular : IkStatus::Ok;
    if (any_singular) notes.push_back("singular pose: a joint is undetermined or two branches coincide");
  }
  for (const std::string& n : notes) {
    if (!result.message.empty()) result.message += "; ";
    result.message += n;
  }
  if (!result.message.empty()) result.message = ctx.family + " inverse: " + result.message;
  return result;
}

}  // namespace trajkit::analytic_ik

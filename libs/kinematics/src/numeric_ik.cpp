#include "trajkit/kinematics/numeric_ik.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "trajkit/core/angle.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/jacobian.hpp"

namespace trajkit {
namespace {

/// The rotation vector φ t of R (log map), robust at φ ≈ 0 and φ ≈ π.
Vec3 rotationLog(const Mat3& R) {
  const Vec3 w(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // 2 sin φ t
  const double s = 0.5 * w.norm();
  const double c = std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0);
  const double phi = std::atan2(s, c);
  if (phi < 1e-6) return 0.5 * w * (1.0 + phi * phi / 6.0);  // φ/sin φ ≈ 1 + φ²/6
  if (phi < kPi - 1e-6) return w * (phi / (2.0 * s));
  // Near π: R + Rᵀ = 2 cos φ I + 2 (1 − cos φ) t tᵀ; take the largest diagonal for accuracy and
  // the sign of t from the (small) antisymmetric part.
  const Mat3 B = 0.5 * (R + R.transpose()) - c * Mat3::Identity();  // (1 − c) t tᵀ
  int k = 0;
  B.diagonal().maxCoeff(&k);
  Vec3 t = B.col(k) / std::sqrt(std::max(B(k, k), 1e-300));
  t.normalize();
  if (t.dot(w) < 0) t = -t;
  return phi * t;
}

bool isRevoluteUnlimited(const DHJoint& j) {
  return j.revolute() && !std::isfinite(j.limits.q_min) && !std::isfinite(j.limits.q_max);
}

void project(const Robot& robot, VecX& q) {
  for (int i = 0; i < robot.dof(); ++i)
    q[i] = std::clamp(q[i], robot.joints[i].limits.q_min, robot.joints[i].limits.q_max);
}

double wrapToPi(double a) {
  double r = std::remainder(a, 2.0 * kPi);  // in [−π, π]
  if (r <= -kPi) r += 2.0 * kPi;
  return r;
}

bool withinLimits(const Robot& robot, const VecX& q) {
  for (int i = 0; i < robot.dof(); ++i)
    if (q[i] < robot.joints[i].limits.q_min || q[i] > robot.joints[i].limits.q_max) return false;
  return true;
}

/// Weighted pose error e = W [p_t − p; log(R_t Rᵀ)] and the weighted residual.
struct PoseError {
  Vec6 e;
  double residual;
};

PoseError poseError(const Frame& T, const Frame& target, double wp, double wo) {
  PoseError out;
  const Vec3 dp = target.p - T.p;
  const Vec3 dr = rotationLog(target.R * T.R.transpose());
  out.e << wp * dp, wo * dr;
  out.residual = wp * dp.norm() + wo * dr.norm();
  return out;
}

/// One Levenberg–Marquardt run from q (modified in place). Returns the termination reason.
struct RunResult {
  double residual;
  int iterations;
  bool converged;
  bool stationary;
};

// Fixed-capacity matrices keep the iteration free of heap allocation for m ≤ 6.
using SmallMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
using SmallVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;

RunResult levenbergMarquardt(const Robot& robot, const Frame& target, VecX& q, const NumericIkOptions& opt,
                             KinematicsData& data, Mat6X& J) {
  const int m = robot.dof();
  const double wp = opt.position_weight, wo = opt.orientation_weight;
  auto evaluate = [&](const VecX& qq, bool with_jacobian) {
    if (!with_jacobian) return poseError(computeForwardKinematics(robot, data, qq), target, wp, wo);
    computeJacobian(robot, data, qq, JacobianFrame::World, J);  // leaves T_{0,i} in data.oMi
    return poseError(robot.base * data.oMi.back() * robot.tool, target, wp, wo);
  };
  auto weightRows = [&]() {
    J.topRows<3>() *= wp;
    J.bottomRows<3>() *= wo;
  };

  PoseError err = evaluate(q, true);
  weightRows();
  RunResult out{err.residual, 0, err.residual < opt.tolerance, false};
  if (out.converged) return out;

  // λ₀ = τ · max diag(JᵀJ)   (Nielsen); the floor keeps a zero Jacobian from giving λ = 0.
  double max_diag = J.colwise().squaredNorm().maxCoeff();
  const double lambda_floor = 1e-14 * std::max(max_diag, 1.0);
  double lambda = std::max(opt.initial_damping * max_diag, lambda_floor);
  double nu = 2.0;
  VecX q_new(m), step(m);
  Mat6 JJt;
  Vec6 Js;
  // Damped least-squares step: (JᵀJ + λI) δ = Jᵀe, or δ = Jᵀ(JJᵀ + λI)⁻¹ e when m > 6 (the
  // same step, better conditioned for small λ on redundant chains).
  auto dampedStep = [&](double lam) {
    if (m <= 6) {
      SmallMat A = J.transpose() * J;
      A.diagonal().array() += lam;
      const SmallVec g = J.transpose() * err.e;
      step = Eigen::LDLT<SmallMat>(A).solve(g);
    } else {
      JJt.noalias() = J * J.transpose();
      JJt.diagonal().array() += lam;
      step.noalias() = J.transpose() * Eigen::LDLT<Mat6>(JJt).solve(err.e);
    }
  };
  for (int it = 0; it < opt.max_iterations; ++it) {
    out.iterations = it + 1;
    dampedStep(lambda);
    q_new = q + step;
    if (opt.respect_limits) project(robot, q_new);
    step = q_new - q;  // the step actually taken after the projection
    if (!step.allFinite()) throwNumerical("numeric IK: the damped least-squares step is not finite");
    if (step.norm() <= 1e-15 * (q.norm() + 1e-15)) {
      out.stationary = true;  // the (projected) gradient step vanishes: a stationary point
      return out;
    }
    const PoseError err_new = evaluate(q_new, false);
    Js.noalias() = J * step;
    const double actual = err.e.squaredNorm() - err_new.e.squaredNorm();
    const double predicted = err.e.squaredNorm() - (err.e - Js).squaredNorm();
    const double rho = predicted > 0 ? actual / predicted : -1.0;
    if (rho > 0) {  // accept; shrink λ by Nielsen's rule
      q = q_new;
      err = err_new;
      out.residual = err.residual;
      if (err.residual < opt.tolerance) {
        out.converged = true;
        // Polish: near a solution the Gauss–Newton step converges quadratically, so one or two
        // more lightly damped steps take the error from the tolerance to rounding level. Joint
        // errors are the pose error amplified by 1/σ_min, so near singular poses this matters.
        for (int polish = 0; polish < 2 && err.residual > 0; ++polish) {
          evaluate(q, true);
          weightRows();
          dampedStep(lambda_floor);
          q_new = q + step;
          if (opt.respect_limits) project(robot, q_new);
          if (!q_new.allFinite()) break;
          const PoseError polished = evaluate(q_new, false);
          if (!(polished.residual < err.residual)) break;
          q = q_new;
          err = polished;
          out.residual = err.residual;
        }
        return out;
      }
      evaluate(q, true);
      weightRows();
      lambda = std::max(lambda * std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3)), lambda_floor);
      nu = 2.0;
    } else {  // reject; grow λ
      lambda *= nu;
      nu *= 2.0;
      if (lambda > 1e16 * std::max(max_diag, 1.0)) {
        out.stationary = true;  // no descent direction left at any damping: a local minimum
        return out;
      }
    }
  }
  return out;
}

}  // namespace

double poseResidual(const Frame& T, const Frame& T_target, double position_weight, double orientation_weight) {
  return poseError(T, T_target, position_weight, orientation_weight).residual;
}

double maximalReach(const Robot& robot) {
  double reach = robot.tool.p.norm();
  for (const DHJoint& j : robot.joints) {
    double a = std::abs(j.a), d = std::abs(j.d);
    if (j.variable == JointVariable::D)
      d = std::max(std::abs(j.d + j.limits.q_min), std::abs(j.d + j.limits.q_max));
    if (j.variable == JointVariable::A)
      a = std::max(std::abs(j.a + j.limits.q_min), std::abs(j.a + j.limits.q_max));
    if (j.general()) {  // ‖origin‖, plus the stroke of a prismatic joint
      reach += j.origin.p.norm();
      if (j.variable == JointVariable::Prismatic) reach += std::max(std::abs(j.limits.q_min), std::abs(j.limits.q_max));
      continue;
    }
    reach += std::hypot(a, d);  // ‖(a C_θ, a S_θ, d)‖ of (1.120)
  }
  return reach;  // +∞ when a prismatic joint is unlimited
}

IkResult numericInverseKinematics(const Robot& robot, const Frame& T_BE, const VecX& q_seed,
                                  const NumericIkOptions& options, NumericIkSummary* summary) {
  checkJointVector(robot, q_seed.size());
  if (!T_BE.R.allFinite() || !T_BE.p.allFinite()) throwBadInput("numeric IK: the target frame has non-finite entries");
  if (!q_seed.allFinite()) throwBadInput("numeric IK: the seed has non-finite entries");
  if (!(options.tolerance > 0) || options.max_iterations < 1 || options.restarts < 0 ||
      !(options.initial_damping > 0) || !(options.position_weight >= 0) || !(options.orientation_weight >= 0) ||
      options.position_weight + options.orientation_weight == 0)
    throwBadInput("numeric IK: expected tolerance > 0, max_iterations >= 1, restarts >= 0, initial_damping > 0 "
                  "and non-negative weights, not both zero");

  NumericIkSummary local;
  NumericIkSummary& sum = summary ? *summary : local;
  sum = NumericIkSummary();
  IkResult result;

  // A certificate of unreachability: the target lies farther from the origin of K_0 than any
  // configuration can reach. (Only meaningful when the position is part of the problem.)
  const Vec3 p0 = robot.base.inverse() * T_BE.p;
  const double reach = maximalReach(robot);
  if (options.position_weight > 0 && std::isfinite(reach) && p0.norm() > reach * (1 + 1e-12) + options.tolerance) {
    result.status = IkStatus::Unreachable;
    result.message = "target is " + std::to_string(p0.norm()) + " m from the origin of K_0, beyond the maximal reach " +
                     std::to_string(reach) + " m";
    sum.residual = std::numeric_limits<double>::infinity();
    sum.termination = "unreachable (beyond maximal reach)";
    return result;
  }

  const int m = robot.dof();
  KinematicsData data(robot);
  Mat6X J(6, m);
  std::mt19937_64 rng(options.random_seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  VecX best = q_seed;
  double best_residual = std::numeric_limits<double>::infinity();
  bool converged = false, last_stationary = false;
  for (int start = 0; start <= options.restarts && !converged; ++start) {
    VecX q = q_seed;
    if (start > 0) {
      for (int i = 0; i < m; ++i) {
        const JointLimits& l = robot.joints[i].limits;
        double lo = l.q_min, hi = l.q_max;
        if (!std::isfinite(lo) || !std::isfinite(hi)) {
          if (robot.joints[i].revolute()) {
            lo = std::max(lo, -kPi);
            hi = std::min(hi, kPi);
          } else {
            lo = std::max(lo, q_seed[i] - 1.0);
            hi = std::min(hi, q_seed[i] + 1.0);
          }
        }
        q[i] = lo + (hi - lo) * unit(rng);
      }
    }
    if (options.respect_limits) project(robot, q);
    const RunResult run = levenbergMarquardt(robot, T_BE, q, options, data, J);
    sum.iterations += run.iterations;
    sum.starts = start + 1;
    last_stationary = run.stationary;
    if (run.residual < best_residual) {
      best_residual = run.residual;
      best = q;
    }
    converged = run.converged;
  }

  // Wrap revolute angles to (−π, π] where that keeps them inside the limits.
  for (int i = 0; i < m; ++i) {
    if (!robot.joints[i].revolute()) continue;
    const double w = wrapToPi(best[i]);
    const JointLimits& l = robot.joints[i].limits;
    if (isRevoluteUnlimited(robot.joints[i]) || (w >= l.q_min && w <= l.q_max)) best[i] = w;
  }
  IkSolution sol;
  sol.q = best;
  sol.residual = poseResidual(forwardKinematics(robot, best), T_BE, options.position_weight, options.orientation_weight);
  sol.within_limits = withinLimits(robot, best);
  sum.residual = sol.residual;
  result.solutions.push_back(sol);
  if (converged && sol.residual < options.tolerance) {
    result.status = IkStatus::Ok;
    sum.termination = "converged";
  } else {
    result.status = IkStatus::NotConverged;
    sum.termination = last_stationary ? "stationary point" : "iteration limit";
    result.message = "numeric IK did not reach the tolerance " + std::to_string(options.tolerance) + " from " +
                     std::to_string(sum.starts) + " start(s); best residual " + std::to_string(sol.residual) +
                     (last_stationary ? " at a stationary point of the pose error (local minimum, or the pose is "
                                        "outside the reachable set or the joint limits)"
                                      : " (iteration limit reached)");
  }
  return result;
}

}  // namespace trajkit

// Velocity and acceleration inverse kinematics (spec/10 §7.2–§7.4, §7.10); see velocity_ik.hpp.
#include "trajkit/kinematics/velocity_ik.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "trajkit/core/error.hpp"
#include "trajkit/core/linalg.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/motion.hpp"
#include "trajkit/kinematics/statics.hpp"

namespace trajkit {

const char* toString(DifferentialIkMethod method) {
  switch (method) {
    case DifferentialIkMethod::Inverse: return "inverse";
    case DifferentialIkMethod::MinimumNorm: return "minimum_norm";
    case DifferentialIkMethod::LeastSquares: return "least_squares";
    case DifferentialIkMethod::BlockTriangular: return "block_triangular";
  }
  return "?";
}

const char* toString(DifferentialIkStatus status) {
  switch (status) {
    case DifferentialIkStatus::Ok: return "ok";
    case DifferentialIkStatus::Singular: return "singular";
  }
  return "?";
}

namespace {

void checkFinite(const Eigen::Ref<const MatX>& x, const char* who, const char* what) {
  if (!x.allFinite()) throwBadInput(std::string(who) + ": " + what + " contains NaN or infinity");
}

/// q̇ = J^# y (2.33) by the shape of J: m ≥ 6 → minNormSolve, which is J⁻¹y for m = 6 (2.33) and
/// Jᵀ(JJᵀ)⁻¹y for m > 6 (2.41); m < 6 → leastSquaresSolve, (JᵀJ)⁻¹Jᵀy (2.46) (errata #25:
/// "dim q < 6"). Both are the SVD pseudo-inverse, which equals the book's formula when J has full
/// rank in the sense of the method and is the finite truncated-SVD solution J⁺y when it has not.
VecX pseudoInverseSolve(const Mat6X& J, const Vec6& y, const VelocityIkOptions& options, const char* who,
                        DifferentialIkReport& report) {
  if (J.cols() == 0) throwBadInput(std::string(who) + ": the Jacobian has no columns");
  checkFinite(J, who, "the Jacobian");
  checkFinite(y, who, "the right-hand side");
  LinearSolveOptions lin;
  lin.rank_tol = options.rank_tol;
  const MatX Jx = J;
  const VecX yx = y;
  const Eigen::Index m = J.cols();
  const LinearSolveResult s = m >= 6 ? minNormSolve(Jx, yx, lin) : leastSquaresSolve(Jx, yx, lin);
  report.method = m == 6 ? DifferentialIkMethod::Inverse
                         : (m > 6 ? DifferentialIkMethod::MinimumNorm : DifferentialIkMethod::LeastSquares);
  report.rank = s.rank;
  report.singular = !s.full_rank;
  report.status = s.full_rank ? DifferentialIkStatus::Ok : DifferentialIkStatus::Singular;
  report.sigma_min = s.sigma_min;
  report.sigma_max = s.sigma_max;
  report.residual = s.residual;
  return s.x;
}

// ---- spherical wrist -------------------------------------------------------------------------

/// The line of joint i's axis at the pose given by the link frames (§3.4): θ joint: z_{i−1}
/// through p_{0,i−1}; α joint: x_i through p_{0,i}.
struct AxisLine {
  Vec3 u, p;
};

double chainLengthScale(const Robot& robot) {
  double L = robot.tool.p.norm();
  for (const DHJoint& j : robot.joints) L += std::abs(j.d) + std::abs(j.a);
  return L > 0 ? L : 1.0;
}

/// Checks the structure of (2.52)–(2.54) at the link frames T and returns the wrist centre in K_0,
/// or an explanation in `why` (empty on success).
Vec3 wristCentre(const Robot& robot, const std::vector<Frame>& T, const VelocityIkOptions& options,
                 std::string& why) {
  why.clear();
  if (robot.dof() != 6) {
    why = "the decomposition needs 6 joints, the robot has " + std::to_string(robot.dof());
    return Vec3::Zero();
  }
  AxisLine ax[3];
  for (int k = 0; k < 3; ++k) {
    const int i = 3 + k;  // joints 4, 5, 6
    switch (robot.joints[i].variable) {
      case JointVariable::Theta: ax[k] = {T[i].R.col(2), T[i].p}; break;
      case JointVariable::Alpha: ax[k] = {T[i + 1].R.col(0), T[i + 1].p}; break;
      case JointVariable::Revolute: ax[k] = {T[i + 1].R * robot.joints[i].axis, T[i + 1].p}; break;
      default:
        why = "joint " + std::to_string(i + 1) + " is prismatic (the last three joints must be revolute)";
        return Vec3::Zero();
    }
  }
  for (int k = 0; k < 2; ++k) {
    if (ax[k].u.cross(ax[k + 1].u).norm() <= options.wrist_tol) {
      why = "the axes of joints " + std::to_string(k + 4) + " and " + std::to_string(k + 5) + " are parallel";
      return Vec3::Zero();
    }
  }
  // The point nearest to the three lines: Σ (I − u uᵀ)(w − p_k) = 0 (positive definite system,
  // since the axes are not all parallel).
  Mat3 M = Mat3::Zero();
  Vec3 b = Vec3::Zero();
  for (const AxisLine& a : ax) {
    const Mat3 P = Mat3::Identity() - a.u * a.u.transpose();
    M += P;
    b += P * a.p;
  }
  const Vec3 w = M.ldlt().solve(b);
  const double tol = options.wrist_tol * chainLengthScale(robot);
  for (int k = 0; k < 3; ++k) {
    const Vec3 r = w - ax[k].p;
    const double dist = (r - ax[k].u * ax[k].u.dot(r)).norm();
    if (!(dist <= tol)) {
      std::ostringstream os;
      os << "the axes of joints 4-6 do not meet in one point (axis of joint " << k + 4 << " misses it by "
         << dist << " m)";
      why = os.str();
      return Vec3::Zero();
    }
  }
  return w;
}

SphericalWristFrames framesAt(const Robot& robot, const VecX& q, const VelocityIkOptions& options,
                              const char* who) {
  checkJointVector(robot, q.size());
  checkFinite(q, who, "q");
  const std::vector<Frame> T = linkFrames(robot, q);
  std::string why;
  const Vec3 w = wristCentre(robot, T, options, why);
  if (!why.empty()) throwBadInput(std::string(who) + ": robot '" + robot.name + "' has no spherical wrist: " + why);
  SphericalWristFrames f;
  f.T_06 = T[6];
  f.T_06s = Frame(T[6].R, w);                        // K_{6*}: axes of K_6, origin at the wrist centre
  f.T_6sE = f.T_06s.inverse() * T[6] * robot.tool;   // T_{6*,E} = T_{6*,6} T_{6,E}   (2.54)
  f.T_BE = robot.base * T[6] * robot.tool;           // (1.114)
  return f;
}

Mat6 wristCentreJacobianAt(const Robot& robot, const VecX& q, const SphericalWristFrames& f) {
  const Mat6X J0 = jacobian(robot, q, JacobianFrame::Reference);  // ^0J_6 at O_6   (2.84)
  const Vec3 r = f.T_06s.p - f.T_06.p;                             // O_6 → w, in K_0
  const Mat3 At = f.T_06.R.transpose();
  Mat6 J;
  for (int i = 0; i < 6; ++i) {
    const Vec3 w0 = J0.col(i).tail<3>();
    const Vec3 v0 = J0.col(i).head<3>() + w0.cross(r);  // rigid-body shift (2.2)
    J.col(i) << At * v0, At * w0;                         // ^{6*} axes = ^6 axes
  }
  return J;
}

/// One 3×3 block of (2.60)/(2.61): M⁻¹ y by the cofactors (2.49)–(2.51), or the truncated
/// pseudo-inverse M⁺y when |det M| ≤ block_tol·‖M‖_F³ (then `singular` is set).
Vec3 solveBlock(const Mat3& M, const Vec3& y, const VelocityIkOptions& options, double& det, bool& singular) {
  det = det3x3Cofactor<double>(M);  // (2.51)
  const double scale = M.norm();
  singular = !(std::abs(det) > options.block_tol * scale * scale * scale);
  if (!singular) return inverse3x3Cofactor<double>(M, options.block_tol) * y;  // (2.49)
  LinearSolveOptions lin;
  lin.rank_tol = options.rank_tol;
  return minNormSolve(MatX(M), VecX(y), lin).x;
}

/// [[A, 0], [B, C]] x = rhs (2.58)–(2.61): x_A = A⁻¹ rhs_v (2.60), x_B = C⁻¹{rhs_ω − B x_A} (2.61).
VecX solveBlockTriangular(const VelocityIkOptions& options, SphericalWristReport& r) {
  const Mat3 A = r.J_wc.topLeftCorner<3, 3>(), B = r.J_wc.bottomLeftCorner<3, 3>(),
             C = r.J_wc.bottomRightCorner<3, 3>();
  const Vec3 xA = solveBlock(A, r.rhs.head<3>(), options, r.det_A, r.arm_singular);         // (2.60)
  const Vec3 xB = solveBlock(C, r.rhs.tail<3>() - B * xA, options, r.det_C, r.wrist_singular);  // (2.61)
  VecX x(6);
  x << xA, xB;
  r.method = DifferentialIkMethod::BlockTriangular;
  r.singular = r.arm_singular || r.wrist_singular;
  r.status = r.singular ? DifferentialIkStatus::Singular : DifferentialIkStatus::Ok;
  const Vec6 sv = Eigen::JacobiSVD<Mat6>(r.J_wc).singularValues();  // σ_1 ≥ … ≥ σ_6
  r.rank = static_cast<int>((sv.array() > options.rank_tol * sv(0)).count());
  r.sigma_max = sv(0);
  r.sigma_min = sv(5);
  r.residual = (r.J_wc * x - r.rhs).norm();
  return x;
}

}  // namespace

// ---- the velocity and acceleration algorithms (2.33), (2.41), (2.46), (2.103) ----------------

VelocityIkResult velocityIK(const Mat6X& J, const Vec6& twist, const VelocityIkOptions& options) {
  VelocityIkResult out;
  out.qd = pseudoInverseSolve(J, twist, options, "velocityIK", out);  // (2.33)/(2.41)/(2.46)
  return out;
}

VelocityIkResult velocityIK(const Robot& robot, const VecX& q, const Vec3& v, const Vec3& omega,
                            JacobianFrame frame, const VelocityIkOptions& options) {
  checkJointVector(robot, q.size());
  checkFinite(q, "velocityIK", "q");
  Vec6 twist;
  twist << v, omega;
  return velocityIK(jacobian(robot, q, frame), twist, options);
}

AccelerationIkResult accelerationIK(const Mat6X& J, const Vec6& Jdot_qdot, const Vec3& a, const Vec3& epsilon,
                                    const VelocityIkOptions& options) {
  Vec6 y;
  y << a, epsilon;
  checkFinite(y, "accelerationIK", "the acceleration");
  checkFinite(Jdot_qdot, "accelerationIK", "J̇q̇");
  AccelerationIkResult out;
  out.qdd = pseudoInverseSolve(J, Vec6(y - Jdot_qdot), options, "accelerationIK", out);  // (2.103)
  return out;
}

AccelerationIkResult accelerationIK(const Robot& robot, const VecX& q, const VecX& qd, const Vec3& a,
                                    const Vec3& epsilon, JacobianFrame frame, const VelocityIkOptions& options) {
  checkJointVector(robot, q.size());
  checkJointVector(robot, qd.size());
  checkFinite(q, "accelerationIK", "q");
  checkFinite(qd, "accelerationIK", "qd");
  // J̇q̇ in the Jacobian's point/frame: (2.97), (2.98), or the TCP by (B.26)/(2.105).
  const Vec6 Jdq = jacobianDotTimesQdot(robot, q, qd, frame);
  return accelerationIK(jacobian(robot, q, frame), Jdq, a, epsilon, options);
}

// ---- spherical wrist (2.52)–(2.61), (2.104)–(2.105) ------------------------------------------

bool hasSphericalWrist(const Robot& robot, const VelocityIkOptions& options) {
  if (robot.dof() != 6) return false;
  std::string why;
  wristCentre(robot, linkFrames(robot, VecX(VecX::Zero(6))), options, why);
  return why.empty();
}

SphericalWristFrames sphericalWristFrames(const Robot& robot, const VecX& q, const VelocityIkOptions& options) {
  return framesAt(robot, q, options, "sphericalWristFrames");
}

Mat6 wristCentreJacobian(const Robot& robot, const VecX& q, const VelocityIkOptions& options) {
  return wristCentreJacobianAt(robot, q, framesAt(robot, q, options, "wristCentreJacobian"));
}

Vec6 tcpToWristCentreVelocity(const Frame& T_6sE, const Vec3& v_E, const Vec3& omega_E) {
  // (2.1)–(2.2) with K_0 := K_E, K_2 := K_{6*}, T_{0,2} := T_{6*,E}⁻¹: the wrist centre lies at
  // −A_{6*,E}⁻¹ p_{6*,E} in K_E, so this is A_{6*,E}{^Ev_E + ^Eω_E × (−A_{6*,E}⁻¹ p_{6*,E})} (2.56)
  // and A_{6*,E} ^Eω_E (2.57).
  Vec6 twist_E;
  twist_E << v_E, omega_E;
  return twistTransfer(T_6sE.inverse(), twist_E);
}

Vec6 tcpToWristCentreAcceleration(const Frame& T_6sE, const Vec3& omega_E, const Vec3& a_E, const Vec3& epsilon_E) {
  const Mat3& A = T_6sE.R;
  const Vec3 r = -(A.transpose() * T_6sE.p);
  Vec6 out;
  out << A * (a_E + epsilon_E.cross(r) + omega_E.cross(omega_E.cross(r))),  // (2.105)
      A * epsilon_E;                                                         // (2.104)
  return out;
}

SphericalWristVelocityIkResult sphericalWristVelocityIK(const Robot& robot, const VecX& q, const Vec3& v_E,
                                                        const Vec3& omega_E, const VelocityIkOptions& options) {
  const char* who = "sphericalWristVelocityIK";
  checkFinite(v_E, who, "v_E");
  checkFinite(omega_E, who, "omega_E");
  SphericalWristVelocityIkResult out;
  out.frames = framesAt(robot, q, options, who);
  // (2.55): the TCP twist in K_E.
  const Mat3 At_BE = out.frames.T_BE.R.transpose();
  out.rhs = tcpToWristCentreVelocity(out.frames.T_6sE, At_BE * v_E, At_BE * omega_E);  // (2.56)–(2.57)
  out.J_wc = wristCentreJacobianAt(robot, q, out.frames);                              // (2.58)
  out.qd = solveBlockTriangular(options, out);                                         // (2.59)–(2.61)
  return out;
}

SphericalWristAccelerationIkResult sphericalWristAccelerationIK(const Robot& robot, const VecX& q, const VecX& qd,
                                                                const Vec3& a_E, const Vec3& epsilon_E,
                                                                const VelocityIkOptions& options) {
  const char* who = "sphericalWristAccelerationIK";
  checkJointVector(robot, qd.size());
  checkFinite(qd, who, "qd");
  checkFinite(a_E, who, "a_E");
  checkFinite(epsilon_E, who, "epsilon_E");
  SphericalWristAccelerationIkResult out;
  out.frames = framesAt(robot, q, options, who);
  out.J_wc = wristCentreJacobianAt(robot, q, out.frames);
  const SphericalWristFrames& f = out.frames;
  // ω of the wrist body from q̇ (the same vector at every point): ^{6*}ω = C-part of J_wc q̇, and
  // ^Eω_E = A_{6*,E}ᵀ ^{6*}ω.
  const Vec3 omega_6 = (out.J_wc * qd).tail<3>();
  const Vec3 omega_E = f.T_6sE.R.transpose() * omega_6;
  const Mat3 At_BE = f.T_BE.R.transpose();
  const Vec6 acc_wc = tcpToWristCentreAcceleration(f.T_6sE, omega_E, At_BE * a_E, At_BE * epsilon_E);  // (2.104)–(2.105)
  // J̇_{6*}q̇: the flange's [^6a_6; ^6ε_6] at q̈ = 0 (2.98), moved from O_6 to the wrist centre by
  // (B.26), r = p_{6,6*} in K_6 axes.
  const Vec6 flange = jacobianDotTimesQdot(robot, q, qd, JacobianFrame::Flange);
  const Vec3 r = f.T_06.R.transpose() * (f.T_06s.p - f.T_06.p);
  const Vec3 eps6 = flange.tail<3>();
  Vec6 Jdq_wc;
  Jdq_wc << flange.head<3>() + eps6.cross(r) + omega_6.cross(omega_6.cross(r)), eps6;
  out.rhs = acc_wc - Jdq_wc;                    // (2.103): [a; ε] − J̇q̇ at the wrist centre
  out.qdd = solveBlockTriangular(options, out);  // (2.60)–(2.61) applied to (2.103)
  return out;
}

}  // namespace trajkit

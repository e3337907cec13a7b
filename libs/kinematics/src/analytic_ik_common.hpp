#pragma once
// Internal pieces shared by the closed-form solvers (analytic_ik_*.cpp): structure checks on
// the DH rows, the spherical-wrist subproblem (1.173), and the final conversion of raw DH
// values into checked IkSolutions. Not installed; not part of the public API.
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "trajkit/core/trig_equation.hpp"
#include "trajkit/kinematics/analytic_ik.hpp"

namespace trajkit::analytic_ik {

/// One branch before the final checks. `raw` holds the DH parameter that is the joint
/// variable (θ_i, or d_i for a prismatic joint) including the row's constant offset.
struct Candidate {
  VecX raw;
  std::string branch;
  bool singular = false;
};

/// Everything a solver needs besides the target: the robot, the options, the tolerances
/// scaled to the robot, and the reference configuration in raw DH values.
struct Context {
  Context(const Robot& robot, const AnalyticIkOptions& options, const char* family);

  const Robot& robot;
  const AnalyticIkOptions& options;
  std::string family;
  double length_scale = 1;  ///< L: sum of the constant |d| and |a| of the rows
  double eps_len = 0;       ///< ε·L: a length below this counts as zero
  std::optional<VecX> ref_raw;  ///< options.q_ref + offsets, when given
  std::vector<std::string> notes;  ///< unreachable branches, for IkResult::message

  /// T_{0,m} = T_{B,0}⁻¹ T_{B,E} T_{m,E}⁻¹ (1.119); BadInput when T_BE is not finite or its
  /// rotation is not orthonormal with determinant +1 (tolerance 1e-6).
  Frame flange(const Frame& T_BE) const;
  /// The free value of joint i at a singularity: the reference if given, otherwise 0 (+offset).
  double freeRaw(int i) const;
  /// core's Appendix A options with the zero band of an equation whose A and B have the
  /// dimension length^power.
  TrigEquationOptions trigOptions(int power) const;

  // Structure checks; each throws BadInput naming the family, the joint (1-based) and field.
  void requireDof(int n) const;
  void requireVariable(int i, JointVariable v) const;
  void requireAlpha(int i, double alpha) const;
  void requireZero(int i, const char* field) const;
  void requireNonZero(int i, const char* field) const;
  /// σ = sin α ∈ {+1, −1} for a row whose α must be ±90°.
  int requireRightAngle(int i) const;
};

/// Raw DH value ↔ joint variable: raw = offset + q   (the offset is the row's own entry).
double offsetOf(const DHJoint& joint);

/// sign(x) with sign(0) = +1: the convention of every configuration indicator.
inline int signOf(double x) { return x < 0 ? -1 : +1; }

/// "d1=+1,d23=-1,d5=+1"
std::string branchString(std::initializer_list<std::pair<const char*, int>> indicators);

/// T_{i−1,i} from a raw DH value (1.120).
Frame dhRaw(const DHJoint& joint, double raw);

/// The spherical wrist rows 4–6 with α4 = −α5 = ∓90°, α6 = 0 give A_{3,6} = Rz(θ4)·Ry(σθ5)·Rz(θ6),
/// σ = −sin α4, i.e. the Euler matrix Euler(θ4, σθ5, θ6) (1.163). Solves (1.173) for raw
/// (θ4, θ5, θ6) on branch d5 = sign(S5) (Euler branch σ·d5). At S5 = 0 only θ4 ± θ6 is
/// determined: it is split by the reference (1.69) or with θ6 = 0, and d5 = −1 returns the
/// mirrored set (θ4+π, −θ5, θ6+π). `singular` is set in that case.
struct WristAngles {
  double t4 = 0, t5 = 0, t6 = 0;
  bool singular = false;
};
WristAngles solveEulerWrist(const Mat3& A36, int sigma, int d5, const Context& ctx, int first_joint);

/// Converts the candidates into IkSolutions (joint variables, angles wrapped or moved into the
/// limits by 2π), checks each by FK against T_BE (dropping failures, noted in the message)
/// and sets the status.
IkResult finishSolutions(const Context& ctx, const Frame& T_BE, std::vector<Candidate> candidates);

}  // namespace trajkit::analytic_ik

namespace trajkit::analytic_ik {

// Per-family structure checks (BadInput when the rows do not fit) and indicator functions,
// defined next to each solver.
void checkPumaBook(const Context& ctx);
struct Puma560Signs {
  int s1, s3, s4;  ///< σ_i = sin α_i of rows 1, 3, 4
};
Puma560Signs checkPuma560(const Context& ctx);
void checkElbow(const Context& ctx);
int checkStanford(const Context& ctx);  ///< returns the wrist's σ = −sin α4
void checkScara(const Context& ctx);

std::string pumaBookIndicators(const Context& ctx, const VecX& q);
std::string puma560Indicators(const Context& ctx, const VecX& q);
std::string elbowIndicators(const Context& ctx, const VecX& q);
std::string stanfordIndicators(const Context& ctx, const VecX& q);
std::string scaraIndicators(const Context& ctx, const VecX& q);

}  // namespace trajkit::analytic_ik

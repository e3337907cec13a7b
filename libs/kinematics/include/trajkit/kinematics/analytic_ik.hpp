#pragma once
// Closed-form inverse geometry with every branch (spec/10 §5): the book's simplified Puma-560
// by decomposition (Ex. 1.20), the real PUMA 560 (Paul/Lee closed form for its DH table), the
// Elbow manipulator by single-unknown equations (Ex. 1.21), the Stanford arm with an Euler
// wrist, and the SCARA (T R R arm + tool roll about z).
//
// Every solver takes the target T_{B,E}, works in T_{0,m} = T_{B,0}⁻¹ T_{B,E} T_{m,E}⁻¹ (1.119),
// reads the link dimensions from the robot's DH rows (checking that the rows have the
// structure the closed form needs: BadInput otherwise), and returns all branches. Each
// solution carries its configuration indicators δ = ±1 as `branch`, e.g. "d1=+1,d23=-1,d5=+1",
// and its FK residual. Angles are wrapped to (−π, π]; when only a 2π-shifted representative
// of a revolute angle lies inside the joint limits, that representative is returned instead.
// A solution outside the limits is kept and flagged within_limits = false.
//
// Branch indicators (sign(0) counts as +1) and their physical meaning:
//  puma_book  "d1,d23,d5"  d1  = sign(C1 w_x + S1 w_y), w = wrist centre: +1 the wrist centre is
//                              in front of the shoulder along the arm-plane direction (C1, S1, 0),
//                              −1 behind it (the shoulder "left/right arm" pair, θ1 vs ≈θ1+π);
//                          d23 = sign(C3): the elbow pair; with a2, d4 > 0 the elbow lies above
//                              the shoulder–wrist-centre line (elbow up) iff d1·d23 = −1;
//                          d5  = sign(S5): wrist no-flip (+1) / flip (−1), (θ4,θ5,θ6) ↔
//                              (θ4±π, −θ5, θ6±π).
//  puma560    "d1,d23,d5"  the same meanings; d23 = sign(d4 C3 − σ3 a3 S3) with σ3 = sin α3
//                              (for the real PUMA sign(d4 C3 + a3 S3)), which is sign(C3) when
//                              a3 = 0; elbow up iff d1·d23 = −1 (a2, d4 > 0).
//  elbow      "d1,d234,d3" d1 = sign(C1 p_x + S1 p_y) (q1 = atan2(p_y,p_x) or that + π),
//                          d234 = sign(S5) (wrist flip, q2+q3+q4 vs that + π),
//                          d3 = sign(S3) (elbow up/down in the arm plane).
//  stanford   "d1,d3,d5"   d1 = sign(C1 w_x + S1 w_y) as for the Puma; d3 = sign of the
//                          prismatic extension d3 (−1: the boom points backwards through the
//                          shoulder, normally outside the joint limits); d5 = sign(S5).
//  scara      "d3"         d3 = sign(S3): right-handed (+1) / left-handed (−1) elbow seen from +z0.
#include <string>

#include "trajkit/core/frame.hpp"
#include "trajkit/core/types.hpp"
#include "trajkit/kinematics/ik_types.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

struct AnalyticIkOptions {
  /// Relative tolerance ε of the degeneracy tests: a length counts as zero below ε·L, with L
  /// the sum of the robot's constant |d| and |a| (so the tests do not depend on the units),
  /// a unit-vector component below ε. Default 1e-10, the Euler-inverse band of core.
  double singular_tol = 1e-10;
  /// Relative band of the reachability tests (|C3| ≤ 1, Appendix A radicands): values up to
  /// this far outside are snapped to the boundary and flagged singular (double root), further
  /// out the branch is unreachable. Default 1e-12, as core's solveTrigLinear.
  double reach_tol = 1e-12;
  /// A solution whose FK residual (‖Δp‖ in m + rotation angle in rad) exceeds this is a
  /// numerical failure; it is dropped and reported in the message. Default 1e-8.
  double residual_tol = 1e-8;
  /// Angular tolerance of the SCARA orientation test (the target must be a rotation about
  /// z0) and of the structure checks on α, rad. Default 1e-9.
  double angle_tol = 1e-9;
  /// Optional reference configuration (e.g. the previous one on a path), size dof(). At a
  /// singularity the undetermined joint takes its value from here (the Euler split uses the
  /// previous-value rule (1.69), (1.72)–(1.73)); without it the free joint is set to 0.
  VecX q_ref;
};

/// The book's simplified Puma-560 (Table 1.1 + Table 1.2 Puma wrist, optional d6), by
/// decomposition (1.171)–(1.182) with the corrected (1.180) (spec §13 #18): up to 8 solutions.
/// Rows (θ, d, a, α): (·,d1,0,−90°) (·,d2,a2,0) (·,0,0,+90°) (·,d4,0,−90°) (·,0,0,+90°) (·,d6,0,0);
/// d1 (base height, not in the book) and the θ offsets are allowed. Needs a2 ≠ 0, d4 ≠ 0.
IkResult pumaBookInverse(const Robot& robot, const Frame& T_BE, const AnalyticIkOptions& options = {});

/// The real PUMA 560 (standard DH, a3 and d3 offsets): up to 8 solutions. Rows (d, a, α):
/// (d1,a1,σ1·90°) (d2,a2,0) (d3,a3,σ3·90°) (d4,0,σ4·90°) (0,0,−σ4·90°) (d6,0,0) with σ = ±1;
/// the PUMA 560 has σ1 = +1, σ3 = −1, σ4 = +1, d1 = a1 = d2 = d6 = 0. Needs a2 ≠ 0.
IkResult puma560Inverse(const Robot& robot, const Frame& T_BE, const AnalyticIkOptions& options = {});

/// The Elbow manipulator (Table 1.1 arm + Elbow wrist, a4 ≠ 0), Ex. 1.21 (1.185)–(1.215) with
/// fixes #19–#21: up to 8 candidates; branches with |C3| > 1 are unreachable, not returned.
/// Rows: (·,d1,0,+90°) (·,0,a2,0) (·,0,a3,0) (·,0,a4,−90°) (·,0,0,+90°) (·,d6,0,0); needs a2, a3 ≠ 0.
IkResult elbowInverse(const Robot& robot, const Frame& T_BE, const AnalyticIkOptions& options = {});

/// Stanford arm (R R T, Table 1.1) + Euler wrist by decomposition (1.172)–(1.173): up to 8.
/// Rows: (·,d1,0,−90°) (·,d2,0,+90°) (θ3,·,0,α3) prismatic, (·,0,0,σ·90°) (·,0,0,−σ·90°) (·,d6,0,0).
IkResult stanfordInverse(const Robot& robot, const Frame& T_BE, const AnalyticIkOptions& options = {});

/// SCARA: T R R arm (Table 1.1) + roll joint about z, 4 DOF: up to 2 solutions. The target
/// orientation (after removing the roll row's constant part) must be a rotation about z0,
/// otherwise the pose is unreachable. Rows: (θ1,·,0,0) prismatic, (·,d2,a2,0) (·,d3,a3,0)
/// (·,d4,a4,α4) revolute; needs a2, a3 ≠ 0.
IkResult scaraInverse(const Robot& robot, const Frame& T_BE, const AnalyticIkOptions& options = {});

/// The configuration indicators of q for the robot's ik_family, in the format and with the
/// meaning of the solvers' `branch` (so IK(FK(q)) contains a solution with this branch that
/// equals q modulo 2π). Empty for robots without an analytic family. BadInput for an
/// unknown family or a wrong-sized q.
std::string analyticIndicators(const Robot& robot, const VecX& q);

}  // namespace trajkit

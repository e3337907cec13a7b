#pragma once
// Tool-frame goals and vias of the collocation (spec/70 §O2.6, §O2.7): rows on the joint vector
// of one node that put a tool frame E′ (flange · `tool`) at a target frame T* in the base frame,
//
//   r_p = p(q) − p*                          (selected rows of x, y, z)
//   r_R = ½ vee(R*ᵀR(q) − R(q)ᵀR*)            (3 rows, = sin θ · axis of R*ᵀR)   c_R = tr(R*ᵀR(q)) ≥ 1
//   z-axis only: x*ᵀz(q) = 0, y*ᵀz(q) = 0,  z*ᵀz(q) ≥ 0
//
// each an equality (tolerance 0) or −tol ≤ r ≤ tol; the safeguard rows c_R and z*ᵀz are
// inequalities that exclude the θ = π branch of r_R = 0. Values and exact Jacobians come from
// the kinematics templates on ceres::Jet (src/frame_target.cpp).
#include <array>
#include <vector>

#include "trajkit/core/frame.hpp"
#include "trajkit/core/types.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit::optimize {

struct FrameTarget {
  enum class Orientation { None, Full, ZAxis };
  Frame target;                          ///< T*_{B,E′}: the wanted tool frame in the base frame
  Frame tool;                            ///< T_{m,E′}: the tool frame on the flange (robot.tool by default)
  std::array<bool, 3> position{true, true, true};  ///< rows of r_p: x, y, z
  Orientation orientation = Orientation::Full;
  double position_tol = 0;     ///< m; 0 = equalities
  double orientation_tol = 0;  ///< on each row of r_R (sin θ · axis) or of the z-axis rows
};

/// Number of rows of a target: selected position rows, plus 3 + 1 (Full) or 2 + 1 (ZAxis).
int frameRowCount(const FrameTarget& target);

/// Row bounds lo ≤ r ≤ hi (rows in the order of frameResidual); ±∞ for one-sided rows.
void frameRowBounds(const FrameTarget& target, double* lo, double* hi);

/// The frame E′ at q: T_{B,0} · T_{0,m}(q) · tool.
Frame toolFrame(const Robot& robot, const Frame& tool, const VecX& q);

/// r(q) (frameRowCount rows) and, when `jacobian` is not null, ∂r/∂q (rows × n, row-major)
/// from Jet passes of 8 directions (⌈n/8⌉ passes).
void frameResidual(const Robot& robot, const FrameTarget& target, const double* q, double* r,
                   double* jacobian = nullptr);

/// Errors at q for reports: the norm of the selected position components of p(q) − p* (m), and
/// the orientation error (rad): the angle of R*ᵀR(q) (Full), the angle between the z axes
/// (ZAxis), NaN (None: not constrained).
struct FrameError {
  double position = 0, orientation = 0;
};
FrameError frameError(const Robot& robot, const FrameTarget& target, const VecX& q);

/// A joint vector near `seed` that reaches the target (the initial guess of §O5.1 item 1):
/// for a full frame (x, y, z, rot) on a robot with an analytic family, the analytic branch
/// within the joint limits nearest to `seed`; then (or otherwise) Levenberg–Marquardt on the
/// equality rows from there. Throws Numerical when no joint vector within [q_min, q_max] brings
/// the residual below 1e-9.
VecX frameGuess(const Robot& robot, const FrameTarget& target, const VecX& seed, const VecX& q_min,
                const VecX& q_max);

}  // namespace trajkit::optimize

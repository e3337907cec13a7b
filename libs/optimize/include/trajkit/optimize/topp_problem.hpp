#pragma once
// The input of time-optimal path parameterisation (spec/70 §O4, §O11): a fixed joint path
// q(s), velocity, acceleration and torque limits, boundary speeds, the grid and where the
// path constraints are evaluated (the scheme of §O4.4).
#include <vector>

#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/model/robot.hpp"
#include "trajkit/optimize/geometric_path.hpp"

namespace trajkit::optimize {

/// Where the path-dependent rows of interval k are evaluated (§O4.4).
enum class ToppScheme {
  Midpoint,       ///< at s_{k+½} with b_{k+½} = (b_k + b_{k+1})/2 [V09]; second order (default)
  Interpolation,  ///< at s_k with (a_k, b_k) and at s_{k+1} with (a_k, b_{k+1}) [PP18]; TOPP-RA's default
  Collocation,    ///< at s_k with (a_k, b_k) only [PP18]; optimistic
};
const char* toString(ToppScheme scheme);

/// Joint limits of the path timing, vectors of n (empty: no limit of that kind; ±∞ entries
/// allowed). |q̇_i| ≤ qd_max_i; qdd_min_i ≤ q̈_i ≤ qdd_max_i; tau_min_i ≤ τ_i ≤ tau_max_i.
struct PathLimits {
  VecX qd_max, qdd_min, qdd_max, tau_min, tau_max;
  bool hasTorque() const { return tau_min.size() > 0 || tau_max.size() > 0; }
};

struct ToppProblem {
  /// The robot: needed for torque limits (τ = m a + c b + g by inverse dynamics) and for the
  /// torques of the output; may be null for velocity/acceleration-only problems.
  const Robot* robot = nullptr;
  /// gravity and armature as given (Armature::reflected: G²Jm on the diagonal of H only, the
  /// Robotics Toolbox model of the R-M1 references of §O7); friction = true adds the exact
  /// Coulomb torque |G|·Tc(sign q′) to g(s) (valid since ṡ > 0); viscous friction is not part
  /// of the rows.
  DynamicsOptions dynamics{true, Armature::full, false};
  const GeometricPath* path = nullptr;
  PathLimits limits;
  double sd_start = 0, sd_end = 0;  ///< ṡ at the first and the last gridpoint (1/s)
  /// Gridpoints s_0 = path.sStart() < … < s_N = path.sEnd(); every corner of the path must be
  /// one of them (b = 0 there).
  std::vector<double> grid;
  ToppScheme scheme = ToppScheme::Midpoint;
  /// Objective (§O4.3) J = w_time·T + w_energy·∫‖τ‖²_W dt with W_i = 1/τref_i², τref_i =
  /// max(|τmin_i|, |τmax_i|) (1 where unbounded): the energy term needs torque limits and the
  /// convex method (the reachability passes are time-optimal only).
  double w_time = 1.0;
  double w_energy = 0.0;
};

/// N + 1 uniformly spaced gridpoints over [path.sStart(), path.sEnd()].
std::vector<double> uniformGrid(const GeometricPath& path, int N);
/// Every breakpoint of the path (knots, corners) plus uniform filling by s-length, at least N
/// intervals in all (§O4.4 `grid: breakpoints`).
std::vector<double> breakpointGrid(const GeometricPath& path, int N);

/// Checks sizes, signs and the grid (BadInput naming what is wrong): limit vectors of length
/// n, qd_max > 0, qdd_min < 0 < qdd_max, tau_min < tau_max, a strictly increasing grid from
/// sStart() to sEnd() containing every corner, boundary speeds ≥ 0 and finite.
void validate(const ToppProblem& problem);

/// τ = ID(q, q̇, q̈) with the problem's dynamics (diagonal armature when asked); `tau` sized here.
void toppInverseDynamics(const ToppProblem& problem, const VecX& q, const VecX& qd, const VecX& qdd, DynamicsWorkspace& ws,
                         VecX& tau);

}  // namespace trajkit::optimize

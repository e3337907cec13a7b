#pragma once
// The trajectory-optimisation problem solved by direct collocation (spec/70 §O2, §O3):
// a robot, limits, boundary states, joint via points, the time specification, the objective
// weights and the transcription. Plain data (Ruckig-style input struct); checkWellPosed()
// validates it before anything is solved.
#include <optional>
#include <vector>

#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/model/robot.hpp"
#include "trajkit/optimize/clearance_provider.hpp"
#include "trajkit/optimize/frame_target.hpp"
#include "trajkit/optimize/limits.hpp"

namespace trajkit::optimize {

enum class Scheme {
  Trapezoidal,         ///< (T): 2n defects per interval, trapezoid quadrature
  HermiteSimpson,      ///< (HS), separated form: midpoint blocks, 4n defects per interval
  LinearAcceleration,  ///< (LA): q̈ piecewise linear, q and q̇ its exact integrals
};

enum class DynamicsForm {
  Inverse,  ///< tau_p − ID(q_p, qd_p, qdd_p) = 0 at every point; block [q|qd|qdd|tau] (default)
  Forward,  ///< block [q|qd|tau]; q̈_p = FD(q_p, qd_p, tau_p) = H⁻¹(τ − h) inside the defects (§O2.4)
};

enum class Normalise {
  Limits,  ///< W_τ,i = 1/τref_i², W_a,i = 1/q̈ref_i², W_j,i = 1/jref_i² (§O3.1): terms per second
  None,    ///< all weights 1 (SI units)
};

/// A boundary state: q given (or a tool frame, goal only); qd and qdd each given or free (nullopt).
struct BoundaryState {
  VecX q;                   ///< with `frame`: the initial guess of q (guessFrameWaypoints), not a constraint
  std::optional<VecX> qd;   ///< default rest (set to zero by the caller); nullopt = free
  std::optional<VecX> qdd;  ///< nullopt = free (the default)
  std::optional<FrameTarget> frame;  ///< a tool-frame goal (§O2.6) instead of fixed q
};

/// A via point on the node shared by two phases (§O2.7): a joint vector, or a tool frame.
struct Via {
  VecX q;                        ///< with `frame`: the initial guess of q, not a constraint
  std::optional<double> time;    ///< passage time from the start, s; nullopt = free
  bool stop = false;             ///< q̇ = 0 at the via
  std::optional<int> intervals;  ///< intervals of the phase arriving at this via
  std::optional<FrameTarget> frame;  ///< a tool-frame via (FK rows) instead of fixed q
};

struct TimeSpec {
  bool fixed = false;
  double T = 0;          ///< the duration when fixed
  double T_min = 1e-3;   ///< bounds of a free duration, s
  double T_max = 1e3;
  bool T_max_given = false;  ///< the user bounded T from above (well-posedness rule 2)
  std::optional<double> initial;  ///< initial-guess duration (overrides the planner's T⁰)
  /// Intervals of the last phase when vias give their own (nullopt = by duration share).
  std::optional<int> last_intervals;
};

/// J = w_T ΣT + w_E ∫‖τ‖²_W + w_J ∫‖q⃛‖²_W + w_A ∫‖q̈‖²_W + ρ_τ ∫‖τ‖²_W + ρ_J ∫‖q⃛‖²_W   (§O3.1)
struct ObjectiveWeights {
  double time = 1.0;
  double energy = 0.0;
  double jerk = 0.0;
  double acceleration = 0.0;
  double reg_torque = 0.0;  ///< ρ_τ (the io layer resolves `auto` to 1e-2 when time > 0)
  double reg_jerk = 0.0;    ///< ρ_J
  Normalise normalise = Normalise::Limits;
};

struct CollocationProblem {
  const Robot* robot = nullptr;
  DynamicsOptions dynamics;
  JointLimits limits;
  BoundaryState start;
  BoundaryState goal;
  std::vector<Via> vias;
  TimeSpec time;
  ObjectiveWeights objective;
  Scheme scheme = Scheme::Trapezoidal;
  DynamicsForm form = DynamicsForm::Inverse;
  int intervals = 100;  ///< total N (≥ 2, ≥ 1 per phase)
  ClearanceRows clearance;  ///< signed-distance rows d_p(q_k) − m ≥ 0 per point (spec/80 §S4.5); none by default

  int dof() const { return robot ? robot->dof() : 0; }
  int numPhases() const { return static_cast<int>(vias.size()) + 1; }
};

/// The waypoints q_start, vias, q_goal in order (for frame targets: their guessed q).
std::vector<VecX> waypoints(const CollocationProblem& problem);

/// Fills q of every frame via and of a frame goal by frameGuess from the previous waypoint
/// (§O5.1 item 1). Throws Numerical naming the via or goal that no joint vector reaches.
void guessFrameWaypoints(CollocationProblem& problem);

/// Well-posedness (§O3.2) and pre-solve checks (§O5.3): sizes and limits, states inside the
/// joint limits, static feasibility at rest states (|g(q)| within the torque limits), fixed T ≥
/// T_kin, via times increasing and < T, min-time with no limit on a moving joint, free T with
/// only energy/jerk/acceleration and no T_max, at least one positive weight. Throws BadInput
/// with `where.key` set to the offending problem-file key (e.g. "limits.tau_max",
/// "objective.time", "vias[1].time"); returns warnings (e.g. "the optimum is T = T_max").
std::vector<std::string> checkWellPosed(const CollocationProblem& problem);

/// T_kin (§O5.3 item 2): max over joints of the rest-to-rest double-integrator minimum time
/// over the joint's total travel Σ|Δq_i| between consecutive waypoints, from q̇max and q̈max
/// alone (a valid lower bound: that time is subadditive in the distance; 0 without limits).
double kinematicMinimumTime(const CollocationProblem& problem);

}  // namespace trajkit::optimize

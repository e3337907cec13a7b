#pragma once
// The continuity report of a written trajectory (planning/continuity.hpp) in result.json and
// on the terminal. Every kind that writes a joint trajectory calls writeContinuity():
//   continuity: {position: {max_jump, t, joint, guaranteed}, velocity: {...}, acceleration: {...},
//                velocity_tolerance, velocity_jumps: [{t, joint, jump, from, to}, ...],
//                velocity_jump_count, warning}
// joint is 1-based (q1..qn), null with fewer than two samples; t is the sample time before
// the jump (the jump lies in (t, t + Δt]). A velocity jump above velocity_tolerance is a step
// a robot cannot follow: velocity_jumps lists the sample intervals with one (at most 20, in
// time order; velocity_jump_count counts them all), and `warning` (null otherwise) names the
// first and the largest with the cause and the remedy; unless --quiet it is printed on stderr.
#include <string>
#include <vector>

#include "common.hpp"
#include "trajkit/planning/continuity.hpp"

namespace trajkit::io {

/// Why the samples' velocity may jump and what the user can do about it; empty when the
/// method guarantees a continuous velocity and the samples show it (a jump is then reported as
/// a defect).
struct ContinuityNote {
  std::string cause;   ///< e.g. "Paul drive transform: ω jumps at the blend start and end (±τ)"
  std::string remedy;  ///< e.g. "use `orientation: rotvec_quartic`"
};

/// Relative velocity tolerance: a jump above 1e-3 × the largest |q̇| of the trajectory (and
/// above 1e-9 absolute) is reported. Smooth plans stay below 1e-6 of it at Δt = 10 ms.
constexpr double kVelocityJumpTolerance = 1e-3;

/// The report of `s` (see continuityReport), written into out.result()["continuity"]; the
/// warning goes to stderr unless `quiet`. Returns the report.
ContinuityReport writeContinuity(Output& out, const JointSamples& s, const std::vector<ContinuityGuarantee>& guarantees,
                                 const ContinuityNote& note, bool quiet);

}  // namespace trajkit::io

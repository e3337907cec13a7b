#include "continuity_output.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

namespace trajkit::io {
namespace {

nlohmann::json jumpJson(const JumpReport& j) {
  return {{"max_jump", j.max_jump},
          {"t", j.joint < 0 ? nlohmann::json(nullptr) : nlohmann::json(j.t)},
          {"joint", j.joint < 0 ? nlohmann::json(nullptr) : nlohmann::json(j.joint + 1)},
          {"guaranteed", j.guaranteed}};
}

}  // namespace

ContinuityReport writeContinuity(Output& out, const JointSamples& s, const std::vector<ContinuityGuarantee>& guarantees,
                                 const ContinuityNote& note, bool quiet) {
  const double speed = s.qd.size() ? s.qd.cwiseAbs().maxCoeff() : 0.0;
  ContinuityOptions options;
  options.velocity_tolerance = std::max(1e-9, kVelocityJumpTolerance * speed);
  const double tolerance = options.velocity_tolerance;
  const ContinuityReport r = continuityReport(s.t, s.q, s.qd, s.qdd, guarantees, options);
  nlohmann::json jumps = nlohmann::json::array();
  for (const JumpReport& j : r.velocity_jumps)
    jumps.push_back({{"t", j.t}, {"joint", j.joint + 1}, {"jump", j.max_jump}, {"from", j.before}, {"to", j.after}});
  nlohmann::json c = {{"position", jumpJson(r.position)},
                      {"velocity", jumpJson(r.velocity)},
                      {"acceleration", jumpJson(r.acceleration)},
                      {"velocity_tolerance", tolerance},
                      {"velocity_jumps", jumps},
                      {"velocity_jump_count", r.velocity_jump_count},
                      {"warning", nullptr}};
  if (r.velocity.max_jump > tolerance) {
    // The first jump in time (what the user meets first in qd.png), then the largest.
    const JumpReport& first = r.velocity_jumps.front();
    std::ostringstream w;
    w.precision(3);
    w << "joint " << first.joint + 1 << " velocity jumps from " << first.before << " to " << first.after << " between t = "
      << first.t << " s and " << first.t_after << " s (unexplained jump " << first.max_jump << ")";
    if (r.velocity_jump_count > 1)
      w << ", and at " << r.velocity_jump_count - 1 << " more sample intervals (largest " << r.velocity.max_jump
        << ", joint " << r.velocity.joint + 1 << " at t = " << r.velocity.t << " s; continuity.velocity_jumps)";
    w << "; ";
    if (note.cause.empty())
      w << "the method guarantees a continuous velocity here, so this is a defect (a sampling or inverse-geometry artefact)";
    else
      w << "cause: " << note.cause << "; remedy: " << note.remedy;
    c["warning"] = w.str();
    if (!quiet) std::cerr << "trajkit: warning: " << w.str() << "\n";
  }
  out.result()["continuity"] = c;
  return r;
}

}  // namespace trajkit::io

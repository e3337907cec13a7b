// The active-set outer loop of the clearance-constrained collocation (spec/80 §S4.5) and the
// certification of its results (§S4.2); see clearance_optimize.hpp.
#include "trajkit/collision/clearance_optimize.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "trajkit/collision/clearance_constraints.hpp"
#include "trajkit/core/format.hpp"

namespace trajkit::collision {

namespace {

/// max |q̈_i| of the collocation interpolant (§O2.12): q̈ is linear between nodes in (T) and
/// (LA), so its maximum is at a point; in (HS) it is the quadratic through q̈ at node, midpoint,
/// node, whose extremum inside the interval is checked too.
VecX accelerationBound(const optimize::CollocationResult& r) {
  const int n = static_cast<int>(r.qdd.cols()), np = static_cast<int>(r.qdd.rows());
  VecX bound = r.qdd.cwiseAbs().colwise().maxCoeff().transpose();
  if (r.scheme != optimize::Scheme::HermiteSimpson) return bound;
  for (int a = 0; a + 2 < np; a += 2)
    for (int i = 0; i < n; ++i) {
      // q̈(x) = A·2(x−½)(x−1) − C·4x(x−1) + B·2x(x−½), x ∈ [0, 1]
      const double A = r.qdd(a, i), C = r.qdd(a + 1, i), B = r.qdd(a + 2, i);
      const double c2 = 2 * A - 4 * C + 2 * B, c1 = -3 * A + 4 * C - B;
      if (c2 == 0) continue;
      const double x = -c1 / (2 * c2);
      if (x > 0 && x < 1) bound[i] = std::max(bound[i], std::abs(c2 * x * x + c1 * x + A));
    }
  return bound;
}

std::vector<VecX> guessKnots(const optimize::CollocationProblem& p, const optimize::InitialGuess& g) {
  const int m = p.scheme == optimize::Scheme::HermiteSimpson ? 2 * p.intervals : p.intervals;
  std::vector<VecX> knots;
  VecX q, qd, qdd;
  for (int k = 0; k <= m; ++k) {
    optimize::sampleGuess(g, g.duration() * k / m, q, qd, qdd);
    knots.push_back(q);
  }
  return knots;
}

}  // namespace

const char* toString(ClearanceStatus s) {
  switch (s) {
    case ClearanceStatus::Certified: return "certified";
    case ClearanceStatus::SolverFailed: return "solver_failed";
    case ClearanceStatus::ValidationFailed: return "validation_failed";
  }
  return "?";
}

ClearanceOptimizeResult optimizeWithClearance(const CollisionWorld& world, optimize::CollocationProblem p,
                                              const optimize::SolverOptions& solver, const optimize::InitialGuess& guess0,
                                              const ClearanceOptimizeOptions& o, optimize::ProgressSink* progress) {
  ClearanceOptimizeResult out;
  // §S4.5 steps 1–2: the pairs closer than the activation distance at a knot of the guess.
  std::vector<int> active = selectActivePairs(world, guessKnots(p, guess0), o.activationDistance);
  optimize::InitialGuess guess = guess0;
  for (int round = 1; round <= o.maxRounds; ++round) {
    const ClearanceConstraints constraints(world, active, o.margin);
    p.clearance = constraints.rows();
    ClearanceRound info;
    for (int k : active) info.pairs.push_back(world.pairName(k));
    out.result = optimize::solveTrajectory(p, solver, guess, progress);
    out.activePairs = active;
    const optimize::CollocationResult& r = out.result;
    info.constraints = (r.transcription.points) * static_cast<int>(active.size());
    info.status = r.summary.status;
    info.iterations = r.summary.iterations;
    info.duration = r.duration;
    if (!optimize::succeeded(r.summary.status)) {
      info.failure = "the solve did not succeed: " + r.summary.message;
      out.rounds.push_back(info);
      out.status = ClearanceStatus::SolverFailed;
      out.message = std::string(optimize::name(r.summary.status)) + ": " + r.summary.message;
      return out;
    }
    // d at the points for the active pairs (the NLP's rows at the solution).
    out.minKnotClearance = std::numeric_limits<double>::infinity();
    for (Eigen::Index pt = 0; pt < r.q.rows(); ++pt) {
      const std::vector<Frame> poses = world.shapePoses(r.q.row(pt).transpose());
      for (int k : active) {
        const CheckedPair& c = world.pairs()[static_cast<std::size_t>(k)];
        out.minKnotClearance = std::min(out.minKnotClearance, world.signedDistance(c.a, c.b, poses).d);
      }
    }
    // §S4.2 at the output rate: chords between the interpolant's samples (every multiple of
    // checkDt and every node, so no chord is longer than checkDt), each with extra = Σ r_i e_i.
    const optimize::SampledTrajectory s = r.sample(o.checkDt);
    out.qddBound = accelerationBound(r);
    out.chordMargin = chordMargin(world.displacementBound(), out.qddBound, o.checkDt);
    PathCertificate c;
    c.ok = true;
    c.minClearance = std::numeric_limits<double>::infinity();
    std::set<int> add;
    const std::set<int> activeSet(active.begin(), active.end());
    for (std::size_t k = 0; k + 1 < s.t.size(); ++k) {
      const VecX qa = s.q.row(static_cast<Eigen::Index>(k)).transpose(), qb = s.q.row(static_cast<Eigen::Index>(k + 1)).transpose();
      const SegmentCertificate seg = certifySegment(world, qa, qb, out.chordMargin, o.certify);
      c.queries += seg.queries;
      if (seg.minClearance < c.minClearance) c.minClearance = seg.minClearance, c.minPair = seg.pair;
      if (!seg.ok && c.ok) c.ok = false, c.failedSegment = static_cast<int>(k), c.failT = seg.failT;
      if (!seg.ok)
        for (std::size_t pk = 0; pk < world.pairs().size(); ++pk)
          if (world.pairName(static_cast<int>(pk)) == seg.pair && !activeSet.count(static_cast<int>(pk))) add.insert(static_cast<int>(pk));
    }
    // A pair outside the active set within the margin at an output sample (§S4.5 step 5).
    for (std::size_t k = 0; k < s.t.size(); ++k)
      for (int pk : pairsCloserThan(world, s.q.row(static_cast<Eigen::Index>(k)).transpose(), o.margin))
        if (!activeSet.count(pk)) add.insert(pk);
    out.certificate = c;
    info.certified = c.ok;
    for (int k : add) info.added.push_back(world.pairName(k));
    if (c.ok && add.empty()) {
      out.rounds.push_back(info);
      out.status = ClearanceStatus::Certified;
      out.message = "T = " + formatNumber(r.duration) + " s, certified at check_dt = " + formatNumber(o.checkDt) + " s, min clearance " +
                    formatNumber(c.minClearance) + " m (" + c.minPair + ")";
      return out;
    }
    info.failure = !c.ok ? "chord " + std::to_string(c.failedSegment) + " at t = " + formatNumber(s.t[static_cast<std::size_t>(c.failedSegment)]) +
                               " s is not certified"
                         : "pairs outside the active set come within the margin";
    out.rounds.push_back(info);
    if (add.empty()) {
      // A failing chord of an active pair: the margin holds at the points only; nothing to add.
      out.status = ClearanceStatus::ValidationFailed;
      out.message = "round " + std::to_string(round) + ": " + info.failure + " (" + c.minPair +
                    ", an active pair: increase transcription.intervals or clearance.margin)";
      return out;
    }
    active.insert(active.end(), add.begin(), add.end());
    std::sort(active.begin(), active.end());
    guess = optimize::fromSamples(p, s.t, s.q, s.qd, s.qdd);
    guess.source = "clearance round " + std::to_string(round);
  }
  out.status = ClearanceStatus::ValidationFailed;
  out.message = std::to_string(o.maxRounds) + " outer rounds without a certified trajectory that keeps every close pair active: " +
                out.rounds.back().failure;
  return out;
}

}  // namespace trajkit::collision

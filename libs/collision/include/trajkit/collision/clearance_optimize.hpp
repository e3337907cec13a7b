#pragma once
// Trajectory optimisation that keeps a clearance (spec/80 §S4.5): the collocation NLP of
// optimize.trajectory with the rows d_p(q_k) − m ≥ 0 for the active pairs, the active-set outer
// loop (at most maxRounds solves) and the certification of every result (§S4.2).
//
//   1. the active pairs: distance < activationDistance at some knot of the initial guess;
//   2. solve; certify the interpolant's chords at checkDt (the output rate) with §S3.4;
//   3. if a chord fails, or a pair outside the active set comes within the margin at an output
//      sample, add those pairs and re-solve from the result; after maxRounds: validation_failed.
#include <string>
#include <vector>

#include "trajkit/collision/certify.hpp"
#include "trajkit/collision/world.hpp"
#include "trajkit/optimize/trajectory_optimizer.hpp"

namespace trajkit::collision {

struct ClearanceOptimizeOptions {
  double margin = 0.02;              ///< m of g = d − m ≥ 0, m
  double activationDistance = 0.10;  ///< a pair enters the NLP when closer than this on the guess, m
  int maxRounds = 3;                 ///< outer rounds (solves) before validation_failed
  double checkDt = 0.01;             ///< certification chords, s (the output rate)
  CertifyOptions certify;
};

/// One outer round: the solve with `pairs` active pairs (names "a|b"), its outcome and the pairs
/// it added for the next round.
struct ClearanceRound {
  std::vector<std::string> pairs;
  int constraints = 0;  ///< clearance rows in the NLP (points × pairs)
  optimize::Status status = optimize::Status::InternalError;
  int iterations = 0;
  double duration = 0;
  bool certified = false;
  std::string failure;  ///< why the round did not end the loop (empty when it did)
  std::vector<std::string> added;
};

enum class ClearanceStatus {
  Certified,         ///< the last solve succeeded and its trajectory is certified
  SolverFailed,      ///< Ipopt did not succeed (result.summary says how)
  ValidationFailed,  ///< maxRounds solves, none certified with every close pair active
};
const char* toString(ClearanceStatus status);

struct ClearanceOptimizeResult {
  ClearanceStatus status = ClearanceStatus::SolverFailed;
  std::string message;
  optimize::CollocationResult result;  ///< of the last solve
  std::vector<int> activePairs;        ///< of the last solve (indices of world.pairs())
  std::vector<ClearanceRound> rounds;
  PathCertificate certificate;  ///< of the last solve's chords at checkDt
  VecX qddBound;                ///< max |q̈_i| of the interpolant (exact for its polynomial pieces)
  double chordMargin = 0;       ///< Σ r_i·checkDt²·qddBound_i/8 (§S4.2)
  double minKnotClearance = 0;  ///< min over points and active pairs of d at the solution, m
};

/// Solves `problem` (its `clearance` rows are set here) from `guess` in `world`.
ClearanceOptimizeResult optimizeWithClearance(const CollisionWorld& world, optimize::CollocationProblem problem,
                                              const optimize::SolverOptions& solver, const optimize::InitialGuess& guess,
                                              const ClearanceOptimizeOptions& options,
                                              optimize::ProgressSink* progress = nullptr);

}  // namespace trajkit::collision

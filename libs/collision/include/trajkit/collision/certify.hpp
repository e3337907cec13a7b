#pragma once
// Certification by conservative advancement (spec/80 §S3.4) and of sampled trajectories
// (§S4.2). A straight joint segment q(t) = q0 + tΔq is free if, stepping t by c/D where
// c = clr(q(t)) − margins − extra and D = Σ r_i|Δq_i|, every visited state keeps
// c ≥ min_distance: no point moves farther than D|Δt| < c between two visited states.
#include <functional>
#include <string>
#include <vector>

#include "trajkit/collision/world.hpp"

namespace trajkit::collision {

struct CertifyOptions {
  double minDistance = 1e-5;  ///< required certified clearance, m
  long long maxQueries = 2'000'000;  ///< per segment; exceeding it fails the segment
};

/// A clearance functor: the certified clearance (d − margin, m) at q and the pair attaining it.
using ClearanceFunction = std::function<std::pair<double, std::string>(const VecX& q)>;

struct SegmentCertificate {
  bool ok = false;
  double failT = -1;            ///< parameter of the first failing state
  double minClearance = 0;      ///< min certified clearance over the visited states, m
  std::string pair;             ///< pair attaining it (or failing)
  long long queries = 0;
};

struct PathCertificate {
  bool ok = false;
  int failedSegment = -1;
  double failT = -1;
  double minClearance = 0;
  std::string minPair;
  long long queries = 0;
  std::vector<double> vertexClearance;  ///< certified clearance at each vertex
};

/// §S3.4 with a clearance functor and the displacement bound r (tests, §S10 T3).
SegmentCertificate certifySegment(const ClearanceFunction& clearance, const VecX& r, const VecX& q0, const VecX& q1,
                                  double extra, const CertifyOptions& options);
SegmentCertificate certifySegment(const CollisionWorld& world, const VecX& q0, const VecX& q1, double extra,
                                  const CertifyOptions& options);
/// Every segment of a polyline.
PathCertificate certifyPath(const CollisionWorld& world, const std::vector<VecX>& path, const CertifyOptions& options);

/// §S4.2: chords between samples t_k = k·checkDt (and T), each certified with
/// extra = Σ r_i e_i, e_i = checkDt²·qddMax_i/8.
PathCertificate certifyTrajectory(const CollisionWorld& world, const std::function<VecX(double)>& q, double T,
                                  double checkDt, const VecX& qddMax, const CertifyOptions& options);
/// The same with a clearance functor and the displacement bound r (tests, §S10 T3).
PathCertificate certifyTrajectory(const ClearanceFunction& clearance, const VecX& r, const std::function<VecX(double)>& q,
                                  double T, double checkDt, const VecX& qddMax, const CertifyOptions& options);
/// The chord margin Σ r_i·Δt²·q̈_i,max/8 (§S4.2; 5.80e-5 m for the PUMA at 0.005 s).
double chordMargin(const VecX& r, const VecX& qddMax, double checkDt);

/// §S3.4's padded-discrete rule: with every robot shape padded by p = world.options().robotPadding
/// (> 0, else BadInput), the states q(j/m), j = 0..m, m = ⌈D(Δq)/(2p)⌉, free of padded contact
/// make the unpadded segment free (every point lies within D/(2m) ≤ p of a checked state's).
struct PaddedMotion {
  bool ok = false;
  double lastValid = 0;  ///< the largest checked t up to which every checked state is free
  int checks = 0;
};
PaddedMotion checkPaddedMotion(const CollisionWorld& world, const VecX& q0, const VecX& q1);

/// The world's clearance as a functor (certified value d − margin, pair name).
ClearanceFunction clearanceFunction(const CollisionWorld& world);

}  // namespace trajkit::collision

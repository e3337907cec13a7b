#include "trajkit/collision/certify.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "trajkit/core/error.hpp"

namespace trajkit::collision {

ClearanceFunction clearanceFunction(const CollisionWorld& world) {
  return [&world](const VecX& q) -> std::pair<double, std::string> {
    const Clearance c = world.clearance(q);
    return {c.certified, c.pair >= 0 ? world.pairName(c.pair) : std::string()};
  };
}

SegmentCertificate certifySegment(const ClearanceFunction& clearance, const VecX& r, const VecX& q0, const VecX& q1,
                                  double extra, const CertifyOptions& o) {
  SegmentCertificate cert;
  cert.minClearance = std::numeric_limits<double>::infinity();
  const VecX dq = q1 - q0;
  const double D = r.dot(dq.cwiseAbs());  // (§S2.2)
  double t = 0;
  for (;;) {
    const auto [clr, pair] = clearance(q0 + t * dq);
    ++cert.queries;
    const double c = clr - extra;
    if (c < cert.minClearance) {
      cert.minClearance = c;
      cert.pair = pair;
    }
    if (!(c >= o.minDistance) || cert.queries > o.maxQueries) {
      cert.failT = t;
      cert.pair = pair;
      return cert;
    }
    if (t == 1 || D == 0) break;
    t = std::min(1.0, t + c / D);  // §S3.4: every state with |t − t_k|·D < c_k is free
  }
  cert.ok = true;
  return cert;
}

SegmentCertificate certifySegment(const CollisionWorld& world, const VecX& q0, const VecX& q1, double extra,
                                  const CertifyOptions& o) {
  return certifySegment(clearanceFunction(world), world.displacementBound(), q0, q1, extra, o);
}

namespace {

void merge(PathCertificate& p, const SegmentCertificate& s, int index) {
  p.queries += s.queries;
  if (s.minClearance < p.minClearance) {
    p.minClearance = s.minClearance;
    p.minPair = s.pair;
  }
  if (!s.ok && p.failedSegment < 0) {
    p.failedSegment = index;
    p.failT = s.failT;
  }
}

}  // namespace

PathCertificate certifyPath(const CollisionWorld& world, const std::vector<VecX>& path, const CertifyOptions& o) {
  PathCertificate p;
  p.minClearance = std::numeric_limits<double>::infinity();
  for (const VecX& q : path) p.vertexClearance.push_back(world.clearance(q).certified);
  if (path.size() == 1) merge(p, certifySegment(world, path[0], path[0], 0, o), 0);
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const SegmentCertificate s = certifySegment(world, path[k], path[k + 1], 0, o);
    merge(p, s, static_cast<int>(k));
    if (!s.ok) break;
  }
  p.ok = p.failedSegment < 0;
  return p;
}

PaddedMotion checkPaddedMotion(const CollisionWorld& world, const VecX& q0, const VecX& q1) {
  const double p = world.options().robotPadding;
  if (!(p > 0)) throwBadInput("motion_check: padded needs a robot padding > 0 (geometry.padding)");
  const int m = std::max(1, static_cast<int>(std::ceil(world.displacement(q1 - q0) / (2 * p))));
  PaddedMotion r;
  for (int j = 0; j <= m; ++j) {
    const double t = static_cast<double>(j) / m;
    ++r.checks;
    if (world.inCollision(q0 + t * (q1 - q0), true)) return r;
    r.lastValid = t;
  }
  r.ok = true;
  return r;
}

double chordMargin(const VecX& r, const VecX& qddMax, double dt) { return r.dot(qddMax) * dt * dt / 8; }

PathCertificate certifyTrajectory(const CollisionWorld& world, const std::function<VecX(double)>& q, double T,
                                  double checkDt, const VecX& qddMax, const CertifyOptions& o) {
  return certifyTrajectory(clearanceFunction(world), world.displacementBound(), q, T, checkDt, qddMax, o);
}

PathCertificate certifyTrajectory(const ClearanceFunction& clearance, const VecX& r, const std::function<VecX(double)>& q,
                                  double T, double checkDt, const VecX& qddMax, const CertifyOptions& o) {
  PathCertificate p;
  p.minClearance = std::numeric_limits<double>::infinity();
  const double extra = chordMargin(r, qddMax, checkDt);
  const long steps = std::max(1L, static_cast<long>(std::ceil(T / checkDt - 1e-9)));
  VecX prev = q(0);
  for (long k = 1; k <= steps; ++k) {
    const double t = std::min(T, k * checkDt);
    const VecX next = q(t);
    const SegmentCertificate s = certifySegment(clearance, r, prev, next, extra, o);
    merge(p, s, static_cast<int>(k - 1));
    if (!s.ok) {
      p.failT = (k - 1) * checkDt + s.failT * (t - (k - 1) * checkDt);  // the failing time
      break;
    }
    prev = next;
  }
  p.ok = p.failedSegment < 0;
  return p;
}

}  // namespace trajkit::collision

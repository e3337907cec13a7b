// CollisionWorld: FCL 0.7 geometry, collision checks and the signed-distance recipe of
// spec/80 §S2.8 (never enable_signed_distance: its fallback asserts inside libfcl).
#include "trajkit/collision/world.hpp"

#include "world_internals.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <memory>
#include <set>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

#include "trajkit/core/error.hpp"
#include "trajkit/kinematics/forward.hpp"

namespace trajkit::collision {
namespace {

using Geom = std::shared_ptr<fcl::CollisionGeometryd>;
using Mesh = fcl::BVHModel<fcl::OBBRSSd>;
constexpr double inf = std::numeric_limits<double>::infinity();

std::shared_ptr<Mesh> makeMesh(const std::vector<Vec3>& vertices, const std::vector<std::array<int, 3>>& triangles) {
  std::vector<fcl::Vector3d> v(vertices.begin(), vertices.end());
  std::vector<fcl::Triangle> t;
  for (const auto& tri : triangles) t.emplace_back(tri[0], tri[1], tri[2]);
  auto m = std::make_shared<Mesh>();
  if (m->beginModel(static_cast<int>(t.size()), static_cast<int>(v.size())) != fcl::BVH_OK ||
      m->addSubModel(v, t) != fcl::BVH_OK || m->endModel() != fcl::BVH_OK)
    throwBadInput("FCL could not build a mesh of " + std::to_string(t.size()) + " triangles");
  m->computeLocalAABB();
  return m;
}

/// The 12-triangle surface of a box: the exact box–box distance path (§S2.8, fcl#508).
std::shared_ptr<Mesh> makeBoxMesh(const Vec3& size) {
  const Vec3 h = 0.5 * size;
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i) v.emplace_back((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z());
  const std::vector<std::array<int, 3>> t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return makeMesh(v, t);
}

/// FCL geometry of a shape inflated by p (§S2.6): sphere/capsule r + p, cylinder r + p and
/// l + 2p, box size + 2p. Halfspaces are handled analytically (nullptr).
Geom makeGeometry(const ShapeSpec& s, double p) {
  switch (s.type) {
    case ShapeType::Sphere: return std::make_shared<fcl::Sphered>(s.radius + p);
    case ShapeType::Box: return std::make_shared<fcl::Boxd>(s.size.x() + 2 * p, s.size.y() + 2 * p, s.size.z() + 2 * p);
    case ShapeType::Cylinder: return std::make_shared<fcl::Cylinderd>(s.radius + p, s.length + 2 * p);
    case ShapeType::Capsule: return std::make_shared<fcl::Capsuled>(s.radius + p, s.length);
    case ShapeType::Mesh: return makeMesh(s.mesh->vertices, s.mesh->triangles);  // not inflatable
    case ShapeType::Halfspace: return nullptr;
  }
  return nullptr;
}

fcl::Transform3d toFcl(const Frame& f) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = f.R;
  t.translation() = f.p;
  return t;
}

double typeMargin(ShapeType a, ShapeType b) {
  auto either = [&](ShapeType t) { return a == t || b == t; };
  if (either(ShapeType::Cylinder)) return 2e-3;
  if (either(ShapeType::Mesh)) return 1e-4;
  if (either(ShapeType::Capsule) && either(ShapeType::Box)) return 1e-4;
  return 1e-6;
}

/// min over the shape of n·x and the point attaining it (exact for every primitive).
std::pair<double, Vec3> support(const ShapeSpec& s, const Frame& T, const Vec3& n) {
  const Vec3 z = T.R.col(2);
  const double nz = n.dot(z);
  switch (s.type) {
    case ShapeType::Sphere: return {n.dot(T.p) - s.radius, T.p - s.radius * n};
    case ShapeType::Capsule: {
      const Vec3 end = T.p - (nz >= 0 ? 1.0 : -1.0) * 0.5 * s.length * z;
      return {n.dot(end) - s.radius, end - s.radius * n};
    }
    case ShapeType::Cylinder: {
      const Vec3 end = T.p - (nz >= 0 ? 1.0 : -1.0) * 0.5 * s.length * z;
      Vec3 radial = n - nz * z;
      const double rn = radial.norm();
      const Vec3 pt = rn > 1e-15 ? Vec3(end - s.radius * radial / rn) : end;
      return {n.dot(pt), pt};
    }
    case ShapeType::Box: {
      Vec3 pt = T.p;
      for (int i = 0; i < 3; ++i) pt -= (n.dot(T.R.col(i)) >= 0 ? 1.0 : -1.0) * 0.5 * s.size[i] * T.R.col(i);
      return {n.dot(pt), pt};
    }
    case ShapeType::Mesh: {
      double best = inf;
      Vec3 at = T.p;
      for (const Vec3& v : s.mesh->vertices) {
        const Vec3 w = T * v;
        if (n.dot(w) < best) best = n.dot(w), at = w;
      }
      return {best, at};
    }
    case ShapeType::Halfspace: return {-inf, T.p};
  }
  return {0, T.p};
}

/// Distance from x to the solid box of half sizes h at pose F, and the closest point.
double pointBoxDistance(const Frame& F, const Vec3& h, const Vec3& x, Vec3* closest = nullptr) {
  const Vec3 local = F.R.transpose() * (x - F.p);
  const Vec3 c = local.cwiseMax(-h).cwiseMin(h);
  if (closest) *closest = F * c;
  return (local - c).norm();
}

/// Separated box–box witness points at the centre of the closest-point set when that set is a
/// segment (an edge of one box parallel to a face or edge of the other, as a gripper parallel to a
/// target face): the exact mesh distance returns an end of the segment, where d is only
/// directionally differentiable; at the midpoint the witness gradient of §S4.5 equals the
/// central difference (d(±δ) picks the two ends, whose mean is the midpoint's rate).
void centreBoxWitness(const Frame& Fa, const Vec3& ha, const Frame& Fb, const Vec3& hb, SignedDistance& sd) {
  for (int side = 0; side < 2; ++side) {
    const Frame& F = side == 0 ? Fa : Fb;
    const Frame& G = side == 0 ? Fb : Fa;
    const Vec3& h = side == 0 ? ha : hb;
    const Vec3& hg = side == 0 ? hb : ha;
    const Vec3 l = F.R.transpose() * ((side == 0 ? sd.pA : sd.pB) - F.p);
    int onFace = 0, freeAxis = -1;
    for (int i = 0; i < 3; ++i)
      if (std::abs(std::abs(l[i]) - h[i]) <= 1e-9) ++onFace;
      else freeAxis = i;
    if (onFace != 2) continue;  // a vertex or a face point: nothing to centre on this side
    const auto at = [&](double s) {
      Vec3 x = l;
      x[freeAxis] = -h[freeAxis] + 2 * h[freeAxis] * s;
      return Vec3(F * x);
    };
    const double tol = 1e-9 + 1e-12 * sd.d;
    const auto close = [&](double s) { return pointBoxDistance(G, hg, at(s)) <= sd.d + tol; };
    const double sStar = (l[freeAxis] + h[freeAxis]) / (2 * h[freeAxis]);
    double lo = 0, hi = 1;
    if (!close(0)) {  // the set {s : dist ≤ d} is an interval around sStar (convexity)
      double a = 0, b = sStar;
      for (int it = 0; it < 60; ++it) ((close(0.5 * (a + b))) ? b : a) = 0.5 * (a + b);
      lo = b;
    }
    if (!close(1)) {
      double a = sStar, b = 1;
      for (int it = 0; it < 60; ++it) ((close(0.5 * (a + b))) ? a : b) = 0.5 * (a + b);
      hi = a;
    }
    if (hi - lo <= 1e-9) continue;
    const Vec3 x = at(0.5 * (lo + hi));
    Vec3 y;
    pointBoxDistance(G, hg, x, &y);
    (side == 0 ? sd.pA : sd.pB) = x;
    (side == 0 ? sd.pB : sd.pA) = y;
    const Vec3 dir = sd.pB - sd.pA;
    if (dir.norm() > 0) sd.normal = dir / dir.norm();
    return;
  }
}

}  // namespace

/// The largest per-pair accuracy margin (§S2.8: pairs with a cylinder).
constexpr double kMaxMargin = 2e-3;

struct CollisionWorld::Impl {
  struct Entry {
    ShapeSpec spec;
    int link = -1;          ///< −1: obstacle
    Geom geom, padded;      ///< unpadded; inflated for planning checks
    std::shared_ptr<Mesh> boxMesh;
    double rho = 0, pad = 0;
  };
  Robot robot;
  Scene scene;
  AllowedCollisionMatrix acm;
  WorldOptions options;
  std::vector<Entry> shapes;
  int robotShapes = 0;
  std::vector<CheckedPair> pairs;
  int selfPairOffset = 0;
  std::vector<StaticPair> staticPairs;
  std::vector<std::string> warnings;
  VecX r;
  mutable std::atomic<long long> stateChecks{0}, distanceQueries{0}, exceptions{0};

  // Broadphase (§S2.7): one static AABB tree of the obstacles per geometry set (unpadded,
  // padded), built once; halfspaces (unbounded) and meshes (not inflatable: a padded mesh pair
  // is a distance test) stay pairwise. Every FCL object carries its shape index as user_data.
  std::uint64_t id = 0;                 ///< unique per world: the key of the thread-local query objects
  std::vector<int> tags;                ///< tags[s] = s, the user_data targets
  std::vector<int> treeObstacles, pairwiseObstacles;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> envObjects, envPaddedObjects;
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> env, envPadded;
  std::vector<int> envPair;  ///< index into pairs of (robot shape s, obstacle o): [s·obstacles + o − robotShapes], −1 none

  int environmentPair(int s, int o) const {
    return envPair[static_cast<std::size_t>(s * (static_cast<int>(shapes.size()) - robotShapes) + o - robotShapes)];
  }

  /// The bound below which a pair must be evaluated: a pair with lb − 2e-3 above it cannot lower
  /// the minimum. Once some pair penetrates, every pair that may touch (lb ≤ 2e-3) is evaluated:
  /// FCL's penetration depths (EPA) need not respect the bounding-sphere bound, so pruning by
  /// depth would make the deepest pair depend on the visiting order.
  static double pruneLevel(const Clearance& c) { return std::max(c.certified, 0.0) + kMaxMargin; }

  /// Takes pair k into the running clearance: the minimum of d − margin, ties to the lower pair
  /// index, so that every visiting order gives the same answer.
  void visitPair(int k, const std::vector<Frame>& T, Clearance& c) const {
    const CheckedPair& p = pairs[static_cast<std::size_t>(k)];
    if (lowerBound(p.a, p.b, T) > pruneLevel(c)) return;  // d − margin ≥ lb − 2e-3
    const SignedDistance sd = signedDistance(p.a, p.b, T);
    c.d = std::min(c.d, sd.d);
    const double certified = sd.d - p.margin;
    if (certified < c.certified || (certified == c.certified && k < c.pair)) {
      c.certified = certified;
      c.pair = k;
      c.detail = sd;
    }
  }

  /// clr(q) with the static obstacle tree (§S2.8): self pairs and the pairwise obstacles by
  /// their lower bounds, then per moving shape a distance traversal of the tree whose callback
  /// reports the running minimum (+ the largest margin) as FCL's pruning distance, so subtrees
  /// whose AABBs are farther away are never visited.
  Clearance treeClearance(const std::vector<Frame>& T) const {
    Clearance c;
    for (std::size_t k = static_cast<std::size_t>(selfPairOffset); k < pairs.size(); ++k) visitPair(static_cast<int>(k), T, c);
    for (int s = 0; s < robotShapes; ++s)
      if (shapes[s].link > 0)
        for (int o : pairwiseObstacles)
          if (const int k = environmentPair(s, o); k >= 0) visitPair(k, T, c);
    if (treeObstacles.empty()) return c;
    DistanceQuery data{this, &T, &c};
    QueryObjects& q = queryObjects();
    for (int s = 0; s < robotShapes; ++s) {
      if (shapes[s].link == 0) continue;  // link-0 pairs were settled at load (§S2.5)
      fcl::CollisionObjectd& obj = *q.plain[s];
      obj.setTransform(toFcl(T[s]));
      obj.computeAABB();  // setTransform alone leaves the AABB stale (§S2.7)
      env->distance(&obj, &data, distanceCallback);
    }
    return c;
  }

  /// The shape index an FCL object carries as user_data (§S10 G9).
  static int shapeOf(const fcl::CollisionObjectd* obj) {
    assert(obj->getUserData() != nullptr && "an FCL object without its shape index (spec/80 S10 G9)");
    return *static_cast<const int*>(obj->getUserData());
  }
  /// The debug check of §S10 G9 where objects are created and registered (Debug and the
  /// sanitizer build leave NDEBUG undefined): every object a callback can receive is tagged.
  static void checkTagged([[maybe_unused]] const fcl::CollisionObjectd& obj) {
    assert(obj.getUserData() != nullptr && "an FCL object without its shape index (spec/80 S10 G9)");
  }
  /// (moving shape, obstacle) of a broadphase candidate pair, in either argument order: the
  /// tree passes its own object first (broadphase_dynamic_AABB_tree-inl.h), but FCL's callback
  /// contract does not promise an order, so the callbacks identify the two by their tags.
  std::pair<int, int> movingAndObstacle(const fcl::CollisionObjectd* o1, const fcl::CollisionObjectd* o2) const {
    const int a = shapeOf(o1), b = shapeOf(o2);
    return a < robotShapes ? std::pair{a, b} : std::pair{b, a};
  }

  /// Broadphase collision callback data of environmentCollision: the pair it decided last.
  struct CollisionQuery {
    const Impl* w;
    const std::vector<Frame>* T;
    bool padded;
    bool hit = false;
    int shape = -1, obstacle = -1;
  };
  /// Robot–obstacle candidate of the tree: collide() decides, as the pairwise backend does.
  static bool collisionCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* p) {
    CollisionQuery& d = *static_cast<CollisionQuery*>(p);
    std::tie(d.shape, d.obstacle) = d.w->movingAndObstacle(o1, o2);
    d.hit = d.w->collide(d.shape, d.obstacle, *d.T, d.padded);
    return d.hit;  // stop at the first contact
  }

  /// Broadphase distance callback data of treeClearance: the running minimum.
  struct DistanceQuery {
    const Impl* w;
    const std::vector<Frame>* T;
    Clearance* c;
    int shape = -1, obstacle = -1;
  };
  /// Visits the candidate pair and reports the running minimum (+ the largest margin) as FCL's
  /// pruning distance: FCL skips subtrees whose AABB distance is not below it.
  static bool distanceCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* p, double& dist) {
    DistanceQuery& d = *static_cast<DistanceQuery*>(p);
    std::tie(d.shape, d.obstacle) = d.w->movingAndObstacle(o1, o2);
    if (const int k = d.w->environmentPair(d.shape, d.obstacle); k >= 0) d.w->visitPair(k, *d.T, *d.c);
    dist = pruneLevel(*d.c);
    return false;
  }

  /// The moving shapes' FCL objects of the calling thread (OMPL may check from two threads).
  struct QueryObjects {
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> plain, padded;
  };
  QueryObjects& queryObjects() const {
    thread_local std::unordered_map<std::uint64_t, QueryObjects> cache;
    const auto it = cache.find(id);
    if (it != cache.end()) return it->second;
    QueryObjects& q = cache[id];
    for (int s = 0; s < robotShapes; ++s) {
      q.plain.push_back(std::make_unique<fcl::CollisionObjectd>(shapes[s].geom));
      q.padded.push_back(std::make_unique<fcl::CollisionObjectd>(shapes[s].padded));
      q.plain.back()->setUserData(const_cast<int*>(&tags[s]));
      q.padded.back()->setUserData(const_cast<int*>(&tags[s]));
      checkTagged(*q.plain.back());
      checkTagged(*q.padded.back());
    }
    return q;
  }

  void buildBroadphase() {
    static std::atomic<std::uint64_t> next{1};
    id = next++;
    tags.resize(shapes.size());
    for (std::size_t s = 0; s < shapes.size(); ++s) tags[s] = static_cast<int>(s);
    env = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
    envPadded = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
    for (int o = robotShapes; o < static_cast<int>(shapes.size()); ++o) {
      const ShapeType t = shapes[o].spec.type;
      if (t == ShapeType::Halfspace || t == ShapeType::Mesh) {
        pairwiseObstacles.push_back(o);
        continue;
      }
      treeObstacles.push_back(o);
      const fcl::Transform3d T = toFcl(shapes[o].spec.pose);
      envObjects.push_back(std::make_unique<fcl::CollisionObjectd>(shapes[o].geom, T));
      envPaddedObjects.push_back(std::make_unique<fcl::CollisionObjectd>(shapes[o].padded, T));
      for (auto* obj : {envObjects.back().get(), envPaddedObjects.back().get()}) {
        obj->setUserData(&tags[o]);
        obj->computeAABB();
        checkTagged(*obj);
      }
      env->registerObject(envObjects.back().get());
      envPadded->registerObject(envPaddedObjects.back().get());
    }
    env->setup();
    envPadded->setup();
  }

  /// Robot–obstacle contact by the broadphase: the tree proposes AABB-overlapping obstacles,
  /// collide() decides, as the pairwise backend does.
  bool environmentCollision(const std::vector<Frame>& T, bool padded) const {
    CollisionQuery data{this, &T, padded};
    QueryObjects& q = queryObjects();
    const fcl::DynamicAABBTreeCollisionManagerd& tree = padded ? *envPadded : *env;
    for (int s = 0; s < robotShapes; ++s) {
      if (shapes[s].link == 0) continue;  // link-0 pairs were settled at load (§S2.5)
      const bool pairwiseShape = shapes[s].spec.type == ShapeType::Mesh && padded && shapes[s].pad > 0;
      if (pairwiseShape) {
        for (int o : treeObstacles)
          if (collide(s, o, T, padded)) return true;
      } else if (!treeObstacles.empty()) {
        fcl::CollisionObjectd& obj = *(padded ? q.padded : q.plain)[s];
        obj.setTransform(toFcl(T[s]));
        obj.computeAABB();  // setTransform alone leaves the AABB stale (§S2.7)
        tree.collide(&obj, &data, collisionCallback);
        if (data.hit) return true;
      }
      for (int o : pairwiseObstacles)
        if (collide(s, o, T, padded)) return true;
    }
    return false;
  }

  std::vector<Frame> poses(const VecX& q) const {
    std::vector<Frame> out(shapes.size());
    const std::vector<Frame> links = linkFrames(robot, q);
    for (std::size_t s = 0; s < shapes.size(); ++s) {
      const Entry& e = shapes[s];
      out[s] = e.link < 0 ? e.spec.pose : robot.base * links[e.link] * e.spec.pose;
    }
    return out;
  }

  /// A lower bound on the signed distance of shapes a and b, penetration included: each lies in
  /// its bounding sphere about its own origin (§S2.2), so d ≥ |c_a − c_b| − ρ_a − ρ_b (moving one
  /// by that much separates the spheres); against a box, the signed distance from the other's
  /// centre to the box minus the other's ρ is tighter (the shelf boards are 0.9 m wide, ρ = 0.47 m,
  /// but only 0.02 m thick) — inside the box, leaving through the nearest face separates them.
  double lowerBound(int a, int b, const std::vector<Frame>& T) const {
    if (!std::isfinite(shapes[a].rho) || !std::isfinite(shapes[b].rho)) return -inf;
    double lb = (T[a].p - T[b].p).norm() - shapes[a].rho - shapes[b].rho;
    auto toBox = [&](int box, int other) {
      const Vec3 local = T[box].R.transpose() * (T[other].p - T[box].p);
      const Vec3 e = local.cwiseAbs() - 0.5 * shapes[box].spec.size;
      return e.cwiseMax(0.0).norm() + std::min(e.maxCoeff(), 0.0) - shapes[other].rho;
    };
    if (shapes[a].spec.type == ShapeType::Box) lb = std::max(lb, toBox(a, b));
    if (shapes[b].spec.type == ShapeType::Box) lb = std::max(lb, toBox(b, a));
    return lb;
  }

  SignedDistance halfspaceDistance(int a, int b, const std::vector<Frame>& T) const {
    // a is the halfspace's partner, b the halfspace {n·x <= c}.
    const ShapeSpec& h = shapes[b].spec;
    const auto [m, pt] = support(shapes[a].spec, T[a], h.normal);
    SignedDistance sd;
    sd.d = m - h.offset;
    sd.pA = pt;
    sd.pB = pt - sd.d * h.normal;
    sd.normal = -h.normal;
    sd.penetrating = sd.d < 0;
    return sd;
  }

  /// §S2.8 recipe; distanceTolerance > 0 replaces FCL's default GJK tolerance (1e-6).
  SignedDistance signedDistance(int a, int b, const std::vector<Frame>& T, double distanceTolerance = 0) const {
    ++distanceQueries;
    const ShapeType ta = shapes[a].spec.type, tb = shapes[b].spec.type;
    if (tb == ShapeType::Halfspace) return halfspaceDistance(a, b, T);
    if (ta == ShapeType::Halfspace) {
      SignedDistance sd = halfspaceDistance(b, a, T);
      std::swap(sd.pA, sd.pB);
      sd.normal = -sd.normal;
      return sd;
    }
    const fcl::Transform3d Ta = toFcl(T[a]), Tb = toFcl(T[b]);
    const bool boxes = ta == ShapeType::Box && tb == ShapeType::Box;
    auto penetration = [&](SignedDistance& sd) -> bool {
      fcl::CollisionRequestd creq(8, true);
      fcl::CollisionResultd cres;
      fcl::collide(shapes[a].geom.get(), Ta, shapes[b].geom.get(), Tb, creq, cres);
      if (!cres.isCollision()) return false;
      double depth = 0;
      for (std::size_t k = 0; k < cres.numContacts(); ++k) {
        const fcl::Contactd& c = cres.getContact(k);
        if (k == 0 || c.penetration_depth > depth) {
          depth = c.penetration_depth;
          sd.normal = c.normal;
          sd.pA = sd.pB = c.pos;
        }
      }
      sd.d = -depth;
      sd.penetrating = true;
      return true;
    };
    SignedDistance sd;
    try {
      // Box–box: SAT first (a box inside a box touches no triangle), then the exact
      // triangle distance of the two 12-triangle meshes (GJK is off by 0.16 m in fcl#508).
      if (boxes && penetration(sd)) return sd;
      fcl::DistanceRequestd req(true, false);
      if (distanceTolerance > 0) req.distance_tolerance = distanceTolerance;
      // Cylinders: LIBCCD (§S2.8), except for gradient queries (distanceTolerance given), where
      // LIBCCD's EPA/GJK noise (1e-3 against central differences for shoulder|gripper) would make
      // the witness gradient disagree with the distance it belongs to; INDEP with 1e-10 agrees.
      const bool cylinder = ta == ShapeType::Cylinder || tb == ShapeType::Cylinder;
      req.gjk_solver_type = cylinder && !(distanceTolerance > 0) ? fcl::GST_LIBCCD : fcl::GST_INDEP;
      fcl::DistanceResultd res;
      const fcl::CollisionGeometryd* ga = boxes ? shapes[a].boxMesh.get() : shapes[a].geom.get();
      const fcl::CollisionGeometryd* gb = boxes ? shapes[b].boxMesh.get() : shapes[b].geom.get();
      const double d = fcl::distance(ga, Ta, gb, Tb, req, res);
      if (d > 0) {
        sd.d = d;
        sd.pA = res.nearest_points[0];
        sd.pB = res.nearest_points[1];
        const Vec3 dir = sd.pB - sd.pA;
        sd.normal = dir.norm() > 0 ? Vec3(dir / dir.norm()) : Vec3::Zero();
        if (boxes) centreBoxWitness(T[a], 0.5 * shapes[a].spec.size, T[b], 0.5 * shapes[b].spec.size, sd);
        return sd;
      }
      if (!boxes && penetration(sd)) return sd;
      // The two narrowphases disagree (or meshes touch): touching.
      sd.d = 0;
      sd.pA = res.nearest_points[0];
      sd.pB = res.nearest_points[1];
      sd.penetrating = false;
      return sd;
    } catch (const std::exception&) {  // fcl#319: libccd's EPA can throw; count it as contact
      ++exceptions;
      SignedDistance bad;
      bad.d = 0;
      return bad;
    }
  }

  bool collide(int a, int b, const std::vector<Frame>& T, bool padded) const {
    const Entry &A = shapes[a], &B = shapes[b];
    const double pad = padded ? A.pad + B.pad : 0.0;
    if (lowerBound(a, b, T) > pad) return false;
    const bool needsDistance = A.spec.type == ShapeType::Halfspace || B.spec.type == ShapeType::Halfspace ||
                               (pad > 0 && (A.spec.type == ShapeType::Mesh || B.spec.type == ShapeType::Mesh));
    if (needsDistance) {
      const double d = signedDistance(a, b, T).d;
      return pad > 0 ? d < pad : d <= 0;
    }
    try {
      fcl::CollisionRequestd req;
      fcl::CollisionResultd res;
      fcl::collide((padded ? A.padded : A.geom).get(), toFcl(T[a]), (padded ? B.padded : B.geom).get(), toFcl(T[b]), req, res);
      return res.isCollision();
    } catch (const std::exception&) {
      ++exceptions;
      return true;
    }
  }
};

CollisionWorld::CollisionWorld(const Robot& robot, Scene scene, AllowedCollisionMatrix acm, WorldOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.robot = robot;
  w.scene = std::move(scene);
  w.acm = std::move(acm);
  w.options = options;
  if (robot.geometry.empty()) throwBadInput("robot '" + robot.name + "' has no collision geometry");
  std::set<std::string> names;
  std::vector<std::string> cylinders;
  for (std::size_t link = 0; link < robot.geometry.links.size(); ++link)
    for (const ShapeSpec& s : robot.geometry.links[link]) {
      Impl::Entry e;
      e.spec = s;
      e.link = static_cast<int>(link);
      e.pad = options.robotPadding;
      w.shapes.push_back(e);
      if (s.type == ShapeType::Cylinder && link > 0) cylinders.push_back(s.name);
    }
  w.robotShapes = static_cast<int>(w.shapes.size());
  for (const Obstacle& o : w.scene.obstacles) {
    Impl::Entry e;
    e.spec = o.shape;
    e.spec.name = o.name;
    e.pad = o.shape.padding;
    w.shapes.push_back(e);
  }
  for (Impl::Entry& e : w.shapes) {
    if (!names.insert(e.spec.name).second) throwBadInput("shape name '" + e.spec.name + "' is used twice (robot and scene)");
    e.geom = makeGeometry(e.spec, 0);
    e.padded = e.pad > 0 && e.spec.type != ShapeType::Mesh ? makeGeometry(e.spec, e.pad) : e.geom;
    if (e.spec.type == ShapeType::Box) e.boxMesh = makeBoxMesh(e.spec.size);
    e.rho = boundingRadius(e.spec);
  }
  if (!cylinders.empty()) {
    std::string list;
    for (const std::string& c : cylinders) list += (list.empty() ? "" : ", ") + c;
    w.warnings.push_back("cylinders on moving links (" + list +
                         "): cylinder distances are only accurate to 2e-3 m in FCL 0.7; prefer capsules");
  }
  const VecX q0 = VecX::Zero(robot.dof());
  const std::vector<Frame> T = w.poses(q0);
  for (int s = 0; s < w.robotShapes; ++s)
    for (int o = w.robotShapes; o < static_cast<int>(w.shapes.size()); ++o) {
      if (w.shapes[s].link == 0) {
        // Link 0 never moves (§S2.5): evaluate once; a colliding pair is excluded.
        const SignedDistance sd = w.signedDistance(s, o, T);
        if (sd.d <= 0) {
          w.staticPairs.push_back({w.shapes[s].spec.name, w.shapes[o].spec.name, -sd.d});
          w.warnings.push_back("static pair " + w.shapes[s].spec.name + "|" + w.shapes[o].spec.name +
                               " (link 0 against an obstacle) is in contact at depth " + std::to_string(-sd.d) +
                               " m and is excluded");
        }
        continue;
      }
      w.pairs.push_back({s, o, typeMargin(w.shapes[s].spec.type, w.shapes[o].spec.type)});
    }
  // Environment pairs first, then the enabled self pairs (the first colliding pair is reported).
  w.selfPairOffset = static_cast<int>(w.pairs.size());
  for (const auto& [a, b] : w.acm.enabled)
    w.pairs.push_back({a, b, typeMargin(w.shapes[a].spec.type, w.shapes[b].spec.type)});
  // A mesh obstacle that could enclose a robot shape (a mesh is a surface, §S2.3).
  for (int o = w.robotShapes; o < static_cast<int>(w.shapes.size()); ++o) {
    if (w.shapes[o].spec.type != ShapeType::Mesh) continue;
    const auto box = w.shapes[o].spec.mesh->bounds();
    double smallest = inf;
    for (int s = 0; s < w.robotShapes; ++s) smallest = std::min(smallest, w.shapes[s].rho);
    if ((box[1] - box[0]).minCoeff() > 2 * smallest)
      w.warnings.push_back("enclosing_risk: mesh obstacle " + w.shapes[o].spec.name +
                           " could enclose a robot shape undetected (a mesh is a surface, not a solid)");
  }
  w.r = collision::displacementBound(robot);
  w.buildBroadphase();
  w.envPair.assign(static_cast<std::size_t>(w.robotShapes * (static_cast<int>(w.shapes.size()) - w.robotShapes)), -1);
  for (int k = 0; k < w.selfPairOffset; ++k)
    w.envPair[static_cast<std::size_t>(w.pairs[k].a * (static_cast<int>(w.shapes.size()) - w.robotShapes) + w.pairs[k].b -
                                       w.robotShapes)] = k;
  w.stateChecks = 0;
  w.distanceQueries = 0;
}

CollisionWorld::~CollisionWorld() = default;

const Robot& CollisionWorld::robot() const { return impl_->robot; }
const Scene& CollisionWorld::scene() const { return impl_->scene; }
const AllowedCollisionMatrix& CollisionWorld::acm() const { return impl_->acm; }
const WorldOptions& CollisionWorld::options() const { return impl_->options; }
int CollisionWorld::robotShapeCount() const { return impl_->robotShapes; }
int CollisionWorld::shapeCount() const { return static_cast<int>(impl_->shapes.size()); }
const std::string& CollisionWorld::shapeName(int s) const { return impl_->shapes.at(s).spec.name; }
int CollisionWorld::shapeLink(int s) const { return impl_->shapes.at(s).link; }
const ShapeSpec& CollisionWorld::shape(int s) const { return impl_->shapes.at(s).spec; }
std::string CollisionWorld::pairName(int p) const {
  const CheckedPair& c = impl_->pairs.at(p);
  return shapeName(c.a) + "|" + shapeName(c.b);
}
const std::vector<CheckedPair>& CollisionWorld::pairs() const { return impl_->pairs; }
const std::vector<StaticPair>& CollisionWorld::staticPairsIgnored() const { return impl_->staticPairs; }
const std::vector<std::string>& CollisionWorld::warnings() const { return impl_->warnings; }
std::vector<Frame> CollisionWorld::shapePoses(const VecX& q) const { return impl_->poses(q); }

const char* toString(Backend backend) { return backend == Backend::Broadphase ? "broadphase" : "pairwise"; }

bool CollisionWorld::inCollision(const VecX& q, bool padded, CollisionReport* report) const {
  ++impl_->stateChecks;
  const std::vector<Frame> T = impl_->poses(q);
  if (impl_->options.backend == Backend::Broadphase && !report) {
    if (impl_->environmentCollision(T, padded)) return true;
    for (std::size_t k = static_cast<std::size_t>(impl_->selfPairOffset); k < impl_->pairs.size(); ++k)
      if (impl_->collide(impl_->pairs[k].a, impl_->pairs[k].b, T, padded)) return true;
    return false;
  }
  // Pairwise (and whenever the first colliding pair in pair order is to be reported).
  for (const CheckedPair& p : impl_->pairs)
    if (impl_->collide(p.a, p.b, T, padded)) {
      if (report) {
        report->a = shapeName(p.a);
        report->b = shapeName(p.b);
        report->depth = std::max(0.0, -impl_->signedDistance(p.a, p.b, T).d);
      }
      return true;
    }
  return false;
}

std::vector<int> CollisionWorld::collidingPairs(const VecX& q) const {
  const std::vector<Frame> T = impl_->poses(q);
  std::vector<int> out;
  for (std::size_t k = 0; k < impl_->pairs.size(); ++k)
    if (impl_->collide(impl_->pairs[k].a, impl_->pairs[k].b, T, false)) out.push_back(static_cast<int>(k));
  return out;
}

int CollisionWorld::selfPairOffset() const { return impl_->selfPairOffset; }

SignedDistance CollisionWorld::signedDistance(int a, int b, const VecX& q) const {
  return impl_->signedDistance(a, b, impl_->poses(q));
}
SignedDistance CollisionWorld::signedDistance(int a, int b, const std::vector<Frame>& poses) const {
  return impl_->signedDistance(a, b, poses);
}
SignedDistance CollisionWorld::signedDistance(int a, int b, const std::vector<Frame>& poses, double distanceTolerance) const {
  return impl_->signedDistance(a, b, poses, distanceTolerance);
}
double CollisionWorld::distanceLowerBound(int a, int b, const std::vector<Frame>& poses) const {
  return impl_->lowerBound(a, b, poses);
}

Clearance CollisionWorld::clearance(const VecX& q) const {
  const std::vector<Frame> T = impl_->poses(q);
  if (impl_->options.backend == Backend::Broadphase) return impl_->treeClearance(T);
  const std::vector<CheckedPair>& pairs = impl_->pairs;
  // Visit pairs by their bounding-sphere lower bound; stop when it exceeds the minimum so far.
  std::vector<std::pair<double, int>> order;
  order.reserve(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) order.emplace_back(impl_->lowerBound(pairs[k].a, pairs[k].b, T), static_cast<int>(k));
  std::sort(order.begin(), order.end());
  Clearance c;
  for (const auto& [lb, k] : order) {
    if (lb > Impl::pruneLevel(c)) break;  // sorted: the rest cannot lower the minimum either
    impl_->visitPair(k, T, c);
  }
  return c;
}

const VecX& CollisionWorld::displacementBound() const { return impl_->r; }
double CollisionWorld::displacement(const VecX& dq) const { return impl_->r.dot(dq.cwiseAbs()); }

Counters CollisionWorld::counters() const {
  return {impl_->stateChecks.load(), impl_->distanceQueries.load(), impl_->exceptions.load()};
}
void CollisionWorld::resetCounters() const {
  impl_->stateChecks = 0;
  impl_->distanceQueries = 0;
}

std::vector<FclObjectTag> WorldInternals::fclObjects(const CollisionWorld& world) {
  const CollisionWorld::Impl& w = *world.impl_;
  std::vector<FclObjectTag> out;
  auto add = [&](const char* set, int shape, const fcl::CollisionObjectd& obj) {
    out.push_back({set, shape, static_cast<const int*>(obj.getUserData())});
  };
  // The objects the trees hold (not our list of them), each with the obstacle it was built for.
  for (const bool padded : {false, true}) {
    std::vector<fcl::CollisionObjectd*> held;
    (padded ? w.envPadded : w.env)->getObjects(held);
    const auto& built = padded ? w.envPaddedObjects : w.envObjects;
    for (const fcl::CollisionObjectd* obj : held) {
      int shape = -1;
      for (std::size_t k = 0; k < built.size(); ++k)
        if (built[k].get() == obj) shape = w.treeObstacles[k];
      add(padded ? "padded obstacle tree" : "obstacle tree", shape, *obj);
    }
  }
  const CollisionWorld::Impl::QueryObjects& q = w.queryObjects();
  for (int s = 0; s < w.robotShapes; ++s) {
    add("moving", s, *q.plain[static_cast<std::size_t>(s)]);
    add("moving padded", s, *q.padded[static_cast<std::size_t>(s)]);
  }
  return out;
}

std::vector<int> WorldInternals::treeObstacles(const CollisionWorld& world) { return world.impl_->treeObstacles; }

std::size_t WorldInternals::treeIndex(const CollisionWorld& world, int shape, int obstacle) {
  const CollisionWorld::Impl& w = *world.impl_;
  const auto it = std::find(w.treeObstacles.begin(), w.treeObstacles.end(), obstacle);
  if (shape < 0 || shape >= w.robotShapes || it == w.treeObstacles.end())
    throw std::invalid_argument("the callbacks take a moving shape and an obstacle of the tree");
  return static_cast<std::size_t>(it - w.treeObstacles.begin());
}

namespace {

/// The FCL objects of moving shape s (placed at T) and tree obstacle o, in FCL's order or swapped.
std::pair<fcl::CollisionObjectd*, fcl::CollisionObjectd*> callbackArguments(fcl::CollisionObjectd& moving, const Frame& T,
                                                                           fcl::CollisionObjectd* obstacle, bool swapped) {
  moving.setTransform(toFcl(T));
  moving.computeAABB();
  return swapped ? std::pair{obstacle, &moving} : std::pair{&moving, obstacle};
}

}  // namespace

CollisionCallbackOutcome WorldInternals::collisionCallback(const CollisionWorld& world, int shape, int obstacle,
                                                           const VecX& q, bool padded, bool swapped) {
  const CollisionWorld::Impl& w = *world.impl_;
  const std::size_t k = treeIndex(world, shape, obstacle);
  const std::vector<Frame> T = w.poses(q);
  const auto& objects = w.queryObjects();
  const auto [o1, o2] = callbackArguments(*(padded ? objects.padded : objects.plain)[static_cast<std::size_t>(shape)], T[shape],
                                          (padded ? w.envPaddedObjects : w.envObjects)[k].get(), swapped);
  CollisionWorld::Impl::CollisionQuery data{&w, &T, padded};
  const bool stop = CollisionWorld::Impl::collisionCallback(o1, o2, &data);
  return {data.shape, data.obstacle, data.hit, stop};
}

DistanceCallbackOutcome WorldInternals::distanceCallback(const CollisionWorld& world, int shape, int obstacle,
                                                         const VecX& q, bool swapped) {
  const CollisionWorld::Impl& w = *world.impl_;
  const std::size_t k = treeIndex(world, shape, obstacle);
  const std::vector<Frame> T = w.poses(q);
  const auto [o1, o2] = callbackArguments(*w.queryObjects().plain[static_cast<std::size_t>(shape)], T[shape],
                                          w.envObjects[k].get(), swapped);
  DistanceCallbackOutcome out;
  CollisionWorld::Impl::DistanceQuery data{&w, &T, &out.clearance};
  out.pruneDistance = inf;
  out.stop = CollisionWorld::Impl::distanceCallback(o1, o2, &data, out.pruneDistance);
  out.shape = data.shape;
  out.obstacle = data.obstacle;
  return out;
}

VecX displacementBound(const Robot& robot) {
  const int n = robot.dof();
  VecX r = VecX::Zero(n);
  for (int i = 1; i <= n; ++i) {  // joint i (1-based) moves links i..n about the axis through o_{i−1}
    const DHJoint& ji = robot.joints[i - 1];
    if (!ji.revolute()) {
      r[i - 1] = 1;
      continue;
    }
    double reach = 0, best = 0;
    for (int j = i; j <= n; ++j) {
      const DHJoint& jj = robot.joints[j - 1];
      // A general joint's axis passes through its own origin O_j, offset origin.p from O_{j−1}.
      if (jj.general()) reach += j == i ? 0.0 : jj.origin.p.norm();
      else if (!(j == i && ji.variable == JointVariable::Alpha)) reach += std::hypot(jj.a, jj.d);
      if (static_cast<int>(robot.geometry.links.size()) > j)
        for (const ShapeSpec& s : robot.geometry.links[j]) best = std::max(best, reach + s.pose.p.norm() + boundingRadius(s));
    }
    r[i - 1] = best;
  }
  return r;
}

}  // namespace trajkit::collision

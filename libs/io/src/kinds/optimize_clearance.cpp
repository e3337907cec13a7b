// Clearance constraints of optimize.trajectory (spec/80 §S4.5); see optimize_clearance.hpp.
#include "optimize_clearance.hpp"

#include <cmath>
#include <limits>

#include "collision_setup.hpp"
#include "common.hpp"
#include "trajkit/collision/acm.hpp"
#include "trajkit/core/error.hpp"

namespace trajkit::io {

using namespace collision;

std::optional<ClearanceSetup> readClearanceSetup(const Value& root, const ProblemContext& context, Robot& robot) {
  const std::optional<Value> c = root.find("collision");
  if (!c) return std::nullopt;
  c->allowKeys({"scene", "geometry", "margin", "min_distance", "activation_distance", "max_rounds"});
  ClearanceSetup s;
  readCollisionGeometry(*c, context, robot, s.acm, s.world);
  if (robot.geometry.empty())
    root.at("robot", "").fail("robot '" + robot.name + "' has no collision geometry (give `collision.geometry: {links: ...}` or use puma_book_cell)");
  s.scene = readScene(*c, context, robot);
  // The minimum distance kept to every obstacle and link: spec/80 §S4.5 calls it the margin m.
  if (c->has("margin") && c->has("min_distance"))
    c->at("min_distance", "").fail("give the minimum distance once: 'margin' or its synonym 'min_distance'");
  const char* marginKey = c->has("min_distance") ? "min_distance" : "margin";
  if (auto x = c->find(marginKey)) s.options.margin = x->nonNegative();
  if (auto x = c->find("activation_distance")) s.options.activationDistance = x->positive();
  if (auto x = c->find("max_rounds")) {
    s.options.maxRounds = x->integer();
    if (s.options.maxRounds < 1) x->fail("expected at least 1 round");
  }
  if (s.options.activationDistance < s.options.margin)
    c->at(c->has("activation_distance") ? "activation_distance" : marginKey, "")
        .fail(std::string("expected activation_distance >= ") + marginKey + " (a pair within the minimum distance must be constrained)");
  // Unknown shape names in collision.geometry.self_collision are reported at collision.geometry,
  // or at robot when the shapes come from the robot file.
  checkAcmNames(c->has("geometry") ? *c : root, robot, s.acm);
  return s;
}

std::unique_ptr<CollisionWorld> makeClearanceWorld(const Robot& robot, const ClearanceSetup& s) {
  return std::make_unique<CollisionWorld>(robot, s.scene, buildAcm(robot, s.acm), s.world);
}

void writeClearanceResult(const CollisionWorld& world, const ClearanceSetup& s, const ClearanceOptimizeResult& c,
                          double sample_dt, Output& out) {
  nlohmann::json& j = out.result();
  nlohmann::json rounds = nlohmann::json::array();
  for (const ClearanceRound& r : c.rounds)
    rounds.push_back({{"pairs", r.pairs}, {"constraints", r.constraints}, {"status", std::string(optimize::name(r.status))},
                      {"iterations", r.iterations}, {"duration", r.duration}, {"certified", r.certified},
                      {"failure", r.failure.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.failure)}, {"added", r.added}});
  const PathCertificate& cert = c.certificate;
  // The profile at the output samples: clr(q(t)) over every enabled pair (not a certificate;
  // `certified` is, by §S4.2 at check_dt).
  const optimize::SampledTrajectory st = c.result.sample(sample_dt);
  Table t;
  t.header = {"t", "clearance_m"};
  t.rows.resize(static_cast<Eigen::Index>(st.t.size()), 2);
  double minSample = std::numeric_limits<double>::infinity();
  std::string minSamplePair;
  for (std::size_t k = 0; k < st.t.size(); ++k) {
    const Clearance cl = world.clearance(st.q.row(static_cast<Eigen::Index>(k)).transpose());
    t.rows(static_cast<Eigen::Index>(k), 0) = st.t[k];
    t.rows(static_cast<Eigen::Index>(k), 1) = cl.d;
    if (cl.d < minSample) minSample = cl.d, minSamplePair = cl.pair >= 0 ? world.pairName(cl.pair) : "";
  }
  std::vector<std::string> active;
  for (int k : c.activePairs) active.push_back(world.pairName(k));
  j["clearance"] = {{"status", toString(c.status)},
                    {"margin", s.options.margin},
                    {"activation_distance", s.options.activationDistance},
                    {"max_rounds", s.options.maxRounds},
                    {"distance_tolerance", 1e-10},
                    {"hessian_approximation", "limited-memory"},
                    {"active_pairs", active},
                    {"rounds", rounds},
                    {"certified", cert.ok},
                    {"check_dt", s.options.checkDt},
                    {"chord_margin_m", c.chordMargin},
                    {"certification_queries", cert.queries},
                    {"min_clearance", cert.minClearance},
                    {"min_clearance_pair", pairJson(cert.minPair)},
                    {"min_knot_clearance", c.minKnotClearance},
                    {"min_sample_clearance", minSample},
                    {"min_sample_clearance_pair", pairJson(minSamplePair)},
                    {"enabled_pairs", world.pairs().size()},
                    {"static_pairs_ignored", world.staticPairsIgnored().size()}};
  if (c.status == ClearanceStatus::ValidationFailed) {
    j["status"] = toString(c.status);
    j["message"] = c.message;
    j["exit_code"] = 1;
    out.fail(std::string(toString(c.status)) + ": " + c.message);
    return;
  }
  out.addTable("clearance.csv", t);
  out.addPlot({"clearance.png", world.robot().name + ": clearance along the trajectory (samples; certified by chords)",
               "clearance.csv", 0, {1}, "t [s]", "clearance [m]"});
}

}  // namespace trajkit::io

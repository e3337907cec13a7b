#include "plan_common.hpp"

#include <cmath>

#include "trajkit/io/limits.hpp"
#include "trajkit/planning/trajectory.hpp"

namespace trajkit::io {

void KeyLocations::add(const std::string& plannerKey, const Value& v) { add(plannerKey, v.where()); }

void KeyLocations::add(const std::string& plannerKey, const SourceLocation& where) {
  keys_.emplace_back(plannerKey, where);
}

void KeyLocations::rethrow(const Error& e) const {
  std::string key = e.where().key;
  while (!key.empty()) {
    for (const auto& [k, where] : keys_)
      if (k == key) throw Error(e.kind(), e.message(), where);
    // drop the last component: ".name" or "[i]"
    const std::size_t cut = key.find_last_of(".[");
    key = cut == std::string::npos ? std::string() : key.substr(0, cut);
  }
  throw e;
}

BlendKind readBlend(const Value& root) {
  if (auto b = root.find("blend")) return b->choice({"parabolic", "quartic"}) == "parabolic" ? BlendKind::Parabolic : BlendKind::Quartic;
  return BlendKind::Quartic;
}

SamplingSpec readSampling(const std::optional<Value>& v, std::initializer_list<const char*> modes) {
  SamplingSpec s;
  if (!v) return s;
  v->allowKeys({"period", "mode", "coarse_period"});
  if (auto x = v->find("period")) s.period = x->positive();
  if (auto x = v->find("mode")) s.mode = x->choice(modes);
  if (auto x = v->find("coarse_period")) {
    if (s.mode != "coarse_fine") x->fail("coarse_period applies only to mode: coarse_fine");
    s.coarse_period = x->positive();
  }
  if (s.mode == "coarse_fine" && s.period > s.coarse_period)
    v->fail("the fine period (" + std::to_string(s.period) + " s) must not exceed coarse_period (" +
            std::to_string(s.coarse_period) + " s)");
  return s;
}

void requireSampleCount(double duration, const SamplingSpec& s, const Value& root) {
  const std::optional<Value> sampling = root.find("sampling");
  limits::require(duration / s.period, limits::kMaxOutputSamples, "trajectory.csv", "samples (duration / sampling.period)",
                  "lengthen 'sampling.period' or shorten the motion", (sampling ? *sampling : root).where());
}

nlohmann::json toJson(const SamplingSpec& s) {
  nlohmann::json j = {{"period", s.period}, {"mode", s.mode}};
  if (s.mode == "coarse_fine") j["coarse_period"] = s.coarse_period;
  return j;
}

VecX readJointLimit(const Value& v, int n) {
  if (v.isScalar()) return VecX::Constant(n, v.number());
  return v.vector(n);
}

VecX robotJointLimit(const Robot& robot, bool acceleration, const Value& robotKey, const std::string& problemKey) {
  VecX out(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const JointLimits& l = robot.joints[i].limits;
    out[i] = acceleration ? l.qdd_max : l.qd_max;
    if (!std::isfinite(out[i]))
      robotKey.fail("robot '" + robot.name + "' gives no " + (acceleration ? "acceleration" : "velocity") +
                    " limit for joint " + std::to_string(i + 1) + ": give " + problemKey + " in the problem file");
  }
  return out;
}

nlohmann::json limitReport(const VecX& reached, const VecX& limit) {
  nlohmann::json lim = nlohmann::json::array(), ratio = nlohmann::json::array();
  for (Eigen::Index i = 0; i < reached.size(); ++i) {
    if (std::isfinite(limit[i])) {
      lim.push_back(limit[i]);
      ratio.push_back(reached[i] / limit[i]);
    } else {
      lim.push_back(nullptr);
      ratio.push_back(nullptr);
    }
  }
  return {{"reached", toJson(reached)}, {"limit", lim}, {"ratio", ratio}};
}

std::optional<ConveyorSpec> readConveyor(const std::optional<Value>& v) {
  if (!v) return std::nullopt;
  v->allowKeys({"origin", "direction", "orientation", "motion"});
  ConveyorSpec c;
  if (auto x = v->find("origin")) c.model.b_CONV = x->vector(3);
  const Value dir = v->at("direction", "the unit direction of belt travel e_CONV in the base frame, [x, y, z]");
  const Vec3 e = dir.vector(3);
  if (std::abs(e.norm() - 1.0) > 1e-6) dir.fail("expected a unit direction vector (norm 1), got norm " + std::to_string(e.norm()));
  c.model.e_CONV = e.normalized();
  if (auto x = v->find("orientation")) c.model.A_B_CONV = x->rotation();
  const Value motion = v->at("motion", "the belt travel s(t): {s0, v, a}, {s0, v, stop_at, decel} or {table: [[t, s], ...]}");
  motion.allowKeys({"s0", "v", "a", "stop_at", "decel", "table"});
  if (auto table = motion.find("table")) {
    for (const char* k : {"s0", "v", "a", "stop_at", "decel"})
      if (motion.has(k)) motion.at(k, "").fail("a table profile takes no other keys");
    std::vector<std::pair<double, double>> samples;
    const std::vector<Value> rows = table->list(2);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const VecX ts = rows[k].vector(2);
      if (k > 0 && !(ts[0] > samples.back().first)) rows[k].fail("table times must increase strictly");
      samples.emplace_back(ts[0], ts[1]);
    }
    c.signal = conveyorTable(samples);
    c.description = {{"type", "table"}, {"samples", samples.size()}};
  } else {
    const double s0 = motion.has("s0") ? motion.at("s0", "").number() : 0.0;
    const double speed = motion.at("v", "the belt speed in m/s").number();
    if (motion.has("stop_at")) {
      if (motion.has("a")) motion.at("a", "").fail("a stopping profile runs at constant speed: give no 'a'");
      const double tStop = motion.at("stop_at", "").nonNegative();
      const double decel = motion.at("decel", "the deceleration to rest in m/s^2 (> 0)").positive();
      c.signal = conveyorStopping(s0, speed, tStop, decel);
      c.description = {{"type", "stopping"}, {"s0", s0}, {"v", speed}, {"stop_at", tStop}, {"decel", decel}};
    } else {
      if (motion.has("decel")) motion.at("decel", "").fail("decel needs stop_at");
      const double a = motion.has("a") ? motion.at("a", "").number() : 0.0;
      c.signal = conveyorProfile(s0, speed, a);
      c.description = {{"type", "profile"}, {"s0", s0}, {"v", speed}, {"a", a}};
    }
  }
  return c;
}

CoordFrame readCoord(const std::optional<Value>& v, const Robot& robot, const std::optional<ConveyorSpec>& conveyor) {
  if (!v) return CoordFrame::stationary(robot.base.inverse());
  v->allowKeys({"fixed", "on_conveyor"});
  if (v->has("fixed") == v->has("on_conveyor")) v->fail("expected exactly one of 'fixed' (a frame in the base frame) or 'on_conveyor' (a frame on the belt)");
  if (auto f = v->find("fixed")) return CoordFrame::stationary(robot.base.inverse() * f->frame());
  const Value onBelt = v->at("on_conveyor", "");
  const Frame chain = onBelt.frame();
  if (!conveyor) onBelt.fail("a COORD on the conveyor needs the problem's 'conveyor:' key");
  return CoordFrame::onConveyor(robot.base, conveyor->model, chain);
}

void addJointPlots(Output& out, const std::string& robotName, const std::string& table, int n) {
  Plot q{"q.png", robotName + ": joint positions", table, 0, {}, "t [s]", "q [rad | m]"};
  Plot qd{"qd.png", robotName + ": joint velocities", table, 0, {}, "t [s]", "qd [rad/s | m/s]"};
  Plot qdd{"qdd.png", robotName + ": joint accelerations", table, 0, {}, "t [s]", "qdd [rad/s^2 | m/s^2]"};
  for (int i = 0; i < n; ++i) {
    q.y_columns.push_back(1 + i);
    qd.y_columns.push_back(1 + n + i);
    qdd.y_columns.push_back(1 + 2 * n + i);
  }
  out.addPlot(q);
  out.addPlot(qd);
  out.addPlot(qdd);
}

std::string viaPointName(int index, const std::string& label) {
  std::string s = "via point " + std::to_string(index);
  if (!label.empty()) s += " ('" + label + "')";
  return s;
}

}  // namespace trajkit::io

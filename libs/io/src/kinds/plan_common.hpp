#pragma once
// Pieces the two planning kinds (plan.joint, plan.cartesian) share: blend and sampling keys,
// the conveyor and task-frame keys, limit reports, plots, and the mapping of the planners'
// error keys (`where.key` such as "via[1].time") back to the problem file.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "trajkit/core/error.hpp"
#include "trajkit/io/problem.hpp"
#include "trajkit/planning/blend.hpp"
#include "trajkit/planning/task_frames.hpp"

namespace trajkit::io {

/// Where the keys a planner names in its errors were written in the problem file. The
/// planners know nothing of files: they say `where.key = "via[1].time"`; rethrow() finds the
/// longest registered prefix of that key ("via[1].time", else "via[1]", else "via") and throws
/// the same error kind and message at that Value's file:line:column and dotted key.
class KeyLocations {
 public:
  void add(const std::string& plannerKey, const Value& v);
  void add(const std::string& plannerKey, const SourceLocation& where);
  /// Rethrows `e` with the location of its key; unchanged when the key is unknown.
  [[noreturn]] void rethrow(const Error& e) const;

 private:
  std::vector<std::pair<std::string, SourceLocation>> keys_;
};

/// `blend: parabolic | quartic`, default quartic.
BlendKind readBlend(const Value& root);

/// `sampling: {period: 0.01, mode: ..., coarse_period: 0.05}`.
struct SamplingSpec {
  double period = 0.01;         ///< Δt of the output (the fine period in coarse_fine)
  std::string mode = "fixed";   ///< fixed | book | coarse_fine
  double coarse_period = 0.05;  ///< coarse_fine: period of the planner (book: 50 ms)
};
SamplingSpec readSampling(const std::optional<Value>& v, std::initializer_list<const char*> modes);
/// BadInput at `sampling:` (or the root) when a plan of this duration would write more than
/// limits::kMaxOutputSamples rows.
void requireSampleCount(double duration, const SamplingSpec& s, const Value& root);
nlohmann::json toJson(const SamplingSpec& s);

/// A joint-limit vector: a list of n positive numbers, or one number for every joint. The
/// planner validates positivity (so its message, mapped by KeyLocations, names the joint).
VecX readJointLimit(const Value& v, int n);
/// The robot file's per-joint limit (qd_max or qdd_max member), or a BadInput at `robotKey`
/// naming the joint when the robot file gives none.
VecX robotJointLimit(const Robot& robot, bool acceleration, const Value& robotKey, const std::string& problemKey);

/// {reached: [...], limit: [...], ratio: [...]} per joint; limit null where unbounded.
nlohmann::json limitReport(const VecX& reached, const VecX& limit);

/// The conveyor of `conveyor:` — geometry (4.118) and the measured s(t).
struct ConveyorSpec {
  ConveyorModel model;
  ConveyorSignal signal;
  nlohmann::json description;
};
std::optional<ConveyorSpec> readConveyor(const std::optional<Value>& v);

/// A via point's `coord:` — {fixed: FRAME} (COORD in the base frame K_B) or
/// {on_conveyor: FRAME} (T_{CONV,X}: COORD(s) = T_{B,0}⁻¹·T_{B,CONV}(s)·T_{CONV,X}, (4.2));
/// absent: the base frame itself. YAML anchors (&box / *box) reuse one COORD.
CoordFrame readCoord(const std::optional<Value>& v, const Robot& robot, const std::optional<ConveyorSpec>& conveyor);

/// Plots q, q̇, q̈ of every joint from a table with columns t, q1..qn, qd1..qdn, qdd1..qddn.
void addJointPlots(Output& out, const std::string& robotName, const std::string& table, int n);

/// "via point 2 ('PICK')" / "via point 2", as the planners name via points.
std::string viaPointName(int index, const std::string& label);

}  // namespace trajkit::io

#pragma once
// Pieces several problem kinds share: joint trajectories in and out, dynamics switches.
#include <string>
#include <vector>

#include "trajkit/dynamics/options.hpp"
#include "trajkit/io/output.hpp"
#include "trajkit/io/problem.hpp"
#include "trajkit/sim/options.hpp"

namespace trajkit::io {

/// Joint-space samples: row k of q, qd, qdd at time t[k].
struct JointSamples {
  VecX t;
  MatX q, qd, qdd;
};

/// "q1".."qn" (or another prefix).
std::vector<std::string> jointColumns(const std::string& prefix, int n);

/// A trajectory given as {csv: FILE} (columns t, q1..qn, qd1..qdn, qdd1..qddn, the format of
/// trajectory.csv; other columns are ignored) or {samples: [{t, q, qd, qdd}, ...]}. Times must
/// increase strictly.
JointSamples readJointTrajectory(const Value& v, const ProblemContext& context, int dof);

/// The table t, q1..qn, qd1..qdn, qdd1..qddn [, extra blocks with their prefixes].
Table jointTrajectoryTable(const JointSamples& s, const std::vector<std::pair<std::string, MatX>>& extra = {});

/// The armature model `full | reflected | none` (DynamicsOptions::armature, options.hpp).
Armature readArmature(const Value& v);

/// {gravity: bool, armature: full|reflected|none, friction: bool}; gravity and friction default
/// true, armature full.
DynamicsOptions readDynamicsTerms(const std::optional<Value>& v);
nlohmann::json toJson(const DynamicsOptions& o);

/// The tracking plot of DESIGN.md's conventions: reference (dashed) and actual (solid) in the
/// same colour per coordinate, the error (reference − actual) on its own panel below.
Plot trackingPlot(const std::string& file, const std::string& title, const std::string& table, const std::vector<int>& reference,
                  const std::vector<int>& actual, const std::vector<int>& error, const std::string& ylabel,
                  const std::string& error_ylabel);
/// A plain time plot, one colour per column.
Plot seriesPlot(const std::string& file, const std::string& title, const std::string& table, const std::vector<int>& columns,
                const std::string& ylabel);

/// integrator: {method: dormand_prince | rk4, step, abs_tol, rel_tol} into `o` (absent keys keep o's values).
void readIntegrator(const std::optional<Value>& v, SimulationOptions& o);
/// torque_limits: off | robot | [tau1_max, ...] (each > 0) into `o`.
void readTorqueLimits(const std::optional<Value>& v, int dof, SimulationOptions& o);

/// Per-column max |x| and root-mean-square of a samples × joints matrix.
nlohmann::json columnStatistics(const MatX& m);

}  // namespace trajkit::io

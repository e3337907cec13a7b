#pragma once
// Problem files: a YAML map with a `kind` that selects the solver. Each kind parses and
// validates its whole input first (so `trajkit check` is exactly the parsing half of
// `trajkit solve`) and returns a job that computes the results into an Output.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "trajkit/io/output.hpp"
#include "trajkit/io/yaml_value.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit::io {

/// What a kind's parser gets besides the YAML root.
struct ProblemContext {
  std::string name;                  ///< `name:` of the problem, or the file stem
  std::filesystem::path directory;   ///< the problem file's directory, for relative paths
  bool quiet = false;                ///< no progress output on stderr

  /// A path as written in the problem file, resolved against the file's directory.
  std::filesystem::path resolve(const std::string& path) const;
  /// The problem's `robot:` key: a catalogue name, a robot file (relative to the problem
  /// file) or an inline robot map.
  Robot robot(const Value& root) const;
};

using Job = std::function<void(Output&)>;

struct ProblemKind {
  std::string name;     ///< e.g. "kinematics.fk"
  std::string summary;  ///< one line for `trajkit kinds` and the README
  /// Keys this kind accepts besides the common ones (kind, name, description).
  std::vector<std::string> keys;
  /// Parses and validates everything, then returns the job; the job must capture what it
  /// needs by value (the root and context do not outlive the parse).
  std::function<Job(const Value& root, const ProblemContext& context)> parse;
};

/// Every problem kind, in the order `trajkit kinds` lists them.
const std::vector<ProblemKind>& problemKinds();

struct SolveOptions {
  std::filesystem::path out_dir;  ///< empty: out/<problem name>/
  bool plots = true;
  bool quiet = false;
};

struct SolveReport {
  std::string name;
  std::string kind;
  std::filesystem::path out_dir;
  std::vector<std::string> files;
  double seconds = 0;
};

/// Parses and validates a problem file without solving it. Throws BadInput.
SolveReport checkProblem(const std::filesystem::path& file);
/// Parses, solves and writes the results. Throws BadInput or Numerical; writes nothing then.
SolveReport solveProblem(const std::filesystem::path& file, const SolveOptions& options);

}  // namespace trajkit::io

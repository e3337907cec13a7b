#include "trajkit/io/problem.hpp"

#include <algorithm>
#include <chrono>

#include "kinds/kinds.hpp"
#include "solve_session.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/io/urdf.hpp"

namespace trajkit::io {

std::filesystem::path ProblemContext::resolve(const std::string& path) const {
  const std::filesystem::path p(path);
  return p.is_absolute() ? p : directory / p;
}

Robot ProblemContext::robot(const Value& root) const {
  const Value v = root.at("robot", "a catalogue robot name (see `trajkit robots`), a robot file or a robot map");
  if (v.isMap() && v.has("urdf")) {  // {urdf: FILE, base_link: ..., tip_link: ...}
    v.allowKeys({"urdf", "base_link", "tip_link"});
    const Value file = v.at("urdf", "a URDF file");
    UrdfChainOptions chain;
    if (auto b = v.find("base_link")) chain.base_link = b->string();
    if (auto t = v.find("tip_link")) chain.tip_link = t->string();
    const std::filesystem::path path = resolve(file.string());
    if (!std::filesystem::exists(path)) file.fail("cannot read URDF file '" + path.string() + "'");
    try {
      return loadUrdfRobot(path.string(), chain);
    } catch (const Error& e) {
      if (!e.where().file.empty()) throw;  // an error inside the URDF (bad geometry): keep its line
      v.fail(e.message());
    }
  }
  if (v.isMap()) return parseRobot(v);
  const std::string name = v.string();
  // A catalogue name wins; anything else is a file relative to the problem file.
  if (isCatalogueName(name)) return loadRobot(name);
  const std::filesystem::path file = resolve(name);
  try {
    if (name.find('+') != std::string::npos && !std::filesystem::exists(file)) return loadRobot(name);
    if (!std::filesystem::exists(file)) throwBadInput("");
    return loadRobot(file.string());
  } catch (const Error& e) {
    if (!e.where().file.empty()) throw;  // an error inside the robot file: keep its location
    v.fail("unknown robot '" + name + "': not a catalogue name (see `trajkit robots`) nor a robot file" +
           (e.message().empty() ? std::string() : " (" + e.message() + ")"));
  }
}

const std::vector<ProblemKind>& problemKinds() {
  static const std::vector<ProblemKind> kinds = allProblemKinds();
  return kinds;
}

namespace {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

struct Parsed {
  const ProblemKind* kind = nullptr;
  ProblemContext context;
  Job job;
};

Parsed parse(const std::filesystem::path& file, bool quiet) {
  const Value root = Value::load(file.string());
  const Value kindValue = root.at("kind", "the problem kind, e.g. kinematics.fk (see `trajkit kinds`)");
  const std::string kindName = kindValue.string();
  Parsed p;
  for (const ProblemKind& k : problemKinds())
    if (k.name == kindName) p.kind = &k;
  if (!p.kind) {
    const ProblemKind* nearest = &problemKinds().front();
    for (const ProblemKind& k : problemKinds())
      if (editDistance(k.name, kindName) < editDistance(nearest->name, kindName)) nearest = &k;
    kindValue.fail("unknown problem kind '" + kindName + "' (did you mean '" + nearest->name +
                   "'? `trajkit kinds` lists them all)");
  }
  // Validate the top-level keys against the kind's own list plus the common ones.
  std::vector<std::string> allowed = {"kind", "name", "description"};
  allowed.insert(allowed.end(), p.kind->keys.begin(), p.kind->keys.end());
  root.allowKeys(allowed);
  p.context.name = root.has("name") ? root.at("name", "").string() : file.stem().string();
  if (p.context.name.empty() || p.context.name.find('/') != std::string::npos || p.context.name[0] == '.')
    root.at("name", "").fail("expected a problem name usable as a directory name");
  p.context.directory = file.parent_path();
  p.context.quiet = quiet;
  p.job = p.kind->parse(root, p.context);
  return p;
}

}  // namespace

SolveReport checkProblem(const std::filesystem::path& file) {
  Parsed p = parse(file, true);
  return {p.context.name, p.kind->name, {}, {}, 0};
}

SolveReport solveProblem(const std::filesystem::path& file, const SolveOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Parsed p = parse(file, options.quiet);
  SolveSession session(p.context.name, options.quiet);
  Output out;
  out.result()["problem"] = p.context.name;
  out.result()["kind"] = p.kind->name;
  p.job(out);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.result()["timings"]["total_s"] = seconds;
  SolveReport report{p.context.name, p.kind->name,
                     options.out_dir.empty() ? std::filesystem::path("out") / p.context.name : options.out_dir, {}, seconds};
  session.beginWriting();
  if (!out.failure().empty()) {
    // A reported failure (e.g. a planner's no_solution): result.json says why, nothing else is written.
    Output summary;
    summary.result() = out.result();
    summary.write(report.out_dir, false);
    session.endWriting();
    throwNumerical(out.failure());
  }
  report.files = out.write(report.out_dir, options.plots);
  session.endWriting();
  return report;
}

}  // namespace trajkit::io

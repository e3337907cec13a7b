// batch, sweep: many problems in parallel, each exactly as `trajkit solve` runs it (a child
// process of this program), with a progress bar and a summary table (summary.csv, summary.json).
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "commands.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/io/output.hpp"

namespace trajkit::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct BatchOptions {
  int jobs = 0;  ///< 0: the number of hardware threads
  fs::path out;
  std::string outText;  ///< --out as given (out is set from it, or the command's default)
  bool quiet = false;
  bool noPlots = false;
};

/// One problem of a batch: its file, where its results go, the sweep parameters that made it.
struct BatchItem {
  fs::path file;
  std::string name;  ///< output subdirectory and row name
  std::vector<std::pair<std::string, std::string>> parameters;
  // filled in by the run
  int exitCode = -1;
  double seconds = 0;
  nlohmann::json result;  ///< result.json when the solve succeeded
};

std::string statusOf(int exitCode) {
  switch (exitCode) {
    case 0: return "ok";
    case 1: return "failed";
    case 2: return "bad_input";
    default: return "crashed";
  }
}

/// Starts `trajkit solve FILE --out DIR --quiet [--no-plots]`, stdout and stderr into `log`.
pid_t startSolve(const BatchItem& item, const BatchOptions& o) {
  const fs::path dir = o.out / item.name, log = o.out / (item.name + ".log");
  std::vector<std::string> args = {"trajkit", "solve", item.file.string(), "--out", dir.string(), "--quiet"};
  if (o.noPlots) args.push_back("--no-plots");
  const pid_t pid = fork();
  if (pid < 0) throw Error(ErrorKind::Numerical, "batch: cannot start a process (fork failed)");
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv("/proc/self/exe", argv.data());
    _exit(127);
  }
  return pid;
}

void drawProgress(std::size_t done, std::size_t total, std::size_t failed, std::size_t running, bool tty) {
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  std::ostringstream line;
  line << "[" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << done << "/" << total
       << " done, " << failed << " failed, " << running << " running";
  if (tty) std::cerr << "\r" << line.str() << std::flush;
  else std::cerr << line.str() << "\n";
}

/// Top-level numbers, booleans and short strings of result.json: the key figures of a row.
std::map<std::string, nlohmann::json> keyFigures(const nlohmann::json& result) {
  std::map<std::string, nlohmann::json> out;
  if (!result.is_object()) return out;
  for (const auto& [k, v] : result.items()) {
    if (k == "timings" || k == "kind" || k == "problem") continue;
    if (v.is_number() || v.is_boolean() || (v.is_string() && v.get<std::string>().size() <= 40)) out[k] = v;
  }
  return out;
}

std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string cellText(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

/// Runs every item, at most o.jobs at a time; writes summary.csv and summary.json into o.out.
/// Returns the exit status: 0 when all solved, else 2 if any was bad input, else 1.
int runBatch(std::vector<BatchItem>& items, BatchOptions o) {
  if (items.empty()) throwBadInput("batch: no problem files given");
  if (o.jobs <= 0) o.jobs = std::max(1u, std::thread::hardware_concurrency());
  fs::create_directories(o.out);
  const bool tty = isatty(2);
  const auto start = Clock::now();
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  std::size_t next = 0, done = 0, failed = 0;
  if (!o.quiet) drawProgress(0, items.size(), 0, 0, tty);
  while (done < items.size()) {
    while (next < items.size() && static_cast<int>(running.size()) < o.jobs) {
      running[startSolve(items[next], o)] = {next, Clock::now()};
      ++next;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) throw Error(ErrorKind::Numerical, "batch: lost track of the running solves (waitpid failed)");
    auto it = running.find(pid);
    if (it == running.end()) continue;
    BatchItem& item = items[it->second.first];
    item.seconds = std::chrono::duration<double>(Clock::now() - it->second.second).count();
    item.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    running.erase(it);
    ++done;
    if (item.exitCode != 0) ++failed;
    if (item.exitCode == 0) {
      std::ifstream in(o.out / item.name / "result.json");
      item.result = nlohmann::json::parse(in, nullptr, false);
    }
    if (!o.quiet) drawProgress(done, items.size(), failed, running.size(), tty);
  }
  if (!o.quiet && tty) std::cerr << "\n";
  const double total = std::chrono::duration<double>(Clock::now() - start).count();

  // The table: fixed columns, the sweep parameters, then the union of the key figures.
  std::vector<std::string> parameterNames, figureNames;
  std::set<std::string> figureSet;
  for (const BatchItem& item : items) {
    for (const auto& [k, v] : item.parameters)
      if (std::find(parameterNames.begin(), parameterNames.end(), k) == parameterNames.end()) parameterNames.push_back(k);
    for (const auto& [k, v] : keyFigures(item.result)) figureSet.insert(k);
  }
  figureNames.assign(figureSet.begin(), figureSet.end());
  std::ostringstream csv;
  csv << "file,name,kind,status,exit_code,seconds";
  for (const std::string& p : parameterNames) csv << "," << csvCell(p);
  for (const std::string& f : figureNames) csv << "," << csvCell(f);
  csv << "\n";
  nlohmann::json rows = nlohmann::json::array();
  std::map<std::string, int> counts;
  for (const BatchItem& item : items) {
    const std::string kind = item.result.is_object() && item.result.contains("kind") ? cellText(item.result["kind"]) : "";
    const std::map<std::string, nlohmann::json> figures = keyFigures(item.result);
    ++counts[statusOf(item.exitCode)];
    nlohmann::json row = {{"file", item.file.string()}, {"name", item.name}, {"kind", kind},
                          {"status", statusOf(item.exitCode)}, {"exit_code", item.exitCode},
                          {"seconds", item.seconds}, {"out_dir", (o.out / item.name).string()},
                          {"log", (o.out / (item.name + ".log")).string()}};
    nlohmann::json params = nlohmann::json::object(), figs = nlohmann::json::object();
    csv << csvCell(item.file.string()) << "," << csvCell(item.name) << "," << csvCell(kind) << ","
        << statusOf(item.exitCode) << "," << item.exitCode << "," << item.seconds;
    for (const std::string& p : parameterNames) {
      std::string value;
      for (const auto& [k, v] : item.parameters)
        if (k == p) value = v;
      csv << "," << csvCell(value);
      params[p] = value;
    }
    for (const std::string& f : figureNames) {
      auto it = figures.find(f);
      csv << "," << (it == figures.end() ? "" : csvCell(cellText(it->second)));
      if (it != figures.end()) figs[f] = it->second;
    }
    csv << "\n";
    if (!item.parameters.empty()) row["parameters"] = params;
    row["figures"] = figs;
    rows.push_back(row);
  }
  const nlohmann::json summary = {{"problems", rows}, {"counts", counts}, {"jobs", o.jobs}, {"seconds", total}};
  io::writeFileAtomically(o.out / "summary.csv", csv.str());
  io::writeFileAtomically(o.out / "summary.json", summary.dump(2) + "\n");
  if (!o.quiet) {
    std::cout << items.size() << " problems in " << total << " s with " << o.jobs << " jobs:";
    for (const auto& [status, n] : counts) std::cout << " " << n << " " << status;
    std::cout << " -> " << (o.out / "summary.csv").string() << "\n";
    for (const BatchItem& item : items)
      if (item.exitCode != 0)
        std::cout << "  " << statusOf(item.exitCode) << ": " << item.file.string() << " (see " << (o.out / (item.name + ".log")).string() << ")\n";
  }
  int exit = 0;
  for (const BatchItem& item : items)
    if (item.exitCode != 0) exit = item.exitCode == 2 || exit == 2 ? 2 : 1;
  return exit;
}

/// Output names from the file stems, made unique with -2, -3, ...
std::vector<BatchItem> itemsFor(const std::vector<std::string>& files) {
  std::vector<BatchItem> items;
  std::map<std::string, int> seen;
  for (const std::string& f : files) {
    if (!fs::exists(f)) throwBadInput("batch: cannot read problem file '" + f + "'");
    BatchItem item;
    item.file = fs::absolute(f);
    const std::string stem = fs::path(f).stem().string();
    const int n = ++seen[stem];
    item.name = n == 1 ? stem : stem + "-" + std::to_string(n);
    items.push_back(item);
  }
  return items;
}

// ---- sweep ---------------------------------------------------------------------------------

struct SweepParameter {
  std::string key;                  ///< dotted path, e.g. limits.v_max
  std::vector<std::string> values;  ///< YAML text of each value
};

/// "key=v1,v2,...": commas inside [...] or {...} belong to the value.
SweepParameter parseSet(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throwBadInput("--set " + text + ": expected key=v1,v2,... (key: a dotted path into the problem file)");
  SweepParameter p{text.substr(0, eq), {}};
  std::string current;
  int depth = 0;
  for (char c : text.substr(eq + 1)) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      p.values.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  p.values.push_back(current);
  for (const std::string& v : p.values)
    if (v.find_first_not_of(' ') == std::string::npos)
      throwBadInput("--set " + text + ": empty value in the list");
  return p;
}

/// Sets root[a][b]... = value for the path "a.b..."; a number indexes a list.
void setPath(YAML::Node root, const std::string& path, const YAML::Node& value, const std::string& file) {
  std::vector<std::string> parts;
  std::stringstream in(path);
  for (std::string part; std::getline(in, part, '.');) {
    if (part.empty()) throwBadInput("--set " + path + ": empty component in the key");
    parts.push_back(part);
  }
  YAML::Node node = root;
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    walked += (walked.empty() ? "" : ".") + part;
    const bool last = i + 1 == parts.size();
    if (node.IsSequence()) {
      char* end = nullptr;
      const long k = std::strtol(part.c_str(), &end, 10);
      if (*end != '\0' || k < 0 || k >= static_cast<long>(node.size()))
        throwBadInput(file + ": --set " + path + ": '" + walked + "' indexes a list of " + std::to_string(node.size()) +
                      " entries; expected an index 0.." + std::to_string(node.size() - 1));
      if (last) node[static_cast<std::size_t>(k)] = value;
      else node.reset(node[static_cast<std::size_t>(k)]);
      continue;
    }
    if (!node.IsMap() && !(node.IsNull() && i > 0))
      throwBadInput(file + ": --set " + path + ": '" + walked.substr(0, walked.rfind('.') == std::string::npos ? 0 : walked.rfind('.')) +
                    "' is not a map");
    if (last) node[part] = value;
    else {
      YAML::Node child = node[part];
      node.reset(child);
    }
  }
}

/// Relative file paths in the problem (robot, URDF, trajectory and mesh files) made absolute, so
/// that the expanded copy, written elsewhere, reads the same files: every string that names an
/// existing file relative to the problem's directory and looks like a path.
void absolutisePaths(YAML::Node node, const fs::path& dir) {
  if (node.IsMap() || node.IsSequence()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (node.IsMap()) absolutisePaths(it->second, dir);
      else absolutisePaths(YAML::Node(*it), dir);
    }
    return;
  }
  if (!node.IsScalar()) return;
  const std::string s = node.Scalar();
  const fs::path p(s);
  const std::string ext = p.extension().string();
  const bool looksLikePath = s.find('/') != std::string::npos || ext == ".yaml" || ext == ".yml" || ext == ".csv" ||
                             ext == ".urdf" || ext == ".stl" || ext == ".obj" || ext == ".dae";
  std::error_code ec;
  if (looksLikePath && p.is_relative() && fs::is_regular_file(dir / p, ec)) node = fs::absolute(dir / p).lexically_normal().string();
}

/// The product of the parameter values, first parameter slowest: one problem file text each.
std::vector<std::pair<std::vector<std::pair<std::string, std::string>>, std::string>> expandSweep(
    const std::string& file, const std::vector<SweepParameter>& params) {
  YAML::Node base;
  try {
    base = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throwBadInput(file + ": not a YAML problem file (" + e.what() + ")");
  }
  if (!base.IsMap()) throwBadInput(file + ": expected a problem file (a YAML map)");
  absolutisePaths(base, fs::absolute(file).parent_path());
  std::size_t total = 1;
  for (const SweepParameter& p : params) total *= p.values.size();
  std::vector<std::pair<std::vector<std::pair<std::string, std::string>>, std::string>> out;
  for (std::size_t k = 0; k < total; ++k) {
    YAML::Node node = YAML::Clone(base);
    std::vector<std::pair<std::string, std::string>> chosen;
    std::size_t rest = k;
    for (std::size_t i = params.size(); i-- > 0;) {  // last parameter fastest
      const SweepParameter& p = params[i];
      const std::string& v = p.values[rest % p.values.size()];
      rest /= p.values.size();
      YAML::Node value;
      try {
        value = YAML::Load(v);
      } catch (const YAML::Exception& e) {
        throwBadInput("--set " + p.key + ": value '" + v + "' is not YAML (" + e.what() + ")");
      }
      setPath(node, p.key, value, file);
      chosen.insert(chosen.begin(), {p.key, v});
    }
    YAML::Emitter e;
    e << node;
    out.push_back({chosen, std::string(e.c_str()) + "\n"});
  }
  return out;
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// The expanded problems as files in `dir` (<stem>-<k>.yaml), problems.txt and sweep.sbatch.
std::vector<BatchItem> writeSweep(const std::string& file, const std::vector<SweepParameter>& params, const fs::path& dir,
                                  bool emitScripts) {
  const auto expanded = expandSweep(file, params);
  fs::create_directories(dir);
  const std::string stem = fs::path(file).stem().string();
  const int digits = static_cast<int>(std::to_string(expanded.size()).size());
  std::vector<BatchItem> items;
  std::string list;
  for (std::size_t k = 0; k < expanded.size(); ++k) {
    std::string index = std::to_string(k + 1);
    index.insert(0, static_cast<std::size_t>(digits) - index.size(), '0');
    BatchItem item;
    item.name = stem + "-" + index;
    item.file = fs::absolute(dir / (item.name + ".yaml"));
    item.parameters = expanded[k].first;
    std::string header = "# " + file + " with";
    for (const auto& [key, v] : item.parameters) header += " " + key + "=" + v;
    io::writeFileAtomically(item.file, header + "\n" + expanded[k].second);
    list += item.file.string() + "\n";
    items.push_back(item);
  }
  if (emitScripts) {
    io::writeFileAtomically(dir / "problems.txt", list);
    const fs::path absDir = fs::absolute(dir);
    std::string exe = fs::read_symlink("/proc/self/exe").string();
    std::ostringstream s;
    s << "#!/bin/bash\n"
      << "# Slurm array job: one task per expanded problem of " << file << " (" << items.size() << " problems).\n"
      << "# Submit with: sbatch " << (absDir / "sweep.sbatch").string() << "\n"
      << "# Afterwards: trajkit batch --out <dir> re-runs, or read out/<name>/result.json per problem.\n"
      << "#SBATCH --job-name=" << stem << "-sweep\n"
      << "#SBATCH --array=1-" << items.size() << "\n"
      << "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n"
      << "#SBATCH --chdir=" << absDir.string() << "\n"
      << "#SBATCH --output=logs/%x-%a.log\n"
      << "set -euo pipefail\n"
      << "TRAJKIT=${TRAJKIT:-" << shellQuote(exe) << "}\n"
      << "FILE=$(sed -n \"${SLURM_ARRAY_TASK_ID}p\" problems.txt)\n"
      << "NAME=$(basename \"$FILE\" .yaml)\n"
      << "exec \"$TRAJKIT\" solve \"$FILE\" --quiet --no-plots --out \"out/$NAME\"\n";
    io::writeFileAtomically(dir / "sweep.sbatch", s.str());
    fs::create_directories(dir / "logs");
    fs::permissions(dir / "sweep.sbatch", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add);
  }
  return items;
}

void addBatchOptions(CLI::App* cmd, BatchOptions& o) {
  cmd->add_option("-j,--jobs", o.jobs, "problems solved at once (default: the number of cores)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--out,-o", o.outText, "output directory: one subdirectory and one .log per problem, summary.csv, summary.json");
  cmd->add_flag("--quiet,-q", o.quiet, "no progress bar or summary on the terminal");
  cmd->add_flag("--no-plots", o.noPlots, "do not draw PNG plots");
}

}  // namespace

void addBatchCommands(CLI::App& app) {
  struct Args {
    std::vector<std::string> files;
    std::string file;
    std::vector<std::string> sets;
    std::string emit;
    BatchOptions options;
  };
  auto a = std::make_shared<Args>();

  CLI::App* batch = app.add_subcommand("batch", "Solve many problem files in parallel; summary.csv and summary.json in --out DIR");
  batch->add_option("FILE", a->files, "problem files (YAML)")->required();
  addBatchOptions(batch, a->options);
  batch->callback([a] {
    BatchOptions o = a->options;
    o.out = o.outText.empty() ? fs::path("out/batch") : fs::path(o.outText);
    std::vector<BatchItem> items = itemsFor(a->files);
    const int status = runBatch(items, o);
    if (status != 0) std::exit(status);
  });

  CLI::App* sweep = app.add_subcommand("sweep", "Expand a problem over parameter values (--set key=v1,v2,...) and solve the product as a batch");
  sweep->add_option("FILE", a->file, "problem file (YAML)")->required();
  sweep->add_option("--set", a->sets, "key=v1,v2,...: a dotted path into the problem file and its values (repeatable: the product is run)")->required();
  sweep->add_option("--emit", a->emit, "write the expanded problem files, problems.txt and a Slurm array script sweep.sbatch into DIR instead of solving");
  addBatchOptions(sweep, a->options);
  sweep->callback([a] {
    if (!fs::exists(a->file)) throwBadInput("sweep: cannot read problem file '" + a->file + "'");
    std::vector<SweepParameter> params;
    for (const std::string& s : a->sets) params.push_back(parseSet(s));
    if (!a->emit.empty()) {
      const std::vector<BatchItem> items = writeSweep(a->file, params, a->emit, true);
      if (!a->options.quiet)
        std::cout << items.size() << " problems in " << a->emit << "/ ; run them with: sbatch " << (fs::path(a->emit) / "sweep.sbatch").string()
                  << "  or: parallel trajkit solve {} --quiet --out out/{/.} :::: " << (fs::path(a->emit) / "problems.txt").string() << "\n";
      return;
    }
    BatchOptions o = a->options;
    o.out = o.outText.empty() ? fs::path("out") / (fs::path(a->file).stem().string() + "-sweep") : fs::path(o.outText);
    std::vector<BatchItem> items = writeSweep(a->file, params, o.out / "problems", false);
    const int status = runBatch(items, o);
    if (status != 0) std::exit(status);
  });
}

}  // namespace trajkit::cli

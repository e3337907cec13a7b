// solve, check, kinds: the problem-file commands.
#include <algorithm>
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "trajkit/io/problem.hpp"

namespace trajkit::cli {

void addProblemCommands(CLI::App& app) {
  struct Args {
    std::string file;
    std::string out;
    bool quiet = false;
    bool no_plots = false;
  };
  auto args = std::make_shared<Args>();

  CLI::App* solve = app.add_subcommand("solve", "Solve a problem file; results go to --out DIR (default out/<name>/)");
  solve->add_option("FILE", args->file, "problem file (YAML)")->required();
  solve->add_option("--out,-o", args->out, "output directory (default out/<problem name>/)");
  solve->add_flag("--quiet,-q", args->quiet, "no progress or summary output");
  solve->add_flag("--no-plots", args->no_plots, "do not draw PNG plots");
  solve->callback([args] {
    io::SolveOptions options;
    options.out_dir = args->out;
    options.quiet = args->quiet;
    options.plots = !args->no_plots;
    const io::SolveReport r = io::solveProblem(args->file, options);
    if (!args->quiet) {
      std::cout << r.kind << " '" << r.name << "' solved in " << r.seconds << " s -> " << r.out_dir.string() << "/\n";
      for (const std::string& f : r.files) std::cout << "  " << f << "\n";
    }
  });

  CLI::App* check = app.add_subcommand("check", "Validate a problem file without solving it");
  check->add_option("FILE", args->file, "problem file (YAML)")->required();
  check->callback([args] {
    const io::SolveReport r = io::checkProblem(args->file);
    std::cout << args->file << ": ok (" << r.kind << " '" << r.name << "')\n";
  });

  CLI::App* kinds = app.add_subcommand("kinds", "List the problem kinds");
  kinds->callback([] {
    std::size_t width = 0;  // the names' column, two spaces wider than the longest name
    for (const io::ProblemKind& k : io::problemKinds()) width = std::max(width, k.name.size());
    for (const io::ProblemKind& k : io::problemKinds())
      std::cout << std::left << std::setw(static_cast<int>(width + 2)) << k.name << k.summary << "\n";
  });
}

}  // namespace trajkit::cli

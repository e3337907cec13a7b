// robots: the built-in catalogue, URDF import and export.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/io/urdf.hpp"

namespace trajkit::cli {
namespace {

struct RobotsArgs {
  bool json = false;
  std::string importFile, output, exportName;
};

void printWarnings(const std::string& what, const UrdfWarnings& warnings) {
  for (const std::string& w : warnings) std::cerr << "warning: " << what << ": " << w << "\n";
}

/// --import FILE.urdf: the chain as a robot file, written to --output (default <stem>.yaml; - = stdout).
void importCommand(const RobotsArgs& a) {
  UrdfWarnings warnings;
  const Robot robot = importUrdf(a.importFile, urdfChainArguments(), &warnings);
  printWarnings(a.importFile, warnings);
  const std::string text = robotFileText(robot);
  if (a.output == "-") {
    std::cout << text;
    return;
  }
  const std::string out = a.output.empty() ? std::filesystem::path(a.importFile).stem().string() + ".yaml" : a.output;
  const std::string tmp = out + ".tmp";
  {
    std::ofstream f(tmp);
    f << text;
    if (!f) throwBadInput("cannot write robot file '" + out + "'");
  }
  std::filesystem::rename(tmp, out);
  std::cerr << "wrote " << out << " (" << robot.dof() << " joints)\n";
}

}  // namespace

void addRobotsCommand(CLI::App& app) {
  auto a = std::make_shared<RobotsArgs>();
  CLI::App* cmd = app.add_subcommand("robots", "List the robot catalogue (names usable wherever a ROBOT is asked); import and export URDF");
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->add_option("--import", a->importFile, "write the robot file of a URDF chain (see --base-link, --tip-link, --output)");
  cmd->add_option("-o,--output", a->output, "with --import: the robot file to write (default <stem>.yaml; - for stdout)");
  cmd->add_option("--export-urdf", a->exportName, "print ROBOT (catalogue name, robot file, ...) as URDF on stdout");
  cmd->callback([a] {
    if (!a->importFile.empty() && !a->exportName.empty()) throwBadInput("robots: give --import or --export-urdf, not both");
    if (!a->importFile.empty()) return importCommand(*a);
    if (!a->exportName.empty()) {
      UrdfWarnings warnings;
      const std::string urdf = exportUrdf(robotArgument(a->exportName), &warnings);
      printWarnings(a->exportName, warnings);
      std::cout << urdf;
      return;
    }
    const std::vector<CatalogueEntry> entries = catalogue();
    const std::vector<CatalogueEntry> floating = floatingBaseCatalogue();
    if (a->json) {
      nlohmann::json out = nlohmann::json::array();
      for (const CatalogueEntry& e : entries) out.push_back({{"name", e.name}, {"dof", e.dof}, {"description", e.description}});
      for (const CatalogueEntry& e : floating)
        out.push_back({{"name", e.name}, {"dof", e.dof}, {"description", e.description}, {"type", "floating_base"}});
      printJson(nlohmann::json{{"robots", out}}.dump());
      return;
    }
    for (const CatalogueEntry& e : entries)
      std::cout << std::left << std::setw(20) << e.name << std::setw(7) << (std::to_string(e.dof) + " dof") << e.description << "\n";
    for (const CatalogueEntry& e : floating)
      std::cout << std::left << std::setw(20) << e.name << std::setw(7) << (std::to_string(e.dof) + " dof") << e.description
                << " [floating base]\n";
    std::cout << "Concatenate pieces with '+', e.g. stanford_arm+rpy_wrist; or give a robot file or a .urdf file.\n";
  });
}

}  // namespace trajkit::cli

// robots: the built-in catalogue.
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "trajkit/io/robot_file.hpp"

namespace trajkit::cli {

void addRobotsCommand(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("robots", "List the robot catalogue (names usable wherever a ROBOT is asked)");
  cmd->add_flag("--json", *json, "print one JSON object");
  cmd->callback([json] {
    const std::vector<CatalogueEntry> entries = catalogue();
    if (*json) {
      nlohmann::json out = nlohmann::json::array();
      for (const CatalogueEntry& e : entries) out.push_back({{"name", e.name}, {"dof", e.dof}, {"description", e.description}});
      printJson(nlohmann::json{{"robots", out}}.dump());
      return;
    }
    for (const CatalogueEntry& e : entries)
      std::cout << std::left << std::setw(20) << e.name << std::setw(7) << (std::to_string(e.dof) + " dof") << e.description << "\n";
    std::cout << "Concatenate pieces with '+', e.g. stanford_arm+rpy_wrist; or give a robot file.\n";
  });
}

}  // namespace trajkit::cli

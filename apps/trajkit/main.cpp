// trajkit: robot trajectory planning, optimisation and controller design from problem files.
#include <iostream>

#include "commands.hpp"
#include "trajkit/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"trajkit " TRAJKIT_VERSION
               " - robot kinematics, dynamics, trajectory planning and control design.\n"
               "Describe a robot and a task in a YAML problem file and run `trajkit solve FILE`.",
               "trajkit"};
  app.set_version_flag("--version", "trajkit " TRAJKIT_VERSION);
  app.require_subcommand(1);
  app.fallthrough();
  app.add_option("--base-link", trajkit::cli::urdfChainArguments().base_link,
                 "URDF ROBOT: the link the chain starts at (default: the root)");
  app.add_option("--tip-link", trajkit::cli::urdfChainArguments().tip_link,
                 "URDF ROBOT: the link the chain ends at (default: the single leaf)");
  trajkit::cli::addProblemCommands(app);
  trajkit::cli::addRobotsCommand(app);
  trajkit::cli::addKinematicsCommands(app);
  trajkit::cli::addDynamicsCommands(app);
  trajkit::cli::addFloatingDynamicsCommand(app);
  trajkit::cli::addBatchCommands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // a malformed command line is bad input
  } catch (const trajkit::Error& e) {
    std::cerr << "trajkit: " << (e.kind() == trajkit::ErrorKind::BadInput ? "error" : "numerical failure")
              << ": " << e.what() << "\n";
    return e.exitCode();
  } catch (const std::exception& e) {
    std::cerr << "trajkit: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

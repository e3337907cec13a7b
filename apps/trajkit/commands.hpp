#pragma once
// Each file of apps/trajkit adds one group of subcommands to the command line.
#include <CLI/CLI.hpp>

#include <string>

#include "trajkit/core/types.hpp"
#include "trajkit/io/urdf.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit::cli {

void addProblemCommands(CLI::App& app);     // solve, check, kinds
void addRobotsCommand(CLI::App& app);       // robots
void addKinematicsCommands(CLI::App& app);  // fk, jacobian, ik, joint-rates
void addDynamicsCommands(CLI::App& app);    // inverse-dynamics, inertia, forward-dynamics
void addFloatingDynamicsCommand(CLI::App& app);  // floating-dynamics (the space robot, spec/60)
void addBatchCommands(CLI::App& app);       // batch, sweep

/// "1,2,3" -> vector; `option` names the flag in errors; n >= 0 checks the length;
/// `degrees` converts from degrees.
VecX parseNumberList(const std::string& text, const std::string& option, int n = -1, bool degrees = false);
/// A catalogue name, "a+b", a robot file, or a URDF file (its chain from urdfChainArguments()).
Robot robotArgument(const std::string& nameOrPath);
/// --base-link / --tip-link of the command line: the chain taken from a URDF ROBOT.
UrdfChainOptions& urdfChainArguments();
/// Prints a JSON value on stdout (one object, one line per top-level key).
void printJson(const std::string& jsonText);

}  // namespace trajkit::cli

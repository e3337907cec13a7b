#pragma once
// Runs the trajkit program and captures its exit code, stdout and stderr.
#include <string>

namespace trajkit::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs `trajkit <arguments>` through the shell (arguments are passed as written).
CommandResult runTrajkit(const std::string& arguments);

/// A fresh empty directory under the build tree for one test's outputs.
std::string freshDirectory(const std::string& name);

}  // namespace trajkit::test

#include "run_command.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace trajkit::test {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string freshDirectory(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(TRAJKIT_BINARY_DIR) / "test-output" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

CommandResult runTrajkit(const std::string& arguments) {
  static int counter = 0;
  const std::string base = freshDirectory("run-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  const std::string out = base + "/stdout", err = base + "/stderr";
  const std::string command = std::string("cd '") + TRAJKIT_SOURCE_DIR + "' && '" + TRAJKIT_EXE + "' " + arguments +
                              " >'" + out + "' 2>'" + err + "' </dev/null";
  const int status = std::system(command.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove_all(base);
  return r;
}

}  // namespace trajkit::test

// Every file in tests/cli/bad/ is a bad problem file whose first lines say what trajkit must
// answer:   # exit: 2
//           # error: <the exact first line trajkit prints on stderr>
// `trajkit solve` must fail that way and write no output files; `trajkit check` too for bad
// input (exit 2), while it passes a file whose failure is numerical (exit 1).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run_command.hpp"

namespace trajkit::test {
namespace {

struct Expectation {
  int exit_code = -1;
  std::string error;
};

Expectation readExpectation(const std::filesystem::path& file) {
  Expectation e;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line) && line.rfind("#", 0) == 0) {
    if (line.rfind("# exit: ", 0) == 0) e.exit_code = std::stoi(line.substr(8));
    if (line.rfind("# error: ", 0) == 0) e.error = line.substr(9);
  }
  return e;
}

std::vector<std::filesystem::path> badFiles() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(TRAJKIT_SOURCE_DIR) / "tests/cli/bad"))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(BadInputs, EveryBadFileGetsItsExactMessageAndExitCode) {
  const std::vector<std::filesystem::path> files = badFiles();
  ASSERT_GE(files.size(), 10u);
  for (const std::filesystem::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const Expectation e = readExpectation(file);
    ASSERT_GE(e.exit_code, 1) << "missing '# exit:' header";
    ASSERT_FALSE(e.error.empty()) << "missing '# error:' header";
    const std::string rel = std::filesystem::relative(file, TRAJKIT_SOURCE_DIR).string();
    const std::string out = freshDirectory("bad-" + file.stem().string());
    // Bad input fails `check` and `solve` alike; a numerical failure is found only by solving.
    const CommandResult checked = runTrajkit("check '" + rel + "'");
    if (e.exit_code == 2) {
      EXPECT_EQ(checked.exit_code, 2) << checked.err;
      EXPECT_EQ(checked.err.substr(0, checked.err.find('\n')), e.error);
    } else {
      EXPECT_EQ(checked.exit_code, 0) << checked.err;
    }
    const CommandResult solved = runTrajkit("solve '" + rel + "' --out '" + out + "/result'");
    EXPECT_EQ(solved.exit_code, e.exit_code) << solved.err;
    EXPECT_EQ(solved.err.substr(0, solved.err.find('\n')), e.error);
    EXPECT_FALSE(std::filesystem::exists(out + "/result")) << "a failed solve wrote output";
  }
}

}  // namespace
}  // namespace trajkit::test

// Every problems/<area>/<name>.yaml is solved by the trajkit program and its result.json
// compared with tests/golden/<area>/<name>.json. Regenerate goldens deliberately with
// tests/update_goldens.sh after checking the changed values.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "json_compare.hpp"
#include "run_command.hpp"

namespace trajkit::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> problemFiles() {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(TRAJKIT_SOURCE_DIR) / "problems"))
    if (e.path().extension() == ".yaml") files.push_back(fs::relative(e.path(), fs::path(TRAJKIT_SOURCE_DIR) / "problems"));
  std::sort(files.begin(), files.end());
  return files;
}

class ReferenceProblem : public ::testing::TestWithParam<fs::path> {};

TEST_P(ReferenceProblem, SolvesAndMatchesGolden) {
  const fs::path rel = GetParam();
  const fs::path golden = fs::path(TRAJKIT_SOURCE_DIR) / "tests/golden" / rel.parent_path() / (rel.stem().string() + ".json");
  ASSERT_TRUE(fs::exists(golden)) << "no golden summary " << golden;
  std::string name = rel.string();
  std::replace(name.begin(), name.end(), '/', '-');
  const std::string out = freshDirectory("problem-" + name);
  const CommandResult r = runTrajkit("solve 'problems/" + rel.string() + "' --quiet --no-plots --out '" + out + "'");
  // A problem whose first line is "# exit: N" is a reported failure (result.json and exit N).
  int expectedExit = 0;
  {
    std::ifstream f(fs::path(TRAJKIT_SOURCE_DIR) / "problems" / rel);
    std::string first;
    std::getline(f, first);
    if (first.rfind("# exit: ", 0) == 0) expectedExit = std::stoi(first.substr(8));
  }
  ASSERT_EQ(r.exit_code, expectedExit) << r.err;
  std::ifstream a(out + "/result.json"), g(golden);
  const nlohmann::json actual = nlohmann::json::parse(a), expected = nlohmann::json::parse(g);
  // "benchmark" (plan.collision_free) holds figures of time-limited planner runs, which vary
  // with the machine's speed like timings do; its log format is tested in tests/collision.
  const std::vector<std::string> diffs = compareJson(actual, expected, {}, {"timings", "benchmark"});
  std::string report;
  for (std::size_t i = 0; i < diffs.size() && i < 20; ++i) report += diffs[i] + "\n";
  EXPECT_TRUE(diffs.empty()) << diffs.size() << " differences:\n" << report;
}

INSTANTIATE_TEST_SUITE_P(Problems, ReferenceProblem, ::testing::ValuesIn(problemFiles()),
                         [](const ::testing::TestParamInfo<fs::path>& info) {
                           std::string n = info.param.parent_path().string() + "_" + info.param.stem().string();
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(ReferenceProblems, EveryGoldenHasItsProblem) {
  for (const auto& e : fs::recursive_directory_iterator(fs::path(TRAJKIT_SOURCE_DIR) / "tests/golden")) {
    if (e.path().extension() != ".json") continue;
    const fs::path rel = fs::relative(e.path(), fs::path(TRAJKIT_SOURCE_DIR) / "tests/golden");
    EXPECT_TRUE(fs::exists(fs::path(TRAJKIT_SOURCE_DIR) / "problems" / rel.parent_path() / (rel.stem().string() + ".yaml")))
        << "golden without a problem: " << rel;
  }
}

}  // namespace
}  // namespace trajkit::test

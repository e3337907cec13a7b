// Plots and heat maps drawn by gnuplot: written as valid PNG files of the documented size when
// gnuplot is installed (CI installs gnuplot-nox), none with --no-plots, and never in place of a
// result.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "run_command.hpp"

namespace trajkit::test {
namespace {

bool haveGnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

struct PngSize {
  std::uint32_t width = 0, height = 0;
};

// The width and height from the IHDR chunk, after checking the 8-byte PNG signature.
PngSize pngSize(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char b[24] = {};
  in.read(reinterpret_cast<char*>(b), sizeof b);
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!in || !std::equal(signature, signature + 8, b) || std::string(b + 12, b + 16) != "IHDR") return {};
  auto be32 = [&](int at) { return std::uint32_t(b[at]) << 24 | std::uint32_t(b[at + 1]) << 16 | std::uint32_t(b[at + 2]) << 8 | b[at + 3]; };
  return {be32(16), be32(20)};
}

std::string writeRelativeDegreeProblem(const std::string& dir) {
  const std::string file = dir + "/maps.yaml";
  std::ofstream(file) << "kind: underactuated.relative_degree\nrobot: space_robot\n"
                         "grid: {q1: [-3.14, 3.14], q2: [-3.14, 3.14], points: 31}\noutputs: [\"u1,x\", det]\n";
  return file;
}

TEST(Plots, RelativeDegreeWritesOneHeatMapPerOutput) {
  if (!haveGnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const std::string dir = freshDirectory("plots_heat_maps");
  const CommandResult r = runTrajkit("solve " + writeRelativeDegreeProblem(dir) + " --quiet --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* map : {"map_u1_x.png", "map_det.png"}) {
    const PngSize size = pngSize(std::filesystem::path(dir) / "out" / map);
    EXPECT_EQ(size.width, 720u) << map;
    EXPECT_EQ(size.height, 600u) << map;
  }
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(dir) / "out" / "map_u2_y.png"));  // not an output
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(dir) / "out"))
    EXPECT_NE(entry.path().filename().string()[0], '.') << "temporary file left: " << entry.path();
}

TEST(Plots, NoPlotsWritesNoPicture) {
  const std::string dir = freshDirectory("plots_none");
  const CommandResult r = runTrajkit("solve " + writeRelativeDegreeProblem(dir) + " --quiet --no-plots --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / "out" / "relative_degree_grid.csv"));
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(dir) / "out"))
    EXPECT_NE(entry.path().extension(), ".png") << entry.path();
}

TEST(Plots, TrajectoryPlotsAreDrawn) {
  if (!haveGnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const std::string dir = freshDirectory("plots_lines");
  const CommandResult r = runTrajkit("solve problems/planning/puma560_paul.yaml --quiet --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const PngSize size = pngSize(std::filesystem::path(dir) / "q.png");
  EXPECT_EQ(size.width, 960u);
  EXPECT_GT(size.height, 0u);
}

}  // namespace
}  // namespace trajkit::test

// readMeasuredCsv (identify.parameters data, spec/90 §8.1) with `data.resample: linear`: a gap
// is interpolated onto the median step, and a grid beyond limits::kMaxOutputSamples is refused
// before any allocation (t = 0, 1e-6, 2e-6, 1e3 asked for 10⁹ samples and died of bad_alloc;
// kept in tests/fuzz/corpus/csv).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "kinds/identify_data.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/io/robot_file.hpp"

namespace trajkit::io {
namespace {

std::filesystem::path writeData(const std::string& name, const std::vector<double>& t) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("trajkit-io-tests-" + name + ".csv");
  std::ofstream out(file);
  out << "t[s],q1[rad],q2[rad],tau1[N.m],tau2[N.m]\n";
  out.precision(17);
  for (double tk : t) out << tk << "," << 2 * tk << "," << -tk << "," << 3 * tk + 1 << ",0.5\n";
  return file;
}

std::string refusal(const std::filesystem::path& file) {
  std::vector<std::string> warnings;
  try {
    readMeasuredCsv(file, loadRobot("planar2r"), {true}, warnings);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    return e.message();
  }
  return "";
}

TEST(MeasuredCsv, ResamplesAGapLinearlyOntoTheMedianStep) {
  std::vector<std::string> warnings;
  const identify::MeasuredData d =
      readMeasuredCsv(writeData("gap", {0, 0.01, 0.02, 0.05, 0.06}), loadRobot("planar2r"), {true}, warnings);
  ASSERT_EQ(d.t.size(), 7);  // steps 0.01, 0.01, 0.03, 0.01: median 0.01 over 0.06 s
  for (Eigen::Index k = 0; k < d.t.size(); ++k) {
    EXPECT_NEAR(d.t[k], 0.01 * static_cast<double>(k), 1e-15);
    // Linear interpolation of linear signals is exact up to rounding.
    EXPECT_NEAR(d.q(k, 0), 2 * d.t[k], 1e-14);
    EXPECT_NEAR(d.q(k, 1), -d.t[k], 1e-14);
    EXPECT_NEAR(d.tau(k, 0), 3 * d.t[k] + 1, 1e-14);
    EXPECT_NEAR(d.tau(k, 1), 0.5, 1e-15);
  }
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("resampled linearly onto dt = 0.010000 s"), std::string::npos) << warnings[0];
}

TEST(MeasuredCsv, RefusesAResampledGridBeyondTheSampleLimit) {
  EXPECT_EQ(refusal(writeData("billion", {0, 1e-6, 2e-6, 1e3})),
            "resampling onto the median step dt = 1e-06 s would need 1e+09 samples; the limit is 1e+06 (the time column "
            "has a long gap or a few very short steps)");
  // 10¹⁵ samples: beyond int, refused before the conversion.
  EXPECT_NE(refusal(writeData("overflow", {0, 1e-9, 2e-9, 1e6})).find("would need 1e+15 samples"), std::string::npos);
  // 10⁶ + 1 samples: one over the limit.
  EXPECT_NE(refusal(writeData("limit", {0, 1e-3, 2e-3, 1e3})).find("would need 1e+06 samples"), std::string::npos);
}

}  // namespace
}  // namespace trajkit::io

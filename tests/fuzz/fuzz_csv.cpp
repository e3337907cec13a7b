// libFuzzer harness: a CSV file through the CSV readers: readCsv (every `{csv: FILE}` input),
// readJointTrajectory on top of it (dynamics.inverse, the design and control kinds; 2 joints)
// and readMeasuredCsv (identify.parameters data, spec/90 §8.1, for the planar2r robot, with
// and without resampling). The readers take a path: the input is written to a per-process
// file in the temporary directory. trajkit::Error is the expected answer to bad input.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "kinds/common.hpp"
#include "kinds/identify_data.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/io/table.hpp"
#include "trajkit/io/yaml_value.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace trajkit;
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("trajkit-fuzz-" + std::to_string(::getpid()) + ".csv");
  static const Robot planar2r = loadRobot("planar2r");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    io::readCsv(file, {});
  } catch (const Error&) {
  }
  try {
    io::ProblemContext context;
    context.directory = file.parent_path();
    const io::Value v = io::Value::parse("trajectory: {csv: " + file.filename().string() + "}", "fuzz.yaml");
    io::readJointTrajectory(v.at("trajectory", ""), context, 2);
  } catch (const Error&) {
  }
  for (const bool resample : {false, true}) {
    try {
      std::vector<std::string> warnings;
      io::readMeasuredCsv(file, planar2r, {resample}, warnings);
    } catch (const Error&) {
    }
  }
  return 0;
}

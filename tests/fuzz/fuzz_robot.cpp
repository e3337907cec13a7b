// libFuzzer harness: a robot file's text through the robot-file parser (parseRobot), the
// reader of data/robots/*.yaml and of every `robot:` file, after the binary-content test that
// Value::load makes. trajkit::Error is the expected answer to bad input; anything else (another
// exception, a crash, a hang, a sanitizer report) is a finding. Relative paths in the file
// (chain pieces, meshes) resolve against the working directory.
#include <cstddef>
#include <cstdint>
#include <string>

#include "trajkit/core/error.hpp"
#include "trajkit/io/limits.hpp"
#include "trajkit/io/robot_file.hpp"
#include "trajkit/io/untrusted_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (text.size() > trajkit::io::limits::kMaxInputFileBytes || !trajkit::io::binaryContentProblem(text).empty()) return 0;
  try {
    trajkit::parseRobot(text, "fuzz_robot.yaml");
  } catch (const trajkit::Error&) {
  }
  return 0;
}

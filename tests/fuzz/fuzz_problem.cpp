// libFuzzer harness: a problem file's text through what `trajkit check` does with it
// (src/problem.cpp parse()): the binary-content test, the YAML parser with its shape limits,
// the top-level key check and the kind's `parse` (every key validated, the cheap plans made).
// trajkit::Error is the expected answer to bad input; any other exception, a crash, a hang or
// a sanitizer report is a finding. Relative paths resolve against problems/planning/, so
// `../../data/...` reaches the data files as from any problem area.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "trajkit/core/error.hpp"
#include "trajkit/io/limits.hpp"
#include "trajkit/io/problem.hpp"
#include "trajkit/io/untrusted_input.hpp"
#include "trajkit/io/yaml_value.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace trajkit;
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (text.size() > io::limits::kMaxInputFileBytes || !io::binaryContentProblem(text).empty()) return 0;
  try {
    const io::Value root = io::Value::parse(text, "fuzz.yaml");
    const std::string kindName = root.at("kind", "").string();
    for (const io::ProblemKind& kind : io::problemKinds()) {
      if (kind.name != kindName) continue;
      std::vector<std::string> allowed = {"kind", "name", "description"};
      allowed.insert(allowed.end(), kind.keys.begin(), kind.keys.end());
      root.allowKeys(allowed);
      io::ProblemContext context;
      context.name = "fuzz";
      context.directory = TRAJKIT_SOURCE_DIR "/problems/planning";
      context.quiet = true;
      kind.parse(root, context);
    }
  } catch (const Error&) {
  }
  return 0;
}

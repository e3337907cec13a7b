// Replays fuzzing inputs through a harness compiled without libFuzzer (the normal test build,
// and the sanitizer build of .ci/sanitizers): every file under the paths on the command line
// (directories are walked, in sorted order) is one input. CI replays the kept corpus and the
// seed files as regression tests; it does not fuzz (README, "Reliability").
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  std::vector<std::filesystem::path> files;
  for (int a = 1; a < argc; ++a) {
    if (std::filesystem::is_regular_file(argv[a])) {
      files.emplace_back(argv[a]);
      continue;
    }
    for (const auto& entry : std::filesystem::recursive_directory_iterator(argv[a]))
      if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const std::filesystem::path& f : files) {
    // The name first, so that a crash or a sanitizer report names the input that caused it.
    std::fprintf(stderr, "%s\n", f.c_str());
    std::ifstream in(f, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("replayed %zu inputs\n", files.size());
  return files.empty() ? 1 : 0;
}

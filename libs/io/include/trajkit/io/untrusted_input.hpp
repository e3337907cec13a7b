#pragma once
// Reading files trajkit did not write: bounded reads, a binary-content test by the bytes, and
// short excerpts of input for messages (so an error never echoes a whole file).
#include <cstddef>
#include <cstdint>
#include <string>

namespace trajkit::io {

/// Reads `path` into `text`, but never more than `limit` + 1 bytes (so that a device or a
/// pipe of unknown size is bounded too); text.size() > limit tells the caller it is too large.
/// Returns false when the file cannot be opened.
bool readFileBounded(const std::string& path, std::uintmax_t limit, std::string& text);

/// Why `text` is not a problem, robot or CSV file by its bytes (a NUL or another control
/// character, or invalid UTF-8: a binary file), or "" when it may be text.
std::string binaryContentProblem(const std::string& text);

/// At most `max` characters of untrusted input for a message: longer text is cut with "…",
/// control characters and invalid UTF-8 become '?'.
std::string excerpt(const std::string& text, std::size_t max = 60);

}  // namespace trajkit::io

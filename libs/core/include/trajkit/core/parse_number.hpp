#pragma once
// The one parser for a real number written as text (YAML scalars, CSV cells, command-line
// lists): the whole string must be a number, and trajkit inputs must be finite. Callers word
// their own error messages from the status.
#include <string>

namespace trajkit {

enum class NumberStatus {
  Ok,
  NotANumber,  ///< empty, not a number, or trailing characters
  NotFinite,   ///< inf, nan, or out of the range of double
};

struct ParsedNumber {
  NumberStatus status = NumberStatus::NotANumber;
  double value = 0.0;  ///< meaningful only when status == Ok
};

/// Parses all of `text` with std::strtod (leading white space is allowed, trailing is not).
ParsedNumber parseNumber(const std::string& text);

}  // namespace trajkit

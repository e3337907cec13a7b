#include "trajkit/core/parse_number.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace trajkit {

ParsedNumber parseNumber(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || end != begin + text.size()) return {NumberStatus::NotANumber, 0.0};
  // ERANGE on overflow gives ±HUGE_VAL (not finite, below); on underflow a tiny or zero value,
  // which is what the text says to within double precision.
  if (!std::isfinite(v)) return {NumberStatus::NotFinite, 0.0};
  return {NumberStatus::Ok, v};
}

}  // namespace trajkit

#include "trajkit/io/limits.hpp"

#include <cmath>
#include <cstdio>

namespace trajkit::io::limits {

void require(double count, double limit, const std::string& what, const std::string& unit, const std::string& hint,
             const SourceLocation& where) {
  if (count <= limit) return;
  char number[32], bound[32];
  std::snprintf(number, sizeof number, "%.3g", count);
  std::snprintf(bound, sizeof bound, "%.3g", limit);
  const std::string amount = std::isfinite(count) ? std::string(number) : std::string("an unbounded number of");
  throwBadInput(what + " would need " + amount + " " + unit + "; the limit is " + bound +
                    (hint.empty() ? std::string() : " (" + hint + ")"),
                where);
}

}  // namespace trajkit::io::limits

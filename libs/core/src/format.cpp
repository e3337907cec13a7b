#include "trajkit/core/format.hpp"

#include <sstream>

namespace trajkit {

std::string formatNumber(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace trajkit

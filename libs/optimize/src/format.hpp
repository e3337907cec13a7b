#pragma once
// Numbers in messages (private to the optimize sources).
#include <sstream>
#include <string>

namespace trajkit::optimize {

/// `v` with `digits` significant digits, e.g. num(0.72489612) = "0.724896".
inline std::string num(double v, int digits = 6) {
  std::ostringstream os;
  os.precision(digits);
  os << v;
  return os.str();
}

}  // namespace trajkit::optimize

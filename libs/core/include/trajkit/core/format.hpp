#pragma once
// Numbers in messages: the one formatter of every module's error, warning and status texts.
#include <string>

namespace trajkit {

/// `v` with `digits` significant digits in the stream's default float format, e.g.
/// formatNumber(0.72489612) = "0.724896", formatNumber(2.5e-12) = "2.5e-12",
/// formatNumber(0.1 + 0.2, 10) = "0.3".
std::string formatNumber(double v, int digits = 6);

}  // namespace trajkit

// formatNumber: the numbers every module's messages show (error texts in the bad-input tests
// depend on it digit for digit).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "trajkit/core/format.hpp"

namespace {

using trajkit::formatNumber;

TEST(FormatNumber, SignificantDigits) {
  EXPECT_EQ(formatNumber(0.72489612), "0.724896");
  EXPECT_EQ(formatNumber(0.72489612, 3), "0.725");
  EXPECT_EQ(formatNumber(0.1 + 0.2, 10), "0.3");
  EXPECT_EQ(formatNumber(0.1 + 0.2, 17), "0.30000000000000004");
  EXPECT_EQ(formatNumber(-1234567.0), "-1.23457e+06");
  EXPECT_EQ(formatNumber(2.5e-12), "2.5e-12");
  EXPECT_EQ(formatNumber(3.0), "3");
  EXPECT_EQ(formatNumber(0.0), "0");
}

TEST(FormatNumber, SameAsPrintfG) {  // the stream's default float format is %g
  for (double v : {1.0 / 3, -2.0 / 7, 6.02214076e23, 1e-300, 123456789.0, -0.0}) {
    for (int digits : {1, 6, 9, 10, 15}) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.*g", digits, v);
      EXPECT_EQ(formatNumber(v, digits), buf) << v << " at " << digits;
    }
  }
}

TEST(FormatNumber, NonFinite) {
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(formatNumber(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(formatNumber(std::nan("")), "nan");
}

}  // namespace

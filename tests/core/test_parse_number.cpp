// parseNumber: the one text → finite double parser behind YAML, CSV and the command line.
#include <gtest/gtest.h>

#include "trajkit/core/parse_number.hpp"

using trajkit::NumberStatus;
using trajkit::parseNumber;

TEST(ParseNumber, AcceptsWholeNumbersOnly) {
  EXPECT_EQ(parseNumber("1.5").status, NumberStatus::Ok);
  EXPECT_EQ(parseNumber("1.5").value, 1.5);
  EXPECT_EQ(parseNumber("-2e-3").value, -2e-3);
  EXPECT_EQ(parseNumber("  7").value, 7.0);  // leading white space, as std::stod
  EXPECT_EQ(parseNumber("0x10").value, 16.0);
  EXPECT_EQ(parseNumber("").status, NumberStatus::NotANumber);
  EXPECT_EQ(parseNumber("abc").status, NumberStatus::NotANumber);
  EXPECT_EQ(parseNumber("1.5m").status, NumberStatus::NotANumber);
  EXPECT_EQ(parseNumber("1.5 ").status, NumberStatus::NotANumber);
  EXPECT_EQ(parseNumber(".inf").status, NumberStatus::NotANumber);  // YAML spelling: not std::stod's
}

TEST(ParseNumber, RejectsNonFinite) {
  EXPECT_EQ(parseNumber("inf").status, NumberStatus::NotFinite);
  EXPECT_EQ(parseNumber("-infinity").status, NumberStatus::NotFinite);
  EXPECT_EQ(parseNumber("nan").status, NumberStatus::NotFinite);
  EXPECT_EQ(parseNumber("1e999").status, NumberStatus::NotFinite);
  EXPECT_EQ(parseNumber("1e999").value, 0.0);
  EXPECT_EQ(parseNumber("1e-400").status, NumberStatus::Ok);  // underflow: zero to double precision
  EXPECT_EQ(parseNumber("1e-400").value, 0.0);
}

// SPDX-License-Identifier: Apache-2.0
// parse_number: what counts as a number in parameter text, and that a
// host's locale does not change it.
#include <gtest/gtest.h>

#include <clocale>
#include <string>

#include "core/io/number_text.h"

namespace celfx {
namespace {

TEST(ParseNumber, TheWholeTextAsCWritesIt) {
  EXPECT_EQ(parse_number("12"), 12.0);
  EXPECT_EQ(parse_number("-0.5"), -0.5);
  EXPECT_EQ(parse_number("+3"), 3.0);
  EXPECT_EQ(parse_number("1e-3"), 0.001);
  EXPECT_EQ(parse_number(".25"), 0.25);
  for (const char* bad : {"", " 1", "1 ", "1x", "1,5", "+", "+-1", "++1", "0x10", "inf", "-inf", "nan", "1e999"})
    EXPECT_FALSE(parse_number(bad).has_value()) << "'" << bad << "'";
}

TEST(ParseNumber, ADecimalCommaLocaleReadsTheSame) {
  const std::string was = std::setlocale(LC_NUMERIC, nullptr);
  const char* comma = nullptr;
  for (const char* name : {"de_DE.UTF-8", "fr_FR.UTF-8", "de_DE", "fr_FR"})
    if (std::setlocale(LC_NUMERIC, name)) {
      comma = name;
      break;
    }
  if (!comma) {
    std::setlocale(LC_NUMERIC, was.c_str());
    GTEST_SKIP() << "no decimal-comma locale installed (de_DE, fr_FR; scripts/install-deps.sh generates de_DE.UTF-8): "
                    "only the C locale was checked";
  }
  EXPECT_EQ(parse_number("1.5"), 1.5) << comma;
  EXPECT_FALSE(parse_number("1,5").has_value()) << comma;
  std::setlocale(LC_NUMERIC, was.c_str());
}

}  // namespace
}  // namespace celfx

#include "io/number_text.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace boresight {
namespace {

double ParsedOrNan(const std::string& text) {
  double value = 0.0;
  std::string reason;
  return ParseFiniteDouble(text, &value, &reason) ? value : std::nan("");
}

std::string ReasonFor(const std::string& text) {
  double value = 0.0;
  std::string reason;
  EXPECT_FALSE(ParseFiniteDouble(text, &value, &reason)) << text;
  return reason;
}

TEST(ParseFiniteDouble, AcceptsPlainDecimalAndScientific) {
  EXPECT_EQ(ParsedOrNan("1.5"), 1.5);
  EXPECT_EQ(ParsedOrNan("-2"), -2.0);
  EXPECT_EQ(ParsedOrNan("+3.25"), 3.25);
  EXPECT_EQ(ParsedOrNan("1e-3"), 0.001);
  EXPECT_EQ(ParsedOrNan("2.5E+2"), 250.0);
  EXPECT_EQ(ParsedOrNan(".5"), 0.5);
  EXPECT_EQ(ParsedOrNan("5."), 5.0);
  EXPECT_EQ(ParsedOrNan("0.1"), 0.1);
}

TEST(ParseFiniteDouble, RejectsTextThatIsNotWhollyANumber) {
  EXPECT_EQ(ReasonFor("abc"), "'abc' is not a number");
  EXPECT_EQ(ReasonFor("1.5x"), "'1.5x' is not a number");
  EXPECT_EQ(ReasonFor(" 1"), "' 1' is not a number");
  EXPECT_EQ(ReasonFor("1 "), "'1 ' is not a number");
  EXPECT_EQ(ReasonFor("1,5"), "'1,5' is not a number");
  EXPECT_EQ(ReasonFor("0x10"), "'0x10' is not a number");
  EXPECT_EQ(ReasonFor("+-1"), "'+-1' is not a number");
  EXPECT_EQ(ReasonFor("++1"), "'++1' is not a number");
  EXPECT_EQ(ReasonFor("-"), "'-' is not a number");
  EXPECT_EQ(ReasonFor(""), "empty, a number is required");
}

TEST(ParseFiniteDouble, RejectsNanAndInfinityInEverySpelling) {
  for (const std::string text : {"nan", "NaN", "-nan", "nan(1)", "inf", "-inf", "+inf", "Infinity",
                                 ".nan", ".NaN", ".inf", "-.Inf", "+.INF"}) {
    EXPECT_EQ(ReasonFor(text), "'" + text + "' is not a finite number");
  }
}

TEST(ParseFiniteDouble, RejectsOutOfRange) {
  EXPECT_EQ(ReasonFor("1e999"), "'1e999' is out of the range of a double");
  EXPECT_EQ(ReasonFor("-1e999"), "'-1e999' is out of the range of a double");
}

TEST(ParseFiniteDouble, LeavesValueUntouchedOnFailure) {
  double value = 7.0;
  std::string reason;
  EXPECT_FALSE(ParseFiniteDouble("x", &value, &reason));
  EXPECT_EQ(value, 7.0);
}

TEST(ParseInt, AcceptsIntegersAndExplainsRejections) {
  int value = 0;
  std::string reason;
  ASSERT_TRUE(ParseInt("42", &value, &reason));
  EXPECT_EQ(value, 42);
  ASSERT_TRUE(ParseInt("+7", &value, &reason));
  EXPECT_EQ(value, 7);
  ASSERT_TRUE(ParseInt("-3", &value, &reason));
  EXPECT_EQ(value, -3);

  EXPECT_FALSE(ParseInt("12.5", &value, &reason));
  EXPECT_EQ(reason, "'12.5' is not an integer");
  EXPECT_FALSE(ParseInt("1e3", &value, &reason));
  EXPECT_EQ(reason, "'1e3' is not an integer");
  EXPECT_FALSE(ParseInt("abc", &value, &reason));
  EXPECT_EQ(reason, "'abc' is not a number");
  EXPECT_FALSE(ParseInt("99999999999", &value, &reason));
  EXPECT_EQ(reason, "'99999999999' is out of the range of an int");
  EXPECT_FALSE(ParseInt("", &value, &reason));
  EXPECT_EQ(reason, "empty, an integer is required");
  EXPECT_EQ(value, -3);
}

TEST(FormatDouble, GivesShortestText) {
  EXPECT_EQ(FormatDouble(0.1), "0.1");
  EXPECT_EQ(FormatDouble(0.0), "0");
  EXPECT_EQ(FormatDouble(-0.0), "-0");
  EXPECT_EQ(FormatDouble(3021.5), "3021.5");
  EXPECT_EQ(FormatDouble(1e22), "1e+22");
  EXPECT_EQ(FormatDouble(-1e-5), "-1e-05");
}

TEST(FormatDouble, RoundTripsEveryFiniteDoubleExactly) {
  const double special[] = {std::numeric_limits<double>::min(),
                            std::numeric_limits<double>::denorm_min(),
                            std::numeric_limits<double>::max(),
                            -std::numeric_limits<double>::max(),
                            std::numeric_limits<double>::epsilon(),
                            1.0 / 3.0,
                            6378137.0 + 1e-9,
                            -0.0};
  for (double x : special) {
    double y = 1.0;
    std::string reason;
    ASSERT_TRUE(ParseFiniteDouble(FormatDouble(x), &y, &reason)) << reason;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(x), std::bit_cast<std::uint64_t>(y)) << FormatDouble(x);
  }
  // Random bit patterns cover every exponent; fixed seed.
  std::mt19937_64 random(20240611);
  int checked = 0;
  while (checked < 20000) {
    const double x = std::bit_cast<double>(random());
    if (!std::isfinite(x)) continue;
    double y = 0.0;
    std::string reason;
    ASSERT_TRUE(ParseFiniteDouble(FormatDouble(x), &y, &reason)) << reason;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(x), std::bit_cast<std::uint64_t>(y)) << FormatDouble(x);
    ++checked;
  }
}

}  // namespace
}  // namespace boresight

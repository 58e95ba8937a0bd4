#include "calib/time/civil_time.h"

#include <cstdint>
#include <stdexcept>

#include <gtest/gtest.h>

namespace boresight {
namespace {

TEST(CivilTimeTest, KnownDayCounts) {
  EXPECT_EQ(DaysFromCivil({1970, 1, 1}), 0);
  EXPECT_EQ(DaysFromCivil({1970, 1, 2}), 1);
  EXPECT_EQ(DaysFromCivil({1969, 12, 31}), -1);
  // GPS epoch: 10 years (2 leap days, 1972 and 1976) + 5 days = 3650 + 2 + 5.
  EXPECT_EQ(DaysFromCivil({1980, 1, 6}), 3657);
  EXPECT_EQ(DaysFromCivil({2000, 3, 1}), 11'017);  // 2000 is a leap year (divisible by 400)
  EXPECT_EQ(DaysFromCivil({2000, 2, 29}), 11'016);
  EXPECT_EQ(DaysFromCivil({2018, 5, 6}), 17'657);  // 1'525'564'800 s / 86'400
  EXPECT_EQ(DaysFromCivil({1600, 1, 1}), -135'140);
}

TEST(CivilTimeTest, LeapYearsAndMonthLengths) {
  EXPECT_TRUE(IsLeapYear(2000));
  EXPECT_TRUE(IsLeapYear(2024));
  EXPECT_FALSE(IsLeapYear(1900));
  EXPECT_FALSE(IsLeapYear(2023));
  EXPECT_EQ(DaysInMonth(2024, 2), 29);
  EXPECT_EQ(DaysInMonth(2100, 2), 28);
  EXPECT_EQ(DaysInMonth(2023, 4), 30);
  EXPECT_EQ(DaysInMonth(2023, 12), 31);
  EXPECT_THROW(DaysInMonth(2023, 13), std::invalid_argument);
}

TEST(CivilTimeTest, DaysRoundTripOverFourCenturies) {
  // Every day from 1800-01-01 to 2200-12-31, checked against a running calendar.
  CivilDate expected{1800, 1, 1};
  for (std::int64_t days = DaysFromCivil({1800, 1, 1}); days <= DaysFromCivil({2200, 12, 31});
       ++days) {
    const CivilDate date = CivilFromDays(days);
    ASSERT_EQ(date.year, expected.year) << days;
    ASSERT_EQ(date.month, expected.month) << days;
    ASSERT_EQ(date.day, expected.day) << days;
    ASSERT_EQ(DaysFromCivil(date), days);
    if (++expected.day > DaysInMonth(expected.year, expected.month)) {
      expected.day = 1;
      if (++expected.month > 12) {
        expected.month = 1;
        ++expected.year;
      }
    }
  }
}

TEST(CivilTimeTest, NanosecondsKnownValuesAndRoundTrip) {
  const CivilDateTime time{2018, 5, 5, 23, 59, 42, 123'456'789};
  const std::int64_t t_ns = NsFromCivil(time);
  EXPECT_EQ(t_ns, (1'525'564'800LL - 18) * kNsPerSecond + 123'456'789);
  const CivilDateTime back = CivilFromNs(t_ns);
  EXPECT_EQ(back.year, 2018);
  EXPECT_EQ(back.month, 5);
  EXPECT_EQ(back.day, 5);
  EXPECT_EQ(back.hour, 23);
  EXPECT_EQ(back.minute, 59);
  EXPECT_EQ(back.second, 42);
  EXPECT_EQ(back.nanosecond, 123'456'789);
  // Before 1970 the fields stay positive (floor semantics): -1 ns is 1969-12-31T23:59:59.999999999.
  const CivilDateTime before = CivilFromNs(-1);
  EXPECT_EQ(before.year, 1969);
  EXPECT_EQ(before.month, 12);
  EXPECT_EQ(before.day, 31);
  EXPECT_EQ(before.hour, 23);
  EXPECT_EQ(before.minute, 59);
  EXPECT_EQ(before.second, 59);
  EXPECT_EQ(before.nanosecond, 999'999'999);
  EXPECT_EQ(NsFromCivil(before), -1);
}

TEST(CivilTimeTest, RejectsInvalidFields) {
  EXPECT_THROW(DaysFromCivil({2023, 2, 29}), std::invalid_argument);
  EXPECT_THROW(DaysFromCivil({2023, 0, 1}), std::invalid_argument);
  EXPECT_THROW(DaysFromCivil({2023, 4, 31}), std::invalid_argument);
  EXPECT_THROW(NsFromCivil({2016, 12, 31, 23, 59, 60, 0}), std::invalid_argument);
  EXPECT_THROW(NsFromCivil({2016, 12, 31, 24, 0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(NsFromCivil({2016, 12, 31, 0, 0, 0, kNsPerSecond}), std::invalid_argument);
  EXPECT_THROW(NsFromCivil({2300, 1, 1, 0, 0, 0, 0}), std::invalid_argument);  // beyond int64 ns
  EXPECT_NO_THROW(NsFromCivil({2261, 1, 1, 0, 0, 0, 0}));
}

}  // namespace
}  // namespace boresight

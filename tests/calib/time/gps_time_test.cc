#include "calib/time/gps_time.h"

#include <cstdint>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "calib/time/civil_time.h"
#include "calib/time/leap_seconds.h"

namespace boresight {
namespace {

std::int64_t Utc(int year, int month, int day, int hour, int minute, int second) {
  return NsFromCivil({year, month, day, hour, minute, second, 0});
}

TEST(LeapSecondsTest, TableStepsAndDates) {
  const auto steps = LeapSecondSteps();
  ASSERT_EQ(steps.size(), 19u);
  EXPECT_EQ(steps.front().gps_minus_utc_s, 0);
  EXPECT_EQ(steps.front().utc_date.year, 1980);
  EXPECT_EQ(steps.back().gps_minus_utc_s, 18);
  EXPECT_EQ(steps.back().utc_date.year, 2017);
  EXPECT_EQ(steps.back().utc_date.month, 1);
  EXPECT_EQ(steps.back().utc_date.day, 1);
  for (size_t i = 1; i < steps.size(); ++i) {
    EXPECT_EQ(steps[i].gps_minus_utc_s, steps[i - 1].gps_minus_utc_s + 1);
    EXPECT_LT(DaysFromCivil(steps[i - 1].utc_date), DaysFromCivil(steps[i].utc_date));
    // Leap seconds are inserted at the end of June or December.
    EXPECT_EQ(steps[i].utc_date.day, 1);
    EXPECT_TRUE(steps[i].utc_date.month == 1 || steps[i].utc_date.month == 7);
  }
}

TEST(LeapSecondsTest, KnownValues) {
  EXPECT_EQ(GpsMinusUtcSeconds(Utc(1980, 1, 6, 0, 0, 0)), 0);
  EXPECT_EQ(GpsMinusUtcSeconds(Utc(1981, 6, 30, 23, 59, 59)), 0);
  EXPECT_EQ(GpsMinusUtcSeconds(Utc(1981, 7, 1, 0, 0, 0)), 1);
  EXPECT_EQ(GpsMinusUtcSeconds(Utc(1999, 1, 1, 0, 0, 0)), 13);
  EXPECT_EQ(GpsMinusUtcSeconds(Utc(2005, 12, 31, 23, 59, 59)), 13);  // the long gap 1999-2006
  EXPECT_EQ(GpsMinusUtcSeconds(Utc(2006, 1, 1, 0, 0, 0)), 14);
  EXPECT_EQ(GpsMinusUtcSeconds(Utc(2016, 12, 31, 23, 59, 59)), 17);
  EXPECT_EQ(GpsMinusUtcSeconds(Utc(2017, 1, 1, 0, 0, 0)), 18);
  EXPECT_EQ(GpsMinusUtcSeconds(Utc(2025, 6, 1, 0, 0, 0)), 18);
  EXPECT_THROW(GpsMinusUtcSeconds(Utc(1980, 1, 5, 23, 59, 59)), std::out_of_range);
}

TEST(GpsTimeTest, Week2000IsMay2018) {
  // GPS week 2000, tow 0 = 2018-05-06T00:00:00 GPS = 2018-05-05T23:59:42 UTC.
  EXPECT_EQ(GpsNsFromWeekTow(2000, 0.0), 2000LL * 604'800 * kNsPerSecond);
  EXPECT_EQ(GpsNsFromWeekTow(2000, 0.0) + kGpsEpochUtcNs, Utc(2018, 5, 6, 0, 0, 0));
  EXPECT_EQ(UtcNsFromGpsWeekTow(2000, 0.0), Utc(2018, 5, 5, 23, 59, 42));
  const GpsWeekTow back = GpsWeekTowFromUtcNs(Utc(2018, 5, 5, 23, 59, 42));
  EXPECT_EQ(back.week, 2000);
  EXPECT_EQ(back.tow_s, 0.0);
}

TEST(GpsTimeTest, EpochAndOtherKnownValues) {
  EXPECT_EQ(kGpsEpochUtcNs, Utc(1980, 1, 6, 0, 0, 0));
  EXPECT_EQ(UtcNsFromGpsWeekTow(0, 0.0), kGpsEpochUtcNs);
  // Week 1024 (the first 10-bit rollover) began 1999-08-22T00:00:00 GPS, 13 s ahead of UTC.
  EXPECT_EQ(UtcNsFromGpsWeekTow(1024, 0.0), Utc(1999, 8, 21, 23, 59, 47));
  // Week 2048 (second rollover) began 2019-04-07T00:00:00 GPS = 2019-04-06T23:59:42 UTC.
  EXPECT_EQ(UtcNsFromGpsWeekTow(2048, 0.0), Utc(2019, 4, 6, 23, 59, 42));
  // Sub-second tow: Wednesday 12:34:56.789 GPS of week 2300.
  const double tow_s = 3 * 86'400.0 + 12 * 3600.0 + 34 * 60.0 + 56.789;
  const std::int64_t t_utc_ns = UtcNsFromGpsWeekTow(2300, tow_s);
  const CivilDateTime utc = CivilFromNs(t_utc_ns);
  EXPECT_EQ(utc.hour, 12);
  EXPECT_EQ(utc.minute, 34);
  EXPECT_EQ(utc.second, 56 - 18);
  EXPECT_EQ(utc.nanosecond, 789'000'000);
  const GpsWeekTow back = GpsWeekTowFromUtcNs(t_utc_ns);
  EXPECT_EQ(back.week, 2300);
  EXPECT_NEAR(back.tow_s, tow_s, 1e-9);
}

TEST(GpsTimeTest, AroundTheLastLeapSecond) {
  // 2016-12-31T23:59:59 UTC = GPS 2017-01-01T00:00:16 (17 s); 2017-01-01T00:00:00 UTC = GPS
  // 00:00:18. The GPS second 00:00:17 in between is the inserted 23:59:60 and maps to 00:00:00.
  const std::int64_t gps_0016 = Utc(2017, 1, 1, 0, 0, 16) - kGpsEpochUtcNs;
  const std::int64_t gps_0017 = gps_0016 + kNsPerSecond;
  const std::int64_t gps_0018 = gps_0017 + kNsPerSecond;
  EXPECT_EQ(UtcNsFromGpsNs(gps_0016), Utc(2016, 12, 31, 23, 59, 59));
  EXPECT_EQ(UtcNsFromGpsNs(gps_0017), Utc(2017, 1, 1, 0, 0, 0));
  EXPECT_EQ(UtcNsFromGpsNs(gps_0018), Utc(2017, 1, 1, 0, 0, 0));
  EXPECT_EQ(GpsMinusUtcSecondsAtGpsTime(gps_0017), 17);
  EXPECT_EQ(GpsMinusUtcSecondsAtGpsTime(gps_0018), 18);
  EXPECT_EQ(GpsNsFromUtcNs(Utc(2016, 12, 31, 23, 59, 59)), gps_0016);
  EXPECT_EQ(GpsNsFromUtcNs(Utc(2017, 1, 1, 0, 0, 0)), gps_0018);
}

TEST(GpsTimeTest, RoundTripsAcrossTheTable) {
  // Every 9.7 days from 1980 to 2030: UTC -> GPS -> UTC is exact.
  for (std::int64_t t_utc_ns = kGpsEpochUtcNs; t_utc_ns < Utc(2030, 1, 1, 0, 0, 0);
       t_utc_ns += 838'080LL * kNsPerSecond + 123'456'789) {
    const GpsWeekTow week_tow = GpsWeekTowFromUtcNs(t_utc_ns);
    ASSERT_TRUE(IsValidGpsWeekTow(week_tow.week, week_tow.tow_s));
    ASSERT_EQ(UtcNsFromGpsNs(GpsNsFromUtcNs(t_utc_ns)), t_utc_ns);
    ASSERT_EQ(UtcNsFromGpsWeekTow(week_tow.week, week_tow.tow_s), t_utc_ns);
  }
}

TEST(GpsTimeTest, RejectsInvalidInput) {
  EXPECT_THROW(GpsNsFromWeekTow(-1, 0.0), std::invalid_argument);
  EXPECT_THROW(GpsNsFromWeekTow(2000, 604'800.0), std::invalid_argument);
  EXPECT_THROW(GpsNsFromWeekTow(2000, -0.001), std::invalid_argument);
  EXPECT_THROW(GpsNsFromWeekTow(2000, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  EXPECT_THROW(WeekTowFromGpsNs(-1), std::out_of_range);
  EXPECT_THROW(UtcNsFromGpsNs(-1), std::out_of_range);
  EXPECT_FALSE(IsValidGpsWeekTow(2000, 604'800.0));
  EXPECT_TRUE(IsValidGpsWeekTow(2000, 604'799.999));
}

}  // namespace
}  // namespace boresight

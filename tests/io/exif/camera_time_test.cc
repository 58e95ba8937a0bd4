#include "io/exif/camera_time.h"

#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "calib/time/civil_time.h"

namespace boresight {
namespace {

// Reference values: Python's calendar.timegm on the same civil times.
TEST(CivilDateTime, NsFromCivilMatchKnownValues) {
  EXPECT_EQ(NsFromCivil({1970, 1, 1, 0, 0, 0}), 0);
  EXPECT_EQ(NsFromCivil({2016, 9, 28, 18, 18, 5}), 1475086685 * kNsPerSecond);
  EXPECT_EQ(NsFromCivil({2001, 8, 1, 12, 57, 23}), 996670643 * kNsPerSecond);
  EXPECT_EQ(NsFromCivil({2000, 2, 29, 0, 0, 0}), 951782400 * kNsPerSecond);
  EXPECT_EQ(NsFromCivil({1969, 12, 31, 23, 59, 59}), -1 * kNsPerSecond);
  EXPECT_EQ(DaysFromCivil({1, 1, 1}), -719162);
}

TEST(CivilDateTime, RoundTripsOverFourCenturies) {
  std::mt19937_64 random(7);
  std::uniform_int_distribution<std::int64_t> seconds(
      NsFromCivil({1800, 1, 1, 0, 0, 0}) / kNsPerSecond,
      NsFromCivil({2200, 12, 31, 23, 59, 59}) / kNsPerSecond);
  for (int i = 0; i < 20000; ++i) {
    const std::int64_t t = seconds(random);
    const CivilDateTime civil = CivilFromNs(t * kNsPerSecond);
    ASSERT_EQ(CivilDateTimeProblem(civil), "") << t;
    ASSERT_EQ(NsFromCivil(civil), t * kNsPerSecond);
  }
}

TEST(CivilDateTime, ProblemsNameTheBadField) {
  EXPECT_EQ(CivilDateTimeProblem({2023, 2, 29, 0, 0, 0}), "day 29 is not a day of month 2 of 2023");
  EXPECT_EQ(CivilDateTimeProblem({2024, 2, 29, 0, 0, 0}), "");
  EXPECT_EQ(CivilDateTimeProblem({1900, 2, 29, 0, 0, 0}), "day 29 is not a day of month 2 of 1900");
  EXPECT_EQ(CivilDateTimeProblem({0, 1, 1, 0, 0, 0}), "year 0 is not 1..9999");
  EXPECT_EQ(CivilDateTimeProblem({2020, 13, 1, 0, 0, 0}), "month 13 is not 1..12");
  EXPECT_EQ(CivilDateTimeProblem({2020, 1, 1, 24, 0, 0}), "hour 24 is not 0..23");
  EXPECT_EQ(CivilDateTimeProblem({2020, 1, 1, 0, 60, 0}), "minute 60 is not 0..59");
  EXPECT_EQ(CivilDateTimeProblem({2020, 1, 1, 0, 0, 60}), "second 60 is not 0..59");
  EXPECT_EQ(CivilDateTimeProblem({2020, 1, 1, 0, 0, 0, 1'000'000'000}),
            "nanosecond 1000000000 is not 0..999999999");
  EXPECT_EQ(CivilDateTimeProblem({2020, 1, 1, 0, 0, 0, -1}), "nanosecond -1 is not 0..999999999");
}

TEST(CivilDateTime, EqualityComparesEveryField) {
  const CivilDateTime time{2016, 9, 28, 18, 18, 5, 0};
  EXPECT_TRUE(time == (CivilDateTime{2016, 9, 28, 18, 18, 5, 0}));
  EXPECT_FALSE(time == (CivilDateTime{2016, 9, 28, 18, 18, 5, 1}));
  EXPECT_FALSE(time == (CivilDateTime{2016, 9, 28, 18, 18, 6, 0}));
  EXPECT_FALSE(time == (CivilDateTime{2017, 9, 28, 18, 18, 5, 0}));
  EXPECT_TRUE(time != (CivilDateTime{2016, 9, 28, 18, 19, 5, 0}));
}

TEST(ExifTimeText, ParsesDateTimeSubSecondsAndOffset) {
  CivilDateTime time;
  std::string reason;
  ASSERT_TRUE(ParseExifDateTime("2016:09:28 18:18:05", &time, &reason)) << reason;
  EXPECT_EQ(time, (CivilDateTime{2016, 9, 28, 18, 18, 5}));
  std::int64_t fraction_ns = 0;
  ASSERT_TRUE(ParseExifSubSeconds("813", &fraction_ns, &reason));
  EXPECT_EQ(fraction_ns, 813'000'000);
  ASSERT_TRUE(ParseExifSubSeconds("5", &fraction_ns, &reason));
  EXPECT_EQ(fraction_ns, 500'000'000);
  ASSERT_TRUE(ParseExifSubSeconds("00", &fraction_ns, &reason));
  EXPECT_EQ(fraction_ns, 0);
  ASSERT_TRUE(ParseExifSubSeconds("123456789", &fraction_ns, &reason));
  EXPECT_EQ(fraction_ns, 123'456'789);
  int offset_s = 0;
  ASSERT_TRUE(ParseExifUtcOffset("+02:00", &offset_s, &reason));
  EXPECT_EQ(offset_s, 7200);
  ASSERT_TRUE(ParseExifUtcOffset("-09:30", &offset_s, &reason));
  EXPECT_EQ(offset_s, -34200);
  ASSERT_TRUE(ParseExifUtcOffset("+14:00", &offset_s, &reason));
  EXPECT_EQ(offset_s, 50400);
}

TEST(ExifTimeText, RejectsMalformedText) {
  CivilDateTime time;
  std::int64_t fraction_ns = 0;
  int offset_s = 0;
  std::string reason;
  EXPECT_FALSE(ParseExifDateTime("2016:9:28 18:18:05", &time, &reason));
  EXPECT_EQ(reason, "'2016:9:28 18:18:05' is not YYYY:MM:DD HH:MM:SS");
  EXPECT_FALSE(ParseExifDateTime("2016-09-28 18:18:05", &time, &reason));
  EXPECT_FALSE(ParseExifDateTime("    :  :     :  :  ", &time, &reason));
  EXPECT_FALSE(ParseExifDateTime("0000:00:00 00:00:00", &time, &reason));
  EXPECT_EQ(reason, "'0000:00:00 00:00:00' is not a valid date and time: year 0 is not 1..9999");
  EXPECT_FALSE(ParseExifSubSeconds("", &fraction_ns, &reason));
  EXPECT_FALSE(ParseExifSubSeconds("8a", &fraction_ns, &reason));
  EXPECT_EQ(reason, "'8a' is not 1 to 9 digits of a fraction of a second");
  EXPECT_FALSE(ParseExifSubSeconds("1234567890", &fraction_ns, &reason));
  EXPECT_FALSE(ParseExifUtcOffset("+2:00", &offset_s, &reason));
  EXPECT_FALSE(ParseExifUtcOffset("02:00", &offset_s, &reason));
  EXPECT_FALSE(ParseExifUtcOffset("+14:30", &offset_s, &reason));
  EXPECT_EQ(reason, "'+14:30' is not an offset within -14:00..+14:00");
  EXPECT_FALSE(ParseExifUtcOffset("+01:60", &offset_s, &reason));
}

TEST(CameraTime, CountsNanosecondsAndSecondsOfTheCameraClock) {
  const CameraTime time{{2016, 9, 28, 18, 18, 5}, 813'000'000};
  EXPECT_EQ(time.t_cam_ns(), 1475086685'813'000'000);
  EXPECT_DOUBLE_EQ(time.t_cam_s(), 1475086685.813);
  EXPECT_EQ(CameraTime::FromTCamNs(time.t_cam_ns()), time);
  const CameraTime before_1970 = CameraTime::FromTCamNs(-1);
  EXPECT_EQ(before_1970.local, (CivilDateTime{1969, 12, 31, 23, 59, 59}));
  EXPECT_EQ(before_1970.fraction_ns, 999'999'999);
  EXPECT_EQ(before_1970.local.nanosecond, 0);
}

TEST(CameraTime, SecondsCoverEveryCameraYearButNanosecondsOnlyTheInt64Range) {
  // 0001-01-01 is 719162 days before 1970: countable in seconds, not in int64 nanoseconds.
  const CameraTime year_one{{1, 1, 1, 0, 0, 0}, 500'000'000};
  EXPECT_DOUBLE_EQ(year_one.t_cam_s(), -719162.0 * 86400.0 + 0.5);
  EXPECT_THROW((void)year_one.t_cam_ns(), std::invalid_argument);
  EXPECT_THROW((void)FormatIsoCameraTime(year_one), std::invalid_argument);
  const CameraTime invalid{{2023, 2, 29, 0, 0, 0}, 0};
  EXPECT_THROW((void)invalid.t_cam_s(), std::invalid_argument);
  EXPECT_THROW((void)invalid.t_cam_ns(), std::invalid_argument);
}

TEST(IsoCameraTime, ParsesAndFormats) {
  CameraTime time;
  std::string reason;
  ASSERT_TRUE(ParseIsoCameraTime("2016-09-28T18:18:05.813000", &time, &reason)) << reason;
  EXPECT_EQ(time, (CameraTime{{2016, 9, 28, 18, 18, 5}, 813'000'000}));
  EXPECT_EQ(FormatIsoCameraTime(time), "2016-09-28T18:18:05.813000");
  EXPECT_EQ(FormatIsoCameraTime(time, 0), "2016-09-28T18:18:06");
  EXPECT_EQ(FormatIsoCameraTime(time, 2), "2016-09-28T18:18:05.81");
  EXPECT_EQ(FormatIsoCameraTime(time, 9), "2016-09-28T18:18:05.813000000");
  ASSERT_TRUE(ParseIsoCameraTime("2016-09-28T18:18:05", &time, &reason));
  EXPECT_EQ(time.fraction_ns, 0);
  ASSERT_TRUE(ParseIsoCameraTime("2016-09-28T18:18:05.5", &time, &reason));
  EXPECT_EQ(time.fraction_ns, 500'000'000);
  // Rounding to the microsecond carries into the next day.
  const CameraTime late{{2023, 12, 31, 23, 59, 59}, 999'999'700};
  EXPECT_EQ(FormatIsoCameraTime(late), "2024-01-01T00:00:00.000000");
  EXPECT_THROW(FormatIsoCameraTime(late, 10), std::invalid_argument);
}

TEST(IsoCameraTime, RejectsOtherShapes) {
  CameraTime time;
  std::string reason;
  EXPECT_FALSE(ParseIsoCameraTime("2016-09-28 18:18:05.813", &time, &reason));
  EXPECT_EQ(reason,
            "'2016-09-28 18:18:05.813' is not YYYY-MM-DDTHH:MM:SS[.fraction of 1 to 9 digits]");
  EXPECT_FALSE(ParseIsoCameraTime("2016-09-28T18:18:05.", &time, &reason));
  EXPECT_FALSE(ParseIsoCameraTime("2016-09-28T18:18:05Z", &time, &reason));
  EXPECT_FALSE(ParseIsoCameraTime("2016-09-28T18:18:05.1234567890", &time, &reason));
  EXPECT_FALSE(ParseIsoCameraTime("2016-02-30T18:18:05", &time, &reason));
  EXPECT_EQ(reason,
            "'2016-02-30T18:18:05' is not a valid date and time: day 30 is not a day of month 2 "
            "of 2016");
}

TEST(IsoCameraTime, RoundTripsEveryMicrosecondTime) {
  std::mt19937_64 random(11);
  std::uniform_int_distribution<std::int64_t> micros(0, 4'102'444'800'000'000);  // up to 2100
  for (int i = 0; i < 5000; ++i) {
    const CameraTime time = CameraTime::FromTCamNs(micros(random) * 1000);
    CameraTime parsed;
    std::string reason;
    ASSERT_TRUE(ParseIsoCameraTime(FormatIsoCameraTime(time), &parsed, &reason)) << reason;
    ASSERT_EQ(parsed, time);
  }
}

}  // namespace
}  // namespace boresight

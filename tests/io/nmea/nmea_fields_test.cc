#include "io/nmea/nmea_fields.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "calib/time/civil_time.h"

namespace boresight {
namespace {

NmeaSentence Frame(const std::string& body) {
  NmeaSentence sentence;
  EXPECT_EQ(FrameNmeaSentence(WithNmeaChecksum(body), &sentence), NmeaFrameStatus::kOk) << body;
  return sentence;
}

// Expects `call` to throw an NmeaFieldError about `field`.
template <typename Call>
void ExpectFieldError(Call call, int field) {
  try {
    call();
    ADD_FAILURE() << "nothing thrown";
  } catch (const NmeaFieldError& error) {
    EXPECT_EQ(error.field(), field) << error.what();
  }
}

TEST(NmeaFieldsTest, CivilDaysKnownValuesAndRoundTrip) {
  EXPECT_EQ(DaysFromCivil({1970, 1, 1}), 0);
  EXPECT_EQ(DaysFromCivil({2000, 3, 1}), 11017);
  EXPECT_EQ(DaysFromCivil({1969, 12, 31}), -1);
  for (std::int64_t days = -800; days < 40000; days += 37) {
    const CivilDate date = CivilFromDays(days);
    EXPECT_EQ(DaysFromCivil(date), days);
  }
  const CivilDate leap = CivilFromDays(DaysFromCivil({2016, 2, 29}));
  EXPECT_EQ(leap.year, 2016);
  EXPECT_EQ(leap.month, 2);
  EXPECT_EQ(leap.day, 29);
}

TEST(NmeaFieldsTest, UtcStampOfKnownDate) {
  // 2014-02-19T20:41:32.1Z = 1392842492.1 s POSIX.
  const UtcStamp stamp = UtcStampFromDate({2014, 2, 19}, 20 * 3600 + 41 * 60 + 32.1);
  EXPECT_TRUE(stamp.has_date);
  EXPECT_EQ(stamp.t_utc_ns, 1'392'842'492'100'000'000);
}

TEST(NmeaFieldsTest, TimeOfDay) {
  double time_s = 0.0;
  ASSERT_TRUE(TimeOfDayField(Frame("GPGGA,204132.10"), 1, &time_s));
  EXPECT_DOUBLE_EQ(time_s, 20 * 3600 + 41 * 60 + 32.1);
  ASSERT_TRUE(TimeOfDayField(Frame("GPGGA,094736"), 1, &time_s));
  EXPECT_DOUBLE_EQ(time_s, 9 * 3600 + 47 * 60 + 36);
  EXPECT_FALSE(TimeOfDayField(Frame("GPGGA,"), 1, &time_s));
  ExpectFieldError(
      [] {
        double t;
        TimeOfDayField(Frame("GPGGA,246000"), 1, &t);
      },
      1);
  ExpectFieldError(
      [] {
        double t;
        TimeOfDayField(Frame("GPGGA,12:00:00"), 1, &t);
      },
      1);
  ExpectFieldError(
      [] {
        double t;
        TimeOfDayField(Frame("GPGGA,1200"), 1, &t);
      },
      1);
}

TEST(NmeaFieldsTest, DdmmyyCentury) {
  CivilDate date;
  ASSERT_TRUE(DdmmyyField(Frame("GPXXX,190214"), 1, &date));
  EXPECT_EQ(date.year, 2014);
  EXPECT_EQ(date.month, 2);
  EXPECT_EQ(date.day, 19);
  ASSERT_TRUE(DdmmyyField(Frame("GPXXX,311299"), 1, &date));
  EXPECT_EQ(date.year, 1999);
  EXPECT_FALSE(DdmmyyField(Frame("GPXXX,"), 1, &date));
  ExpectFieldError(
      [] {
        CivilDate d;
        DdmmyyField(Frame("GPXXX,300215"), 1, &d);
      },
      1);
  ExpectFieldError(
      [] {
        CivilDate d;
        DdmmyyField(Frame("GPXXX,1902"), 1, &d);
      },
      1);
}

TEST(NmeaFieldsTest, LatitudeLongitudeKnownValues) {
  const NmeaSentence sentence = Frame("GPXXX,4205.733476,N,08802.041110,W");
  EXPECT_NEAR(LatitudeField(sentence, 1), 42.0 + 5.733476 / 60.0, 1e-12);
  EXPECT_NEAR(LongitudeField(sentence, 3), -(88.0 + 2.041110 / 60.0), 1e-12);
  const NmeaSentence south = Frame("GPXXX,3351.5,S,15112.25,E");
  EXPECT_NEAR(LatitudeField(south, 1), -(33.0 + 51.5 / 60.0), 1e-12);
  EXPECT_NEAR(LongitudeField(south, 3), 151.0 + 12.25 / 60.0, 1e-12);
  EXPECT_TRUE(std::isnan(LatitudeField(Frame("GPXXX,,,,"), 1)));
  EXPECT_TRUE(std::isnan(LongitudeField(Frame("GPXXX,,,,"), 3)));
}

TEST(NmeaFieldsTest, LatitudeLongitudeErrorsNameTheField) {
  ExpectFieldError([] { LatitudeField(Frame("GPXXX,4205.73,X"), 1); }, 2);
  ExpectFieldError([] { LatitudeField(Frame("GPXXX,4265.73,N"), 1); }, 1);  // minutes >= 60
  ExpectFieldError([] { LatitudeField(Frame("GPXXX,9105.73,N"), 1); }, 1);  // > 90 deg
  ExpectFieldError([] { LatitudeField(Frame("GPXXX,,N"), 1); }, 1);         // value missing
  ExpectFieldError([] { LatitudeField(Frame("GPXXX,42a5.73,N"), 1); }, 1);
  ExpectFieldError([] { LongitudeField(Frame("GPXXX,18105.0,E"), 1); }, 1);  // > 180 deg
}

TEST(NmeaFieldsTest, OptionalNumbers) {
  const NmeaSentence sentence = Frame("GPXXX,,1.5,abc,7,-2");
  EXPECT_TRUE(std::isnan(OptionalDouble(sentence, 1)));
  EXPECT_DOUBLE_EQ(OptionalDouble(sentence, 2), 1.5);
  ExpectFieldError([&] { OptionalDouble(sentence, 3); }, 3);
  ExpectFieldError([&] { RequiredDouble(sentence, 1); }, 1);
  EXPECT_EQ(OptionalInt(sentence, 1), -1);
  EXPECT_EQ(OptionalInt(sentence, 4), 7);
  ExpectFieldError([&] { OptionalInt(sentence, 5); }, 5);
  EXPECT_EQ(LetterField(Frame("GPXXX,A,,AB"), 1), 'A');
  EXPECT_EQ(LetterField(Frame("GPXXX,A,,AB"), 2), 0);
  ExpectFieldError([] { LetterField(Frame("GPXXX,A,,AB"), 3); }, 3);
}

}  // namespace
}  // namespace boresight

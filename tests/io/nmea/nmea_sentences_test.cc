#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "calib/geometry/angles.h"
#include "calib/time/civil_time.h"
#include "io/nmea/nmea_attitude_sentences.h"
#include "io/nmea/nmea_fields.h"
#include "io/nmea/nmea_position_sentences.h"

namespace boresight {
namespace {

NmeaSentence Frame(const std::string& text) {
  NmeaSentence sentence;
  EXPECT_EQ(FrameNmeaSentence(text, &sentence), NmeaFrameStatus::kOk) << text;
  return sentence;
}

NmeaSentence FrameBody(const std::string& body) { return Frame(WithNmeaChecksum(body)); }

template <typename Call>
void ExpectFieldError(Call call, int field) {
  try {
    call();
    ADD_FAILURE() << "nothing thrown";
  } catch (const NmeaFieldError& error) {
    EXPECT_EQ(error.field(), field) << error.what();
  }
}

TEST(NmeaPositionSentencesTest, GgaWithGeoidSeparationGivesEllipsoidalHeight) {
  // bundg_zeus_9.log line 23; gpsd: altMSL -4.000, geoidSep 46.800, altHAE 42.800.
  const GeotaggerFix fix =
      DecodeGga(Frame("$GPGGA,094736,5251.0094,N,00518.8172,E,1,12,0.60,-4,M,46.8,M,,*4B"), 23);
  EXPECT_EQ(fix.line, 23);
  EXPECT_EQ(fix.sentence, "GGA");
  EXPECT_EQ(fix.talker, "GP");
  EXPECT_TRUE(fix.valid);
  EXPECT_TRUE(fix.time.has_time_of_day);
  EXPECT_FALSE(fix.time.has_date);
  EXPECT_DOUBLE_EQ(fix.time.time_of_day_s, 9 * 3600 + 47 * 60 + 36);
  EXPECT_NEAR(fix.lat_deg, 52.850156667, 5e-10);
  EXPECT_NEAR(fix.lon_deg, 5.313620000, 5e-10);
  EXPECT_EQ(fix.gga_quality, 1);
  EXPECT_EQ(fix.num_satellites, 12);
  EXPECT_DOUBLE_EQ(fix.hdop, 0.60);
  EXPECT_DOUBLE_EQ(fix.h_msl_m, -4.0);
  EXPECT_DOUBLE_EQ(fix.geoid_separation_m, 46.8);
  EXPECT_DOUBLE_EQ(fix.h_ellipsoid_m, 42.8);
  EXPECT_TRUE(std::isnan(fix.dgps_age_s));
}

TEST(NmeaPositionSentencesTest, GgaWithoutSeparationHasNoEllipsoidalHeight) {
  // rst39.log: the separation field is empty; the height above the geoid stays known.
  const GeotaggerFix fix = DecodeGga(
      Frame("$GPGGA,204132.10,4205.733715,N,08802.040978,W,2,08,1.0,221.921,M,,,3,0138*15"), 1);
  EXPECT_DOUBLE_EQ(fix.h_msl_m, 221.921);
  EXPECT_TRUE(std::isnan(fix.geoid_separation_m));
  EXPECT_TRUE(std::isnan(fix.h_ellipsoid_m));
  EXPECT_DOUBLE_EQ(fix.dgps_age_s, 3.0);
  EXPECT_EQ(fix.gga_quality, 2);
}

TEST(NmeaPositionSentencesTest, EmptyGgaIsMissingNotAnError) {
  const GeotaggerFix fix = DecodeGga(Frame("$GPGGA,,,,,,0,,,,M,,M,,*66"), 4);
  EXPECT_FALSE(fix.valid);
  EXPECT_FALSE(fix.time.has_time_of_day);
  EXPECT_TRUE(std::isnan(fix.lat_deg));
  EXPECT_EQ(fix.num_satellites, -1);
  EXPECT_TRUE(std::isnan(fix.hdop));
  EXPECT_TRUE(std::isnan(fix.h_msl_m));
}

TEST(NmeaPositionSentencesTest, GgaBadValuesNameTheField) {
  ExpectFieldError([] { DecodeGga(FrameBody("GPGGA,094736,5251.0,N,00518.8,E,1,x"), 1); }, 7);
  ExpectFieldError([] { DecodeGga(FrameBody("GPGGA,094736,5251.0,N,00518.8,E,1,8,1,12,F"), 1); },
                   10);
  ExpectFieldError([] { DecodeGga(FrameBody("GPGGA,094736,5251.0,Q,00518.8,E,1"), 1); }, 3);
}

TEST(NmeaPositionSentencesTest, GgaQualitySevenAndEightAreNoMeasuredFix) {
  EXPECT_FALSE(DecodeGga(FrameBody("GPGGA,094736,5251.0,N,00518.8,E,7,8,1,12,M"), 1).valid);
  EXPECT_FALSE(DecodeGga(FrameBody("GPGGA,094736,5251.0,N,00518.8,E,8,8,1,12,M"), 1).valid);
  EXPECT_TRUE(DecodeGga(FrameBody("GPGGA,094736,5251.0,N,00518.8,E,6,8,1,12,M"), 1).valid);
  EXPECT_TRUE(DecodeGga(FrameBody("GNGGA,094736,5251.0,N,00518.8,E,4,8,1,12,M"), 1).valid);
}

TEST(NmeaPositionSentencesTest, RmcSpeedCourseDateVariation) {
  // rst39.log line 8; gpsd: speed 4.843 m/s, track 21.4040, time 20:41:32.000.
  const GeotaggerFix fix = DecodeRmc(
      Frame("$GPRMC,204132.00,A,4205.733476,N,08802.041110,W,9.415,21.404,190214,,,D*7C"), 8);
  EXPECT_EQ(fix.sentence, "RMC");
  EXPECT_TRUE(fix.valid);
  EXPECT_NEAR(fix.lat_deg, 42.095557933, 5e-10);
  EXPECT_NEAR(fix.lon_deg, -88.034018500, 5e-10);
  EXPECT_NEAR(fix.ground_speed_m_s, 9.415 * 1852.0 / 3600.0, 1e-12);
  EXPECT_NEAR(fix.ground_speed_m_s, 4.843, 5e-4);
  EXPECT_NEAR(fix.course_over_ground_rad, RadFromDeg(21.404), 1e-12);
  EXPECT_TRUE(std::isnan(fix.magnetic_variation_rad));
  EXPECT_EQ(fix.rmc_mode, 'D');
  ASSERT_TRUE(fix.time.has_date);
  EXPECT_EQ(fix.time.t_utc_ns, 1'392'842'492'000'000'000);
  const GeotaggerFix west =
      DecodeRmc(FrameBody("GPRMC,130711.00,A,5012.7908,N,00806.8796,W,0.5,3.0,010611,2.9,W,A"), 1);
  EXPECT_NEAR(west.magnetic_variation_rad, RadFromDeg(-2.9), 1e-12);
}

TEST(NmeaPositionSentencesTest, RmcVoidAndModeN) {
  EXPECT_FALSE(DecodeRmc(FrameBody("GPRMC,130711,V,5012.7908,N,00806.8796,W,,,010611,,"), 1).valid);
  EXPECT_FALSE(
      DecodeRmc(FrameBody("GPRMC,130711,A,5012.7908,N,00806.8796,W,,,010611,,,N"), 1).valid);
  ExpectFieldError([] { DecodeRmc(FrameBody("GPRMC,130711,X,5012.79,N,00806.88,W"), 1); }, 2);
  ExpectFieldError(
      [] { DecodeRmc(FrameBody("GPRMC,130711,A,5012.79,N,00806.88,W,1,2,320611"), 1); }, 9);
}

TEST(NmeaPositionSentencesTest, ZdaDateAndZone) {
  // saab-r4.log: local zone +01:00.
  const GeotaggerZda zda = DecodeZda(Frame("$GPZDA,130711,01,06,2011,01,00*49"), 3);
  ASSERT_TRUE(zda.time.has_date);
  EXPECT_EQ(zda.time.t_utc_ns,
            (DaysFromCivil({2011, 6, 1}) * 86400 + 13 * 3600 + 7 * 60 + 11) * 1'000'000'000LL);
  EXPECT_EQ(zda.local_zone_minutes, 60);
  EXPECT_EQ(DecodeZda(FrameBody("GPZDA,130711,01,06,2011,-03,30"), 1).local_zone_minutes, -210);
  ExpectFieldError([] { DecodeZda(FrameBody("GPZDA,130711,31,06,2011,00,00"), 1); }, 2);
  ExpectFieldError([] { DecodeZda(FrameBody("GPZDA,130711,01,,2011,00,00"), 1); }, 2);
  // A real date whose day int64 nanoseconds since 1970 cannot count.
  ExpectFieldError([] { DecodeZda(FrameBody("GPZDA,130711,01,06,9999,00,00"), 1); }, 2);
}

TEST(NmeaPositionSentencesTest, Gsa) {
  const GeotaggerDop dop =
      DecodeGsa(Frame("$GPGSA,A,3,07,08,10,16,20,21,26,27,29,76,75,70,1.10,0.60,0.90*0B"), 2);
  EXPECT_EQ(dop.fix_dimension, 3);
  EXPECT_EQ(dop.satellite_ids.size(), 12u);
  EXPECT_EQ(dop.satellite_ids.front(), 7);
  EXPECT_DOUBLE_EQ(dop.pdop, 1.10);
  EXPECT_DOUBLE_EQ(dop.hdop, 0.60);
  EXPECT_DOUBLE_EQ(dop.vdop, 0.90);
  const GeotaggerDop sparse = DecodeGsa(FrameBody("GPGSA,A,1,,,,,,,,,,,,,,,"), 2);
  EXPECT_EQ(sparse.fix_dimension, 1);
  EXPECT_TRUE(sparse.satellite_ids.empty());
  EXPECT_TRUE(std::isnan(sparse.pdop));
  ExpectFieldError([] { DecodeGsa(FrameBody("GPGSA,A,4"), 1); }, 2);
}

TEST(NmeaAttitudeSentencesTest, PtnthprAnglesAndStatuses) {
  // The Solmeta GMAX example group.
  const GeotaggerAttitude attitude =
      DecodePtnthpr(Frame(WithNmeaChecksum("PTNTHPR,85.2,N,19.5,N,-2.6,N")), 5);
  EXPECT_EQ(attitude.sentence, "PTNTHPR");
  EXPECT_EQ(attitude.line, 5);
  EXPECT_NEAR(attitude.heading_rad, RadFromDeg(85.2), 1e-12);
  EXPECT_NEAR(attitude.pitch_rad, RadFromDeg(19.5), 1e-12);
  EXPECT_NEAR(attitude.roll_rad, RadFromDeg(-2.6), 1e-12);
  EXPECT_EQ(attitude.heading_status, AngleStatus::kNormal);
  EXPECT_EQ(attitude.time_source, TimeSource::kNone);  // set by the epoch rule later
  const GeotaggerAttitude flagged = DecodePtnthpr(FrameBody("PTNTHPR,360.0,C,,,-2.6,P"), 1);
  EXPECT_DOUBLE_EQ(flagged.heading_rad, 0.0);  // 360 wraps to 0
  EXPECT_EQ(flagged.heading_status, AngleStatus::kTuningAnalog);
  EXPECT_TRUE(std::isnan(flagged.pitch_rad));
  EXPECT_EQ(flagged.pitch_status, AngleStatus::kMissing);
  EXPECT_EQ(flagged.roll_status, AngleStatus::kHighAlarm);
  EXPECT_FALSE(IsUsableAngleStatus(flagged.roll_status));
  EXPECT_TRUE(IsUsableAngleStatus(AngleStatus::kLowWarning));
  ExpectFieldError([] { DecodePtnthpr(FrameBody("PTNTHPR,85.2,X,19.5,N,-2.6,N"), 1); }, 2);
  ExpectFieldError([] { DecodePtnthpr(FrameBody("PTNTHPR,385.2,N,19.5,N,-2.6,N"), 1); }, 1);
  ExpectFieldError([] { DecodePtnthpr(FrameBody("PTNTHPR,85.2,N,95,N,-2.6,N"), 1); }, 3);
}

TEST(NmeaAttitudeSentencesTest, PashrAttitudeVariant) {
  // rst39.log line 7.
  const NmeaSentence sentence =
      Frame("$PASHR,204132.000,010.51,T,+00.39,-00.79,-00.84,0.151,0.075,0.555,1,0*03");
  ASSERT_TRUE(IsAttitudePashr(sentence));
  const GeotaggerAttitude attitude = DecodePashr(sentence, 7);
  EXPECT_EQ(attitude.time_source, TimeSource::kOwn);
  EXPECT_DOUBLE_EQ(attitude.time.time_of_day_s, 20 * 3600 + 41 * 60 + 32.0);
  EXPECT_NEAR(attitude.heading_rad, RadFromDeg(10.51), 1e-12);
  EXPECT_TRUE(attitude.heading_is_true);
  EXPECT_NEAR(attitude.roll_rad, RadFromDeg(0.39), 1e-12);
  EXPECT_NEAR(attitude.pitch_rad, RadFromDeg(-0.79), 1e-12);
  EXPECT_DOUBLE_EQ(attitude.heave_m, -0.84);
  EXPECT_NEAR(attitude.roll_sigma_rad, RadFromDeg(0.151), 1e-12);
  EXPECT_NEAR(attitude.pitch_sigma_rad, RadFromDeg(0.075), 1e-12);
  EXPECT_NEAR(attitude.heading_sigma_rad, RadFromDeg(0.555), 1e-12);
  EXPECT_EQ(attitude.aiding_status, 1);
  EXPECT_EQ(attitude.imu_status, 0);
}

TEST(NmeaAttitudeSentencesTest, OtherPashrFamilyIsRecognised) {
  EXPECT_FALSE(IsAttitudePashr(FrameBody("PASHR,POS,0,5,204132.00,4205.73,N,08802.04,W")));
  EXPECT_FALSE(IsAttitudePashr(FrameBody("PASHR,ATT,380000.0,10.5,0.3,-0.8,0.001,0.002,0")));
  EXPECT_FALSE(IsAttitudePashr(FrameBody("PASHR,")));
}

TEST(NmeaAttitudeSentencesTest, HeadingSentences) {
  const GeotaggerAttitude hdt = DecodeHdt(Frame("$GPHDT,274.07,T*03"), 1);
  EXPECT_EQ(hdt.sentence, "HDT");
  EXPECT_NEAR(hdt.heading_rad, RadFromDeg(274.07), 1e-12);
  EXPECT_TRUE(hdt.heading_is_true);
  EXPECT_TRUE(std::isnan(hdt.pitch_rad));
  EXPECT_TRUE(std::isnan(DecodeHdt(Frame("$GPHDT,,T*1B"), 1).heading_rad));
  const GeotaggerAttitude hdm = DecodeHdm(FrameBody("HCHDM,12.5,M"), 1);
  EXPECT_FALSE(hdm.heading_is_true);
  EXPECT_NEAR(hdm.heading_rad, RadFromDeg(12.5), 1e-12);
  ExpectFieldError([] { DecodeHdm(FrameBody("HCHDM,12.5,T"), 1); }, 2);
  // bundg_zeus_9.log: magnetic sensor heading 229.8, variation 1.3 E.
  const GeotaggerAttitude hdg = DecodeHdg(Frame("$SDHDG,229.8,,,1.3,E*36"), 1);
  EXPECT_NEAR(hdg.heading_rad, RadFromDeg(229.8), 1e-12);
  EXPECT_FALSE(hdg.heading_is_true);
  EXPECT_TRUE(std::isnan(hdg.deviation_rad));
  EXPECT_NEAR(hdg.variation_rad, RadFromDeg(1.3), 1e-12);
  EXPECT_NEAR(DecodeHdg(FrameBody("HCHDG,10,2,W,1.3,W"), 1).deviation_rad, RadFromDeg(-2), 1e-12);
  ExpectFieldError([] { DecodeHdg(FrameBody("HCHDG,10,2,X,1.3,W"), 1); }, 3);
}

}  // namespace
}  // namespace boresight

#include "io/nmea/geotagger_sensor_log.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "calib/geometry/angles.h"
#include "calib/time/civil_time.h"
#include "io/nmea/nmea_fields.h"
#include "io/nmea/nmea_reader.h"
#include "io/nmea/nmea_sentence.h"

namespace boresight {
namespace {

std::string Line(const std::string& body) { return WithNmeaChecksum(body) + "\n"; }

double PosixSeconds(const CivilDate& date, double time_of_day_s) {
  return static_cast<double>(DaysFromCivil(date)) * 86400.0 + time_of_day_s;
}

TEST(GeotaggerSensorLogTest, SolmetaGroupsBecomeGnssAttitudeAndTriggers) {
  // Two groups whose RMC and GGA differ by one second: the first group's RMC (09:14:44) and the
  // second group's GGA (09:14:44) form one epoch.
  const std::string text =
      Line("GPRMC,091444.00,A,5251.72674,N,00226.30992,W,2.0,90.0,061017,,,D") +
      Line("PTNTHPR,85.2,N,19.5,N,-2.6,N") +
      Line("GPGGA,091443.00,5251.72691,N,00226.31152,W,6,12,0.75,99.5,M,48.7,M,0000,0000") +
      "flash\n" + Line("GPRMC,091445.00,A,5251.72700,N,00226.31000,W,2.0,90.0,061017,,,D") +
      Line("PTNTHPR,86.0,N,19.0,L,-2.0,N") +  // pitch status L (low alarm): not usable
      Line("GPGGA,091444.00,5251.72674,N,00226.30992,W,1,12,0.75,99.0,M,48.7,M,,") +
      Line("GPGGA,091446.00,,,,,0,,,,M,,M,,");  // no fix
  const NmeaReadResult result = ReadNmea(text, "solmeta.log");
  const SensorLog log = SensorLogFromGeotaggerStream(result.stream, result.report.read);
  const CivilDate date{2017, 10, 6};

  ASSERT_EQ(log.gnss.size(), 3u);  // epochs 09:14:44 (RMC + GGA), 09:14:43 (GGA), 09:14:45 (RMC)
  const GnssSample& merged = log.gnss[0];
  EXPECT_DOUBLE_EQ(merged.t_log_s, PosixSeconds(date, 9 * 3600 + 14 * 60 + 44));
  // 2017-10-06 (a Friday) 09:14:44 UTC + 18 s = GPS week 1969, 5 days + 09:15:02 into the week.
  EXPECT_EQ(merged.gps_week, 1969);
  EXPECT_DOUBLE_EQ(merged.gps_tow_s, 5 * 86400 + 9 * 3600 + 15 * 60 + 2);
  EXPECT_EQ(merged.fix_type, 3);  // GGA quality 1
  EXPECT_DOUBLE_EQ(merged.h_msl_m, 99.0);
  EXPECT_DOUBLE_EQ(merged.h_ellipsoid_m, 99.0 + 48.7);
  EXPECT_NEAR(merged.lat_deg, 52.0 + 51.72674 / 60.0, 1e-12);
  EXPECT_NEAR(merged.ground_speed_m_s, 2.0 * 1852.0 / 3600.0, 1e-12);
  EXPECT_NEAR(merged.course_over_ground_rad, RadFromDeg(90.0), 1e-12);
  EXPECT_NEAR(merged.velocity_in_ned_m_s.x(), 0.0, 1e-12);
  EXPECT_NEAR(merged.velocity_in_ned_m_s.y(), 2.0 * 1852.0 / 3600.0, 1e-12);
  EXPECT_TRUE(std::isnan(merged.velocity_in_ned_m_s.z()));
  EXPECT_TRUE(std::isnan(merged.h_sigma_m));

  const GnssSample& gga_only = log.gnss[1];
  EXPECT_EQ(gga_only.fix_type, 2);  // quality 6 (estimated)
  EXPECT_TRUE(std::isnan(gga_only.ground_speed_m_s));
  const GnssSample& rmc_only = log.gnss[2];
  EXPECT_EQ(rmc_only.fix_type, 2);
  EXPECT_TRUE(std::isnan(rmc_only.h_msl_m));
  EXPECT_TRUE(std::isnan(rmc_only.h_ellipsoid_m));

  ASSERT_EQ(log.onboard_attitude.size(), 1u);
  EXPECT_DOUBLE_EQ(log.onboard_attitude[0].t_log_s, PosixSeconds(date, 9 * 3600 + 14 * 60 + 44));
  EXPECT_NEAR(log.onboard_attitude[0].ned_from_imu.yaw_rad, RadFromDeg(85.2), 1e-12);
  EXPECT_NEAR(log.onboard_attitude[0].ned_from_imu.pitch_rad, RadFromDeg(19.5), 1e-12);
  EXPECT_NEAR(log.onboard_attitude[0].ned_from_imu.roll_rad, RadFromDeg(-2.6), 1e-12);

  ASSERT_EQ(log.triggers.size(), 1u);
  EXPECT_EQ(log.triggers[0].source, "flash");
  EXPECT_EQ(log.triggers[0].sequence, 1);
  EXPECT_DOUBLE_EQ(log.triggers[0].t_log_s, PosixSeconds(date, 9 * 3600 + 14 * 60 + 44));

  EXPECT_EQ(log.report.source, "solmeta.log");
  int left_out_warnings = 0;
  for (const std::string& warning : log.report.warnings) {
    left_out_warnings +=
        warning.find("1 GGA/RMC fixes without a valid position") != std::string::npos ||
        warning.find("1 heading-only or flagged attitude") != std::string::npos;
  }
  EXPECT_EQ(left_out_warnings, 2);
}

TEST(GeotaggerSensorLogTest, GnssSamplesCarryGpsWeekAndTimeOfWeek) {
  // 2018-05-05T23:59:42 UTC = 2018-05-06T00:00:00 GPS = week 2000, tow 0 (GPS - UTC = 18 s). The
  // GGA half a second earlier takes the RMC's date and falls at the end of week 1999.
  const std::string text =
      Line("GPGGA,235941.50,5251.72691,N,00226.31152,W,1,12,0.75,99.5,M,48.7,M,,") +
      Line("GPRMC,235942.00,A,5251.72674,N,00226.30992,W,0.0,0.0,050518,,,A");
  const NmeaReadResult result = ReadNmea(text, "week2000.log");
  const SensorLog log = SensorLogFromGeotaggerStream(result.stream, result.report.read);
  ASSERT_EQ(log.gnss.size(), 2u);
  const GnssSample& gga = log.gnss[0];
  const GnssSample& rmc = log.gnss[1];
  EXPECT_EQ(rmc.gps_week, 2000);
  EXPECT_DOUBLE_EQ(rmc.gps_tow_s, 0.0);
  EXPECT_DOUBLE_EQ(rmc.t_log_s, PosixSeconds({2018, 5, 5}, 23 * 3600 + 59 * 60 + 42));
  EXPECT_DOUBLE_EQ(rmc.t_log_s, 1'525'564'782.0);  // t_log_s stays UTC POSIX seconds
  EXPECT_EQ(gga.gps_week, 1999);
  EXPECT_DOUBLE_EQ(gga.gps_tow_s, 604'799.5);
  EXPECT_DOUBLE_EQ(gga.t_log_s, 1'525'564'781.5);
  for (const std::string& warning : log.report.warnings) {
    EXPECT_EQ(warning.find("GPS epoch"), std::string::npos) << warning;
  }
}

TEST(GeotaggerSensorLogTest, SamplesBeforeTheGpsEpochHaveNoGpsTime) {
  // 1980-01-05T23:59:59 UTC is one second before the GPS epoch; 1980-01-06T00:00:00 is week 0.
  const std::string text = Line("GPRMC,235959.00,A,5251.72674,N,00226.30992,W,0.0,0.0,050180,,,A") +
                           Line("GPRMC,000000.00,A,5251.72674,N,00226.30992,W,0.0,0.0,060180,,,A");
  const NmeaReadResult result = ReadNmea(text, "epoch.log");
  const SensorLog log = SensorLogFromGeotaggerStream(result.stream, result.report.read);
  ASSERT_EQ(log.gnss.size(), 2u);
  EXPECT_EQ(log.gnss[0].gps_week, -1);
  EXPECT_DOUBLE_EQ(log.gnss[0].t_log_s, PosixSeconds({1980, 1, 5}, 86399.0));
  EXPECT_EQ(log.gnss[1].gps_week, 0);
  EXPECT_DOUBLE_EQ(log.gnss[1].gps_tow_s, 0.0);
  EXPECT_DOUBLE_EQ(log.gnss[1].t_log_s, 315'964'800.0);
  int warned = 0;
  for (const std::string& warning : log.report.warnings) {
    warned += warning.find("1 gnss samples dated before the GPS epoch") != std::string::npos;
  }
  EXPECT_EQ(warned, 1);
}

TEST(GeotaggerSensorLogTest, RecordsWithoutDateAreLeftOutAndCounted) {
  const std::string text = Line("GPGGA,091443.00,5251.72691,N,00226.31152,W,1,12,0.75,99.5,M,,M,,");
  const NmeaReadResult result = ReadNmea(text, "nodate.log");
  const SensorLog log = SensorLogFromGeotaggerStream(result.stream, result.report.read);
  EXPECT_TRUE(log.gnss.empty());
  bool warned = false;
  for (const std::string& warning : log.report.warnings) {
    warned = warned || warning.find("1 records without a UTC date") != std::string::npos;
  }
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace boresight

// An ArduCopter 3.2 binary log written by hand with that version's message layouts: TimeMS
// instead of TimeUS, GPS with its time of week in TimeMS and the logger clock in T, IMU2 as a
// separate message, ATT in centidegrees, and CAM with GPS time only.
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "dataflash_test_logs.h"
#include "io/dataflash/dataflash_binary_reader.h"
#include "io/dataflash/dataflash_encoder.h"

namespace boresight {
namespace {

using testing::HasWarning;
using testing::kDeg;
using testing::Warnings;

std::vector<std::uint8_t> MakeCopter32Log() {
  std::vector<std::uint8_t> bytes;
  dataflash::DataflashEncoder e(&bytes);
  e.WriteFmtOfFmt();
  e.Define(129, "PARM", "Nf", "Name,Value");
  e.Define(130, "GPS", "BIHBcLLeeEefI",
           "Status,TimeMS,Week,NSats,HDop,Lat,Lng,RelAlt,Alt,Spd,GCrs,VZ,T");
  e.Define(131, "IMU", "IffffffII", "TimeMS,GyrX,GyrY,GyrZ,AccX,AccY,AccZ,ErrG,ErrA");
  e.Define(133, "IMU2", "IffffffII", "TimeMS,GyrX,GyrY,GyrZ,AccX,AccY,AccZ,ErrG,ErrA");
  e.Define(135, "ATT", "IccccCCCC", "TimeMS,DesRoll,Roll,DesPitch,Pitch,DesYaw,Yaw,ErrRP,ErrYaw");
  e.Define(141, "MAG", "Ihhhhhhhhh", "TimeMS,MagX,MagY,MagZ,OfsX,OfsY,OfsZ,MOfsX,MOfsY,MOfsZ");
  e.Define(150, "CAM", "IHLLeeccC", "GPSTime,GPSWeek,Lat,Lng,Alt,RelAlt,Roll,Pitch,Yaw");
  e.Begin(129).Text("CAM_TRIGG_TYPE").Number(1).Finish();
  e.Begin(131)
      .Number(127600)
      .Number(0.01)
      .Number(-0.02)
      .Number(0.03)
      .Number(0.5)
      .Number(-0.25)
      .Number(-9.75)
      .Number(0)
      .Number(0)
      .Finish();
  e.Begin(133)
      .Number(127600)
      .Number(0.011)
      .Number(-0.021)
      .Number(0.031)
      .Number(0.51)
      .Number(-0.26)
      .Number(-9.76)
      .Number(0)
      .Number(0)
      .Finish();
  e.Begin(130)
      .Number(3)
      .Number(130040903)
      .Number(1769)
      .Number(10)
      .Number(1.23)
      .Number(-35.3547178)
      .Number(149.1696673)
      .Number(885.52)
      .Number(870.45)
      .Number(24.56)
      .Number(321.44)
      .Number(2.45)
      .Number(127615)
      .Finish();
  e.Begin(135)
      .Number(127620)
      .Number(0)
      .Number(-4.67)
      .Number(0)
      .Number(0.34)
      .Number(0)
      .Number(211.32)
      .Number(0)
      .Number(0)
      .Finish();
  e.Begin(141)
      .Number(127630)
      .Number(-139)
      .Number(58)
      .Number(-446)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Finish();
  // The photo 0.5 s (GPS time) after the fix; its attitude fields must not be used.
  e.Begin(150)
      .Number(130041403)
      .Number(1769)
      .Number(-35.3547)
      .Number(149.1697)
      .Number(870.45)
      .Number(100)
      .Number(-4.67)
      .Number(0.34)
      .Number(211.32)
      .Finish();
  return bytes;
}

TEST(DataflashOldLayoutTest, Copter32FieldsAreFoundByName) {
  const SensorLog log = ReadDataflashBinary(MakeCopter32Log(), "copter32.bin");
  EXPECT_EQ(log.report.bad_records, 0);
  EXPECT_EQ(log.report.bytes_skipped, 0);

  ASSERT_EQ(log.imu.size(), 2u);
  EXPECT_DOUBLE_EQ(log.imu[0].t_log_s, 127.6);
  EXPECT_EQ(log.imu[0].instance, 0);
  EXPECT_EQ(log.imu[1].instance, 1);  // IMU2
  EXPECT_EQ(log.imu[1].accel_in_imu_m_s2.z(), static_cast<double>(-9.76f));

  ASSERT_EQ(log.gnss.size(), 1u);
  const GnssSample& g = log.gnss[0];
  EXPECT_DOUBLE_EQ(g.t_log_s, 127.615);  // T, the logger clock
  EXPECT_EQ(g.gps_week, 1769);
  EXPECT_DOUBLE_EQ(g.gps_tow_s, 130040.903);  // TimeMS, the GPS time of week
  EXPECT_EQ(g.fix_type, 3);
  EXPECT_EQ(g.num_satellites, 10);
  EXPECT_NEAR(g.hdop, 1.23, 1e-12);
  EXPECT_NEAR(g.lat_deg, -35.3547178, 1e-12);
  EXPECT_NEAR(g.lon_deg, 149.1696673, 1e-12);
  EXPECT_NEAR(g.h_msl_m, 870.45, 1e-9);  // Alt, not RelAlt
  EXPECT_TRUE(std::isnan(g.h_ellipsoid_m));
  EXPECT_TRUE(std::isnan(g.h_sigma_m));
  EXPECT_NEAR(g.ground_speed_m_s, 24.56, 1e-9);  // 'E': cm/s stored
  EXPECT_NEAR(g.course_over_ground_rad, 321.44 * kDeg, 1e-12);
  EXPECT_EQ(g.velocity_in_ned_m_s.z(), static_cast<double>(2.45f));

  ASSERT_EQ(log.onboard_attitude.size(), 1u);
  EXPECT_NEAR(log.onboard_attitude[0].t_log_s, 127.62, 1e-12);
  EXPECT_NEAR(log.onboard_attitude[0].ned_from_imu.roll_rad, -4.67 * kDeg, 1e-12);
  EXPECT_NEAR(log.onboard_attitude[0].ned_from_imu.pitch_rad, 0.34 * kDeg, 1e-12);
  EXPECT_NEAR(log.onboard_attitude[0].ned_from_imu.yaw_rad, 211.32 * kDeg, 1e-12);

  ASSERT_EQ(log.mag.size(), 1u);
  EXPECT_DOUBLE_EQ(log.mag[0].mag_in_imu_gauss.x(), -0.139);
  EXPECT_DOUBLE_EQ(log.mag[0].mag_in_imu_gauss.z(), -0.446);

  // CAM has only GPS time: mapped through the fix, 0.5 s after its logger time.
  ASSERT_EQ(log.triggers.size(), 1u);
  EXPECT_NEAR(log.triggers[0].t_log_s, 128.115, 1e-9);
  EXPECT_EQ(log.triggers[0].source, "CAM");
  EXPECT_EQ(log.triggers[0].sequence, -1);
  EXPECT_TRUE(HasWarning(log.report, "1 CAM/TRIG records carry no logger time"))
      << Warnings(log.report);

  EXPECT_EQ(log.parameters.at("CAM_TRIGG_TYPE"), 1.0);
}

TEST(DataflashOldLayoutTest, CameraWithoutAnyGpsFixCannotBeTimed) {
  std::vector<std::uint8_t> bytes;
  dataflash::DataflashEncoder e(&bytes);
  e.WriteFmtOfFmt();
  e.Define(150, "CAM", "IHLLeeccC", "GPSTime,GPSWeek,Lat,Lng,Alt,RelAlt,Roll,Pitch,Yaw");
  e.Begin(150)
      .Number(1000)
      .Number(1769)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Finish();
  const SensorLog log = ReadDataflashBinary(bytes, "cam.bin");
  EXPECT_TRUE(log.triggers.empty());
  EXPECT_EQ(log.report.bad_records, 1);
  EXPECT_TRUE(HasWarning(log.report, "offset 178: CAM carries only GPS time"))
      << Warnings(log.report);
}

TEST(DataflashOldLayoutTest, KnownMessageWithoutRequiredColumnsIsReportedOnce) {
  std::vector<std::uint8_t> bytes;
  dataflash::DataflashEncoder e(&bytes);
  e.WriteFmtOfFmt();
  e.Define(131, "IMU", "Qfff", "TimeUS,GyrX,GyrY,GyrZ");
  for (int k = 0; k < 3; ++k) {
    e.Begin(131).Number(k * 1000).Number(0).Number(0).Number(0).Finish();
  }
  const SensorLog log = ReadDataflashBinary(bytes, "noacc.bin");
  EXPECT_TRUE(log.imu.empty());
  EXPECT_EQ(log.report.messages_by_name.at("IMU"), 3);
  ASSERT_EQ(log.report.warnings.size(), 1u);
  EXPECT_NE(log.report.warnings[0].find("lacks the column(s) AccX, AccY, AccZ"), std::string::npos)
      << log.report.warnings[0];
}

}  // namespace
}  // namespace boresight

// The text form (.log) and reading files (text and binary, memory-mapped).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dataflash_test_logs.h"
#include "io/dataflash/dataflash_file.h"
#include "io/dataflash/dataflash_text_reader.h"
#include "io/dataflash/dataflash_writer.h"
#include "io/input_error.h"

namespace boresight {
namespace {

using testing::HasWarning;
using testing::kDeg;
using testing::Warnings;

const std::string kSample = std::string(BORESIGHT_TEST_DATA_DIR) + "/dataflash/copter_sample.log";

TEST(DataflashTextTest, SampleFileGivesValuesAndLineNumberedWarnings) {
  const SensorLog log = ReadDataflashFile(kSample);
  const ReadReport& report = log.report;
  EXPECT_EQ(report.source, kSample);
  ASSERT_EQ(log.imu.size(), 3u) << Warnings(report);
  EXPECT_DOUBLE_EQ(log.imu[0].t_log_s, 127.6);
  EXPECT_DOUBLE_EQ(log.imu[0].accel_in_imu_m_s2.z(), -9.75);
  EXPECT_EQ(log.imu[1].instance, 1);
  EXPECT_DOUBLE_EQ(log.imu[2].t_log_s, 127.64);

  ASSERT_EQ(log.gnss.size(), 1u);
  EXPECT_DOUBLE_EQ(log.gnss[0].t_log_s, 127.615);
  EXPECT_DOUBLE_EQ(log.gnss[0].gps_tow_s, 130040.903);
  EXPECT_EQ(log.gnss[0].gps_week, 1769);
  // Printed values are already scaled: degrees, metres, m/s.
  EXPECT_DOUBLE_EQ(log.gnss[0].lat_deg, -35.3547178);
  EXPECT_DOUBLE_EQ(log.gnss[0].h_msl_m, 870.45);
  EXPECT_DOUBLE_EQ(log.gnss[0].ground_speed_m_s, 24.56);
  EXPECT_DOUBLE_EQ(log.gnss[0].hdop, 1.23);

  ASSERT_EQ(log.onboard_attitude.size(), 1u);
  EXPECT_NEAR(log.onboard_attitude[0].ned_from_imu.yaw_rad, 211.32 * kDeg, 1e-12);
  ASSERT_EQ(log.mag.size(), 1u);
  EXPECT_DOUBLE_EQ(log.mag[0].mag_in_imu_gauss.y(), 0.058);  // milligauss printed
  ASSERT_EQ(log.triggers.size(), 1u);
  EXPECT_NEAR(log.triggers[0].t_log_s, 128.115, 1e-9);
  EXPECT_EQ(log.parameters.at("MAG_DEC"), 0.2094);
  EXPECT_EQ(report.messages_by_name.at("MSG"), 1);  // its text holds commas

  EXPECT_EQ(report.bad_records, 2);
  EXPECT_TRUE(HasWarning(report, kSample + ":19: IMU has 5 values, its FMT defines 9"))
      << Warnings(report);
  EXPECT_TRUE(HasWarning(report, kSample + ":20: message CTUN has no FMT definition"))
      << Warnings(report);
  EXPECT_TRUE(HasWarning(report, kSample + ": skipped 1 lines before the first FMT line"))
      << Warnings(report);
  EXPECT_FALSE(report.truncated_tail);
}

TEST(DataflashTextTest, ModernLayoutWithInstancesAndGpa) {
  const std::string text =
      "FMT, 128, 89, FMT, BBnNZ, Type,Length,Name,Format,Columns\r\n"
      "FMT, 130, 54, IMU, QBffffffIIfBBHH, "
      "TimeUS,I,GyrX,GyrY,GyrZ,AccX,AccY,AccZ,EG,EA,T,GH,AH,GHz,AHz\r\n"
      "FMT, 131, 51, GPS, QBBIHBcLLeffffB, "
      "TimeUS,I,Status,GMS,GWk,NSats,HDop,Lat,Lng,Alt,Spd,GCrs,VZ,Yaw,U\r\n"
      "FMT, 132, 39, GPA, QBCCCCfBIHeHH, "
      "TimeUS,I,VDop,HAcc,VAcc,SAcc,YAcc,VV,SMS,Delta,AEl,RTCMFU,RTCMFD\r\n"
      "IMU, 5000000, 1, 0.1, 0.2, 0.3, 0.4, 0.5, -9.8, 0, 0, 31.5, 1, 1, 400, 400\r\n"
      "\r\n"
      "GPS, 5100000, 1, 6, 345600200, 2300, 21, 0.61, 47.3769123, 8.5417456, 408.25, 0.5, 90, "
      "-0.1, 0, 1\r\n"
      "GPA, 5100000, 1, 0.9, 0.02, 0.03, 0.05, 0, 1, 5099, 200, 455.57, 0, 0\r\n"
      "GPA, 5300000, 0, 0.9, 0.02, 0.03, 0.05, 0, 1, 5299, 200, 455.57, 0, 0\r\n"
      "IMU, 5005000, 1, 0.1";
  std::istringstream in(text);
  const SensorLog log = ReadDataflashText(in, "modern.log");
  ASSERT_EQ(log.imu.size(), 1u);
  EXPECT_EQ(log.imu[0].instance, 1);
  EXPECT_DOUBLE_EQ(log.imu[0].t_log_s, 5.0);
  ASSERT_EQ(log.gnss.size(), 1u);
  const GnssSample& g = log.gnss[0];
  EXPECT_EQ(g.instance, 1);
  EXPECT_EQ(g.fix_type, 6);
  EXPECT_DOUBLE_EQ(g.t_log_s, 5.099);  // GPA.SMS, the sample time
  EXPECT_DOUBLE_EQ(g.gps_tow_s, 345600.2);
  EXPECT_DOUBLE_EQ(g.h_sigma_m, 0.02);
  EXPECT_DOUBLE_EQ(g.v_sigma_m, 0.03);
  EXPECT_DOUBLE_EQ(g.h_ellipsoid_m, 455.57);
  EXPECT_NEAR(g.velocity_in_ned_m_s.y(), 0.5, 1e-12);  // course 90 deg: east
  // The second GPA has no GPS of instance 0; the last line is cut.
  EXPECT_EQ(log.report.bad_records, 1);
  EXPECT_TRUE(HasWarning(log.report, "modern.log:9: GPA of instance 0 follows no GPS record"))
      << Warnings(log.report);
  EXPECT_TRUE(log.report.truncated_tail);
  EXPECT_EQ(log.report.truncated_tail_offset, static_cast<std::int64_t>(text.rfind("IMU")));
  EXPECT_TRUE(HasWarning(log.report, "modern.log:10: truncated tail"));
}

TEST(DataflashTextTest, InputWithoutFmtThrows) {
  EXPECT_THROW(ReadDataflashText(std::string_view(""), "empty.log"), InputError);
  EXPECT_THROW(ReadDataflashText(std::string_view("IMU, 1, 2\n"), "nofmt.log"), InputError);
}

TEST(DataflashTextTest, BinaryFileIsMappedAndDecoded) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "boresight_dataflash_test.bin";
  const SensorLog original = testing::MakeSensorLog();
  {
    std::ofstream out(path, std::ios::binary);
    WriteDataflash(original, out);
  }
  const SensorLog read = ReadDataflashFile(path);
  std::filesystem::remove(path);
  EXPECT_EQ(read.report.source, path.string());
  EXPECT_EQ(read.imu.size(), original.imu.size());
  EXPECT_EQ(read.gnss.size(), original.gnss.size());
  EXPECT_TRUE(read.report.warnings.empty()) << Warnings(read.report);
}

TEST(DataflashTextTest, MissingFileThrowsInputError) {
  try {
    ReadDataflashFile("/nonexistent/flight.bin");
    FAIL() << "nothing thrown";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "/nonexistent/flight.bin");
    EXPECT_NE(error.reason().find("no such file"), std::string::npos);
  }
}

}  // namespace
}  // namespace boresight

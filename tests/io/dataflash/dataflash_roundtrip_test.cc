// Write -> read round trips of the DataFlash writer and binary reader, within the quantisation
// of each field (documented in io/dataflash/dataflash_writer.h).
#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dataflash_test_logs.h"
#include "io/dataflash/dataflash_binary_reader.h"
#include "io/dataflash/dataflash_encoder.h"
#include "io/dataflash/dataflash_writer.h"

namespace boresight {
namespace {

using testing::HasWarning;
using testing::kDeg;
using testing::MakeSensorLog;
using testing::Warnings;

double AsFloat(double value) { return static_cast<double>(static_cast<float>(value)); }

TEST(DataflashRoundTripTest, FirstRecordIsTheFmtOfFmt) {
  const std::vector<std::uint8_t> bytes = WriteDataflashBytes(SensorLog());
  ASSERT_GE(bytes.size(), 89u);
  EXPECT_EQ(bytes[0], 0xA3);
  EXPECT_EQ(bytes[1], 0x95);
  EXPECT_EQ(bytes[2], 128);  // FMT
  EXPECT_EQ(bytes[3], 128);  // defines type 128
  EXPECT_EQ(bytes[4], 89);   // of 89 bytes
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(&bytes[5]), 3), "FMT");
  EXPECT_EQ(bytes[8], 0);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(&bytes[9]), 5), "BBnNZ");
  EXPECT_EQ(bytes[89], 0xA3);  // the next record follows at once
}

TEST(DataflashRoundTripTest, EveryFieldSurvivesWithinItsQuantisation) {
  const SensorLog original = MakeSensorLog();
  const std::vector<std::uint8_t> bytes = WriteDataflashBytes(original);
  const SensorLog read = ReadDataflashBinary(bytes, "written.bin");

  const ReadReport& report = read.report;
  EXPECT_EQ(report.source, "written.bin");
  EXPECT_EQ(report.bytes_read, static_cast<std::int64_t>(bytes.size()));
  EXPECT_EQ(report.bytes_skipped, 0);
  EXPECT_EQ(report.bad_records, 0);
  EXPECT_FALSE(report.truncated_tail);
  EXPECT_TRUE(report.warnings.empty()) << Warnings(report);
  EXPECT_EQ(report.messages_by_name.at("IMU"), 800);
  EXPECT_EQ(report.messages_by_name.at("GPS"), 10);
  EXPECT_EQ(report.messages_by_name.at("GPA"), 10);
  EXPECT_EQ(report.messages_by_name.at("MAG"), 100);
  EXPECT_EQ(report.messages_by_name.at("ATT"), 50);
  EXPECT_EQ(report.messages_by_name.at("CAM"), 1);
  EXPECT_EQ(report.messages_by_name.at("TRIG"), 1);
  EXPECT_EQ(report.messages_by_name.at("PARM"), 2);
  EXPECT_EQ(report.messages_by_name.at("FMT"), 12);
  EXPECT_EQ(report.messages_by_name.at("FMTU"), 11);
  std::int64_t total = 0;
  for (const auto& [name, count] : report.messages_by_name) {
    total += count;
  }
  EXPECT_EQ(report.records_read, total);

  // IMU: time to 1 us, values as float32.
  ASSERT_EQ(read.imu.size(), original.imu.size());
  for (std::size_t i = 0; i < original.imu.size(); ++i) {
    const ImuSample& a = original.imu[i];
    const ImuSample& b = read.imu[i];
    EXPECT_NEAR(b.t_log_s, a.t_log_s, 0.5e-6);
    EXPECT_EQ(b.instance, a.instance);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_EQ(b.gyro_in_imu_rad_s[axis], AsFloat(a.gyro_in_imu_rad_s[axis]));
      EXPECT_EQ(b.accel_in_imu_m_s2[axis], AsFloat(a.accel_in_imu_m_s2[axis]));
    }
  }
  // MAG: whole milligauss.
  ASSERT_EQ(read.mag.size(), original.mag.size());
  for (std::size_t i = 0; i < original.mag.size(); ++i) {
    EXPECT_NEAR(read.mag[i].t_log_s, original.mag[i].t_log_s, 0.5e-6);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(read.mag[i].mag_in_imu_gauss[axis], original.mag[i].mag_in_imu_gauss[axis],
                  0.5e-3);
    }
  }
  EXPECT_DOUBLE_EQ(read.mag[0].mag_in_imu_gauss.x(), 0.213);  // 213 mG stored

  // GNSS: t_log_s from GPA.SMS (1 ms), GPS time 1 ms, lat/lon 1e-7 deg, heights and sigmas 1 cm.
  ASSERT_EQ(read.gnss.size(), original.gnss.size());
  for (std::size_t i = 0; i < original.gnss.size(); ++i) {
    const GnssSample& a = original.gnss[i];
    const GnssSample& b = read.gnss[i];
    EXPECT_NEAR(b.t_log_s, a.t_log_s, 0.5e-3);
    EXPECT_EQ(b.gps_week, a.gps_week);
    EXPECT_NEAR(b.gps_tow_s, a.gps_tow_s, 0.5e-3);
    EXPECT_EQ(b.fix_type, 3);
    EXPECT_EQ(b.num_satellites, 14);
    EXPECT_NEAR(b.hdop, a.hdop, 0.005);
    EXPECT_NEAR(b.lat_deg, a.lat_deg, 0.5e-7);
    EXPECT_NEAR(b.lon_deg, a.lon_deg, 0.5e-7);
    EXPECT_NEAR(b.h_msl_m, a.h_msl_m, 0.005);
    if (std::isnan(a.h_ellipsoid_m)) {
      EXPECT_TRUE(std::isnan(b.h_ellipsoid_m));
    } else {
      EXPECT_NEAR(b.h_ellipsoid_m, a.h_ellipsoid_m, 0.005);
    }
    if (std::isnan(a.h_sigma_m)) {
      EXPECT_TRUE(std::isnan(b.h_sigma_m));
    } else {
      EXPECT_NEAR(b.h_sigma_m, a.h_sigma_m, 0.005);
    }
    EXPECT_NEAR(b.v_sigma_m, a.v_sigma_m, 0.005);
    EXPECT_EQ(b.ground_speed_m_s, AsFloat(a.ground_speed_m_s));
    EXPECT_NEAR(b.course_over_ground_rad, a.course_over_ground_rad, 1e-6);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(b.velocity_in_ned_m_s[axis], a.velocity_in_ned_m_s[axis], 1e-6);
    }
  }
  // ATT: float32 degrees.
  ASSERT_EQ(read.onboard_attitude.size(), original.onboard_attitude.size());
  for (std::size_t i = 0; i < original.onboard_attitude.size(); ++i) {
    const YawPitchRoll& a = original.onboard_attitude[i].ned_from_imu;
    const YawPitchRoll& b = read.onboard_attitude[i].ned_from_imu;
    EXPECT_NEAR(b.roll_rad, a.roll_rad, 1e-6);
    EXPECT_NEAR(b.pitch_rad, a.pitch_rad, 1e-6);
    EXPECT_NEAR(b.yaw_rad, a.yaw_rad, 1e-6);
  }
  // Camera events: 1 us, image number, message name.
  ASSERT_EQ(read.triggers.size(), 2u);
  EXPECT_EQ(read.triggers[0].source, "TRIG");
  EXPECT_NEAR(read.triggers[0].t_log_s, 1.5, 0.5e-6);
  EXPECT_EQ(read.triggers[1].source, "CAM");
  EXPECT_NEAR(read.triggers[1].t_log_s, 1.512345, 0.5e-6);
  EXPECT_EQ(read.triggers[1].sequence, 1);
  EXPECT_EQ(read.triggers[1].instance, 1);
  EXPECT_EQ(read.triggers[0].instance, 0);
  // Parameters as float32.
  ASSERT_EQ(read.parameters.size(), 2u);
  EXPECT_EQ(read.parameters.at("INS_ACCOFFS_X"), AsFloat(0.0125));
  EXPECT_EQ(read.parameters.at("CAM_FEEDBACK_PIN"), 54.0);
}

TEST(DataflashRoundTripTest, GnssLatencyMovesTheLoggedTimeNotTheSampleTime) {
  SensorLog original = MakeSensorLog();
  DataflashWriteOptions options;
  options.gnss_latency_s = 0.120;
  const SensorLog read = ReadDataflashBinary(WriteDataflashBytes(original, options), "late.bin");
  ASSERT_EQ(read.gnss.size(), original.gnss.size());
  for (std::size_t i = 0; i < original.gnss.size(); ++i) {
    EXPECT_NEAR(read.gnss[i].t_log_s, original.gnss[i].t_log_s, 0.5e-3);
  }
  EXPECT_TRUE(read.report.warnings.empty()) << Warnings(read.report);
}

TEST(DataflashRoundTripTest, StreamWriterGivesTheSameBytes) {
  const SensorLog original = MakeSensorLog();
  std::ostringstream out(std::ios::binary);
  WriteDataflash(original, out);
  const std::vector<std::uint8_t> bytes = WriteDataflashBytes(original);
  EXPECT_EQ(out.str(), std::string(bytes.begin(), bytes.end()));
}

TEST(DataflashRoundTripTest, WriterRejectsWhatTheFormatCannotHold) {
  SensorLog negative_time;
  negative_time.imu.push_back({-1.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0});
  EXPECT_THROW(WriteDataflashBytes(negative_time), std::invalid_argument);
  SensorLog strong_field;
  strong_field.mag.push_back({1.0, Eigen::Vector3d(40.0, 0.0, 0.0), 0});  // 40 gauss > int16 mG
  EXPECT_THROW(WriteDataflashBytes(strong_field), std::out_of_range);
  SensorLog long_name;
  long_name.parameters["A_PARAMETER_NAME_TOO_LONG"] = 1.0;
  EXPECT_THROW(WriteDataflashBytes(long_name), std::invalid_argument);
}

TEST(DataflashRoundTripTest, RawGyrAccArePreferredAndTimedBySampleUs) {
  std::vector<std::uint8_t> bytes;
  dataflash::DataflashEncoder e(&bytes);
  e.WriteFmtOfFmt();
  e.Define(130, "IMU", "QBffffffIIfBBHH",
           "TimeUS,I,GyrX,GyrY,GyrZ,AccX,AccY,AccZ,EG,EA,T,GH,AH,GHz,AHz");
  e.Define(131, "GYR", "QBQfff", "TimeUS,I,SampleUS,GyrX,GyrY,GyrZ");
  e.Define(132, "ACC", "QBQfff", "TimeUS,I,SampleUS,AccX,AccY,AccZ");
  for (int k = 0; k < 4; ++k) {
    const double logged_us = 2e6 + k * 2500.0;
    const double sample_us = logged_us - 700.0;
    e.Begin(130)
        .Number(logged_us)
        .Number(0)
        .Number(9)
        .Number(9)
        .Number(9)
        .Number(9)
        .Number(9)
        .Number(9)
        .Number(0)
        .Number(0)
        .Number(25)
        .Number(1)
        .Number(1)
        .Number(400)
        .Number(400)
        .Finish();
    e.Begin(131)
        .Number(logged_us)
        .Number(0)
        .Number(sample_us)
        .Number(0.5 * k)
        .Number(0)
        .Number(0)
        .Finish();
    // Accelerometer samples 1250 us after the gyro ones: interpolated at the gyro times.
    e.Begin(132)
        .Number(logged_us)
        .Number(0)
        .Number(sample_us + 1250.0)
        .Number(1.0 * k)
        .Number(0)
        .Number(-9.8)
        .Finish();
  }
  const SensorLog read = ReadDataflashBinary(bytes, "raw.bin");
  // The first gyro sample precedes every accelerometer sample: 3 are built, 1 is not used.
  ASSERT_EQ(read.imu.size(), 3u) << Warnings(read.report);
  EXPECT_NEAR(read.imu[0].t_log_s, 2.0 - 0.0007 + 0.0025, 1e-9);  // gyro k=1, between ACC 0 and 1
  EXPECT_DOUBLE_EQ(read.imu[0].gyro_in_imu_rad_s.x(), 0.5);
  EXPECT_NEAR(read.imu[0].accel_in_imu_m_s2.x(), 0.5, 1e-6);  // halfway between 0 and 1
  EXPECT_EQ(read.report.bad_records, 1);
  EXPECT_TRUE(HasWarning(read.report, "replace 4 IMU records")) << Warnings(read.report);
  EXPECT_TRUE(HasWarning(read.report, "1 GYR samples have no ACC sample")) << Warnings(read.report);

  DataflashReadOptions no_raw;
  no_raw.prefer_raw_imu = false;
  const SensorLog filtered = ReadDataflashBinary(bytes, "raw.bin", no_raw);
  ASSERT_EQ(filtered.imu.size(), 4u);
  EXPECT_DOUBLE_EQ(filtered.imu[0].gyro_in_imu_rad_s.x(), 9.0);
  EXPECT_TRUE(HasWarning(filtered.report, "prefer_raw_imu is off"));
}

TEST(DataflashRoundTripTest, FmtuMultipliersAreCheckedNeverApplied) {
  std::vector<std::uint8_t> bytes;
  dataflash::DataflashEncoder e(&bytes);
  e.WriteFmtOfFmt();
  e.Define(39, "FMTU", "QBNN", "TimeUS,FmtType,UnitIds,MultIds");
  e.Define(38, "MAG", "QBhhh", "TimeUS,I,MagX,MagY,MagZ");
  // MagY claims multiplier B (0.01) where the reader's milligauss scaling gives 0.001.
  e.Begin(39).Number(0).Number(38).Text("s#GGG").Text("F-CBC").Finish();
  e.Begin(38).Number(5e6).Number(0).Number(200).Number(-50).Number(430).Finish();
  const SensorLog read = ReadDataflashBinary(bytes, "mag.bin");
  ASSERT_EQ(read.mag.size(), 1u);
  EXPECT_DOUBLE_EQ(read.mag[0].mag_in_imu_gauss.y(), -0.05);
  ASSERT_EQ(read.report.warnings.size(), 1u) << Warnings(read.report);
  EXPECT_NE(read.report.warnings[0].find("column MagY has multiplier 'B' (0.01)"),
            std::string::npos)
      << read.report.warnings[0];
}

}  // namespace
}  // namespace boresight

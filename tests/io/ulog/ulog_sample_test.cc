// The reader on two real PX4 logs from pyulog's test data (tests/data/ulog/PROVENANCE.txt).
//
// Expected numbers were obtained independently with tests/data/ulog/check_ulog.py, a plain
// Python `struct` reading of the same files after the PX4 "ULog File Format" specification
// (run: python3 tests/data/ulog/check_ulog.py tests/data/ulog/sample.ulg). Floats are compared
// to the float32 values that script prints, yaw/pitch/roll to its quaternion formula.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "io/ulog/ulog_reader.h"

namespace boresight {
namespace {

constexpr double kPi = 3.14159265358979323846;
double Deg(double rad) { return rad * 180.0 / kPi; }

std::string DataPath(const std::string& name) {
  return std::string(BORESIGHT_TEST_DATA_DIR) + "/ulog/" + name;
}

const UlogLog& Sample() {
  static const UlogLog log = ReadUlogFile(DataPath("sample.ulg"));
  return log;
}

const UlogLog& Appended() {
  static const UlogLog log = ReadUlogFile(DataPath("sample_appended_multiple.ulg"));
  return log;
}

double MeanSpecificForceNorm(const SensorLog& log, double duration_s) {
  double sum = 0.0;
  int count = 0;
  const double t0 = log.imu.front().t_log_s;
  for (const ImuSample& sample : log.imu) {
    if (sample.t_log_s >= t0 + duration_s) break;
    sum += sample.accel_in_imu_m_s2.norm();
    ++count;
  }
  return sum / count;
}

TEST(UlogSample, HeaderInfoAndCleanReport) {
  const UlogLog& log = Sample();
  const ReadReport& report = log.sensors.report;
  EXPECT_EQ(log.contents.version, 0);
  EXPECT_EQ(log.contents.t_log_start_us, 112500176u);
  EXPECT_EQ(report.bytes_read, 4053364);
  EXPECT_EQ(report.bytes_skipped, 0);
  EXPECT_EQ(report.bad_records, 0);
  EXPECT_FALSE(report.truncated_tail);
  ASSERT_EQ(log.contents.info.count("ver_hw"), 1u);
  EXPECT_EQ(log.contents.info.at("ver_hw").text, "AUAV_X21");
  EXPECT_EQ(log.contents.info.at("sys_name").text, "PX4");
  EXPECT_EQ(log.contents.info.at("time_ref_utc").number, 0.0);
  // Messages by type: 103 FORMAT, 4 INFO, 499 PARAMETER, 43 ADD_LOGGED_MSG, 4 DROPOUT, 4 LOGGING.
  EXPECT_EQ(report.messages_by_name.at("FORMAT"), 103);
  EXPECT_EQ(report.messages_by_name.at("INFO"), 4);
  EXPECT_EQ(report.messages_by_name.at("PARAMETER"), 499);
  EXPECT_EQ(report.messages_by_name.at("ADD_LOGGED_MSG"), 43);
  EXPECT_EQ(report.messages_by_name.at("DROPOUT"), 4);
  EXPECT_EQ(report.messages_by_name.at("LOGGING"), 4);
  // 64542 DATA records in all.
  EXPECT_EQ(report.records_read, 103 + 4 + 499 + 43 + 4 + 4 + 64542);
}

TEST(UlogSample, RecordsPerTopic) {
  const auto& counts = Sample().sensors.report.messages_by_name;
  EXPECT_EQ(counts.at("sensor_combined"), 17070);
  EXPECT_EQ(counts.at("vehicle_attitude"), 6461);
  EXPECT_EQ(counts.at("sensor_preflight"), 17072);
  EXPECT_EQ(counts.at("ekf2_innovations"), 3271);
  EXPECT_EQ(counts.at("vehicle_local_position"), 678);
  EXPECT_EQ(counts.at("cpuload"), 69);
}

TEST(UlogSample, DropoutsAreListedAndWarned) {
  const UlogLog& log = Sample();
  ASSERT_EQ(log.contents.dropouts.size(), 4u);
  EXPECT_EQ(log.contents.dropouts[0].offset, 36590);
  EXPECT_DOUBLE_EQ(log.contents.dropouts[0].duration_s, 0.0);
  EXPECT_DOUBLE_EQ(log.contents.dropouts[1].duration_s, 0.026);
  EXPECT_DOUBLE_EQ(log.contents.dropouts[2].duration_s, 0.031);
  EXPECT_EQ(log.contents.dropouts[3].offset, 2445300);
  EXPECT_DOUBLE_EQ(log.contents.dropouts[3].duration_s, 0.062);
  int dropout_warnings = 0;
  for (const std::string& warning : log.sensors.report.warnings) {
    if (warning.find("dropout") != std::string::npos) ++dropout_warnings;
  }
  EXPECT_EQ(dropout_warnings, 4);
  EXPECT_NE(log.sensors.report.warnings[0].find("offset 36590"), std::string::npos);
}

TEST(UlogSample, ImuValues) {
  const UlogLog& log = Sample();
  ASSERT_EQ(log.sensors.imu.size(), 17070u);
  ASSERT_EQ(log.imu_accel_time_offset_s.size(), 17070u);
  const ImuSample& first = log.sensors.imu.front();
  EXPECT_DOUBLE_EQ(first.t_log_s, 112.614307);
  EXPECT_FLOAT_EQ(first.gyro_in_imu_rad_s.x(), -0.001924943644553423f);
  EXPECT_FLOAT_EQ(first.gyro_in_imu_rad_s.y(), -0.003310213563963771f);
  EXPECT_FLOAT_EQ(first.gyro_in_imu_rad_s.z(), -0.0032385666854679585f);
  EXPECT_FLOAT_EQ(first.accel_in_imu_m_s2.x(), 1.1071417331695557f);
  EXPECT_FLOAT_EQ(first.accel_in_imu_m_s2.y(), -0.4864775240421295f);
  EXPECT_FLOAT_EQ(first.accel_in_imu_m_s2.z(), -9.63039493560791f);
  const ImuSample& last = log.sensors.imu.back();
  EXPECT_DOUBLE_EQ(last.t_log_s, 181.493506);
  EXPECT_FLOAT_EQ(last.accel_in_imu_m_s2.z(), -9.632325172424316f);
  EXPECT_FLOAT_EQ(last.gyro_in_imu_rad_s.z(), -0.0037138944026082754f);
  EXPECT_EQ(log.imu_accel_time_offset_s.front(), 0.0);  // this firmware logs 0 for all samples
}

TEST(UlogSample, GravityAtRest) {
  const SensorLog& log = Sample().sensors;
  // 489 samples in the first 2 s; the script's mean is 9.698566771753189 m/s^2.
  EXPECT_NEAR(MeanSpecificForceNorm(log, 2.0), 9.698566771753189, 1e-6);
  // An uncalibrated low-cost IMU at rest: within 2 % of standard gravity, z pointing up (-g).
  EXPECT_NEAR(MeanSpecificForceNorm(log, 2.0), 9.80665, 0.2);
  EXPECT_LT(log.imu.front().accel_in_imu_m_s2.z(), -9.0);
  EXPECT_LT(log.imu.front().gyro_in_imu_rad_s.norm(), 0.02);
}

TEST(UlogSample, MagnetometerFromOldSensorCombined) {
  const UlogLog& log = Sample();
  EXPECT_EQ(log.mag_topic, "sensor_combined");
  // 6759 distinct magnetometer times (timestamp + magnetometer_timestamp_relative).
  ASSERT_EQ(log.sensors.mag.size(), 6759u);
  EXPECT_DOUBLE_EQ(log.sensors.mag.front().t_log_s, 112.609118);
  EXPECT_FLOAT_EQ(log.sensors.mag.front().mag_in_imu_gauss.x(), 0.1216617226600647f);
  EXPECT_FLOAT_EQ(log.sensors.mag.front().mag_in_imu_gauss.y(), 0.1450379192829132f);
  EXPECT_FLOAT_EQ(log.sensors.mag.front().mag_in_imu_gauss.z(), 0.44688117504119873f);
  EXPECT_TRUE(log.sensors.gnss.empty());
  EXPECT_TRUE(log.gnss_topic.empty());
  EXPECT_TRUE(log.sensors.triggers.empty());
}

TEST(UlogSample, OnboardAttitude) {
  const UlogLog& log = Sample();
  ASSERT_EQ(log.sensors.onboard_attitude.size(), 6461u);
  const OnboardAttitudeSample& first = log.sensors.onboard_attitude.front();
  EXPECT_DOUBLE_EQ(first.t_log_s, 112.574307);
  EXPECT_NEAR(Deg(first.ned_from_imu.yaw_rad), 326.258538919, 1e-6);
  EXPECT_NEAR(Deg(first.ned_from_imu.pitch_rad), 6.668234551, 1e-6);
  EXPECT_NEAR(Deg(first.ned_from_imu.roll_rad), 2.951754445, 1e-6);
  const OnboardAttitudeSample& last = log.sensors.onboard_attitude.back();
  EXPECT_DOUBLE_EQ(last.t_log_s, 181.488706);
  EXPECT_NEAR(Deg(last.ned_from_imu.yaw_rad), 324.641436027, 1e-6);
  EXPECT_NEAR(Deg(last.ned_from_imu.pitch_rad), 6.814049471, 1e-6);
  EXPECT_NEAR(Deg(last.ned_from_imu.roll_rad), 2.591587610, 1e-6);
}

TEST(UlogSample, ParametersWithChangesDuringLogging) {
  const UlogLog& log = Sample();
  // 493 'P' in the definitions section, 6 in the data section (changes).
  EXPECT_EQ(log.contents.initial_parameters.size(), 493u);
  ASSERT_EQ(log.contents.parameter_changes.size(), 6u);
  EXPECT_EQ(log.contents.parameter_changes[0].name, "COM_AUTOS_PAR");
  EXPECT_EQ(log.contents.parameter_changes[0].offset, 2695833);
  EXPECT_EQ(log.contents.parameter_changes[0].value, 0.0);
  EXPECT_EQ(log.contents.initial_parameters.at("COM_AUTOS_PAR"), 1.0);
  EXPECT_EQ(log.sensors.parameters.size(), 493u);
  EXPECT_EQ(log.sensors.parameters.at("COM_AUTOS_PAR"), 1.0);  // the last change sets it to 1
  EXPECT_EQ(log.sensors.parameters.at("CAL_ACC0_XOFF"), static_cast<double>(-0.20248746871948242f));
  EXPECT_EQ(log.sensors.parameters.at("MC_ROLL_P"), 6.5);
  EXPECT_EQ(log.sensors.parameters.at("SENS_BOARD_ROT"), 0.0);
  ASSERT_EQ(log.contents.logged_strings.size(), 4u);
  EXPECT_EQ(log.contents.logged_strings[0].level, 3);
  EXPECT_DOUBLE_EQ(log.contents.logged_strings[0].t_log_s, 158.215813);
  EXPECT_EQ(log.contents.logged_strings[0].text, "[sensors] no barometer found on /dev/baro0 (2)");
}

TEST(UlogAppended, FlagBitsAndAppendedSections) {
  const UlogLog& log = Appended();
  const ReadReport& report = log.sensors.report;
  EXPECT_EQ(log.contents.version, 1);
  EXPECT_EQ(log.contents.incompat_flags[0], 1);
  ASSERT_EQ(log.contents.appended_offsets.size(), 3u);
  EXPECT_EQ(log.contents.appended_offsets[0], 434369);
  EXPECT_EQ(log.contents.appended_offsets[1], 451825);
  EXPECT_EQ(log.contents.appended_offsets[2], 469281);
  EXPECT_EQ(report.bytes_skipped, 0);
  EXPECT_EQ(report.bad_records, 0);
  EXPECT_FALSE(report.truncated_tail);
  int appended_warnings = 0;
  for (const std::string& warning : report.warnings) {
    if (warning.find("appended data section") != std::string::npos) ++appended_warnings;
  }
  EXPECT_EQ(appended_warnings, 3);
  // Each appended section holds one INFO_MULTI 'hardfault_plain' of 17424 characters.
  ASSERT_EQ(log.contents.info_multi.count("hardfault_plain"), 1u);
  const auto& dumps = log.contents.info_multi.at("hardfault_plain");
  ASSERT_EQ(dumps.size(), 3u);
  EXPECT_EQ(dumps[0].bytes.size(), 17424u);
  EXPECT_EQ(log.contents.info.at("ver_hw").text, "PX4FMU_V4PRO");
  EXPECT_EQ(log.contents.info.at("ver_sw_release").number, 0x01060000);
  EXPECT_EQ(report.messages_by_name.at("FLAG_BITS"), 1);
  EXPECT_EQ(report.messages_by_name.at("INFO_MULTI"), 3);
  EXPECT_EQ(report.messages_by_name.at("INFO"), 89);
  EXPECT_EQ(report.messages_by_name.at("PARAMETER"), 750);
}

TEST(UlogAppended, RecordsAndValues) {
  const UlogLog& log = Appended();
  const auto& counts = log.sensors.report.messages_by_name;
  EXPECT_EQ(counts.at("sensor_combined"), 2373);
  EXPECT_EQ(counts.at("vehicle_attitude"), 306);
  EXPECT_EQ(counts.at("actuator_outputs"), 95);
  EXPECT_EQ(counts.at("actuator_outputs[1]"), 96);  // second instance, multi_id 1
  EXPECT_EQ(counts.at("ekf2_timestamps"), 2373);
  ASSERT_EQ(log.sensors.imu.size(), 2373u);
  EXPECT_DOUBLE_EQ(log.sensors.imu.front().t_log_s, 12.262822);
  EXPECT_FLOAT_EQ(log.sensors.imu.front().accel_in_imu_m_s2.z(), -9.93630313873291f);
  EXPECT_DOUBLE_EQ(log.sensors.imu.back().t_log_s, 21.880422);
  EXPECT_FLOAT_EQ(log.sensors.imu.back().gyro_in_imu_rad_s.x(), 0.05898718535900116f);
  EXPECT_NEAR(MeanSpecificForceNorm(log.sensors, 2.0), 9.941239748243236, 1e-6);
  EXPECT_NEAR(MeanSpecificForceNorm(log.sensors, 2.0), 9.80665, 0.2);
  EXPECT_EQ(log.sensors.mag.size(), 444u);
  ASSERT_EQ(log.sensors.onboard_attitude.size(), 306u);
  EXPECT_NEAR(Deg(log.sensors.onboard_attitude.front().ned_from_imu.yaw_rad), 80.411630426, 1e-6);
  EXPECT_NEAR(Deg(log.sensors.onboard_attitude.front().ned_from_imu.roll_rad), -1.760202794, 1e-6);
  EXPECT_EQ(log.sensors.parameters.size(), 750u);
  EXPECT_EQ(log.sensors.parameters.at("CAL_ACC0_XOFF"), static_cast<double>(-0.08231544494628906f));
}

}  // namespace
}  // namespace boresight

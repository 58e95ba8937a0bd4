// Topic mapping on synthetic logs with known values: GNSS in the current (degrees, metres) and
// the old (1e-7 degrees, millimetres) layouts, magnetometer instances, attitude quaternions in
// PX4's w-first order, camera events, parameters, info, nested formats.
#include <cmath>
#include <cstdint>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "calib/geometry/rotation.h"
#include "io/ulog/ulog_gps_time.h"
#include "io/ulog/ulog_reader.h"
#include "ulog_test_writer.h"

namespace boresight {
namespace {

using ulog::testing::Bytes;
using ulog::testing::UlogBuilder;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

constexpr char kSensorGps[] =
    "sensor_gps:uint64_t timestamp;uint64_t timestamp_sample;double latitude_deg;"
    "double longitude_deg;double altitude_msl_m;double altitude_ellipsoid_m;float eph;float epv;"
    "float hdop;float vel_m_s;float vel_n_m_s;float vel_e_m_s;float vel_d_m_s;float cog_rad;"
    "uint64_t time_utc_usec;int32_t timestamp_time_relative;uint8_t fix_type;"
    "uint8_t satellites_used;uint8_t[2] _padding0;";
constexpr char kOldGps[] =
    "vehicle_gps_position:uint64_t timestamp;uint64_t time_utc_usec;int32_t lat;int32_t lon;"
    "int32_t alt;int32_t alt_ellipsoid;float eph;float epv;float vel_m_s;float vel_n_m_s;"
    "float vel_e_m_s;float vel_d_m_s;float cog_rad;int32_t timestamp_time_relative;"
    "uint8_t fix_type;uint8_t satellites_used;";
constexpr char kMagnetometer[] =
    "vehicle_magnetometer:uint64_t timestamp;uint64_t timestamp_sample;uint32_t device_id;"
    "float[3] magnetometer_ga;uint8_t calibration_count;uint8_t[3] _padding0;";
constexpr char kAttitude[] =
    "vehicle_attitude:uint64_t timestamp;uint64_t timestamp_sample;float[4] q;"
    "float[4] delta_q_reset;uint8_t quat_reset_counter;uint8_t[7] _padding0;";
constexpr char kTrigger[] =
    "camera_trigger:uint64_t timestamp;uint64_t timestamp_utc;uint32_t seq;bool feedback;"
    "uint8_t[3] _padding0;";
constexpr char kCapture[] =
    "camera_capture:uint64_t timestamp;uint64_t timestamp_utc;double lat;double lon;float alt;"
    "float ground_distance;float[4] q;uint32_t seq;int8_t result;uint8_t[3] _padding0;";
// A nested format used before it is defined.
constexpr char kEscStatus[] = "esc_status:uint64_t timestamp;esc_report[2] esc;uint8_t count;";
constexpr char kEscReport[] = "esc_report:uint32_t esc_rpm;float esc_voltage;";

// 2020-01-01 00:00:00 UTC: GPS week 2086, Wednesday, 18 leap seconds -> 259218 s of week.
constexpr std::uint64_t kUtc2020Us = 1577836800ull * 1000000ull;

Bytes AttitudeRecord(std::uint64_t timestamp_us, float w, float x, float y, float z) {
  Bytes record;
  record.U64(timestamp_us).U64(timestamp_us - 500).F32(w).F32(x).F32(y).F32(z);
  record.F32(1).F32(0).F32(0).F32(0).U8(0);
  return record;
}

UlogBuilder TopicLog() {
  UlogBuilder log;
  log.FlagBits(0).Format(kSensorGps).Format(kOldGps).Format(kMagnetometer).Format(kAttitude);
  log.Format(kTrigger).Format(kCapture).Format(kEscStatus).Format(kEscReport);
  log.InfoText("ver_hw", "TEST_BOARD");
  Bytes utc_offset;
  utc_offset.I32(-3600);
  log.Info("int32_t time_ref_utc", utc_offset.data());
  log.ParameterFloat("CAL_MAG0_XOFF", 0.25f).ParameterInt32("SENS_BOARD_ROT", 0);
  log.DefaultFloat(0x03, "CAL_MAG0_XOFF", 0.0f);
  log.InfoMulti(false, "boot_console", "first part, ").InfoMulti(true, "boot_console", "second");
  log.Subscribe(0, 0, "sensor_gps").Subscribe(1, 0, "vehicle_gps_position");
  log.Subscribe(2, 0, "vehicle_magnetometer").Subscribe(3, 1, "vehicle_magnetometer");
  log.Subscribe(4, 0, "vehicle_attitude").Subscribe(5, 0, "camera_trigger");
  log.Subscribe(6, 0, "camera_capture").Subscribe(7, 0, "esc_status");

  // sensor_gps, written without its trailing padding.
  Bytes gps;
  gps.U64(2000000).U64(1950000).F64(47.3977419).F64(8.5455939).F64(488.123).F64(535.456);
  gps.F32(0.8f).F32(1.5f).F32(0.9f).F32(5.0f).F32(3.0f).F32(4.0f).F32(-0.5f).F32(0.9273f);
  gps.U64(kUtc2020Us).I32(-10000).U8(3).U8(11);
  log.Data(0, gps);
  // The same fix in the old layout.
  Bytes old;
  old.U64(2000000).U64(kUtc2020Us).I32(473977419).I32(85455939).I32(488123).I32(535456);
  old.F32(0.8f).F32(1.5f).F32(5.0f).F32(3.0f).F32(4.0f).F32(-0.5f).F32(0.9273f).I32(0);
  old.U8(3).U8(11);
  log.Data(1, old);

  log.Data(2, Bytes().U64(2100000).U64(2099000).U32(1).F32(0.2f).F32(-0.1f).F32(0.4f).U8(1));
  log.Data(3, Bytes().U64(2100500).U64(2100400).U32(2).F32(0.3f).F32(-0.2f).F32(0.5f).U8(1));
  // Yaw 90 degrees: q = (cos 45, 0, 0, sin 45) in w, x, y, z order.
  const float c = static_cast<float>(std::sqrt(0.5));
  log.Data(4, AttitudeRecord(2200000, c, 0.0f, 0.0f, c));
  log.Data(4, AttitudeRecord(2210000, 0.5f, 0.0f, 0.0f, 0.0f));  // not a unit quaternion
  log.Data(5, Bytes().U64(2300000).U64(kUtc2020Us).U32(17).U8(1));
  Bytes capture_ok;
  capture_ok.U64(2300100).U64(kUtc2020Us).F64(47.0).F64(8.0).F32(500).F32(10);
  capture_ok.F32(1).F32(0).F32(0).F32(0).U32(17).I8(1);
  log.Data(6, capture_ok);
  Bytes capture_failed;
  capture_failed.U64(2400100).U64(kUtc2020Us).F64(47.0).F64(8.0).F32(500).F32(10);
  capture_failed.F32(1).F32(0).F32(0).F32(0).U32(18).I8(0);
  log.Data(6, capture_failed);
  log.Data(7, Bytes().U64(2500000).U32(1200).F32(16.0f).U32(1300).F32(16.5f).U8(2));
  log.ParameterFloat("CAL_MAG0_XOFF", 0.5f);  // changed during logging
  log.LoggingTagged('6', 3, 2600000, "camera ready");
  return log;
}

TEST(UlogTopics, CurrentGnssLayout) {
  const UlogLog log = ReadUlog(TopicLog().bytes(), "topics.ulg");
  EXPECT_EQ(log.gnss_topic, "sensor_gps");
  ASSERT_EQ(log.sensors.gnss.size(), 1u);
  const GnssSample& fix = log.sensors.gnss[0];
  EXPECT_DOUBLE_EQ(fix.t_log_s, 1.95);  // timestamp_sample
  EXPECT_DOUBLE_EQ(fix.lat_deg, 47.3977419);
  EXPECT_DOUBLE_EQ(fix.lon_deg, 8.5455939);
  EXPECT_DOUBLE_EQ(fix.h_msl_m, 488.123);
  EXPECT_DOUBLE_EQ(fix.h_ellipsoid_m, 535.456);
  EXPECT_FLOAT_EQ(fix.h_sigma_m, 0.8f);
  EXPECT_FLOAT_EQ(fix.v_sigma_m, 1.5f);
  EXPECT_FLOAT_EQ(fix.hdop, 0.9f);
  EXPECT_FLOAT_EQ(fix.velocity_in_ned_m_s.x(), 3.0f);
  EXPECT_FLOAT_EQ(fix.velocity_in_ned_m_s.y(), 4.0f);
  EXPECT_FLOAT_EQ(fix.velocity_in_ned_m_s.z(), -0.5f);
  EXPECT_FLOAT_EQ(fix.ground_speed_m_s, 5.0f);
  EXPECT_FLOAT_EQ(fix.course_over_ground_rad, 0.9273f);
  EXPECT_EQ(fix.fix_type, 3);
  EXPECT_EQ(fix.num_satellites, 11);
  // UTC holds at timestamp - 10 ms = 1.99 s; the sample is at 1.95 s, 40 ms earlier.
  EXPECT_EQ(fix.gps_week, 2086);
  EXPECT_NEAR(fix.gps_tow_s, 259218.0 - 0.04, 1e-9);
  bool warned = false;
  for (const std::string& w : log.sensors.report.warnings) {
    warned |= w.find("1 GNSS records of vehicle_gps_position not used: sensor_gps is preferred") !=
              std::string::npos;
  }
  EXPECT_TRUE(warned);
}

TEST(UlogTopics, OldGnssLayoutInIntegerUnits) {
  UlogReadOptions options;
  options.gnss_topics = {"vehicle_gps_position"};
  const UlogLog log = ReadUlog(TopicLog().bytes(), "topics.ulg", options);
  EXPECT_EQ(log.gnss_topic, "vehicle_gps_position");
  ASSERT_EQ(log.sensors.gnss.size(), 1u);
  const GnssSample& fix = log.sensors.gnss[0];
  EXPECT_DOUBLE_EQ(fix.t_log_s, 2.0);
  EXPECT_NEAR(fix.lat_deg, 47.3977419, 1e-12);  // 473977419 * 1e-7 deg
  EXPECT_NEAR(fix.lon_deg, 8.5455939, 1e-12);
  EXPECT_NEAR(fix.h_msl_m, 488.123, 1e-12);  // mm -> m
  EXPECT_NEAR(fix.h_ellipsoid_m, 535.456, 1e-12);
  EXPECT_EQ(fix.hdop, 0.0);  // the old layout has no hdop
  EXPECT_EQ(fix.gps_week, 2086);
  EXPECT_NEAR(fix.gps_tow_s, 259218.0, 1e-9);
}

TEST(UlogTopics, MagnetometerInstancesAttitudeAndCamera) {
  const UlogLog log = ReadUlog(TopicLog().bytes(), "topics.ulg");
  EXPECT_EQ(log.mag_topic, "vehicle_magnetometer");
  ASSERT_EQ(log.sensors.mag.size(), 2u);
  EXPECT_DOUBLE_EQ(log.sensors.mag[0].t_log_s, 2.099);
  EXPECT_EQ(log.sensors.mag[0].instance, 0);
  EXPECT_FLOAT_EQ(log.sensors.mag[0].mag_in_imu_gauss.z(), 0.4f);
  EXPECT_EQ(log.sensors.mag[1].instance, 1);
  EXPECT_FLOAT_EQ(log.sensors.mag[1].mag_in_imu_gauss.x(), 0.3f);
  EXPECT_EQ(log.sensors.report.messages_by_name.at("vehicle_magnetometer[1]"), 1);

  ASSERT_EQ(log.sensors.onboard_attitude.size(), 1u);  // the second quaternion is rejected
  const YawPitchRoll& ypr = log.sensors.onboard_attitude[0].ned_from_imu;
  EXPECT_DOUBLE_EQ(log.sensors.onboard_attitude[0].t_log_s, 2.1995);
  EXPECT_NEAR(ypr.yaw_rad, 90.0 * kDeg, 1e-6);
  EXPECT_NEAR(ypr.pitch_rad, 0.0, 1e-6);
  EXPECT_NEAR(ypr.roll_rad, 0.0, 1e-6);
  EXPECT_EQ(log.sensors.report.bad_records, 1);

  ASSERT_EQ(log.sensors.triggers.size(), 2u);  // the failed capture is not an event
  EXPECT_EQ(log.sensors.triggers[0].source, "camera_trigger");
  EXPECT_EQ(log.sensors.triggers[0].sequence, 17);
  EXPECT_DOUBLE_EQ(log.sensors.triggers[0].t_log_s, 2.3);
  EXPECT_EQ(log.sensors.triggers[1].source, "camera_capture");
  EXPECT_EQ(log.sensors.triggers[1].sequence, 17);
  bool warned = false;
  for (const std::string& w : log.sensors.report.warnings) {
    warned |= w.find("camera_capture (msg_id 6): result 0") != std::string::npos;
  }
  EXPECT_TRUE(warned);
}

TEST(UlogTopics, AttitudeRoundTripThroughWFirstQuaternion) {
  const YawPitchRoll truth{200.0 * kDeg, -12.0 * kDeg, 35.0 * kDeg};
  const Eigen::Quaterniond q(NedFromBody(truth));
  UlogBuilder builder;
  builder.Format(kAttitude).Subscribe(0, 0, "vehicle_attitude");
  builder.Data(0, AttitudeRecord(1000000, static_cast<float>(q.w()), static_cast<float>(q.x()),
                                 static_cast<float>(q.y()), static_cast<float>(q.z())));
  const UlogLog log = ReadUlog(builder.bytes(), "attitude.ulg");
  ASSERT_EQ(log.sensors.onboard_attitude.size(), 1u);
  const YawPitchRoll& read = log.sensors.onboard_attitude[0].ned_from_imu;
  EXPECT_NEAR(read.yaw_rad, truth.yaw_rad, 1e-6);
  EXPECT_NEAR(read.pitch_rad, truth.pitch_rad, 1e-6);
  EXPECT_NEAR(read.roll_rad, truth.roll_rad, 1e-6);
}

TEST(UlogTopics, ParametersInfoAndNestedFormats) {
  const UlogLog log = ReadUlog(TopicLog().bytes(), "topics.ulg");
  EXPECT_EQ(log.contents.initial_parameters.at("CAL_MAG0_XOFF"), 0.25);
  ASSERT_EQ(log.contents.parameter_changes.size(), 1u);
  EXPECT_DOUBLE_EQ(log.contents.parameter_changes[0].t_log_s, 2.5);  // after the esc_status record
  EXPECT_EQ(log.sensors.parameters.at("CAL_MAG0_XOFF"), 0.5);
  EXPECT_EQ(log.sensors.parameters.at("SENS_BOARD_ROT"), 0.0);
  EXPECT_EQ(log.contents.system_default_parameters.at("CAL_MAG0_XOFF"), 0.0);
  EXPECT_EQ(log.contents.config_default_parameters.at("CAL_MAG0_XOFF"), 0.0);
  EXPECT_EQ(log.contents.info.at("ver_hw").text, "TEST_BOARD");
  EXPECT_EQ(log.contents.info.at("time_ref_utc").number, -3600.0);
  EXPECT_EQ(log.contents.info.at("time_ref_utc").text, "-3600");
  ASSERT_EQ(log.contents.info_multi.at("boot_console").size(), 1u);
  EXPECT_EQ(log.contents.info_multi.at("boot_console")[0].text, "first part, second");
  ASSERT_EQ(log.contents.logged_strings.size(), 1u);
  EXPECT_EQ(log.contents.logged_strings[0].tag, 3);
  EXPECT_EQ(log.contents.logged_strings[0].level, 6);
  EXPECT_EQ(log.contents.logged_strings[0].text, "camera ready");
  EXPECT_EQ(log.sensors.report.messages_by_name.at("LOGGING_TAGGED"), 1);

  // esc_status uses esc_report before its definition: laid out as 8 + 2 * 8 + 1 bytes.
  EXPECT_EQ(log.contents.subscriptions.at(7).size_bytes, 25);
  EXPECT_EQ(log.sensors.report.messages_by_name.at("esc_status"), 1);
  const auto voltage = log.contents.formats.Locate("esc_status", "esc[1].esc_voltage");
  ASSERT_TRUE(voltage);
  EXPECT_EQ(voltage->offset_bytes, 20);
  EXPECT_EQ(log.sensors.report.bytes_skipped, 0);
}

TEST(UlogGpsTime, KnownDatesAndLeapSeconds) {
  int week = -1;
  double tow_s = -1.0;
  EXPECT_TRUE(
      ulog::GpsTimeFromUnixUtcUs(static_cast<std::int64_t>(kUtc2020Us) + 250000, &week, &tow_s));
  EXPECT_EQ(week, 2086);
  EXPECT_DOUBLE_EQ(tow_s, 259218.25);
  // The GPS epoch itself: week 0, second 0.
  EXPECT_TRUE(ulog::GpsTimeFromUnixUtcUs(315964800ll * 1000000, &week, &tow_s));
  EXPECT_EQ(week, 0);
  EXPECT_EQ(tow_s, 0.0);
  EXPECT_FALSE(ulog::GpsTimeFromUnixUtcUs(0, &week, &tow_s));
  EXPECT_EQ(ulog::GpsMinusUtcLeapSeconds(1483228799), 17);  // 2016-12-31 23:59:59
  EXPECT_EQ(ulog::GpsMinusUtcLeapSeconds(1483228800), 18);  // 2017-01-01
  EXPECT_EQ(ulog::GpsMinusUtcLeapSeconds(362793599), 0);
}

}  // namespace
}  // namespace boresight

// Test helpers: a small synthetic SensorLog with known values, and byte-level helpers for
// building DataFlash logs by hand.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "calib/imu/sensor_log.h"
#include "io/dataflash/dataflash_encoder.h"

namespace boresight::testing {

inline constexpr double kDeg = std::numbers::pi / 180.0;

// Two IMU instances at 200 Hz for 2 s, MAG at 50 Hz, GNSS at 5 Hz, ATT at 25 Hz, two camera
// events and two parameters.
inline SensorLog MakeSensorLog() {
  SensorLog log;
  for (int k = 0; k < 400; ++k) {
    for (int instance = 0; instance < 2; ++instance) {
      ImuSample s;
      s.t_log_s = 1.0 + k * 0.005;
      s.gyro_in_imu_rad_s =
          Eigen::Vector3d(0.1 * std::sin(k * 0.1), -0.02 * k / 400.0, 0.3 + 0.01 * instance);
      s.accel_in_imu_m_s2 = Eigen::Vector3d(0.2, -0.3 + 0.001 * k, -9.81 + 0.05 * instance);
      s.instance = instance;
      log.imu.push_back(s);
    }
  }
  for (int k = 0; k < 100; ++k) {
    MagSample m;
    m.t_log_s = 1.0 + k * 0.02 + 0.0013;
    m.mag_in_imu_gauss = Eigen::Vector3d(0.2134 + 0.001 * k, -0.0521, 0.4317);
    log.mag.push_back(m);
  }
  for (int k = 0; k < 10; ++k) {
    GnssSample g;
    g.t_log_s = 1.0 + k * 0.2 + 0.0004;
    g.gps_week = 2300;
    g.gps_tow_s = 345600.2 + k * 0.2;
    g.fix_type = 3;
    g.num_satellites = 14;
    g.hdop = 0.87;
    g.lat_deg = 47.3769123 + k * 1.3e-6;
    g.lon_deg = -8.5417456;
    g.h_msl_m = 408.25 + 0.1 * k;
    g.h_ellipsoid_m = k % 2 == 0 ? 455.57 + 0.1 * k : std::numeric_limits<double>::quiet_NaN();
    g.h_sigma_m = k % 3 == 0 ? std::numeric_limits<double>::quiet_NaN() : 0.83;
    g.v_sigma_m = 1.27;
    g.ground_speed_m_s = 2.5;
    g.course_over_ground_rad = 30.0 * kDeg;
    g.velocity_in_ned_m_s =
        Eigen::Vector3d(2.5 * std::cos(30.0 * kDeg), 2.5 * std::sin(30.0 * kDeg), -0.4);
    log.gnss.push_back(g);
  }
  for (int k = 0; k < 50; ++k) {
    OnboardAttitudeSample a;
    a.t_log_s = 1.0 + k * 0.04;
    a.ned_from_imu.roll_rad = 5.0 * kDeg;
    a.ned_from_imu.pitch_rad = -3.0 * kDeg + 0.001 * k;
    a.ned_from_imu.yaw_rad = 350.0 * kDeg;
    log.onboard_attitude.push_back(a);
  }
  log.triggers.push_back({1.5, "TRIG", 1, ""});
  log.triggers.push_back({1.512345, "CAM", 1, "", 1});  // second camera
  log.parameters["INS_ACCOFFS_X"] = 0.0125;
  log.parameters["CAM_FEEDBACK_PIN"] = 54.0;
  return log;
}

// A minimal modern log built by hand: FMT of FMT and an IMU definition (type 130) followed by
// `count` IMU records at 200 Hz starting at 10 s. *record_offsets gets the offset of each record.
inline std::vector<std::uint8_t> MakeImuLog(int count, std::vector<std::int64_t>* record_offsets) {
  std::vector<std::uint8_t> bytes;
  dataflash::DataflashEncoder encoder(&bytes);
  encoder.WriteFmtOfFmt();
  encoder.Define(130, "IMU", "QBffffffIIfBBHH",
                 "TimeUS,I,GyrX,GyrY,GyrZ,AccX,AccY,AccZ,EG,EA,T,GH,AH,GHz,AHz");
  for (int k = 0; k < count; ++k) {
    record_offsets->push_back(static_cast<std::int64_t>(bytes.size()));
    encoder.Begin(130)
        .Number(10e6 + k * 5000.0)
        .Number(0)
        .Number(0.01 * k)
        .Number(0.02)
        .Number(0.03)
        .Number(0.1)
        .Number(0.2)
        .Number(-9.8)
        .Number(0)
        .Number(0)
        .Number(30)
        .Number(1)
        .Number(1)
        .Number(200)
        .Number(200)
        .Finish();
  }
  return bytes;
}

// True when some warning contains `part`.
inline bool HasWarning(const ReadReport& report, const std::string& part) {
  for (const std::string& warning : report.warnings) {
    if (warning.find(part) != std::string::npos) {
      return true;
    }
  }
  return false;
}

// All warnings, one per line, for failure messages.
inline std::string Warnings(const ReadReport& report) {
  std::string text;
  for (const std::string& warning : report.warnings) {
    text += warning + "\n";
  }
  return text;
}

}  // namespace boresight::testing

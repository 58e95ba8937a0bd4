// Reading a PX4 ULog file (.ulg) into a SensorLog: IMU, magnetometer, GNSS, the onboard attitude,
// camera events and parameters, with a report of everything repaired or skipped.
//
// Frames: `imu` = PX4's body frame FRD (x forward, y right, z down); NED for velocities and the
// onboard attitude (ned_from_imu). Clock: t_log_s = ULog timestamp (microseconds since PX4 boot)
// / 1e6. Units: rad/s, m/s^2, gauss, degrees for latitude/longitude (only at this boundary),
// metres. The topic mapping is described in io/ulog/ulog_sensor_topics.h, the message layer
// and its error handling in io/ulog/ulog_parser.h; docs/ulog.md shows both with an example.
//
// Parameters: SensorLog::parameters holds each parameter's last value (the value at the start
// of logging, updated by every change logged later); Contents keeps the initial values, the
// changes and the defaults separately.
#pragma once

#include <cstdint>
#include <filesystem>
#include <istream>
#include <span>
#include <string>
#include <vector>

#include "calib/imu/sensor_log.h"
#include "io/ulog/ulog_contents.h"

namespace boresight {

struct UlogReadOptions {
  // GNSS topics in order of preference: the first the log has records of is read.
  std::vector<std::string> gnss_topics = {"sensor_gps", "vehicle_gps_position"};
  // Warnings listed word for word per kind; the rest are counted in one summary line.
  int max_warnings_per_kind = 20;
};

struct UlogLog {
  SensorLog sensors;                            // samples, parameters and the ReadReport
  ulog::Contents contents;                      // header, info, parameters, formats, dropouts, ...
  std::vector<double> imu_accel_time_offset_s;  // per sensors.imu: accelerometer - gyro time, s
  std::string gnss_topic;                       // topic sensors.gnss came from, empty when none
  std::string mag_topic;                        // topic sensors.mag came from, empty when none
};

// Reads a ULog held in `bytes`; `source` names it in the report and in errors. Throws
// InputError when the bytes are not a ULog (too short, wrong magic) or use unknown incompatible
// features; every other problem is repaired or skipped and reported in sensors.report.
UlogLog ReadUlog(std::span<const std::uint8_t> bytes, const std::string& source,
                 const UlogReadOptions& options = {});
// Same, reading all of `in` first.
UlogLog ReadUlog(std::istream& in, const std::string& source, const UlogReadOptions& options = {});
// Same, from a file (InputError when it cannot be opened); the path as given is the source.
UlogLog ReadUlogFile(const std::filesystem::path& path, const UlogReadOptions& options = {});

}  // namespace boresight

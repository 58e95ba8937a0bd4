// imu.csv and mag.csv, the generic IMU and magnetometer streams of loggers other than ArduPilot.
//
// imu.csv: t_log_s,gyro_x_rad_s,gyro_y_rad_s,gyro_z_rad_s,accel_x_m_s2,accel_y_m_s2,accel_z_m_s2
//   t_log_s: the logger's monotonic clock, seconds. gyro_*: angular rate in the imu frame (x
//   forward, y right, z down of the box), rad/s. accel_*: specific force in the imu frame, m/s^2
//   (a level box at rest reads accel_z_m_s2 = -9.81).
// mag.csv: t_log_s,mag_x_gauss,mag_y_gauss,mag_z_gauss, the magnetic field in the imu frame, gauss.
// All columns are required and every field must be a finite number. CSV syntax as in csv_table.h;
// unknown columns are ignored with a warning. Rows out of time order are sorted (or rejected, see
// SensorCsvOptions), each reported with its line; see docs/sensor_csv.md.
// The readers return a SensorLog holding only that stream (instance 0) and the ReadReport; bad
// values throw InputError "imu.csv:12: column gyro_x_rad_s: 'abc' is not a number".
// The writers use the shortest round-trip text, so Read(Write(x)) gives x exactly (instance is not
// stored: write one sensor instance per file).
#pragma once

#include <filesystem>
#include <istream>
#include <ostream>
#include <span>
#include <string>

#include "calib/imu/sensor_log.h"
#include "io/sensor_csv/sensor_csv_options.h"

namespace boresight {

SensorLog ReadImuCsv(std::istream& in, const std::string& source_name,
                     const SensorCsvOptions& options = {});
SensorLog ReadImuCsv(const std::filesystem::path& path, const SensorCsvOptions& options = {});

SensorLog ReadMagCsv(std::istream& in, const std::string& source_name,
                     const SensorCsvOptions& options = {});
SensorLog ReadMagCsv(const std::filesystem::path& path, const SensorCsvOptions& options = {});

// Write a comment line, the header and one row per sample in the given order. Throw
// std::invalid_argument for a non-finite value, std::runtime_error when the stream fails.
void WriteImuCsv(std::ostream& out, std::span<const ImuSample> samples);
void WriteMagCsv(std::ostream& out, std::span<const MagSample> samples);

}  // namespace boresight

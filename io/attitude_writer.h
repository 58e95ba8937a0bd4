// Writing the attitude time series of `boresight attitude`: attitude.csv.
//
// One row per output epoch: the log time, the UTC time (when the log could be tied to GPS time),
// ned_from_imu as yaw/pitch/roll in degrees (yaw [0, 360), pitch [-90, 90], roll (-180, 180],
// ned_from_imu = Rz(yaw) Ry(pitch) Rx(roll)), their 1-sigma in degrees (empty when the method
// gives none) and the gyro bias in the imu frame, rad/s.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/geometry/rotation.h"

namespace boresight {

struct AttitudeRow {
  double t_log_s = 0.0;
  std::optional<std::int64_t> t_utc_ns;  // ns since 1970-01-01 UTC, when known
  YawPitchRoll ned_from_imu;
  Eigen::Vector3d sigma_yaw_pitch_roll_rad = Eigen::Vector3d::Constant(std::nan(""));
  Eigen::Vector3d gyro_bias_in_imu_rad_s = Eigen::Vector3d::Zero();
};

// attitude.csv with a comment line naming the method and the conventions.
void WriteAttitudeCsv(std::ostream& out, const std::string& method,
                      const std::vector<AttitudeRow>& rows);

// "YYYY-MM-DDTHH:MM:SS.ffffffZ" (microseconds) for ns since 1970-01-01 UTC.
std::string FormatUtcIso(std::int64_t t_utc_ns);

}  // namespace boresight

// Writing the attitude time series of `boresight attitude`: attitude.csv.
//
// One row per output epoch: the log time, the UTC time (when the log could be tied to GPS time),
// ned_from_imu as yaw/pitch/roll in degrees (yaw [0, 360), pitch [-90, 90], roll (-180, 180],
// ned_from_imu = Rz(yaw) Ry(pitch) Rx(roll)), their 1-sigma in degrees (empty when the method
// gives none) and the gyro bias in the imu frame, rad/s.
#pragma once

#include <cmath>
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

// One photo of `boresight attitude --photos/--images`: how it was timed and the attitude there.
struct ExposureRow {
  std::string image;
  std::string time_source;               // trigger_event, camera_clock (flagged) or none
  int event_index = -1;                  // the paired event (row of events.csv), -1 when none
  double residual_s = std::nan("");      // paired: event minus camera clock (after the clock fit)
  std::optional<double> t_log_s;         // exposure time in the log clock
  std::optional<std::int64_t> t_utc_ns;  // the same in UTC
  std::optional<YawPitchRoll> ned_from_imu;  // empty when outside the attitude series
  Eigen::Vector3d sigma_yaw_pitch_roll_rad = Eigen::Vector3d::Constant(std::nan(""));
};

// One logged camera event and the photo it was paired with.
struct EventRow {
  int index = 0;
  std::string source;  // CAM, TRIG, camera_trigger, ...
  int sequence = -1;
  double t_log_s = 0.0;
  std::optional<std::int64_t> t_utc_ns;
  std::string paired_image;  // "" when unpaired
};

// exposures.csv: every photo, paired or not.
void WriteExposuresCsv(std::ostream& out, const std::vector<ExposureRow>& rows);
// events.csv: every camera event, paired or not.
void WriteEventsCsv(std::ostream& out, const std::vector<EventRow>& rows);

// "YYYY-MM-DDTHH:MM:SS.ffffffZ" (microseconds) for ns since 1970-01-01 UTC.
std::string FormatUtcIso(std::int64_t t_utc_ns);

}  // namespace boresight

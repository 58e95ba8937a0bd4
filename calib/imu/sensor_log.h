// Value types of a GNSS/IMU box's raw log, as every reader (ArduPilot DataFlash, PX4 ULog,
// generic CSV) delivers them, and the report of what a reader repaired or skipped.
//
// Frames: `imu` (the box's axes as the log reports them: x forward, y right, z down).
// Clocks: t_log_s is the logger's monotonic clock in seconds (DataFlash TimeUS / 1e6, ULog
// timestamp / 1e6); gps_week + gps_tow_s is GPS time. Units are in every name.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/geometry/rotation.h"

namespace boresight {

// One IMU sample: angular rate and specific force in the imu frame.
struct ImuSample {
  double t_log_s = 0.0;
  Eigen::Vector3d gyro_in_imu_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_in_imu_m_s2 = Eigen::Vector3d::Zero();  // specific force (reads -g level)
  int instance = 0;                                             // sensor instance (IMU, IMU2, ...)
};

// One magnetometer sample in the imu frame.
struct MagSample {
  double t_log_s = 0.0;
  Eigen::Vector3d mag_in_imu_gauss = Eigen::Vector3d::Zero();
  int instance = 0;
};

// One GNSS fix. Missing values are NaN (heights, sigmas, velocity).
struct GnssSample {
  double t_log_s = 0.0;    // when the logger received it (or its sample time, if logged)
  int gps_week = -1;       // -1: no GPS time
  double gps_tow_s = 0.0;  // GPS seconds of week
  int fix_type = 0;        // 0 none, 1 no fix, 2 2-D, 3 3-D, 4 DGPS, 5 RTK float, 6 RTK fixed
  int num_satellites = 0;
  double hdop = 0.0;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double h_msl_m = 0.0;        // height above mean sea level (the receiver's geoid)
  double h_ellipsoid_m = 0.0;  // ellipsoidal height when known, else NaN
  double h_sigma_m = 0.0;      // horizontal 1-sigma, NaN when unknown
  double v_sigma_m = 0.0;      // vertical 1-sigma, NaN when unknown
  Eigen::Vector3d velocity_in_ned_m_s = Eigen::Vector3d::Zero();
  double ground_speed_m_s = 0.0;
  double course_over_ground_rad = 0.0;  // true, from north towards east
  int instance = 0;
};

// The logger's own attitude estimate (for comparison only): ned_from_imu as yaw/pitch/roll.
struct OnboardAttitudeSample {
  double t_log_s = 0.0;
  YawPitchRoll ned_from_imu;
};

// A camera event: the logged trigger command or the hot-shoe feedback pulse.
struct TriggerEvent {
  double t_log_s = 0.0;
  std::string source;  // message it came from: CAM, TRIG, camera_trigger, camera_capture, csv
  int sequence = -1;   // image number in the log, -1 when none
  std::string image;   // image name when the log or CSV gives one
  int instance = 0;    // camera instance (CAM.I), 0 when the log has one camera
};

// What a reader found wrong and what it did about it. Nothing is dropped silently.
struct ReadReport {
  std::string source;  // file name
  std::int64_t bytes_read = 0;
  std::int64_t bytes_skipped = 0;  // garbage skipped while resynchronising
  std::int64_t records_read = 0;
  std::int64_t bad_records = 0;             // records rejected (bad length, bad value, ...)
  bool truncated_tail = false;              // the file ends inside a record
  std::int64_t truncated_tail_offset = -1;  // byte offset of that last, incomplete record
  std::map<std::string, std::int64_t> messages_by_name;  // records per message type
  std::vector<std::string> warnings;                     // each names the offset or line
};

// Everything the readers deliver from one log.
struct SensorLog {
  std::vector<ImuSample> imu;
  std::vector<MagSample> mag;
  std::vector<GnssSample> gnss;
  std::vector<OnboardAttitudeSample> onboard_attitude;
  std::vector<TriggerEvent> triggers;
  std::map<std::string, double> parameters;  // PARM name -> value
  ReadReport report;
};

}  // namespace boresight

// Results of the attitude filter and smoother (calib/imu/filter_smoother.h): the attitude with its
// covariance and the biases at each output time, and the report of what the filter used, gated
// or skipped.
//
// Frames: `imu` (the box: x forward, y right, z down), `ned` (north-east-down at the local origin,
// the first GNSS fix used in GNSS mode). Clock: `log` (t_log_s). SI units.
// The attitude covariance is that of the NED-frame rotation-vector error:
//   ned_from_imu_true = Exp(e_in_ned_rad) * ned_from_imu,  cov(e_in_ned_rad) in rad^2.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "calib/geodesy/geodetic.h"

namespace boresight {

struct AttitudeEstimate {
  double t_log_s = 0.0;
  Eigen::Quaterniond ned_from_imu = Eigen::Quaterniond::Identity();
  Eigen::Matrix3d attitude_covariance_in_ned_rad2 = Eigen::Matrix3d::Zero();
  Eigen::Vector3d gyro_bias_in_imu_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_in_imu_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_in_ned_m_s = Eigen::Vector3d::Zero();  // GNSS mode, else zero
  Eigen::Vector3d position_in_ned_m = Eigen::Vector3d::Zero();    // GNSS mode, else zero
};

// What happened to the samples of one input stream before the filter.
struct InputCounts {
  std::int64_t used = 0;
  std::int64_t other_instance = 0;  // belong to another sensor instance (not an error)
  std::int64_t rejected = 0;        // non-finite values, time not increasing, fix type too low
};

// What happened to the updates of one measurement type.
struct UpdateCounts {
  std::int64_t used = 0;
  std::int64_t rejected_gate = 0;     // innovation outside the chi-square gate
  std::int64_t rejected_dynamic = 0;  // levelling only: | |f| - g | above accel_norm_gate_m_s2
  std::int64_t skipped = 0;  // not applicable: outside the IMU time span, field too vertical,
                             // too slow or turning (course), value missing, levelling held off
                             // after a rejection (accel_holdoff_s)
};

struct FilterReport {
  int state_size = 0;  // 9 (attitude, biases) or 15 (plus velocity, position)
  InputCounts imu;
  InputCounts mag;
  InputCounts gnss;
  std::int64_t imu_gaps = 0;  // steps longer than max_imu_gap_s (integrated anyway)
  std::int64_t epochs = 0;
  bool alignment_static = false;        // the alignment window looked static
  bool yaw_from_magnetometer = false;   // the initial yaw came from the magnetometer
  bool has_origin = false;              // GNSS mode: the local origin below is set
  Geodetic origin;                      // GNSS mode: first GNSS fix used (ned origin)
  double chi_square_threshold_1 = 0.0;  // gate of 1-D updates (heading)
  double chi_square_threshold_3 = 0.0;  // gate of 3-D updates (levelling, GNSS)
  UpdateCounts accel_leveling;
  UpdateCounts mag_heading;
  UpdateCounts gnss_position;
  UpdateCounts gnss_velocity;
  UpdateCounts gnss_course;
  std::vector<std::string> warnings;  // each names the sample index and time
};

struct AttitudeFilterResult {
  std::vector<AttitudeEstimate> smoothed;         // at every n-th IMU sample (options)
  std::vector<AttitudeEstimate> forward_epochs;   // forward filter, a posteriori, every epoch
  std::vector<AttitudeEstimate> smoothed_epochs;  // smoother at the same epochs
  FilterReport report;
};

}  // namespace boresight

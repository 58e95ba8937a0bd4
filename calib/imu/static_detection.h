// Detection of static periods (the box at rest) in an IMU stream, by the sliding-window standard
// deviation of the gyro and the accelerometer.
//
// Frames and units: `imu`; gyro in rad/s, specific force in m/s^2; times t_log_s (logger clock).
// A sample is static when, in the window of window_s centred on it, the total standard deviation
// sqrt(var_x + var_y + var_z) of the gyro and of the accelerometer are both below their
// thresholds and the mean rotation rate is below max_mean_gyro_rad_s (a turntable spinning at a
// constant rate is not at rest). Consecutive static samples form an interval; intervals shorter
// than min_duration_s are counted but not returned; a gap in the time stamps longer than
// max_gap_s ends an interval.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "calib/geometry/angles.h"
#include "calib/imu/sensor_log.h"

namespace boresight {

struct StaticDetectionOptions {
  double window_s = 1.0;                              // sliding window length, centred
  double gyro_std_threshold_rad_s = RadFromDeg(0.5);  // max total gyro std in the window
  double accel_std_threshold_m_s2 = 0.15;             // max total accel std in the window
  double max_mean_gyro_rad_s = RadFromDeg(10.0);      // max |mean gyro| (bias included)
  double min_duration_s = 2.0;                        // shorter static intervals are dropped
  double max_gap_s = 0.1;                             // a longer time-stamp gap ends an interval
  int imu_instance = 0;                               // samples of other instances are ignored
};

// One static interval: samples [first_index, end_index) of the IMU vector given.
struct StaticInterval {
  std::size_t first_index = 0;
  std::size_t end_index = 0;  // one past the last sample
  double start_t_log_s = 0.0;
  double end_t_log_s = 0.0;
  std::int64_t sample_count = 0;
  Eigen::Vector3d mean_gyro_in_imu_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_accel_in_imu_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_std_in_imu_rad_s = Eigen::Vector3d::Zero();  // per axis, sample std
  Eigen::Vector3d accel_std_in_imu_m_s2 = Eigen::Vector3d::Zero();  // per axis, sample std
};

struct StaticDetectionResult {
  std::vector<StaticInterval> intervals;
  std::int64_t short_intervals_dropped = 0;  // static runs shorter than min_duration_s
  std::int64_t samples_of_other_instances = 0;
  std::int64_t gaps = 0;  // time-stamp gaps longer than max_gap_s
};

// Finds the static intervals. The IMU samples must be in time order (samples of other instances
// are skipped and counted); throws std::invalid_argument naming the index when the time of the
// chosen instance goes backwards or an option is not positive.
StaticDetectionResult DetectStaticIntervals(const std::vector<ImuSample>& imu,
                                            const StaticDetectionOptions& options = {});

// Mean and per-axis sample standard deviation of the samples [first, end) of the chosen
// instance, filled into an interval. Throws std::invalid_argument when it holds no sample.
StaticInterval SummariseInterval(const std::vector<ImuSample>& imu, std::size_t first_index,
                                 std::size_t end_index, int imu_instance = 0);

}  // namespace boresight

// Calibration of the gyro bias and of the accelerometer bias and scale factors from static
// periods of the log itself, and its application to IMU samples.
//
// Frames and units: `imu`; gyro rad/s, specific force m/s^2.
// Gyro: measured = true + bias. The bias is the mean gyro over static periods. It contains the
// Earth rate projected on the imu axes (at most 7.3e-5 rad/s = 0.0042 deg/s), which the
// calibration cannot separate without a known heading.
// Accelerometer (multi-position calibration, per axis): calibrated = scale .* (raw - bias), with
// scale and bias 3-vectors (no cross-axis terms). In each static pose the calibrated specific
// force must have the magnitude of gravity; the six parameters minimise
//   sum over poses of ( |scale .* (mean_raw_pose - bias)| - g )^2
// by Gauss-Newton from scale = 1, bias = 0. It needs at least six poses spread over different
// orientations (ideally each axis up and down); the fit throws when the poses do not determine
// all six parameters.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "calib/imu/sensor_log.h"
#include "calib/imu/static_detection.h"

namespace boresight {

inline constexpr double kStandardGravity_m_s2 = 9.80665;

struct GyroBiasEstimate {
  Eigen::Vector3d bias_in_imu_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_rad_s = Eigen::Vector3d::Zero();  // 1-sigma of the mean (white noise)
  Eigen::Vector3d spread_between_intervals_rad_s = Eigen::Vector3d::Zero();  // std of the
                                                                             // interval means
  std::int64_t interval_count = 0;
  std::int64_t sample_count = 0;
};

// Sample-count weighted mean of the intervals' mean gyro. Throws std::invalid_argument when
// there is no interval.
GyroBiasEstimate EstimateGyroBias(const std::vector<StaticInterval>& intervals);

struct AccelCalibrationOptions {
  double gravity_m_s2 = kStandardGravity_m_s2;  // local gravity magnitude
  int min_poses = 6;                            // fewer poses throw
  int max_iterations = 50;                      // Gauss-Newton iterations
  double max_condition_number = 1e6;            // of the normal matrix; larger throws
};

struct AccelCalibration {
  Eigen::Vector3d bias_in_imu_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  Eigen::Vector3d bias_sigma_m_s2 = Eigen::Vector3d::Zero();  // from the fit's residuals
  Eigen::Vector3d scale_sigma = Eigen::Vector3d::Zero();
  std::vector<double> residual_per_pose_m_s2;  // |calibrated| - g per pose
  double rms_residual_m_s2 = 0.0;
  int iterations = 0;
};

// Multi-position fit from the mean raw specific force of each static pose. Throws
// std::invalid_argument with fewer than options.min_poses poses, std::runtime_error when the
// poses do not determine the six parameters (condition number) or the fit does not converge.
AccelCalibration CalibrateAccelerometer(const std::vector<Eigen::Vector3d>& mean_accel_in_imu_m_s2,
                                        const AccelCalibrationOptions& options = {});
// Same, from static intervals (their mean accelerations).
AccelCalibration CalibrateAccelerometer(const std::vector<StaticInterval>& intervals,
                                        const AccelCalibrationOptions& options = {});

// What is applied to the samples before an attitude method.
struct ImuCalibration {
  Eigen::Vector3d gyro_bias_in_imu_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_in_imu_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_scale = Eigen::Vector3d::Ones();
};

// gyro - gyro_bias and accel_scale .* (accel - accel_bias), other fields unchanged.
ImuSample ApplyImuCalibration(const ImuCalibration& calibration, const ImuSample& raw);
std::vector<ImuSample> ApplyImuCalibration(const ImuCalibration& calibration,
                                           const std::vector<ImuSample>& raw);

}  // namespace boresight

#include "calib/imu/imu_calibration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace boresight {

GyroBiasEstimate EstimateGyroBias(const std::vector<StaticInterval>& intervals) {
  if (intervals.empty()) {
    throw std::invalid_argument("EstimateGyroBias: no static interval");
  }
  GyroBiasEstimate estimate;
  Eigen::Vector3d weighted_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d noise_variance_sum = Eigen::Vector3d::Zero();  // sum of n * std^2
  for (const StaticInterval& interval : intervals) {
    const double n = static_cast<double>(interval.sample_count);
    weighted_sum += n * interval.mean_gyro_in_imu_rad_s;
    noise_variance_sum += n * interval.gyro_std_in_imu_rad_s.cwiseAbs2();
    estimate.sample_count += interval.sample_count;
  }
  estimate.interval_count = static_cast<std::int64_t>(intervals.size());
  const double total = static_cast<double>(estimate.sample_count);
  if (!(total > 0.0)) throw std::invalid_argument("EstimateGyroBias: intervals hold no sample");
  estimate.bias_in_imu_rad_s = weighted_sum / total;
  // White-noise sigma of the mean: pooled sample variance / total count.
  estimate.sigma_rad_s = (noise_variance_sum / total / total).cwiseSqrt();
  if (intervals.size() > 1) {
    Eigen::Vector3d spread = Eigen::Vector3d::Zero();
    for (const StaticInterval& interval : intervals) {
      spread += (interval.mean_gyro_in_imu_rad_s - estimate.bias_in_imu_rad_s).cwiseAbs2();
    }
    estimate.spread_between_intervals_rad_s =
        (spread / static_cast<double>(intervals.size() - 1)).cwiseSqrt();
  }
  return estimate;
}

AccelCalibration CalibrateAccelerometer(const std::vector<Eigen::Vector3d>& mean_accel_in_imu_m_s2,
                                        const AccelCalibrationOptions& options) {
  const int poses = static_cast<int>(mean_accel_in_imu_m_s2.size());
  if (poses < options.min_poses || poses < 6) {
    throw std::invalid_argument("CalibrateAccelerometer: " + std::to_string(poses) +
                                " static poses, at least " +
                                std::to_string(std::max(6, options.min_poses)) + " needed");
  }
  // Parameters x = (scale_x, scale_y, scale_z, bias_x, bias_y, bias_z).
  Eigen::Matrix<double, 6, 1> x;
  x << 1.0, 1.0, 1.0, 0.0, 0.0, 0.0;
  AccelCalibration result;
  Eigen::Matrix<double, 6, 6> normal;
  Eigen::VectorXd residual(poses);
  bool converged = false;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    Eigen::MatrixXd jacobian(poses, 6);
    for (int i = 0; i < poses; ++i) {
      const Eigen::Vector3d centred = mean_accel_in_imu_m_s2[i] - x.tail<3>();
      const Eigen::Vector3d calibrated = x.head<3>().cwiseProduct(centred);
      const double norm = calibrated.norm();
      if (!(norm > 0.0)) throw std::runtime_error("CalibrateAccelerometer: zero specific force");
      residual(i) = norm - options.gravity_m_s2;
      const Eigen::Vector3d unit = calibrated / norm;
      jacobian.block<1, 3>(i, 0) = unit.cwiseProduct(centred).transpose();
      jacobian.block<1, 3>(i, 3) = -unit.cwiseProduct(x.head<3>()).transpose();
    }
    normal = jacobian.transpose() * jacobian;
    const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(normal);
    const double smallest = svd.singularValues()(5);
    const double condition = smallest > 0.0 ? svd.singularValues()(0) / smallest
                                            : std::numeric_limits<double>::infinity();
    if (!(condition < options.max_condition_number)) {
      throw std::runtime_error(
          "CalibrateAccelerometer: the static poses do not determine scale and bias (condition "
          "number " +
          std::to_string(condition) + "); use poses with each axis up and down");
    }
    const Eigen::Matrix<double, 6, 1> step = normal.ldlt().solve(-jacobian.transpose() * residual);
    x += step;
    result.iterations = iteration + 1;
    if (step.norm() < 1e-12 * (1.0 + x.norm())) {
      converged = true;
      break;
    }
  }
  if (!converged) {
    throw std::runtime_error("CalibrateAccelerometer: no convergence in " +
                             std::to_string(options.max_iterations) + " iterations");
  }
  result.scale = x.head<3>();
  result.bias_in_imu_m_s2 = x.tail<3>();
  result.residual_per_pose_m_s2.resize(poses);
  double sum_sq = 0.0;
  for (int i = 0; i < poses; ++i) {
    const double r =
        result.scale.cwiseProduct(mean_accel_in_imu_m_s2[i] - result.bias_in_imu_m_s2).norm() -
        options.gravity_m_s2;
    result.residual_per_pose_m_s2[i] = r;
    sum_sq += r * r;
  }
  result.rms_residual_m_s2 = std::sqrt(sum_sq / poses);
  if (poses > 6) {
    const double variance = sum_sq / (poses - 6);
    const Eigen::Matrix<double, 6, 6> covariance = variance * normal.inverse();
    result.scale_sigma = covariance.diagonal().head<3>().cwiseSqrt();
    result.bias_sigma_m_s2 = covariance.diagonal().tail<3>().cwiseSqrt();
  }
  return result;
}

AccelCalibration CalibrateAccelerometer(const std::vector<StaticInterval>& intervals,
                                        const AccelCalibrationOptions& options) {
  std::vector<Eigen::Vector3d> means;
  means.reserve(intervals.size());
  for (const StaticInterval& interval : intervals) means.push_back(interval.mean_accel_in_imu_m_s2);
  return CalibrateAccelerometer(means, options);
}

ImuSample ApplyImuCalibration(const ImuCalibration& calibration, const ImuSample& raw) {
  ImuSample calibrated = raw;
  calibrated.gyro_in_imu_rad_s = raw.gyro_in_imu_rad_s - calibration.gyro_bias_in_imu_rad_s;
  calibrated.accel_in_imu_m_s2 = calibration.accel_scale.cwiseProduct(
      raw.accel_in_imu_m_s2 - calibration.accel_bias_in_imu_m_s2);
  return calibrated;
}

std::vector<ImuSample> ApplyImuCalibration(const ImuCalibration& calibration,
                                           const std::vector<ImuSample>& raw) {
  std::vector<ImuSample> calibrated;
  calibrated.reserve(raw.size());
  for (const ImuSample& sample : raw)
    calibrated.push_back(ApplyImuCalibration(calibration, sample));
  return calibrated;
}

}  // namespace boresight

#include "calib/imu/filter_alignment.h"

#include <cmath>
#include <stdexcept>

#include "calib/geometry/rotation.h"

namespace boresight {
namespace {

struct WindowStatistics {
  Eigen::Vector3d gyro_mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_mean = Eigen::Vector3d::Zero();
  double gyro_std_max = 0.0;
  double accel_std_max = 0.0;
  int samples = 0;
};

WindowStatistics Statistics(const std::vector<ImuSample>& imu, double t_end_s) {
  WindowStatistics s;
  Eigen::Vector3d gyro_sq = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_sq = Eigen::Vector3d::Zero();
  for (const ImuSample& sample : imu) {
    if (s.samples > 0 && sample.t_log_s > t_end_s) break;
    s.gyro_mean += sample.gyro_in_imu_rad_s;
    s.accel_mean += sample.accel_in_imu_m_s2;
    gyro_sq += sample.gyro_in_imu_rad_s.cwiseAbs2();
    accel_sq += sample.accel_in_imu_m_s2.cwiseAbs2();
    ++s.samples;
  }
  const double n = s.samples;
  s.gyro_mean /= n;
  s.accel_mean /= n;
  if (s.samples > 1) {
    const double scale = n / (n - 1.0);
    s.gyro_std_max =
        std::sqrt(std::max(0.0, ((gyro_sq / n - s.gyro_mean.cwiseAbs2()) * scale).maxCoeff()));
    s.accel_std_max =
        std::sqrt(std::max(0.0, ((accel_sq / n - s.accel_mean.cwiseAbs2()) * scale).maxCoeff()));
  }
  return s;
}

}  // namespace

InitialAlignment AlignAtStart(const FilterInputs& inputs, const AttitudeFilterOptions& options) {
  const double t0_s = inputs.imu.front().t_log_s;
  const double t_end_s = t0_s + options.alignment_duration_s;
  const WindowStatistics stats = Statistics(inputs.imu, t_end_s);
  const double force_norm = stats.accel_mean.norm();
  if (!(force_norm > 0.1 * options.gravity_m_s2)) {
    throw std::invalid_argument("attitude filter alignment: mean specific force of the first " +
                                std::to_string(options.alignment_duration_s) + " s is " +
                                std::to_string(force_norm) +
                                " m/s^2, far from gravity: cannot level");
  }
  InitialAlignment out;
  out.imu_samples = stats.samples;
  out.is_static = stats.gyro_std_max <= options.alignment_max_gyro_std_rad_s &&
                  stats.accel_std_max <= options.alignment_max_accel_std_m_s2;

  // Down in imu is -f / |f|; its components are (-sin pitch, sin roll cos pitch, cos roll cos
  // pitch).
  const Eigen::Vector3d down_in_imu = -stats.accel_mean / force_norm;
  YawPitchRoll angles;
  angles.roll_rad = std::atan2(down_in_imu.y(), down_in_imu.z());
  angles.pitch_rad = std::atan2(-down_in_imu.x(), std::hypot(down_in_imu.y(), down_in_imu.z()));
  angles.yaw_rad = options.initial_yaw_rad;

  // Yaw from the mean magnetometer sample of the window (or the first sample after it).
  Eigen::Vector3d mag_sum = Eigen::Vector3d::Zero();
  int mag_count = 0;
  for (const MagSample& m : inputs.mag) {
    if (mag_count > 0 && m.t_log_s > t_end_s) break;
    mag_sum += m.mag_in_imu_gauss;
    ++mag_count;
  }
  if (mag_count > 0) {
    YawPitchRoll level = angles;
    level.yaw_rad = 0.0;
    const Eigen::Vector3d mag_in_level = NedFromBody(level) * mag_sum;
    if (std::hypot(mag_in_level.x(), mag_in_level.y()) >
        options.mag_min_horizontal_ratio * mag_in_level.norm()) {
      angles.yaw_rad =
          options.magnetic_declination_rad - std::atan2(mag_in_level.y(), mag_in_level.x());
      out.yaw_from_magnetometer = true;
    }
  }
  out.state.ned_from_imu = Eigen::Quaterniond(NedFromBody(angles)).normalized();

  const GyroNoise& gyro = options.imu_noise.gyro;
  const AccelNoise& accel = options.imu_noise.accel;
  double gyro_bias_sigma = gyro.turn_on_bias_sigma_rad_s;
  if (out.is_static) {
    out.state.gyro_bias_in_imu_rad_s = stats.gyro_mean;
    out.state.accel_bias_in_imu_m_s2 =
        (force_norm - options.gravity_m_s2) * stats.accel_mean / force_norm;
    gyro_bias_sigma = options.initial_gyro_bias_sigma_rad_s;
  }

  auto& p = out.covariance;
  p.setZero();
  const Eigen::Matrix3d bias_cov =
      accel.turn_on_bias_sigma_m_s2 * accel.turn_on_bias_sigma_m_s2 * Eigen::Matrix3d::Identity();
  p.block<3, 3>(kGyroBiasErrorIndex, kGyroBiasErrorIndex) =
      gyro_bias_sigma * gyro_bias_sigma * Eigen::Matrix3d::Identity();
  p.block<3, 3>(kAccelBiasErrorIndex, kAccelBiasErrorIndex) = bias_cov;
  p(kAttitudeErrorIndex + 2, kAttitudeErrorIndex + 2) =
      options.initial_yaw_sigma_rad * options.initial_yaw_sigma_rad;
  if (out.is_static) {
    // Levelling makes the measured mean force consistent with the nominal state, so the true
    // errors obey -[g]x dtheta + ned_from_imu * dbias = 0 (filter_measurements.h): the tilt error
    // is the horizontal bias divided by g, dtheta = J dbias. Without this correlation the filter
    // would "learn" tilt from nothing while its nominal attitude moves.
    const Eigen::Matrix3d r = out.state.ned_from_imu.toRotationMatrix();
    Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
    j.row(0) = r.row(1) / options.gravity_m_s2;   // dtheta_north = (R dbias)_east / g
    j.row(1) = -r.row(0) / options.gravity_m_s2;  // dtheta_east = -(R dbias)_north / g
    const double noise_rad =
        stats.accel_std_max / std::sqrt(static_cast<double>(stats.samples)) / options.gravity_m_s2;
    const double level2 = noise_rad * noise_rad;
    p.block<2, 2>(kAttitudeErrorIndex, kAttitudeErrorIndex) =
        (j * bias_cov * j.transpose()).topLeftCorner<2, 2>() + level2 * Eigen::Matrix2d::Identity();
    p.block<3, 3>(kAttitudeErrorIndex, kAccelBiasErrorIndex) = j * bias_cov;
    p.block<3, 3>(kAccelBiasErrorIndex, kAttitudeErrorIndex) = (j * bias_cov).transpose();
  } else {
    const double tilt2 = options.initial_tilt_sigma_rad * options.initial_tilt_sigma_rad;
    p(kAttitudeErrorIndex + 0, kAttitudeErrorIndex + 0) = tilt2;
    p(kAttitudeErrorIndex + 1, kAttitudeErrorIndex + 1) = tilt2;
  }

  // Velocity and position (GNSS mode): the first fix, its sigma grown by the initial velocity
  // uncertainty over the time until it.
  double velocity_sigma = options.initial_velocity_sigma_m_s;
  Eigen::Vector3d position_sigma = Eigen::Vector3d::Constant(1e3);
  if (!inputs.gnss.empty()) {
    const FilterGnssFix& fix = inputs.gnss.front();
    const double dt_s = std::abs(fix.t_log_s - t0_s);
    const Eigen::Vector3d lever_in_ned_m = out.state.ned_from_imu * options.antenna_in_imu_m;
    out.state.position_in_ned_m = fix.antenna_in_ned_m - lever_in_ned_m;
    if (fix.has_velocity && dt_s < 1.0) {
      out.state.velocity_in_ned_m_s = fix.antenna_velocity_in_ned_m_s;
      velocity_sigma = options.gnss_velocity_sigma_m_s + options.initial_velocity_sigma_m_s * dt_s;
    }
    position_sigma = (fix.position_sigma_in_ned_m.cwiseAbs2() +
                      Eigen::Vector3d::Constant(velocity_sigma * velocity_sigma * dt_s * dt_s))
                         .cwiseSqrt();
  }
  p.block<3, 3>(kVelocityErrorIndex, kVelocityErrorIndex) =
      velocity_sigma * velocity_sigma * Eigen::Matrix3d::Identity();
  p.block<3, 3>(kPositionErrorIndex, kPositionErrorIndex) = position_sigma.cwiseAbs2().asDiagonal();
  return out;
}

}  // namespace boresight

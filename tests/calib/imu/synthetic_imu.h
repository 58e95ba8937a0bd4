// Noise-free and noisy synthetic IMU, magnetometer and GNSS samples from a known attitude, for
// the tests of calib/imu. Frames: ned_from_imu; at rest the accelerometer reads f = -g in ned.
#pragma once

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "calib/geometry/rotation.h"
#include "calib/imu/sensor_log.h"

namespace boresight::testing {

inline constexpr double kGravity_m_s2 = 9.80665;

// A motion: attitude, body rate and acceleration of the box in ned (not specific force) at t.
struct Motion {
  std::function<Eigen::Quaterniond(double)> ned_from_imu;
  std::function<Eigen::Vector3d(double)> gyro_in_imu_rad_s;
  std::function<Eigen::Vector3d(double)> acceleration_in_ned_m_s2;
};

// Specific force in imu: ned_from_imu^-1 (a - g), g = (0, 0, +g) in ned.
inline Eigen::Vector3d SpecificForceInImu(const Eigen::Quaterniond& ned_from_imu,
                                          const Eigen::Vector3d& acceleration_in_ned_m_s2) {
  return ned_from_imu.conjugate() *
         (acceleration_in_ned_m_s2 - Eigen::Vector3d(0.0, 0.0, kGravity_m_s2));
}

struct ImuErrors {
  Eigen::Vector3d gyro_bias_in_imu_rad_s = Eigen::Vector3d::Zero();
  double gyro_noise_rad_s = 0.0;  // per-sample sigma
  Eigen::Vector3d accel_bias_in_imu_m_s2 = Eigen::Vector3d::Zero();
  double accel_noise_m_s2 = 0.0;
};

inline std::vector<ImuSample> SimulateImu(const Motion& motion, double start_s, double end_s,
                                          double rate_hz, const ImuErrors& errors = {},
                                          unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto noise = [&](double sigma) {
    return Eigen::Vector3d(sigma * normal(rng), sigma * normal(rng), sigma * normal(rng));
  };
  std::vector<ImuSample> imu;
  const long count = std::lround((end_s - start_s) * rate_hz);
  imu.reserve(static_cast<std::size_t>(count) + 1);
  for (long i = 0; i <= count; ++i) {
    const double t = start_s + static_cast<double>(i) / rate_hz;
    ImuSample sample;
    sample.t_log_s = t;
    sample.gyro_in_imu_rad_s = motion.gyro_in_imu_rad_s(t) + errors.gyro_bias_in_imu_rad_s +
                               noise(errors.gyro_noise_rad_s);
    sample.accel_in_imu_m_s2 =
        SpecificForceInImu(motion.ned_from_imu(t), motion.acceleration_in_ned_m_s2(t)) +
        errors.accel_bias_in_imu_m_s2 + noise(errors.accel_noise_m_s2);
    imu.push_back(sample);
  }
  return imu;
}

// Earth field in ned from horizontal strength, inclination-free vertical part and declination.
inline Eigen::Vector3d FieldInNedGauss(double horizontal_gauss, double vertical_gauss,
                                       double declination_rad) {
  return {horizontal_gauss * std::cos(declination_rad),
          horizontal_gauss * std::sin(declination_rad), vertical_gauss};
}

inline std::vector<MagSample> SimulateMag(const Motion& motion, double start_s, double end_s,
                                          double rate_hz,
                                          const Eigen::Vector3d& field_in_ned_gauss) {
  std::vector<MagSample> mag;
  const long count = std::lround((end_s - start_s) * rate_hz);
  for (long i = 0; i <= count; ++i) {
    const double t = start_s + static_cast<double>(i) / rate_hz;
    MagSample sample;
    sample.t_log_s = t;
    sample.mag_in_imu_gauss = motion.ned_from_imu(t).conjugate() * field_in_ned_gauss;
    mag.push_back(sample);
  }
  return mag;
}

// A constant attitude.
inline Motion StillMotion(const Eigen::Quaterniond& ned_from_imu) {
  return {[=](double) { return ned_from_imu; },
          [](double) -> Eigen::Vector3d { return Eigen::Vector3d::Zero(); },
          [](double) -> Eigen::Vector3d { return Eigen::Vector3d::Zero(); }};
}

}  // namespace boresight::testing

#include "calib/imu/strapdown.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "calib/geometry/rotation.h"

namespace boresight {
namespace {

void CheckStep(double dt_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0.0) {
    throw std::invalid_argument("strapdown: time step must be finite and positive, got " +
                                std::to_string(dt_s) + " s");
  }
}

}  // namespace

Eigen::Vector3d EarthRateInNedRad_s(double latitude_rad) {
  return kEarthRateRad_s * Eigen::Vector3d(std::cos(latitude_rad), 0.0, -std::sin(latitude_rad));
}

Eigen::Vector3d RotationIncrementRad(const Eigen::Vector3d& gyro_start_in_imu_rad_s,
                                     const Eigen::Vector3d& gyro_end_in_imu_rad_s, double dt_s,
                                     bool coning_correction) {
  CheckStep(dt_s);
  Eigen::Vector3d phi_rad = 0.5 * (gyro_start_in_imu_rad_s + gyro_end_in_imu_rad_s) * dt_s;
  if (coning_correction) {
    phi_rad += (dt_s * dt_s / 12.0) * gyro_start_in_imu_rad_s.cross(gyro_end_in_imu_rad_s);
  }
  return phi_rad;
}

Eigen::Vector3d RotationIncrementRad(const Eigen::Vector3d& gyro_previous_in_imu_rad_s,
                                     double previous_dt_s,
                                     const Eigen::Vector3d& gyro_start_in_imu_rad_s,
                                     const Eigen::Vector3d& gyro_end_in_imu_rad_s, double dt_s,
                                     bool coning_correction) {
  if (!std::isfinite(previous_dt_s) || previous_dt_s <= 0.0) {
    throw std::invalid_argument("strapdown: previous time step must be finite and positive, got " +
                                std::to_string(previous_dt_s) + " s");
  }
  CheckStep(dt_s);
  // Integral over [0, T] of the quadratic through (-h, w_prev), (0, w0), (T, w1).
  const double h = previous_dt_s;
  const double t = dt_s;
  const double weight_previous = -t * t * t / (6.0 * h * (h + t));
  const double weight_start = t * t / (6.0 * h) + t / 2.0;
  const double weight_end = (t * t / 3.0 + h * t / 2.0) / (t + h);
  Eigen::Vector3d phi_rad = weight_previous * gyro_previous_in_imu_rad_s +
                            weight_start * gyro_start_in_imu_rad_s +
                            weight_end * gyro_end_in_imu_rad_s;
  if (coning_correction) {
    phi_rad += (dt_s * dt_s / 12.0) * gyro_start_in_imu_rad_s.cross(gyro_end_in_imu_rad_s);
  }
  return phi_rad;
}

Eigen::Quaterniond ApplyRotationIncrement(const Eigen::Quaterniond& ned_from_imu_start,
                                          const Eigen::Vector3d& rotation_increment_in_imu_rad,
                                          double dt_s, const StrapdownOptions& options) {
  if (dt_s > options.max_step_s) {
    throw std::invalid_argument("strapdown: gap of " + std::to_string(dt_s) +
                                " s exceeds max_step_s = " + std::to_string(options.max_step_s));
  }
  Eigen::Quaterniond ned_from_imu =
      ned_from_imu_start * QuaternionFromRotationVector(rotation_increment_in_imu_rad);
  if (options.use_earth_rate) {
    const Eigen::Vector3d earth_rotation_in_ned_rad =
        EarthRateInNedRad_s(options.latitude_rad) * dt_s;
    ned_from_imu = QuaternionFromRotationVector(-earth_rotation_in_ned_rad) * ned_from_imu;
  }
  return ned_from_imu.normalized();
}

Eigen::Quaterniond PropagateNedFromImu(const Eigen::Quaterniond& ned_from_imu_start,
                                       const Eigen::Vector3d& gyro_start_in_imu_rad_s,
                                       const Eigen::Vector3d& gyro_end_in_imu_rad_s, double dt_s,
                                       const StrapdownOptions& options) {
  const Eigen::Vector3d phi_rad = RotationIncrementRad(
      gyro_start_in_imu_rad_s, gyro_end_in_imu_rad_s, dt_s, options.coning_correction);
  return ApplyRotationIncrement(ned_from_imu_start, phi_rad, dt_s, options);
}

Strapdown::Strapdown(const StrapdownOptions& options) : options_(options) {}

void Strapdown::Reset(double t_log_s, const Eigen::Quaterniond& ned_from_imu,
                      const Eigen::Vector3d& gyro_in_imu_rad_s) {
  initialised_ = true;
  t_log_s_ = t_log_s;
  ned_from_imu_ = ned_from_imu.normalized();
  last_gyro_in_imu_rad_s_ = gyro_in_imu_rad_s;
  has_previous_ = false;
}

void Strapdown::Update(double t_log_s, const Eigen::Vector3d& gyro_in_imu_rad_s) {
  if (!initialised_) throw std::logic_error("Strapdown::Update called before Reset");
  const double dt_s = t_log_s - t_log_s_;
  const Eigen::Vector3d phi_rad =
      has_previous_ && options_.quadratic_rate
          ? RotationIncrementRad(previous_gyro_in_imu_rad_s_, previous_dt_s_,
                                 last_gyro_in_imu_rad_s_, gyro_in_imu_rad_s, dt_s,
                                 options_.coning_correction)
          : RotationIncrementRad(last_gyro_in_imu_rad_s_, gyro_in_imu_rad_s, dt_s,
                                 options_.coning_correction);
  ned_from_imu_ = ApplyRotationIncrement(ned_from_imu_, phi_rad, dt_s, options_);
  has_previous_ = true;
  previous_dt_s_ = dt_s;
  previous_gyro_in_imu_rad_s_ = last_gyro_in_imu_rad_s_;
  t_log_s_ = t_log_s;
  last_gyro_in_imu_rad_s_ = gyro_in_imu_rad_s;
}

void Strapdown::SetNedFromImu(const Eigen::Quaterniond& ned_from_imu) {
  ned_from_imu_ = ned_from_imu.normalized();
}

std::vector<Eigen::Quaterniond> IntegrateGyros(const std::vector<ImuSample>& imu,
                                               const Eigen::Quaterniond& ned_from_imu_start,
                                               const Eigen::Vector3d& gyro_bias_in_imu_rad_s,
                                               const StrapdownOptions& options) {
  std::vector<Eigen::Quaterniond> ned_from_imu;
  if (imu.empty()) return ned_from_imu;
  ned_from_imu.reserve(imu.size());
  Strapdown strapdown(options);
  strapdown.Reset(imu.front().t_log_s, ned_from_imu_start,
                  imu.front().gyro_in_imu_rad_s - gyro_bias_in_imu_rad_s);
  ned_from_imu.push_back(strapdown.ned_from_imu());
  for (std::size_t i = 1; i < imu.size(); ++i) {
    try {
      strapdown.Update(imu[i].t_log_s, imu[i].gyro_in_imu_rad_s - gyro_bias_in_imu_rad_s);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument("IntegrateGyros: IMU sample " + std::to_string(i) + " (t_log_s " +
                                  std::to_string(imu[i].t_log_s) + "): " + error.what());
    }
    ned_from_imu.push_back(strapdown.ned_from_imu());
  }
  return ned_from_imu;
}

}  // namespace boresight

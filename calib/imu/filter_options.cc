#include "calib/imu/filter_options.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace boresight {
namespace {

void Require(bool ok, const char* field, const char* rule) {
  if (!ok) {
    throw std::invalid_argument(std::string("AttitudeFilterOptions.") + field + " " + rule);
  }
}

bool Positive(double x) { return std::isfinite(x) && x > 0.0; }
bool NonNegative(double x) { return std::isfinite(x) && x >= 0.0; }

}  // namespace

void ValidateAttitudeFilterOptions(const AttitudeFilterOptions& o) {
  const GyroNoise& g = o.imu_noise.gyro;
  const AccelNoise& a = o.imu_noise.accel;
  Require(Positive(g.noise_density_rad_s_sqrt_hz), "imu_noise.gyro.noise_density_rad_s_sqrt_hz",
          "must be > 0");
  Require(NonNegative(g.bias_instability_rad_s), "imu_noise.gyro.bias_instability_rad_s",
          "must be >= 0");
  Require(NonNegative(g.bias_random_walk_rad_s2_sqrt_hz),
          "imu_noise.gyro.bias_random_walk_rad_s2_sqrt_hz", "must be >= 0");
  Require(Positive(g.turn_on_bias_sigma_rad_s), "imu_noise.gyro.turn_on_bias_sigma_rad_s",
          "must be > 0");
  Require(Positive(a.noise_density_m_s2_sqrt_hz), "imu_noise.accel.noise_density_m_s2_sqrt_hz",
          "must be > 0");
  Require(NonNegative(a.bias_instability_m_s2), "imu_noise.accel.bias_instability_m_s2",
          "must be >= 0");
  Require(NonNegative(a.bias_random_walk_m_s3_sqrt_hz),
          "imu_noise.accel.bias_random_walk_m_s3_sqrt_hz", "must be >= 0");
  Require(Positive(a.turn_on_bias_sigma_m_s2), "imu_noise.accel.turn_on_bias_sigma_m_s2",
          "must be > 0");
  Require(Positive(o.bias_correlation_time_s), "bias_correlation_time_s", "must be > 0");
  Require(Positive(o.gravity_m_s2), "gravity_m_s2", "must be > 0");
  Require(Positive(o.max_imu_gap_s), "max_imu_gap_s", "must be > 0");
  Require(Positive(o.epoch_interval_s), "epoch_interval_s", "must be > 0");
  Require(o.output_every_n_imu_samples >= 1, "output_every_n_imu_samples", "must be >= 1");
  Require(NonNegative(o.alignment_duration_s), "alignment_duration_s", "must be >= 0");
  Require(Positive(o.alignment_max_gyro_std_rad_s), "alignment_max_gyro_std_rad_s", "must be > 0");
  Require(Positive(o.alignment_max_accel_std_m_s2), "alignment_max_accel_std_m_s2", "must be > 0");
  Require(std::isfinite(o.initial_yaw_rad), "initial_yaw_rad", "must be finite");
  Require(Positive(o.initial_tilt_sigma_rad), "initial_tilt_sigma_rad", "must be > 0");
  Require(Positive(o.initial_yaw_sigma_rad), "initial_yaw_sigma_rad", "must be > 0");
  Require(Positive(o.initial_gyro_bias_sigma_rad_s), "initial_gyro_bias_sigma_rad_s",
          "must be > 0");
  Require(Positive(o.initial_velocity_sigma_m_s), "initial_velocity_sigma_m_s", "must be > 0");
  Require(NonNegative(o.accel_motion_sigma_m_s2), "accel_motion_sigma_m_s2", "must be >= 0");
  Require(NonNegative(o.accel_holdoff_s), "accel_holdoff_s", "must be >= 0");
  Require(Positive(o.accel_norm_scale_m_s2), "accel_norm_scale_m_s2", "must be > 0");
  Require(Positive(o.accel_norm_gate_m_s2), "accel_norm_gate_m_s2", "must be > 0");
  Require(std::isfinite(o.magnetic_declination_rad), "magnetic_declination_rad", "must be finite");
  Require(Positive(o.mag_heading_sigma_rad), "mag_heading_sigma_rad", "must be > 0");
  Require(NonNegative(o.mag_min_horizontal_ratio) && o.mag_min_horizontal_ratio < 1.0,
          "mag_min_horizontal_ratio", "must be in [0, 1)");
  Require(Positive(o.gnss_horizontal_sigma_m), "gnss_horizontal_sigma_m", "must be > 0");
  Require(Positive(o.gnss_vertical_sigma_m), "gnss_vertical_sigma_m", "must be > 0");
  Require(Positive(o.gnss_velocity_sigma_m_s), "gnss_velocity_sigma_m_s", "must be > 0");
  Require(o.antenna_in_imu_m.allFinite(), "antenna_in_imu_m", "must be finite");
  Require(NonNegative(o.course_min_speed_m_s), "course_min_speed_m_s", "must be >= 0");
  Require(Positive(o.course_max_yaw_rate_rad_s), "course_max_yaw_rate_rad_s", "must be > 0");
  Require(Positive(o.course_sigma_rad), "course_sigma_rad", "must be > 0");
  Require(o.gate_probability > 0.0 && o.gate_probability < 1.0, "gate_probability",
          "must be in (0, 1)");
}

}  // namespace boresight

// Attitude time series of the IMU box and its interpolation at any time (exposures).
//
// Frames: ned_from_imu (Hamilton quaternion; `imu` x forward, y right, z down; local `ned`).
// Clock: t_log_s, the logger's monotonic clock in seconds.
// Attitude error: a rotation vector in ned, delta_in_ned_rad, defined by
//   ned_from_imu_true = exp(delta_in_ned_rad) * ned_from_imu_estimated,
// so its x and y components are the tilt errors about north and east and its z component the
// heading error (about down). `attitude_covariance_in_ned_rad2` is the 3x3 covariance of that
// vector; a method that gives no uncertainty fills it with NaN.
// Gyro bias: the estimated bias of the gyro in imu, rad/s (measured = true + bias).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace boresight {

struct AttitudeSample {
  double t_log_s = 0.0;
  Eigen::Quaterniond ned_from_imu = Eigen::Quaterniond::Identity();
  Eigen::Matrix3d attitude_covariance_in_ned_rad2 = Eigen::Matrix3d::Zero();
  Eigen::Vector3d gyro_bias_in_imu_rad_s = Eigen::Vector3d::Zero();

  // Per-axis 1-sigma of the attitude error (square roots of the covariance diagonal), rad.
  [[nodiscard]] Eigen::Vector3d SigmaInNedRad() const {
    return attitude_covariance_in_ned_rad2.diagonal().cwiseSqrt();
  }
};

// A strictly increasing series of attitude samples.
class AttitudeSeries {
 public:
  // Appends a sample. Throws std::invalid_argument when its time is not finite or not later than
  // the last sample's, or its quaternion is not finite or has zero norm. The quaternion is stored
  // normalised.
  void Append(const AttitudeSample& sample);
  void Reserve(std::size_t count) { samples_.reserve(count); }

  [[nodiscard]] const std::vector<AttitudeSample>& samples() const { return samples_; }
  [[nodiscard]] std::size_t size() const { return samples_.size(); }
  [[nodiscard]] bool empty() const { return samples_.empty(); }
  // Throws std::out_of_range on an empty series.
  [[nodiscard]] double start_t_log_s() const;
  [[nodiscard]] double end_t_log_s() const;

  // True when t_log_s + time_offset_s lies within [start, end].
  [[nodiscard]] bool Covers(double t_log_s, double time_offset_s = 0.0) const;

  // The attitude at t = t_log_s + time_offset_s (the convention t_exposure_log = t_event_log +
  // time_offset_s). Between samples a and b at fraction u = (t - t_a) / (t_b - t_a):
  //   ned_from_imu   slerp(q_a, q_b, u) along the short arc
  //   covariance     S R S with S = diag(sigma), sigma = (1 - u) sigma_a + u sigma_b per axis
  //                  (so each sigma is linear in time) and R = (1 - u) R_a + u R_b the linearly
  //                  interpolated correlation matrix (positive semi-definite by construction)
  //   gyro bias      linear
  // The returned sample's t_log_s is t. Exactly at a sample time the sample itself is returned.
  // Throws std::out_of_range (naming t and the covered span) outside [start, end] or on an
  // empty series.
  [[nodiscard]] AttitudeSample At(double t_log_s, double time_offset_s = 0.0) const;

 private:
  std::vector<AttitudeSample> samples_;
};

// Slerp along the short arc from a (u = 0) to b (u = 1).
Eigen::Quaterniond SlerpShortArc(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b,
                                 double u);

}  // namespace boresight

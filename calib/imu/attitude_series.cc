#include "calib/imu/attitude_series.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace boresight {
namespace {

// Correlation matrix of a covariance; axes with zero sigma get a unit diagonal and zero
// correlations. NaN propagates.
Eigen::Matrix3d Correlation(const Eigen::Matrix3d& covariance, const Eigen::Vector3d& sigma) {
  Eigen::Matrix3d correlation = Eigen::Matrix3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      if (r == c) {
        if (std::isnan(sigma(r))) correlation(r, c) = sigma(r);
        continue;
      }
      const double denominator = sigma(r) * sigma(c);
      correlation(r, c) = denominator > 0.0         ? covariance(r, c) / denominator
                          : std::isnan(denominator) ? denominator
                                                    : 0.0;
    }
  }
  return correlation;
}

Eigen::Matrix3d InterpolateCovariance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b,
                                      double u) {
  const Eigen::Vector3d sigma_a = a.diagonal().cwiseSqrt();
  const Eigen::Vector3d sigma_b = b.diagonal().cwiseSqrt();
  const Eigen::Vector3d sigma = (1.0 - u) * sigma_a + u * sigma_b;
  const Eigen::Matrix3d correlation =
      (1.0 - u) * Correlation(a, sigma_a) + u * Correlation(b, sigma_b);
  return sigma.asDiagonal() * correlation * sigma.asDiagonal();
}

}  // namespace

Eigen::Quaterniond SlerpShortArc(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b,
                                 double u) {
  Eigen::Quaterniond b_near = b;
  if (a.dot(b) < 0.0) b_near.coeffs() = -b.coeffs();
  return a.slerp(u, b_near).normalized();
}

void AttitudeSeries::Append(const AttitudeSample& sample) {
  if (!std::isfinite(sample.t_log_s)) {
    throw std::invalid_argument("AttitudeSeries: sample time is not finite");
  }
  if (!samples_.empty() && !(sample.t_log_s > samples_.back().t_log_s)) {
    throw std::invalid_argument("AttitudeSeries: sample at t_log_s " +
                                std::to_string(sample.t_log_s) + " is not after the last one at " +
                                std::to_string(samples_.back().t_log_s));
  }
  const double norm = sample.ned_from_imu.norm();
  if (!std::isfinite(norm) || norm < 1e-12) {
    throw std::invalid_argument("AttitudeSeries: quaternion at t_log_s " +
                                std::to_string(sample.t_log_s) + " is not a rotation");
  }
  samples_.push_back(sample);
  samples_.back().ned_from_imu.normalize();
}

double AttitudeSeries::start_t_log_s() const {
  if (samples_.empty()) throw std::out_of_range("AttitudeSeries: empty series");
  return samples_.front().t_log_s;
}

double AttitudeSeries::end_t_log_s() const {
  if (samples_.empty()) throw std::out_of_range("AttitudeSeries: empty series");
  return samples_.back().t_log_s;
}

bool AttitudeSeries::Covers(double t_log_s, double time_offset_s) const {
  const double t = t_log_s + time_offset_s;
  return !samples_.empty() && t >= samples_.front().t_log_s && t <= samples_.back().t_log_s;
}

AttitudeSample AttitudeSeries::At(double t_log_s, double time_offset_s) const {
  const double t = t_log_s + time_offset_s;
  if (!Covers(t_log_s, time_offset_s)) {
    throw std::out_of_range("AttitudeSeries: t_log_s " + std::to_string(t) + " outside the series" +
                            (samples_.empty()
                                 ? std::string(" (empty)")
                                 : " [" + std::to_string(samples_.front().t_log_s) + ", " +
                                       std::to_string(samples_.back().t_log_s) + "]"));
  }
  const auto after = std::lower_bound(
      samples_.begin(), samples_.end(), t,
      [](const AttitudeSample& sample, double time) { return sample.t_log_s < time; });
  if (after->t_log_s == t) {
    AttitudeSample exact = *after;
    return exact;
  }
  const AttitudeSample& a = *(after - 1);
  const AttitudeSample& b = *after;
  const double u = (t - a.t_log_s) / (b.t_log_s - a.t_log_s);
  AttitudeSample result;
  result.t_log_s = t;
  result.ned_from_imu = SlerpShortArc(a.ned_from_imu, b.ned_from_imu, u);
  result.attitude_covariance_in_ned_rad2 = InterpolateCovariance(
      a.attitude_covariance_in_ned_rad2, b.attitude_covariance_in_ned_rad2, u);
  result.gyro_bias_in_imu_rad_s =
      (1.0 - u) * a.gyro_bias_in_imu_rad_s + u * b.gyro_bias_in_imu_rad_s;
  return result;
}

}  // namespace boresight

#include "calib/imu/filter_output.h"

#include <cstddef>

#include "calib/geometry/rotation.h"
#include "calib/imu/strapdown.h"

namespace boresight {

template <int N>
AttitudeEstimate EstimateOfEpoch(const FilterEpoch<N>& epoch) {
  AttitudeEstimate out;
  out.t_log_s = epoch.t_log_s;
  out.ned_from_imu = epoch.posterior.ned_from_imu;
  out.attitude_covariance_in_ned_rad2 =
      epoch.covariance.template block<3, 3>(kAttitudeErrorIndex, kAttitudeErrorIndex);
  out.gyro_bias_in_imu_rad_s = epoch.posterior.gyro_bias_in_imu_rad_s;
  out.accel_bias_in_imu_m_s2 = epoch.posterior.accel_bias_in_imu_m_s2;
  out.velocity_in_ned_m_s = epoch.posterior.velocity_in_ned_m_s;
  out.position_in_ned_m = epoch.posterior.position_in_ned_m;
  return out;
}

template <int N>
std::vector<AttitudeEstimate> EstimatesAtImuSamples(const std::vector<FilterEpoch<N>>& epochs,
                                                    const std::vector<ImuSample>& imu,
                                                    const AttitudeFilterOptions& options) {
  const std::size_t every = static_cast<std::size_t>(options.output_every_n_imu_samples);
  std::vector<AttitudeEstimate> out;
  out.reserve(imu.size() / every + 1);
  out.push_back(EstimateOfEpoch(epochs.front()));
  std::vector<Eigen::Quaterniond> integrated;  // reused buffer: attitudes inside one epoch
  for (std::size_t k = 0; k + 1 < epochs.size(); ++k) {
    const FilterEpoch<N>& a = epochs[k];
    const FilterEpoch<N>& b = epochs[k + 1];
    const std::size_t first = static_cast<std::size_t>(a.imu_index);
    const std::size_t last = static_cast<std::size_t>(b.imu_index);
    const Eigen::Vector3d bias = a.posterior.gyro_bias_in_imu_rad_s;
    integrated.clear();
    Eigen::Quaterniond q = a.posterior.ned_from_imu;
    for (std::size_t j = first + 1; j <= last; ++j) {
      const Eigen::Vector3d phi_rad =
          RotationIncrementRad(imu[j - 1].gyro_in_imu_rad_s - bias, imu[j].gyro_in_imu_rad_s - bias,
                               imu[j].t_log_s - imu[j - 1].t_log_s, options.coning_correction);
      q = (q * QuaternionFromRotationVector(phi_rad)).normalized();
      integrated.push_back(q);
    }
    const Eigen::Vector3d mismatch_rad =
        RotationVectorFromQuaternion(b.posterior.ned_from_imu * q.conjugate());
    const double span_s = b.t_log_s - a.t_log_s;
    const AttitudeEstimate ea = EstimateOfEpoch(a);
    const AttitudeEstimate eb = EstimateOfEpoch(b);
    for (std::size_t j = first + 1; j <= last; ++j) {
      if (j % every != 0) continue;
      const double alpha = (imu[j].t_log_s - a.t_log_s) / span_s;
      AttitudeEstimate e;
      e.t_log_s = imu[j].t_log_s;
      e.ned_from_imu =
          (QuaternionFromRotationVector(alpha * mismatch_rad) * integrated[j - first - 1])
              .normalized();
      e.attitude_covariance_in_ned_rad2 = (1.0 - alpha) * ea.attitude_covariance_in_ned_rad2 +
                                          alpha * eb.attitude_covariance_in_ned_rad2;
      e.gyro_bias_in_imu_rad_s =
          (1.0 - alpha) * ea.gyro_bias_in_imu_rad_s + alpha * eb.gyro_bias_in_imu_rad_s;
      e.accel_bias_in_imu_m_s2 =
          (1.0 - alpha) * ea.accel_bias_in_imu_m_s2 + alpha * eb.accel_bias_in_imu_m_s2;
      e.velocity_in_ned_m_s =
          (1.0 - alpha) * ea.velocity_in_ned_m_s + alpha * eb.velocity_in_ned_m_s;
      e.position_in_ned_m = (1.0 - alpha) * ea.position_in_ned_m + alpha * eb.position_in_ned_m;
      out.push_back(e);
    }
  }
  return out;
}

template AttitudeEstimate EstimateOfEpoch<kAttitudeStateSize>(
    const FilterEpoch<kAttitudeStateSize>&);
template AttitudeEstimate EstimateOfEpoch<kNavigationStateSize>(
    const FilterEpoch<kNavigationStateSize>&);
template std::vector<AttitudeEstimate> EstimatesAtImuSamples<kAttitudeStateSize>(
    const std::vector<FilterEpoch<kAttitudeStateSize>>&, const std::vector<ImuSample>&,
    const AttitudeFilterOptions&);
template std::vector<AttitudeEstimate> EstimatesAtImuSamples<kNavigationStateSize>(
    const std::vector<FilterEpoch<kNavigationStateSize>>&, const std::vector<ImuSample>&,
    const AttitudeFilterOptions&);

}  // namespace boresight

#include "calib/imu/filter_state.h"

#include "calib/geometry/rotation.h"

namespace boresight {
Eigen::Matrix3d CrossMatrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

template <int N>
NominalState InjectError(const NominalState& state, const Eigen::Matrix<double, N, 1>& delta) {
  static_assert(N == kAttitudeStateSize || N == kNavigationStateSize);
  NominalState out = state;
  out.ned_from_imu = (QuaternionFromRotationVector(delta.template segment<3>(kAttitudeErrorIndex)) *
                      state.ned_from_imu)
                         .normalized();
  out.gyro_bias_in_imu_rad_s += delta.template segment<3>(kGyroBiasErrorIndex);
  out.accel_bias_in_imu_m_s2 += delta.template segment<3>(kAccelBiasErrorIndex);
  if constexpr (N == kNavigationStateSize) {
    out.velocity_in_ned_m_s += delta.template segment<3>(kVelocityErrorIndex);
    out.position_in_ned_m += delta.template segment<3>(kPositionErrorIndex);
  }
  return out;
}

template <int N>
Eigen::Matrix<double, N, 1> ErrorBetween(const NominalState& state, const NominalState& reference) {
  static_assert(N == kAttitudeStateSize || N == kNavigationStateSize);
  Eigen::Matrix<double, N, 1> delta;
  delta.template segment<3>(kAttitudeErrorIndex) =
      RotationVectorFromQuaternion(state.ned_from_imu * reference.ned_from_imu.conjugate());
  delta.template segment<3>(kGyroBiasErrorIndex) =
      state.gyro_bias_in_imu_rad_s - reference.gyro_bias_in_imu_rad_s;
  delta.template segment<3>(kAccelBiasErrorIndex) =
      state.accel_bias_in_imu_m_s2 - reference.accel_bias_in_imu_m_s2;
  if constexpr (N == kNavigationStateSize) {
    delta.template segment<3>(kVelocityErrorIndex) =
        state.velocity_in_ned_m_s - reference.velocity_in_ned_m_s;
    delta.template segment<3>(kPositionErrorIndex) =
        state.position_in_ned_m - reference.position_in_ned_m;
  }
  return delta;
}

void ErrorTransition::AddStep(double step_s, const Eigen::Matrix3d& ned_from_imu,
                              const Eigen::Vector3d& specific_force_in_ned_m_s2) {
  // Phi_step rows: att [I A 0 0 0], vel [B 0 C I 0], pos [0 0 0 dt I], with
  // A = C = -ned_from_imu * dt and B = -[f_ned]x * dt. New position row first (uses the old
  // velocity row), then velocity (uses the old attitude row), then attitude.
  const Eigen::Matrix3d a = -step_s * ned_from_imu;
  const Eigen::Matrix3d b = -step_s * CrossMatrix(specific_force_in_ned_m_s2);
  pos_from_att += step_s * vel_from_att;
  pos_from_gyro_bias += step_s * vel_from_gyro_bias;
  pos_from_accel_bias += step_s * vel_from_accel_bias;
  vel_from_att += b;
  vel_from_gyro_bias += b * att_from_gyro_bias;
  vel_from_accel_bias += a;
  att_from_gyro_bias += a;
  dt_s += step_s;
}

template <int N>
Eigen::Matrix<double, N, N> ErrorTransition::Dense() const {
  static_assert(N == kAttitudeStateSize || N == kNavigationStateSize);
  Eigen::Matrix<double, N, N> phi = Eigen::Matrix<double, N, N>::Identity();
  phi.template block<3, 3>(kAttitudeErrorIndex, kGyroBiasErrorIndex) = att_from_gyro_bias;
  if constexpr (N == kNavigationStateSize) {
    phi.template block<3, 3>(kVelocityErrorIndex, kAttitudeErrorIndex) = vel_from_att;
    phi.template block<3, 3>(kVelocityErrorIndex, kGyroBiasErrorIndex) = vel_from_gyro_bias;
    phi.template block<3, 3>(kVelocityErrorIndex, kAccelBiasErrorIndex) = vel_from_accel_bias;
    phi.template block<3, 3>(kPositionErrorIndex, kAttitudeErrorIndex) = pos_from_att;
    phi.template block<3, 3>(kPositionErrorIndex, kGyroBiasErrorIndex) = pos_from_gyro_bias;
    phi.template block<3, 3>(kPositionErrorIndex, kAccelBiasErrorIndex) = pos_from_accel_bias;
    phi.template block<3, 3>(kPositionErrorIndex, kVelocityErrorIndex) =
        dt_s * Eigen::Matrix3d::Identity();
  }
  return phi;
}

template NominalState InjectError<kAttitudeStateSize>(
    const NominalState&, const Eigen::Matrix<double, kAttitudeStateSize, 1>&);
template NominalState InjectError<kNavigationStateSize>(
    const NominalState&, const Eigen::Matrix<double, kNavigationStateSize, 1>&);
template Eigen::Matrix<double, kAttitudeStateSize, 1> ErrorBetween<kAttitudeStateSize>(
    const NominalState&, const NominalState&);
template Eigen::Matrix<double, kNavigationStateSize, 1> ErrorBetween<kNavigationStateSize>(
    const NominalState&, const NominalState&);
template Eigen::Matrix<double, kAttitudeStateSize, kAttitudeStateSize>
ErrorTransition::Dense<kAttitudeStateSize>() const;
template Eigen::Matrix<double, kNavigationStateSize, kNavigationStateSize>
ErrorTransition::Dense<kNavigationStateSize>() const;

}  // namespace boresight

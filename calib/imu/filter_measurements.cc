#include "calib/imu/filter_measurements.h"

#include <cmath>

#include "calib/geometry/angles.h"

namespace boresight {

Residual3 GravityResidual(const Eigen::Vector3d& mean_specific_force_in_ned_m_s2,
                          const Eigen::Matrix3d& mean_ned_from_imu, const NominalState& state,
                          double gravity_m_s2) {
  const Eigen::Vector3d gravity_in_ned_m_s2(0.0, 0.0, gravity_m_s2);
  Residual3 out;
  out.residual = mean_specific_force_in_ned_m_s2 -
                 (-gravity_in_ned_m_s2 + mean_ned_from_imu * state.accel_bias_in_imu_m_s2);
  out.jacobian.block<3, 3>(0, kAttitudeErrorIndex) = -CrossMatrix(gravity_in_ned_m_s2);
  out.jacobian.block<3, 3>(0, kAccelBiasErrorIndex) = mean_ned_from_imu;
  return out;
}

MagneticHeadingResidual MagneticHeadingResidualOf(const Eigen::Vector3d& mag_in_imu,
                                                  const NominalState& state,
                                                  double declination_rad) {
  const Eigen::Vector3d mag_in_ned = state.ned_from_imu * mag_in_imu;
  const double horizontal2 = mag_in_ned.x() * mag_in_ned.x() + mag_in_ned.y() * mag_in_ned.y();
  MagneticHeadingResidual out;
  const double norm = mag_in_ned.norm();
  out.horizontal_ratio = norm > 0.0 ? std::sqrt(horizontal2) / norm : 0.0;
  if (horizontal2 <= 0.0) return out;
  out.heading.residual = WrapToPiRad(declination_rad - std::atan2(mag_in_ned.y(), mag_in_ned.x()));
  out.heading.jacobian(0, kAttitudeErrorIndex + 0) = -mag_in_ned.z() * mag_in_ned.x() / horizontal2;
  out.heading.jacobian(0, kAttitudeErrorIndex + 1) = -mag_in_ned.z() * mag_in_ned.y() / horizontal2;
  out.heading.jacobian(0, kAttitudeErrorIndex + 2) = 1.0;
  return out;
}

Residual1 HeadingResidual(double heading_measured_rad, const NominalState& state) {
  const Eigen::Matrix3d r = state.ned_from_imu.toRotationMatrix();
  const double d = r(0, 0) * r(0, 0) + r(1, 0) * r(1, 0);
  Residual1 out;
  if (d <= 0.0) return out;  // x axis vertical: heading undefined, zero Jacobian
  out.residual = WrapToPiRad(heading_measured_rad - std::atan2(r(1, 0), r(0, 0)));
  out.jacobian(0, kAttitudeErrorIndex + 0) = -r(0, 0) * r(2, 0) / d;
  out.jacobian(0, kAttitudeErrorIndex + 1) = -r(1, 0) * r(2, 0) / d;
  out.jacobian(0, kAttitudeErrorIndex + 2) = 1.0;
  return out;
}

Residual3 GnssPositionResidual(const Eigen::Vector3d& antenna_in_ned_m, const NominalState& state,
                               const Eigen::Vector3d& antenna_in_imu_m) {
  const Eigen::Vector3d lever_in_ned_m = state.ned_from_imu * antenna_in_imu_m;
  Residual3 out;
  out.residual = antenna_in_ned_m - (state.position_in_ned_m + lever_in_ned_m);
  out.jacobian.block<3, 3>(0, kAttitudeErrorIndex) = -CrossMatrix(lever_in_ned_m);
  out.jacobian.block<3, 3>(0, kPositionErrorIndex) = Eigen::Matrix3d::Identity();
  return out;
}

Residual3 GnssVelocityResidual(const Eigen::Vector3d& antenna_velocity_in_ned_m_s,
                               const NominalState& state,
                               const Eigen::Vector3d& gyro_corrected_in_imu_rad_s,
                               const Eigen::Vector3d& antenna_in_imu_m) {
  const Eigen::Vector3d lever_velocity_in_ned_m_s =
      state.ned_from_imu * gyro_corrected_in_imu_rad_s.cross(antenna_in_imu_m);
  Residual3 out;
  out.residual =
      antenna_velocity_in_ned_m_s - (state.velocity_in_ned_m_s + lever_velocity_in_ned_m_s);
  out.jacobian.block<3, 3>(0, kAttitudeErrorIndex) = -CrossMatrix(lever_velocity_in_ned_m_s);
  out.jacobian.block<3, 3>(0, kVelocityErrorIndex) = Eigen::Matrix3d::Identity();
  return out;
}

}  // namespace boresight

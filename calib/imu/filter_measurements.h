// Measurement models of the attitude filter: each gives the residual (measured - predicted at the
// nominal state) and its Jacobian with respect to the 15-element error state of filter_state.h
// (the first 9 columns are the attitude-only filter's). The caller adds the noise and gates.
//
// Frames: `imu`, `ned` (north-east-down at the local origin). Gravity in ned is (0, 0, +g): the
// accelerometer of a box at rest reads the specific force -ned_from_imu^T * (0, 0, g).
// Headings are from north towards east, radians; residuals of headings are wrapped to (-pi, pi].
#pragma once

#include <Eigen/Core>

#include "calib/imu/filter_state.h"

namespace boresight {

struct Residual3 {
  Eigen::Vector3d residual = Eigen::Vector3d::Zero();
  ErrorJacobianRow3 jacobian = ErrorJacobianRow3::Zero();
};

struct Residual1 {
  double residual = 0.0;
  ErrorJacobianRow1 jacobian = ErrorJacobianRow1::Zero();
};

// Levelling from the mean specific force over an epoch, rotated into ned sample by sample with
// the nominal attitude: measured = mean(ned_from_imu_i * f_i) (raw f, bias not removed);
// predicted = -(0, 0, g) + mean(ned_from_imu_i) * accel_bias. Valid when the box does not
// accelerate. Jacobian: attitude -[g]x, accel bias mean(ned_from_imu_i).
Residual3 GravityResidual(const Eigen::Vector3d& mean_specific_force_in_ned_m_s2,
                          const Eigen::Matrix3d& mean_ned_from_imu, const NominalState& state,
                          double gravity_m_s2);

// Tilt-compensated magnetic heading. The calibrated field of the sample is rotated into ned with
// the nominal attitude; the residual is declination - heading of its horizontal part, i.e. the
// heading from the magnetometer minus the nominal heading. Jacobian (attitude only):
// [-(v/h) cos a, -(v/h) sin a, 1] with a the horizontal field direction, v its down and h its
// horizontal component (the tilt couples through the inclination). horizontal_ratio is h / |m|.
struct MagneticHeadingResidual {
  Residual1 heading;
  double horizontal_ratio = 0.0;
};
MagneticHeadingResidual MagneticHeadingResidualOf(const Eigen::Vector3d& mag_in_imu,
                                                  const NominalState& state,
                                                  double declination_rad);

// A direct heading (yaw of the box x axis), e.g. the GNSS course: residual wrap(measured - yaw)
// with yaw = atan2(R(1,0), R(0,0)) of ned_from_imu.
Residual1 HeadingResidual(double heading_measured_rad, const NominalState& state);

// GNSS antenna position in ned: predicted = position + ned_from_imu * antenna_in_imu_m.
Residual3 GnssPositionResidual(const Eigen::Vector3d& antenna_in_ned_m, const NominalState& state,
                               const Eigen::Vector3d& antenna_in_imu_m);

// GNSS antenna velocity in ned: predicted = velocity + ned_from_imu * (w x antenna_in_imu_m) with
// w the bias-corrected rotation rate of the imu.
Residual3 GnssVelocityResidual(const Eigen::Vector3d& antenna_velocity_in_ned_m_s,
                               const NominalState& state,
                               const Eigen::Vector3d& gyro_corrected_in_imu_rad_s,
                               const Eigen::Vector3d& antenna_in_imu_m);

}  // namespace boresight

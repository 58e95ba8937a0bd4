// State of the attitude error-state Kalman filter: the nominal state, the layout of the error
// state, and the error-state transition of one filter epoch.
//
// Frames: `imu` (the box: x forward, y right, z down), `ned` (local north-east-down at the local
// origin). SI units.
//
// Error state (N = 9 for attitude only, N = 15 with GNSS), in this order:
//   [0, 3)   attitude error as a rotation vector in the NED frame (global error):
//            ned_from_imu_true = Exp(delta_theta_in_ned_rad) * ned_from_imu_nominal
//   [3, 6)   gyro bias error, imu, rad/s:       bias_true = bias_nominal + delta
//   [6, 9)   accelerometer bias error, imu, m/s^2
//   [9, 12)  velocity error of the imu, ned, m/s            (GNSS mode only)
//   [12, 15) position error of the imu, ned, m              (GNSS mode only)
// With the NED-frame attitude error the attitude block of the transition is the identity; the
// gyro bias enters through -ned_from_imu * dt.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace boresight {

inline constexpr int kAttitudeErrorIndex = 0;
inline constexpr int kGyroBiasErrorIndex = 3;
inline constexpr int kAccelBiasErrorIndex = 6;
inline constexpr int kVelocityErrorIndex = 9;
inline constexpr int kPositionErrorIndex = 12;
inline constexpr int kAttitudeStateSize = 9;     // attitude and both biases
inline constexpr int kNavigationStateSize = 15;  // plus velocity and position

using ErrorJacobianRow3 = Eigen::Matrix<double, 3, kNavigationStateSize>;
using ErrorJacobianRow1 = Eigen::Matrix<double, 1, kNavigationStateSize>;

// The cross-product matrix: CrossMatrix(a) * b = a x b.
Eigen::Matrix3d CrossMatrix(const Eigen::Vector3d& v);

// The nominal (total) state. Velocity and position stay zero in attitude-only mode.
struct NominalState {
  Eigen::Quaterniond ned_from_imu = Eigen::Quaterniond::Identity();
  Eigen::Vector3d gyro_bias_in_imu_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_in_imu_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_in_ned_m_s = Eigen::Vector3d::Zero();  // of the imu origin
  Eigen::Vector3d position_in_ned_m = Eigen::Vector3d::Zero();    // imu origin, at local origin
};

// Applies an error-state correction (the first N entries of delta; attitude as above).
template <int N>
NominalState InjectError(const NominalState& state, const Eigen::Matrix<double, N, 1>& delta);

// The error of `state` with respect to `reference`: state = InjectError(reference, result).
template <int N>
Eigen::Matrix<double, N, 1> ErrorBetween(const NominalState& state, const NominalState& reference);

// Non-identity blocks of the error-state transition over one epoch, accumulated sample by
// sample. Full layout (rows: attitude, gyro bias, accel bias, velocity, position):
//   [ I   Tg  0   0       0 ]
//   [ 0   I   0   0       0 ]
//   [ 0   0   I   0       0 ]
//   [ Vt  Vg  Va  I       0 ]
//   [ Pt  Pg  Pa  dt*I    I ]
struct ErrorTransition {
  double dt_s = 0.0;                                              // length of the epoch
  Eigen::Matrix3d att_from_gyro_bias = Eigen::Matrix3d::Zero();   // Tg, s
  Eigen::Matrix3d vel_from_att = Eigen::Matrix3d::Zero();         // Vt, m/s/rad
  Eigen::Matrix3d vel_from_gyro_bias = Eigen::Matrix3d::Zero();   // Vg
  Eigen::Matrix3d vel_from_accel_bias = Eigen::Matrix3d::Zero();  // Va, s
  Eigen::Matrix3d pos_from_att = Eigen::Matrix3d::Zero();         // Pt
  Eigen::Matrix3d pos_from_gyro_bias = Eigen::Matrix3d::Zero();   // Pg
  Eigen::Matrix3d pos_from_accel_bias = Eigen::Matrix3d::Zero();  // Pa, s^2

  // Composes one IMU step of dt_s with the attitude ned_from_imu and the bias-corrected specific
  // force in ned at that step: this <- Phi_step * this.
  void AddStep(double step_s, const Eigen::Matrix3d& ned_from_imu,
               const Eigen::Vector3d& specific_force_in_ned_m_s2);

  // The dense N x N matrix (N = 9 or 15).
  template <int N>
  [[nodiscard]] Eigen::Matrix<double, N, N> Dense() const;
};

}  // namespace boresight

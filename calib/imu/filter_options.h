// Options of the attitude filter and smoother (error-state Kalman filter, forward pass, then
// Rauch-Tung-Striebel backward pass) of calib/imu/filter_smoother.h.
//
// Frames: `imu` (the box: x forward, y right, z down), `ned` (local north-east-down at a local
// origin: the first GNSS fix used). SI units inside: radians, metres, seconds; the magnetometer in
// gauss (only its direction is used). The IMU noise model is calib/imu/imu_noise.h (noise
// density -> white noise, bias instability and random walk -> bias process noise).
#pragma once

#include <Eigen/Core>

#include "calib/geometry/angles.h"
#include "calib/imu/imu_noise.h"

namespace boresight {

struct AttitudeFilterOptions {
  // --- sensors and model ---
  ImuNoise imu_noise = Mpu6000Noise();     // noise model of the gyros and accelerometers
  double bias_correlation_time_s = 300.0;  // bias instability -> extra bias random walk
                                           // bias_instability^2 / this time (per second)
  int imu_instance = 0;                    // IMU instance of the log to use
  int mag_instance = 0;                    // magnetometer instance to use
  int gnss_instance = 0;                   // GNSS receiver instance to use
  bool coning_correction = true;           // coning term in the strapdown step (strapdown.h)
  double gravity_m_s2 = 9.80665;           // magnitude of gravity at the site
  double max_imu_gap_s = 0.1;  // a longer gap between two IMU samples is bridged, counted, warned

  // --- time steps ---
  double epoch_interval_s =
      0.04;  // covariance propagation and smoother step (IMU integrates at
             // its own rate inside); an epoch also ends at every mag/GNSS time
  int output_every_n_imu_samples = 1;  // smoothed output at every n-th IMU sample (1: all)

  // --- initial alignment (first static period) ---
  double alignment_duration_s = 2.0;  // IMU data averaged for levelling at the start
  double alignment_max_gyro_std_rad_s = RadFromDeg(0.5);  // static when the gyro std is below
  double alignment_max_accel_std_m_s2 = 0.2;              // and the accelerometer std is below this
  double initial_yaw_rad = 0.0;  // yaw used when no magnetometer sample is available
  double initial_tilt_sigma_rad = RadFromDeg(5.0);  // roll/pitch 1-sigma, non-static start only
  double initial_yaw_sigma_rad = RadFromDeg(10.0);  // 1-sigma of the initial yaw
  double initial_gyro_bias_sigma_rad_s = RadFromDeg(1.0);  // after a static alignment (else the
                                                           // turn-on sigma of imu_noise is used)
  double initial_velocity_sigma_m_s = 1.0;  // 1-sigma of the initial velocity (GNSS mode)

  // --- accelerometer levelling (gravity direction -> roll and pitch) ---
  bool use_accel_leveling = true;         // update roll/pitch from the mean specific force
  double accel_motion_sigma_m_s2 = 0.05;  // 1-sigma of unmodelled motion acceleration per epoch
  double accel_norm_gate_m_s2 = 0.5;      // skip the update when | |f| - g | exceeds this
  double accel_norm_scale_m_s2 = 0.2;     // below the gate the variance is multiplied by
                                          // 1 + ((|f| - g) / this)^2 (adaptive R)
  double accel_holdoff_s = 1.0;  // after a rejected levelling update, skip levelling this long

  // --- magnetometer heading (tilt-compensated, calibrated magnetometer) ---
  bool use_magnetometer = true;                    // yaw updates from the magnetometer
  double magnetic_declination_rad = 0.0;           // true north = magnetic north + this (east +)
  double mag_heading_sigma_rad = RadFromDeg(3.0);  // 1-sigma of one magnetic heading
  double mag_min_horizontal_ratio = 0.1;  // skip when |horizontal field| / |field| is below

  // --- GNSS (velocity and position states are added when use_gnss is true) ---
  bool use_gnss = false;                 // estimate velocity and position from GNSS fixes
  int gnss_min_fix_type = 3;             // fixes below this type are skipped (3: 3-D fix)
  double gnss_horizontal_sigma_m = 2.5;  // used when the fix gives no horizontal sigma
  double gnss_vertical_sigma_m = 5.0;    // used when the fix gives no vertical sigma
  double gnss_velocity_sigma_m_s = 0.1;  // 1-sigma of each velocity component
  bool use_gnss_velocity = true;         // velocity updates (GNSS mode)
  bool use_gnss_position = true;         // position updates (GNSS mode)
  Eigen::Vector3d antenna_in_imu_m = Eigen::Vector3d::Zero();  // lever arm, imu frame

  // --- GNSS course as heading (when moving fast and not slipping; works in both modes) ---
  bool use_gnss_course = false;                        // yaw updates from the course over ground
  double course_min_speed_m_s = 3.0;                   // only at or above this ground speed
  double course_max_yaw_rate_rad_s = RadFromDeg(5.0);  // only while turning slower than this
  double course_sigma_rad = RadFromDeg(5.0);           // 1-sigma of heading = course (slip, crab)

  // --- heading updates (magnetometer and GNSS course) ---
  bool heading_corrects_tilt = false;  // false: heading updates correct only yaw and gyro biases
                                       // (no tilt from the inclination coupling or disturbances)

  // --- innovation gating ---
  double gate_probability = 0.9999;  // chi-square gate: reject when the normalised innovation
                                     // exceeds this quantile (per measurement dimension)
};

// Throws std::invalid_argument naming the first field that is out of range.
void ValidateAttitudeFilterOptions(const AttitudeFilterOptions& options);

}  // namespace boresight

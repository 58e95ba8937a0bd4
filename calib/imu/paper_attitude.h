// The paper's attitude baseline (Verhoeven et al. 2013): initial alignment from a static period,
// quaternion strapdown of the gyros, roll/pitch corrected from the accelerometers only when the
// box is nearly unaccelerated and slowly turning, yaw corrected from the tilt-compensated
// magnetometer (declination applied) and from the GNSS course over ground only when moving.
//
// Frames: ned_from_imu (Hamilton; `imu` x forward, y right, z down; local `ned`). At rest the
// accelerometer reads the specific force f = -g in ned: a level box reads f_z = -9.81 m/s^2.
// Units: rad, rad/s, m/s^2, gauss, m/s; clock t_log_s.
//
// Corrections (each a complementary filter with a time constant tau and gain k = min(1, dt/tau),
// dt the time since the previous sample used by that correction, at most 1 s for the heading):
//   tilt     when | |f| - g | < accel_gate and |w| < gyro_gate: the measured down direction
//            -f/|f|, seen in ned through the current attitude, is rotated towards ned down by the
//            fraction k of the angle between them (a rotation about a horizontal ned axis, so the
//            yaw is untouched).
//   heading  yaw_mag = tilt-compensated magnetometer heading + declination, and, when the GNSS
//            ground speed >= course_speed_gate, yaw_course = course over ground + offset; the
//            attitude is turned about ned down by k times the wrapped yaw difference.
// The baseline gives no uncertainty: the output covariances are NaN.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "calib/geometry/angles.h"
#include "calib/geometry/rotation.h"
#include "calib/imu/attitude_series.h"
#include "calib/imu/imu_calibration.h"
#include "calib/imu/mag_calibration.h"
#include "calib/imu/sensor_log.h"
#include "calib/imu/static_detection.h"
#include "calib/imu/strapdown.h"

namespace boresight {

// Roll and pitch (yaw 0) of a box at rest from its mean specific force:
//   pitch = atan2(f_x, sqrt(f_y^2 + f_z^2)), roll = atan2(-f_y, -f_z).
// Throws std::invalid_argument for a zero or non-finite vector.
YawPitchRoll LevelFromSpecificForce(const Eigen::Vector3d& accel_in_imu_m_s2);

// True heading in [0, 2 pi) from the magnetometer, levelled with the given roll and pitch:
//   m_level = Ry(pitch) Rx(roll) m,  yaw = atan2(-m_level_y, m_level_x) + declination.
// declination_rad is east-positive. Throws std::invalid_argument when the horizontal field is 0.
double TiltCompensatedYawRad(const Eigen::Vector3d& mag_in_imu_gauss, double roll_rad,
                             double pitch_rad, double declination_rad);

enum class YawSource { kGiven, kMagnetometer, kNone };

struct AlignmentOptions {
  double declination_rad = 0.0;         // magnetic declination, east positive
  std::optional<double> given_yaw_rad;  // when set, used instead of the magnetometer
};

struct InitialAlignment {
  YawPitchRoll angles;  // of ned_from_imu
  Eigen::Quaterniond ned_from_imu = Eigen::Quaterniond::Identity();
  YawSource yaw_source = YawSource::kNone;  // kNone: yaw set to 0, unknown
};

// Alignment from the mean specific force (and mean calibrated magnetic field) of a static period.
InitialAlignment AlignFromStatic(const Eigen::Vector3d& mean_accel_in_imu_m_s2,
                                 const std::optional<Eigen::Vector3d>& mean_mag_in_imu_gauss,
                                 const AlignmentOptions& options = {});

struct PaperAttitudeOptions {
  StrapdownOptions strapdown;                              // integration scheme and Earth rate
  StaticDetectionOptions static_detection;                 // finds the alignment period
  AlignmentOptions alignment;                              // declination, optional given yaw
  std::optional<Eigen::Quaterniond> initial_ned_from_imu;  // skip the alignment: start here
  std::optional<ImuCalibration> imu_calibration;           // applied to every IMU sample first
  bool estimate_gyro_bias = true;                 // subtract the mean gyro of the alignment period
  std::optional<MagCalibration> mag_calibration;  // applied to every mag sample
  double gravity_m_s2 = kStandardGravity_m_s2;    // local gravity magnitude
  double accel_gate_m_s2 = 0.5;                   // tilt update only if ||f| - g| below
  double gyro_gate_rad_s = RadFromDeg(10.0);      // tilt update only if |w| below
  double tilt_time_constant_s = 2.0;              // of the tilt correction
  bool use_magnetometer = true;                   // heading from the magnetometer
  double mag_time_constant_s = 10.0;              // of the magnetometer heading correction
  double mag_norm_gate = 0.2;             // with mag_calibration: skip if ||m|/F - 1| above this
  bool use_course = true;                 // heading from the GNSS course
  double course_speed_gate_m_s = 2.0;     // course used only at or above this speed
  double course_time_constant_s = 5.0;    // of the course heading correction
  double course_to_yaw_offset_rad = 0.0;  // yaw = course + offset (box vs. travel)
  int min_fix_type = 3;                   // GNSS fixes below are ignored
  int imu_instance = 0;                   // sensor instances used
  int mag_instance = 0;
  int gnss_instance = 0;
  int output_every_n_samples = 1;  // decimation of the output series
};

struct PaperAttitudeReport {
  InitialAlignment alignment;
  double alignment_start_t_log_s = 0.0;  // the static period used (or the first sample)
  double alignment_end_t_log_s = 0.0;
  Eigen::Vector3d gyro_bias_in_imu_rad_s = Eigen::Vector3d::Zero();  // subtracted (after cal.)
  std::int64_t imu_samples_used = 0;
  std::int64_t imu_samples_before_start = 0;  // before the alignment period, not output
  std::int64_t imu_samples_out_of_order = 0;  // time not after the previous: skipped
  std::int64_t imu_samples_other_instance = 0;
  std::int64_t gaps = 0;  // longer than strapdown.max_step_s: attitude held
  std::int64_t tilt_updates = 0;
  std::int64_t tilt_rejected_accel_gate = 0;
  std::int64_t tilt_rejected_gyro_gate = 0;
  std::int64_t mag_updates = 0;
  std::int64_t mag_rejected = 0;  // norm gate or no horizontal field
  std::int64_t course_updates = 0;
  std::int64_t course_rejected_speed = 0;
  std::int64_t course_rejected_fix = 0;
  std::vector<std::string> warnings;  // each names the time
};

struct PaperAttitudeResult {
  AttitudeSeries series;
  PaperAttitudeReport report;
};

// The baseline as a runnable object.
class PaperAttitudeBaseline {
 public:
  explicit PaperAttitudeBaseline(const PaperAttitudeOptions& options = {});

  // Runs over the IMU, magnetometer and GNSS streams of a log (each in time order). Throws
  // std::invalid_argument for bad options, std::runtime_error when there is no IMU sample or,
  // without initial_ned_from_imu, no static period for the alignment.
  [[nodiscard]] PaperAttitudeResult Run(const SensorLog& log) const;

  [[nodiscard]] const PaperAttitudeOptions& options() const { return options_; }

 private:
  PaperAttitudeOptions options_;
};

}  // namespace boresight

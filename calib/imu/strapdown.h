// Strapdown attitude integration of gyro samples: propagates ned_from_imu (Hamilton quaternion)
// from one gyro sample to the next.
//
// Frames: `imu` (the box: x forward, y right, z down), `ned` (local north-east-down). The gyro
// measures the rate of imu against inertial space, in imu, rad/s. The attitude obeys
//   d/dt ned_from_imu = ned_from_imu * [w_ib_in_imu]x - [w_in_in_ned]x * ned_from_imu,
// with w_in_in_ned the Earth rate seen in ned (optional; the transport rate of a moving ned frame
// is ignored, it is below 1e-6 rad/s at walking and driving speeds).
//
// Scheme, per step of length dt from gyro sample w0 to sample w1 (w_prev is the sample before
// w0, h before it):
//   integral of the rate   quadratic through (w_prev, w0, w1); for equal steps
//                          (-w_prev + 8 w0 + 5 w1) dt / 12. The first step after a Reset has no
//                          w_prev and uses the trapezoid (w0 + w1) dt / 2.
//   coning term            (w0 dt) x (w1 dt) / 12, the dt^3 term of the Bortz equation for a rate
//                          that varies linearly over the step
//   update                 ned_from_imu <- exp(-w_in_in_ned dt) * ned_from_imu * exp(phi), with
//                          exact quaternion exponentials.
// Order: exact for a constant rate; local error O(dt^4) for smooth rates (both the rate integral
// and the non-commutativity term), so the global error over a fixed time is O(dt^3). The
// trapezoid alone would be O(dt^2) globally: under a 0.5 Hz, 10 deg coning motion at 200 Hz it
// drifts by about 0.07 deg in ten minutes (as much as leaving out the coning term), the scheme
// above by about 1e-5 deg.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "calib/imu/sensor_log.h"

namespace boresight {

// WGS84 Earth rotation rate, rad/s.
inline constexpr double kEarthRateRad_s = 7.292115e-5;

struct StrapdownOptions {
  bool coning_correction = true;  // add the (w0 dt) x (w1 dt) / 12 term to each step
  bool quadratic_rate = true;     // integrate the rate through three samples (else trapezoid)
  bool use_earth_rate = false;    // remove the Earth rate (needs latitude_rad)
  double latitude_rad = 0.0;      // geodetic latitude of the site, for the Earth rate
  double max_step_s = 0.1;        // a longer gap between two samples throws (data gap)
};

// Earth rotation rate expressed in ned at the given latitude: Omega (cos lat, 0, -sin lat).
Eigen::Vector3d EarthRateInNedRad_s(double latitude_rad);

// Rotation vector of imu over one step (imu_start_from_imu_end), from the rate samples at the
// start and end of the step. Throws std::invalid_argument when dt_s is not finite and positive.
Eigen::Vector3d RotationIncrementRad(const Eigen::Vector3d& gyro_start_in_imu_rad_s,
                                     const Eigen::Vector3d& gyro_end_in_imu_rad_s, double dt_s,
                                     bool coning_correction);

// Same with the sample before the step (gyro_previous, taken previous_dt_s before
// gyro_start): the rate integral uses the quadratic through the three samples.
Eigen::Vector3d RotationIncrementRad(const Eigen::Vector3d& gyro_previous_in_imu_rad_s,
                                     double previous_dt_s,
                                     const Eigen::Vector3d& gyro_start_in_imu_rad_s,
                                     const Eigen::Vector3d& gyro_end_in_imu_rad_s, double dt_s,
                                     bool coning_correction);

// Applies a rotation increment of imu (from RotationIncrementRad) and, when enabled, the Earth
// rate over dt_s. Throws std::invalid_argument when dt_s > options.max_step_s.
Eigen::Quaterniond ApplyRotationIncrement(const Eigen::Quaterniond& ned_from_imu_start,
                                          const Eigen::Vector3d& rotation_increment_in_imu_rad,
                                          double dt_s, const StrapdownOptions& options);

// One two-sample (trapezoid + coning) strapdown step: ned_from_imu at the end of a step of dt_s
// from the attitude at its start and the two gyro samples (bias already removed). Throws as
// RotationIncrementRad, and when dt_s > options.max_step_s.
Eigen::Quaterniond PropagateNedFromImu(const Eigen::Quaterniond& ned_from_imu_start,
                                       const Eigen::Vector3d& gyro_start_in_imu_rad_s,
                                       const Eigen::Vector3d& gyro_end_in_imu_rad_s, double dt_s,
                                       const StrapdownOptions& options);

// Sample-by-sample integrator that remembers the previous sample.
class Strapdown {
 public:
  explicit Strapdown(const StrapdownOptions& options = {});

  // Starts at time t_log_s with the given attitude and the gyro sample taken at that time.
  void Reset(double t_log_s, const Eigen::Quaterniond& ned_from_imu,
             const Eigen::Vector3d& gyro_in_imu_rad_s);
  // Integrates up to the new sample (bias already removed). Throws std::logic_error before Reset,
  // std::invalid_argument when t_log_s does not advance or jumps by more than max_step_s.
  void Update(double t_log_s, const Eigen::Vector3d& gyro_in_imu_rad_s);
  // Replaces the attitude (after a correction), keeping the time and the last gyro sample.
  void SetNedFromImu(const Eigen::Quaterniond& ned_from_imu);

  [[nodiscard]] bool initialised() const { return initialised_; }
  [[nodiscard]] double t_log_s() const { return t_log_s_; }
  [[nodiscard]] const Eigen::Quaterniond& ned_from_imu() const { return ned_from_imu_; }
  [[nodiscard]] const StrapdownOptions& options() const { return options_; }

 private:
  StrapdownOptions options_;
  bool initialised_ = false;
  double t_log_s_ = 0.0;
  Eigen::Quaterniond ned_from_imu_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d last_gyro_in_imu_rad_s_ = Eigen::Vector3d::Zero();
  bool has_previous_ = false;  // a sample before the last one exists
  double previous_dt_s_ = 0.0;
  Eigen::Vector3d previous_gyro_in_imu_rad_s_ = Eigen::Vector3d::Zero();
};

// Integrates a whole IMU stream from ned_from_imu_start at imu.front(), subtracting a constant
// gyro bias. Returns one ned_from_imu per sample (the first is ned_from_imu_start). Throws as
// Strapdown::Update (the message names the sample index).
std::vector<Eigen::Quaterniond> IntegrateGyros(const std::vector<ImuSample>& imu,
                                               const Eigen::Quaterniond& ned_from_imu_start,
                                               const Eigen::Vector3d& gyro_bias_in_imu_rad_s,
                                               const StrapdownOptions& options = {});

}  // namespace boresight

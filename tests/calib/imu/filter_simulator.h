// A small trajectory and sensor simulator for the attitude filter tests: a box whose attitude
// (yaw, pitch, roll) and position are smooth functions of time, sampled by an IMU with white
// noise and random-walk biases (calib/imu/imu_noise.h), a calibrated magnetometer and a GNSS
// receiver. The truth is kept at every IMU sample.
//
// Frames: `imu` (x forward, y right, z down), `ned` (north-east-down at a fixed origin, metres).
// The gyro reads the body rate of imu against ned (no Earth rate), the accelerometer the specific
// force ned_from_imu^T * (a - (0, 0, g)). Both are point samples of the smooth truth.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "calib/geodesy/local_tangent_frame.h"
#include "calib/geometry/angles.h"
#include "calib/geometry/rotation.h"
#include "calib/imu/filter_options.h"
#include "calib/imu/imu_noise.h"
#include "calib/imu/sensor_log.h"

namespace boresight::filter_sim {

// C1 smooth step from 0 (x <= 0) to 1 (x >= 1).
inline double SmoothStep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// Window that rises over [a, a + ramp] and falls over [b - ramp, b].
inline double Window(double t, double a, double b, double ramp) {
  return SmoothStep((t - a) / ramp) * (1.0 - SmoothStep((t - (b - ramp)) / ramp));
}

// Integral of SmoothStep((t - a) / ramp) from -infinity to t.
inline double RampIntegral(double t, double a, double ramp) {
  const double x = (t - a) / ramp;
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return ramp * 0.5 + (t - a - ramp);
  return ramp * (x * x * x - 0.5 * x * x * x * x);
}

// A term of an angle (radians) or a coordinate (metres) as a function of time.
struct Term {
  enum Kind { kOffset, kSine, kRate } kind = kOffset;
  double a_s = 0.0;     // window start
  double b_s = 0.0;     // window end
  double ramp_s = 2.0;  // window ramps
  double value = 0.0;   // offset, sine amplitude, or rate per second
  double frequency_hz = 0.0;
  double phase_rad = 0.0;

  [[nodiscard]] double At(double t) const {
    switch (kind) {
      case kOffset:
        return value * Window(t, a_s, b_s, ramp_s);
      case kSine:
        return value * std::sin(2.0 * kPi * frequency_hz * t + phase_rad) *
               Window(t, a_s, b_s, ramp_s);
      case kRate:
        // Rate `value` switched on over [a, a + ramp] and off over [b - ramp, b].
        return value * (RampIntegral(t, a_s, ramp_s) - RampIntegral(t, b_s - ramp_s, ramp_s));
    }
    return 0.0;
  }
};

inline Term Offset(double a, double b, double value) { return {Term::kOffset, a, b, 2.0, value}; }
inline Term Sine(double a, double b, double amplitude, double frequency_hz, double phase = 0.0) {
  return {Term::kSine, a, b, 2.0, amplitude, frequency_hz, phase};
}
inline Term Rate(double a, double b, double rate) { return {Term::kRate, a, b, 2.0, rate}; }

struct Motion {
  double yaw0_rad = 0.0;
  std::vector<Term> yaw, pitch, roll;                              // radians
  std::vector<Term> north, east, down;                             // metres
  Eigen::Vector3d velocity0_in_ned_m_s = Eigen::Vector3d::Zero();  // constant drift velocity

  static double Sum(const std::vector<Term>& terms, double t) {
    double s = 0.0;
    for (const Term& term : terms) s += term.At(t);
    return s;
  }
  [[nodiscard]] Eigen::Matrix3d NedFromImu(double t) const {
    return NedFromBody({yaw0_rad + Sum(yaw, t), Sum(pitch, t), Sum(roll, t)});
  }
  [[nodiscard]] Eigen::Vector3d PositionInNed(double t) const {
    return Eigen::Vector3d(Sum(north, t), Sum(east, t), Sum(down, t)) + velocity0_in_ned_m_s * t;
  }
  // Body rate of imu against ned, in imu (central difference of the attitude).
  [[nodiscard]] Eigen::Vector3d GyroInImu(double t) const {
    constexpr double h = 1e-5;
    const Eigen::Quaterniond a(NedFromImu(t - h));
    const Eigen::Quaterniond b(NedFromImu(t + h));
    return RotationVectorFromQuaternion(a.conjugate() * b) / (2.0 * h);
  }
  [[nodiscard]] Eigen::Vector3d VelocityInNed(double t) const {
    constexpr double h = 1e-4;
    return (PositionInNed(t + h) - PositionInNed(t - h)) / (2.0 * h);
  }
  [[nodiscard]] Eigen::Vector3d AccelerationInNed(double t) const {
    constexpr double h = 1e-3;
    return (PositionInNed(t + h) - 2.0 * PositionInNed(t) + PositionInNed(t - h)) / (h * h);
  }
};

struct SensorSettings {
  double duration_s = 600.0;
  double imu_rate_hz = 200.0;
  ImuNoise noise = Mpu6000Noise();
  bool white_noise = true;       // add the noise densities
  bool bias_random_walk = true;  // let the biases wander with their random walk
  Eigen::Vector3d gyro_bias_in_imu_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_in_imu_m_s2 = Eigen::Vector3d::Zero();
  double gravity_m_s2 = 9.80665;
  double mag_rate_hz = 20.0;  // 0: no magnetometer
  double declination_rad = RadFromDeg(3.0);
  double inclination_rad = RadFromDeg(64.0);
  double mag_field_gauss = 0.48;
  double mag_noise_gauss = 0.002;  // per axis
  double gnss_rate_hz = 0.0;       // 0: no GNSS
  double gnss_horizontal_sigma_m = 1.0;
  double gnss_vertical_sigma_m = 2.0;
  double gnss_velocity_sigma_m_s = 0.05;
  Eigen::Vector3d antenna_in_imu_m = Eigen::Vector3d::Zero();
  Geodetic origin{48.1, 11.5, 520.0};
  unsigned seed = 1;
};

struct SimulatedRun {
  SensorLog log;
  std::vector<Eigen::Quaterniond> ned_from_imu;         // truth at every IMU sample
  std::vector<Eigen::Vector3d> gyro_bias_in_imu_rad_s;  // truth at every IMU sample
  std::vector<Eigen::Vector3d> accel_bias_in_imu_m_s2;
  std::vector<Eigen::Vector3d> velocity_in_ned_m_s;
};

inline Eigen::Vector3d MagInNed(const SensorSettings& s) {
  const double h = s.mag_field_gauss * std::cos(s.inclination_rad);
  return {h * std::cos(s.declination_rad), h * std::sin(s.declination_rad),
          s.mag_field_gauss * std::sin(s.inclination_rad)};
}

inline SimulatedRun Simulate(const Motion& motion, const SensorSettings& s) {
  SimulatedRun run;
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto noise3 = [&](double sigma) {
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) v[k] = sigma * normal(rng);
    return v;
  };
  const double dt = 1.0 / s.imu_rate_hz;
  const auto n = static_cast<std::size_t>(s.duration_s * s.imu_rate_hz) + 1;
  const Eigen::Vector3d gravity_in_ned(0.0, 0.0, s.gravity_m_s2);
  const double gyro_sigma = s.noise.gyro.noise_density_rad_s_sqrt_hz * std::sqrt(s.imu_rate_hz);
  const double accel_sigma = s.noise.accel.noise_density_m_s2_sqrt_hz * std::sqrt(s.imu_rate_hz);
  Eigen::Vector3d gyro_bias = s.gyro_bias_in_imu_rad_s;
  Eigen::Vector3d accel_bias = s.accel_bias_in_imu_m_s2;
  run.log.imu.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    const Eigen::Matrix3d ned_from_imu = motion.NedFromImu(t);
    ImuSample sample;
    sample.t_log_s = t;
    sample.gyro_in_imu_rad_s = motion.GyroInImu(t) + gyro_bias;
    sample.accel_in_imu_m_s2 =
        ned_from_imu.transpose() * (motion.AccelerationInNed(t) - gravity_in_ned) + accel_bias;
    if (s.white_noise) {
      sample.gyro_in_imu_rad_s += noise3(gyro_sigma);
      sample.accel_in_imu_m_s2 += noise3(accel_sigma);
    }
    run.log.imu.push_back(sample);
    run.ned_from_imu.emplace_back(ned_from_imu);
    run.gyro_bias_in_imu_rad_s.push_back(gyro_bias);
    run.accel_bias_in_imu_m_s2.push_back(accel_bias);
    run.velocity_in_ned_m_s.push_back(motion.VelocityInNed(t));
    if (s.bias_random_walk) {
      gyro_bias += noise3(s.noise.gyro.bias_random_walk_rad_s2_sqrt_hz * std::sqrt(dt));
      accel_bias += noise3(s.noise.accel.bias_random_walk_m_s3_sqrt_hz * std::sqrt(dt));
    }
  }
  if (s.mag_rate_hz > 0.0) {
    const Eigen::Vector3d mag_in_ned = MagInNed(s);
    const double step = 1.0 / s.mag_rate_hz;
    for (double t = 0.5 * dt; t <= s.duration_s; t += step) {
      MagSample m;
      m.t_log_s = t;
      m.mag_in_imu_gauss =
          motion.NedFromImu(t).transpose() * mag_in_ned + noise3(s.mag_noise_gauss);
      run.log.mag.push_back(m);
    }
  }
  if (s.gnss_rate_hz > 0.0) {
    const LocalTangentFrame frame(s.origin);
    const double step = 1.0 / s.gnss_rate_hz;
    for (double t = 0.0; t <= s.duration_s; t += step) {
      const Eigen::Matrix3d ned_from_imu = motion.NedFromImu(t);
      const Eigen::Vector3d antenna_in_ned =
          motion.PositionInNed(t) + ned_from_imu * s.antenna_in_imu_m +
          Eigen::Vector3d(normal(rng) * s.gnss_horizontal_sigma_m,
                          normal(rng) * s.gnss_horizontal_sigma_m,
                          normal(rng) * s.gnss_vertical_sigma_m);
      const Eigen::Vector3d velocity =
          motion.VelocityInNed(t) + ned_from_imu * motion.GyroInImu(t).cross(s.antenna_in_imu_m) +
          noise3(s.gnss_velocity_sigma_m_s);
      const Geodetic g = frame.GeodeticFromNed(antenna_in_ned);
      GnssSample fix;
      fix.t_log_s = t;
      fix.fix_type = 3;
      fix.num_satellites = 10;
      fix.lat_deg = g.lat_deg;
      fix.lon_deg = g.lon_deg;
      fix.h_ellipsoid_m = g.h_ellipsoid_m;
      fix.h_msl_m = g.h_ellipsoid_m - 47.0;
      fix.h_sigma_m = s.gnss_horizontal_sigma_m;
      fix.v_sigma_m = s.gnss_vertical_sigma_m;
      fix.velocity_in_ned_m_s = velocity;
      fix.ground_speed_m_s = std::hypot(velocity.x(), velocity.y());
      fix.course_over_ground_rad = WrapTo2PiRad(std::atan2(velocity.y(), velocity.x()));
      run.log.gnss.push_back(fix);
    }
  }
  return run;
}

// NED-frame attitude error of an estimate against the truth: Exp(e) * truth = estimate.
inline Eigen::Vector3d AttitudeErrorInNed(const Eigen::Quaterniond& estimate,
                                          const Eigen::Quaterniond& truth) {
  return RotationVectorFromQuaternion(estimate * truth.conjugate());
}

// The test scenario shared by the smoother tests and the method comparison.
// 600 s: static 0-20 s; constant yaw rate 15 deg/s with gentle tilts 20-110 s; coning (10 deg at
// 0.5 Hz) 140-240 s; accelerating back and forth (up to 7 m/s^2) while turning 240-255 s; tilted
// static poses 300-400 s; slow mixed motion 400-600 s with another accelerating burst 450-465 s.
inline Motion MixedMotion() {
  Motion m;
  m.yaw0_rad = RadFromDeg(30.0);
  m.yaw = {Rate(20, 110, RadFromDeg(15.0)), Rate(240, 255, RadFromDeg(-20.0)),
           Sine(400, 600, RadFromDeg(60.0), 0.02)};
  m.roll = {Sine(20, 110, RadFromDeg(10.0), 0.1), Sine(140, 240, RadFromDeg(10.0), 0.5),
            Offset(300, 330, RadFromDeg(30.0)), Offset(375, 400, RadFromDeg(-20.0)),
            Sine(400, 600, RadFromDeg(15.0), 0.07)};
  m.pitch = {Sine(20, 110, RadFromDeg(8.0), 0.13, 1.0),
             Sine(140, 240, RadFromDeg(10.0), 0.5, kPi / 2.0), Offset(340, 370, RadFromDeg(-25.0)),
             Offset(375, 400, RadFromDeg(20.0)), Sine(400, 600, RadFromDeg(12.0), 0.05, 0.5)};
  m.north = {Sine(240, 255, 3.0, 0.2), Sine(450, 465, 2.0, 0.25)};
  m.east = {Sine(242, 254, 2.0, 0.3)};
  return m;
}

inline SensorSettings BiasedMpu6000(unsigned seed) {
  SensorSettings s;
  s.seed = seed;
  s.gyro_bias_in_imu_rad_s = RadFromDeg(0.5) * Eigen::Vector3d(1.0, -1.0, 1.0);
  s.accel_bias_in_imu_m_s2 = 0.050 * 9.80665 * Eigen::Vector3d(1.0, -1.0, 1.0);
  return s;
}

inline AttitudeFilterOptions OptionsFor(const SensorSettings& s) {
  AttitudeFilterOptions o;
  o.imu_noise = s.noise;
  o.magnetic_declination_rad = s.declination_rad;
  // Heading noise of one magnetometer sample: the field noise across the horizontal field.
  o.mag_heading_sigma_rad = s.mag_noise_gauss / (s.mag_field_gauss * std::cos(s.inclination_rad));
  o.accel_motion_sigma_m_s2 = 0.01;  // the simulated box turns about the IMU itself
  return o;
}

}  // namespace boresight::filter_sim

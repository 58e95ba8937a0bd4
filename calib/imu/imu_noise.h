// Noise model of a MEMS IMU (gyro and accelerometer), in SI units, for filters and for the
// simulation of test data; with the defaults of the InvenSense MPU-6000 (the IMU of the APM 2.x
// and early Pixhawk boxes).
//
// Frames: `imu`; every value is per axis and the same on all three axes.
// Terms (IEEE Std 952 / Allan variance):
//   noise density      white noise of the output: angle random walk (gyro) and velocity random
//                      walk (accel). The standard deviation of one sample at rate f_s is
//                      density * sqrt(f_s).
//   bias instability   flicker floor of the Allan deviation (a standard deviation of the bias).
//   bias random walk   density of the white noise driving the bias: over a time T the bias
//                      wanders by random_walk * sqrt(T).
//   turn-on bias       1-sigma of the bias at switch-on (the prior of a filter's bias state).
//   scale factor       1-sigma of the relative scale factor error.
#pragma once

#include "calib/geometry/angles.h"

namespace boresight {

struct GyroNoise {
  double noise_density_rad_s_sqrt_hz = RadFromDeg(0.005);  // MPU-6000: 0.005 deg/s/sqrt(Hz)
  double bias_instability_rad_s = RadFromDeg(0.01);        // not in the datasheet (see below)
  double bias_random_walk_rad_s2_sqrt_hz = 3.0e-5;         // not in the datasheet (see below)
  double turn_on_bias_sigma_rad_s = RadFromDeg(20.0);      // MPU-6000: +-20 deg/s initial ZRO
  double scale_factor_sigma = 0.03;                        // MPU-6000: +-3 % sensitivity
};

struct AccelNoise {
  double noise_density_m_s2_sqrt_hz = 400e-6 * 9.80665;  // MPU-6000: 400 ug/sqrt(Hz)
  double bias_instability_m_s2 = 0.1e-3 * 9.80665;       // not in the datasheet (see below)
  double bias_random_walk_m_s3_sqrt_hz = 1.0e-4;         // not in the datasheet (see below)
  double turn_on_bias_sigma_m_s2 = 80e-3 * 9.80665;      // MPU-6000: +-50 mg x/y, +-80 mg z
  double scale_factor_sigma = 0.03;                      // MPU-6000: +-3 % sensitivity
};

// Gyro and accelerometer noise together. The defaults are the MPU-6000 (Product Specification
// PS-MPU-6000A-00 rev. 3.4, tables 6.1 and 6.2): gyro rate noise spectral density
// 0.005 deg/s/sqrt(Hz), accelerometer noise power spectral density 400 ug/sqrt(Hz), initial
// zero-rate output +-20 deg/s, zero-g output +-50 mg (x, y) and +-80 mg (z), sensitivity
// tolerance +-3 %. The datasheet gives no bias instability or bias random walk; the values above
// are conservative figures of published Allan-variance analyses of this sensor class, meant to
// be replaced by the user's own Allan analysis.
struct ImuNoise {
  GyroNoise gyro;
  AccelNoise accel;
};

// The MPU-6000 defaults, spelled out for readers of calling code.
inline ImuNoise Mpu6000Noise() { return ImuNoise{}; }

}  // namespace boresight

// Initial state of the attitude filter from the start of the log: roll and pitch from the mean
// specific force of the alignment window, yaw from the tilt-compensated magnetometer (declination
// applied) or the configured initial yaw; when the window is static, the gyro bias is its mean
// rate and the accelerometer bias along gravity is |mean f| - g (the part across gravity cannot
// be told from tilt and starts at zero). Velocity and position from the first GNSS fix.
//
// Frames: `imu` (x forward, y right, z down), `ned`. At rest the accelerometer reads
// f = -ned_from_imu^T * (0, 0, g). SI units.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "calib/imu/filter_inputs.h"
#include "calib/imu/filter_options.h"
#include "calib/imu/filter_state.h"

namespace boresight {

struct InitialAlignment {
  NominalState state;  // at the first IMU sample
  // Prior covariance of the 15-element error state (filter_state.h); the attitude-only filter
  // takes its top-left 9 x 9 block.
  Eigen::Matrix<double, kNavigationStateSize, kNavigationStateSize> covariance =
      Eigen::Matrix<double, kNavigationStateSize, kNavigationStateSize>::Zero();
  bool is_static = false;              // the window passed the static test
  bool yaw_from_magnetometer = false;  // yaw came from magnetometer samples in the window
  int imu_samples = 0;                 // samples averaged
};

// Throws std::invalid_argument when the mean specific force of the window is (nearly) zero.
InitialAlignment AlignAtStart(const FilterInputs& inputs, const AttitudeFilterOptions& options);

}  // namespace boresight

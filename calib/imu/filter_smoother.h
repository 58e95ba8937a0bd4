// Attitude of the box from its raw log: error-state Kalman filter forward, Rauch-Tung-Striebel
// smoother backward, attitude with its covariance and the biases at the IMU samples.
// docs/attitude_filter.md describes states, equations, options and tuning.
//
// Pipeline: PrepareFilterInputs (filter_inputs.h: instances, bad samples counted and warned)
// -> AlignAtStart (filter_alignment.h) -> RunForwardFilter (filter_eskf.h; 9 states, or 15 with
// use_gnss) -> SmoothEpochsInPlace (filter_rts.h) -> EstimatesAtImuSamples (filter_output.h).
//
// Frames: `imu` (x forward, y right, z down), `ned` (local north-east-down). Clock: `log`.
// Output attitude ned_from_imu; its covariance is that of the NED-frame rotation-vector error.
#pragma once

#include "calib/imu/filter_options.h"
#include "calib/imu/filter_result.h"
#include "calib/imu/sensor_log.h"

namespace boresight {

// Throws std::invalid_argument for invalid options (ValidateAttitudeFilterOptions) or unusable
// input (fewer than two IMU samples, no GNSS fix with use_gnss, no gravity in the alignment
// window); std::runtime_error when the smoother meets a covariance that is not positive definite.
AttitudeFilterResult SmoothAttitude(const SensorLog& log, const AttitudeFilterOptions& options);

}  // namespace boresight

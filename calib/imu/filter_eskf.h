// Forward pass of the attitude error-state Kalman filter (states and frames: filter_state.h).
//
// The nominal state is integrated at the IMU rate: attitude by the strapdown step of
// calib/imu/strapdown.h with the bias-corrected gyro samples; in GNSS mode velocity and position
// of the imu origin by the trapezoidal integral of ned_from_imu * (f - accel_bias) + (0, 0, g).
// The error-state transition Phi is accumulated sample by sample (ErrorTransition) and the
// covariance is propagated once per epoch (epoch_interval_s, or earlier when a magnetometer or
// GNSS time falls inside): P = Phi P Phi^T + Q, with Q of EpochProcessNoise. At the end of an
// epoch the updates are applied in this order: levelling from the epoch's mean specific force,
// then every magnetometer sample and GNSS fix with a time up to the epoch's last IMU sample (each
// applied at that sample, at most one IMU interval late). Every update is chi-square gated;
// after it the error is injected into the nominal state and reset to zero (reset Jacobian taken
// as the identity: corrections are small).
//
// The stored epochs are what the Rauch-Tung-Striebel pass (filter_rts.h) needs.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "calib/imu/filter_alignment.h"
#include "calib/imu/filter_inputs.h"
#include "calib/imu/filter_options.h"
#include "calib/imu/filter_result.h"
#include "calib/imu/filter_state.h"

namespace boresight {

template <int N>
struct FilterEpoch {
  double t_log_s = 0.0;
  std::int64_t imu_index = 0;  // index in FilterInputs::imu of the epoch's last sample
  NominalState prior;          // predicted nominal state, before this epoch's updates
  NominalState posterior;      // after them (the smoother overwrites it with its estimate)
  Eigen::Matrix<double, N, N> covariance =
      Eigen::Matrix<double, N, N>::Zero();  // a posteriori (the smoother overwrites it)
  ErrorTransition transition;  // from the previous epoch (dt_s = 0 for the first epoch)
};

// Discrete process noise of an epoch of dt_s: attitude gyro_density^2 dt; biases
// (random_walk^2 + bias_instability^2 / bias_correlation_time_s) dt; in GNSS mode velocity
// accel_density^2 dt, position accel_density^2 dt^3 / 3, velocity-position accel_density^2 dt^2/2.
template <int N>
Eigen::Matrix<double, N, N> EpochProcessNoise(double dt_s, const AttitudeFilterOptions& options);

// Runs the forward filter over all inputs (N = 9 attitude only, N = 15 with GNSS) from the
// initial alignment. The first epoch is the prior at the first IMU sample. Fills the update
// counts, epochs and chi-square thresholds of the report.
template <int N>
std::vector<FilterEpoch<N>> RunForwardFilter(const FilterInputs& inputs,
                                             const InitialAlignment& alignment,
                                             const AttitudeFilterOptions& options,
                                             FilterReport* report);

}  // namespace boresight

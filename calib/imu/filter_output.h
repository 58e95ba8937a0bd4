// Output of the attitude smoother between its epochs: the attitude at IMU samples inside an
// epoch is the strapdown integral of the gyros (smoothed biases of the epoch's start) from the
// smoothed attitude at the start, with the mismatch at the end spread linearly in time:
//   ned_from_imu(t) = Exp(alpha * e_end) * ned_from_imu_integrated(t),  alpha = (t - t_k)/(t_k+1 -
//   t_k)
// so the series is continuous and meets the smoothed attitude at every epoch. Biases, velocity,
// position and the attitude covariance are interpolated linearly between the epochs.
//
// Frames and units: filter_result.h.
#pragma once

#include <vector>

#include "calib/imu/filter_eskf.h"
#include "calib/imu/filter_options.h"
#include "calib/imu/filter_result.h"
#include "calib/imu/sensor_log.h"

namespace boresight {

// The state of one epoch as an AttitudeEstimate (attitude covariance = top-left 3 x 3 block).
template <int N>
AttitudeEstimate EstimateOfEpoch(const FilterEpoch<N>& epoch);

// Estimates at the IMU samples with index 0, n, 2n, ... (n = output_every_n_imu_samples) of the
// samples the filter ran on. `epochs` are smoothed, in order, the first at sample 0 and the last
// at the last sample.
template <int N>
std::vector<AttitudeEstimate> EstimatesAtImuSamples(const std::vector<FilterEpoch<N>>& epochs,
                                                    const std::vector<ImuSample>& imu,
                                                    const AttitudeFilterOptions& options);

}  // namespace boresight

// Rauch-Tung-Striebel backward pass over the epochs of the forward attitude filter
// (filter_eskf.h), in error-state form. For k from the second-to-last epoch down to the first:
//   P_pred = Phi_{k+1} P_k Phi_{k+1}^T + Q_{k+1}          (recomputed, not stored)
//   C      = P_k Phi_{k+1}^T P_pred^-1
//   x_k^s  = x_k (+) C * (x_{k+1}^s (-) x_{k+1}^prior)
//   P_k^s  = P_k + C (P_{k+1}^s - P_pred) C^T
// where (+) injects an error (filter_state.h InjectError) and (-) is ErrorBetween. The last
// epoch's smoothed state is its forward a posteriori state.
#pragma once

#include <vector>

#include "calib/imu/filter_eskf.h"
#include "calib/imu/filter_options.h"

namespace boresight {

// Overwrites each epoch's posterior and covariance with the smoothed state and covariance.
// Throws std::runtime_error when a predicted covariance is not positive definite.
template <int N>
void SmoothEpochsInPlace(std::vector<FilterEpoch<N>>* epochs, const AttitudeFilterOptions& options);

}  // namespace boresight

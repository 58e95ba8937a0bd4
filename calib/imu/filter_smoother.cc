#include "calib/imu/filter_smoother.h"

#include "calib/imu/filter_alignment.h"
#include "calib/imu/filter_eskf.h"
#include "calib/imu/filter_inputs.h"
#include "calib/imu/filter_output.h"
#include "calib/imu/filter_rts.h"

namespace boresight {
namespace {

template <int N>
void RunAndSmooth(const FilterInputs& inputs, const InitialAlignment& alignment,
                  const AttitudeFilterOptions& options, AttitudeFilterResult* result) {
  std::vector<FilterEpoch<N>> epochs =
      RunForwardFilter<N>(inputs, alignment, options, &result->report);
  result->forward_epochs.reserve(epochs.size());
  for (const FilterEpoch<N>& e : epochs) result->forward_epochs.push_back(EstimateOfEpoch(e));
  SmoothEpochsInPlace<N>(&epochs, options);
  result->smoothed_epochs.reserve(epochs.size());
  for (const FilterEpoch<N>& e : epochs) result->smoothed_epochs.push_back(EstimateOfEpoch(e));
  result->smoothed = EstimatesAtImuSamples<N>(epochs, inputs.imu, options);
}

}  // namespace

AttitudeFilterResult SmoothAttitude(const SensorLog& log, const AttitudeFilterOptions& options) {
  ValidateAttitudeFilterOptions(options);
  AttitudeFilterResult result;
  const FilterInputs inputs = PrepareFilterInputs(log, options, &result.report);
  const InitialAlignment alignment = AlignAtStart(inputs, options);
  result.report.alignment_static = alignment.is_static;
  result.report.yaw_from_magnetometer = alignment.yaw_from_magnetometer;
  if (!alignment.is_static) {
    result.report.warnings.push_back(
        "alignment window of " + std::to_string(options.alignment_duration_s) +
        " s is not static: biases start at zero with their turn-on sigma");
  }
  if (options.use_gnss) {
    RunAndSmooth<kNavigationStateSize>(inputs, alignment, options, &result);
  } else {
    RunAndSmooth<kAttitudeStateSize>(inputs, alignment, options, &result);
  }
  return result;
}

}  // namespace boresight

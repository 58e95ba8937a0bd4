// Statistics of length residuals in metres (positions, lever arms, check-point errors): the same
// definitions as the angle statistics (summary_statistics.h), without any wrapping.
#pragma once

#include <limits>
#include <span>
#include <string>

namespace boresight {

struct ResidualStatistics {
  std::string label;                                                   // what was compared to what
  int n = 0;                                                           // number of residuals
  double mean_m = std::numeric_limits<double>::quiet_NaN();            // arithmetic mean
  double std_m = std::numeric_limits<double>::quiet_NaN();             // sample std (n - 1)
  double median_m = std::numeric_limits<double>::quiet_NaN();          // 50th percentile
  double mad_m = std::numeric_limits<double>::quiet_NaN();             // median(|x - median|)
  double sigma_from_mad_m = std::numeric_limits<double>::quiet_NaN();  // 1.4826 * MAD
  double rms_m = std::numeric_limits<double>::quiet_NaN();             // root mean square
  double max_abs_m = std::numeric_limits<double>::quiet_NaN();         // largest |x|
  double p95_abs_m = std::numeric_limits<double>::quiet_NaN();         // 95th percentile of |x|
};

// Statistics of residuals in metres. Empty input gives n = 0 and NaN statistics; a non-finite
// residual throws std::invalid_argument naming the label, its index and its value.
ResidualStatistics ComputeResidualStatistics(std::string label,
                                             std::span<const double> residuals_m);

}  // namespace boresight

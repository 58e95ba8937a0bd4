#include "calib/stats/residual_statistics.h"

#include <utility>

#include "calib/stats/summary_statistics.h"

namespace boresight {

ResidualStatistics ComputeResidualStatistics(std::string label,
                                             std::span<const double> residuals_m) {
  const SummaryStatistics summary = ComputeSummaryStatistics(residuals_m, label);
  ResidualStatistics statistics;
  statistics.label = std::move(label);
  statistics.n = summary.n;
  statistics.mean_m = summary.mean;
  statistics.std_m = summary.std_dev;
  statistics.median_m = summary.median;
  statistics.mad_m = summary.mad;
  statistics.sigma_from_mad_m = summary.sigma_from_mad;
  statistics.rms_m = summary.rms;
  statistics.max_abs_m = summary.max_abs;
  statistics.p95_abs_m = summary.p95_abs;
  return statistics;
}

}  // namespace boresight

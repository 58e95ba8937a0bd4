// Summary statistics of a sample of scalar values (unit-agnostic; every result is in the unit
// of the input). The angle and residual statistics (angle_statistics.h, residual_statistics.h)
// are built on this and carry the units in their names.
//
// Definitions, for values x_1..x_n:
//   mean           = sum(x) / n
//   std_dev        = sqrt(sum((x - mean)^2) / (n - 1))   (sample standard deviation)
//   median         = PercentileLinear(x, 50)
//   mad            = median(|x - median(x)|)            (median absolute deviation, unscaled)
//   sigma_from_mad = kSigmaPerMad * mad                  (the standard deviation a normal
//                                                         distribution with this MAD would have)
//   rms            = sqrt(sum(x^2) / n)
//   max_abs        = max |x|
//   p95_abs        = PercentileLinear(|x|, 95)
// Percentiles interpolate linearly between the closest ranks, as numpy's default ("linear"):
// with the values sorted, x_(0) <= ... <= x_(n-1), and h = (n - 1) * percent / 100,
//   P(percent) = x_(floor h) + (h - floor h) * (x_(floor h + 1) - x_(floor h)).
// So the median of an even count is the mean of the two middle values.
//
// Empty input: n = 0 and every statistic NaN (no throw). n = 1: std_dev is NaN, the rest is
// defined (mad = 0). A non-finite value throws std::invalid_argument naming its index and value.
#pragma once

#include <limits>
#include <span>
#include <string_view>

namespace boresight {

// 1 / Phi^-1(3/4), rounded as the conventions state it: sigma = 1.4826 * MAD for normal data.
inline constexpr double kSigmaPerMad = 1.4826;

struct SummaryStatistics {
  int n = 0;                                                         // number of values
  double mean = std::numeric_limits<double>::quiet_NaN();            // arithmetic mean
  double std_dev = std::numeric_limits<double>::quiet_NaN();         // sample std (n - 1)
  double median = std::numeric_limits<double>::quiet_NaN();          // 50th percentile
  double mad = std::numeric_limits<double>::quiet_NaN();             // median(|x - median|)
  double sigma_from_mad = std::numeric_limits<double>::quiet_NaN();  // kSigmaPerMad * mad
  double rms = std::numeric_limits<double>::quiet_NaN();             // root mean square
  double max_abs = std::numeric_limits<double>::quiet_NaN();         // largest |x|
  double p95_abs = std::numeric_limits<double>::quiet_NaN();         // 95th percentile of |x|
};

// Statistics of `values` as defined above. `what` names the sample in error messages.
SummaryStatistics ComputeSummaryStatistics(std::span<const double> values,
                                           std::string_view what = "values");

// Percentile by linear interpolation between closest ranks (definition above), percent in
// [0, 100]; the values need not be sorted. NaN for empty input. Throws std::invalid_argument
// for percent outside [0, 100] or a non-finite value.
double PercentileLinear(std::span<const double> values, double percent);

// PercentileLinear(values, 50).
double Median(std::span<const double> values);

// Throws std::invalid_argument "<what>: value [i] = <v> is not finite" for the first non-finite
// value.
void CheckAllFinite(std::span<const double> values, std::string_view what);

}  // namespace boresight

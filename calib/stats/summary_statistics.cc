#include "calib/stats/summary_statistics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace boresight {
namespace {

// Linear interpolation between closest ranks of values sorted in ascending order.
double PercentileOfSorted(const std::vector<double>& sorted, double percent) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double rank = static_cast<double>(sorted.size() - 1) * (percent / 100.0);
  const size_t below = static_cast<size_t>(std::floor(rank));
  if (below + 1 >= sorted.size()) return sorted.back();
  const double fraction = rank - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[below + 1] - sorted[below]);
}

std::vector<double> Sorted(std::span<const double> values) {
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

}  // namespace

void CheckAllFinite(std::span<const double> values, std::string_view what) {
  for (size_t i = 0; i < values.size(); ++i) {
    if (std::isfinite(values[i])) continue;
    std::ostringstream text;
    text << what << ": value [" << i << "] = " << values[i] << " is not finite";
    throw std::invalid_argument(text.str());
  }
}

SummaryStatistics ComputeSummaryStatistics(std::span<const double> values, std::string_view what) {
  CheckAllFinite(values, what);
  SummaryStatistics statistics;
  statistics.n = static_cast<int>(values.size());
  if (values.empty()) return statistics;

  const double count = static_cast<double>(values.size());
  double sum = 0.0;
  double sum_of_squares = 0.0;
  double max_abs = 0.0;
  for (const double x : values) {
    sum += x;
    sum_of_squares += x * x;
    max_abs = std::max(max_abs, std::abs(x));
  }
  statistics.mean = sum / count;
  statistics.rms = std::sqrt(sum_of_squares / count);
  statistics.max_abs = max_abs;
  if (values.size() > 1) {
    double sum_of_squared_deviations = 0.0;  // second pass: no cancellation
    for (const double x : values) {
      sum_of_squared_deviations += (x - statistics.mean) * (x - statistics.mean);
    }
    statistics.std_dev = std::sqrt(sum_of_squared_deviations / (count - 1.0));
  }

  statistics.median = PercentileOfSorted(Sorted(values), 50.0);
  std::vector<double> absolute_deviations;
  std::vector<double> absolute_values;
  absolute_deviations.reserve(values.size());
  absolute_values.reserve(values.size());
  for (const double x : values) {
    absolute_deviations.push_back(std::abs(x - statistics.median));
    absolute_values.push_back(std::abs(x));
  }
  statistics.mad = PercentileOfSorted(Sorted(absolute_deviations), 50.0);
  statistics.sigma_from_mad = kSigmaPerMad * statistics.mad;
  statistics.p95_abs = PercentileOfSorted(Sorted(absolute_values), 95.0);
  return statistics;
}

double PercentileLinear(std::span<const double> values, double percent) {
  if (!(percent >= 0.0 && percent <= 100.0)) {
    std::ostringstream text;
    text << "percentile percent = " << percent << " is outside [0, 100]";
    throw std::invalid_argument(text.str());
  }
  CheckAllFinite(values, "percentile input");
  return PercentileOfSorted(Sorted(values), percent);
}

double Median(std::span<const double> values) { return PercentileLinear(values, 50.0); }

}  // namespace boresight

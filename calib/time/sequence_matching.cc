#include "calib/time/sequence_matching.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "calib/stats/summary_statistics.h"

namespace boresight {
namespace {

enum Step : std::uint8_t { kPair, kSkipPrediction, kSkipObservation };

void CheckSorted(std::span<const double> values, const char* what) {
  CheckAllFinite(values, what);
  for (size_t i = 1; i < values.size(); ++i) {
    if (values[i] < values[i - 1]) {
      throw std::invalid_argument(std::string(what) + ": not sorted at [" + std::to_string(i) +
                                  "]");
    }
  }
}

}  // namespace

SequenceMatch MatchInOrder(std::span<const double> predicted_s, std::span<const double> tolerance_s,
                           std::span<const double> observed_s, double unpaired_cost) {
  CheckSorted(predicted_s, "sequence matching: predicted times");
  CheckSorted(observed_s, "sequence matching: observed times");
  CheckAllFinite(tolerance_s, "sequence matching: tolerances");
  if (tolerance_s.size() != predicted_s.size()) {
    throw std::invalid_argument("sequence matching: one tolerance per prediction is needed");
  }
  for (double tolerance : tolerance_s) {
    if (tolerance < 0.0) throw std::invalid_argument("sequence matching: tolerance < 0");
  }
  if (!(unpaired_cost > 0.0)) throw std::invalid_argument("sequence matching: unpaired_cost <= 0");

  const size_t np = predicted_s.size();
  const size_t no = observed_s.size();
  // cost[j] holds row i of the table (first i predictions, first j observations).
  std::vector<double> previous(no + 1), current(no + 1);
  std::vector<std::uint8_t> step((np + 1) * (no + 1), kSkipObservation);
  auto at = [no](size_t i, size_t j) { return i * (no + 1) + j; };
  for (size_t j = 0; j <= no; ++j) previous[j] = static_cast<double>(j) * unpaired_cost;
  for (size_t i = 1; i <= np; ++i) {
    current[0] = static_cast<double>(i) * unpaired_cost;
    step[at(i, 0)] = kSkipPrediction;
    const double tolerance = tolerance_s[i - 1];
    for (size_t j = 1; j <= no; ++j) {
      double best = previous[j] + unpaired_cost;
      std::uint8_t best_step = kSkipPrediction;
      const double skip_observation = current[j - 1] + unpaired_cost;
      if (skip_observation < best) {
        best = skip_observation;
        best_step = kSkipObservation;
      }
      const double residual = observed_s[j - 1] - predicted_s[i - 1];
      if (std::abs(residual) <= tolerance) {
        const double ratio = tolerance > 0.0 ? residual / tolerance : 0.0;
        const double pair = previous[j - 1] + ratio * ratio;
        if (pair <= best) {
          best = pair;
          best_step = kPair;
        }
      }
      current[j] = best;
      step[at(i, j)] = best_step;
    }
    std::swap(previous, current);
  }

  SequenceMatch match;
  match.cost = previous[no];
  size_t i = np, j = no;
  while (i > 0 || j > 0) {
    const std::uint8_t s = (i == 0) ? std::uint8_t{kSkipObservation} : step[at(i, j)];
    if (s == kPair) {
      match.pairs.emplace_back(static_cast<int>(i - 1), static_cast<int>(j - 1));
      --i;
      --j;
    } else if (s == kSkipPrediction) {
      --i;
    } else {
      --j;
    }
  }
  std::reverse(match.pairs.begin(), match.pairs.end());
  return match;
}

}  // namespace boresight

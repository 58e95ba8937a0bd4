// Order-preserving one-to-one matching of predicted times to observed times (seconds, any common
// clock), by dynamic programming. Both sequences must be non-decreasing: photos sorted by their
// camera time and trigger events by their log time keep their order, because both clocks run
// forward. A prediction i may pair with an observation j only when
// |observed_s[j] - predicted_s[i]| <= tolerance_s[i]; a pair costs (residual / tolerance)^2 (at
// most 1) and each item left unpaired costs `unpaired_cost`. The matching of least total cost is
// returned; among equal costs a pair is preferred to a gap. O(n_predicted * n_observed) time and
// bytes.
#pragma once

#include <span>
#include <utility>
#include <vector>

namespace boresight {

struct SequenceMatch {
  std::vector<std::pair<int, int>> pairs;  // (prediction index, observation index), in order
  double cost = 0.0;                       // total cost as defined above
};

// Throws std::invalid_argument for unsorted or non-finite input, mismatched tolerance size, a
// tolerance < 0, or unpaired_cost <= 0.
SequenceMatch MatchInOrder(std::span<const double> predicted_s, std::span<const double> tolerance_s,
                           std::span<const double> observed_s, double unpaired_cost);

}  // namespace boresight

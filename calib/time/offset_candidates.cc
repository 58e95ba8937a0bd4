#include "calib/time/offset_candidates.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace boresight {
namespace {

struct Proposal {
  double offset_s;
  int photo;
  int event;
};

}  // namespace

std::vector<OffsetCandidate> FindOffsetCandidates(std::span<const double> photo_s,
                                                  std::span<const double> event_s,
                                                  double half_window_s, double min_offset_s,
                                                  double max_offset_s, int max_candidates,
                                                  std::int64_t max_proposals) {
  if (!(half_window_s > 0.0) || !std::isfinite(half_window_s)) {
    throw std::invalid_argument("offset candidates: half_window_s must be > 0");
  }
  if (max_candidates < 1) throw std::invalid_argument("offset candidates: max_candidates < 1");
  const std::int64_t count =
      static_cast<std::int64_t>(photo_s.size()) * static_cast<std::int64_t>(event_s.size());
  if (count > max_proposals) {
    throw std::invalid_argument("offset candidates: " + std::to_string(photo_s.size()) +
                                " photos x " + std::to_string(event_s.size()) +
                                " events = " + std::to_string(count) +
                                " pairings exceed the limit of " + std::to_string(max_proposals));
  }
  std::vector<Proposal> proposals;
  proposals.reserve(static_cast<size_t>(count));
  for (size_t i = 0; i < photo_s.size(); ++i) {
    for (size_t j = 0; j < event_s.size(); ++j) {
      const double offset_s = event_s[j] - photo_s[i];
      if (offset_s < min_offset_s || offset_s > max_offset_s) continue;
      proposals.push_back({offset_s, static_cast<int>(i), static_cast<int>(j)});
    }
  }
  if (proposals.empty()) return {};
  std::sort(proposals.begin(), proposals.end(),
            [](const Proposal& a, const Proposal& b) { return a.offset_s < b.offset_s; });

  // Sliding window [offset_l, offset_l + 2 h] with counts of distinct photos and events.
  const size_t n = proposals.size();
  std::vector<int> photo_count(photo_s.size(), 0), event_count(event_s.size(), 0);
  int distinct_photos = 0, distinct_events = 0;
  std::vector<int> support(n), window_photos(n), window_events(n);
  std::vector<size_t> window_end(n);
  size_t r = 0;
  for (size_t l = 0; l < n; ++l) {
    while (r < n && proposals[r].offset_s <= proposals[l].offset_s + 2.0 * half_window_s) {
      if (photo_count[proposals[r].photo]++ == 0) ++distinct_photos;
      if (event_count[proposals[r].event]++ == 0) ++distinct_events;
      ++r;
    }
    support[l] = std::min(distinct_photos, distinct_events);
    window_photos[l] = distinct_photos;
    window_events[l] = distinct_events;
    window_end[l] = r;
    if (--photo_count[proposals[l].photo] == 0) --distinct_photos;
    if (--event_count[proposals[l].event] == 0) --distinct_events;
  }

  // Best windows first (earliest start among equals: it holds a tight cluster whole).
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return support[a] > support[b]; });
  std::vector<OffsetCandidate> candidates;
  std::vector<double> window_values;
  for (size_t l : order) {
    if (static_cast<int>(candidates.size()) >= max_candidates) break;
    window_values.clear();
    for (size_t k = l; k < window_end[l]; ++k) window_values.push_back(proposals[k].offset_s);
    std::nth_element(window_values.begin(), window_values.begin() + window_values.size() / 2,
                     window_values.end());
    const double centre_s = window_values[window_values.size() / 2];
    const bool separate = std::all_of(candidates.begin(), candidates.end(), [&](const auto& c) {
      return std::abs(c.offset_s - centre_s) > 2.0 * half_window_s;
    });
    if (!separate) continue;
    candidates.push_back({centre_s, support[l], window_photos[l], window_events[l]});
  }
  return candidates;
}

}  // namespace boresight

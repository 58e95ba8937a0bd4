// Candidate offsets between two clocks from two sequences of times alone, by voting over every
// pairing: each pair (photo i, event j) proposes offset = event_s[j] - photo_s[i] (seconds; both
// sequences on any common base). A window of width 2 * half_window_s slides over the sorted
// proposals; its support is min(distinct photos, distinct events) among the proposals inside, so
// that many photos agreeing on one offset outvote chance coincidences, and a burst of photos
// within one window cannot count one event twice. The candidate's offset is the median proposal
// of its window. Candidates are the best windows, best support first, with centres more than
// 2 * half_window_s apart.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace boresight {

struct OffsetCandidate {
  double offset_s = 0.0;  // event - photo, median of the window's proposals
  int support = 0;        // min(num_photos, num_events)
  int num_photos = 0;     // distinct photos in the window
  int num_events = 0;     // distinct events in the window
};

// Proposals outside [min_offset_s, max_offset_s] are ignored. Throws std::invalid_argument when
// half_window_s <= 0, max_candidates < 1, or there would be more than max_proposals proposals
// (narrow the offset window or split the campaign).
std::vector<OffsetCandidate> FindOffsetCandidates(std::span<const double> photo_s,
                                                  std::span<const double> event_s,
                                                  double half_window_s, double min_offset_s,
                                                  double max_offset_s, int max_candidates,
                                                  std::int64_t max_proposals);

}  // namespace boresight

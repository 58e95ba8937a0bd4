// Association of photos with the logged camera events (trigger commands or hot-shoe pulses), and
// the camera clock against UTC estimated from the two sequences themselves.
//
// Inputs: each photo's camera-clock time t_cam_s (EXIF, local time, unknown offset and drift; see
// camera_clock.h) with the step its EXIF time is truncated to, and each event's UTC time
// t_utc_ns (its t_log_s mapped by the log -> GPS fit, log_gps_fit.h). Method:
//  1. Vote: every (photo, event) pairing proposes an offset event - photo (offset_candidates.h);
//     the best-supported offsets, however large (time zones are hours), become hypotheses.
//  2. Refine each hypothesis: pair in order by dynamic programming (sequence_matching.h) with a
//     tolerance per photo of match_tolerance_s + step / 2 (+ the largest drift's effect until the
//     drift is known), fit offset (and drift when the span and the data determine it) robustly
//     to the pairs, re-pair, until the pairs no longer change. The first two rounds pair with
//     2x and 1.5x the tolerance so that a start off by part of it cannot lock true pairs out.
//  3. Keep the hypothesis of least cost (unpaired items + (residual / tolerance)^2). A runner-up
//     within `ambiguity_cost_margin` makes the result ambiguous (periodic sequences can be
//     shifted by one period); an ambiguous result pairs nothing unless asked to.
// Every photo gets a record: paired (timed by its event), timed from its EXIF time by the clock
// model (flagged), or untimed; every unpaired event is listed. The exposure itself is later
// placed at t_exposure_log = t_event_log + time_offset_s by the calibration, not here.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "calib/stats/summary_statistics.h"
#include "calib/time/camera_clock.h"

namespace boresight {

// One photo's camera-clock time.
struct PhotoClockTime {
  std::string image;                // image name, carried into the report
  double t_cam_s = 0.0;             // camera clock, seconds since 1970 of that clock
  double t_cam_resolution_s = 0.0;  // EXIF truncation step: 1 without SubSecTimeOriginal, 0.01
                                    // with two sub-second digits, 0 for an exact time
};

struct PhotoEventAssociationOptions {
  double match_tolerance_s = 0.1;      // |event - predicted| allowed beyond half the EXIF step
  double event_time_sigma_s = 0.005;   // 1-sigma scatter of event vs camera time (shutter lag
                                       // variation, logger sampling); weights the clock fit
  double max_drift_ppm = 100.0;        // largest camera clock drift allowed for
  bool fit_drift = true;               // false: offset only
  int min_pairs_for_drift = 5;         // fewer pairs: drift held at 0
  double min_span_for_drift_s = 60.0;  // shorter paired spans: drift held at 0
  double max_drift_sigma_ppm = 10.0;   // drift kept only when determined this well (1-sigma)
  double unpaired_cost = 1.0;          // cost of an unpaired photo or event (a pair costs <= 1)
  double ambiguity_cost_margin = 1.0;  // runner-up within this cost of the best: ambiguous
  bool pair_when_ambiguous = false;    // false: an ambiguous result pairs nothing
  double min_utc_minus_cam_s = -std::numeric_limits<double>::infinity();  // offset search window
  double max_utc_minus_cam_s = std::numeric_limits<double>::infinity();   // (e.g. zone +- 1 h)
  std::optional<double> assumed_utc_minus_cam_s;  // clock offset when the sequences give none
                                                  // (no events, no pairs, ambiguous)
  int max_hypotheses = 8;                         // best-supported offsets that are refined
  int max_refinement_rounds = 10;                 // pair / fit rounds per hypothesis
  std::int64_t max_pairings = 50'000'000;         // photos x events above this: error
};

// Throws std::invalid_argument naming the first bad field.
void CheckPhotoEventAssociationOptions(const PhotoEventAssociationOptions& options);

// How a photo got its UTC time.
enum class PhotoTimeSource {
  kTriggerEvent,  // paired with an event: t_utc_ns is the event's
  kCameraClock,   // no event: t_utc_ns from its EXIF time by the clock model (flagged)
  kNone,          // no event and no clock model: no time
};

struct PhotoAssociation {
  int photo_index = -1;  // index into the input photos
  std::string image;     // the photo's name
  PhotoTimeSource source = PhotoTimeSource::kNone;
  int event_index = -1;                  // paired event (input index), -1 when none
  std::optional<std::int64_t> t_utc_ns;  // the photo's event time in UTC; empty for kNone
  std::optional<std::int64_t> t_utc_from_camera_ns;  // its EXIF time mapped by the clock model
  double residual_s = std::numeric_limits<double>::quiet_NaN();  // paired: event - camera clock
};

// One refined offset hypothesis, for the report.
struct ClockHypothesis {
  double utc_minus_cam_s = 0.0;  // offset at the clock model's reference
  double drift_ppm = 0.0;
  int num_pairs = 0;
  double cost = 0.0;  // unpaired items * unpaired_cost + sum (residual / tolerance)^2
};

struct PhotoEventAssociation {
  CameraClockModel clock;                   // the camera clock against UTC
  std::vector<PhotoAssociation> photos;     // one per input photo, in input order
  std::vector<std::pair<int, int>> pairs;   // (photo index, event index), in time order
  std::vector<int> unpaired_photo_indices;  // input order
  std::vector<int> unpaired_event_indices;  // input order
  SummaryStatistics residual_s;             // of the pairs' residuals (event - camera clock), s
  std::vector<ClockHypothesis> hypotheses;  // distinct refined hypotheses, best first
  bool ambiguous = false;                   // a runner-up hypothesis was nearly as good
  std::vector<std::string> warnings;        // everything unusual, in words
};

// Associates photos with events. Throws std::invalid_argument for a non-finite t_cam_s, a
// negative or non-finite resolution, bad options, or too many pairings.
PhotoEventAssociation AssociatePhotosWithEvents(std::span<const PhotoClockTime> photos,
                                                std::span<const std::int64_t> event_t_utc_ns,
                                                const PhotoEventAssociationOptions& options = {});

}  // namespace boresight

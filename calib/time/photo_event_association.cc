#include "calib/time/photo_event_association.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "calib/time/offset_candidates.h"
#include "calib/time/robust_line_fit.h"
#include "calib/time/sequence_matching.h"

namespace boresight {
namespace {

void Require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("photo/event association options: ") + what);
}

// Both sequences sorted, on small relative clocks: photo centres c (camera seconds after the
// first photo, plus half the EXIF step) and events e (UTC seconds after the first event).
struct Sequences {
  std::vector<int> photo_order;  // sorted position -> input index
  std::vector<double> centre_s;
  std::vector<double> step_s;
  std::vector<int> event_order;
  std::vector<double> event_s;
  double cam_reference_s = 0.0;       // t_cam_s of the first photo
  std::int64_t utc_reference_ns = 0;  // the first event
};

// A refined hypothesis: e = c + offset_s + slope * (c - x_reference_s).
struct Hypothesis {
  double offset_s = 0.0;
  double slope = 0.0;
  double x_reference_s = 0.0;
  bool drift_fitted = false;
  double offset_sigma_s = 0.0;
  double slope_sigma = 0.0;
  std::string drift_note;                  // why the drift is held at 0, when it is
  std::vector<std::pair<int, int>> pairs;  // sorted positions
  std::vector<double> residual_s;          // per pair, e - prediction
  double cost = 0.0;
};

double Predict(const Hypothesis& h, double centre_s) {
  return centre_s + h.offset_s + h.slope * (centre_s - h.x_reference_s);
}

// The first refinement rounds pair with wider tolerances, so that a start that is off by a good
// part of the tolerance (likely with whole-second EXIF times) does not lock true pairs out and
// settle on a biased offset; from the third round on the tolerance is the nominal one.
double ToleranceFactor(int round) { return round == 1 ? 2.0 : (round == 2 ? 1.5 : 1.0); }
constexpr int kWideningRounds = 2;

std::vector<double> Tolerances(const Sequences& seq, const Hypothesis& h,
                               const PhotoEventAssociationOptions& options, double factor = 1.0) {
  std::vector<double> tolerance(seq.centre_s.size());
  for (size_t i = 0; i < tolerance.size(); ++i) {
    tolerance[i] = factor * (options.match_tolerance_s + 0.5 * seq.step_s[i]);
    if (!h.drift_fitted) {
      tolerance[i] += options.max_drift_ppm * 1e-6 * std::abs(seq.centre_s[i] - h.x_reference_s);
    }
  }
  return tolerance;
}

// Fits offset (and drift when allowed and determined) to the pairs of `h`.
void FitClock(const Sequences& seq, const PhotoEventAssociationOptions& options, Hypothesis& h) {
  std::vector<double> x, y, sigma;
  for (const auto& [i, j] : h.pairs) {
    x.push_back(seq.centre_s[i]);
    y.push_back(seq.event_s[j] - seq.centre_s[i]);
    const double step_s = seq.step_s[i];
    sigma.push_back(std::sqrt(step_s * step_s / 12.0 +
                              options.event_time_sigma_s * options.event_time_sigma_s));
  }
  RobustLineFitOptions line;
  line.min_scale = 1.0;  // residuals are whitened by their a priori sigmas
  const double span_s = x.back() - x.front();
  h.drift_note.clear();
  if (!options.fit_drift) {
    h.drift_note = "drift fitting is off";
  } else if (static_cast<int>(x.size()) < options.min_pairs_for_drift) {
    h.drift_note = "drift held at 0: " + std::to_string(x.size()) + " pairs < " +
                   std::to_string(options.min_pairs_for_drift);
  } else if (span_s < options.min_span_for_drift_s) {
    std::ostringstream text;
    text << "drift held at 0: the pairs span " << span_s << " s < " << options.min_span_for_drift_s
         << " s";
    h.drift_note = text.str();
  } else {
    line.fit_slope = true;
    const RobustLineFit fit = FitRobustLine(x, y, sigma, line);
    const double drift_ppm = fit.slope * 1e6;
    const double drift_sigma_ppm = fit.slope_sigma * 1e6;
    if (drift_sigma_ppm > options.max_drift_sigma_ppm) {
      std::ostringstream text;
      text << "drift held at 0: the pairs determine it only to +-" << drift_sigma_ppm << " ppm (> "
           << options.max_drift_sigma_ppm << " ppm)";
      h.drift_note = text.str();
    } else if (std::abs(drift_ppm) > options.max_drift_ppm) {
      std::ostringstream text;
      text << "drift held at 0: the fitted " << drift_ppm << " ppm exceeds max_drift_ppm "
           << options.max_drift_ppm;
      h.drift_note = text.str();
    } else {
      h.drift_fitted = true;
      h.slope = fit.slope;
      h.slope_sigma = fit.slope_sigma;
      h.x_reference_s = fit.x_reference;
      h.offset_s = fit.intercept;
      h.offset_sigma_s = fit.intercept_sigma;
      return;
    }
  }
  line.fit_slope = false;
  const RobustLineFit fit = FitRobustLine(x, y, sigma, line);
  h.drift_fitted = false;
  h.slope = 0.0;
  h.slope_sigma = 0.0;
  h.x_reference_s = fit.x_reference;
  h.offset_s = fit.intercept;
  h.offset_sigma_s = fit.intercept_sigma;
}

Hypothesis Refine(const Sequences& seq, double offset_s,
                  const PhotoEventAssociationOptions& options) {
  Hypothesis h;
  h.offset_s = offset_s;
  h.x_reference_s = Median(seq.centre_s);
  std::vector<double> predicted(seq.centre_s.size());
  for (int round = 1; round <= options.max_refinement_rounds; ++round) {
    for (size_t i = 0; i < predicted.size(); ++i) predicted[i] = Predict(h, seq.centre_s[i]);
    const SequenceMatch match =
        MatchInOrder(predicted, Tolerances(seq, h, options, ToleranceFactor(round)), seq.event_s,
                     options.unpaired_cost);
    if (round > kWideningRounds + 1 && match.pairs == h.pairs) break;
    h.pairs = match.pairs;
    if (h.pairs.empty()) break;
    FitClock(seq, options, h);
  }
  // Residuals and cost of the final pairs under the final model.
  const std::vector<double> tolerance = Tolerances(seq, h, options);
  const size_t unpaired = seq.centre_s.size() + seq.event_s.size() - 2 * h.pairs.size();
  h.cost = static_cast<double>(unpaired) * options.unpaired_cost;
  h.residual_s.clear();
  for (const auto& [i, j] : h.pairs) {
    const double residual_s = seq.event_s[j] - Predict(h, seq.centre_s[i]);
    h.residual_s.push_back(residual_s);
    const double ratio = tolerance[i] > 0.0 ? residual_s / tolerance[i] : 0.0;
    h.cost += std::min(ratio * ratio, 1.0);
  }
  return h;
}

Sequences SortedSequences(std::span<const PhotoClockTime> photos,
                          std::span<const std::int64_t> event_t_utc_ns) {
  Sequences seq;
  seq.photo_order.resize(photos.size());
  std::iota(seq.photo_order.begin(), seq.photo_order.end(), 0);
  std::stable_sort(seq.photo_order.begin(), seq.photo_order.end(),
                   [&](int a, int b) { return photos[a].t_cam_s < photos[b].t_cam_s; });
  seq.event_order.resize(event_t_utc_ns.size());
  std::iota(seq.event_order.begin(), seq.event_order.end(), 0);
  std::stable_sort(seq.event_order.begin(), seq.event_order.end(),
                   [&](int a, int b) { return event_t_utc_ns[a] < event_t_utc_ns[b]; });
  if (!photos.empty()) seq.cam_reference_s = photos[seq.photo_order.front()].t_cam_s;
  if (!event_t_utc_ns.empty()) seq.utc_reference_ns = event_t_utc_ns[seq.event_order.front()];
  for (int p : seq.photo_order) {
    seq.step_s.push_back(photos[p].t_cam_resolution_s);
    seq.centre_s.push_back(photos[p].t_cam_s - seq.cam_reference_s +
                           0.5 * photos[p].t_cam_resolution_s);
  }
  for (int e : seq.event_order) {
    seq.event_s.push_back(static_cast<double>(event_t_utc_ns[e] - seq.utc_reference_ns) * 1e-9);
  }
  return seq;
}

void CheckPhotos(std::span<const PhotoClockTime> photos) {
  for (size_t i = 0; i < photos.size(); ++i) {
    const PhotoClockTime& photo = photos[i];
    if (!std::isfinite(photo.t_cam_s) || !std::isfinite(photo.t_cam_resolution_s) ||
        photo.t_cam_resolution_s < 0.0) {
      std::ostringstream text;
      text << "photo/event association: photo [" << i << "] '" << photo.image
           << "' has t_cam_s = " << photo.t_cam_s
           << ", t_cam_resolution_s = " << photo.t_cam_resolution_s
           << " (finite times and a resolution >= 0 are needed)";
      throw std::invalid_argument(text.str());
    }
  }
}

}  // namespace

void CheckPhotoEventAssociationOptions(const PhotoEventAssociationOptions& options) {
  Require(options.match_tolerance_s > 0.0 && std::isfinite(options.match_tolerance_s),
          "match_tolerance_s must be > 0");
  Require(options.event_time_sigma_s > 0.0 && std::isfinite(options.event_time_sigma_s),
          "event_time_sigma_s must be > 0");
  Require(options.max_drift_ppm >= 0.0 && std::isfinite(options.max_drift_ppm),
          "max_drift_ppm must be >= 0");
  Require(options.min_pairs_for_drift >= 3, "min_pairs_for_drift must be >= 3");
  Require(options.min_span_for_drift_s >= 0.0, "min_span_for_drift_s must be >= 0");
  Require(options.max_drift_sigma_ppm > 0.0, "max_drift_sigma_ppm must be > 0");
  Require(options.unpaired_cost > 0.0 && std::isfinite(options.unpaired_cost),
          "unpaired_cost must be > 0");
  Require(options.ambiguity_cost_margin >= 0.0, "ambiguity_cost_margin must be >= 0");
  Require(!std::isnan(options.min_utc_minus_cam_s) && !std::isnan(options.max_utc_minus_cam_s) &&
              options.min_utc_minus_cam_s <= options.max_utc_minus_cam_s,
          "min_utc_minus_cam_s must be <= max_utc_minus_cam_s");
  Require(!options.assumed_utc_minus_cam_s || std::isfinite(*options.assumed_utc_minus_cam_s),
          "assumed_utc_minus_cam_s must be finite");
  Require(options.max_hypotheses >= 1, "max_hypotheses must be >= 1");
  Require(options.max_refinement_rounds >= 4, "max_refinement_rounds must be >= 4");
  Require(options.max_pairings >= 1, "max_pairings must be >= 1");
}

PhotoEventAssociation AssociatePhotosWithEvents(std::span<const PhotoClockTime> photos,
                                                std::span<const std::int64_t> event_t_utc_ns,
                                                const PhotoEventAssociationOptions& options) {
  CheckPhotoEventAssociationOptions(options);
  CheckPhotos(photos);
  const Sequences seq = SortedSequences(photos, event_t_utc_ns);
  // utc_minus_cam = base + internal offset.
  const double base_s =
      static_cast<double>(seq.utc_reference_ns - std::llround(seq.cam_reference_s * 1e9)) * 1e-9;

  PhotoEventAssociation result;
  std::optional<Hypothesis> chosen;
  if (photos.empty()) result.warnings.push_back("no photos");
  if (event_t_utc_ns.empty()) result.warnings.push_back("no trigger events");
  if (!photos.empty() && !event_t_utc_ns.empty()) {
    double max_step_s = 0.0;
    for (double step_s : seq.step_s) max_step_s = std::max(max_step_s, step_s);
    const double span_s = seq.centre_s.back() - seq.centre_s.front();
    const double half_window_s =
        options.match_tolerance_s + 0.5 * max_step_s + 0.5 * options.max_drift_ppm * 1e-6 * span_s;
    const std::vector<OffsetCandidate> candidates = FindOffsetCandidates(
        seq.centre_s, seq.event_s, half_window_s, options.min_utc_minus_cam_s - base_s,
        options.max_utc_minus_cam_s - base_s, options.max_hypotheses, options.max_pairings);
    std::vector<Hypothesis> refined;
    for (const OffsetCandidate& candidate : candidates) {
      Hypothesis h = Refine(seq, candidate.offset_s, options);
      if (h.pairs.empty()) continue;
      const double utc_minus_cam_s = base_s + h.offset_s;
      if (utc_minus_cam_s < options.min_utc_minus_cam_s ||
          utc_minus_cam_s > options.max_utc_minus_cam_s) {
        continue;  // refined out of the search window
      }
      const bool duplicate = std::any_of(refined.begin(), refined.end(),
                                         [&](const Hypothesis& o) { return o.pairs == h.pairs; });
      if (!duplicate) refined.push_back(std::move(h));
    }
    std::stable_sort(refined.begin(), refined.end(), [](const Hypothesis& a, const Hypothesis& b) {
      if (a.cost != b.cost) return a.cost < b.cost;
      return a.pairs.size() > b.pairs.size();
    });
    for (const Hypothesis& h : refined) {
      result.hypotheses.push_back(
          {base_s + h.offset_s, h.slope * 1e6, static_cast<int>(h.pairs.size()), h.cost});
    }
    if (refined.empty()) {
      result.warnings.push_back("no photo/event pairing fits within the offset search window");
    } else {
      result.ambiguous =
          refined.size() > 1 && refined[1].cost - refined[0].cost < options.ambiguity_cost_margin;
      if (result.ambiguous) {
        std::ostringstream text;
        text.precision(12);
        text << "ambiguous camera clock offset: " << result.hypotheses[0].utc_minus_cam_s
             << " s (cost " << refined[0].cost << ") and " << result.hypotheses[1].utc_minus_cam_s
             << " s (cost " << refined[1].cost << ") fit about equally well";
        if (!options.pair_when_ambiguous) text << "; nothing paired (narrow the offset window)";
        result.warnings.push_back(text.str());
      }
      if (!result.ambiguous || options.pair_when_ambiguous) chosen = std::move(refined[0]);
    }
  }

  // The clock model: from the chosen hypothesis, else the assumed offset, else unknown.
  if (chosen) {
    result.clock.known = true;
    result.clock.t_cam_reference_s = seq.cam_reference_s + chosen->x_reference_s;
    result.clock.utc_minus_cam_s = base_s + chosen->offset_s;
    result.clock.drift_ppm = chosen->slope * 1e6;
    result.clock.drift_fitted = chosen->drift_fitted;
    result.clock.offset_sigma_s = chosen->offset_sigma_s;
    if (chosen->drift_fitted) result.clock.drift_sigma_ppm = chosen->slope_sigma * 1e6;
    if (!chosen->drift_note.empty()) result.warnings.push_back(chosen->drift_note);
    if (chosen->pairs.size() == 1) {
      result.warnings.push_back(
          "the camera clock rests on a single photo/event pairing: it cannot be verified");
    }
  } else if (options.assumed_utc_minus_cam_s && !photos.empty()) {
    result.clock.known = true;
    result.clock.t_cam_reference_s = seq.cam_reference_s;
    result.clock.utc_minus_cam_s = *options.assumed_utc_minus_cam_s;
    std::ostringstream text;
    text << "camera clock from the assumed offset " << *options.assumed_utc_minus_cam_s << " s";
    result.warnings.push_back(text.str());
  } else if (!photos.empty()) {
    result.warnings.push_back(
        "camera clock offset unknown: photos without an event get no time (set "
        "assumed_utc_minus_cam_s)");
  }

  // Per-photo records in input order.
  result.photos.resize(photos.size());
  std::vector<bool> event_paired(event_t_utc_ns.size(), false);
  for (size_t i = 0; i < seq.photo_order.size(); ++i) {
    const int p = seq.photo_order[i];
    PhotoAssociation& record = result.photos[p];
    record.photo_index = p;
    record.image = photos[p].image;
    if (result.clock.known) {
      record.t_utc_from_camera_ns =
          UtcNsFromCamS(result.clock, photos[p].t_cam_s + 0.5 * photos[p].t_cam_resolution_s);
      record.t_utc_ns = record.t_utc_from_camera_ns;
      record.source = PhotoTimeSource::kCameraClock;
    }
  }
  std::vector<double> residuals_s;
  if (chosen) {
    for (size_t k = 0; k < chosen->pairs.size(); ++k) {
      const int p = seq.photo_order[chosen->pairs[k].first];
      const int e = seq.event_order[chosen->pairs[k].second];
      PhotoAssociation& record = result.photos[p];
      record.source = PhotoTimeSource::kTriggerEvent;
      record.event_index = e;
      record.t_utc_ns = event_t_utc_ns[e];
      record.residual_s = chosen->residual_s[k];
      event_paired[e] = true;
      result.pairs.emplace_back(p, e);
      residuals_s.push_back(chosen->residual_s[k]);
    }
  }
  result.residual_s = ComputeSummaryStatistics(residuals_s, "photo/event residuals");
  int timed_from_exif = 0;
  for (const PhotoAssociation& record : result.photos) {
    if (record.source == PhotoTimeSource::kTriggerEvent) continue;
    result.unpaired_photo_indices.push_back(record.photo_index);
    if (record.source == PhotoTimeSource::kCameraClock) ++timed_from_exif;
  }
  for (size_t e = 0; e < event_paired.size(); ++e) {
    if (!event_paired[e]) result.unpaired_event_indices.push_back(static_cast<int>(e));
  }
  if (timed_from_exif > 0) {
    result.warnings.push_back(std::to_string(timed_from_exif) +
                              " photos without an event: timed from their EXIF time by the "
                              "camera clock");
  }
  const size_t untimed = result.unpaired_photo_indices.size() - timed_from_exif;
  if (untimed > 0) result.warnings.push_back(std::to_string(untimed) + " photos have no time");
  if (!result.unpaired_event_indices.empty()) {
    result.warnings.push_back(std::to_string(result.unpaired_event_indices.size()) +
                              " events without a photo");
  }
  return result;
}

}  // namespace boresight

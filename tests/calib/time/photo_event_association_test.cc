#include "calib/time/photo_event_association.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "calib/time/civil_time.h"

namespace boresight {
namespace {

// The camera runs 2 h 3 min 17.4 s ahead of UTC (a UTC+2 zone and a clock 3 min 17.4 s fast),
// and its clock is 20 ppm slow: UTC advances 1 + 20e-6 s per camera second.
constexpr double kUtcMinusCamS = -(2 * 3600.0 + 3 * 60.0 + 17.4);
constexpr double kDriftPpm = 20.0;
const double kCamStartS = static_cast<double>(NsFromCivil({2023, 6, 15, 12, 0, 0, 0})) * 1e-9;

struct Scenario {
  std::vector<PhotoClockTime> photos;
  std::vector<std::int64_t> event_t_utc_ns;
  std::vector<double> true_t_cam_s;         // continuous camera time of each photo
  std::vector<std::int64_t> true_t_utc_ns;  // UTC of each photo's exposure event
  std::vector<int> event_of_photo;          // -1: its pulse is missing
  std::vector<int> extra_events;            // events without a photo
};

double TrueUtcS(double t_cam_s) {
  return t_cam_s + kUtcMinusCamS + kDriftPpm * 1e-6 * (t_cam_s - kCamStartS);
}

std::int64_t UtcNs(double t_utc_s) { return std::llround(t_utc_s * 1e9); }

// Photos at the given camera times (EXIF truncated to `resolution_s`), pulses for all but
// `missing`, 1 ms event jitter, and extra pulses `extra_after` seconds after some photos' events.
Scenario MakeScenario(const std::vector<double>& t_cam_s, double resolution_s,
                      const std::set<int>& missing,
                      const std::vector<std::pair<int, double>>& extra_after, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> jitter_s(0.0, 0.001);
  Scenario s;
  for (size_t k = 0; k < t_cam_s.size(); ++k) {
    PhotoClockTime photo;
    photo.image = "IMG_" + std::to_string(1000 + k) + ".JPG";
    photo.t_cam_s =
        resolution_s > 0.0 ? std::floor(t_cam_s[k] / resolution_s) * resolution_s : t_cam_s[k];
    photo.t_cam_resolution_s = resolution_s;
    s.photos.push_back(photo);
    s.true_t_cam_s.push_back(t_cam_s[k]);
    const std::int64_t t_utc_ns = UtcNs(TrueUtcS(t_cam_s[k]) + jitter_s(rng));
    s.true_t_utc_ns.push_back(t_utc_ns);
    if (missing.count(static_cast<int>(k))) {
      s.event_of_photo.push_back(-1);
    } else {
      s.event_of_photo.push_back(static_cast<int>(s.event_t_utc_ns.size()));
      s.event_t_utc_ns.push_back(t_utc_ns);
    }
  }
  for (const auto& [photo, after_s] : extra_after) {  // appended: the input need not be sorted
    s.extra_events.push_back(static_cast<int>(s.event_t_utc_ns.size()));
    s.event_t_utc_ns.push_back(s.true_t_utc_ns[photo] + UtcNs(after_s));
  }
  return s;
}

// 33 photos about 10 s apart, each within +-0.5 s of its slot (a distance- or waypoint-driven
// trigger). Were they exactly periodic, whole-second EXIF times would hide the scatter and a
// shift by one photo would explain the data as well as the truth (see the ambiguity test).
std::vector<double> IntervalTimes(unsigned seed = 5) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> scatter(-0.5, 0.5);
  std::vector<double> t_cam_s;
  for (int k = 0; k < 33; ++k) t_cam_s.push_back(kCamStartS + 0.25 + 10.0 * k + scatter(rng));
  return t_cam_s;
}

// Every photo paired with its own event, the rest unpaired; no photo without a time.
void ExpectCorrectPairing(const Scenario& s, const PhotoEventAssociation& result) {
  ASSERT_EQ(result.photos.size(), s.photos.size());
  std::vector<int> unpaired_photos;
  for (size_t k = 0; k < s.photos.size(); ++k) {
    const PhotoAssociation& record = result.photos[k];
    EXPECT_EQ(record.photo_index, static_cast<int>(k));
    EXPECT_EQ(record.image, s.photos[k].image);
    EXPECT_EQ(record.event_index, s.event_of_photo[k]) << "photo " << k;
    ASSERT_TRUE(record.t_utc_ns.has_value());
    ASSERT_TRUE(record.t_utc_from_camera_ns.has_value());
    if (s.event_of_photo[k] >= 0) {
      EXPECT_EQ(record.source, PhotoTimeSource::kTriggerEvent);
      EXPECT_EQ(*record.t_utc_ns, s.event_t_utc_ns[s.event_of_photo[k]]);
    } else {
      EXPECT_EQ(record.source, PhotoTimeSource::kCameraClock) << "photo " << k;
      unpaired_photos.push_back(static_cast<int>(k));
    }
  }
  EXPECT_EQ(result.unpaired_photo_indices, unpaired_photos);
  EXPECT_EQ(result.unpaired_event_indices, s.extra_events);
  EXPECT_EQ(result.pairs.size(), s.photos.size() - unpaired_photos.size());
  EXPECT_EQ(result.residual_s.n, static_cast<int>(result.pairs.size()));
}

// Largest |model(true camera time) - true clock relation| over all photos, in seconds (the
// model's own error, without the events' jitter).
double MaxClockErrorS(const Scenario& s, const CameraClockModel& clock) {
  double max_error_s = 0.0;
  for (size_t k = 0; k < s.photos.size(); ++k) {
    const double error_s = static_cast<double>(UtcNsFromCamS(clock, s.true_t_cam_s[k]) -
                                               UtcNs(TrueUtcS(s.true_t_cam_s[k]))) *
                           1e-9;
    max_error_s = std::max(max_error_s, std::abs(error_s));
  }
  return max_error_s;
}

TEST(PhotoEventAssociationTest, IntervalSeriesWithMissingAndExtraPulsesMillisecondExif) {
  const Scenario s = MakeScenario(IntervalTimes(), 0.001, {0, 15, 27}, {{5, 3.7}, {20, 6.1}});
  PhotoEventAssociationOptions options;
  options.event_time_sigma_s = 0.001;  // the simulated jitter
  const PhotoEventAssociation result =
      AssociatePhotosWithEvents(s.photos, s.event_t_utc_ns, options);
  EXPECT_FALSE(result.ambiguous);
  ExpectCorrectPairing(s, result);
  ASSERT_TRUE(result.clock.known);
  ASSERT_TRUE(result.clock.drift_fitted);
  EXPECT_LT(result.clock.drift_sigma_ppm, 3.0);
  EXPECT_NEAR(result.clock.drift_ppm, kDriftPpm, 3.0 * result.clock.drift_sigma_ppm);
  // The offset is hours; the model's error is a fraction of a millisecond: offset 1 ms / sqrt(30),
  // drift 3 ppm x 160 s at the ends.
  EXPECT_NEAR(result.clock.utc_minus_cam_s,
              TrueUtcS(result.clock.t_cam_reference_s) - result.clock.t_cam_reference_s,
              3.0 * result.clock.offset_sigma_s);
  EXPECT_LT(MaxClockErrorS(s, result.clock), 1e-3);
  EXPECT_LT(result.residual_s.max_abs, 5e-3);
  ASSERT_FALSE(result.hypotheses.empty());
  EXPECT_EQ(result.hypotheses[0].num_pairs, 30);
}

TEST(PhotoEventAssociationTest, CentisecondExifHoldsTheDriftWhenUndetermined) {
  const Scenario s = MakeScenario(IntervalTimes(), 0.01, {0, 15, 27}, {{5, 3.7}, {20, 6.1}});
  const PhotoEventAssociation result = AssociatePhotosWithEvents(s.photos, s.event_t_utc_ns);
  EXPECT_FALSE(result.ambiguous);
  ExpectCorrectPairing(s, result);
  // sigma per pair sqrt(0.01^2 / 12 + 0.005^2) = 5.8 ms over 320 s: drift +-11 ppm > 10 ppm.
  EXPECT_FALSE(result.clock.drift_fitted);
  EXPECT_EQ(result.clock.drift_ppm, 0.0);
  EXPECT_TRUE(std::any_of(result.warnings.begin(), result.warnings.end(), [](const auto& w) {
    return w.find("drift held at 0") != std::string::npos;
  }));
  // Unmodelled drift: 20 ppm x 160 s = 3.2 ms at the ends, plus the offset's own error.
  EXPECT_LT(MaxClockErrorS(s, result.clock), 6e-3);
}

TEST(PhotoEventAssociationTest, WholeSecondExifStillPairsAndTimesTheRest) {
  const Scenario s = MakeScenario(IntervalTimes(), 1.0, {0, 15, 27}, {{5, 3.7}, {20, 6.1}});
  const PhotoEventAssociation result = AssociatePhotosWithEvents(s.photos, s.event_t_utc_ns);
  EXPECT_FALSE(result.ambiguous);
  ExpectCorrectPairing(s, result);
  EXPECT_FALSE(result.clock.drift_fitted);
  // 30 residuals uniform over one 1 s step: the offset is good to 0.29 / sqrt(30) = 53 ms (1
  // sigma).
  EXPECT_LT(MaxClockErrorS(s, result.clock), 0.2);
  EXPECT_LT(result.clock.offset_sigma_s, 0.1);
  // A photo timed from its EXIF second alone: within half a step plus the offset error.
  for (int k : {0, 15, 27}) {
    const double error_s =
        static_cast<double>(*result.photos[k].t_utc_ns - s.true_t_utc_ns[k]) * 1e-9;
    EXPECT_LT(std::abs(error_s), 0.5 + 0.2) << k;
  }
}

TEST(PhotoEventAssociationTest, BurstsWithSubSecondTimes) {
  // 11 bursts of 3 photos 0.3 s apart, bursts 10 s apart; one pulse lost inside a burst and one
  // spurious pulse 0.15 s after another photo's pulse (between two burst photos).
  std::vector<double> t_cam_s;
  for (int burst = 0; burst < 11; ++burst) {
    for (int shot = 0; shot < 3; ++shot) t_cam_s.push_back(kCamStartS + 10.0 * burst + 0.3 * shot);
  }
  const Scenario s = MakeScenario(t_cam_s, 0.01, {13}, {{20, 0.15}});
  const PhotoEventAssociation result = AssociatePhotosWithEvents(s.photos, s.event_t_utc_ns);
  EXPECT_FALSE(result.ambiguous);
  ExpectCorrectPairing(s, result);
}

TEST(PhotoEventAssociationTest, BurstsWithWholeSecondTimesPairInOrder) {
  // Photos of one burst share an EXIF second: the order of the photos decides.
  std::vector<double> t_cam_s;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> start(0.0, 0.3);
  for (int burst = 0; burst < 11; ++burst) {
    const double t0 = kCamStartS + 10.0 * burst + 0.05 + start(rng);
    for (int shot = 0; shot < 3; ++shot) t_cam_s.push_back(t0 + 0.3 * shot);
  }
  const Scenario s = MakeScenario(t_cam_s, 1.0, {}, {});
  const PhotoEventAssociation result = AssociatePhotosWithEvents(s.photos, s.event_t_utc_ns);
  EXPECT_FALSE(result.ambiguous);
  ExpectCorrectPairing(s, result);
}

TEST(PhotoEventAssociationTest, PeriodicSequenceShiftedByOnePeriodIsAmbiguous) {
  // Ten photos exactly 10 s apart, pulses only for photos 1..8: pairing photo k with pulse k or
  // with pulse k + 1 explains the data equally well.
  std::vector<double> t_cam_s;
  for (int k = 0; k < 10; ++k) t_cam_s.push_back(kCamStartS + 10.0 * k);
  const Scenario s = MakeScenario(t_cam_s, 0.0, {0, 9}, {});
  const PhotoEventAssociation result = AssociatePhotosWithEvents(s.photos, s.event_t_utc_ns);
  EXPECT_TRUE(result.ambiguous);
  EXPECT_TRUE(result.pairs.empty());
  EXPECT_FALSE(result.clock.known);
  EXPECT_EQ(result.unpaired_photo_indices.size(), 10u);
  EXPECT_EQ(result.unpaired_event_indices.size(), 8u);
  for (const PhotoAssociation& record : result.photos) {
    EXPECT_EQ(record.source, PhotoTimeSource::kNone);
    EXPECT_FALSE(record.t_utc_ns.has_value());
  }
  ASSERT_GE(result.hypotheses.size(), 2u);
  EXPECT_NEAR(std::abs(result.hypotheses[0].utc_minus_cam_s - result.hypotheses[1].utc_minus_cam_s),
              10.0, 0.01);

  // A search window of +-4 s around the known zone offset settles it.
  PhotoEventAssociationOptions options;
  options.min_utc_minus_cam_s = kUtcMinusCamS - 4.0;
  options.max_utc_minus_cam_s = kUtcMinusCamS + 4.0;
  const PhotoEventAssociation windowed =
      AssociatePhotosWithEvents(s.photos, s.event_t_utc_ns, options);
  EXPECT_FALSE(windowed.ambiguous);
  ExpectCorrectPairing(s, windowed);
}

TEST(PhotoEventAssociationTest, OnePhotoNoEvents) {
  PhotoClockTime photo{"IMG_1.JPG", kCamStartS + 12.0, 1.0};
  const std::vector<PhotoClockTime> photos = {photo};
  const PhotoEventAssociation result = AssociatePhotosWithEvents(photos, {});
  EXPECT_FALSE(result.clock.known);
  ASSERT_EQ(result.photos.size(), 1u);
  EXPECT_EQ(result.photos[0].source, PhotoTimeSource::kNone);
  EXPECT_FALSE(result.photos[0].t_utc_ns.has_value());
  EXPECT_EQ(result.unpaired_photo_indices, std::vector<int>{0});
  EXPECT_TRUE(result.pairs.empty());
  EXPECT_EQ(result.residual_s.n, 0);
  EXPECT_FALSE(result.warnings.empty());

  // With an assumed offset the photo is timed from its EXIF second (middle of the step).
  PhotoEventAssociationOptions options;
  options.assumed_utc_minus_cam_s = -7200.0;
  const PhotoEventAssociation assumed = AssociatePhotosWithEvents(photos, {}, options);
  ASSERT_TRUE(assumed.clock.known);
  EXPECT_EQ(assumed.photos[0].source, PhotoTimeSource::kCameraClock);
  EXPECT_EQ(*assumed.photos[0].t_utc_ns, UtcNs(kCamStartS + 12.5 - 7200.0));
}

TEST(PhotoEventAssociationTest, OnePhotoOneEventAndOnePhotoManyEvents) {
  const std::vector<PhotoClockTime> photos = {{"IMG_1.JPG", kCamStartS, 0.01}};
  const std::int64_t t_event_ns = UtcNs(kCamStartS + 0.005 + kUtcMinusCamS);
  const std::vector<std::int64_t> one_event = {t_event_ns};
  const PhotoEventAssociation single = AssociatePhotosWithEvents(photos, one_event);
  ASSERT_EQ(single.pairs.size(), 1u);
  EXPECT_EQ(single.photos[0].source, PhotoTimeSource::kTriggerEvent);
  EXPECT_EQ(*single.photos[0].t_utc_ns, t_event_ns);
  EXPECT_NEAR(single.photos[0].residual_s, 0.0, 1e-6);
  EXPECT_NEAR(single.clock.utc_minus_cam_s, kUtcMinusCamS, 1e-6);
  EXPECT_TRUE(std::any_of(single.warnings.begin(), single.warnings.end(), [](const auto& w) {
    return w.find("single photo/event pairing") != std::string::npos;
  }));

  const std::vector<std::int64_t> three_events = {t_event_ns, t_event_ns + 5 * kNsPerSecond,
                                                  t_event_ns + 9 * kNsPerSecond};
  const PhotoEventAssociation many = AssociatePhotosWithEvents(photos, three_events);
  EXPECT_TRUE(many.ambiguous);
  EXPECT_TRUE(many.pairs.empty());
  EXPECT_EQ(many.unpaired_event_indices, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(many.hypotheses.size(), 3u);
}

TEST(PhotoEventAssociationTest, EventsWithoutPhotos) {
  const std::vector<std::int64_t> events = {UtcNs(kCamStartS), UtcNs(kCamStartS + 1.0)};
  const PhotoEventAssociation result = AssociatePhotosWithEvents({}, events);
  EXPECT_FALSE(result.clock.known);
  EXPECT_TRUE(result.photos.empty());
  EXPECT_EQ(result.unpaired_event_indices, (std::vector<int>{0, 1}));
}

TEST(PhotoEventAssociationTest, RejectsBadInput) {
  std::vector<PhotoClockTime> photos = {{"a", std::nan(""), 0.0}};
  EXPECT_THROW(AssociatePhotosWithEvents(photos, {}), std::invalid_argument);
  photos[0] = {"a", kCamStartS, -1.0};
  EXPECT_THROW(AssociatePhotosWithEvents(photos, {}), std::invalid_argument);
  photos[0] = {"a", kCamStartS, 0.0};
  PhotoEventAssociationOptions options;
  options.match_tolerance_s = 0.0;
  EXPECT_THROW(AssociatePhotosWithEvents(photos, {}, options), std::invalid_argument);
  options = {};
  options.min_utc_minus_cam_s = 10.0;
  options.max_utc_minus_cam_s = -10.0;
  EXPECT_THROW(AssociatePhotosWithEvents(photos, {}, options), std::invalid_argument);
  options = {};
  options.max_pairings = 2;
  const std::vector<std::int64_t> events = {0, 1, 2};
  EXPECT_THROW(AssociatePhotosWithEvents(photos, events, options), std::invalid_argument);
}

}  // namespace
}  // namespace boresight

#include "calib/time/sequence_matching.h"

#include <stdexcept>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "calib/time/camera_clock.h"
#include "calib/time/offset_candidates.h"

namespace boresight {
namespace {

using Pairs = std::vector<std::pair<int, int>>;

TEST(SequenceMatchingTest, PairsWithinToleranceAndCountsTheRest) {
  // Prediction 1 has no observation near it, observation 2 no prediction.
  const std::vector<double> predicted = {0.0, 10.0, 20.0};
  const std::vector<double> tolerance = {0.5, 0.5, 0.5};
  const std::vector<double> observed = {0.1, 20.2, 30.0};
  const SequenceMatch match = MatchInOrder(predicted, tolerance, observed, 1.0);
  EXPECT_EQ(match.pairs, (Pairs{{0, 0}, {2, 1}}));
  // (0.1 / 0.5)^2 + (0.2 / 0.5)^2 + 2 unpaired = 0.04 + 0.16 + 2.
  EXPECT_NEAR(match.cost, 2.2, 1e-12);
}

TEST(SequenceMatchingTest, KeepsTheOrderAndPrefersTheCloserPartner) {
  // Two observations near prediction 0: the closer one pairs, the other stays unpaired.
  const std::vector<double> predicted = {1.0, 2.0};
  const std::vector<double> tolerance = {0.3, 0.3};
  EXPECT_EQ(MatchInOrder(predicted, tolerance, std::vector<double>{0.8, 1.05, 2.1}, 1.0).pairs,
            (Pairs{{0, 1}, {1, 2}}));
  // Equal predictions (a burst within one EXIF second) pair with the observations in order.
  const std::vector<double> burst = {5.5, 5.5, 5.5};
  const std::vector<double> wide = {0.6, 0.6, 0.6};
  EXPECT_EQ(MatchInOrder(burst, wide, std::vector<double>{5.1, 5.4, 5.7}, 1.0).pairs,
            (Pairs{{0, 0}, {1, 1}, {2, 2}}));
  EXPECT_TRUE(MatchInOrder(predicted, tolerance, std::vector<double>{}, 1.0).pairs.empty());
}

TEST(SequenceMatchingTest, RejectsBadInput) {
  const std::vector<double> tolerance = {0.3, 0.3};
  EXPECT_THROW(MatchInOrder(std::vector<double>{2.0, 1.0}, tolerance, std::vector<double>{}, 1.0),
               std::invalid_argument);
  EXPECT_THROW(MatchInOrder(std::vector<double>{1.0}, tolerance, std::vector<double>{}, 1.0),
               std::invalid_argument);
  EXPECT_THROW(MatchInOrder(std::vector<double>{1.0, 2.0}, tolerance, std::vector<double>{}, 0.0),
               std::invalid_argument);
}

TEST(OffsetCandidatesTest, MostSupportedOffsetComesFirst) {
  // Events 100 s after photos 0, 1, 2 (a little jitter), one stray event. The photo intervals
  // are irregular, so no shifted pairing gathers as much support.
  const std::vector<double> photos = {0.0, 10.0, 23.0, 30.0};
  const std::vector<double> events = {55.0, 100.05, 110.0, 123.02};
  const std::vector<OffsetCandidate> candidates =
      FindOffsetCandidates(photos, events, 0.1, -1e9, 1e9, 3, 1000);
  ASSERT_EQ(candidates.size(), 3u);
  EXPECT_EQ(candidates[0].support, 3);
  EXPECT_NEAR(candidates[0].offset_s, 100.02, 1e-9);  // median of 100, 100.02, 100.05
  EXPECT_LT(candidates[1].support, 3);
  // The window restricts the offsets considered.
  EXPECT_TRUE(FindOffsetCandidates(photos, events, 0.1, 200.0, 300.0, 3, 1000).empty());
  EXPECT_THROW(FindOffsetCandidates(photos, events, 0.1, -1e9, 1e9, 3, 15), std::invalid_argument);
}

TEST(CameraClockTest, MapsWithOffsetAndDrift) {
  CameraClockModel clock;
  EXPECT_THROW(UtcNsFromCamS(clock, 0.0), std::invalid_argument);
  clock.known = true;
  clock.t_cam_reference_s = 1'000'000'000.0;
  clock.utc_minus_cam_s = -7200.5;
  clock.drift_ppm = 50.0;
  EXPECT_EQ(UtcNsFromCamS(clock, 1'000'000'000.0),
            (1'000'000'000LL - 7201) * 1'000'000'000 + 500'000'000);
  // 1000 s later the clock has gained 50 ppm x 1000 s = 50 ms on UTC.
  EXPECT_EQ(UtcNsFromCamS(clock, 1'000'001'000.0),
            (1'000'001'000LL - 7201) * 1'000'000'000 + 550'000'000);
}

}  // namespace
}  // namespace boresight
